//! The map: |α error| of one method over (α, θ) at the current φ and ν, as a heat map with a
//! colour bar, a cross-hair at the current orientation and the hovered cell's value.
//! Undefined cells are hatched, not drawn as zero. Coarse while a slider is dragged (a moment
//! behind the slider, and saying so), 1° cells within a few frames of letting go
//! ([`crate::analysis::ErrorMap`]).

use eframe::egui::{self, Color32, ColorImage, RichText, TextureOptions};
use egui_plot::{HLine, Plot, PlotImage, PlotPoint, VLine};
use fluxgate_model::Method;

use crate::analysis::{ErrorMap, MAP_SIZE, MapSummary, Pace};
use crate::figures::Figure;
use crate::format::{WARN, on_theme};
use crate::i18n::Lang;
use crate::lab_ctx::LabCtx;
use crate::messages::layout_error;
use crate::panels::export_menu::{self, Action};
use crate::params::Params;
use crate::state::UiState;

/// The colour scale, low to high (viridis' stops).
const STOPS: [[f32; 3]; 6] = [
    [0.267, 0.005, 0.329],
    [0.255, 0.267, 0.529],
    [0.165, 0.471, 0.557],
    [0.134, 0.659, 0.518],
    [0.478, 0.821, 0.319],
    [0.993, 0.906, 0.144],
];

/// The scale's colour at `t` in `[0, 1]`.
#[must_use]
pub fn colour_at(t: f64) -> Color32 {
    #[allow(clippy::cast_possible_truncation)]
    let t = (t.clamp(0.0, 1.0) as f32) * (STOPS.len() - 1) as f32;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let i = (t.floor() as usize).min(STOPS.len() - 2);
    let f = t - i as f32;
    let [r, g, b] = core::array::from_fn(|k| STOPS[i][k] + f * (STOPS[i + 1][k] - STOPS[i][k]));
    Color32::from_rgb(channel(r), channel(g), channel(b))
}

#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped to [0, 255]
fn channel(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// The colour scale's ends, degrees: 0 to the largest |error| (linear), or four decades
/// below it (log).
fn scale(cells: &[Option<f64>], log: bool) -> (f64, f64) {
    let top = cells
        .iter()
        .flatten()
        .map(|e| e.abs())
        .fold(0.0, f64::max)
        .max(1e-12);
    if log { (top * 1e-4, top) } else { (0.0, top) }
}

fn position(e: f64, (lo, hi): (f64, f64), log: bool) -> f64 {
    if log {
        (e.abs().max(lo).log10() - lo.log10()) / (hi.log10() - lo.log10())
    } else {
        e.abs() / hi
    }
}

/// The map as an image: row 0 is θ = 180° (the top of the plot); undefined cells hatched.
fn image(cells: &[Option<f64>], cols: usize, rows: usize, log: bool) -> ColorImage {
    let range = scale(cells, log);
    let mut pixels = Vec::with_capacity(cols * rows);
    for y in 0..rows {
        let row = rows - 1 - y;
        for x in 0..cols {
            pixels.push(match cells.get(row * cols + x).copied().flatten() {
                Some(e) => colour_at(position(e, range, log)),
                None if (x + y) % 2 == 0 => Color32::from_gray(200),
                None => Color32::from_gray(90),
            });
        }
    }
    ColorImage::new([cols, rows], pixels)
}

/// Milliseconds a frame spends refining the map, at least.
const REFINE_MS: f64 = 25.0;

/// The map tab: the (α, θ) error map, refined over frames, and its picture on the GPU.
#[derive(Default)]
pub struct Map {
    /// The map, refined over frames.
    pub map: ErrorMap,
    /// The map's picture on the GPU, and the version and scale it shows.
    texture: Option<((u64, bool), egui::TextureHandle)>,
}

impl Map {
    /// The map's choices, the heat map with its colour bar, and its Export menu.
    pub fn ui(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        let settings = &mut state.analysis;
        ui.horizontal_wrapped(|ui| {
            ui.label(lang.tr("|α error| of"));
            for m in Method::ALL {
                ui.selectable_value(&mut settings.map_method, m, lang.tr(m.name()));
            }
            ui.checkbox(&mut settings.map_log, lang.tr("log scale"));
        });
        let (method, log) = (settings.map_method(), settings.map_log);
        let pace = pace(ui, ctx);
        self.map.update(&state.params, method, pace);
        if !self.map.is_complete() && self.map.unusable.is_none() {
            ui.ctx().request_repaint();
        }
        let (cells, cols, rows, cell) = self.map.cells();
        let range = scale(cells, log);
        let stamp = (self.map.version, log);
        if self.texture.as_ref().is_none_or(|(s, _)| *s != stamp) {
            let picture = image(cells, cols, rows, log);
            let texture = ui
                .ctx()
                .load_texture("error map", picture, TextureOptions::NEAREST);
            self.texture = Some((stamp, texture));
        }
        let Some((_, texture)) = &self.texture else {
            return;
        };
        let [w, h] = MAP_SIZE.map(|n| {
            #[allow(clippy::cast_precision_loss)]
            let n = n as f64;
            n
        });
        let (alpha, theta) = (state.params.alpha, state.params.theta);
        let top = ui.cursor().min;
        // Twice as wide as high, as tall as the room left above the colour bar allows (the
        // analysis panel under the view of a 1024×700 window: the whole map, not its top
        // half), but not smaller than MIN_MAP_HEIGHT; the lines under it scroll.
        let natural = ui.available_width() / 2.0;
        let height =
            (ui.available_height() - COLOUR_BAR_ROOM).clamp(MIN_MAP_HEIGHT.min(natural), natural);
        let response = Plot::new("error map")
            .width(2.0 * height)
            .height(height)
            .data_aspect(1.0)
            .custom_x_axes(vec![super::axes::x_axis()])
            .custom_y_axes(vec![super::axes::y_axis()])
            .x_grid_spacer(super::axes::grid(6.0))
            .y_grid_spacer(super::axes::grid(3.0))
            .x_axis_label(lang.tr("true α (°)"))
            .y_axis_label(lang.tr("true θ (°)"))
            .include_x(0.0)
            .include_x(w)
            .include_y(0.0)
            .include_y(h)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .show(ui, |plot| {
                #[allow(clippy::cast_possible_truncation)]
                let size = egui::vec2(w as f32, h as f32);
                plot.image(PlotImage::new(
                    "map",
                    texture.id(),
                    PlotPoint::new(w / 2.0, h / 2.0),
                    size,
                ));
                plot.vline(VLine::new("", alpha).color(Color32::WHITE).width(1.0));
                plot.hline(HLine::new("", theta).color(Color32::WHITE).width(1.0));
                plot.pointer_coordinate()
            });
        colour_bar(ui, range, log, lang);
        // To the colour bar's bottom, not the cursor past the item spacing below it.
        let drawn = egui::Rect::from_min_max(
            top,
            egui::pos2(response.response.rect.right(), ui.min_rect().bottom()),
        );
        ctx.figure_drawn(ui, Figure::Map, drawn);
        if !self.map.is_complete() && self.map.unusable.is_none() {
            ctx.figure_incomplete(Figure::Map);
        }
        let hovered = response.inner.filter(|_| response.response.hovered());
        let text = hover_text(hovered, (cells, cols, cell), [w, h], lang);
        ui.label(RichText::new(text).monospace());
        let shown = self.map.shown_params();
        let behind = shown.filter(|_| !self.map.is_for(&state.params));
        ui.label(summary_text(self.map.summary(), behind, cell, lang));
        if let Some(why) = &self.map.unusable {
            let text = format!("{}: {}", lang.tr(method.name()), layout_error(lang, why));
            ui.label(RichText::new(text).color(on_theme(WARN, ui)));
        }
        let items = [(
            lang.fill(
                "CSV: every angle's error on the 1° grid, {} method",
                &[&lang.tr(method.name())],
            ),
            Action::Map,
        )];
        export_menu::ui(ctx, ui, Figure::Map, &items);
    }
}

/// The room the colour bar under the map takes, points (its row and the spacing around it).
const COLOUR_BAR_ROOM: f32 = 32.0;

/// The least height the map is drawn at, points, where the panel has less room: below it the
/// 1° cells of θ are under a point each.
const MIN_MAP_HEIGHT: f32 = 140.0;

/// How much of this frame the map may take. While a slider is held, coarse maps only,
/// [`crate::clock::HELD_WORK_MS`] a frame: the map shown stays the last whole one (said to be of
/// an earlier state) until the next is done, so a dragged frame costs at most that. Otherwise
/// refine for `REFINE_MS` a frame or the frame's usual background budget, whichever is more:
/// the whole 1° map (64 800 evaluations, ~19 ms in wasm) in one or two frames even where frames
/// are slow (a software-rendered display, where a frame is ~200 ms and every extra frame costs
/// that much), while a frame that refines still stays above 30 frames/s.
fn pace(ui: &egui::Ui, ctx: &LabCtx<'_>) -> Pace<'static> {
    let clock: &'static dyn Fn() -> f64 = &crate::clock::now_ms;
    if ui.input(|i| i.pointer.any_down()) {
        Pace::Held {
            budget_ms: crate::clock::HELD_WORK_MS,
            clock,
        }
    } else {
        Pace::Free {
            budget_ms: ctx.work_budget_ms.max(REFINE_MS),
            clock,
        }
    }
}

/// The line under the map: the 1° map's figures; or that it is refining; or, while it catches
/// up with a dragged slider, which state the map shown is of (`behind`).
fn summary_text(
    summary: Option<MapSummary>,
    behind: Option<&Params>,
    cell: usize,
    lang: Lang,
) -> String {
    if let Some(shown) = behind {
        return lang.fill(
            "Catching up with the sliders: the map shown is of an earlier setting (φ {}°, ν {}°; \
             {}° cells)",
            &[
                &format!("{:.1}", shown.phi),
                &format!("{:.1}", shown.dip),
                &cell,
            ],
        );
    }
    match summary {
        Some(s) => lang.fill(
            "1° cells at the current φ and ν: worst |α error| {}, rms {}, {} undefined cells \
             (hatched)",
            &[
                &s.worst_abs_alpha
                    .map_or("—".to_owned(), |w| format!("{w:.4}°")),
                &s.rms_alpha.map_or("—".to_owned(), |r| format!("{r:.4}°")),
                &s.undefined_cells,
            ],
        ),
        None => lang.fill("Refining… ({}° cells shown)", &[&cell]),
    }
}

/// A horizontal colour bar under the map, with its ends in degrees (at the body size: they
/// are numbers to read).
fn colour_bar(ui: &mut egui::Ui, (lo, hi): (f64, f64), log: bool, lang: Lang) {
    ui.horizontal(|ui| {
        ui.label(RichText::new(if log {
            format!("{}°", bar_end(lo))
        } else {
            "0°".to_owned()
        }));
        let (rect, _) = ui.allocate_exact_size(egui::vec2(180.0, 12.0), egui::Sense::hover());
        let painter = ui.painter_at(rect);
        let steps = 60;
        for i in 0..steps {
            #[allow(clippy::cast_precision_loss)]
            let (a, b) = (i as f32 / steps as f32, (i + 1) as f32 / steps as f32);
            let r = egui::Rect::from_x_y_ranges(
                rect.lerp_inside(egui::vec2(a, 0.0)).x..=rect.lerp_inside(egui::vec2(b, 0.0)).x,
                rect.y_range(),
            );
            painter.rect_filled(r, 0.0, colour_at(f64::from(a)));
        }
        ui.label(RichText::new(if log {
            lang.fill("{}° |α error| (log)", &[&bar_end(hi)])
        } else {
            lang.fill("{}° |α error|", &[&bar_end(hi)])
        }));
    });
}

/// An end of the colour bar: three decimals, or the exponent form below a thousandth, so that
/// both ends of an exact method's map read as numbers (it read "1.0e-16° … 0.000°").
fn bar_end(x: f64) -> String {
    if x >= 1e-3 {
        format!("{x:.3}")
    } else {
        format!("{x:.1e}")
    }
}

/// What the cell under the pointer holds (or how to find out).
fn hover_text(
    hovered: Option<PlotPoint>,
    (cells, cols, cell): (&[Option<f64>], usize, usize),
    [w, h]: [f64; 2],
    lang: crate::i18n::Lang,
) -> String {
    match hovered {
        Some(p) if (0.0..w).contains(&p.x) && (0.0..h).contains(&p.y) => {
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // in range
            let (x, y) = ((p.x as usize) / cell, (p.y as usize) / cell);
            #[allow(clippy::cast_precision_loss)]
            let centre = |i: usize| (i * cell) as f64 + cell as f64 / 2.0;
            let (a, t) = (format!("{:.1}", centre(x)), format!("{:.1}", centre(y)));
            match cells.get(y * cols + x).copied().flatten() {
                Some(e) => lang.fill("α {}°, θ {}°: α error {}°", &[&a, &t, &format!("{e:+.4}")]),
                None => lang.fill("α {}°, θ {}°: α undefined here", &[&a, &t]),
            }
        }
        _ => lang.tr("Hover the map for a cell's value.").to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::{bar_end, scale};

    /// The colour bar's ends, for an exact method's map of rounding (|α error| ~1e-13°): both
    /// read as numbers, the top above the bottom (the top read "0.000°").
    #[test]
    fn the_colour_bar_ends_read_as_numbers_at_any_size() {
        let cells = [Some(1.1e-13), Some(-3e-14), None];
        let (lo, hi) = scale(&cells, true);
        assert_eq!(
            (bar_end(lo), bar_end(hi)),
            ("1.0e-16".into(), "1.0e-12".into())
        );
        let (lo, hi) = scale(&[Some(0.5), Some(2.25)], true);
        assert_eq!(
            (bar_end(lo), bar_end(hi)),
            ("2.3e-4".into(), "2.250".into())
        );
    }
}
