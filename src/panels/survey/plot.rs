//! The Survey tab's plot: one delta (d_btotal, d_dip or d_gtotal) against the station's
//! number or a passthrough column (such as depth), the limits drawn as a band around zero;
//! passing stations in one colour, failing in another; a point clicked is the station
//! selected.

use eframe::egui::{self, Color32};
use egui_plot::{Plot, PlotPoints, Points, Polygon};

use super::Survey;
use crate::format::{BAD, GOOD, on_theme};
use crate::i18n::{Lang, tx};
use crate::survey::{SurveyRead, Verdict};

/// The quantities plotted: their labels (with units) and index into a row's deltas.
const QUANTITIES: [(&str, usize); 3] = [
    (tx("ΔB, total field (nT)"), 1),
    (tx("Δν, dip (°)"), 2),
    (tx("Δg, total gravity (mg)"), 0),
];

/// The most points drawn (every n-th station beyond it).
const MAX_POINTS: usize = 20_000;

/// The points of quantity `slot` (an index into a row's deltas) against the station's number
/// or passthrough column `against`, with their rows: every n-th row beyond [`MAX_POINTS`],
/// none where undefined.
fn points(read: &SurveyRead, slot: usize, against: Option<usize>) -> Vec<(usize, [f64; 2])> {
    let step = read.rows.len().div_ceil(MAX_POINTS).max(1);
    let mut at = Vec::new();
    for (i, row) in read.rows.iter().enumerate().step_by(step) {
        let Some(y) = row.deltas[slot].filter(|y| y.is_finite()) else {
            continue;
        };
        let x = match against {
            None => (i + 1) as f64,
            Some(k) => match read
                .passthrough(i)
                .get(k)
                .and_then(|f| f.parse::<f64>().ok())
            {
                Some(x) if x.is_finite() => x,
                _ => continue,
            },
        };
        at.push((i, [x, y]));
    }
    at
}

/// The plot and its choices; returns the station clicked.
pub fn ui(survey: &mut Survey, ui: &mut egui::Ui, lang: Lang) -> Option<usize> {
    let read = survey.survey()?;
    let names: Vec<String> = read
        .passthrough_names()
        .iter()
        .map(|n| (*n).to_owned())
        .collect();
    let (mut quantity, mut against) = survey.plot_of;
    ui.horizontal_wrapped(|ui| {
        ui.label(lang.tr("Plot"));
        for (k, (label, _)) in QUANTITIES.iter().enumerate() {
            ui.selectable_value(&mut quantity, k, lang.tr(label));
        }
        ui.label(lang.tr("against"));
        ui.selectable_value(&mut against, None, lang.tr("station number"));
        for (k, name) in names.iter().enumerate() {
            ui.selectable_value(&mut against, Some(k), name.as_str());
        }
    });
    let (label, slot) = QUANTITIES[quantity.min(2)];
    let limits = read.setup.limits;
    let limit = [limits.gtotal_mg, limits.btotal_nt, limits.dip_deg][slot];
    let at = points(read, slot, against);
    let of = |fails: bool| -> Vec<[f64; 2]> {
        at.iter()
            .filter(|(i, _)| (read.rows[*i].verdict == Verdict::Fail) == fails)
            .map(|(_, p)| *p)
            .collect()
    };
    let (pass, fail) = (of(false), of(true));
    let (lo, hi) = at
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, p)| {
            (lo.min(p[0]), hi.max(p[0]))
        });
    let x_label = against.map_or_else(
        || lang.tr("station number").to_owned(),
        |k| names[k].clone(),
    );
    let (good, bad) = (on_theme(GOOD, ui), on_theme(BAD, ui));
    let ring = ui.visuals().text_color();
    let selected = survey
        .selected
        .and_then(|s| at.iter().find(|(i, _)| *i == s).map(|(_, p)| *p));
    let response = Plot::new("survey plot")
        .height(200.0)
        .custom_x_axes(vec![crate::panels::axes::x_axis()])
        .custom_y_axes(vec![crate::panels::axes::y_axis()])
        .x_grid_spacer(crate::panels::axes::grid(6.0))
        .y_grid_spacer(crate::panels::axes::grid(4.0))
        .x_axis_label(x_label)
        .y_axis_label(lang.tr(label))
        .include_y(limit * 1.2)
        .include_y(-limit * 1.2)
        .show(ui, |plot| {
            if lo.is_finite() && hi.is_finite() {
                let band = vec![[lo, -limit], [hi, -limit], [hi, limit], [lo, limit]];
                plot.polygon(
                    Polygon::new(lang.tr("limits"), PlotPoints::from(band))
                        .fill_color(Color32::from_rgba_unmultiplied(128, 128, 128, 40))
                        .stroke(egui::Stroke::new(1.0, Color32::GRAY)),
                );
            }
            plot.points(Points::new(lang.tr("pass"), pass).radius(3.0).color(good));
            plot.points(Points::new(lang.tr("fail"), fail).radius(3.5).color(bad));
            if let Some(p) = selected {
                plot.points(
                    Points::new(lang.tr("selected"), vec![p])
                        .radius(6.0)
                        .filled(false)
                        .color(ring),
                );
            }
        });
    survey.plot_of = (quantity, against);
    if !response.response.clicked() {
        return None;
    }
    let pointer = response.response.interact_pointer_pos()?;
    let t = &response.transform;
    at.iter()
        .map(|(i, p)| {
            (
                *i,
                t.position_from_point(&egui_plot::PlotPoint::new(p[0], p[1]))
                    .distance(pointer),
            )
        })
        .filter(|(_, d)| *d < 12.0)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}
