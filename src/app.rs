//! [`FluxgateLab`]: the eframe app — side panel of sliders, readouts, and the 3D view.

use eframe::egui::{self, Color32, RichText, Sense};
use eframe::egui_wgpu;
use fluxgate_model::printed;
use serde::{Deserialize, Serialize};

use crate::camera::OrbitCamera;
use crate::params::{Group, Param, ParamError, Params};
use crate::readout::{Readout, Reported, Solution};
use crate::render::{GpuFrame, SceneCallback, SceneRenderer};
use crate::scene::Scene;

/// The UI's plain state: what a link or a saved session would restore.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct UiState {
    /// Every input angle.
    pub params: Params,
    /// The 3D view's camera.
    pub camera: OrbitCamera,
}

/// A problem to show at the top of the side panel.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    /// Where it came from (`address`, `set()`).
    pub source: &'static str,
    /// The problems, one per bad key.
    pub errors: Vec<ParamError>,
}

/// The app.
pub struct FluxgateLab {
    /// The plain UI state.
    pub state: UiState,
    /// Problems with the last address or `set()` call; empty when there are none.
    pub notices: Vec<Notice>,
    /// Where each slider was last drawn (points), for scripts that drag them.
    pub slider_rects: Vec<(Param, egui::Rect)>,
    /// The graphics backend, as the user should hear of it (`WebGPU`, `WebGL2`, `Vulkan`…).
    pub backend: String,
    readout: Readout,
    readout_of: Params,
    has_renderer: bool,
    frame_times_ms: FrameTimes,
    /// `now_ms()` when the app was created (GPU set up, before the first frame).
    pub created_ms: f64,
    /// How long creating the 3D view's pipelines took, milliseconds.
    pub renderer_setup_ms: f64,
    #[cfg(target_arch = "wasm32")]
    pub(crate) web: crate::web::AppBridge,
}

/// One frame's CPU time in [`eframe::App::ui`] (all of egui's passes of that frame), split
/// into its parts, for the budget measurement.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameTime {
    /// egui's frame number.
    pub frame: u64,
    /// Passes egui ran for this frame (2 when a layout change asked for a second pass).
    pub passes: u32,
    /// Total milliseconds: UI, model and scene update.
    pub total_ms: f64,
    /// Of which the side panel of sliders.
    pub controls_ms: f64,
    /// Of which the readouts (including the model's recomputation).
    pub readouts_ms: f64,
    /// Of which the 3D view (scene description, GPU snapshot, labels).
    pub view_ms: f64,
    /// Of which the page glue (address bar, bookkeeping) around the panels.
    pub glue_ms: f64,
    /// Whether any parameter changed during the frame (e.g. a slider moved).
    pub changed: bool,
    /// eframe's own figure for the *previous* frame: all of its CPU time, including egui's
    /// tessellation and the submission of the paint (`None` on the first frame).
    pub eframe_previous_ms: Option<f64>,
}

/// The last [`FrameTimes::KEEP`] frames' [`FrameTime`]s.
#[derive(Clone, Debug, Default)]
pub struct FrameTimes {
    samples: Vec<FrameTime>,
}

impl FrameTimes {
    /// How many frames are kept.
    pub const KEEP: usize = 600;

    /// Adds one pass's times, merging passes of the same frame.
    fn push(&mut self, pass: FrameTime) {
        if let Some(last) = self.samples.last_mut()
            && last.frame == pass.frame
        {
            last.passes += 1;
            last.total_ms += pass.total_ms;
            last.controls_ms += pass.controls_ms;
            last.readouts_ms += pass.readouts_ms;
            last.view_ms += pass.view_ms;
            last.glue_ms += pass.glue_ms;
            last.changed |= pass.changed;
            return;
        }
        if self.samples.len() == Self::KEEP {
            self.samples.remove(0);
        }
        self.samples.push(pass);
    }

    /// The frames, oldest first.
    #[must_use]
    pub fn samples(&self) -> &[FrameTime] {
        &self.samples
    }

    /// Forgets every sample.
    pub fn clear(&mut self) {
        self.samples.clear();
    }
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
        // Dark, whatever the system prefers: the panels then match the 3D view.
        cc.egui_ctx.set_theme(egui::Theme::Dark);
        cc.egui_ctx.all_styles_mut(|style| {
            style.spacing.slider_width = 150.0;
        });
        let readout = Readout::compute(&state.params);
        Self {
            readout_of: state.params,
            readout,
            state,
            notices: Vec::new(),
            slider_rects: Vec::new(),
            backend: backend.to_owned(),
            has_renderer,
            frame_times_ms: FrameTimes::default(),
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

    /// Applies an address (`#alpha=..&…`), recording any problems as a notice.
    pub fn apply_query(&mut self, query: &str) {
        let errors = self.state.params.apply_query(query);
        self.set_notice("address", errors);
    }

    /// Replaces the notice from `source` by `errors` (none: removes it).
    pub fn set_notice(&mut self, source: &'static str, errors: Vec<ParamError>) {
        self.notices.retain(|n| n.source != source);
        if !errors.is_empty() {
            self.notices.push(Notice { source, errors });
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui) {
        ui.heading("Fluxgate Lab");
        ui.label(
            "A three-component fluxgate azimuth sensor with tilted fluxgates \
             (Milovzorov & Yasoveev, 2018). Move an angle; every number is recomputed.",
        );
        for notice in &self.notices {
            egui::Frame::new()
                .fill(Color32::from_rgb(90, 30, 30))
                .inner_margin(6.0)
                .corner_radius(4.0)
                .show(ui, |ui| {
                    ui.label(
                        RichText::new(format!("Problems in the {}:", notice.source))
                            .strong()
                            .color(Color32::WHITE),
                    );
                    for e in &notice.errors {
                        ui.label(RichText::new(format!("• {e}")).color(Color32::WHITE));
                    }
                    ui.label(
                        RichText::new("Every other value was applied.").color(Color32::LIGHT_GRAY),
                    );
                });
        }
        self.slider_rects.clear();
        for group in Group::ALL {
            ui.add_space(6.0);
            ui.horizontal(|ui| {
                ui.strong(group.title());
                if ui
                    .small_button("Reset")
                    .on_hover_text(format!("Set {} back to the defaults", group.title()))
                    .clicked()
                {
                    self.state.params.reset_group(group);
                }
            });
            for param in group.params() {
                let range = param.range();
                let value = self.state.params.get_mut(param);
                let response = ui
                    .add(
                        egui::Slider::new(value, range.lo..=range.hi)
                            .text(param.label())
                            .suffix("°")
                            .step_by(param.step())
                            .fixed_decimals(2)
                            .clamping(egui::SliderClamping::Edits),
                    )
                    .on_hover_text(param.explanation());
                self.slider_rects.push((param, response.rect));
            }
        }
        self.state.params.wrap_directions();
        ui.add_space(8.0);
        ui.collapsing(
            "Misprints in the paper (the app uses the corrections)",
            |ui| {
                for e in &printed::ERRATA {
                    ui.label(RichText::new(e.place).strong());
                    ui.label(format!("printed: {}", e.printed));
                    ui.label(format!("correct: {}", e.corrected));
                    ui.add_space(4.0);
                }
            },
        );
        ui.add_space(4.0);
        ui.label(
            RichText::new(format!("Renderer: {}", self.backend))
                .small()
                .weak(),
        );
    }

    fn readouts(&mut self, ui: &mut egui::Ui) {
        let readout = self.readout().clone();
        ui.heading("Readouts");
        ui.label("Unit fields |G| = |M| = 1; all numbers from the model crate.");
        ui.add_space(4.0);
        ui.strong("Sensor readings");
        let [gx, gy, gz, fx, fy, fz] = readout.readings.to_array();
        egui::Grid::new("readings").striped(true).show(ui, |ui| {
            for (name, v) in [("g_x", gx), ("g_y", gy), ("g_z", gz)] {
                ui.label(name);
                ui.monospace(number(v));
            }
            ui.end_row();
            for (name, v) in [("F_x", fx), ("F_y", fy), ("F_z", fz)] {
                ui.label(name);
                ui.monospace(number(v));
            }
            ui.end_row();
        });
        ui.add_space(6.0);
        ui.strong("Field in the body frame, m, as each method recovers it");
        egui::Grid::new("fields").striped(true).show(ui, |ui| {
            ui.label("method");
            for name in ["m_x", "m_y", "m_z"] {
                ui.label(name);
            }
            ui.end_row();
            for s in &readout.solutions {
                ui.label(s.method.name()).on_hover_text(s.method.summary());
                match &s.field_in_body {
                    Ok(m) => {
                        let m = m.components();
                        for v in [m.x, m.y, m.z] {
                            ui.monospace(number(v));
                        }
                    }
                    Err(_) => {
                        ui.label(RichText::new("cannot").color(BAD));
                    }
                }
                ui.end_row();
            }
        });
        ui.add_space(6.0);
        ui.strong("Angles recovered, and their error against the truth");
        egui::Grid::new("angles")
            .striped(true)
            .min_col_width(52.0)
            .show(ui, |ui| {
                ui.label("");
                for which in Reported::ALL {
                    ui.label(RichText::new(which.symbol()).strong())
                        .on_hover_text(which.plain_name());
                }
                ui.end_row();
                ui.label(RichText::new("true").weak());
                for which in Reported::ALL {
                    let t = readout.truth(which);
                    let text = if which.is_direction() {
                        direction(t.full_turn_degrees(), 3)
                    } else {
                        fixed(t.degrees(), 3)
                    };
                    ui.monospace(format!("{text}°"));
                }
                ui.end_row();
                for s in &readout.solutions {
                    solution_rows(ui, &readout, s);
                }
            });
        ui.add_space(6.0);
        for s in &readout.solutions {
            if let Some(problem) = &s.problem {
                ui.label(RichText::new(format!("{}: {problem}", s.method.name())).color(WARN));
            }
        }
        ui.add_space(6.0);
        ui.label(
            RichText::new(
                "Error colours: green < 0.01°, yellow < 0.1°, orange < 1°, red ≥ 1°. \
                 α+φ is the magnetic toolface, defined even when the tool is vertical.",
            )
            .small()
            .weak(),
        );
    }

    fn view(&mut self, ui: &mut egui::Ui) {
        let scene = {
            let params = self.state.params;
            let readings = self.readout().readings;
            Scene::build(&params, &readings)
        };
        let camera = &mut self.state.camera;
        view_buttons(ui, camera, scene.tool_axis);
        let (rect, response) = ui.allocate_exact_size(ui.available_size(), Sense::click_and_drag());
        if response.dragged() {
            let d = response.drag_delta();
            camera.drag(d.x, d.y);
        }
        if response.double_clicked() {
            *camera = OrbitCamera::default();
        }
        if response.hovered() {
            let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            camera.zoom(zoom * (scroll * 0.002).exp());
        }
        let clip_from_world = camera.clip_from_world(rect.aspect_ratio());
        let painter = ui.painter_at(rect);
        if self.has_renderer {
            let ppp = ui.ctx().pixels_per_point();
            let size_px = [rect.width(), rect.height()].map(|s| px(s * ppp));
            painter.add(egui_wgpu::Callback::new_paint_callback(
                rect,
                SceneCallback {
                    frame: GpuFrame::new(&scene, clip_from_world, camera.eye()),
                    size_px,
                },
            ));
        } else {
            painter.rect_filled(rect, 0.0, Color32::from_gray(20));
            painter.text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "No GPU renderer: the 3D view needs wgpu (WebGPU, WebGL2, Vulkan, Metal or DX12).",
                egui::FontId::proportional(14.0),
                Color32::LIGHT_GRAY,
            );
        }
        for label in &scene.labels {
            let clip = clip_from_world * label.at.extend(1.0);
            if clip.w <= 1e-3 {
                continue;
            }
            let ndc = clip.truncate() / clip.w;
            let at = egui::pos2(
                rect.left() + (ndc.x + 1.0) * 0.5 * rect.width(),
                rect.top() + (1.0 - ndc.y) * 0.5 * rect.height(),
            );
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // in [0, 255]
            let [r, g, b, _] = label
                .color
                .map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8);
            let font = egui::FontId::proportional(15.0);
            painter.text(
                at + egui::vec2(1.0, 1.0),
                egui::Align2::CENTER_CENTER,
                &label.text,
                font.clone(),
                Color32::BLACK,
            );
            painter.text(
                at,
                egui::Align2::CENTER_CENTER,
                &label.text,
                font,
                Color32::from_rgb(r, g, b),
            );
        }
    }
}

/// The row of camera presets above the 3D view.
fn view_buttons(ui: &mut egui::Ui, camera: &mut OrbitCamera, tool_axis: glam::Vec3) {
    ui.horizontal(|ui| {
        ui.label("View:");
        if ui
            .button("Along z_b")
            .on_hover_text("Look down the tool's axis")
            .clicked()
        {
            camera.view_along(tool_axis);
        }
        if ui
            .button("Side")
            .on_hover_text("Look at the tool from the side, horizontally")
            .clicked()
        {
            camera.view_side(tool_axis);
        }
        if ui
            .button("Above")
            .on_hover_text("Look straight down")
            .clicked()
        {
            camera.view_above();
        }
        if ui
            .button("Reset view")
            .on_hover_text("The default view (or double-click the view)")
            .clicked()
        {
            *camera = OrbitCamera::default();
        }
        ui.label(
            RichText::new("drag: rotate · wheel/pinch: zoom · double-click: reset")
                .small()
                .weak(),
        );
    });
}

const GOOD: Color32 = Color32::from_rgb(110, 210, 110);
const FAIR: Color32 = Color32::from_rgb(225, 215, 90);
const WARN: Color32 = Color32::from_rgb(240, 160, 70);
const BAD: Color32 = Color32::from_rgb(240, 90, 80);

/// The colour of an error of `deg` degrees.
#[must_use]
pub fn error_color(deg: f64) -> Color32 {
    match deg.abs() {
        e if e < 0.01 => GOOD,
        e if e < 0.1 => FAIR,
        e if e < 1.0 => WARN,
        _ => BAD,
    }
}

fn solution_rows(ui: &mut egui::Ui, readout: &Readout, s: &Solution) {
    ui.label(s.method.name()).on_hover_text(s.method.summary());
    for which in Reported::ALL {
        let cell = match s.degrees(which) {
            Some(v) => {
                let text = if which.is_direction() {
                    direction(v, 3)
                } else {
                    fixed(v, 3)
                };
                RichText::new(format!("{text}°")).monospace()
            }
            None => RichText::new("—").color(WARN),
        };
        ui.label(cell).on_hover_text(format!(
            "{} {} by the {} method",
            which.symbol(),
            which.plain_name(),
            s.method.name()
        ));
    }
    ui.end_row();
    ui.label(RichText::new("  error").weak());
    for which in Reported::ALL {
        match readout.error_degrees(s, which) {
            Some(e) => ui.label(
                RichText::new(error_text(e))
                    .monospace()
                    .small()
                    .color(error_color(e)),
            ),
            None => ui.label(RichText::new("undefined").small().color(WARN)),
        };
    }
    ui.end_row();
}

/// `v` with `decimals` decimals, never `NaN` (a non-finite value shows as a dash).
#[must_use]
pub fn fixed(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        // Avoid "-0.000".
        let s = format!("{v:.decimals$}");
        if s.trim_start_matches('-')
            .chars()
            .all(|c| c == '0' || c == '.')
        {
            s.trim_start_matches('-').to_owned()
        } else {
            s
        }
    } else {
        "—".to_owned()
    }
}

/// A direction in `[0, 360)` with `decimals` decimals, as shown: a value that rounds up to
/// 360 (e.g. 359.99999999999994) is shown as 0, the same direction.
#[must_use]
pub fn direction(deg: f64, decimals: usize) -> String {
    let scale = 10f64.powi(i32::try_from(decimals).unwrap_or(6));
    let rounded = (deg * scale).round() / scale;
    fixed(
        if rounded >= 360.0 {
            rounded - 360.0
        } else {
            rounded
        },
        decimals,
    )
}

fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v:>+.6}")
    } else {
        "—".to_owned()
    }
}

/// An error in degrees as shown: `0` within rounding, scientific when tiny.
#[must_use]
pub fn error_text(deg: f64) -> String {
    if !deg.is_finite() {
        "—".to_owned()
    } else if deg.abs() < 1e-9 {
        "0°".to_owned()
    } else if deg.abs() < 1e-3 {
        format!("{deg:+.1e}°")
    } else {
        format!("{deg:+.3}°")
    }
}

#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped to [1, 16384]
fn px(points: f32) -> u32 {
    points.round().clamp(1.0, 16384.0) as u32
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

/// The current time in milliseconds, from an arbitrary origin (on the web: since navigation).
#[must_use]
pub fn now_ms() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        crate::web::now_ms()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::sync::OnceLock;
        static START: OnceLock<std::time::Instant> = OnceLock::new();
        START
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
            * 1e3
    }
}

impl eframe::App for FluxgateLab {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let start = now_ms();
        let params_before = self.state.params;
        #[cfg(target_arch = "wasm32")]
        crate::web::before_frame(self);

        let t0 = now_ms();
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(330.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.controls(ui));
            });
        let t1 = now_ms();
        egui::Panel::right("readouts")
            .resizable(true)
            .default_size(430.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.readouts(ui));
            });
        let t2 = now_ms();
        egui::CentralPanel::default().show(ui, |ui| self.view(ui));
        let t3 = now_ms();

        #[cfg(target_arch = "wasm32")]
        crate::web::after_frame(self);
        let end = now_ms();
        self.frame_times_ms.push(FrameTime {
            frame: ui.ctx().cumulative_frame_nr(),
            passes: 1,
            total_ms: end - start,
            controls_ms: t1 - t0,
            readouts_ms: t2 - t1,
            view_ms: t3 - t2,
            glue_ms: (t0 - start) + (end - t3),
            changed: self.state.params != params_before,
            eframe_previous_ms: frame.info().cpu_usage.map(|s| f64::from(s) * 1e3),
        });
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn core::any::Any> {
        Some(&mut *self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_never_show_a_full_turn() {
        assert_eq!(direction(359.999_999_999_999_94, 3), "0.000");
        assert_eq!(direction(359.9994, 3), "359.999");
        assert_eq!(direction(12.5, 3), "12.500");
        assert_eq!(fixed(-0.000_1, 3), "0.000");
        assert_eq!(fixed(f64::NAN, 3), "—");
    }
}
