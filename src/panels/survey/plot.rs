//! The Survey tab's plots: the three deltas (d_btotal, d_dip, d_gtotal) stacked, each against
//! the station's number or a passthrough column (such as depth) on one linked x axis, the
//! limits drawn as a band around zero (each station's own, where they come from the tool's
//! budget); passing stations in one colour, failing in another; a point clicked is the
//! station selected.

use eframe::egui::{self, Color32};
use egui_plot::{FilledArea, Plot, Points};

use super::Survey;
use crate::format::{BAD, GOOD, on_theme};
use crate::i18n::{Lang, tx};
use crate::survey::{SurveyRead, Verdict};

/// The quantities plotted, top to bottom: their axis labels (with units; short, to fit along
/// a plot's height) and index into a row's deltas and limits.
pub const QUANTITIES: [(&str, usize); 3] =
    [(tx("ΔB (nT)"), 1), (tx("Δν (°)"), 2), (tx("Δg (mg)"), 0)];

/// The most points drawn (every n-th station beyond it).
const MAX_POINTS: usize = 20_000;

/// Each plot's height, points.
const HEIGHT: f32 = 150.0;

/// A point of a plot: its row, where it is, and the station's limit there (if it has one).
#[derive(Clone, Copy, Debug)]
struct At {
    row: usize,
    xy: [f64; 2],
    limit: Option<f64>,
}

/// The x of row `i`: its number, or passthrough column `against` read as a number.
fn x_of(read: &SurveyRead, i: usize, against: Option<usize>) -> Option<f64> {
    match against {
        None => Some((i + 1) as f64),
        Some(k) => read
            .passthrough(i)
            .get(k)
            .and_then(|f| f.parse::<f64>().ok())
            .filter(|x| x.is_finite()),
    }
}

/// The points of quantity `slot` (an index into a row's deltas) against the station's number
/// or passthrough column `against`: every n-th row beyond [`MAX_POINTS`], none where
/// undefined.
fn points(read: &SurveyRead, slot: usize, against: Option<usize>) -> Vec<At> {
    let step = read.rows.len().div_ceil(MAX_POINTS).max(1);
    let mut at = Vec::new();
    for (i, row) in read.rows.iter().enumerate().step_by(step) {
        let Some(y) = row.deltas[slot].filter(|y| y.is_finite()) else {
            continue;
        };
        let Some(x) = x_of(read, i, against) else {
            continue;
        };
        let limit = row
            .limits
            .map(|l| [l.gtotal_mg, l.btotal_nt, l.dip_deg][slot])
            .filter(|l| l.is_finite());
        at.push(At {
            row: i,
            xy: [x, y],
            limit,
        });
    }
    at
}

/// The band of the limits: x, −limit, +limit along x (sorted), from the stations' own limits;
/// a flat band over the points' x when every station has the same.
fn band(at: &[At]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut edge: Vec<(f64, f64)> = at
        .iter()
        .filter_map(|a| Some((a.xy[0], a.limit?)))
        .collect();
    edge.sort_by(|a, b| a.0.total_cmp(&b.0));
    if let (Some(first), Some(last)) = (edge.first().copied(), edge.last().copied())
        && edge
            .iter()
            .all(|e| (e.1 - first.1).abs() <= 1e-12 * first.1.abs())
    {
        edge = vec![first, (last.0, first.1)];
    }
    let xs = edge.iter().map(|e| e.0).collect();
    let lo = edge.iter().map(|e| -e.1).collect();
    let hi = edge.iter().map(|e| e.1).collect();
    (xs, lo, hi)
}

/// The x range a plot must show for the points `at`: theirs, or 1 either side of a lone x.
/// egui_plot widens a range of no width by as much as the y range is tall: one station's ΔB of
/// 30 000 nT put station 1 alone in an axis from −15 000 to 15 000, and each of the three plots
/// in another range.
fn x_room(at: &[At]) -> Option<[f64; 2]> {
    let (lo, hi) = at
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), a| {
            (lo.min(a.xy[0]), hi.max(a.xy[0]))
        });
    if lo > hi {
        None
    } else if hi > lo {
        Some([lo, hi])
    } else {
        Some([lo - 1.0, hi + 1.0])
    }
}

/// The plots and their x axis's choice; returns the station clicked.
pub fn ui(survey: &mut Survey, ui: &mut egui::Ui, lang: Lang) -> Option<usize> {
    let read = survey.survey()?;
    let names: Vec<String> = read
        .passthrough_names()
        .iter()
        .map(|n| (*n).to_owned())
        .collect();
    let mut against = survey.plot_against;
    ui.horizontal_wrapped(|ui| {
        ui.label(lang.tr("Plot the deltas against"));
        ui.selectable_value(&mut against, None, lang.tr("station number"));
        for (k, name) in names.iter().enumerate() {
            ui.selectable_value(&mut against, Some(k), name.as_str());
        }
    });
    let x_label = against.map_or_else(
        || lang.tr("station number").to_owned(),
        |k| names.get(k).cloned().unwrap_or_default(),
    );
    let mut clicked = None;
    let link = egui::Id::unique("survey plots x");
    for (n, (label, slot)) in QUANTITIES.iter().enumerate() {
        let hit = one(
            survey,
            ui,
            lang,
            (label, *slot),
            against,
            link,
            n == 2,
            &x_label,
        );
        clicked = clicked.or(hit);
    }
    survey.plot_against = against;
    clicked
}

/// One delta's plot; the x axis's label on the last. Returns the station clicked.
#[allow(clippy::too_many_arguments)] // one plot of three, each says what it is
fn one(
    survey: &Survey,
    ui: &mut egui::Ui,
    lang: Lang,
    (label, slot): (&'static str, usize),
    against: Option<usize>,
    link: egui::Id,
    last: bool,
    x_label: &str,
) -> Option<usize> {
    let read = survey.survey()?;
    let at = points(read, slot, against);
    let of = |fails: bool| -> Vec<[f64; 2]> {
        at.iter()
            .filter(|a| (read.rows[a.row].verdict == Verdict::Fail) == fails)
            .map(|a| a.xy)
            .collect()
    };
    let (pass, fail) = (of(false), of(true));
    let (xs, lo, hi) = band(&at);
    let widest = hi.iter().copied().fold(0.0_f64, f64::max);
    let (good, bad) = (on_theme(GOOD, ui), on_theme(BAD, ui));
    let ring = ui.visuals().text_color();
    let selected = survey
        .selected
        .and_then(|s| at.iter().find(|a| a.row == s).map(|a| a.xy));
    let mut plot = Plot::new(("survey plot", slot))
        .id(plot_id(slot))
        .height(HEIGHT)
        .link_axis(link, [true, false])
        .link_cursor(link, [true, false])
        .custom_x_axes(vec![crate::panels::axes::x_axis()])
        .custom_y_axes(vec![crate::panels::axes::y_axis()])
        .x_grid_spacer(crate::panels::axes::grid(6.0))
        // About five intervals: on 150 points at least two labelled ticks besides 0.
        .y_grid_spacer(crate::panels::axes::grid(5.0))
        .y_axis_label(lang.tr(label))
        .include_y(widest * 1.2)
        .include_y(-widest * 1.2);
    if last {
        plot = plot.x_axis_label(x_label.to_owned());
    }
    if let Some([lo, hi]) = x_room(&at) {
        plot = plot.include_x(lo).include_x(hi);
    }
    let response = plot.show(ui, |plot| {
        if xs.len() >= 2 {
            plot.add(
                FilledArea::new(lang.tr("limits"), &xs, &lo, &hi)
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
    if !response.response.clicked() {
        return None;
    }
    let pointer = response.response.interact_pointer_pos()?;
    let t = &response.transform;
    at.iter()
        .map(|a| {
            let p = egui_plot::PlotPoint::new(a.xy[0], a.xy[1]);
            (a.row, t.position_from_point(&p).distance(pointer))
        })
        .filter(|(_, d)| *d < 12.0)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}

/// The id of the plot of quantity `slot` (an index into a row's deltas): its
/// [`egui_plot::PlotMemory`] holds where it was drawn, for tests to click a station's point.
#[must_use]
pub fn plot_id(slot: usize) -> egui::Id {
    egui::Id::unique(("survey plot", slot))
}

#[cfg(test)]
mod tests {
    use super::{At, x_room};

    #[test]
    fn a_lone_station_gets_room_around_it_and_more_get_their_own_range() {
        let at = |xs: &[f64]| -> Vec<At> {
            xs.iter()
                .map(|&x| At {
                    row: 0,
                    xy: [x, 30_000.0],
                    limit: None,
                })
                .collect()
        };
        assert_eq!(x_room(&at(&[])), None);
        assert_eq!(x_room(&at(&[1.0])), Some([0.0, 2.0]));
        assert_eq!(x_room(&at(&[1500.0, 1500.0])), Some([1499.0, 1501.0]));
        assert_eq!(x_room(&at(&[3.0, 1.0, 2.0])), Some([1.0, 3.0]));
    }
}
