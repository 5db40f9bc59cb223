//! The Compare tab: the design review's candidates side by side. *Pin as candidate* keeps the
//! current drawing and the Budget tab's tolerance under a name; each candidate can be renamed,
//! re-opened as the current layout or removed. Their budgets run a slice per frame with
//! progress ([`ReviewJob`]); then the report's comparison table (the best of each row
//! marked), p95 |Δα| and |Δθ| against θ, and the requirements, each an optional maximum, with
//! every candidate's verdict, value beside limit. *Export → Review report* writes the HTML, the
//! JSON and the candidates' files.

use eframe::egui::{self, RichText};
use egui_plot::{Line, Plot, PlotPoints};
use fluxgate_review::report::{CandidateReport, REQUIREMENT_KEYS, Report};

use crate::format::{BAD, GOOD, WARN, for_theme, grouped, on_theme};
use crate::i18n::Lang;
use crate::lab_ctx::LabCtx;
use crate::notice::{NoticeKind, Said};
use crate::review_job::{ReportState, ReviewJob};
use crate::state::UiState;
use crate::state::candidates::{self, CandidateError, MAX_CANDIDATES};

/// The mark of a row's best value (a glyph the subset fonts have).
pub const BEST: &str = "•";

/// The candidates' colours in the plots, in their order (Okabe–Ito's eight, grey for its
/// black: told apart with common colour-vision deficiencies; darkened on a light theme).
const CANDIDATE_COLOURS: [egui::Color32; MAX_CANDIDATES] = [
    egui::Color32::from_rgb(0xE6, 0x9F, 0x00),
    egui::Color32::from_rgb(0x56, 0xB4, 0xE9),
    egui::Color32::from_rgb(0x00, 0x9E, 0x73),
    egui::Color32::from_rgb(0xCC, 0x79, 0xA7),
    egui::Color32::from_rgb(0xF0, 0xE4, 0x42),
    egui::Color32::from_rgb(0xD5, 0x5E, 0x00),
    egui::Color32::from_rgb(0x00, 0x72, 0xB2),
    egui::Color32::from_rgb(0x99, 0x99, 0x99),
];

/// The width of a candidate's name field, points: about 20 characters.
const NAME_WIDTH: f32 = 140.0;

/// The comparison table's rows: label, requirement key or figure, unit.
const ROWS: [(&str, &str, &str); 8] = [
    ("p95 |Δα|", "p95_abs_alpha", "°"),
    ("p95 |Δθ|", "p95_abs_theta", "°"),
    ("rms Δα", "rms_alpha", "°"),
    ("max |Δα|", "max_abs_alpha", "°"),
    ("bore", "bore_mm", "mm"),
    ("axial extent", "axial_extent_mm", "mm"),
    ("noise gain", "noise_gain", ""),
    ("condition of K", "condition", ""),
];

/// A row's value for a candidate: a requirement's, or the axial extent or the condition.
fn row_value(c: &CandidateReport, key: &str) -> Option<f64> {
    match key {
        "axial_extent_mm" => Some(c.axial_extent_mm),
        "condition" => Some(c.condition),
        _ => c.value(key),
    }
    .filter(|v| v.is_finite())
}

/// `unit` as it follows a number in `lang`: degrees close up, millimetres after a space
/// (`30 mm`, `30 мм`), nothing for a ratio.
fn after_number(lang: Lang, unit: &'static str) -> &'static str {
    match unit {
        "mm" => lang.tr(" mm"),
        other => other,
    }
}

/// A requirement's label and unit.
fn requirement_label(key: &str) -> (&'static str, &'static str) {
    ROWS.iter()
        .find(|(_, k, _)| *k == key)
        .map_or(("", ""), |&(label, _, unit)| (label, unit))
}

/// The Compare tab's own state: the candidates' runs and what is being typed.
#[derive(Default)]
pub struct Compare {
    /// The candidates' budgets.
    pub job: ReviewJob,
    /// The name being typed for the next pin (empty: the next free name).
    pub new_name: String,
    /// The names being typed over the candidates' (by index), until Enter or focus leaves.
    editing: Vec<Option<String>>,
    /// Why the last pin or rename was refused.
    pub problem: Option<CandidateError>,
}

impl Compare {
    /// Pins the current drawing and tolerance as `name` (the next free name when empty),
    /// saying so, or why not, in a notice and under the field; the state is unchanged then.
    pub fn pin(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, name: &str) {
        match pin(state, ctx, name) {
            Ok(()) => {
                self.problem = None;
                self.new_name.clear();
            }
            Err(e) => self.problem = Some(e),
        }
    }

    /// The tab.
    pub fn ui(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        self.job.sync(state);
        if self.job.is_running() {
            self.job.advance(ctx.work_budget_ms, &crate::clock::now_ms);
            ui.ctx().request_repaint();
        }
        self.pin_row(state, ctx, ui);
        if let Some(problem) = &self.problem {
            ui.label(RichText::new(refusal(problem).in_lang(lang)).color(on_theme(WARN, ui)));
        }
        self.candidate_rows(state, ctx, ui);
        if state.candidates.pinned.is_empty() {
            ui.label(
                RichText::new(lang.tr(
                    "Pin the current drawing and the Budget tab's tolerance as a candidate, \
                     change the layout, pin again: the candidates are compared here.",
                ))
                .weak(),
            );
            return;
        }
        common_inputs(state, lang, ui);
        requirements_editor(state, lang, ui);
        let report = match self.job.report(state) {
            ReportState::Empty => return,
            ReportState::Refused(why) => {
                ui.label(
                    RichText::new(crate::messages::report_error(lang, &why))
                        .color(on_theme(WARN, ui)),
                );
                return;
            }
            ReportState::Running { drawn, of } => {
                ui.horizontal_wrapped(|ui| {
                    ui.add(
                        egui::ProgressBar::new(self.job.progress())
                            .desired_width(140.0)
                            .show_percentage(),
                    );
                    ui.label(lang.fill(
                        "the candidates' budgets: trials {} of {}",
                        &[&grouped(drawn), &grouped(of)],
                    ));
                });
                return;
            }
            ReportState::Ready(report) => report,
        };
        egui::ScrollArea::horizontal()
            .id_salt("compare table scroll")
            .show(ui, |ui| {
                comparison_table(&report, lang, ui);
                verdict_table(&report, lang, ui);
            });
        theta_plots(&report, lang, ui);
        ui.menu_button(lang.tr("Export"), |ui| {
            if ui
                .button(lang.tr("Review report (HTML, JSON and the candidates' files)"))
                .clicked()
            {
                ctx.export(crate::export::Action::Review);
                ui.close();
            }
        });
    }

    /// The name of the next candidate and *Pin as candidate*.
    fn pin_row(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        ui.horizontal_wrapped(|ui| {
            let label = ui.label(lang.tr("name"));
            let hint = state.candidates.free_name();
            let field = ui
                .add(
                    egui::TextEdit::singleline(&mut self.new_name)
                        .hint_text(hint)
                        .desired_width(NAME_WIDTH),
                )
                .labelled_by(label.id);
            let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
            let full = state.candidates.pinned.len() >= MAX_CANDIDATES;
            let button = ui
                .button(lang.tr("Pin as candidate"))
                .on_hover_text(lang.tr(
                    "keeps the current drawing (the layout the Budget tab runs, channel terms \
                     and all) and the Budget tab's tolerance under this name",
                ));
            if button.clicked() || entered {
                let name = self.new_name.clone();
                self.pin(state, ctx, &name);
            }
            ui.label(
                RichText::new(lang.fill(
                    "{} of {} candidates",
                    &[&state.candidates.pinned.len(), &MAX_CANDIDATES],
                ))
                .weak(),
            );
            if full {
                ui.label(RichText::new(lang.tr(CandidateError::Full.template())).weak());
            }
        });
    }

    /// Each candidate: its name (typed over to rename it), Re-open, Remove.
    fn candidate_rows(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        self.editing.resize(state.candidates.pinned.len(), None);
        let mut remove = None;
        egui::Grid::new("compare candidates")
            .num_columns(4)
            .show(ui, |ui| {
                for i in 0..state.candidates.pinned.len() {
                    let current = state.candidates.pinned[i].name.clone();
                    let text = self.editing[i].get_or_insert_with(|| current.clone());
                    // Sized, not only a desired width: a grid's cell is as wide as its column
                    // was, and a text field takes no more than its cell, so the column would
                    // stay at the grid's minimum and cut the names.
                    let size = egui::vec2(NAME_WIDTH, ui.spacing().interact_size.y);
                    let field = ui.add_sized(size, egui::TextEdit::singleline(text));
                    if field.lost_focus() {
                        let typed = self.editing[i].take().unwrap_or_default();
                        if typed != current {
                            match state.candidates.rename(i, &typed) {
                                Ok(()) => self.problem = None,
                                Err(e) => self.problem = Some(e),
                            }
                        }
                    } else if !field.has_focus() {
                        self.editing[i] = None;
                    }
                    let c = &state.candidates.pinned[i];
                    ui.label(
                        RichText::new(format!(
                            "β1 {}°, β2 {}°",
                            c.layout.degrees[0], c.layout.degrees[1]
                        ))
                        .weak(),
                    );
                    if ui
                        .button(lang.tr("Re-open"))
                        .on_hover_text(
                            lang.tr(
                                "makes it the current drawing and its tolerance the Budget tab's",
                            ),
                        )
                        .clicked()
                    {
                        let c = state.candidates.pinned[i].clone();
                        let _ = candidates::reopen(&c, &mut state.params, &mut state.budget);
                    }
                    if ui.button(lang.tr("Remove")).clicked() {
                        remove = Some(i);
                    }
                    ui.end_row();
                }
            });
        if let Some(i) = remove {
            state.candidates.remove(i);
            self.editing.clear();
        }
    }
}

/// Pins the current drawing and the Budget tab's tolerance as `name` (the next free name when
/// empty), saying so, or why not, in a notice; the state is unchanged then. The Budget tab's
/// *Pin as candidate* too.
///
/// # Errors
/// Why it was refused: eight already, or the name.
pub fn pin(state: &mut UiState, ctx: &LabCtx<'_>, name: &str) -> Result<(), CandidateError> {
    let name = if name.trim().is_empty() {
        state.candidates.free_name()
    } else {
        name.to_owned()
    };
    let (params, budget) = (state.params, state.budget);
    let source = Said::tr("Pin as candidate");
    match state.candidates.pin(&name, &params, &budget) {
        Ok(()) => {
            let name = state.candidates.pinned.last().map(|c| c.name.clone());
            let name = name.unwrap_or_default();
            ctx.notify(
                source,
                NoticeKind::Done,
                vec![Said::new(move |l| {
                    l.fill("pinned as {}: see the Compare tab", &[&name])
                })],
            );
            Ok(())
        }
        Err(e) => {
            ctx.notify(source, NoticeKind::Refused, vec![refusal(&e)]);
            Err(e)
        }
    }
}

/// A refusal, in the language it is shown in.
fn refusal(e: &CandidateError) -> Said {
    let e = e.clone();
    Said::new(move |l| match &e {
        CandidateError::SameName(name) => l.fill(e.template(), &[name]),
        _ => l.tr(e.template()).to_owned(),
    })
}

/// What every candidate is run with: the Budget tab's method, trials, seed, θ and dip, the
/// Housing tab's core.
fn common_inputs(state: &UiState, lang: Lang, ui: &mut egui::Ui) {
    let b = state.budget.spec(&state.params);
    let h = state.housing;
    ui.label(
        RichText::new(lang.fill(
            "each with the Budget tab's {} method, {} trials, seed {}, θ {}–{}°, dip {}° and \
             the Housing tab's core {} × {} mm",
            &[
                &lang.tr(b.method.name()),
                &grouped(b.samples),
                &b.seed,
                &b.theta_deg.0,
                &b.theta_deg.1,
                &b.dip_deg,
                &h.length,
                &h.diameter,
            ],
        ))
        .weak(),
    );
}

/// The requirements, each with a box to require it and its maximum.
fn requirements_editor(state: &mut UiState, lang: Lang, ui: &mut egui::Ui) {
    ui.strong(lang.tr("Requirements (each a maximum)"));
    ui.horizontal_wrapped(|ui| {
        for key in REQUIREMENT_KEYS {
            let (label, unit) = requirement_label(key);
            let Some(slot) = state.candidates.requirements.slot(key) else {
                continue;
            };
            let mut on = slot.is_some();
            if ui.checkbox(&mut on, lang.tr(label)).changed() {
                *slot = on.then(|| default_limit(key));
            }
            if let Some(limit) = slot {
                super::typed::drag_field(
                    ui,
                    limit,
                    1e-6..=1e6,
                    super::typed::Outside::Clamp,
                    after_number(lang, unit),
                    |d| d.speed(0.01).max_decimals(4),
                );
            }
            ui.add_space(8.0);
        }
    });
}

/// The limit a requirement starts at when it is ticked.
fn default_limit(key: &str) -> f64 {
    match key {
        "p95_abs_alpha" | "max_abs_alpha" => 0.5,
        "p95_abs_theta" => 0.1,
        "rms_alpha" => 0.25,
        "bore_mm" => 30.0,
        _ => 2.0,
    }
}

/// A number for the tables: four significant digits, `—` when undefined.
fn shown(v: Option<f64>) -> String {
    match v {
        Some(v) if v.abs() >= 100.0 => format!("{v:.1}"),
        Some(v) if v.abs() >= 1.0 => format!("{v:.3}"),
        Some(v) => format!("{v:.4}"),
        None => "—".to_owned(),
    }
}

/// One column per candidate, a row per figure, the best (least) of each row marked.
fn comparison_table(report: &Report, lang: Lang, ui: &mut egui::Ui) {
    let good = on_theme(GOOD, ui);
    egui::Grid::new("compare table")
        .striped(true)
        .num_columns(1 + report.candidates.len())
        .show(ui, |ui| {
            ui.strong(lang.tr("candidate"));
            for c in &report.candidates {
                ui.strong(&c.candidate.name);
            }
            ui.end_row();
            for (label, key, unit) in ROWS {
                let values: Vec<Option<f64>> = report
                    .candidates
                    .iter()
                    .map(|c| row_value(c, key))
                    .collect();
                let best = values.iter().flatten().copied().reduce(f64::min);
                ui.label(if unit.is_empty() {
                    lang.tr(label).to_owned()
                } else {
                    format!("{} ({})", lang.tr(label), after_number(lang, unit).trim())
                });
                for v in values {
                    if v.is_some() && v == best && report.candidates.len() > 1 {
                        ui.label(
                            RichText::new(format!("{BEST} {}", shown(v)))
                                .color(good)
                                .strong(),
                        )
                        .on_hover_text(lang.tr("the best of the row"));
                    } else {
                        ui.label(shown(v));
                    }
                }
                ui.end_row();
            }
        });
    ui.label(
        RichText::new(lang.fill("{} marks the best of each row (the least)", &[&BEST])).weak(),
    );
}

/// Each requirement set: every candidate's verdict, value beside limit.
fn verdict_table(report: &Report, lang: Lang, ui: &mut egui::Ui) {
    let (good, bad) = (on_theme(GOOD, ui), on_theme(BAD, ui));
    let Some(first) = report.candidates.first() else {
        return;
    };
    if first.verdicts.is_empty() {
        ui.label(RichText::new(lang.tr("No requirement set: tick one above.")).weak());
        return;
    }
    egui::Grid::new("compare verdicts")
        .striped(true)
        .num_columns(1 + report.candidates.len())
        .show(ui, |ui| {
            ui.strong(lang.tr("requirement"));
            for c in &report.candidates {
                ui.strong(&c.candidate.name);
            }
            ui.end_row();
            // Each cell on two lines (the requirement, then its limit; the verdict, then the
            // value against the limit), so that three candidates fit a 1280-wide window in
            // Russian: on one line («не годен: 0.5621 > 0.5») the third went past the panel.
            for (row, verdict) in first.verdicts.iter().enumerate() {
                let (label, unit) = requirement_label(verdict.key);
                ui.vertical(|ui| {
                    ui.label(lang.tr(label));
                    ui.label(format!("≤ {}{}", verdict.limit, after_number(lang, unit)));
                });
                for c in &report.candidates {
                    let Some(v) = c.verdicts.get(row) else {
                        ui.label("—");
                        continue;
                    };
                    let (word, colour, sign) = if v.pass {
                        (lang.tr("pass"), good, "≤")
                    } else {
                        (lang.tr("fail"), bad, ">")
                    };
                    let value = shown(v.value);
                    let sign = if v.value.is_none() { "?" } else { sign };
                    ui.vertical(|ui| {
                        ui.label(RichText::new(word).color(colour).strong());
                        ui.label(
                            RichText::new(format!("{value} {sign} {}", v.limit)).color(colour),
                        );
                    });
                }
                ui.end_row();
            }
        });
}

/// p95 |Δα| and |Δθ| against θ, a line per candidate.
fn theta_plots(report: &Report, lang: Lang, ui: &mut egui::Ui) {
    let width = (ui.available_width() / 2.0 - 10.0).clamp(160.0, 420.0);
    let dark = ui.visuals().dark_mode;
    let colour = |i: usize| for_theme(CANDIDATE_COLOURS[i % CANDIDATE_COLOURS.len()], dark);
    // The legend above the two plots, in the table's order, not over their curves.
    super::legend::row(
        ui,
        report
            .candidates
            .iter()
            .enumerate()
            .map(|(i, c)| (c.candidate.name.as_str(), colour(i))),
    );
    ui.horizontal_wrapped(|ui| {
        for (title, alpha) in [("p95 |Δα| (°)", true), ("p95 |Δθ| (°)", false)] {
            Plot::new(("compare theta", alpha))
                .width(width)
                .height(180.0)
                .custom_x_axes(vec![super::axes::x_axis()])
                .custom_y_axes(vec![super::axes::y_axis()])
                .x_grid_spacer(super::axes::grid(5.0))
                .y_grid_spacer(super::axes::grid(4.0))
                .x_axis_label(lang.tr("true θ (°)"))
                .y_axis_label(lang.tr(title))
                .include_y(0.0)
                // A p95 |Δθ| of rounding (1e-14° where no term moves θ) is a line at zero.
                .include_y(super::axes::MIN_ERROR_SPAN_DEG)
                .allow_scroll(false)
                .show(ui, |plot| {
                    for (i, c) in report.candidates.iter().enumerate() {
                        let points: Vec<[f64; 2]> = c
                            .by_theta
                            .iter()
                            .filter_map(|b| {
                                let v = if alpha {
                                    b.p95_abs_alpha
                                } else {
                                    b.p95_abs_theta
                                };
                                let mid = 0.5 * (b.theta_lo + b.theta_hi);
                                v.filter(|v| v.is_finite()).map(|v| [mid, v])
                            })
                            .collect();
                        plot.line(
                            Line::new(c.candidate.name.clone(), PlotPoints::from(points))
                                .color(colour(i))
                                .width(2.0),
                        );
                    }
                });
        }
    });
}
