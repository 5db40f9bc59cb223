//! `fluxgate sweep`, `budget` and `housing`: the design-review engine's tables as CSV.
//!
//! Everything is checked before the first byte is written, so a usage error leaves stdout
//! empty; the tables are then streamed row by row.

use std::io::{self, BufWriter, Write};

use fluxgate_review::{
    BudgetSpec, Core, Grid, Instrument, Span, Trials, budget, contributions, sweep, tilt_p95,
};

use crate::review_args::BudgetOutput;
use crate::table::RowWriter;
use crate::{Fatal, Summary};

use fluxgate_review::table::{HOUSING_COLUMNS, HOUSING_ERROR_COLUMNS, SWEEP_COLUMNS};

fn write_failed(e: &io::Error) -> Fatal {
    Fatal::io("writing the output", e)
}

/// A buffered table writer over `output`.
fn table<W: Write>(output: W) -> RowWriter<BufWriter<W>> {
    RowWriter::new(BufWriter::with_capacity(1 << 16, output))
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
            out.sweep_row(&point, &outcome)?;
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
            out.summary_table(&summary.quantities)
                .map_err(|e| write_failed(&e))?;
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
            (|| {
                out.text_row(&SWEEP_COLUMNS)?;
                for trial in trials {
                    out.sample_row(&trial, spec.dip_deg)?;
                }
                Ok(())
            })()
            .map_err(|e| write_failed(&e))?;
        }
        BudgetOutput::Contributions => {
            let rows = contributions(spec).map_err(|e| Fatal::Usage(e.to_string()))?;
            out.contributions_table(&rows)
                .map_err(|e| write_failed(&e))?;
        }
    }
    out.flush().map_err(|e| write_failed(&e))
}

/// Writes the housing table of `core` over the tilts `beta`; with `budget`, each row also has
/// the p95 |α error| of that budget at the row's tilt ([`fluxgate_review::tilt_p95`]).
///
/// # Errors
/// [`Fatal::Usage`] for a tilt the engine refuses (checked for the whole range before
/// anything is written); [`Fatal::Io`] or [`Fatal::BrokenPipe`] when writing fails.
pub fn run_housing<W: Write>(
    output: W,
    core: &Core,
    beta: &Span,
    budget: Option<&BudgetSpec>,
) -> Result<(), Fatal> {
    // The span is monotonic, so its ends bound every |β| in it.
    for end in [beta.start(), beta.value(beta.len() - 1)] {
        core.fit(end)
            .map_err(|e| Fatal::Usage(format!("--beta: {e}")))?;
    }
    let mut out = table(output);
    (|| {
        if budget.is_some() {
            out.text_row(&HOUSING_ERROR_COLUMNS)?;
        } else {
            out.text_row(&HOUSING_COLUMNS)?;
        }
        for b in beta.values() {
            let fit = core
                .fit(b)
                .map_err(|e| io::Error::other(format!("--beta: {e}")))?;
            match budget {
                Some(spec) => out.housing_error_row(&fit, tilt_p95(spec, b))?,
                None => out.housing_row(&fit)?,
            }
        }
        out.flush()
    })()
    .map_err(|e| write_failed(&e))
}
