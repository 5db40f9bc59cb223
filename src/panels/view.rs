//! The 3D view and its toolbar of camera presets.

use eframe::egui::{self, Color32, RichText, Sense};
use eframe::egui_wgpu;

use crate::camera::OrbitCamera;
use crate::figures::Figure;
use crate::i18n::Lang;
use crate::lab_ctx::LabCtx;
use crate::panels::export_menu::Action;
use crate::render::{GpuFrame, SceneCallback};
use crate::scene::{Scene, SceneStyle, declutter};
use crate::state::UiState;

/// The 3D view: whether it has a GPU renderer, the size of its render target, and what it
/// drew in the last frame (for the tests, as the figures are recorded).
#[derive(Clone, Debug, Default)]
pub struct View {
    /// Whether the scene's wgpu pipelines were made (else the view says why it is empty).
    pub has_renderer: bool,
    /// The render target in the last frame, device pixels.
    pub target_px: [u32; 2],
    /// The labels painted in the last frame, in the lab's language, and where (points).
    pub labels: Vec<DrawnLabel>,
    /// The walk's position the last frame drew, or `None`: the full orientation.
    pub walk: Option<f64>,
}

/// A label the view painted: its text and where.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawnLabel {
    /// The text, as painted.
    pub text: String,
    /// Where (points), its shadow included.
    pub rect: egui::Rect,
}

impl View {
    /// The 3D view: the scene drawn by wgpu into the space `ui` has left, with the camera's
    /// presets above it and the labels painted over it; the `stations` (the calibration's or the
    /// survey's, as the tab shown has them) drawn on their sphere. Returns the drawing area.
    pub fn ui(
        &mut self,
        state: &mut UiState,
        ctx: &LabCtx<'_>,
        ui: &mut egui::Ui,
        stations: &[fluxgate_model::Orientation],
    ) -> egui::Rect {
        let lang = ctx.lang;
        let appearance = state.appearance;
        let style = SceneStyle {
            palette: *appearance.theme(ui.ctx()).palette(),
            thickness: appearance.thickness(),
        };
        let scene = {
            let params = state.params;
            let readings = ctx.readout.readings;
            let mut scene = match state
                .walk_in_view()
                .and_then(|p| params.orientation().walk(p))
            {
                Some(walk) => Scene::build_walk(&params, &readings, style, &walk),
                None => Scene::build_styled(&params, &readings, style),
            };
            if state.analysis.printed {
                scene.add_printed_field(&params);
            }
            scene.add_stations(stations);
            scene
        };
        let camera = &mut state.camera;
        let picture = view_buttons(ui, camera, scene.tool_axis, lang);
        let size = ui.available_size().max(egui::vec2(1.0, 1.0));
        let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
        ctx.figure_drawn(ui, Figure::View, rect);
        if picture {
            ctx.export(Action::Png(Figure::View));
        }
        let camera = &mut state.camera;
        if response.dragged() {
            let d = response.drag_delta();
            camera.drag(d.x, d.y);
        }
        if response.double_clicked() {
            *camera = OrbitCamera::default();
        }
        // Wheel or trackpad pinch over the view, or two fingers pinching on it (a touch screen
        // need not report a hovering pointer).
        let (scroll, zoom, pinch_at) = ui.input(|i| {
            (
                i.smooth_scroll_delta.y,
                i.zoom_delta(),
                i.multi_touch().map(|t| t.center_pos),
            )
        });
        if response.hovered() || pinch_at.is_some_and(|at| rect.contains(at)) {
            camera.zoom(zoom * (scroll * 0.002).exp());
        }
        let clip_from_world = camera.clip_from_world(rect.aspect_ratio());
        let painter = ui.painter_at(rect);
        if self.has_renderer {
            let ppp = ui.ctx().pixels_per_point();
            let size_px = [rect.width(), rect.height()].map(|s| px(s * ppp));
            self.target_px = size_px;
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
            lang.tr(
                "No GPU renderer: the 3D view needs wgpu (WebGPU, WebGL2, Vulkan, Metal or DX12).",
            ),
            egui::FontId::proportional(14.0),
            Color32::LIGHT_GRAY,
        );
        }
        self.labels = labels(&painter, &scene, clip_from_world, rect, lang);
        self.walk = state.walk_in_view();
        rect
    }
}

/// The scene's labels, each over a shadow, near where its point projects into `rect` and
/// apart from each other ([`declutter::place`]; one that finds no room is left out). Returns
/// each label painted, with where.
fn labels(
    painter: &egui::Painter,
    scene: &Scene,
    clip_from_world: glam::Mat4,
    rect: egui::Rect,
    lang: crate::i18n::Lang,
) -> Vec<DrawnLabel> {
    let font = egui::FontId::proportional(15.0);
    let [sr, sg, sb, _] = scene.style.palette.label_shadow.map(channel);
    let shadow = Color32::from_rgb(sr, sg, sb);
    let mut wanted = Vec::with_capacity(scene.labels.len());
    let mut texts = Vec::with_capacity(scene.labels.len());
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
        let [r, g, b, _] = label.color.map(channel);
        let text = label.text_in(lang);
        let galley =
            painter.layout_no_wrap(text.to_owned(), font.clone(), Color32::from_rgb(r, g, b));
        // The shadow is a point right and below: part of the label's room.
        wanted.push(declutter::Wanted {
            at,
            size: galley.size() + egui::vec2(1.0, 1.0),
        });
        texts.push((text.to_owned(), galley));
    }
    let places = declutter::place(&wanted, rect);
    let mut drawn = Vec::with_capacity(places.len());
    for ((text, galley), place) in texts.into_iter().zip(places) {
        let Some(place) = place else { continue };
        painter.galley_with_override_text_color(
            place.min + egui::vec2(1.0, 1.0),
            galley.clone(),
            shadow,
        );
        painter.galley(place.min, galley, Color32::PLACEHOLDER);
        drawn.push(DrawnLabel { text, rect: place });
    }
    drawn
}

/// A colour channel in `[0, 1]` as a byte.
#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped to [0, 255]
fn channel(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// The row of camera presets above the 3D view.
fn view_buttons(
    ui: &mut egui::Ui,
    camera: &mut OrbitCamera,
    tool_axis: glam::Vec3,
    lang: Lang,
) -> bool {
    let mut picture = false;
    ui.horizontal_wrapped(|ui| {
        ui.label(lang.tr("View:"));
        if ui
            .button(lang.tr("Along z_b"))
            .on_hover_text(lang.tr("Look down the tool's axis"))
            .clicked()
        {
            camera.view_along(tool_axis);
        }
        if ui
            .button(lang.tr("Side"))
            .on_hover_text(lang.tr("Look at the tool from the side, horizontally"))
            .clicked()
        {
            camera.view_side(tool_axis);
        }
        if ui
            .button(lang.tr("Above"))
            .on_hover_text(lang.tr("Look straight down"))
            .clicked()
        {
            camera.view_above();
        }
        if ui
            .button(lang.tr("Reset view"))
            .on_hover_text(lang.tr("The default view (or double-click the view)"))
            .clicked()
        {
            *camera = OrbitCamera::default();
        }
        picture = ui
            .button("PNG")
            .on_hover_text(lang.tr("Save the 3D view as a PNG picture"))
            .clicked();
        ui.label(
            RichText::new(lang.tr("drag: rotate · wheel/pinch: zoom · double-click: reset"))
                .small()
                .weak(),
        );
    });
    picture
}

#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped to [1, 16384]
fn px(points: f32) -> u32 {
    points.round().clamp(1.0, 16384.0) as u32
}
