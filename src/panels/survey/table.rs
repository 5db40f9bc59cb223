//! The Survey tab's QC table: one row a station (only the rows in view are laid out, so a
//! million rows scroll as fast as thirty), the passthrough columns, α θ φ, the three deltas
//! (and each station's own limits, where they come from the tool's budget) and the verdict
//! with its mark; a row clicked is the station selected.

use eframe::egui::{self, RichText};
use fluxgate_model::Angle;
use fluxgate_review::qc::Status;

use super::Survey;
use crate::format::{BAD, GOOD, WARN, on_theme};
use crate::i18n::{Lang, tx};
use crate::survey::Verdict;

/// The table; returns the row clicked.
pub fn ui(survey: &Survey, ui: &mut egui::Ui, lang: Lang) -> Option<usize> {
    let read = survey.survey()?;
    let names = read.passthrough_names();
    let own_limits = read.limits_vary();
    let columns = names.len() + 8 + if own_limits { 3 } else { 0 };
    let row_height = ui.text_style_height(&egui::TextStyle::Body) + 4.0;
    let mut clicked = None;
    ui.separator();
    egui::ScrollArea::both()
        .id_salt("survey table")
        .max_height(320.0)
        .auto_shrink([false, true])
        .show_rows(ui, row_height, read.rows.len(), |ui, rows| {
            egui::Grid::new("survey rows")
                .num_columns(columns)
                .striped(true)
                .min_row_height(row_height)
                .show(ui, |ui| {
                    ui.label(RichText::new("#").strong());
                    for name in &names {
                        ui.label(RichText::new(*name).strong());
                    }
                    for head in ["α (°)", "θ (°)", "φ (°)", "Δg (mg)", "ΔB (nT)", "Δν (°)"]
                    {
                        ui.label(RichText::new(head).strong());
                    }
                    if own_limits {
                        for head in [tx("lim Δg (mg)"), tx("lim ΔB (nT)"), tx("lim Δν (°)")] {
                            ui.label(RichText::new(lang.tr(head)).strong())
                                .on_hover_text(lang.tr(
                                    "The station's own limit: 3σ of the Budget tab's tolerance \
                                 at its orientation",
                                ));
                        }
                    }
                    ui.label(RichText::new(lang.tr("QC")).strong());
                    ui.end_row();
                    for i in rows {
                        let fields = read.passthrough(i);
                        let selected = survey.selected == Some(i);
                        if ui
                            .selectable_label(selected, (i + 1).to_string())
                            .on_hover_text(lang.tr("Show this station's readings in the lab"))
                            .clicked()
                        {
                            clicked = Some(i);
                        }
                        for field in &fields {
                            ui.label(field.as_str());
                        }
                        match read.station(i) {
                            Some(Ok(qc)) => {
                                let a = qc.angles;
                                for value in [
                                    a.azimuth.map(Angle::full_turn_degrees),
                                    a.zenith.map(Angle::degrees),
                                    a.visir.map(Angle::full_turn_degrees),
                                ] {
                                    ui.label(shown(value, 2));
                                }
                                ui.label(shown(qc.d_gtotal_mg, 2));
                                ui.label(shown(qc.d_btotal_nt, 0));
                                ui.label(shown(qc.d_dip_deg, 3));
                                if own_limits {
                                    let l = qc.limits;
                                    ui.label(shown(Some(l.gtotal_mg), 2));
                                    ui.label(shown(Some(l.btotal_nt), 0));
                                    ui.label(shown(Some(l.dip_deg), 3));
                                }
                                let reason = match &qc.status {
                                    Status::Undefined(why) => {
                                        crate::messages::undefined_station(lang, why)
                                    }
                                    status => status.reason(),
                                };
                                verdict(ui, lang, Verdict::of(&qc.status), &reason);
                            }
                            Some(Err(why)) => {
                                for _ in 0..if own_limits { 9 } else { 6 } {
                                    ui.label("—");
                                }
                                let why = crate::messages::row_error(lang, why);
                                verdict(ui, lang, Verdict::Undefined, &why);
                            }
                            None => {}
                        }
                        ui.end_row();
                    }
                });
            // Room under the last row for the horizontal scroll bar, which floats over the
            // content: without it the bar covers the last row's lower half, and a click there
            // moves the bar instead of selecting the station.
            ui.add_space(crate::panels::scroll_bar_room(ui));
        });
    clicked
}

/// A number to `decimals`, or a dash where undefined (never NaN).
fn shown(value: Option<f64>, decimals: usize) -> String {
    value
        .filter(|v| v.is_finite())
        .map_or_else(|| "—".to_owned(), |v| crate::format::fixed(v, decimals))
}

/// The verdict, coloured readably on the theme, with `reason`: the failing checks, or why it is
/// undefined (in `lang`).
fn verdict(ui: &mut egui::Ui, lang: Lang, verdict: Verdict, reason: &str) {
    let (word, colour) = match verdict {
        Verdict::Pass => (tx("pass"), GOOD),
        Verdict::Fail => (tx("fail"), BAD),
        Verdict::Undefined => (tx("undefined"), WARN),
    };
    let text = if reason.is_empty() {
        lang.tr(word).to_owned()
    } else {
        format!("{}: {reason}", lang.tr(word))
    };
    ui.label(RichText::new(text).color(on_theme(colour, ui)));
}
