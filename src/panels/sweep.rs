//! The sweep: the error of one quantity against one true angle (α, θ or φ) at the other
//! current angles, one curve per method, worst case and rms in the legend. Computed by
//! [`crate::analysis::sweep_curves`] (the review engine) whenever an input changes.

use eframe::egui::{self, Color32, RichText};
use egui_plot::{Line, Plot, PlotPoints, VLine};
use fluxgate_model::Method;
use fluxgate_review::Quantity;

use crate::analysis::{SweepAxis, SweepCurve, sweep_curves};
use crate::figures::Figure;
use crate::format::{WARN, on_theme};
use crate::i18n::Lang;
use crate::lab_ctx::LabCtx;
use crate::messages::layout_error;
use crate::panels::export_menu::{self, Action};
use crate::params::Params;
use crate::readout::Shown as _;
use crate::state::UiState;
use crate::state::analysis::AnalysisSettings;

/// The four methods' colours (Okabe–Ito: told apart with common colour-vision deficiencies).
pub const METHOD_COLOURS: [Color32; 4] = [
    Color32::from_rgb(0xCC, 0x79, 0xA7),
    Color32::from_rgb(0xE6, 0x9F, 0x00),
    Color32::from_rgb(0x56, 0xB4, 0xE9),
    Color32::from_rgb(0x00, 0x9E, 0x73),
];

/// What the curves were computed for: the parameters, the true angle swept, the quantity.
type SweepKey = (Params, SweepAxis, Quantity);

/// The sweep tab: its last curves, recomputed when an input changes.
#[derive(Clone, Debug, Default)]
pub struct Sweep {
    /// The curves, and what they were computed for.
    pub last: Option<(SweepKey, Vec<SweepCurve>)>,
    /// The plot's y range in the last frame (degrees): what the curves shown are scaled to.
    pub y_range: Option<[f64; 2]>,
    /// Where the plot's data area (inside its axes) was drawn in the last frame (points).
    pub plot_frame: Option<egui::Rect>,
    /// Where the legend was drawn in the last frame (points): under the plot, outside it.
    pub legend: Option<egui::Rect>,
}

impl Sweep {
    /// The sweep's choices, its plot and its Export menu.
    pub fn ui(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let last = &mut self.last;
        let lang = ctx.lang;
        let settings = &mut state.analysis;
        choices(settings, lang, ui);
        let shows = settings.sweep_methods;
        let (axis, quantity) = (settings.axis, settings.quantity());
        let key = (state.params, axis, quantity);
        if last.as_ref().is_none_or(|(k, _)| *k != key) {
            *last = Some((key, sweep_curves(&state.params, axis, quantity)));
        }
        let Some((_, curves)) = last else {
            return;
        };
        let at = match axis {
            SweepAxis::Alpha => state.params.alpha,
            SweepAxis::Theta => state.params.theta,
            SweepAxis::Phi => state.params.phi,
        };
        let items: Vec<(String, Action)> = Method::ALL
            .into_iter()
            .map(|m| {
                (
                    lang.fill("CSV: every angle's error, {} method", &[&lang.tr(m.name())]),
                    Action::Sweep(m),
                )
            })
            .collect();
        let top = ui.cursor().min;
        // The legend is its own row under the plot, never over the curves (inside the plot it
        // covered half of a small one); the plot leaves it the room it took last frame.
        let names: Vec<Option<String>> = curves
            .iter()
            .zip(shows)
            .map(|(curve, shown)| shown.then(|| legend_name(curve, lang)))
            .collect();
        let legend_height = self.legend.map_or(20.0, |r| r.height());
        let height = (ui.available_height() - 60.0 - legend_height).clamp(160.0, 520.0);
        let plot = Plot::new("sweep plot")
            .height(height)
            .custom_x_axes(vec![super::axes::x_axis()])
            .custom_y_axes(vec![super::axes::y_axis()])
            .x_grid_spacer(super::axes::grid(6.0))
            .y_grid_spacer(super::axes::grid(4.0))
            .x_axis_label(lang.tr(axis.label()))
            .y_axis_label(lang.fill("{} error (°)", &[&quantity.symbol()]))
            .include_x(0.0)
            .include_x(if axis == SweepAxis::Theta {
                180.0
            } else {
                360.0
            })
            .include_y(0.0)
            .include_y(super::axes::MIN_ERROR_SPAN_DEG)
            .show(ui, |plot| {
                for ((curve, colour), name) in curves.iter().zip(METHOD_COLOURS).zip(&names) {
                    let Some(name) = name else {
                        continue;
                    };
                    for run in &curve.runs {
                        plot.line(
                            Line::new(name.clone(), PlotPoints::from(run.clone()))
                                .color(colour)
                                .width(2.0),
                        );
                    }
                }
                plot.vline(VLine::new("", at).color(Color32::GRAY));
            });
        let bounds = plot.transform.bounds();
        self.y_range = Some([bounds.min()[1], bounds.max()[1]]);
        self.plot_frame = Some(*plot.transform.frame());
        self.legend = Some(legend(ui, &names));
        for curve in curves {
            if let Some(why) = &curve.unusable {
                let text = format!(
                    "{}: {}",
                    lang.tr(curve.method.name()),
                    layout_error(lang, why)
                );
                ui.label(RichText::new(text).color(on_theme(WARN, ui)));
            }
        }
        let note = ui.label(
            RichText::new(lang.tr(
                "Error = recovered − true. Gaps: the angle is undefined there (vertical, pole). \
             Readings from the layout as built; each method recovers with the believed one.",
            ))
            .small()
            .weak(),
        );
        // The whole figure: the plot with its axes and their labels, the legend, and the note
        // under it (the picture ended just past the legend, cutting the note's first line).
        let drawn = egui::Rect::from_min_max(
            top,
            egui::pos2(
                plot.response.rect.right().max(note.rect.right()),
                note.rect.bottom(),
            ),
        );
        ctx.figure_drawn(ui, Figure::Sweep, drawn);
        export_menu::ui(ctx, ui, Figure::Sweep, &items);
    }
}

/// What is swept (the quantity, against which angle) and which methods' curves are drawn.
fn choices(settings: &mut AnalysisSettings, lang: Lang, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        ui.label(lang.tr("Error of"));
        for q in Quantity::ALL {
            ui.selectable_value(&mut settings.quantity, q, q.symbol());
        }
        ui.label(lang.tr("against"));
        for axis in SweepAxis::ALL {
            ui.selectable_value(&mut settings.axis, axis, lang.tr(axis.label()));
        }
    });
    // Which curves are drawn, kept in the state (and the address): the plot is scaled to
    // them, so the methods that matter are not flattened by one that does not.
    let before = settings.sweep_methods;
    ui.horizontal_wrapped(|ui| {
        ui.label(lang.tr("Show"));
        for ((method, shown), colour) in Method::ALL
            .into_iter()
            .zip(&mut settings.sweep_methods)
            .zip(METHOD_COLOURS)
        {
            let text = RichText::new(lang.tr(method.name())).color(on_theme(colour, ui));
            let hint = if method == Method::Orthogonal {
                lang.tr(
                    "The orthogonal method ignores the tilt: on a tilted layout its error \
                     (tens of degrees) sets the plot's scale and flattens the others",
                )
            } else {
                lang.tr("Draw this method's curve; the plot is scaled to the curves drawn")
            };
            ui.checkbox(shown, text).on_hover_text(hint);
        }
    });
    if !settings.sweep_methods.contains(&true) {
        settings.sweep_methods = before; // the last curve stays
    }
}

/// A curve's name in the legend: its method, worst |error| and rms.
fn legend_name(curve: &SweepCurve, lang: Lang) -> String {
    let method = lang.tr(curve.method.name());
    match (curve.worst, curve.rms) {
        (Some(w), Some(r)) => lang.fill("{}: worst {}, rms {}", &[&method, &short(w), &short(r)]),
        _ => lang.fill("{}: undefined", &[&method]),
    }
}

/// The legend as a row of its own: each drawn curve's colour and name.
fn legend(ui: &mut egui::Ui, names: &[Option<String>]) -> egui::Rect {
    super::legend::row(
        ui,
        names
            .iter()
            .zip(METHOD_COLOURS)
            .filter_map(|(name, colour)| Some((name.as_deref()?, colour))),
    )
}

/// An error in degrees, short: three significant figures.
fn short(deg: f64) -> String {
    if deg < 1e-9 {
        "0°".to_owned()
    } else if deg < 1e-3 {
        format!("{deg:.1e}°")
    } else {
        format!("{deg:.3}°")
    }
}
