//! The analyses' data as files (CSV, JSON), written by the same code as `fluxgate`'s output
//! ([`fluxgate_review::table`]) over the same grids, so each file is, byte for byte, what the
//! command it names prints — the command comes with it, to reproduce or extend the run with
//! the layout files the File menu saves.

use std::io;

use fluxgate_model::Method;
use fluxgate_review::table::{HOUSING_ERROR_COLUMNS, RowWriter, SWEEP_COLUMNS};
use fluxgate_review::{
    BudgetSpec, Core, Grid, Instrument, Span, TILT_TRIALS, Trials, sweep, tilt_p95,
};

use crate::analysis::{SweepAxis, map_grid, sweep_grid};
use crate::budget_job::BudgetJob;
use crate::calibration_run::{CalibrationRun, Stations};
use crate::files::LayoutTarget;
use crate::i18n::tx;
use crate::messages::layout_error;
use crate::notice::Said;
use crate::params::Params;

/// A file to hand to the user, and the `fluxgate` command that prints the same.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Export {
    /// The file's name.
    pub name: String,
    /// Its contents.
    pub bytes: Vec<u8>,
    /// The command line whose output it is (`layout-built.json` etc. as the File menu saves
    /// them; `tolerance.json` as the budget panel saves it).
    pub command: String,
}

fn csv(write: impl FnOnce(&mut RowWriter<&mut Vec<u8>>) -> io::Result<()>) -> Vec<u8> {
    let mut bytes = Vec::new();
    let mut out = RowWriter::new(&mut bytes);
    // Writing into memory cannot fail.
    let _ = write(&mut out);
    bytes
}

fn layouts() -> String {
    format!(
        "--layout {} --built {}",
        LayoutTarget::Believed.file_name(),
        LayoutTarget::Built.file_name()
    )
}

fn sweep_file(
    params: &Params,
    method: Method,
    grid: &Grid,
    name: String,
    spans: &str,
) -> Result<Export, Said> {
    let instrument =
        Instrument::new(method, &params.layout(), &params.believed_layout()).map_err(|e| {
            Said::new(move |l| {
                l.fill(
                    "the {} method: {}",
                    &[&l.tr(method.name()), &layout_error(l, &e)],
                )
            })
        })?;
    let bytes = csv(|out| {
        out.text_row(&SWEEP_COLUMNS)?;
        for (point, outcome) in sweep(&instrument, grid) {
            out.sweep_row(&point, &outcome)?;
        }
        Ok(())
    });
    Ok(Export {
        name,
        bytes,
        command: format!(
            "fluxgate sweep {} --method {} {spans}",
            layouts(),
            method.name()
        ),
    })
}

/// The sweep panel's data for `method`: every quantity's error along `axis`.
///
/// # Errors
/// Why the method cannot be used with the believed layout.
pub fn sweep_csv(params: &Params, axis: SweepAxis, method: Method) -> Result<Export, String> {
    sweep_export(params, axis, method).map_err(|why| why.english())
}

/// [`sweep_csv`], saying why not in English and in `lang`.
///
/// # Errors
/// As [`sweep_csv`].
pub fn sweep_export(params: &Params, axis: SweepAxis, method: Method) -> Result<Export, Said> {
    let grid = sweep_grid(params, axis).ok_or_else(|| Said::tr(tx("the sweep's grid is empty")))?;
    let at = |a: SweepAxis, value: f64| {
        if a == axis {
            axis.span_text().to_owned()
        } else {
            value.to_string()
        }
    };
    let spans = format!(
        "--alpha {} --theta {} --phi {} --dip {}",
        at(SweepAxis::Alpha, params.alpha),
        at(SweepAxis::Theta, params.theta),
        at(SweepAxis::Phi, params.phi),
        params.dip
    );
    let name = format!("fluxgate-sweep-{}-{}.csv", axis.name(), method.name());
    sweep_file(params, method, &grid, name, &spans)
}

/// The map's data for `method`: every quantity's error at each 1° cell's centre.
///
/// # Errors
/// Why the method cannot be used with the believed layout.
pub fn map_csv(params: &Params, method: Method) -> Result<Export, String> {
    map_export(params, method).map_err(|why| why.english())
}

/// [`map_csv`], saying why not in English and in `lang`.
///
/// # Errors
/// As [`map_csv`].
pub fn map_export(params: &Params, method: Method) -> Result<Export, Said> {
    let grid = map_grid(params).ok_or_else(|| Said::tr(tx("the map's grid is empty")))?;
    let spans = format!(
        "--alpha 0.5:359.5:1 --theta 0.5:179.5:1 --phi {} --dip {}",
        params.phi, params.dip
    );
    let name = format!("fluxgate-map-{}.csv", method.name());
    sweep_file(params, method, &grid, name, &spans)
}

fn budget_command(spec: &BudgetSpec, output: &str) -> String {
    let (lo, hi) = spec.theta_deg;
    format!(
        "fluxgate budget --layout {} --tolerance tolerance.json --method {} --samples {} \
         --seed {} --theta {lo}:{hi} --dip {} --output {output}",
        LayoutTarget::Believed.file_name(),
        spec.method.name(),
        spec.samples,
        spec.seed,
        spec.dip_deg
    )
}

/// The budget's summary, once its whole run has finished.
#[must_use]
pub fn budget_summary_csv(job: &BudgetJob) -> Option<Export> {
    let summary = job.summary()?;
    Some(Export {
        name: "fluxgate-budget-summary.csv".to_owned(),
        bytes: csv(|out| out.summary_table(&summary.quantities)),
        command: budget_command(job.spec(), "summary"),
    })
}

/// The budget's contributions, once every term has run alone.
#[must_use]
pub fn budget_contributions_csv(job: &BudgetJob) -> Option<Export> {
    if !job.is_done() {
        return None;
    }
    Some(Export {
        name: "fluxgate-budget-contributions.csv".to_owned(),
        bytes: csv(|out| out.contributions_table(job.contributions())),
        command: budget_command(job.spec(), "contributions"),
    })
}

/// Every trial of the budget of `spec`, drawn again (the same seed draws the same trials).
///
/// # Errors
/// The engine's reason for refusing `spec`.
pub fn budget_samples_csv(spec: &BudgetSpec) -> Result<Export, String> {
    budget_samples_export(spec).map_err(|why| why.english())
}

/// [`budget_samples_csv`], saying why not in English and in `lang`.
///
/// # Errors
/// As [`budget_samples_csv`].
pub fn budget_samples_export(spec: &BudgetSpec) -> Result<Export, Said> {
    let trials = Trials::new(spec, false)
        .map_err(|e| Said::new(move |l| crate::messages::budget_error(l, &e)))?;
    Ok(Export {
        name: "fluxgate-budget-samples.csv".to_owned(),
        bytes: csv(|out| {
            out.text_row(&SWEEP_COLUMNS)?;
            for trial in trials {
                out.sample_row(&trial, spec.dip_deg)?;
            }
            Ok(())
        }),
        command: budget_command(spec, "samples"),
    })
}

/// The budget's tolerance as `fluxgate budget --tolerance` reads it.
#[must_use]
pub fn tolerance_file(spec: &BudgetSpec) -> Export {
    Export {
        name: "tolerance.json".to_owned(),
        bytes: (spec.tolerance.to_json() + "\n").into_bytes(),
        command: budget_command(spec, "summary"),
    }
}

/// The tilts of the housing table: the bore plot's, 0° to 80° by 1°.
pub const HOUSING_BETA: &str = "0:80:1";

/// The housing table of `core` over [`HOUSING_BETA`], with the p95 |α error| the Housing tab
/// plots: `base`'s budget (the Budget tab's tolerance and method) at [`TILT_TRIALS`] trials
/// with β1 = β2 = each tilt ([`tilt_p95`]; empty where undefined).
///
/// # Errors
/// The engine's reason for refusing a tilt.
pub fn housing_csv(core: &Core, base: &BudgetSpec) -> Result<Export, String> {
    let beta = Span::range(0.0, 80.0, 1.0).map_err(|e| e.to_string())?;
    let fits = beta
        .values()
        .map(|b| core.fit(b).map_err(|e| e.to_string()))
        .collect::<Result<Vec<_>, _>>()?;
    let spec = BudgetSpec {
        samples: TILT_TRIALS,
        ..*base
    };
    let (lo, hi) = spec.theta_deg;
    Ok(Export {
        name: "fluxgate-housing.csv".to_owned(),
        bytes: csv(|out| {
            out.text_row(&HOUSING_ERROR_COLUMNS)?;
            for fit in &fits {
                out.housing_error_row(fit, tilt_p95(&spec, fit.beta_deg))?;
            }
            Ok(())
        }),
        command: format!(
            "fluxgate housing --length {} --diameter {} --beta {HOUSING_BETA} --layout {} \
             --tolerance tolerance.json --method {} --samples {} --seed {} --theta {lo}:{hi} \
             --dip {}",
            core.length(),
            core.diameter(),
            LayoutTarget::Believed.file_name(),
            spec.method.name(),
            spec.samples,
            spec.seed,
            spec.dip_deg
        ),
    })
}

/// The calibration's stations as `fluxgate calibrate` reads them: a stand's orientations and
/// readings (`alpha,theta,phi,dip,gx,…,Fz`), or a field survey's readings alone.
///
/// # Errors
/// When there has been no fit.
pub fn stations_csv(run: Option<&CalibrationRun>) -> Result<Export, Said> {
    use fluxgate_review::calibrate::stations_file::{FIELD_COLUMNS, STAND_COLUMNS};
    let run = run.ok_or_else(|| Said::tr(tx("there are no stations yet: fit first")))?;
    let bytes = csv(|out| match &run.stations {
        Stations::Stand(stations) => {
            out.text_row(&STAND_COLUMNS)?;
            for s in stations {
                let o = &s.orientation;
                for v in [o.azimuth, o.zenith, o.visir, s.dip] {
                    out.number(v.degrees())?;
                }
                for v in s.readings.to_array() {
                    out.number(v)?;
                }
                out.end_row()?;
            }
            Ok(())
        }
        Stations::Field(readings, _) => {
            out.text_row(&FIELD_COLUMNS)?;
            for r in readings {
                for v in r.to_array() {
                    out.number(v)?;
                }
                out.end_row()?;
            }
            Ok(())
        }
    });
    Ok(Export {
        name: STATIONS_FILE.to_owned(),
        bytes,
        command: String::new(),
    })
}

/// The name the stations are saved under.
pub const STATIONS_FILE: &str = "calibration-stations.csv";

/// The `fluxgate calibrate` command that fits the saved stations as the tab did, and prints the
/// fitted layout.
fn calibrate_command(run: &CalibrationRun) -> String {
    let (settings, params) = (&run.of.0, &run.of.1);
    let mut fit: Vec<&str> = settings.fit.keys().iter().map(|k| k.name()).collect();
    let mut mode = String::new();
    if settings.field {
        if settings.fit_dip {
            fit.push("dip");
        }
        mode = format!(" --mode field --dip {}", params.dip);
    }
    format!(
        "fluxgate calibrate --layout {}{mode} --fit {} < {STATIONS_FILE}",
        LayoutTarget::Believed.file_name(),
        fit.join(",")
    )
}

/// The fitted layout, every key, as `fluxgate calibrate` writes it on stdout.
///
/// # Errors
/// When there is no fit.
pub fn fitted_layout(run: Option<&CalibrationRun>) -> Result<Export, Said> {
    let fit = run
        .and_then(|r| r.result.as_ref())
        .and_then(|r| r.as_ref().ok())
        .ok_or_else(|| Said::tr(tx("there is no fit yet: fit first")))?;
    Ok(Export {
        name: "layout-fitted.json".to_owned(),
        bytes: (fluxgate_review::layout_file::to_json(&fit.layout) + "\n").into_bytes(),
        command: run.map(calibrate_command).unwrap_or_default(),
    })
}
