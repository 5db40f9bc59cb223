//! The calibration tab: take a test stand's readings from the sensor as built (with reading
//! noise), fit the six build deviations from the layout the instrument believes
//! (`fluxgate_review::calibrate`, as `fluxgate calibrate` does), compare the fit with the
//! build, and make it the believed layout — the review tabs then show what calibration leaves.

use eframe::egui::{self, RichText};
use egui_plot::{Bar, BarChart, Plot};
use fluxgate_model::{LayoutKey, Readings, Vector, forward};
use fluxgate_review::Draws;
use fluxgate_review::calibrate::{
    Calibration, FitKey, NOT_SEPARABLE, StandStation, calibrate_stand, plan,
};
use serde::{Deserialize, Serialize};

use crate::app::FluxgateLab;
use crate::format::{WARN, on_theme};
use crate::i18n::{Lang, tx};
use crate::params::LayoutDegrees;

/// Which stand plan the readings are taken on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum StandPlan {
    /// Down, level and up at four toolfaces.
    Classic12,
    /// θ 30°, 90°, 150° at eight toolfaces.
    #[default]
    Classic24,
}

impl StandPlan {
    /// Both.
    pub const ALL: [Self; 2] = [Self::Classic12, Self::Classic24];

    /// The name in the address (`calib_plan=…`), as `fluxgate stations --plan` takes it.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Classic12 => "classic12",
            Self::Classic24 => "classic24",
        }
    }

    /// What the selector says, in English.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::Classic12 => tx("12 stations: down, level, up × 4 toolfaces"),
            Self::Classic24 => tx("24 stations: θ 30°, 90°, 150° × 8 toolfaces"),
        }
    }
}

/// The calibration tab's inputs (serde: part of the saved state; address keys `calib_plan`,
/// `calib_noise`, `calib_seed`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CalibrationSettings {
    /// The stand plan.
    pub plan: StandPlan,
    /// 1σ of each reading's noise, a fraction of the field.
    pub noise: f64,
    /// The noise's seed.
    pub seed: u64,
}

impl Default for CalibrationSettings {
    fn default() -> Self {
        Self {
            plan: StandPlan::Classic24,
            noise: 2e-4,
            seed: 1,
        }
    }
}

/// The largest reading noise the tab takes (a fraction of the field).
pub const MAX_NOISE: f64 = 0.05;

/// What the six deviations are fitted as (the lab's sensor has ideal channels).
pub const LAB_KEYS: [FitKey; 6] = [
    FitKey::Layout(LayoutKey::Dbeta1),
    FitKey::Layout(LayoutKey::Dbeta2),
    FitKey::Layout(LayoutKey::DeltaX),
    FitKey::Layout(LayoutKey::DeltaY),
    FitKey::Layout(LayoutKey::Lambda),
    FitKey::Layout(LayoutKey::Epsilon),
];

/// The last stand run: what it was taken for and what the fit found.
#[derive(Clone, Debug, PartialEq)]
pub struct StandRun {
    /// The settings and layouts it was taken with.
    pub of: (CalibrationSettings, crate::params::Params),
    /// The fit, or why there is none.
    pub result: Result<Calibration, String>,
}

/// Takes the stand's readings from the built sensor at the current dip, with the noise, and
/// fits the deviations from the believed layout.
#[must_use]
pub fn run_stand(
    settings: &CalibrationSettings,
    params: &crate::params::Params,
    lang: Lang,
) -> StandRun {
    let built = params.layout();
    let believed = params.believed_layout();
    let field = params.field();
    let orientations = match settings.plan {
        StandPlan::Classic12 => plan::classic_12(),
        StandPlan::Classic24 => plan::classic_24(),
    };
    let mut draws = Draws::new(settings.seed);
    let stations: Vec<StandStation> = orientations
        .iter()
        .map(|o| {
            let exact = forward::simulate(o, &field, &built);
            let mut noise = || {
                glam::DVec3::new(draws.normal(), draws.normal(), draws.normal()) * settings.noise
            };
            StandStation {
                orientation: *o,
                dip: field.dip,
                readings: Readings {
                    gravity: Vector::new(exact.gravity.components() + noise()),
                    fluxgates: Vector::new(exact.fluxgates.components() + noise()),
                },
            }
        })
        .collect();
    let result = calibrate_stand(&believed, &LAB_KEYS, &stations)
        .map_err(|e| lang.fill("the fit failed: {}", &[&e]));
    StandRun {
        of: (*settings, *params),
        result,
    }
}

/// The tab.
pub fn ui(app: &mut FluxgateLab, ui: &mut egui::Ui) {
    let lang = app.lang();
    ui.label(lang.tr(
        "A test stand turns the tool through known orientations; the readings of the sensor \
         as built, with noise, are fitted for the six build deviations, starting from the \
         layout the instrument believes (as `fluxgate calibrate` does). Use the fit as the \
         believed layout, and the other tabs show what the calibration leaves.",
    ));
    let settings = &mut app.state.calibration;
    egui::ComboBox::from_label(lang.tr("the stand's plan"))
        .selected_text(lang.tr(settings.plan.label()))
        .show_ui(ui, |ui| {
            for plan in StandPlan::ALL {
                ui.selectable_value(&mut settings.plan, plan, lang.tr(plan.label()));
            }
        });
    ui.horizontal(|ui| {
        let label = ui.label(lang.tr("reading noise, 1σ of the field"));
        ui.add(
            egui::DragValue::new(&mut settings.noise)
                .speed(1e-5)
                .range(0.0..=MAX_NOISE)
                .max_decimals(6),
        )
        .labelled_by(label.id);
        let label = ui.label(lang.tr("seed"));
        ui.add(egui::DragValue::new(&mut settings.seed))
            .labelled_by(label.id);
    });
    let settings = *settings;
    if ui
        .button(lang.tr("Take the stand's readings and fit"))
        .clicked()
    {
        app.stand = Some(run_stand(&settings, &app.state.params, lang));
    }
    let Some(run) = &app.stand else {
        return;
    };
    if run.of != (settings, app.state.params) {
        ui.label(
            RichText::new(lang.tr("The inputs changed since this fit: take the readings again."))
                .weak(),
        );
    }
    match &run.result {
        Err(why) => {
            ui.label(RichText::new(why).color(on_theme(WARN, ui)));
        }
        Ok(fit) => {
            let fit = fit.clone();
            let built = run.of.1.layout();
            results(ui, lang, &fit, &built);
            if ui
                .button(lang.tr("Use the fit as the believed layout"))
                .on_hover_text(lang.tr(
                    "The instrument believes the fitted deviations from now on (the section \
                     “The instrument believes…”)",
                ))
                .clicked()
            {
                app.state.params.believed = Some(LayoutDegrees::of(&fit.layout));
            }
        }
    }
}

/// The fit against the build: a table, the residual per station, the largest correlations.
fn results(ui: &mut egui::Ui, lang: Lang, fit: &Calibration, built: &fluxgate_model::Layout) {
    ui.label(lang.fill(
        "{} stations, {} iterations; residual rms {}",
        &[
            &fit.station_rms.len(),
            &fit.iterations,
            &format!("{:.2e}", fit.residual_rms),
        ],
    ));
    egui::Grid::new("calibration fit")
        .striped(true)
        .show(ui, |ui| {
            for h in [
                lang.tr("term"),
                lang.tr("believed"),
                lang.tr("fitted"),
                "1σ",
                lang.tr("as built"),
            ] {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            for p in &fit.parameters {
                let FitKey::Layout(key) = p.key else { continue };
                ui.label(key.symbol());
                for v in [p.nominal, p.estimate, p.sigma, built.get(key).degrees()] {
                    ui.monospace(format!("{v:+.4}°"));
                }
                ui.end_row();
            }
        });
    let bars: Vec<Bar> = fit
        .station_rms
        .iter()
        .enumerate()
        .map(|(i, r)| {
            #[allow(clippy::cast_precision_loss)]
            let x = (i + 1) as f64;
            Bar::new(x, *r)
        })
        .collect();
    Plot::new("calibration residuals")
        .height(120.0)
        .x_axis_label(lang.tr("station"))
        .y_axis_label(lang.tr("residual rms"))
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .show(ui, |plot| plot.bar_chart(BarChart::new("residuals", bars)));
    // The paper's symbols (Δβ1, δx, λ…), as in the table above.
    let symbol = |k: &FitKey| match k {
        FitKey::Layout(key) => key.symbol(),
        FitKey::Channel(key) => key.name(),
    };
    for (a, b, r) in fit.correlations.iter().take(3) {
        let mut text = lang.fill(
            "correlation {} ~ {}: {}",
            &[&symbol(a), &symbol(b), &format!("{r:+.2}")],
        );
        if r.abs() > NOT_SEPARABLE {
            text.push_str(lang.tr(" — not separable with these stations"));
        }
        ui.label(text);
    }
}
