//! The tolerance budget panel: 1σ per term (or the MWD-grade preset), method, samples, seed,
//! θ range and dip; a run in the background of the frames, with progress; histograms of the
//! azimuth and inclination errors with p95 and max marked; the summary (Monte Carlo beside
//! the linearised figure) and the contributions (which term dominates).

use eframe::egui::{self, RichText};
use egui_plot::{Bar, BarChart, Plot, VLine};
use fluxgate_model::Method;
use fluxgate_review::{BudgetError, Quantity, QuantitySummary, Term, Tolerance};

use crate::budget_job::{BudgetJob, BudgetSettings, Running};
use crate::figures::Figure;
use crate::format::{WARN, grouped, on_theme};
use crate::i18n::Lang;
use crate::lab_ctx::LabCtx;
use crate::messages::budget_error;
use crate::panels::export_menu::{self, Action};
use crate::readout::Shown as _;
use crate::state::UiState;

/// The budget tab: the last run (or the one running) and why the last one could not start.
#[derive(Default)]
pub struct Budget {
    /// The last tolerance budget run, or the one running.
    pub job: Option<BudgetJob>,
    /// Why the last budget could not start (said in the UI's language where it is shown).
    pub problem: Option<BudgetError>,
}

impl Budget {
    /// The budget's inputs, its run's progress, histograms and tables, and its Export menu.
    pub fn ui(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        if let Some(job) = &mut self.job
            && !job.is_done()
        {
            job.advance(ctx.work_budget_ms, &crate::clock::now_ms);
            ui.ctx().request_repaint();
        }
        if self.inputs(state, lang, ui) {
            // Refused or not, the notice says so; the Compare tab shows the candidates.
            let _ = super::compare::pin(state, ctx, "");
        }
        let Some(job) = &mut self.job else {
            ui.label(RichText::new(lang.tr("Set the tolerance and press Run.")).weak());
            return;
        };
        let Some(summary) = job.summary().cloned() else {
            return;
        };
        let width = (ui.available_width() / 2.0 - 10.0).clamp(140.0, 320.0);
        // Side by side where they fit, else one under the other; each as wide as its plot, so
        // that its headline wraps rather than pushing the other plot past the panel's edge.
        let histograms = ui.horizontal_wrapped(|ui| {
            for q in [Quantity::Azimuth, Quantity::Zenith] {
                histogram(ui, job, summary.get(q), width, lang);
            }
        });
        ctx.figure_drawn(ui, Figure::Budget, histograms.response.rect);
        ui.strong(lang.fill("Summary of {} trials, degrees", &[&summary.trials]));
        // A table wider than the panel (a narrow window, a longer language) scrolls sideways
        // instead of being cut at the panel's edge.
        egui::ScrollArea::horizontal()
            .id_salt("budget summary scroll")
            .show(ui, |ui| summary_table(ui, &summary, lang));
        contributions_table(ui, job, lang);
        let items = [
            (
                lang.tr("CSV: the summary (fluxgate budget)").to_owned(),
                Action::BudgetSummary,
            ),
            (
                lang.tr("CSV: the contributions").to_owned(),
                Action::BudgetContributions,
            ),
            (
                lang.tr("CSV: every trial's errors").to_owned(),
                Action::BudgetSamples,
            ),
            (
                lang.tr("The tolerance file (JSON)").to_owned(),
                Action::Tolerance,
            ),
        ];
        export_menu::ui(ctx, ui, Figure::Budget, &items);
    }

    /// The tolerance, method, trials, θ range and dip, Run, and *Pin as candidate* (whether
    /// it was pressed).
    fn inputs(&mut self, state: &mut UiState, lang: Lang, ui: &mut egui::Ui) -> bool {
        let mut pin_request = false;
        let settings: &mut BudgetSettings = &mut state.budget;
        ui.horizontal_wrapped(|ui| {
            ui.label(lang.tr("1σ of each term:"));
            if ui
                .small_button(lang.tr("MWD-grade"))
                .on_hover_text(lang.tr("ISCWSA MWD magnitudes (see docs/cli.md)"))
                .clicked()
            {
                let preset = Tolerance::mwd_grade();
                settings.sigma = Term::ALL.map(|t| preset.sigma(t));
            }
            if ui.small_button(lang.tr("Zero")).clicked() {
                settings.sigma = [0.0; Term::COUNT];
            }
        });
        egui::Grid::new("budget tolerance")
            .num_columns(4)
            .show(ui, |ui| {
                for (i, term) in Term::ALL.into_iter().enumerate() {
                    let (speed, suffix) = match term {
                        Term::Layout(_) => (0.01, "°"),
                        _ => (1e-5, ""),
                    };
                    let max = crate::address::max_sigma(term);
                    let label = ui.label(term_label(term, lang)).on_hover_text(lang.fill(
                        "1σ in {}; the address key tol_{}",
                        &[&lang.tr(term.unit()), &term.name()],
                    ));
                    let sigma = &mut settings.sigma[i];
                    super::typed::drag_field(
                        ui,
                        sigma,
                        0.0..=max,
                        super::typed::Outside::Clamp,
                        suffix,
                        |d| d.speed(speed).max_decimals(5),
                    )
                    .labelled_by(label.id);
                    if i % 2 == 1 {
                        ui.end_row();
                    }
                }
            });
        ui.horizontal_wrapped(|ui| {
            for m in Method::ALL {
                ui.selectable_value(&mut settings.method, m, lang.tr(m.name()));
            }
        });
        trials(settings, lang, ui);
        let spec = settings.spec(&state.params);
        let running = self.job.as_ref().is_some_and(|j| !j.is_done());
        let stale = self.job.as_ref().is_some_and(|j| *j.spec() != spec);
        // The run's progress beside Run, where the user looks after pressing it.
        ui.horizontal_wrapped(|ui| {
            if ui
                .add_enabled(!running, egui::Button::new(lang.tr("Run")))
                .clicked()
            {
                match BudgetJob::start(spec) {
                    Ok(job) => {
                        self.job = Some(job);
                        self.problem = None;
                    }
                    Err(e) => self.problem = Some(e),
                }
            }
            if let Some(job) = self.job.as_ref().filter(|_| running) {
                ui.add(
                    egui::ProgressBar::new(job.progress())
                        .desired_width(140.0)
                        .show_percentage(),
                );
                ui.label(running_text(job, crate::clock::now_ms(), lang));
            } else if stale {
                ui.label(RichText::new(lang.tr("inputs changed since this run")).weak());
            }
            // After the run's words, so they never wrap around it.
            if ui
                .button(lang.tr("Pin as candidate"))
                .on_hover_text(lang.tr(
                    "keeps the current drawing and this tolerance under the next free name, \
                     for the Compare tab",
                ))
                .clicked()
            {
                pin_request = true;
            }
        });
        if let Some(problem) = &self.problem {
            ui.label(RichText::new(budget_error(lang, problem)).color(on_theme(WARN, ui)));
        }
        pin_request
    }
}

/// The trials: how many, the seed, the θ range and the dip.
fn trials(settings: &mut BudgetSettings, lang: Lang, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(lang.tr("samples"));
        super::typed::drag(
            ui,
            &mut settings.samples,
            crate::address::SAMPLES,
            1000.0,
            "",
        )
        .labelled_by(label.id);
        let label = ui.label(lang.tr("seed"));
        super::typed::drag(ui, &mut settings.seed, 0..=u64::MAX, 1.0, "").labelled_by(label.id);
        let [lo, hi] = &mut settings.theta;
        let label = ui.label(lang.tr("θ from"));
        super::typed::drag(ui, lo, 0.0..=180.0, 1.0, "°").labelled_by(label.id);
        let label = ui.label(lang.tr("to"));
        super::typed::drag(ui, hi, 0.0..=180.0, 1.0, "°").labelled_by(label.id);
        ui.checkbox(&mut settings.dip_from_field, lang.tr("dip ν of the field"));
        if !settings.dip_from_field {
            let label = ui.label(lang.tr("dip"));
            super::typed::drag(ui, &mut settings.dip, -90.0..=90.0, 1.0, "°").labelled_by(label.id);
        }
    });
}

/// The summary table: a row per quantity, Monte Carlo statistics and the linearised rms. The
/// headers break at their spaces (two short lines instead of one long one), so the columns are
/// as wide as their numbers and the table fits the panel at 1440 px.
fn summary_table(ui: &mut egui::Ui, summary: &fluxgate_review::BudgetSummary, lang: Lang) {
    egui::Grid::new("budget summary")
        .striped(true)
        .spacing([4.0, ui.spacing().item_spacing.y])
        .show(ui, |ui| {
            for h in [
                "",
                lang.tr("samples"),
                lang.tr("mean"),
                lang.tr("std"),
                lang.tr("rms"),
                "p95 |e|",
                lang.tr("max |e|"),
            ] {
                ui.label(RichText::new(h.replace(' ', "\n")).strong());
            }
            ui.label(RichText::new(lang.tr("linear rms").replace(' ', "\n")).strong())
                .on_hover_text(lang.tr(
                    "The rms of the linearised (first-order) figure, beside the Monte Carlo's",
                ));
            ui.end_row();
            for line in &summary.quantities {
                ui.label(line.quantity.symbol());
                ui.monospace(line.samples.to_string());
                let s = line.stats;
                for v in [
                    s.map(|s| s.mean),
                    s.map(|s| s.std),
                    s.map(|s| s.rms),
                    s.map(|s| s.p95_abs),
                    s.map(|s| s.max_abs),
                    line.linear_rms,
                ] {
                    ui.monospace(v.map_or("—".to_owned(), figure));
                }
                ui.end_row();
            }
        });
}

/// Which term dominates, once every term has run alone.
fn contributions_table(ui: &mut egui::Ui, job: &BudgetJob, lang: Lang) {
    let contributions = job.contributions();
    if contributions.is_empty() {
        return;
    }
    ui.strong(lang.tr("Which term dominates (each alone, same seed), degrees"));
    egui::Grid::new("budget contributions")
        .striped(true)
        .show(ui, |ui| {
            for h in [
                lang.tr("term"),
                lang.tr("rms α"),
                "p95 |α|",
                lang.tr("rms θ"),
                lang.tr("linear rms α"),
            ] {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            for c in contributions {
                ui.label(term_label(c.term, lang));
                for v in [
                    c.azimuth.stats.map(|s| s.rms),
                    c.azimuth.stats.map(|s| s.p95_abs),
                    c.zenith.stats.map(|s| s.rms),
                    c.azimuth.linear_rms,
                ] {
                    ui.monospace(v.map_or("—".to_owned(), figure));
                }
                ui.end_row();
            }
        });
}

/// A histogram of one quantity's errors, with ±p95 and ±max marked.
fn histogram(ui: &mut egui::Ui, job: &BudgetJob, line: &QuantitySummary, width: f32, lang: Lang) {
    let errors = job.errors(line.quantity);
    let Some(stats) = line.stats else {
        ui.label(lang.fill("{}: undefined in every trial", &[&line.quantity.symbol()]));
        return;
    };
    let bins: u32 = 41;
    let half = stats.max_abs.max(1e-12);
    let bin = 2.0 * half / f64::from(bins);
    let mut counts = [0_u32; 41];
    for e in errors {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped
        let i = (((e + half) / bin).floor().max(0.0) as usize).min(counts.len() - 1);
        counts[i] += 1;
    }
    let bars: Vec<Bar> = counts
        .iter()
        .enumerate()
        .map(|(i, &n)| {
            #[allow(clippy::cast_precision_loss)]
            let centre = -half + (i as f64 + 0.5) * bin;
            Bar::new(centre, f64::from(n)).width(bin)
        })
        .collect();
    let name = lang.fill("{} error (°)", &[&line.quantity.symbol()]);
    ui.vertical(|ui| {
        ui.set_width(width);
        ui.label(lang.fill(
            "{}: p95 {}, max {}",
            &[&name, &figure(stats.p95_abs), &figure(stats.max_abs)],
        ));
        Plot::new(format!("histogram {}", line.quantity.name()))
            .width(width)
            .height(150.0)
            .custom_x_axes(vec![super::axes::x_axis()])
            .custom_y_axes(vec![super::axes::y_axis()])
            .x_grid_spacer(super::axes::grid(4.0))
            .y_grid_spacer(super::axes::grid(3.0))
            .x_axis_label(name.clone())
            .y_axis_label(lang.tr("trials"))
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .show(ui, |plot| {
                plot.bar_chart(BarChart::new(name.clone(), bars));
                for x in [stats.p95_abs, -stats.p95_abs] {
                    plot.vline(VLine::new("", x).color(egui::Color32::from_rgb(0xE6, 0x9F, 0x00)));
                }
                for x in [stats.max_abs, -stats.max_abs] {
                    plot.vline(VLine::new("", x).color(egui::Color32::from_rgb(0xD5, 0x5E, 0x00)));
                }
            });
    });
}

/// What the running budget is doing, in words: "trials: 43 000 of 100 000", "each term alone:
/// 7 of 22 (b_z)", and the time left once the rate is known.
fn running_text(job: &BudgetJob, now_ms: f64, lang: Lang) -> String {
    let what = match job.running() {
        Running::Whole { drawn, samples } => {
            lang.fill("trials: {} of {}", &[&grouped(drawn), &grouped(samples)])
        }
        Running::Alone {
            term, index, of, ..
        } => lang.fill(
            "each term alone: {} of {} ({})",
            &[&index, &of, &term_label(term, lang)],
        ),
        Running::Done => return String::new(),
    };
    match job.remaining_ms(now_ms) {
        Some(ms) => format!("{what} · {}", time_left(ms, lang)),
        None => what,
    }
}

/// A time left (ms, finite), in whole seconds up to 90 s, else in minutes.
fn time_left(ms: f64, lang: Lang) -> String {
    let s = (ms / 1e3).ceil().max(1.0);
    if s < 90.0 {
        lang.fill("about {} s left", &[&s])
    } else {
        lang.fill("about {} min left", &[&(s / 60.0).round()])
    }
}

/// A figure in degrees, short.
fn figure(v: f64) -> String {
    if v.abs() < 1e-9 {
        "0".to_owned()
    } else if v.abs() < 1e-3 {
        format!("{v:.2e}")
    } else {
        format!("{v:.3}")
    }
}

/// A tolerance term as the panel names it: the layout angle's symbol (Δβ1, δx, …), the
/// sensor whose noise it is, or a channel's bias or scale as a symbol (b_x, s_x for the
/// fluxgates, b_gx, s_gx for the accelerometers). (Files, addresses and CSV columns keep
/// the term's key.)
fn term_label(term: Term, lang: Lang) -> String {
    match term {
        Term::Layout(key) => key.symbol().to_owned(),
        Term::NoiseG => lang.tr("noise of g").to_owned(),
        Term::NoiseM => lang.tr("noise of m").to_owned(),
        Term::Channel(key) => key.symbol().to_owned(),
    }
}
