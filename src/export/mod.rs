//! Export dispatch: every file and picture the lab hands out, by [`Action`] — the analyses'
//! data as CSV (what `fluxgate` prints, the command named in the notice; [`data`]), the
//! layout files, the figures as PNG. The Export menus post an action, scripts name one
//! (`fluxgateLab.export('csv:map')`); the shell performs it here, over the [`Sources`] it
//! holds.

pub mod data;
pub mod recording;
pub mod review;
mod survey;

use eframe::egui;
use fluxgate_model::Method;
use fluxgate_review::Core;

pub use data::{
    Export, budget_contributions_csv, budget_samples_csv, budget_samples_export,
    budget_summary_csv, fitted_layout, housing_csv, map_csv, map_export, stations_csv, sweep_csv,
    sweep_export, tolerance_file,
};

use crate::budget_job::BudgetJob;
use crate::calibration_run::CalibrationRun;
use crate::figures::{Figure, Figures};
use crate::files::{self, LayoutTarget};
use crate::i18n::tx;
use crate::live::session::Session;
use crate::notice::{NoticeKind, Notices, Said};
use crate::review_job::{ReportState, ReviewJob};
use crate::state::UiState;
use crate::survey::SurveyRead;

/// Something to export.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// The sweep's data for one method (`csv:sweep:<method>`).
    Sweep(Method),
    /// The map's data for its method (`csv:map`).
    Map,
    /// The budget's summary (`csv:budget-summary`).
    BudgetSummary,
    /// The budget's contributions (`csv:budget-contributions`).
    BudgetContributions,
    /// The budget's trials (`csv:budget-samples`).
    BudgetSamples,
    /// The budget's tolerance file (`tolerance`).
    Tolerance,
    /// The housing table (`csv:housing`).
    Housing,
    /// A layout file (`layout:built`, `layout:believed`).
    Layout(LayoutTarget),
    /// A figure as PNG (`png:view`, `png:sweep`, …).
    Png(Figure),
    /// The calibration's stations (`csv:stations`), for `fluxgate calibrate`.
    Stations,
    /// The calibration's fitted layout file (`layout:fitted`), as `fluxgate calibrate` writes it.
    Fitted,
    /// The Survey tab's QC table (`csv:survey-qc`), as `fluxgate qc` prints it.
    SurveyQc,
    /// The Survey tab's tool profile file (`survey-profile`).
    SurveyProfile,
    /// The Survey tab's limits file, or the tolerance file its limits come from
    /// (`survey-limits`): what the QC table's command names with `--limits` or
    /// `--limits-from`.
    SurveyLimits,
    /// The design review's report, HTML and JSON, and the candidates' files (`review`), what
    /// `fluxgate report` prints on them.
    Review,
    /// The Live tab's recording and its profile (`csv:recording`), what *Stop and save*
    /// saves; the recording stops.
    Recording,
}

impl Action {
    /// Reads a script's name for an action.
    ///
    /// # Errors
    /// A message listing the names.
    pub fn parse(name: &str) -> Result<Self, String> {
        let name = name.trim();
        if let Some(method) = name.strip_prefix("csv:sweep:") {
            return Method::ALL
                .into_iter()
                .find(|m| m.name() == method)
                .map(Self::Sweep)
                .ok_or_else(|| format!("`{method}` is not exact, paper, nominal or orthogonal"));
        }
        if let Some(figure) = name.strip_prefix("png:") {
            return Figure::ALL
                .into_iter()
                .find(|f| f.name() == figure)
                .map(Self::Png)
                .ok_or_else(|| {
                    format!(
                        "`{figure}` is not a figure (view, sweep, map, budget, housing, \
                         calibration)"
                    )
                });
        }
        Ok(match name {
            "csv:map" => Self::Map,
            "csv:budget-summary" => Self::BudgetSummary,
            "csv:budget-contributions" => Self::BudgetContributions,
            "csv:budget-samples" => Self::BudgetSamples,
            "tolerance" => Self::Tolerance,
            "csv:housing" => Self::Housing,
            "layout:built" => Self::Layout(LayoutTarget::Built),
            "layout:believed" => Self::Layout(LayoutTarget::Believed),
            "csv:stations" => Self::Stations,
            "layout:fitted" => Self::Fitted,
            "csv:survey-qc" => Self::SurveyQc,
            "survey-profile" => Self::SurveyProfile,
            "survey-limits" => Self::SurveyLimits,
            "review" => Self::Review,
            "csv:recording" => Self::Recording,
            _ => {
                return Err(format!(
                    "`{name}` is not an export: csv:sweep:<method>, csv:map, \
                     csv:budget-summary, csv:budget-contributions, csv:budget-samples, \
                     tolerance, csv:housing, layout:built, layout:believed, csv:stations, \
                     layout:fitted, csv:survey-qc, survey-profile, survey-limits, review, \
                     csv:recording, \
                     png:<figure>"
                ));
            }
        })
    }
}

/// What an export is made from: the state, the budget's last run and the calibration's last
/// fit (each held by its panel).
#[derive(Clone, Copy)]
pub struct Sources<'a> {
    /// The plain state (angles, settings).
    pub state: &'a UiState,
    /// The budget's last run, if any.
    pub budget: Option<&'a BudgetJob>,
    /// The calibration's last fit, if any.
    pub calibration: Option<&'a CalibrationRun>,
    /// The Survey tab's survey, if one is open and read.
    pub survey: Option<&'a SurveyRead>,
    /// The Compare tab's candidates' runs.
    pub review: Option<&'a ReviewJob>,
    /// The Live tab's session, if a source is on.
    pub live: Option<&'a Session>,
}

/// Does `action`; its outcome also goes to a notice (in the UI's language).
///
/// # Errors
/// Why it could not be done (a method the believed layout does not allow, a budget still
/// running, a figure not on screen), in English: scripts get it.
pub fn perform(
    sources: &Sources<'_>,
    figures: &mut Figures,
    notices: &mut Notices,
    ctx: &egui::Context,
    action: Action,
) -> Result<(), String> {
    if action == Action::Review {
        return perform_review(sources, notices);
    }
    if action == Action::Recording {
        return recording::perform(sources.live, notices);
    }
    let result = file_for(sources, figures, ctx, action).and_then(|file| {
        let Some((export, mime)) = file else {
            return Ok(()); // a picture: delivered when the screenshot arrives
        };
        let place = save(&export.name, mime, &export.bytes)?;
        let line = if export.command.is_empty() {
            place
        } else {
            let command = export.command;
            Said::new(move |l| l.fill("{} — what `{}` prints", &[&place.in_lang(l), &command]))
        };
        notices.notify_file(&export.name, NoticeKind::Done, line);
        Ok(())
    });
    result.map_err(|why| {
        let english = why.english();
        notices.notify(Said::tr("export"), NoticeKind::Refused, vec![why]);
        english
    })
}

fn file_for(
    sources: &Sources<'_>,
    figures: &mut Figures,
    ctx: &egui::Context,
    action: Action,
) -> Result<Option<(Export, &'static str)>, Said> {
    const CSV: &str = "text/csv";
    let state = sources.state;
    let params = state.params;
    let running = || Said::tr(tx("the budget is still running"));
    let export = match action {
        Action::Sweep(method) => sweep_export(&params, state.analysis.axis, method)?,
        Action::Map => map_export(&params, state.analysis.map_method())?,
        Action::BudgetSummary => sources
            .budget
            .and_then(budget_summary_csv)
            .ok_or_else(running)?,
        Action::BudgetContributions => sources
            .budget
            .and_then(budget_contributions_csv)
            .ok_or_else(running)?,
        Action::BudgetSamples => {
            let spec = sources
                .budget
                .map(|j| *j.spec())
                .ok_or_else(|| Said::tr(tx("run the budget first")))?;
            budget_samples_export(&spec)?
        }
        Action::Tolerance => {
            let mut file = tolerance_file(&state.budget.spec(&params));
            file.command = String::new();
            return Ok(Some((file, "application/json")));
        }
        Action::Housing => {
            let h = state.housing;
            let core = Core::new(h.length, h.diameter)
                .map_err(|e| Said::new(move |l| crate::messages::housing_error(l, &e)))?;
            housing_csv(&core, &state.budget.spec(&params)).map_err(Said::same)?
        }
        Action::Layout(target) => {
            let file = Export {
                name: target.file_name().to_owned(),
                bytes: files::layout_text(&params, target).into_bytes(),
                command: String::new(),
            };
            return Ok(Some((file, "application/json")));
        }
        Action::Png(figure) => {
            png_refusal(sources, figure).map_or(Ok(()), Err)?;
            figures.request(figure)?;
            ctx.request_repaint(); // a frame to draw it in, even if the app was idle
            return Ok(None);
        }
        Action::Stations => stations_csv(sources.calibration)?,
        Action::SurveyQc => survey::qc_table(sources.survey)?,
        Action::SurveyProfile => {
            return Ok(Some((
                survey::profile_file(sources.survey)?,
                "application/json",
            )));
        }
        Action::SurveyLimits => {
            return Ok(Some((
                survey::limits_file(sources.survey)?,
                "application/json",
            )));
        }
        Action::Fitted => {
            let file = fitted_layout(sources.calibration)?;
            return Ok(Some((file, "application/json")));
        }
        // Several files: perform_review, recording::perform.
        Action::Review | Action::Recording => return Ok(None),
    };
    Ok(Some((export, CSV)))
}

/// Writes the review's files: the HTML and the JSON (each what the command its notice names
/// prints on the others), the candidates' layout and tolerance files, the requirements.
fn perform_review(sources: &Sources<'_>, notices: &mut Notices) -> Result<(), String> {
    let refuse = |why: Said, notices: &mut Notices| {
        let english = why.english();
        notices.notify(Said::tr("export"), NoticeKind::Refused, vec![why]);
        Err(english)
    };
    let report = match sources.review.map(|j| j.report(sources.state)) {
        Some(ReportState::Ready(report)) => report,
        Some(ReportState::Running { .. }) => {
            return refuse(
                Said::tr(tx("the candidates' budgets are still running")),
                notices,
            );
        }
        Some(ReportState::Refused(why)) => {
            let said = Said::new(move |l| crate::messages::report_error(l, &why));
            return refuse(said, notices);
        }
        Some(ReportState::Empty) | None => {
            return refuse(
                Said::tr(tx("pin a candidate first (the Compare tab)")),
                notices,
            );
        }
    };
    let files = review::review_files(sources.state, &report);
    let mut places = Vec::new();
    for file in &files {
        let mime = if file.name == review::HTML {
            "text/html"
        } else {
            "application/json"
        };
        match save(&file.name, mime, &file.bytes) {
            Ok(place) => places.push(place),
            Err(why) => {
                notices.notify_file(&file.name, NoticeKind::Refused, why.clone());
                return Err(why.english());
            }
        }
    }
    let (html, json) = (files[0].command.clone(), files[1].command.clone());
    let inputs = files.len() - 2;
    let place = places.swap_remove(0);
    notices.notify_file(
        review::HTML,
        NoticeKind::Done,
        Said::new(move |l| {
            l.fill(
                "{} — what `{}` prints on the {} files saved beside it; the JSON is what `{}` prints",
                &[&place.in_lang(l), &html, &inputs, &json],
            )
        }),
    );
    Ok(())
}

/// Why `figure` cannot be drawn at all, whichever tab is shown: the budget has not been run,
/// the calibration has no fit.
fn png_refusal(sources: &Sources<'_>, figure: Figure) -> Option<Said> {
    match figure {
        Figure::Budget if sources.budget.and_then(BudgetJob::summary).is_none() => {
            Some(Said::tr(tx("run the budget first")))
        }
        Figure::Calibration
            if !sources
                .calibration
                .is_some_and(|r| matches!(r.result, Some(Ok(_)))) =>
        {
            Some(Said::tr(tx(
                "the calibration's results are not on screen: fit, on its tab, first",
            )))
        }
        _ => None,
    }
}

/// Saves the figure whose screenshot has arrived, if one has.
pub fn deliver_figure(figures: &mut Figures, notices: &mut Notices) {
    let Some((figure, image)) = figures.take_finished() else {
        return;
    };
    let name = figure.file_name();
    #[cfg(target_arch = "wasm32")]
    let result = crate::web::files::download_png(&name, &image).map(|()| downloaded(&name));
    #[cfg(not(target_arch = "wasm32"))]
    let result = if figures.keep_in_memory {
        Ok(Said::same(format!("{name}: kept in memory")))
    } else {
        crate::figures::encode_png(&image)
            .map_err(Said::same)
            .and_then(|bytes| save(&name, "image/png", &bytes))
    };
    match result {
        Ok(place) => notices.notify_file(&name, NoticeKind::Done, place),
        Err(why) => notices.notify_file(&name, NoticeKind::Refused, why),
    }
}

/// Hands `bytes` to the user as a file called `name`: a download in the browser, a file in
/// the working directory natively. Returns where it went.
///
/// # Errors
/// Why it could not be saved.
pub fn save(name: &str, mime: &str, bytes: &[u8]) -> Result<Said, Said> {
    #[cfg(target_arch = "wasm32")]
    {
        crate::web::files::download(name, mime, bytes)?;
        Ok(downloaded(name))
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = mime;
        let path = std::env::current_dir()
            .map_err(|e| Said::new(move |l| l.fill("no working directory: {}", &[&e])))?
            .join(name);
        std::fs::write(&path, bytes).map_err(|e| Said::same(format!("{}: {e}", path.display())))?;
        let path = path.display().to_string();
        Ok(Said::new(move |l| l.fill("saved to {}", &[&path])))
    }
}

/// "downloaded as `name`", in the language it is shown in.
#[cfg(target_arch = "wasm32")]
fn downloaded(name: &str) -> Said {
    let name = name.to_owned();
    Said::new(move |l| l.fill("downloaded as {}", &[&name]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Lang;

    #[test]
    fn every_action_has_a_name_scripts_can_use() {
        let names = [
            "csv:sweep:exact",
            "csv:sweep:paper",
            "csv:sweep:nominal",
            "csv:sweep:orthogonal",
            "csv:map",
            "csv:budget-summary",
            "csv:budget-contributions",
            "csv:budget-samples",
            "tolerance",
            "csv:housing",
            "layout:built",
            "layout:believed",
            "csv:stations",
            "layout:fitted",
            "csv:survey-qc",
            "survey-profile",
            "survey-limits",
            "review",
            "csv:recording",
            "png:view",
            "png:sweep",
            "png:map",
            "png:budget",
            "png:housing",
            "png:calibration",
        ];
        let actions: Vec<Action> = names.iter().map(|n| Action::parse(n).unwrap()).collect();
        for (i, a) in actions.iter().enumerate() {
            assert!(!actions[..i].contains(a), "{} repeats an action", names[i]);
        }
        assert_eq!(
            Action::parse("png:map"),
            Ok(Action::Png(Figure::Map)),
            "figures by name"
        );
        for bad in ["csv:sweep:best", "png:scene", "csv", ""] {
            let why = Action::parse(bad).unwrap_err();
            assert!(why.contains('`'), "{bad}: {why}");
        }
    }

    #[test]
    fn i18n_refusals_are_english_for_scripts_and_translated_on_screen() {
        // A believed layout the exact method cannot invert (β1 = 90°).
        let params = crate::params::Params {
            believed: Some(fluxgate_review::layout_file::LayoutValues::angles([
                90.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            ])),
            ..crate::params::Params::default()
        };
        let axis = crate::analysis::SweepAxis::Alpha;
        let why = data::sweep_export(&params, axis, Method::Exact).unwrap_err();
        assert_eq!(
            Err(why.english()),
            data::sweep_csv(&params, axis, Method::Exact),
            "scripts get the English"
        );
        assert!(
            why.english().starts_with("the exact method: "),
            "{}",
            why.english()
        );
        assert!(
            why.in_lang(Lang::Ru).starts_with("метод «"),
            "{}",
            why.in_lang(Lang::Ru)
        );

        let mut figures = crate::figures::Figures::default();
        assert!(
            figures.request(Figure::Map).is_ok(),
            "taken whichever tab is shown"
        );
        let why = figures.request(Figure::Sweep).unwrap_err();
        assert_eq!(why.english(), "a picture is already being taken");
        assert_ne!(why.in_lang(Lang::Ru), why.english());
        for figure in Figure::ALL {
            assert_eq!(
                figure.menu_item(),
                format!("PNG of the {}", figure.name()),
                "the English item is as before"
            );
        }
    }
}
