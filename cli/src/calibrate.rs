//! `fluxgate calibrate`: the layout terms behind a test stand's readings
//! ([`fluxgate_review::calibrate`]), the fitted layout on stdout, a report on stderr or in a
//! file.

use std::fmt::Write as _;
use std::io::Read;
use std::path::PathBuf;

use fluxgate_model::{Angle, Reading, Readings};
use fluxgate_review::calibrate::stations_file::{self, StationsFileError};
use fluxgate_review::calibrate::{
    Calibration, DipInput, FitKey, NOT_SEPARABLE, StandStation, calibrate_field, calibrate_stand,
};
use fluxgate_review::profile::{Reference, ToolProfile};
use lexopt::prelude::*;
use serde_json::{Map, Value, json};

use crate::Fatal;
use crate::profiled::{self, ProfiledInput, ReferenceArgs, ReferenceFlags};
use crate::review_args::{dip_degrees, path, set_once, text};
use crate::table::RowWriter;

/// The report's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReportFormat {
    /// For a person.
    Text,
    /// For a program (the fields `docs/cli.md` lists).
    Json,
}

/// `fluxgate calibrate …`.
#[derive(Clone, Debug, PartialEq)]
pub struct CalibrateArgs {
    /// Stand (known orientations) or field (unknown).
    pub field: bool,
    /// The field mode's dip: `--dip D` (held, or the start when `dip` is in `--fit`).
    pub dip: Option<f64>,
    /// Whether the field mode fits the dip too (`dip` in `--fit`).
    pub fit_dip: bool,
    /// The nominal layout (the start, and every term not fitted).
    pub layout: PathBuf,
    /// The terms to fit.
    pub fit: Vec<FitKey>,
    /// Where the report goes (stderr when `None`).
    pub report: Option<PathBuf>,
    /// Its format.
    pub format: ReportFormat,
    /// `--profile P`: the stations file in a tool's own columns and units.
    pub profile: Option<String>,
    /// The reference magnitudes readings in units are divided by (`--place` also gives the
    /// field mode its dip).
    pub reference: Option<ReferenceArgs>,
}

/// Parses the options. `Ok(None)` means `--help`.
///
/// # Errors
/// A usage message.
pub fn parse(parser: &mut lexopt::Parser) -> Result<Option<CalibrateArgs>, String> {
    let (mut layout, mut fit, mut report, mut format, mut mode) = (None, None, None, None, None);
    let (mut dip, mut fit_dip) = (None, false);
    let (mut profile, mut flags) = (None, ReferenceFlags::default());
    while let Some(arg) = parser.next().map_err(|e| e.to_string())? {
        match arg {
            Short('h') | Long("help") => return Ok(None),
            Long("profile") => set_once(&mut profile, "--profile", text(parser)?)?,
            // `--dip` is the field mode's own (below).
            Long(flag) if flag != "dip" && ReferenceFlags::FLAGS.contains(&flag) => {
                let flag = flag.to_owned();
                flags.take(&flag, parser)?;
            }
            Long("layout") => path(parser, "--layout", &mut layout)?,
            Long("report") => path(parser, "--report", &mut report)?,
            Long("mode") => set_once(&mut mode, "--mode", text(parser)?)?,
            Long("dip") => dip_degrees(parser, &mut dip)?,
            Long("fit") => {
                let value = text(parser)?;
                fit_dip = value.split(',').any(|k| k.trim() == "dip");
                let keys = value
                    .split(',')
                    .filter(|k| k.trim() != "dip")
                    .map(|k| {
                        FitKey::parse(k.trim()).ok_or_else(|| {
                            format!(
                                "--fit: `{}` is not a term the fit can estimate (dbeta1, dbeta2, \
                                 delta_x, delta_y, lambda, epsilon, bias_x … gscale_z; beta1 and \
                                 beta2 enter only with dbeta1 and dbeta2)",
                                crate::angles::short(k.trim())
                            )
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                set_once(&mut fit, "--fit", keys)?;
            }
            Long("report-format") => {
                let value = text(parser)?;
                let parsed = match value.as_str() {
                    "text" => ReportFormat::Text,
                    "json" => ReportFormat::Json,
                    _ => {
                        return Err(format!(
                            "--report-format: `{}` is not text or json",
                            crate::angles::short(&value)
                        ));
                    }
                };
                set_once(&mut format, "--report-format", parsed)?;
            }
            _ => return Err(arg.unexpected().to_string()),
        }
    }
    let field = match mode.as_deref() {
        None | Some("stand") => false,
        Some("field") => true,
        Some(other) => {
            return Err(format!(
                "--mode: `{}` is not stand or field",
                crate::angles::short(other)
            ));
        }
    };
    let reference = flags.finish(false)?;
    let place_gives_dip = matches!(reference, Some(ReferenceArgs::Place(_)));
    if field && dip.is_none() && !place_gives_dip {
        return Err(
            "--mode field needs --dip D (the local dip, held fixed; with `dip` in \
                    --fit, where the fit starts) or --place LAT,LON,ALT_KM,DATE"
                .into(),
        );
    }
    if !field && (dip.is_some() || fit_dip) {
        return Err(
            "--dip and fitting `dip` are for --mode field: a stand's stations carry \
                    their own dip"
                .into(),
        );
    }
    Ok(Some(CalibrateArgs {
        field,
        dip,
        fit_dip,
        layout: layout.ok_or("missing required option --layout FILE (the nominal layout)")?,
        fit: fit.unwrap_or_else(|| FitKey::STAND_DEFAULT.to_vec()),
        report,
        format: format.unwrap_or(ReportFormat::Text),
        profile,
        reference,
    }))
}

/// Reads field stations: a CSV with the six readings' columns (others ignored).
///
/// # Errors
/// As [`read_stations`].
pub fn read_readings(input: impl Read) -> Result<Vec<Readings>, Fatal> {
    stations_file::read_field(input).map_err(|e| fatal(&e))
}

/// Reads the stations: a CSV with the ten [`stations_file::STAND_COLUMNS`] (others ignored).
///
/// # Errors
/// [`Fatal::Usage`] naming a missing column, the line and column of a value that is not a
/// finite number, text that is not CSV or not UTF-8 (its line), an input over
/// [`stations_file::MAX_BYTES`]; [`Fatal::Io`] when stdin cannot be read.
pub fn read_stations(input: impl Read) -> Result<Vec<StandStation>, Fatal> {
    stations_file::read_stand(input).map_err(|e| fatal(&e))
}

/// Stdin that could not be read is an I/O failure (exit status 1); anything wrong with what
/// it holds (not UTF-8, ragged rows, too large, a bad value) is a usage error (2), as a bad
/// layout file is.
fn fatal(e: &StationsFileError) -> Fatal {
    match e {
        StationsFileError::Csv { doing, .. } if *doing == stations_file::READING_INPUT => {
            Fatal::Io(e.to_string())
        }
        _ => Fatal::Usage(e.to_string()),
    }
}

/// Fits and returns the fitted layout file and the report.
///
/// # Errors
/// [`Fatal::Usage`] with the fit's own message.
pub fn run(
    args: &CalibrateArgs,
    nominal: &fluxgate_model::Layout,
    input: impl Read,
) -> Result<(String, String), Fatal> {
    let usage = |e: fluxgate_review::calibrate::CalibrationError| Fatal::Usage(e.to_string());
    let units = Units::of(args)?;
    let normalised;
    let input: Box<dyn Read> = match &units {
        None => Box::new(input),
        Some(units) => {
            normalised = units.normalised(input)?;
            Box::new(normalised.as_slice())
        }
    };
    let (fit, count) = if args.field {
        let readings = read_readings(input)?;
        let dip = args
            .dip
            .or_else(|| units.as_ref().and_then(|u| u.place_dip))
            .unwrap_or_default();
        let d = Angle::from_degrees(dip);
        let dip = if args.fit_dip {
            DipInput::Fitted(d)
        } else {
            DipInput::Known(d)
        };
        let fit = calibrate_field(nominal, &args.fit, &readings, dip).map_err(usage)?;
        (fit, readings.len())
    } else {
        let stations = read_stations(input)?;
        let fit = calibrate_stand(nominal, &args.fit, &stations).map_err(usage)?;
        (fit, stations.len())
    };
    let layout = fluxgate_review::layout_file::to_json(&fit.layout) + "\n";
    let mut report = match args.format {
        ReportFormat::Text => text_report(&fit, count),
        ReportFormat::Json => json_report(&fit, count),
    };
    if let Some(units) = &units {
        report = units.annotated(&fit, args.format, report);
    }
    Ok((layout, report))
}

/// Readings in a tool's own columns and units: the profile and the reference they are
/// divided by.
struct Units {
    profile: ToolProfile,
    reference: Reference,
    /// The dip at `--place`, for the field mode without `--dip`.
    place_dip: Option<f64>,
}

impl Units {
    /// The units the arguments ask for; `None` for today's normalised files.
    fn of(args: &CalibrateArgs) -> Result<Option<Self>, Fatal> {
        if args.profile.is_none() && args.reference.is_none() {
            return Ok(None);
        }
        let profile = profiled::profile(args.profile.as_deref())?;
        let (reference, place_dip) = match &args.reference {
            Some(r) => {
                let reference = profiled::reference(r)?;
                let dip = matches!(r, ReferenceArgs::Place(_)).then_some(reference.dip);
                (reference, dip)
            }
            None if profile.in_units() => {
                return Err(Fatal::Usage(
                    "readings in units are divided by the reference magnitudes before the fit: \
                     give --place LAT,LON,ALT_KM,DATE or --field-total NT [--gravity M_S2]"
                        .into(),
                ));
            }
            None => (Reference::UNIT, None),
        };
        Ok(Some(Self {
            profile,
            reference,
            place_dip,
        }))
    }

    /// The stations file rewritten in the model's columns and units, each record on its own
    /// line as in the input (so that a message names the input's line).
    fn normalised(&self, input: impl Read) -> Result<Vec<u8>, Fatal> {
        let mut rows = ProfiledInput::open(input, &self.profile)?;
        let mut bytes = Vec::new();
        let mut out = RowWriter::new(&mut bytes);
        let failed = |e: &std::io::Error| Fatal::Io(format!("rewriting the stations: {e}"));
        let mut heading = rows.passthrough_names();
        heading.extend(Reading::ALL.map(Reading::name));
        out.text_row(&heading).map_err(|e| failed(&e))?;
        let mut line = 2;
        while let Some(row) = rows.next_row()? {
            let raw = row.raw.map_err(Fatal::Usage)?;
            let model = self.profile.to_model(raw, &self.reference);
            (|| {
                while line < row.line {
                    out.end_row()?; // a blank line, skipped by the reader
                    line += 1;
                }
                for field in &row.passthrough {
                    out.text(field)?;
                }
                for x in model {
                    out.number(x)?;
                }
                out.end_row()
            })()
            .map_err(|e| failed(&e))?;
            line += 1;
        }
        Ok(bytes)
    }

    /// A bias in the profile's unit (see [`profiled::bias_in_unit`]).
    fn bias_in_unit(&self, key: FitKey, value: f64) -> Option<(f64, &'static str)> {
        profiled::bias_in_unit(&self.profile, &self.reference, key, value)
    }

    /// The report with each bias also in the profile's unit.
    fn annotated(&self, fit: &Calibration, format: ReportFormat, report: String) -> String {
        let biases: Vec<(FitKey, (f64, f64, &str))> = fit
            .parameters
            .iter()
            .filter_map(|p| {
                let (estimate, unit) = self.bias_in_unit(p.key, p.estimate)?;
                let (sigma, _) = self.bias_in_unit(p.key, p.sigma)?;
                Some((p.key, (estimate, sigma, unit)))
            })
            .collect();
        match format {
            ReportFormat::Json => {
                let Ok(mut value) = serde_json::from_str::<Value>(&report) else {
                    return report;
                };
                for (key, (estimate, sigma, unit)) in &biases {
                    value["parameters"][key.name()]["in_unit"] =
                        json!({"estimate": estimate, "sigma": sigma, "unit": unit});
                }
                serde_json::to_string_pretty(&value).unwrap_or(report) + "\n"
            }
            ReportFormat::Text => {
                let mut out = report;
                if !biases.is_empty() {
                    let _ = writeln!(
                        out,
                        "biases in the profile's units (the reference: {} nT, {} m/s2):",
                        fluxgate_review::shown::number(self.reference.field),
                        fluxgate_review::shown::number(self.reference.gravity)
                    );
                    for (key, (estimate, sigma, unit)) in &biases {
                        let _ = writeln!(
                            out,
                            "  {:<8} {estimate:+.2} {unit} ± {sigma:.2} {unit}",
                            key.name()
                        );
                    }
                }
                out
            }
        }
    }
}

/// The report as JSON: `{mode, stations, iterations, converged, residual_rms, parameters:
/// {KEY: {nominal, estimate, sigma}}, noise: [{sensor, sigma, dof}], correlations: [{a, b, r}],
/// outliers: [station, from 1]}`, and `dip: {start, estimate, sigma}` when the field mode
/// fitted it. `noise` is each sensor's residual 1σ as estimated (in the unit fields), with
/// its own degrees of freedom: every term's σ is scaled by its own sensor's.
#[must_use]
pub fn json_report(fit: &Calibration, stations: usize) -> String {
    let parameters: Map<String, Value> = fit
        .parameters
        .iter()
        .map(|p| {
            (
                p.key.name().to_owned(),
                json!({"nominal": p.nominal, "estimate": p.estimate, "sigma": p.sigma}),
            )
        })
        .collect();
    let correlations: Vec<Value> = fit
        .correlations
        .iter()
        .map(|(a, b, r)| json!({"a": a.name(), "b": b.name(), "r": r}))
        .collect();
    let outliers: Vec<usize> = fit.outliers.iter().map(|i| i + 1).collect();
    let noise: Vec<Value> = fit
        .noise
        .iter()
        .map(|n| json!({"sensor": n.sensor, "sigma": n.sigma, "dof": n.dof}))
        .collect();
    let mut report = json!({
        "mode": fit.mode.name(),
        "stations": stations,
        "iterations": fit.iterations,
        "converged": fit.converged,
        "residual_rms": fit.residual_rms,
        "parameters": parameters,
        "noise": noise,
        "correlations": correlations,
        "outliers": outliers,
    });
    if let Some(d) = fit.dip {
        report["dip"] = json!({"start": d.start, "estimate": d.estimate, "sigma": d.sigma});
    }
    serde_json::to_string_pretty(&report).unwrap_or_default() + "\n"
}

/// The report for a person.
#[must_use]
pub fn text_report(fit: &Calibration, stations: usize) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} calibration: {stations} stations, {} terms, {} iterations, {}",
        fit.mode.name(),
        fit.parameters.len(),
        fit.iterations,
        if fit.converged {
            "converged"
        } else {
            "NOT converged (iteration limit)"
        }
    );
    let _ = writeln!(
        out,
        "{:<10} {:>14} {:>14} {:>12} {:>14}",
        "term", "nominal", "estimate", "1 sigma", "change"
    );
    for p in &fit.parameters {
        let unit = if matches!(p.key, FitKey::Layout(_)) {
            "°"
        } else {
            ""
        };
        let _ = writeln!(
            out,
            "{:<10} {:>13.6}{unit:1} {:>13.6}{unit:1} {:>11.6}{unit:1} {:>+13.6}{unit:1}",
            p.key.name(),
            p.nominal,
            p.estimate,
            p.sigma,
            p.estimate - p.nominal
        );
    }
    if let Some(d) = fit.dip {
        let _ = writeln!(
            out,
            "{:<10} {:>13.6}° {:>13.6}° {:>11.6}° {:>+13.6}°",
            "dip",
            d.start,
            d.estimate,
            d.sigma,
            d.estimate - d.start
        );
    }
    let _ = write!(out, "residual rms {:.3e}; per channel", fit.residual_rms);
    for (name, rms) in &fit.channel_rms {
        let _ = write!(out, " {name} {rms:.3e}");
    }
    out.push('\n');
    for n in &fit.noise {
        let _ = writeln!(
            out,
            "{} noise {:.3e} ({:.1} degrees of freedom): the 1 sigma of the terms it reads",
            n.sensor, n.sigma, n.dof
        );
    }
    if fit.outliers.is_empty() {
        let _ = writeln!(
            out,
            "no outliers (no reading more than 3 sigma off the fit)"
        );
    } else {
        for &i in &fit.outliers {
            let _ = writeln!(
                out,
                "OUTLIER: station {} (line {}), rms {:.3e}: a reading more than 3 sigma off the fit",
                i + 1,
                i + 2,
                fit.station_rms[i]
            );
        }
    }
    for (a, b, r) in fit.correlations.iter().take(5) {
        let flag = if r.abs() > NOT_SEPARABLE {
            "  <- not separable with these stations"
        } else {
            ""
        };
        let _ = writeln!(
            out,
            "correlation {} ~ {}: {r:+.3}{flag}",
            a.name(),
            b.name()
        );
    }
    out
}
