//! [`FluxgateLab`]: the eframe app — its state, the shell that places the panels
//! ([`crate::arrangement`]), the keyboard shortcuts, and the frame-time bookkeeping.

use eframe::egui;

use crate::appearance::Theme;
use crate::arrangement::{Arrangement, ContentWidth, LayoutRects, Tab, narrow_view_height};
use crate::camera::OrbitCamera;
use crate::clock::now_ms;
use crate::export::{self, Action};
use crate::figures::Figures;
use crate::files::{Arrival, Inbox};
pub use crate::frame_times::{FrameTime, FrameTimes};
use crate::i18n::Lang;
use crate::lab_ctx::{LabCtx, Outbox, Request};
pub use crate::notice::{Notice, NoticeKind, Notices};
use crate::panels::{self, Panels};
use crate::params::{ParamError, Params};
use crate::readout::Readout;
use crate::render::SceneRenderer;

pub use crate::state::UiState;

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
    readout_of: Params,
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
        let readout = Readout::compute(&state.params);
        let mut panels = Panels::default();
        panels.view.has_renderer = has_renderer;
        backend.clone_into(&mut panels.controls.backend);
        Self {
            readout_of: state.params,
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
        refresh(&mut self.readout, &mut self.readout_of, &self.state.params)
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

    /// The keyboard shortcuts (none while a text field has the keyboard).
    fn shortcuts(&mut self, ctx: &egui::Context, arrangement: Arrangement, tool_axis: glam::Vec3) {
        use egui::{Key, Modifiers};
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let pressed = |key| ctx.input_mut(|i| i.consume_key(Modifiers::NONE, key));
        if pressed(Key::Questionmark) {
            self.panels.help_open = !self.panels.help_open;
        }
        if self.panels.help_open {
            return;
        }
        let panels = &mut self.state.panels;
        if pressed(Key::OpenBracket) {
            if arrangement == Arrangement::Narrow {
                panels.tab = Tab::Angles;
            } else {
                panels.controls_open = !panels.controls_open;
            }
        }
        if pressed(Key::CloseBracket) {
            if arrangement == Arrangement::Narrow {
                panels.tab = Tab::Readouts;
            } else {
                panels.readouts_open = !panels.readouts_open;
            }
        }
        let camera = &mut self.state.camera;
        if pressed(Key::Z) {
            camera.view_along(tool_axis);
        }
        if pressed(Key::S) {
            camera.view_side(tool_axis);
        }
        if pressed(Key::A) {
            camera.view_above();
        }
        if pressed(Key::R) {
            *camera = OrbitCamera::default();
        }
        if pressed(Key::L) {
            self.state.appearance.lecture = !self.state.appearance.lecture;
        }
        if pressed(Key::T) {
            let next = match self.state.appearance.theme(ctx) {
                Theme::Dark => Theme::Light,
                Theme::Light => Theme::Dark,
            };
            self.state.appearance.theme = Some(next);
        }
    }

    /// Places every panel for `arrangement` and records where they went. Returns the
    /// milliseconds spent in the angles panel, the readouts panel and the view.
    fn panels(&mut self, ui: &mut egui::Ui, arrangement: Arrangement) -> [f64; 3] {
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
        let mut shared = Shared {
            lang,
            readout,
            readout_of,
            outbox,
            inbox,
        };
        let window = ui.max_rect();
        let mut rects = LayoutRects {
            arrangement,
            window,
            ..LayoutRects::default()
        };
        rects.toolbar = egui::Panel::top("toolbar")
            .show(ui, |ui| {
                let ctx = shared.ctx(&state.params, ui);
                panels::toolbar::ui(state, &ctx, ui, arrangement, &mut panels.help_open);
            })
            .response
            .rect;
        let times = match arrangement {
            Arrangement::Wide | Arrangement::Medium => {
                side_by_side(state, panels, &mut shared, ui, &mut rects)
            }
            Arrangement::Narrow => stacked(state, panels, &mut shared, ui, &mut rects),
        };
        self.layout = rects;
        times
    }

    /// Does what the panels asked this frame, in the order they asked: notes where figures
    /// were drawn, performs exports, resets.
    fn requests(&mut self, ctx: &egui::Context) {
        for request in self.outbox.take_requests() {
            match request {
                Request::FigureDrawn(figure, rect) => self.figures.record(figure, rect),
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
        let sources = export::Sources {
            lang: self.lang(),
            state: &self.state,
            budget: self.panels.budget.job.as_ref(),
            calibration: self.panels.calibration.run.as_ref(),
        };
        export::perform(
            &sources,
            &mut self.figures,
            self.outbox.notices_mut(),
            ctx,
            action,
        )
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
                        None => {}
                    }
                    notices.notify_file(lang, &opened.name, NoticeKind::Done, news);
                }
                Err(why) => notices.notify_file(lang, &opened.name, NoticeKind::Refused, why),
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

    /// Replaces the notice from `source` by `errors` (none: removes it).
    pub fn set_notice(&mut self, source: &str, errors: &[ParamError]) {
        let lang = self.lang();
        let lines = errors
            .iter()
            .map(|e| crate::messages::param_error(lang, e))
            .collect();
        self.notify(source.to_owned(), NoticeKind::Partial, lines);
    }

    /// Replaces the notice from `source` by `lines` of `kind` (no lines: removes it).
    pub fn notify(&mut self, source: String, kind: NoticeKind, lines: Vec<String>) {
        self.outbox.notices_mut().notify(source, kind, lines);
    }
}

/// A vertical scroll area that fills its panel.
fn scrolled(id: &'static str) -> egui::ScrollArea {
    egui::ScrollArea::vertical().id_salt(id).auto_shrink(false)
}

/// The wide and medium arrangements: the angles on the left, the analysis on the right (or
/// below), the view in the middle. Returns the milliseconds spent in each.
fn side_by_side(
    state: &mut UiState,
    panels: &mut Panels,
    shared: &mut Shared<'_>,
    ui: &mut egui::Ui,
    rects: &mut LayoutRects,
) -> [f64; 3] {
    let (arrangement, window) = (rects.arrangement, rects.window);
    let side_max = (window.width() * arrangement.side_panel_max_fraction()).max(200.0);
    let mut times = [0.0; 3];
    let t = now_ms();
    let mut open = state.panels.controls_open;
    rects.controls = egui::Panel::left("controls")
        .resizable(true)
        .default_size(if arrangement == Arrangement::Wide {
            330.0
        } else {
            300.0
        })
        .size_range(220.0..=side_max)
        .show_collapsible(ui, &mut open, |ui| {
            // Here the clip is the panel's outer rectangle: as egui's panels do,
            // it grows to fit content wider than it, up to `side_max`.
            panels.controls.room = (side_max - ui.clip_rect().width()).max(0.0);
            let shown = scrolled("controls").show(ui, |ui| {
                let ctx = shared.ctx(&state.params, ui);
                panels.controls.ui(state, &ctx, ui);
            });
            rects.controls_content = Some(ContentWidth::of(&shown));
        })
        .map(|r| r.response.rect);
    state.panels.controls_open = open;
    times[0] = now_ms() - t;
    let t = now_ms();
    let mut open = state.panels.readouts_open;
    let readouts = if arrangement == Arrangement::Wide {
        egui::Panel::right("readouts")
            .resizable(true)
            .default_size(430.0)
            .size_range(260.0..=side_max)
    } else {
        let height = window.height();
        egui::Panel::bottom("readouts below")
            .resizable(true)
            .default_size(height * 0.38)
            .size_range(120.0..=height * 0.55)
    };
    rects.readouts = readouts
        .show_collapsible(ui, &mut open, |ui| {
            scrolled("readouts").show(ui, |ui| {
                let ctx = shared.ctx(&state.params, ui);
                panels.analysis(state, &ctx, ui);
            });
        })
        .map(|r| r.response.rect);
    state.panels.readouts_open = open;
    times[1] = now_ms() - t;
    let t = now_ms();
    egui::CentralPanel::default().show(ui, |ui| {
        let ctx = shared.ctx(&state.params, ui);
        let stations = panels.calibration.run.as_ref().map(|r| &r.stations);
        rects.view = panels.view.ui(state, &ctx, ui, stations);
    });
    times[2] = now_ms() - t;
    times
}

/// The narrow arrangement: the view on top, the angles or the analysis (a tab) below.
/// Returns the milliseconds spent in each.
fn stacked(
    state: &mut UiState,
    panels: &mut Panels,
    shared: &mut Shared<'_>,
    ui: &mut egui::Ui,
    rects: &mut LayoutRects,
) -> [f64; 3] {
    let window = rects.window;
    let mut times = [0.0; 3];
    let t = now_ms();
    egui::Panel::top("view on top")
        .resizable(false)
        .exact_size(narrow_view_height(window.height()))
        .show(ui, |ui| {
            let ctx = shared.ctx(&state.params, ui);
            let stations = panels.calibration.run.as_ref().map(|r| &r.stations);
            rects.view = panels.view.ui(state, &ctx, ui, stations);
        });
    times[2] = now_ms() - t;
    let t = now_ms();
    let tab = state.panels.tab;
    panels.controls.room = 0.0;
    let below = egui::CentralPanel::default()
        .show(ui, |ui| {
            let shown = scrolled("tab").show(ui, |ui| {
                let ctx = shared.ctx(&state.params, ui);
                match tab {
                    Tab::Angles => panels.controls.ui(state, &ctx, ui),
                    Tab::Readouts => panels.analysis(state, &ctx, ui),
                }
            });
            if tab == Tab::Angles {
                rects.controls_content = Some(ContentWidth::of(&shown));
            }
        })
        .response
        .rect;
    match tab {
        Tab::Angles => rects.controls = Some(below),
        Tab::Readouts => rects.readouts = Some(below),
    }
    times[usize::from(tab == Tab::Readouts)] = now_ms() - t;
    times
}

/// What every panel's context is made from: borrowed from the shell for one frame's panels.
struct Shared<'a> {
    lang: Lang,
    readout: &'a mut Readout,
    readout_of: &'a mut Params,
    outbox: &'a Outbox,
    inbox: &'a Inbox,
}

impl Shared<'_> {
    /// The context for a panel about to draw into `ui`, with the readout of `params` as they
    /// are now (a panel drawn earlier this frame may have moved them).
    fn ctx(&mut self, params: &Params, ui: &egui::Ui) -> LabCtx<'_> {
        refresh(self.readout, self.readout_of, params);
        LabCtx {
            lang: self.lang,
            readout: self.readout,
            work_budget_ms: crate::clock::frame_work_budget_ms(ui),
            outbox: self.outbox,
            inbox: self.inbox,
        }
    }
}

/// `readout`, recomputed if it is not of `params` (`readout_of`).
fn refresh<'a>(readout: &'a mut Readout, readout_of: &mut Params, params: &Params) -> &'a Readout {
    if *readout_of != *params {
        *readout = Readout::compute(params);
        *readout_of = *params;
    }
    readout
}

/// Height of a control, points: egui's default, and for fingers (a phone's layout, or once a
/// touch has been seen) — about 7 mm, the size touch guidelines ask for.
const CONTROL_HEIGHT: [f32; 2] = [20.0, 36.0];

/// Sizes the controls for a mouse or for fingers; only touches the style when that changes.
fn set_touch_sizes(ctx: &egui::Context, for_fingers: bool) {
    let height = CONTROL_HEIGHT[usize::from(for_fingers)];
    if (ctx.global_style().spacing.interact_size.y - height).abs() > f32::EPSILON {
        ctx.all_styles_mut(|style| {
            style.spacing.interact_size.y = height;
            style.spacing.slider_rail_height = if for_fingers { 12.0 } else { 8.0 };
        });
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
        set_touch_sizes(&ctx, arrangement == Arrangement::Narrow || self.touch_seen);
        let tool_axis = self.state.params.orientation();
        let tool_axis = crate::scene::tool_axis_in_world(&tool_axis);
        self.shortcuts(&ctx, arrangement, tool_axis);
        let t0 = now_ms();
        let dt = ctx.input(|i| f64::from(i.stable_dt));
        self.panels.rotations.advance(&mut self.state, dt);
        panels::place::follow(&mut self.state);
        crate::files::collect_dropped(&ctx, &self.inbox);
        let incoming = self.inbox.take();
        if !incoming.is_empty() {
            self.open_incoming(incoming);
        }
        let [controls_ms, readouts_ms, view_ms] = self.panels(ui, arrangement);
        self.requests(&ctx);
        self.panels.tour.follow(&mut self.state);
        {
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
            let mut shared = Shared {
                lang,
                readout,
                readout_of,
                outbox,
                inbox,
            };
            let lab = shared.ctx(&state.params, ui);
            panels.tour.ui(state, &lab, &ctx);
            panels::help::ui(&mut panels.help_open, lang, &ctx);
        }
        self.requests(&ctx);
        panels::drop_hint(&ctx, self.lang());
        if self.figures.is_pending() {
            // The screenshot is read back through a mapped buffer, whose callback wgpu's GL
            // backend (WebGL2) only runs when the device is polled; WebGPU needs nothing.
            if let Some(render_state) = frame.wgpu_render_state() {
                let _ = render_state.device.poll(eframe::wgpu::PollType::Poll);
            }
            ctx.request_repaint();
        }
        {
            let lang = self.lang();
            export::deliver_figure(&mut self.figures, self.outbox.notices_mut(), lang);
        }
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
