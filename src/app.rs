//! [`FluxgateLab`]: the eframe app — its state, the shell that places the panels
//! ([`crate::arrangement`]), the keyboard shortcuts, and the frame-time bookkeeping.

use eframe::egui;

use crate::analysis::{ErrorMap, SweepAxis, SweepCurve};
use crate::appearance::Theme;
use crate::arrangement::{Arrangement, ContentWidth, LayoutRects, Tab, narrow_view_height};
use crate::camera::OrbitCamera;
use crate::clock::now_ms;
pub use crate::frame_times::{FrameTime, FrameTimes};
use crate::panels;
use crate::params::{Param, ParamError, Params};
use crate::readout::Readout;
use crate::render::SceneRenderer;

pub use crate::state::UiState;

/// What a notice reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoticeKind {
    /// Some values were bad; every other one was applied (an address, a `set()` call).
    Partial,
    /// Nothing was changed (a file that does not parse).
    Refused,
    /// Done as asked (a file opened or saved).
    Done,
}

/// A message to show at the top of the angles panel until it is dismissed or replaced.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    /// Where it came from (`address`, `set() call`, ``file `x.json` ``).
    pub source: String,
    /// What it reports.
    pub kind: NoticeKind,
    /// One line per problem (or the one line of news).
    pub lines: Vec<String>,
}

/// The app.
#[allow(clippy::struct_excessive_bools)] // independent flags, not a state machine
pub struct FluxgateLab {
    /// The plain UI state.
    pub state: UiState,
    /// Problems with the last address or `set()` call; empty when there are none.
    pub notices: Vec<Notice>,
    /// Where each slider was last drawn (points), for scripts that drag them.
    pub slider_rects: Vec<(Param, egui::Rect)>,
    /// How much wider (points) the angles panel may still grow this frame: its labels wrap
    /// only beyond that, so it takes the width they need up to its largest, then they wrap.
    pub controls_room: f32,
    /// The graphics backend, as the user should hear of it (`WebGPU`, `WebGL2`, `Vulkan`…).
    pub backend: String,
    /// Whether the help overlay is open.
    pub help_open: bool,
    /// Where the last frame put every panel (points).
    pub layout: LayoutRects,
    /// The 3D view's render target in the last frame, device pixels.
    pub view_target_px: [u32; 2],
    /// The last sweep and what it was computed for.
    pub sweep: Option<(
        (Params, SweepAxis, fluxgate_review::Quantity),
        Vec<SweepCurve>,
    )>,
    /// The (α, θ) error map, refined over frames.
    pub map: ErrorMap,
    /// The last tolerance budget run (or the one running).
    pub budget: Option<crate::budget_job::BudgetJob>,
    /// Why the last budget could not start.
    pub budget_problem: Option<String>,
    /// The housing panel's error-against-tilt curve.
    pub tilt_errors: crate::panels::housing::TiltErrors,
    /// The calibration tab's last fit (or the one running).
    pub calibration_run: Option<crate::calibration_run::CalibrationRun>,
    /// The stations file last opened (dropped `.csv`, or picked on the calibration tab).
    pub stations_file: Option<crate::calibration_run::StationsFile>,
    /// Whether the calibration tab fits the file's stations (else simulated ones).
    pub use_stations_file: bool,
    /// Why the calibration tab could not start or use a fit.
    pub calibration_problem: Option<String>,
    /// The map's picture on the GPU, and the version and scale it shows.
    pub(crate) map_texture: Option<((u64, bool), egui::TextureHandle)>,
    /// Whether a touch has been seen: from then on, controls are sized for fingers.
    pub touch_seen: bool,
    /// A factor on egui's zoom that makes points CSS pixels where the browser's pixel
    /// ratio and the canvas disagree (set by the page glue; 1 natively).
    pub zoom_correction: f32,
    /// The system's language (the browser's, or `LANG` natively), used when the state does
    /// not choose one.
    pub system_lang: crate::i18n::Lang,
    readout: Readout,
    readout_of: Params,
    pub(crate) has_renderer: bool,
    frame_times_ms: FrameTimes,
    /// The tour (the lab's own, or one dropped onto it).
    pub tour: crate::tour::Tour,
    /// The step the lab was last set to, to notice a link or a button asking for another.
    pub tour_shown: Option<usize>,
    /// The Readouts tab (the equation a hovered readout came from).
    pub readouts: crate::panels::readouts::Readouts,
    /// Playing the walk through the rotations.
    pub rotations: crate::panels::rotations::Rotations,
    /// Where the figures were drawn, and a PNG on its way.
    pub figures: crate::figures::Figures,
    /// Files dropped or picked, waiting to be opened at the next frame.
    pub inbox: crate::files::Inbox,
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
        Self {
            readout_of: state.params,
            readout,
            state,
            notices: Vec::new(),
            slider_rects: Vec::new(),
            controls_room: 0.0,
            help_open: false,
            layout: LayoutRects::default(),
            view_target_px: [0, 0],
            touch_seen: false,
            sweep: None,
            map: ErrorMap::default(),
            budget: None,
            budget_problem: None,
            tilt_errors: crate::panels::housing::TiltErrors::default(),
            calibration_run: None,
            stations_file: None,
            use_stations_file: false,
            calibration_problem: None,
            map_texture: None,
            zoom_correction: 1.0,
            system_lang: crate::i18n::Lang::En,
            backend: backend.to_owned(),
            has_renderer,
            frame_times_ms: FrameTimes::default(),
            inbox: crate::files::Inbox::default(),
            figures: crate::figures::Figures::default(),
            rotations: crate::panels::rotations::Rotations::default(),
            readouts: crate::panels::readouts::Readouts::default(),
            tour: crate::tour::Tour::default_tour(),
            tour_shown: None,
            remember: false,
            created_ms: now_ms(),
            renderer_setup_ms: now_ms() - setup_start,
            #[cfg(target_arch = "wasm32")]
            web: crate::web::AppBridge::new(cc.egui_ctx.clone()),
        }
    }

    /// The readout of the current parameters (recomputed when they changed).
    pub fn readout(&mut self) -> &Readout {
        if self.readout_of != self.state.params {
            self.readout = Readout::compute(&self.state.params);
            self.readout_of = self.state.params;
        }
        &self.readout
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
            self.help_open = !self.help_open;
        }
        if self.help_open {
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
        let window = ui.max_rect();
        let mut times = [0.0; 3];
        let mut rects = LayoutRects {
            arrangement,
            window,
            ..LayoutRects::default()
        };
        rects.toolbar = egui::Panel::top("toolbar")
            .show(ui, |ui| panels::toolbar::ui(self, ui, arrangement))
            .response
            .rect;
        let side_max = (window.width() * arrangement.side_panel_max_fraction()).max(200.0);
        let scrolled =
            |id: &'static str| egui::ScrollArea::vertical().id_salt(id).auto_shrink(false);
        match arrangement {
            Arrangement::Wide | Arrangement::Medium => {
                let t = now_ms();
                let mut open = self.state.panels.controls_open;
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
                        self.controls_room = (side_max - ui.clip_rect().width()).max(0.0);
                        let shown =
                            scrolled("controls").show(ui, |ui| panels::controls::ui(self, ui));
                        rects.controls_content = Some(ContentWidth::of(&shown));
                    })
                    .map(|r| r.response.rect);
                self.state.panels.controls_open = open;
                times[0] = now_ms() - t;
                let t = now_ms();
                let mut open = self.state.panels.readouts_open;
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
                        scrolled("readouts").show(ui, |ui| panels::analysis(self, ui));
                    })
                    .map(|r| r.response.rect);
                self.state.panels.readouts_open = open;
                times[1] = now_ms() - t;
                let t = now_ms();
                egui::CentralPanel::default().show(ui, |ui| {
                    rects.view = panels::view::ui(self, ui);
                });
                times[2] = now_ms() - t;
            }
            Arrangement::Narrow => {
                let t = now_ms();
                egui::Panel::top("view on top")
                    .resizable(false)
                    .exact_size(narrow_view_height(window.height()))
                    .show(ui, |ui| rects.view = panels::view::ui(self, ui));
                times[2] = now_ms() - t;
                let t = now_ms();
                let tab = self.state.panels.tab;
                self.controls_room = 0.0;
                let below = egui::CentralPanel::default()
                    .show(ui, |ui| {
                        let shown = scrolled("tab").show(ui, |ui| match tab {
                            Tab::Angles => panels::controls::ui(self, ui),
                            Tab::Readouts => panels::analysis(self, ui),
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
            }
        }
        self.layout = rects;
        times
    }

    /// Puts everything back as on a first visit: the angles, both layouts, every setting, the
    /// camera; forgets the stored state and the analyses' results.
    pub fn reset_everything(&mut self) {
        self.state = UiState::default();
        self.notices.clear();
        self.budget = None;
        self.budget_problem = None;
        self.calibration_run = None;
        self.stations_file = None;
        self.use_stations_file = false;
        self.calibration_problem = None;
        if self.remember {
            crate::persist::clear();
        }
    }

    /// The UI's language: the state's choice, else the system's.
    #[must_use]
    pub fn lang(&self) -> crate::i18n::Lang {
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
        self.notices.retain(|n| n.source != source);
        if !lines.is_empty() {
            self.notices.push(Notice {
                source,
                kind,
                lines,
            });
        }
    }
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
        self.rotations.advance(&mut self.state, dt);
        panels::place::follow(&mut self.state);
        crate::files::collect_dropped(&ctx, &self.inbox);
        let incoming = self.inbox.take();
        if !incoming.is_empty() {
            crate::files::open_incoming(self, incoming);
        }
        let [controls_ms, readouts_ms, view_ms] = self.panels(ui, arrangement);
        panels::tour::follow(self);
        panels::tour::ui(self, &ctx);
        {
            let lang = self.lang();
            panels::help::ui(&mut self.help_open, lang, &ctx);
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
        panels::export_menu::deliver_figure(self);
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
