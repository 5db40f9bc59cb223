//! `fluxgate`: the fluxgate azimuth sensor model on the command line.
//!
//! `fluxgate simulate` turns orientations into the six readings the instrument would give,
//! `fluxgate solve` turns readings back into angles. Both stream CSV from stdin to stdout,
//! one output row per input row, and both take the fluxgates' layout from a JSON file.
//! `fluxgate --help` documents the formats, conventions and exit codes; see [`help`].

mod angles;
mod args;
mod calibrate;
mod field;
mod help;
mod layout_file;
mod live;
mod profiled;
mod qc;
mod report;
mod review;
mod review_args;
mod simulate;
mod solve;
mod stations;
mod stream;
mod table;

use std::io::{self, Write};
use std::process::ExitCode;

use args::Command;

/// Why a run stopped before its end, and so which exit status it gets.
#[derive(Debug)]
pub enum Fatal {
    /// Bad flags, an unreadable or invalid layout (or one over 1 MB), input without the
    /// required columns (or a header over 64 kB), bad content of a file read whole (a
    /// stations file): exit status 2, nothing written.
    Usage(String),
    /// Reading stdin or writing stdout (or a report) failed, or a line over 64 kB stopped the
    /// stream (the rows before it written): exit status 1.
    Io(String),
    /// Stdout was closed by its reader (`fluxgate solve | head`): stop quietly, status 1.
    BrokenPipe,
}

impl Fatal {
    /// An I/O error while `doing` something, sorted into a broken pipe or a real failure.
    fn io(doing: &str, error: &io::Error) -> Self {
        if error.kind() == io::ErrorKind::BrokenPipe {
            Self::BrokenPipe
        } else {
            Self::Io(format!("{doing}: {error}"))
        }
    }

    /// The same for the csv crate's errors (which wrap I/O errors).
    fn csv(doing: &str, error: &csv::Error) -> Self {
        match error.kind() {
            csv::ErrorKind::Io(e) => Self::io(doing, e),
            _ => Self::Io(format!("{doing}: {error}")),
        }
    }
}

/// How a stream that reached its end went.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Summary {
    /// Data rows read (and written).
    pub rows: u64,
    /// Rows written with an error instead of (some of) their values.
    pub failed: u64,
    /// Line number of the first failed row, if any.
    pub first_failed_line: Option<u64>,
}

impl Summary {
    /// Counts one more row; `failed_at` is its line number when it failed.
    fn count(&mut self, failed_at: Option<u64>) {
        self.rows += 1;
        if let Some(line) = failed_at {
            self.failed += 1;
            self.first_failed_line.get_or_insert(line);
        }
    }
}

/// `eprintln!` that cannot panic: a stderr that cannot be written (closed, a full disk) loses
/// the line, and the exit status still says what happened.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

fn main() -> ExitCode {
    let command = match args::parse(std::env::args_os().skip(1)) {
        Ok(command) => command,
        Err(message) => {
            say!("fluxgate: {message}\n\n{}", help::USAGE_HINT);
            return ExitCode::from(2);
        }
    };
    let (name, result) = match command {
        Command::Help(text) => return print_stdout(text),
        Command::Version => {
            return print_stdout(&format!("fluxgate {}\n", env!("CARGO_PKG_VERSION")));
        }
        Command::Simulate {
            layout,
            profile,
            reference,
            noise,
        } => (
            "simulate",
            run_simulate(
                &layout,
                profile.as_deref(),
                reference.as_ref(),
                noise.as_ref(),
            ),
        ),
        Command::Solve {
            layout,
            method,
            declination,
            profile,
            reference,
            format,
        } => (
            "solve",
            run_solve(
                &layout,
                method,
                declination,
                (profile.as_deref(), format.as_deref()),
                reference.as_ref(),
            ),
        ),
        Command::Report(args) => ("report", run_report(&args).map(|()| Summary::default())),
        Command::Emit(args) => (
            "emit",
            live::emit(&args, io::stdout().lock()).map(|()| Summary::default()),
        ),
        Command::Sweep(args) => ("sweep", run_sweep(&args)),
        Command::Budget(args) => ("budget", run_budget(&args).map(|()| Summary::default())),
        Command::Housing(args) => ("housing", run_housing(&args).map(|()| Summary::default())),
        Command::Field => ("field", field::run(io::stdin().lock(), io::stdout().lock())),
        Command::Stations(args) => ("stations", run_stations(&args).map(|()| Summary::default())),
        Command::Qc(args) => ("qc", run_qc(&args)),
        Command::Calibrate(args) => (
            "calibrate",
            run_calibrate(&args).map(|()| Summary::default()),
        ),
    };
    match result {
        Ok(summary) if summary.failed == 0 => ExitCode::SUCCESS,
        Ok(summary) => {
            let first = summary.first_failed_line.unwrap_or_default();
            let (what, place) = match name {
                "solve" | "field" => ("rows have an error (see the `error` column)", "line"),
                "qc" => ("rows are undefined (see the `reason` column)", "line"),
                "sweep" => (
                    "grid points do not determine every angle (see the `error` column)",
                    "output line",
                ),
                _ => (
                    "rows could not be simulated (written as empty rows)",
                    "line",
                ),
            };
            say!(
                "fluxgate {name}: {} of {} {what}; the first is on {place} {first}",
                summary.failed,
                summary.rows
            );
            ExitCode::from(1)
        }
        Err(Fatal::Usage(message)) => {
            say!("fluxgate {name}: {message}");
            ExitCode::from(2)
        }
        Err(Fatal::Io(message)) => {
            say!("fluxgate {name}: {message}");
            ExitCode::from(1)
        }
        Err(Fatal::BrokenPipe) => ExitCode::from(1),
    }
}

fn run_simulate(
    layout_path: &std::path::Path,
    profile: Option<&str>,
    reference: Option<&profiled::ReferenceArgs>,
    noise: Option<&simulate::Noise>,
) -> Result<Summary, Fatal> {
    let layout = layout_file::read(layout_path).map_err(Fatal::Usage)?;
    let stderr = io::stderr();
    if profile.is_none() && reference.is_none() {
        return simulate::run(
            io::stdin(),
            io::stdout(),
            &layout,
            noise,
            &mut stderr.lock(),
        );
    }
    let profile = profiled::profile(profile)?;
    let reference = match reference {
        // Readings in fractions of |G| and |M| have no use for magnitudes: a reference given
        // for them would be ignored without a word.
        Some(_) if !profile.in_units() => {
            return Err(Fatal::Usage(
                "--place and --field-total give the magnitudes of readings in units, and \
                 without --profile (or with `normalised`) the readings are fractions of |G| \
                 and |M|: give --profile si or a profile file in units, or leave the \
                 reference out"
                    .into(),
            ));
        }
        Some(r) => profiled::reference(r)?,
        None if !profile.in_units() => fluxgate_review::profile::Reference::UNIT,
        None => {
            return Err(Fatal::Usage(
                "readings in units need the magnitudes: --place LAT,LON,ALT_KM,DATE or \
                 --field-total NT [--gravity M_S2]"
                    .into(),
            ));
        }
    };
    simulate::run_profiled(
        io::stdin().lock(),
        io::stdout().lock(),
        &layout,
        &profile,
        &reference,
        noise,
        &mut stderr.lock(),
    )
}

fn run_solve(
    layout_path: &std::path::Path,
    method: fluxgate_model::Method,
    declination: Option<f64>,
    (profile, format): (Option<&str>, Option<&str>),
    reference: Option<&profiled::ReferenceArgs>,
) -> Result<Summary, Fatal> {
    let layout = layout_file::read(layout_path).map_err(Fatal::Usage)?;
    let recovery = fluxgate_model::Recovery::new(method, &layout).map_err(|e| {
        Fatal::Usage(format!(
            "the {method} method cannot be used with the layout in {}: {e}",
            layout_path.display()
        ))
    })?;
    if let Some(name) = format {
        let format = live::format(name, profile)?;
        let reference = if let Some(r) = reference {
            profiled::reference(r)?
        } else {
            let units = match &format {
                fluxgate_review::line_protocol::LineFormat::Csv(p) => (**p).clone(),
                _ => fluxgate_review::profile::ToolProfile::si(),
            };
            profiled::unit_reference(&units, &layout).map_err(Fatal::Usage)?
        };
        return live::solve_lines(
            io::stdin().lock(),
            io::stdout().lock(),
            &recovery,
            format,
            &reference,
            declination,
            &mut io::stderr().lock(),
        );
    }
    if profile.is_none() && reference.is_none() {
        return solve::run(io::stdin(), io::stdout(), &recovery, declination);
    }
    let profile = profiled::profile(profile)?;
    let reference = match reference {
        Some(r) => profiled::reference(r)?,
        None => profiled::unit_reference(&profile, &layout).map_err(Fatal::Usage)?,
    };
    solve::run_profiled(
        io::stdin().lock(),
        io::stdout().lock(),
        &recovery,
        &profile,
        &reference,
        declination,
    )
}

fn run_qc(args: &qc::QcArgs) -> Result<Summary, Fatal> {
    let layout = layout_file::read(&args.layout).map_err(Fatal::Usage)?;
    let recovery = fluxgate_model::Recovery::new(args.method, &layout).map_err(|e| {
        Fatal::Usage(format!(
            "the {} method cannot be used with the layout in {}: {e}",
            args.method,
            args.layout.display()
        ))
    })?;
    let profile = profiled::profile(args.profile.as_deref())?;
    let reference = profiled::reference(&args.reference)?;
    let limits = match &args.limits {
        qc::LimitsArgs::Default => qc::LimitSource::Fixed(fluxgate_review::qc::Limits::default()),
        qc::LimitsArgs::File(path) => {
            let text = layout_file::read_text(path, "limits file").map_err(Fatal::Usage)?;
            qc::LimitSource::Fixed(
                fluxgate_review::qc::Limits::parse(&text)
                    .map_err(|e| Fatal::Usage(format!("limits file {}: {e}", path.display())))?,
            )
        }
        qc::LimitsArgs::FromTolerance(path) => {
            let text = layout_file::read_text(path, "tolerance file").map_err(Fatal::Usage)?;
            let tolerance = fluxgate_review::Tolerance::from_json(&text)
                .map_err(|e| Fatal::Usage(format!("tolerance file {}: {e}", path.display())))?;
            qc::LimitSource::Budget(Box::new((tolerance, layout)))
        }
    };
    qc::run(
        io::stdin().lock(),
        io::stdout().lock(),
        &recovery,
        &profile,
        &reference,
        &limits,
    )
}

fn run_report(args: &report::ReportArgs) -> Result<(), Fatal> {
    let text = report::run(args)?;
    match &args.output {
        Some(path) => std::fs::write(path, text)
            .map_err(|e| Fatal::Io(format!("writing the report to {}: {e}", path.display()))),
        None => io::stdout()
            .write_all(text.as_bytes())
            .map_err(|e| Fatal::io("writing the report", &e)),
    }
}

fn run_sweep(args: &review_args::SweepArgs) -> Result<Summary, Fatal> {
    let believed = layout_file::read(&args.believed).map_err(Fatal::Usage)?;
    let built = match &args.built {
        Some(path) => layout_file::read(path).map_err(Fatal::Usage)?,
        None => believed,
    };
    let instrument =
        fluxgate_review::Instrument::new(args.method, &built, &believed).map_err(|e| {
            Fatal::Usage(format!(
                "the {} method cannot be used with the layout in {}: {e}",
                args.method,
                args.believed.display()
            ))
        })?;
    let grid = fluxgate_review::Grid::new(args.alpha, args.theta, args.phi, args.dip)
        .map_err(|e| Fatal::Usage(e.to_string()))?;
    review::run_sweep(io::stdout().lock(), &instrument, &grid)
}

fn run_budget(args: &review_args::BudgetArgs) -> Result<(), Fatal> {
    let believed = layout_file::read(&args.layout).map_err(Fatal::Usage)?;
    let text = layout_file::read_text(&args.tolerance, "tolerance file").map_err(Fatal::Usage)?;
    let tolerance = fluxgate_review::Tolerance::from_json(&text)
        .map_err(|e| Fatal::Usage(format!("tolerance file {}: {e}", args.tolerance.display())))?;
    let spec = fluxgate_review::BudgetSpec {
        believed,
        tolerance,
        method: args.method,
        samples: args.samples,
        seed: args.seed,
        theta_deg: args.theta,
        dip_deg: args.dip,
    };
    review::run_budget(io::stdout().lock(), &spec, args.output, &mut io::stderr())
}

fn run_calibrate(args: &calibrate::CalibrateArgs) -> Result<(), Fatal> {
    let nominal = layout_file::read(&args.layout).map_err(Fatal::Usage)?;
    let (layout, report) = calibrate::run(args, &nominal, io::stdin().lock())?;
    match &args.report {
        Some(path) => std::fs::write(path, &report)
            .map_err(|e| Fatal::Io(format!("writing the report to {}: {e}", path.display())))?,
        None => io::stderr()
            .write_all(report.as_bytes())
            .map_err(|e| Fatal::io("writing the report", &e))?,
    }
    io::stdout()
        .write_all(layout.as_bytes())
        .map_err(|e| Fatal::io("writing the fitted layout", &e))
}

fn run_stations(args: &stations::StationsArgs) -> Result<(), Fatal> {
    let (csv, report) = stations::run(args)?;
    if let Some(report) = report {
        io::stderr()
            .write_all(report.as_bytes())
            .map_err(|e| Fatal::io("writing the report", &e))?;
    }
    io::stdout()
        .write_all(csv.as_bytes())
        .map_err(|e| Fatal::io("writing the plan", &e))
}

fn run_housing(args: &review_args::HousingArgs) -> Result<(), Fatal> {
    let core = fluxgate_review::Core::new(args.length, args.diameter)
        .map_err(|e| Fatal::Usage(e.to_string()))?;
    let spec = match &args.budget {
        None => None,
        Some(b) => {
            let believed = layout_file::read(&b.layout).map_err(Fatal::Usage)?;
            let text =
                layout_file::read_text(&b.tolerance, "tolerance file").map_err(Fatal::Usage)?;
            let tolerance = fluxgate_review::Tolerance::from_json(&text).map_err(|e| {
                Fatal::Usage(format!("tolerance file {}: {e}", b.tolerance.display()))
            })?;
            Some(fluxgate_review::BudgetSpec {
                believed,
                tolerance,
                method: b.method,
                samples: b.samples,
                seed: b.seed,
                theta_deg: b.theta,
                dip_deg: b.dip,
            })
        }
    };
    review::run_housing(io::stdout().lock(), &core, &args.beta, spec.as_ref())
}

fn print_stdout(text: &str) -> ExitCode {
    let mut out = io::stdout();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(_) => ExitCode::from(1),
    }
}
