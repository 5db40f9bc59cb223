//! Each analysis's Export menu: its data as CSV (what `fluxgate` prints, the command named in
//! the notice), its figure as PNG. The same [`Action`]s serve scripts
//! (`fluxgateLab.export('csv:map')`).

use eframe::egui;
use fluxgate_model::Method;
use fluxgate_review::Core;

use crate::app::{FluxgateLab, NoticeKind};
use crate::export::{self, Export};
use crate::figures::Figure;
use crate::files::{self, LayoutTarget, Said};
use crate::i18n::{Lang, tx};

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
            _ => {
                return Err(format!(
                    "`{name}` is not an export: csv:sweep:<method>, csv:map, \
                     csv:budget-summary, csv:budget-contributions, csv:budget-samples, \
                     tolerance, csv:housing, layout:built, layout:believed, csv:stations, \
                     layout:fitted, png:<figure>"
                ));
            }
        })
    }
}

/// Does `action`; its outcome also goes to a notice (in the UI's language).
///
/// # Errors
/// Why it could not be done (a method the believed layout does not allow, a budget still
/// running, a figure not on screen), in English: scripts get it.
pub fn perform(app: &mut FluxgateLab, ctx: &egui::Context, action: Action) -> Result<(), String> {
    let lang = app.lang();
    let result = file_for(app, ctx, action, lang).and_then(|file| {
        let Some((export, mime)) = file else {
            return Ok(()); // a picture: delivered when the screenshot arrives
        };
        let place = files::save(lang, &export.name, mime, &export.bytes)?;
        files::forget_file_notices(app);
        let line = if export.command.is_empty() {
            place
        } else {
            lang.fill("{} — what `{}` prints", &[&place, &export.command])
        };
        app.notify(
            files::file_source(lang, &export.name),
            NoticeKind::Done,
            vec![line],
        );
        Ok(())
    });
    result.map_err(|why| {
        app.notify(
            lang.tr("export").to_owned(),
            NoticeKind::Refused,
            vec![why.shown],
        );
        why.english
    })
}

fn file_for(
    app: &mut FluxgateLab,
    ctx: &egui::Context,
    action: Action,
    lang: Lang,
) -> Result<Option<(Export, &'static str)>, Said> {
    const CSV: &str = "text/csv";
    let params = app.state.params;
    let running = || Said::tr(lang, tx("the budget is still running"));
    let export = match action {
        Action::Sweep(method) => {
            export::sweep_csv_in(lang, &params, app.state.analysis.axis, method)?
        }
        Action::Map => export::map_csv_in(lang, &params, app.state.analysis.map_method())?,
        Action::BudgetSummary => app
            .budget
            .as_ref()
            .and_then(export::budget_summary_csv)
            .ok_or_else(running)?,
        Action::BudgetContributions => app
            .budget
            .as_ref()
            .and_then(export::budget_contributions_csv)
            .ok_or_else(running)?,
        Action::BudgetSamples => {
            let spec = app
                .budget
                .as_ref()
                .map(|j| *j.spec())
                .ok_or_else(|| Said::tr(lang, tx("run the budget first")))?;
            export::budget_samples_csv_in(lang, &spec)?
        }
        Action::Tolerance => {
            let mut file = export::tolerance_file(&app.state.budget.spec(&params));
            file.command = String::new();
            return Ok(Some((file, "application/json")));
        }
        Action::Housing => {
            let h = app.state.housing;
            let core = Core::new(h.length, h.diameter)
                .map_err(|e| Said::new(lang, |l| crate::panels::housing::housing_error(l, &e)))?;
            export::housing_csv(&core).map_err(Said::same)?
        }
        Action::Layout(target) => {
            let file = Export {
                name: target.file_name().to_owned(),
                bytes: files::layout_text(app, target).into_bytes(),
                command: String::new(),
            };
            return Ok(Some((file, "application/json")));
        }
        Action::Png(figure) => {
            app.figures.request(ctx, figure, lang)?;
            return Ok(None);
        }
        Action::Stations => export::stations_csv(app.calibration_run.as_ref(), lang)?,
        Action::Fitted => {
            let file = export::fitted_layout(app.calibration_run.as_ref(), lang)?;
            return Ok(Some((file, "application/json")));
        }
    };
    Ok(Some((export, CSV)))
}

/// Saves the figure whose screenshot has arrived, if one has.
pub fn deliver_figure(app: &mut FluxgateLab) {
    let Some((figure, image)) = app.figures.take_finished() else {
        return;
    };
    let lang = app.lang();
    let name = figure.file_name();
    #[cfg(target_arch = "wasm32")]
    let result = crate::web::files::download_png(lang, &name, &image)
        .map(|()| lang.fill("downloaded as {}", &[&name]));
    #[cfg(not(target_arch = "wasm32"))]
    let result = crate::figures::encode_png(&image)
        .map_err(Said::same)
        .and_then(|bytes| files::save(lang, &name, "image/png", &bytes));
    let source = files::file_source(lang, &name);
    files::forget_file_notices(app);
    match result {
        Ok(place) => app.notify(source, NoticeKind::Done, vec![place]),
        Err(why) => app.notify(source, NoticeKind::Refused, vec![why.shown]),
    }
}

/// An Export menu offering `items` (label, what it does) and the PNG of `figure`.
pub fn ui(app: &mut FluxgateLab, ui: &mut egui::Ui, figure: Figure, items: &[(String, Action)]) {
    let lang = app.lang();
    let mut chosen = None;
    ui.menu_button(lang.tr("Export"), |ui| {
        for (label, action) in items {
            if ui.button(label).clicked() {
                chosen = Some(*action);
                ui.close();
            }
        }
        if !items.is_empty() {
            ui.separator();
        }
        if ui.button(lang.tr(figure.menu_item())).clicked() {
            chosen = Some(Action::Png(figure));
            ui.close();
        }
    });
    if let Some(action) = chosen {
        let _ = perform(app, &ui.ctx().clone(), action);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let why = export::sweep_csv_in(Lang::Ru, &params, axis, Method::Exact).unwrap_err();
        assert_eq!(
            Err(why.english.clone()),
            export::sweep_csv(&params, axis, Method::Exact),
            "scripts get the English"
        );
        assert!(
            why.english.starts_with("the exact method: "),
            "{}",
            why.english
        );
        assert!(why.shown.starts_with("метод «"), "{}", why.shown);

        let ctx = egui::Context::default();
        let mut figures = crate::figures::Figures::default();
        let why = figures.request(&ctx, Figure::Map, Lang::Ru).unwrap_err();
        assert_eq!(
            why.english,
            "the map is not on screen: open its panel first"
        );
        assert_ne!(why.shown, why.english);
        for figure in Figure::ALL {
            assert_eq!(
                figure.menu_item(),
                format!("PNG of the {}", figure.name()),
                "the English item is as before"
            );
        }
    }
}
