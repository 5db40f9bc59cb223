//! `fluxgate qc`: the survey's gross-error check ([`fluxgate_review::qc`]). Each station's
//! measured total gravity, total field and dip against the Earth's at the place (WMM2025 and
//! WGS 84 normal gravity) or numbers given, within limits; one output row per input row,
//! the columns the profile does not use copied ahead of the results.

use std::io::{Read, Write};
use std::path::PathBuf;

use csv::ByteRecord;
use fluxgate_model::{Angle, Method, Readings, Recovery};
use fluxgate_review::Tolerance;
use fluxgate_review::gravity::normal_gravity;
use fluxgate_review::place::{Place, field_at, parse_date};
use fluxgate_review::profile::{Reference, STANDARD_GRAVITY, ToolProfile};
use fluxgate_review::qc::{Limits, StationQc, Status, check, limits_from};
use lexopt::prelude::*;

use crate::review_args::{dip_degrees, method, path, set_once, text};
use crate::table::{self, RowWriter};
use crate::{Fatal, Summary, layout_file};

/// The results' columns, after the passthrough columns.
pub const OUTPUT: [&str; 14] = [
    "alpha",
    "theta",
    "phi",
    "dip",
    "gtotal",
    "btotal",
    "d_gtotal",
    "d_btotal",
    "d_dip",
    "lim_gtotal",
    "lim_btotal",
    "lim_dip",
    "status",
    "reason",
];

/// Where the reference comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum ReferenceArgs {
    /// `--place LAT,LON,ALT_KM,DATE`: WMM2025 and normal gravity there.
    Place(Place),
    /// `--field-total NT --dip DEG [--gravity M_S2]`.
    Given(Reference),
}

/// `fluxgate qc …`.
#[derive(Clone, Debug, PartialEq)]
pub struct QcArgs {
    /// The believed layout.
    pub layout: PathBuf,
    /// The recovery method (exact by default).
    pub method: Method,
    /// A built-in profile's name or a profile file (`normalised` by default).
    pub profile: Option<String>,
    /// The reference.
    pub reference: ReferenceArgs,
    /// Where the limits come from.
    pub limits: LimitsArgs,
}

/// Where the limits come from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LimitsArgs {
    /// The defaults: 2.5 mg, 300 nT, 0.45°.
    Default,
    /// `--limits FILE`.
    File(PathBuf),
    /// `--limits-from TOLERANCE_FILE`: each station's own, 3σ of its tolerance budget.
    FromTolerance(PathBuf),
}

/// The limits a run holds each station to.
#[derive(Clone, Debug)]
pub enum LimitSource {
    /// The same for every station.
    Fixed(Limits),
    /// 3σ of this tolerance around the believed layout, at each station's orientation.
    Budget(Box<(Tolerance, fluxgate_model::Layout)>),
}

/// Parses the options. `Ok(None)` means `--help`.
///
/// # Errors
/// A usage message.
pub fn parse(parser: &mut lexopt::Parser) -> Result<Option<QcArgs>, String> {
    let (mut layout, mut m, mut profile) = (None, None, None);
    let (mut limits, mut limits_from) = (None, None);
    let (mut place, mut total, mut dip, mut gravity) = (None, None, None, None);
    while let Some(arg) = parser.next().map_err(|e| e.to_string())? {
        match arg {
            Short('h') | Long("help") => return Ok(None),
            Long("layout") => path(parser, "--layout", &mut layout)?,
            Long("method") => method(parser, &mut m)?,
            Long("profile") => set_once(&mut profile, "--profile", text(parser)?)?,
            Long("limits") => path(parser, "--limits", &mut limits)?,
            Long("limits-from") => path(parser, "--limits-from", &mut limits_from)?,
            Long("place") => set_once(&mut place, "--place", place_of(&text(parser)?)?)?,
            Long("field-total") => {
                set_once(
                    &mut total,
                    "--field-total",
                    positive(parser, "--field-total", 1e6)?,
                )?;
            }
            Long("gravity") => {
                set_once(
                    &mut gravity,
                    "--gravity",
                    positive(parser, "--gravity", 100.0)?,
                )?;
            }
            Long("dip") => dip_degrees(parser, &mut dip)?,
            _ => return Err(arg.unexpected().to_string()),
        }
    }
    let reference = match (place, total, dip) {
        (Some(place), None, None) if gravity.is_none() => ReferenceArgs::Place(place),
        (None, Some(field), Some(dip)) => ReferenceArgs::Given(Reference {
            gravity: gravity.unwrap_or(STANDARD_GRAVITY),
            field,
            dip,
        }),
        (Some(_), _, _) => {
            return Err(
                "--place gives the reference: --field-total, --dip and --gravity go without it"
                    .into(),
            );
        }
        (None, _, _) => {
            return Err("missing the reference: --place LAT,LON,ALT_KM,DATE, or \
                        --field-total NT and --dip DEG (with --gravity M_S2 if not 9.80665)"
                .into());
        }
    };
    let limits = match (limits, limits_from) {
        (None, None) => LimitsArgs::Default,
        (Some(file), None) => LimitsArgs::File(file),
        (None, Some(file)) => LimitsArgs::FromTolerance(file),
        (Some(_), Some(_)) => {
            return Err(
                "--limits and --limits-from: give one (fixed limits, or each \
                        station's from a tolerance file)"
                    .into(),
            );
        }
    };
    Ok(Some(QcArgs {
        layout: layout.ok_or("missing required option --layout FILE")?,
        method: m.unwrap_or(Method::Exact),
        profile,
        reference,
        limits,
    }))
}

/// A positive number below `max` for `flag`.
fn positive(parser: &mut lexopt::Parser, flag: &str, max: f64) -> Result<f64, String> {
    let value = text(parser)?;
    value
        .trim()
        .parse::<f64>()
        .ok()
        .filter(|v| *v > 0.0 && *v < max)
        .ok_or_else(|| {
            format!(
                "{flag}: `{}` is not a positive number below {max}",
                crate::angles::short(&value)
            )
        })
}

/// `LAT,LON,ALT_KM,DATE`.
fn place_of(value: &str) -> Result<Place, String> {
    let parts: Vec<&str> = value.split(',').map(str::trim).collect();
    let [lat, lon, alt, date] = parts[..] else {
        return Err(format!(
            "--place: `{}` is not LAT,LON,ALT_KM,DATE (e.g. 57.1,-2.1,0,2026-06-01)",
            crate::angles::short(value)
        ));
    };
    let number = |name: &str, t: &str| {
        t.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                format!(
                    "--place: the {name} `{}` is not a number",
                    crate::angles::short(t)
                )
            })
    };
    Ok(Place {
        latitude_deg: number("latitude", lat)?,
        longitude_deg: number("longitude", lon)?,
        altitude_km: number("altitude", alt)?,
        date: parse_date(date).map_err(|e| format!("--place: {e}"))?,
    })
}

/// The reference the arguments give.
///
/// # Errors
/// [`Fatal::Usage`] for a place WMM2025 does not cover.
pub fn reference(args: &ReferenceArgs) -> Result<Reference, Fatal> {
    match args {
        ReferenceArgs::Given(r) => Ok(*r),
        ReferenceArgs::Place(place) => {
            let field = field_at(place).map_err(|e| Fatal::Usage(format!("--place: {e}")))?;
            Ok(Reference {
                gravity: normal_gravity(place.latitude_deg, place.altitude_km),
                field: field.total_nt,
                dip: field.dip_deg,
            })
        }
    }
}

/// A profile by name or from a file.
///
/// # Errors
/// [`Fatal::Usage`] naming the problem.
pub fn profile(name: Option<&str>) -> Result<ToolProfile, Fatal> {
    let Some(name) = name else {
        return Ok(ToolProfile::normalised());
    };
    if let Ok(p) = ToolProfile::built_in(name) {
        return Ok(p);
    }
    let path = std::path::Path::new(name);
    if !path.exists() {
        return Err(Fatal::Usage(format!(
            "--profile: {}",
            ToolProfile::built_in(name).unwrap_err()
        )));
    }
    let text = layout_file::read_text(path, "profile file").map_err(Fatal::Usage)?;
    ToolProfile::parse(&text)
        .map_err(|e| Fatal::Usage(format!("profile file {}: {e}", path.display())))
}

/// One station checked within the run's limits.
fn judged(
    readings: &Readings,
    recovery: &Recovery,
    reference: &Reference,
    limits: &LimitSource,
) -> StationQc {
    match limits {
        LimitSource::Fixed(limits) => check(readings, recovery, reference, limits),
        LimitSource::Budget(budget) => {
            let (tolerance, believed) = &**budget;
            // Measured first (the limits are the defaults' until the station's are known).
            let measured = check(readings, recovery, reference, &Limits::default());
            let own = measured
                .orientation()
                .and_then(|o| limits_from(tolerance, believed, recovery, &o, reference));
            match own {
                Some(own) => measured.within(&own),
                None if matches!(measured.status, Status::Undefined(_)) => StationQc {
                    limits: NO_LIMITS,
                    ..measured
                },
                None => StationQc {
                    limits: NO_LIMITS,
                    status: Status::Undefined(
                        "the tolerance file gives this station no limit (no term in it moves \
                         the total gravity, the total field or the dip here)"
                            .into(),
                    ),
                    ..measured
                },
            }
        }
    }
}

/// Limits not known (written as empty cells).
const NO_LIMITS: Limits = Limits {
    gtotal_mg: f64::NAN,
    btotal_nt: f64::NAN,
    dip_deg: f64::NAN,
};

/// Runs the check over `input`'s rows, writing the table to `output`.
///
/// # Errors
/// [`Fatal::Usage`] for a header without the profile's columns; [`Fatal::Io`] when reading or
/// writing fails.
pub fn run<R: Read, W: Write>(
    input: R,
    output: W,
    recovery: &Recovery,
    profile: &ToolProfile,
    reference: &Reference,
    limits: &LimitSource,
) -> Result<Summary, Fatal> {
    let mut reader = table::reader(input);
    let header = table::header(&mut reader)?;
    let names: Vec<String> = header
        .iter()
        .map(|f| String::from_utf8_lossy(f).trim().to_owned())
        .collect();
    let name_refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let at = profile
        .find(&name_refs)
        .map_err(|e| Fatal::Usage(e.to_string()))?;
    let passthrough: Vec<usize> = (0..names.len()).filter(|i| !at.contains(i)).collect();
    let mut out = RowWriter::new(std::io::BufWriter::new(output));
    let write_failed = |e: &std::io::Error| Fatal::io("writing the output", e);
    let mut heading: Vec<&str> = passthrough.iter().map(|&i| name_refs[i]).collect();
    heading.extend(OUTPUT);
    out.text_row(&heading).map_err(|e| write_failed(&e))?;
    let column_names = profile.column_names();
    let mut summary = Summary::default();
    let mut record = ByteRecord::new();
    while let Some(place) = table::next_record(&mut reader, &mut record)? {
        let line = place.line;
        let raw: Result<[f64; 6], String> = place.check().and_then(|()| {
            let mut raw = [0.0; 6];
            for (k, value) in raw.iter_mut().enumerate() {
                *value = table::cell(record.get(at[k]), column_names[k], line, || record.len())?;
            }
            Ok(raw)
        });
        let qc = raw.as_ref().ok().map(|raw| {
            let readings = Readings::from_array(profile.to_model(*raw, reference));
            judged(&readings, recovery, reference, limits)
        });
        (|| {
            for &i in &passthrough {
                let field = record.get(i).unwrap_or_default();
                out.text(String::from_utf8_lossy(field).trim())?;
            }
            if let Some(qc) = &qc {
                let a = qc.angles;
                for angle in [
                    a.azimuth.map(Angle::full_turn_degrees),
                    a.zenith.map(Angle::degrees),
                    a.visir.map(Angle::full_turn_degrees),
                    a.dip.map(Angle::degrees),
                    qc.gtotal,
                    qc.btotal,
                    qc.d_gtotal_mg,
                    qc.d_btotal_nt,
                    qc.d_dip_deg,
                ] {
                    out.maybe(angle)?;
                }
                let l = &qc.limits;
                for limit in [l.gtotal_mg, l.btotal_nt, l.dip_deg] {
                    out.maybe(limit.is_finite().then_some(limit))?;
                }
                out.text(qc.status.name())?;
                out.text(&qc.status.reason())?;
            } else {
                let why = raw.as_ref().err().map_or("", String::as_str);
                for _ in 0..12 {
                    out.empty()?;
                }
                out.text("undefined")?;
                out.text(why)?;
            }
            out.end_row()
        })()
        .map_err(|e| write_failed(&e))?;
        let undefined = qc.as_ref().is_none_or(|q| q.status.name() == "undefined");
        summary.count(undefined.then_some(line));
    }
    out.flush().map_err(|e| write_failed(&e))?;
    Ok(summary)
}
