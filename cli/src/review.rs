//! `fluxgate sweep`, `budget` and `housing`: the design-review engine's tables as CSV.
//!
//! Everything is checked before the first byte is written, so a usage error leaves stdout
//! empty; the tables are then streamed row by row.

use std::io::{self, BufWriter, Write};

use fluxgate_review::{
    BudgetSpec, Contribution, Core, Grid, Instrument, QuantitySummary, Span, Trials, budget,
    contributions, sweep,
};

use crate::review_args::BudgetOutput;
use crate::table::RowWriter;
use crate::{Fatal, Summary};

/// `fluxgate sweep`'s columns: the grid point, then `recovered − true` per quantity.
pub const SWEEP_COLUMNS: [&str; 10] = [
    "alpha",
    "theta",
    "phi",
    "dip",
    "err_alpha",
    "err_theta",
    "err_phi",
    "err_dip",
    "err_toolface_mag",
    "error",
];

/// `fluxgate budget --output summary`'s columns.
pub const SUMMARY_COLUMNS: [&str; 10] = [
    "quantity",
    "samples",
    "mean",
    "std",
    "rms",
    "p50_abs",
    "p95_abs",
    "p99_abs",
    "max_abs",
    "linear_rms",
];

/// `fluxgate budget --output contributions`'s columns.
pub const CONTRIBUTION_COLUMNS: [&str; 7] = [
    "term",
    "rms_alpha",
    "p95_abs_alpha",
    "rms_theta",
    "p95_abs_theta",
    "linear_rms_alpha",
    "linear_rms_theta",
];

/// `fluxgate housing`'s columns.
pub const HOUSING_COLUMNS: [&str; 4] = ["beta", "inner_diameter", "axial_extent", "noise_gain"];

fn write_failed(e: &io::Error) -> Fatal {
    Fatal::io("writing the output", e)
}

/// A buffered table writer over `output`.
fn table<W: Write>(output: W) -> RowWriter<BufWriter<W>> {
    RowWriter::new(BufWriter::with_capacity(1 << 16, output))
}

fn maybe<W: Write>(out: &mut RowWriter<W>, value: Option<f64>) -> io::Result<()> {
    match value {
        Some(x) => out.number(x),
        None => out.empty(),
    }
}

/// One row of errors: the five `err_…` cells and the `error` text.
fn error_cells<W: Write>(
    out: &mut RowWriter<W>,
    errors: &fluxgate_review::AngleErrors,
    error: Option<&fluxgate_model::SolveError>,
) -> io::Result<()> {
    for e in errors.to_array() {
        maybe(out, e)?;
    }
    out.text(&error.map(ToString::to_string).unwrap_or_default())
}

/// Writes the sweep of `instrument` over `grid`. A point where some angle is undefined keeps
/// its row, with those cells empty and `error` saying why; it counts as a failed row.
///
/// # Errors
/// [`Fatal::Io`] or [`Fatal::BrokenPipe`] when writing fails.
pub fn run_sweep<W: Write>(
    output: W,
    instrument: &Instrument,
    grid: &Grid,
) -> Result<Summary, Fatal> {
    let mut out = table(output);
    let mut summary = Summary::default();
    (|| {
        out.text_row(&SWEEP_COLUMNS)?;
        for (line, (point, outcome)) in (2..).zip(sweep(instrument, grid)) {
            for x in [point.alpha, point.theta, point.phi, point.dip] {
                out.number(x)?;
            }
            error_cells(&mut out, &outcome.errors, outcome.error.as_ref())?;
            out.end_row()?;
            summary.count(outcome.error.is_some().then_some(line));
        }
        out.flush()
    })()
    .map_err(|e| write_failed(&e))?;
    Ok(summary)
}

/// Writes the budget of `spec` in the form `what`; notes (trials where a quantity was
/// undefined) go to `notes`.
///
/// # Errors
/// [`Fatal::Usage`] for a spec the engine refuses (before anything is written);
/// [`Fatal::Io`] or [`Fatal::BrokenPipe`] when writing fails.
pub fn run_budget<W: Write>(
    output: W,
    spec: &BudgetSpec,
    what: BudgetOutput,
    notes: &mut dyn Write,
) -> Result<(), Fatal> {
    let trials = Trials::new(spec, false).map_err(|e| Fatal::Usage(e.to_string()))?;
    let mut out = table(output);
    match what {
        BudgetOutput::Summary => {
            let summary = budget(spec).map_err(|e| Fatal::Usage(e.to_string()))?;
            write_summary(&mut out, &summary.quantities).map_err(|e| write_failed(&e))?;
            let lost: Vec<String> = summary
                .quantities
                .iter()
                .filter(|q| q.samples < summary.trials)
                .map(|q| format!("{} in {}", q.quantity.name(), summary.trials - q.samples))
                .collect();
            if !lost.is_empty() {
                // A failed note is not worth failing the run for.
                let _ = writeln!(
                    notes,
                    "fluxgate budget: of {} trials, some did not determine every angle \
                     (vertical, pointing up, or no horizontal field): {}; those trials are \
                     left out of that quantity's figures (see `samples`)",
                    summary.trials,
                    lost.join(", ")
                );
            }
        }
        BudgetOutput::Samples => {
            write_samples(&mut out, trials, spec.dip_deg).map_err(|e| write_failed(&e))?;
        }
        BudgetOutput::Contributions => {
            let rows = contributions(spec).map_err(|e| Fatal::Usage(e.to_string()))?;
            write_contributions(&mut out, &rows).map_err(|e| write_failed(&e))?;
        }
    }
    out.flush().map_err(|e| write_failed(&e))
}

fn write_summary<W: Write>(out: &mut RowWriter<W>, lines: &[QuantitySummary]) -> io::Result<()> {
    out.text_row(&SUMMARY_COLUMNS)?;
    for line in lines {
        out.text(line.quantity.name())?;
        out.integer(line.samples)?;
        let stats = line.stats;
        for value in [
            stats.map(|s| s.mean),
            stats.map(|s| s.std),
            stats.map(|s| s.rms),
            stats.map(|s| s.p50_abs),
            stats.map(|s| s.p95_abs),
            stats.map(|s| s.p99_abs),
            stats.map(|s| s.max_abs),
            line.linear_rms,
        ] {
            maybe(out, value)?;
        }
        out.end_row()?;
    }
    Ok(())
}

fn write_samples<W: Write>(out: &mut RowWriter<W>, trials: Trials, dip: f64) -> io::Result<()> {
    out.text_row(&SWEEP_COLUMNS)?;
    for trial in trials {
        let o = trial.orientation;
        for x in [
            o.azimuth.degrees(),
            o.zenith.degrees(),
            o.visir.degrees(),
            dip,
        ] {
            out.number(x)?;
        }
        error_cells(out, &trial.errors, trial.error.as_ref())?;
        out.end_row()?;
    }
    Ok(())
}

fn write_contributions<W: Write>(out: &mut RowWriter<W>, rows: &[Contribution]) -> io::Result<()> {
    out.text_row(&CONTRIBUTION_COLUMNS)?;
    for row in rows {
        out.text(row.term.name())?;
        let (a, t) = (row.azimuth, row.zenith);
        for value in [
            a.stats.map(|s| s.rms),
            a.stats.map(|s| s.p95_abs),
            t.stats.map(|s| s.rms),
            t.stats.map(|s| s.p95_abs),
            a.linear_rms,
            t.linear_rms,
        ] {
            maybe(out, value)?;
        }
        out.end_row()?;
    }
    Ok(())
}

/// Writes the housing table of `core` over the tilts `beta`.
///
/// # Errors
/// [`Fatal::Usage`] for a tilt the engine refuses (checked for the whole range before
/// anything is written); [`Fatal::Io`] or [`Fatal::BrokenPipe`] when writing fails.
pub fn run_housing<W: Write>(output: W, core: &Core, beta: &Span) -> Result<(), Fatal> {
    // The span is monotonic, so its ends bound every |β| in it.
    for end in [beta.start(), beta.value(beta.len() - 1)] {
        core.fit(end)
            .map_err(|e| Fatal::Usage(format!("--beta: {e}")))?;
    }
    let mut out = table(output);
    (|| {
        out.text_row(&HOUSING_COLUMNS)?;
        for b in beta.values() {
            let fit = core
                .fit(b)
                .map_err(|e| io::Error::other(format!("--beta: {e}")))?;
            for x in [
                fit.beta_deg,
                fit.inner_diameter,
                fit.axial_extent,
                fit.noise_gain,
            ] {
                out.number(x)?;
            }
            out.end_row()?;
        }
        out.flush()
    })()
    .map_err(|e| write_failed(&e))
}
