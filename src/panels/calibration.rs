//! The calibration tab: stations from a simulated stand or field survey of the sensor as built
//! (with reading noise) or from a stations file; a fit of the chosen terms from the layout the
//! instrument believes (`fluxgate_review::calibrate`, as `fluxgate calibrate` does), run a few
//! iterations a frame with its progress shown; the fit against the build
//! ([`super::calibration_results`]); and the fit made the believed layout — the review tabs
//! then show what calibration leaves.

use eframe::egui::{self, RichText};

use super::export_menu::{self, Action};
pub use crate::calibration_run::{
    CalibrationRun, CalibrationSettings, FitSet, MAX_NOISE, SURVEY_STATIONS, StandPlan,
    StationsError, StationsFile,
};
use crate::calibration_run::{from_file, simulate};
use crate::figures::Figure;
use crate::format::{WARN, on_theme};
use crate::i18n::{Lang, tx};
use crate::lab_ctx::LabCtx;
use crate::notice::Said;
use crate::params::{ParamError, Params};
use crate::state::UiState;

/// Why the calibration tab could not start a fit, open its picker or believe a fit.
#[derive(Clone, Debug, PartialEq)]
pub enum Problem {
    /// The stations file's stations cannot be fitted so.
    Stations(StationsError),
    /// The browser's file picker could not open.
    Picker(Said),
    /// A fitted term lies outside its slider's range.
    NotBelievable(ParamError),
}

impl Problem {
    /// The problem in `lang`.
    #[must_use]
    pub fn said(&self, lang: Lang) -> String {
        match self {
            Self::Stations(e) => crate::messages::stations_error(lang, e),
            Self::Picker(said) => said.in_lang(lang),
            Self::NotBelievable(e) => lang.fill(
                "the fit cannot be believed: {}",
                &[&crate::messages::param_error(lang, e)],
            ),
        }
    }
}

/// The calibration tab: the last fit (or the one running), the stations file last opened,
/// which stations the tab fits, and why it could not.
#[derive(Clone, Debug, Default)]
pub struct Calibration {
    /// The last fit, or the one running.
    pub run: Option<CalibrationRun>,
    /// The stations file last opened (dropped `.csv`, or picked on the tab).
    pub file: Option<StationsFile>,
    /// Whether the tab fits the file's stations (else simulated ones).
    pub use_file: bool,
    /// Why the tab could not start, open or use a fit.
    pub problem: Option<Problem>,
    /// The parameters as *Use the fit as the believed layout* left them: while they are
    /// unchanged, the fit is not stale, it is what the instrument believes.
    pub adopted: Option<Params>,
}

impl Calibration {
    /// Takes a stations file that was opened, and fits it from now on.
    pub fn take_file(&mut self, file: StationsFile) {
        self.file = Some(file);
        self.use_file = true;
    }

    /// The problem, in `lang`, if there is one.
    #[must_use]
    pub fn problem_said(&self, lang: Lang) -> Option<String> {
        self.problem.as_ref().map(|p| p.said(lang))
    }

    /// The tab: its inputs, Fit and Stop, the fit's progress, its results against the build, and
    /// the buttons that use or export it.
    pub fn ui(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        ui.label(lang.tr(
            "On a test stand the tool is turned through known orientations; in the field only \
         the readings are known, tied together by the field's strength and dip. The readings \
         (simulated from the sensor as built, with noise, or from a stations file) are fitted \
         from the layout the instrument believes, as `fluxgate calibrate` does. Use the fit \
         as the believed layout, and the other tabs show what the calibration leaves.",
        ));
        self.inputs(state, ctx, ui);
        let of = self.inputs_now(state);
        let running = self.run.as_ref().is_some_and(|r| r.result.is_none());
        ui.horizontal(|ui| {
            if ui
                .add_enabled(!running, egui::Button::new(lang.tr("Fit")))
                .on_hover_text(lang.tr("Take the stations and fit the chosen terms"))
                .clicked()
            {
                self.start(state, lang);
            }
            if running
                && ui.button(lang.tr("Stop")).clicked()
                && let Some(run) = &mut self.run
            {
                run.cancel(lang);
            }
        });
        let Some(run) = &mut self.run else {
            return;
        };
        if run.result.is_none() {
            let clock: &dyn Fn() -> f64 = &crate::clock::now_ms;
            run.advance(ctx.work_budget_ms, clock, lang);
            ui.ctx().request_repaint();
        }
        if let Some((iterations, rms)) = run.progress() {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label(lang.fill(
                    "fitting: iteration {}, residual rms {}",
                    &[&iterations, &format!("{rms:.3e}")],
                ));
            });
            return;
        }
        if run.of.0.field != of.0.field {
            // The other mode's results would read as this mode's.
            ui.label(RichText::new(lang.tr(if run.of.0.field {
                tx("These results are of a field survey: press Fit for the test stand.")
            } else {
                tx("These results are of a test stand: press Fit for the field survey.")
            })));
            return;
        }
        if self.adopted == Some(of.1) {
            ui.label(RichText::new(lang.tr(
                "The fit is the believed layout now: the other tabs show what the calibration \
                 leaves. Fit again to see what is left to find.",
            )));
        } else if run.of != of {
            ui.label(
                RichText::new(lang.tr("The inputs changed since this fit: fit again.")).weak(),
            );
        }
        // The result alone is taken out of the run (the buttons below need `self`); the stations
        // stay where they are.
        let built = run.of.2.is_none().then(|| run.of.1.layout());
        match run.result.clone() {
            Some(Err(why)) => {
                ui.label(RichText::new(why).color(on_theme(WARN, ui)));
            }
            Some(Ok(fit)) => {
                let fit = &fit;
                let drawn = super::calibration_results::ui(ui, lang, fit, built.as_ref());
                ctx.figure_drawn(ui, Figure::Calibration, drawn);
                ui.horizontal(|ui| {
                    self.use_as_believed(state, ui, lang, fit);
                    let items = [
                        (lang.tr("CSV of the stations").to_owned(), Action::Stations),
                        (
                            lang.tr("The fitted layout (JSON)").to_owned(),
                            Action::Fitted,
                        ),
                    ];
                    export_menu::ui(ctx, ui, Figure::Calibration, &items);
                });
            }
            None => {}
        }
    }

    /// The last fit's results alone (the figure), for its picture drawn on top of the window
    /// while the tab is not shown ([`crate::figures::Figures::on_top`]); nothing without one.
    pub fn results_figure(&self, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let Some(run) = &self.run else {
            return;
        };
        if let Some(Ok(fit)) = &run.result {
            let built = run.of.2.is_none().then(|| run.of.1.layout());
            let drawn = super::calibration_results::ui(ui, ctx.lang, fit, built.as_ref());
            ctx.figure_drawn(ui, Figure::Calibration, drawn);
        }
    }

    /// What a fit started now would be made from: the settings, the parameters, and the stations
    /// file's name when the tab uses it.
    fn inputs_now(&self, state: &UiState) -> (CalibrationSettings, Params, Option<String>) {
        let file_name = self
            .use_file
            .then(|| self.file.as_ref().map(|f| f.name.clone()))
            .flatten();
        (state.calibration, state.params, file_name)
    }

    /// Starts a fit of `state`'s inputs, as the Fit button does (or says why it cannot, in
    /// [`Calibration::problem`]). It advances while the tab is shown.
    pub fn start(&mut self, state: &UiState, lang: Lang) {
        let of = self.inputs_now(state);
        let stations = match (&of.2, &self.file) {
            (Some(_), Some(file)) => from_file(file, &of.0, &of.1),
            _ => Ok(simulate(&of.0, &of.1)),
        };
        match stations {
            Ok(stations) => {
                self.run = Some(CalibrationRun::start(of, stations, lang));
                self.problem = None;
            }
            Err(why) => self.problem = Some(Problem::Stations(why)),
        }
    }

    /// The mode, the stations' source and what is fitted.
    fn inputs(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        let settings = &mut state.calibration;
        ui.horizontal_wrapped(|ui| {
            ui.radio_value(&mut settings.field, false, lang.tr("Test stand"))
                .on_hover_text(
                    lang.tr("Known orientations: every term of the layout can be fitted"),
                );
            ui.radio_value(&mut settings.field, true, lang.tr("Field survey"))
                .on_hover_text(lang.tr(
                    "Orientations unknown: each station's azimuth is fitted too; the field's \
                 strength (1) and the dip tie the stations together",
                ));
        });
        ui.horizontal_wrapped(|ui| {
            ui.radio_value(&mut self.use_file, false, lang.tr("simulated"));
            let name = self.file.as_ref().map(|f| f.name.clone());
            ui.add_enabled_ui(name.is_some(), |ui| {
                let label = name.map_or_else(
                    || lang.tr("a stations file (none yet)").to_owned(),
                    |n| lang.fill("the file {}", &[&n]),
                );
                ui.radio_value(&mut self.use_file, true, label);
            });
            self.open_button(ctx, ui);
        });
        if self.file.is_none() {
            self.use_file = false;
        }
        let settings = &mut state.calibration;
        if !self.use_file {
            if settings.field {
                ui.horizontal_wrapped(|ui| {
                    let label = ui.label(lang.tr("stations in the survey"));
                    super::typed::drag(ui, &mut settings.stations, SURVEY_STATIONS, 1.0, "")
                        .labelled_by(label.id);
                });
            } else {
                let plan = &mut settings.plan;
                labelled_combo(
                    ui,
                    lang.tr("the stand's plan"),
                    lang.tr(plan.label()),
                    |ui| {
                        for p in StandPlan::ALL {
                            ui.selectable_value(plan, p, lang.tr(p.label()));
                        }
                    },
                );
            }
            ui.horizontal_wrapped(|ui| {
                let label = ui.label(lang.tr("reading noise, 1σ of the field"));
                let noise = &mut settings.noise;
                super::typed::drag_field(
                    ui,
                    noise,
                    0.0..=MAX_NOISE,
                    super::typed::Outside::Clamp,
                    "",
                    |d| d.speed(1e-5).max_decimals(6),
                )
                .labelled_by(label.id);
                let label = ui.label(lang.tr("seed"));
                super::typed::drag(ui, &mut settings.seed, 0..=u64::MAX, 1.0, "")
                    .labelled_by(label.id);
            });
        }
        let fit = &mut settings.fit;
        labelled_combo(ui, lang.tr("fit"), lang.tr(fit.label()), |ui| {
            for set in FitSet::ALL {
                ui.selectable_value(fit, set, lang.tr(set.label()));
            }
        });
        if settings.field {
            ui.checkbox(&mut settings.fit_dip, lang.tr("fit the dip too"))
                .on_hover_text(
                    lang.tr("Else the dip is held at ν (the Field section, or the place)"),
                );
        }
        if let Some(why) = self.problem_said(lang) {
            ui.label(RichText::new(why).color(on_theme(WARN, ui)));
        }
    }

    /// "Open a stations file…": the browser's picker (natively: drop the file).
    fn open_button(&mut self, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        let label = lang.tr("Open a stations file…");
        #[cfg(target_arch = "wasm32")]
        if ui
            .small_button(label)
            .on_hover_text(lang.tr("A CSV as `fluxgate stations` and `simulate` write it"))
            .clicked()
        {
            let destination = crate::files::Destination::Stations;
            if let Err(why) = crate::web::files::pick(ctx.inbox, destination, ui.ctx()) {
                self.problem = Some(Problem::Picker(why));
            }
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = &mut self.problem;
            ui.add_enabled(false, egui::Button::new(label).small())
                .on_disabled_hover_text(lang.tr("Drop a .csv file onto the window"));
        }
    }

    /// "Use the fit as the believed layout": every believed angle and channel term from the fit,
    /// each checked against its slider's range.
    fn use_as_believed(
        &mut self,
        state: &mut UiState,
        ui: &mut egui::Ui,
        lang: Lang,
        fit: &fluxgate_review::calibrate::Calibration,
    ) {
        if !ui
            .button(lang.tr("Use the fit as the believed layout"))
            .on_hover_text(lang.tr(
                "The instrument believes the fitted terms from now on (the section “The \
             instrument believes…”)",
            ))
            .clicked()
        {
            return;
        }
        let fitted = fluxgate_review::layout_file::LayoutValues::of(&fit.layout);
        match state.params.set_layout(true, &fitted) {
            Ok(()) => {
                self.problem = None;
                self.adopted = Some(state.params);
            }
            Err(e) => self.problem = Some(Problem::NotBelievable(e)),
        }
    }
}

/// A combo box showing `selected`, with `label` before it in a row that wraps between the two:
/// a label beside a combo box broke inside a word where the row was short («подго-нять»).
fn labelled_combo(
    ui: &mut egui::Ui,
    label: &str,
    selected: &str,
    menu: impl FnOnce(&mut egui::Ui),
) {
    ui.horizontal_wrapped(|ui| {
        let shown = ui.add(egui::Label::new(label).extend());
        egui::ComboBox::from_id_salt(label)
            .selected_text(selected)
            .show_ui(ui, menu)
            .response
            .labelled_by(shown.id);
    });
}
