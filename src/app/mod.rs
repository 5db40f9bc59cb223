//! [`FluxgateLab`]: the eframe app — its state, the shell that places the panels
//! ([`crate::arrangement`]), the keyboard shortcuts, and the frame-time bookkeeping.

use eframe::egui;

use crate::arrangement::{Arrangement, LayoutRects};
use crate::clock::now_ms;
use crate::export::{self, Action};
use crate::figures::Figures;
use crate::files::{Arrival, Inbox};
pub use crate::frame_times::{FrameTime, FrameTimes};
use crate::i18n::Lang;
use crate::lab_ctx::{Outbox, Request};
pub use crate::notice::{Notice, NoticeKind, Notices, Said};
use crate::panels::{self, Panels, tour::TourNews};
use crate::params::ParamError;
use crate::readout::Readout;
use crate::render::SceneRenderer;

pub use crate::state::UiState;

mod capture;
mod input;
mod placement;

use placement::Shared;

/// The app: the shell that places the panels, routes files, exports and scripts' calls to
/// them, and keeps the frame's bookkeeping. Panels never see it ([`crate::panels`]).
pub struct FluxgateLab {
    /// The plain UI state.
    pub state: UiState,
    /// Every panel's own state.
    pub panels: Panels,
    /// The notices shown, and what the panels ask of the shell this frame.
    pub outbox: Outbox,
    /// Where the last frame put every panel (points).
    pub layout: LayoutRects,
    /// Whether a touch has been seen: from then on, controls are sized for fingers.
    pub touch_seen: bool,
    /// A factor on egui's zoom that makes points CSS pixels where the browser's pixel
    /// ratio and the canvas disagree (set by the page glue; 1 natively).
    pub zoom_correction: f32,
    /// The system's language (the browser's, or `LANG` natively), used when the state does
    /// not choose one.
    pub system_lang: Lang,
    readout: Readout,
    readout_of: placement::ReadoutOf,
    frame_times_ms: FrameTimes,
    /// Where the figures were drawn, and a PNG on its way.
    pub figures: Figures,
    /// Files dropped or picked, waiting to be opened at the next frame.
    pub inbox: Inbox,
    /// Whether the state is stored for the next visit ([`crate::persist`]): on for the app a
    /// person runs, off for tests.
    pub remember: bool,
    /// `now_ms()` when the app was created (GPU set up, before the first frame).
    pub created_ms: f64,
    /// How long creating the 3D view's pipelines took, milliseconds.
    pub renderer_setup_ms: f64,
    #[cfg(target_arch = "wasm32")]
    pub(crate) web: crate::web::AppBridge,
}

impl FluxgateLab {
    /// The app with default parameters, drawing through `cc`'s wgpu renderer if it has one.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        Self::with_state(cc, UiState::default())
    }

    /// The app showing `state`.
    #[must_use]
    pub fn with_state(cc: &eframe::CreationContext<'_>, state: UiState) -> Self {
        let mut backend = "none";
        let setup_start = now_ms();
        let has_renderer = if let Some(render_state) = &cc.wgpu_render_state {
            let renderer = SceneRenderer::new(
                &render_state.adapter,
                &render_state.device,
                render_state.target_format,
            );
            render_state
                .renderer
                .write()
                .callback_resources
                .insert(renderer);
            backend = backend_name(render_state.adapter.get_info().backend);
            true
        } else {
            false
        };
        cc.egui_ctx.set_fonts(crate::fonts::definitions());
        cc.egui_ctx.all_styles_mut(|style| {
            style.spacing.slider_width = 150.0;
        });
        state.appearance.apply(&cc.egui_ctx, 1.0);
        let readout = Readout::of(&state.params, state.measured.as_ref());
        let mut panels = Panels::default();
        panels.view.has_renderer = has_renderer;
        backend.clone_into(&mut panels.controls.backend);
        Self {
            readout_of: (state.params, state.measured),
            readout,
            state,
            panels,
            outbox: Outbox::default(),
            layout: LayoutRects::default(),
            touch_seen: false,
            zoom_correction: 1.0,
            system_lang: Lang::En,
            frame_times_ms: FrameTimes::default(),
            inbox: Inbox::default(),
            figures: Figures::default(),
            remember: false,
            created_ms: now_ms(),
            renderer_setup_ms: now_ms() - setup_start,
            #[cfg(target_arch = "wasm32")]
            web: crate::web::AppBridge::new(cc.egui_ctx.clone()),
        }
    }

    /// The readout of the current parameters (recomputed when they changed).
    pub fn readout(&mut self) -> &Readout {
        placement::refresh(
            &mut self.readout,
            &mut self.readout_of,
            &(self.state.params, self.state.measured),
        )
    }

    /// The notices being shown, oldest first.
    pub fn notices(&self) -> std::cell::Ref<'_, Notices> {
        self.outbox.read_notices()
    }

    /// The graphics backend, as the user should hear of it (`WebGPU`, `WebGL2`, `Vulkan`…).
    #[must_use]
    pub fn backend(&self) -> &str {
        &self.panels.controls.backend
    }

    /// CPU time of recent frames' UI + model + scene update, milliseconds.
    #[must_use]
    pub fn frame_times(&self) -> &FrameTimes {
        &self.frame_times_ms
    }

    /// Forgets the recorded frame times.
    pub fn clear_frame_times(&mut self) {
        self.frame_times_ms.clear();
    }

    /// Applies an address (`#alpha=..&…&theme=light&lecture=1`, see [`crate::address`]),
    /// recording any problems as a notice.
    pub fn apply_query(&mut self, query: &str) {
        let errors = crate::address::apply(&mut self.state, query);
        self.set_notice("address", &errors);
    }

    /// Brings back the state stored at the last visit ([`crate::persist`]), recording any
    /// problems (a stored value a newer lab no longer takes) as a notice.
    pub fn restore(&mut self, stored: &str) {
        let errors = crate::address::apply(&mut self.state, stored);
        self.set_notice("saved state", &errors);
    }

    /// The address's settings keys (`&theme=…&lecture=1&analysis=map…`), where they differ
    /// from the defaults.
    #[must_use]
    pub fn settings_query(&self) -> String {
        crate::address::settings_query(&self.state)
    }

    /// Places every panel for `arrangement` and records where they went. Returns the
    /// milliseconds spent in the angles panel, the readouts panel and the view.
    fn panels(&mut self, ui: &mut egui::Ui, arrangement: Arrangement) -> [f64; 3] {
        let (mut shared, state, panels) = self.shared();
        let (rects, times) = placement::place(state, panels, &mut shared, ui, arrangement);
        self.layout = rects;
        times
    }

    /// What every panel's context is made from, and the state and the panels, borrowed apart
    /// for this frame's panels.
    fn shared(&mut self) -> (Shared<'_>, &mut UiState, &mut Panels) {
        let lang = self.lang();
        let Self {
            state,
            panels,
            outbox,
            inbox,
            readout,
            readout_of,
            ..
        } = self;
        let shared = Shared {
            lang,
            readout,
            readout_of,
            outbox,
            inbox,
        };
        (shared, state, panels)
    }

    /// Does what the panels asked this frame, in the order they asked: notes where figures
    /// were drawn, performs exports, resets.
    fn requests(&mut self, ctx: &egui::Context) {
        for request in self.outbox.take_requests() {
            match request {
                Request::FigureDrawn(figure, rect, whole) => {
                    self.figures.record(figure, rect, whole);
                }
                Request::FigureIncomplete(figure) => self.figures.incomplete(figure),
                Request::Export(action) => {
                    let _ = self.perform(ctx, action);
                }
                Request::ResetEverything => self.reset_everything(),
            }
        }
    }

    /// Does `action` (an Export menu's item, or a script's `export()`); its outcome also goes
    /// to a notice.
    ///
    /// # Errors
    /// Why it could not be done, in English (scripts get it).
    pub fn perform(&mut self, ctx: &egui::Context, action: Action) -> Result<(), String> {
        // The candidates' runs as the state has them now (kept where they are unchanged).
        self.panels.compare.job.sync(&self.state);
        let sources = export::Sources {
            state: &self.state,
            budget: self.panels.budget.job.as_ref(),
            calibration: self.panels.calibration.run.as_ref(),
            survey: self.panels.survey.survey(),
            review: Some(&self.panels.compare.job),
            live: self.panels.live.session.as_ref(),
        };
        let done = export::perform(
            &sources,
            &mut self.figures,
            self.outbox.notices_mut(),
            ctx,
            action,
        );
        if done.is_ok()
            && action == Action::Recording
            && let Some(s) = &mut self.panels.live.session
        {
            s.recording = None; // saved: *Stop and save*
        }
        done
    }

    /// Opens the files that arrived: each applies to the state, or goes to its panel (a tour,
    /// stations); a notice says what became of it.
    fn open_incoming(&mut self, files: Vec<crate::files::IncomingFile>) {
        let lang = self.lang();
        for file in files {
            let opened = crate::files::open(&mut self.state, lang, file);
            let notices = self.outbox.notices_mut();
            match opened.outcome {
                Ok((news, arrival)) => {
                    match arrival {
                        Some(Arrival::Tour(tour)) => self.panels.tour.open(tour),
                        Some(Arrival::Stations(file)) => self.panels.calibration.take_file(file),
                        Some(Arrival::Recording { name, text }) => {
                            self.panels.live.open_replay(&mut self.state, &name, &text);
                        }
                        Some(Arrival::Survey(name, text)) => {
                            self.panels.survey.take_file(name, text);
                        }
                        Some(Arrival::Profile(name, profile)) => {
                            self.panels.survey.take_profile(name, profile);
                        }
                        Some(Arrival::Limits(name, limits)) => {
                            self.panels.survey.take_limits(name, limits);
                        }
                        None => {}
                    }
                    notices.notify_file(&opened.name, NoticeKind::Done, news);
                }
                Err(why) => notices.notify_file(&opened.name, NoticeKind::Refused, why),
            }
        }
    }

    /// Puts everything back as on a first visit: the angles, both layouts, every setting, the
    /// camera; forgets the notices, the stored state and the analyses' results. Every field is
    /// named, so that a new one cannot be forgotten here.
    pub fn reset_everything(&mut self) {
        let Self {
            state,
            panels,
            outbox,
            layout: _,          // where the last frame put the panels
            touch_seen: _,      // the device, not the state
            zoom_correction: _, // the page's
            system_lang: _,     // the system's
            readout: _,         // follows the state
            readout_of: _,      // follows the state
            frame_times_ms: _,  // measurements
            figures: _,         // where figures were drawn; a PNG on its way still arrives
            inbox: _,           // files on their way still arrive
            remember,
            created_ms: _,
            renderer_setup_ms: _,
            #[cfg(target_arch = "wasm32")]
                web: _,
        } = self;
        *state = UiState::default();
        outbox.notices_mut().clear();
        panels.reset_results();
        if *remember {
            crate::persist::clear();
        }
    }

    /// The UI's language: the state's choice, else the system's.
    #[must_use]
    pub fn lang(&self) -> Lang {
        self.state.appearance.lang.unwrap_or(self.system_lang)
    }

    /// Replaces the notice from `source` (English, a key of the i18n table) by `errors`
    /// (none: removes it); each is said in the UI's language when it is shown.
    pub fn set_notice(&mut self, source: &'static str, errors: &[ParamError]) {
        let lines = errors
            .iter()
            .map(|e| {
                let e = e.clone();
                Said::new(move |l| crate::messages::param_error(l, &e))
            })
            .collect();
        self.notify(Said::tr(source), NoticeKind::Partial, lines);
    }

    /// Replaces the notice from `source` by `lines` of `kind` (no lines: removes it).
    pub fn notify(&mut self, source: Said, kind: NoticeKind, lines: Vec<Said>) {
        self.outbox.notices_mut().notify(source, kind, lines);
    }

    /// The tour's notice after it moved: a step past the last named, any such notice taken
    /// away once a step is shown as asked or the tour is closed.
    fn tour_notice(&mut self) {
        let lines = match self.panels.tour.take_news() {
            None => return,
            Some(TourNews::AsAsked) => Vec::new(),
            Some(TourNews::PastTheLast { asked, count }) => vec![Said::new(move |lang| {
                lang.fill(
                    "step {} asked, and the tour has {}: its last step shown",
                    &[&asked, &count],
                )
            })],
        };
        self.notify(Said::tr("tour"), NoticeKind::Partial, lines);
    }
}

/// A graphics backend as a user would name it.
#[must_use]
pub fn backend_name(backend: eframe::wgpu::Backend) -> &'static str {
    use eframe::wgpu::Backend;
    match backend {
        Backend::BrowserWebGpu => "WebGPU",
        Backend::Gl => {
            if cfg!(target_arch = "wasm32") {
                "WebGL2"
            } else {
                "OpenGL"
            }
        }
        Backend::Vulkan => "Vulkan",
        Backend::Metal => "Metal",
        Backend::Dx12 => "DirectX 12",
        Backend::Noop => "none",
    }
}

impl eframe::App for FluxgateLab {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let start = now_ms();
        let params_before = self.state.params;
        #[cfg(target_arch = "wasm32")]
        crate::web::before_frame(self);

        let ctx = ui.ctx().clone();
        self.state.appearance.apply(&ctx, self.zoom_correction);
        let arrangement = Arrangement::for_width(ui.max_rect().width());
        self.touch_seen |= ctx.input(egui::InputState::any_touches);
        input::set_touch_sizes(&ctx, arrangement == Arrangement::Narrow || self.touch_seen);
        let tool_axis = self.state.params.orientation();
        let tool_axis = crate::scene::tool_axis_in_world(&tool_axis);
        input::shortcuts(
            &mut self.state,
            &mut self.panels.help_open,
            &ctx,
            arrangement,
            tool_axis,
        );
        let t0 = now_ms();
        let dt = ctx.input(|i| f64::from(i.stable_dt));
        self.panels.rotations.advance(&mut self.state, dt);
        if let Some(why) = self.panels.live.advance(&mut self.state, dt) {
            let lines = vec![
                Said::new(move |lang| crate::live::serial::in_lang(&why, lang)),
                Said::tr("every state is kept: Reconnect on the Live tab"),
            ];
            self.notify(Said::tr("Live"), NoticeKind::Refused, lines);
        }
        if self.panels.live.is_on() {
            ctx.request_repaint();
        }
        panels::place::follow(&mut self.state);
        crate::files::collect_dropped(&ctx, &self.inbox);
        let incoming = self.inbox.take();
        if !incoming.is_empty() {
            self.open_incoming(incoming);
        }
        self.figures.begin_frame();
        let [controls_ms, readouts_ms, view_ms] = self.panels(ui, arrangement);
        self.requests(&ctx);
        if let Some(figure) = self.figures.on_top() {
            let layout = self.layout;
            let (mut shared, state, panels) = self.shared();
            capture::draw_on_top(state, panels, &mut shared, &ctx, &layout, figure);
        }
        self.panels.tour.follow(&mut self.state);
        {
            let (mut shared, state, panels) = self.shared();
            let lab = shared.ctx(state, ui);
            panels.tour.ui(state, &lab, &ctx);
        }
        self.tour_notice();
        {
            let view = self.layout.view;
            let (mut shared, state, panels) = self.shared();
            let lang = shared.lang;
            let lab = shared.ctx(state, ui);
            panels::notices::ui(&lab, &ctx, view);
            panels::typed::show(&ctx, lang);
            panels::help::ui(&mut panels.help_open, lang, &ctx);
        }
        self.requests(&ctx);
        if let Err(why) = self.figures.end_frame(&ctx) {
            let notices = self.outbox.notices_mut();
            notices.notify(Said::tr("export"), NoticeKind::Refused, vec![why]);
        }
        panels::drop_hint(&ctx, self.lang());
        if self.figures.is_pending() {
            // The screenshot is read back through a mapped buffer, whose callback wgpu's GL
            // backend (WebGL2) only runs when the device is polled; WebGPU needs nothing.
            if let Some(render_state) = frame.wgpu_render_state() {
                let _ = render_state.device.poll(eframe::wgpu::PollType::Poll);
            }
            ctx.request_repaint();
        }
        export::deliver_figure(&mut self.figures, self.outbox.notices_mut());
        let t3 = now_ms();

        #[cfg(target_arch = "wasm32")]
        crate::web::after_frame(self);
        let end = now_ms();
        self.frame_times_ms.push(FrameTime {
            frame: ui.ctx().cumulative_frame_nr(),
            passes: 1,
            total_ms: end - start,
            controls_ms,
            readouts_ms,
            view_ms,
            glue_ms: (t0 - start) + (end - t3) + (t3 - t0 - controls_ms - readouts_ms - view_ms),
            changed: self.state.params != params_before,
            eframe_previous_ms: frame.info().cpu_usage.map(|s| f64::from(s) * 1e3),
        });
    }

    fn on_exit(&mut self) {
        if self.remember {
            crate::persist::save(&crate::address::to_query(&self.state));
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn core::any::Any> {
        Some(&mut *self)
    }
}
