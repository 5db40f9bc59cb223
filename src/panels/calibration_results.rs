//! A fit's results on the calibration tab: each term against the believed layout and the
//! build (when the build is known: simulated stations) with its 1σ, the residual per station,
//! and the correlations of the fitted terms as a heat map, the pairs the stations cannot
//! separate named.

use eframe::egui::{self, Color32, RichText, Sense};
use egui_plot::{Bar, BarChart, Plot};
use fluxgate_model::Layout;
use fluxgate_review::calibrate::{Calibration, FitKey, Mode, NOT_SEPARABLE};

use crate::calibration_run::{is_angle, symbol};
use crate::i18n::Lang;
use crate::panels::axes;

/// The results; returns where they were drawn, all of them (the figure: the headline, the
/// table of terms, the residuals, the correlations and the pairs named).
pub fn ui(ui: &mut egui::Ui, lang: Lang, fit: &Calibration, built: Option<&Layout>) -> egui::Rect {
    let top = ui.cursor().min;
    ui.label(lang.fill(
        "{} stations, {} iterations; residual rms {}",
        &[
            &fit.station_rms.len(),
            &fit.iterations,
            &format!("{:.2e}", fit.residual_rms),
        ],
    ));
    if !fit.converged {
        ui.label(lang.tr("The fit stopped at the iteration limit before converging."));
    }
    table(ui, lang, fit, built);
    let plot = residuals(ui, lang, fit);
    ui.label(RichText::new(lang.tr("Correlations of the fitted terms")).strong());
    let map = heat_map(ui, lang, fit);
    for (a, b, r) in fit.correlations.iter().take(3) {
        let mut text = lang.fill(
            "correlation {} ~ {}: {}",
            &[&symbol(*a), &symbol(*b), &format!("{r:+.2}")],
        );
        if r.abs() > NOT_SEPARABLE {
            text.push_str(lang.tr(" — not separable with these stations"));
        }
        ui.label(text);
    }
    let drawn = ui.min_rect();
    plot.union(map).union(egui::Rect::from_min_max(
        top,
        egui::pos2(drawn.right(), drawn.bottom()),
    ))
}

/// A value in its unit: degrees for an angle, six decimals for a channel term; a dash for a
/// number that is not finite (never "NaN").
fn value_text(angle: bool, v: f64) -> String {
    if !v.is_finite() {
        "—".to_owned()
    } else if angle {
        format!("{v:+.4}°")
    } else {
        format!("{v:+.6}")
    }
}

/// The terms' table: wider than the panel (a narrow window, the as-built column, Russian), it
/// scrolls sideways instead of losing its last columns past the panel's edge.
fn table(ui: &mut egui::Ui, lang: Lang, fit: &Calibration, built: Option<&Layout>) {
    // Whether the table was wider than the panel at the last frame: then the scroll bar shows,
    // floating over the content, and the last row needs room under it.
    let wider_id = egui::Id::unique("calibration fit wider");
    let wider = ui.data(|d| d.get_temp::<bool>(wider_id)).unwrap_or(false);
    let out = egui::ScrollArea::horizontal()
        .id_salt("calibration fit scroll")
        .show(ui, |ui| {
            grid(ui, lang, fit, built);
            if wider {
                ui.add_space(super::scroll_bar_room(ui));
            }
        });
    let now_wider = out.content_size.x > out.inner_rect.width() + 0.5;
    if now_wider != wider {
        ui.data_mut(|d| d.insert_temp(wider_id, now_wider));
        ui.ctx().request_repaint();
    }
}

fn grid(ui: &mut egui::Ui, lang: Lang, fit: &Calibration, built: Option<&Layout>) {
    egui::Grid::new("calibration fit")
        .striped(true)
        .show(ui, |ui| {
            let mut heads = vec![
                lang.tr("term"),
                lang.tr("believed when fitted"),
                lang.tr("fitted"),
                "1σ",
            ];
            if built.is_some() {
                heads.push(lang.tr("as built"));
            }
            for h in heads {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            for p in &fit.parameters {
                ui.label(symbol(p.key));
                let mut values = vec![p.nominal, p.estimate, p.sigma];
                if let Some(built) = built {
                    values.push(p.key.value(built));
                }
                for v in values {
                    ui.monospace(value_text(is_angle(p.key), v));
                }
                ui.end_row();
            }
            if let (Mode::Field, Some(dip)) = (fit.mode, fit.dip) {
                ui.label("ν");
                for v in [dip.start, dip.estimate, dip.sigma] {
                    ui.monospace(value_text(true, v));
                }
                ui.end_row();
            }
        });
}

fn residuals(ui: &mut egui::Ui, lang: Lang, fit: &Calibration) -> egui::Rect {
    let largest = fit
        .station_rms
        .iter()
        .copied()
        .filter(|r| r.is_finite())
        .fold(0.0, f64::max);
    let power = power_of_ten(largest);
    // The bars are drawn in units of 10^power: egui_plot draws no grid (and no ticks) for
    // steps below f64::EPSILON, as a noise-free fit's 1e-17 would need.
    let unit = 10f64.powi(power);
    let bars: Vec<Bar> = fit
        .station_rms
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let x = (i + 1) as f64;
            let bar = Bar::new(x, *r / unit);
            if fit.outliers.contains(&i) {
                bar.fill(Color32::from_rgb(220, 80, 60))
            } else {
                bar
            }
        })
        .collect();
    let y_label = if power == 0 {
        lang.tr("residual").to_owned()
    } else {
        lang.fill("residual (×1e{})", &[&power])
    };
    let plot = Plot::new("calibration residuals")
        .height(140.0)
        .x_axis_label(lang.tr("station"))
        .custom_y_axes(vec![
            axes::y_axis()
                .label(y_label)
                .formatter(|mark, _| tick(mark.value, mark.step_size)),
        ])
        .y_grid_spacer(axes::grid(4.0))
        .include_y(0.0)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .show(ui, |plot| plot.bar_chart(BarChart::new("residuals", bars)));
    let mut rect = plot.response.rect.union(
        ui.label(
            lang.tr("The residual rms of each station, in units of the fields (|G| = |M| = 1)."),
        )
        .rect,
    );
    if !fit.outliers.is_empty() {
        let stations: Vec<String> = fit.outliers.iter().map(|i| (i + 1).to_string()).collect();
        rect = rect.union(
            ui.label(lang.fill(
                "stations off the fit by more than 3σ: {}",
                &[&stations.join(", ")],
            ))
            .rect,
        );
    }
    rect
}

/// The power of ten the residual axis counts in: that of the largest residual, or 0 (plain
/// numbers) when the residuals are within 0.01–100 or there are none.
#[must_use]
pub fn power_of_ten(largest: f64) -> i32 {
    if !largest.is_finite() || largest <= 0.0 || (0.01..100.0).contains(&largest) {
        return 0;
    }
    #[allow(clippy::cast_possible_truncation)] // |log10| of a finite f64 is below 400
    let power = largest.log10().floor() as i32;
    power
}

/// A tick at `value` of an axis whose ticks are `step` apart: as many decimals as the step
/// needs, so that neighbouring ticks differ (never all "0.00").
#[must_use]
pub fn tick(value: f64, step: f64) -> String {
    let step = step.abs();
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped to 0..=6
    let decimals = if step > 0.0 && step.is_finite() {
        (-step.log10().floor()).clamp(0.0, 6.0) as usize
    } else {
        0
    };
    crate::format::fixed(value, decimals)
}

/// The correlation of `a` and `b` in the fit (1 on the diagonal).
#[must_use]
pub fn correlation(fit: &Calibration, a: FitKey, b: FitKey) -> f64 {
    if a == b {
        return 1.0;
    }
    fit.correlations
        .iter()
        .find(|(x, y, _)| (*x == a && *y == b) || (*x == b && *y == a))
        .map_or(0.0, |c| c.2)
}

/// The colour of a correlation: red for +1, blue for −1, the background for 0.
#[must_use]
pub fn correlation_colour(r: f64, background: Color32) -> Color32 {
    let towards = if r >= 0.0 {
        Color32::from_rgb(215, 60, 50)
    } else {
        Color32::from_rgb(50, 100, 215)
    };
    #[allow(clippy::cast_possible_truncation)] // |r| ≤ 1
    let t = r.abs().min(1.0) as f32;
    background.lerp_to_gamma(towards, t)
}

/// The matrix of correlations: a cell per pair, its colour the correlation, the value on
/// hover; the symbols along the left and the top.
fn heat_map(ui: &mut egui::Ui, lang: Lang, fit: &Calibration) -> egui::Rect {
    let keys: Vec<FitKey> = fit.parameters.iter().map(|p| p.key).collect();
    let n = keys.len();
    let label = egui::vec2(40.0, 30.0);
    #[allow(clippy::cast_precision_loss)] // at most 18 terms
    let cell = ((ui.available_width() - label.x) / n.max(1) as f32).clamp(12.0, 24.0);
    #[allow(clippy::cast_precision_loss)]
    let side = cell * n as f32;
    let (rect, response) = ui.allocate_exact_size(label + egui::vec2(side, side), Sense::hover());
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    let background = visuals.extreme_bg_color;
    let text = visuals.text_color();
    let font = egui::FontId::proportional(10.0);
    let origin = rect.min + label;
    #[allow(clippy::cast_precision_loss)]
    let at = |i: usize| i as f32 * cell;
    for (i, a) in keys.iter().enumerate() {
        painter.text(
            egui::pos2(origin.x - 4.0, origin.y + at(i) + cell / 2.0),
            egui::Align2::RIGHT_CENTER,
            symbol(*a),
            font.clone(),
            text,
        );
        // Along the top, every other symbol raised a line so that neighbours do not touch.
        let raised = if i % 2 == 1 { 13.0 } else { 0.0 };
        painter.text(
            egui::pos2(origin.x + at(i) + cell / 2.0, origin.y - 3.0 - raised),
            egui::Align2::CENTER_BOTTOM,
            symbol(*a),
            font.clone(),
            text,
        );
        for (j, b) in keys.iter().enumerate() {
            let r = correlation(fit, *a, *b);
            let cell_rect = egui::Rect::from_min_size(
                origin + egui::vec2(at(j), at(i)),
                egui::vec2(cell - 1.0, cell - 1.0),
            );
            painter.rect_filled(cell_rect, 1.0, correlation_colour(r, background));
            if i != j && r.abs() > NOT_SEPARABLE {
                painter.rect_stroke(
                    cell_rect,
                    1.0,
                    egui::Stroke::new(1.5, text),
                    egui::StrokeKind::Inside,
                );
            }
        }
    }
    let drawn = response.rect;
    if let Some(pos) = response.hover_pos() {
        let d = pos - origin;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // checked ≥ 0
        let (i, j) = ((d.y / cell) as usize, (d.x / cell) as usize);
        if d.x >= 0.0 && d.y >= 0.0 && i < n && j < n {
            let r = correlation(fit, keys[i], keys[j]);
            response.on_hover_text_at_pointer(lang.fill(
                "correlation {} ~ {}: {}",
                &[&symbol(keys[i]), &symbol(keys[j]), &format!("{r:+.3}")],
            ));
        }
    }
    drawn
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // the numbers are looked up, not computed: exactly
mod tests {
    use super::*;
    use fluxgate_model::{ChannelKey, LayoutKey};

    #[test]
    fn the_heat_map_reads_each_pair_both_ways_and_colours_by_sign() {
        let (a, b, c) = (
            FitKey::Layout(LayoutKey::DeltaX),
            FitKey::Channel(ChannelKey::BiasX),
            FitKey::Channel(ChannelKey::ScaleZ),
        );
        let fit = Calibration {
            mode: Mode::Stand,
            dip: None,
            azimuths: Vec::new(),
            layout: Layout::ORTHOGONAL,
            parameters: Vec::new(),
            iterations: 1,
            converged: true,
            residual_rms: 0.0,
            channel_rms: Vec::new(),
            station_rms: Vec::new(),
            correlations: vec![(a, b, 0.95), (b, c, -0.4)],
            outliers: Vec::new(),
            noise: Vec::new(),
        };
        assert_eq!(correlation(&fit, a, b), 0.95);
        assert_eq!(correlation(&fit, b, a), 0.95, "symmetric");
        assert_eq!(correlation(&fit, c, b), -0.4);
        assert_eq!(correlation(&fit, a, a), 1.0, "the diagonal");
        assert_eq!(correlation(&fit, a, c), 0.0, "a pair not listed");
        let background = Color32::from_gray(20);
        assert_eq!(correlation_colour(0.0, background), background);
        assert_eq!(value_text(true, f64::NAN), "—", "never NaN");
        assert_eq!(value_text(false, 1.0016), "+1.001600");
        let red = correlation_colour(1.0, background);
        let blue = correlation_colour(-1.0, background);
        assert!(red.r() > red.b() && blue.b() > blue.r(), "{red:?} {blue:?}");
        let half = correlation_colour(0.5, background);
        assert!(half.r() < red.r() && half.r() > background.r(), "{half:?}");
    }
}
