//! `fluxgate qc`: the survey's gross-error check ([`fluxgate_review::qc`]). Each station's
//! measured total gravity, total field and dip against the Earth's at the place (WMM2025 and
//! WGS 84 normal gravity) or numbers given, within limits; one output row per input row,
//! the columns the profile does not use copied ahead of the results.

use std::io::{Read, Write};
use std::path::PathBuf;

use fluxgate_model::{Method, Readings, Recovery};
use fluxgate_review::profile::{Reference, ToolProfile};
use lexopt::prelude::*;

use crate::profiled::{ProfiledInput, ProfiledRow, ReferenceArgs, ReferenceFlags};
use crate::review_args::{method, path, set_once, text};
use crate::table::RowWriter;
use crate::{Fatal, Summary};

/// The results' columns, after the passthrough columns.
pub use fluxgate_review::table::QC_COLUMNS as OUTPUT;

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

pub use fluxgate_review::qc::LimitSource;

/// Parses the options. `Ok(None)` means `--help`.
///
/// # Errors
/// A usage message.
pub fn parse(parser: &mut lexopt::Parser) -> Result<Option<QcArgs>, String> {
    let (mut layout, mut m, mut profile) = (None, None, None);
    let (mut limits, mut limits_from) = (None, None);
    let mut flags = ReferenceFlags::default();
    while let Some(arg) = parser.next().map_err(|e| e.to_string())? {
        match arg {
            Short('h') | Long("help") => return Ok(None),
            Long(flag) if ReferenceFlags::FLAGS.contains(&flag) => {
                let flag = flag.to_owned();
                flags.take(&flag, parser)?;
            }
            Long("layout") => path(parser, "--layout", &mut layout)?,
            Long("method") => method(parser, &mut m)?,
            Long("profile") => set_once(&mut profile, "--profile", text(parser)?)?,
            Long("limits") => path(parser, "--limits", &mut limits)?,
            Long("limits-from") => path(parser, "--limits-from", &mut limits_from)?,
            _ => return Err(arg.unexpected().to_string()),
        }
    }
    let reference = flags.finish(true)?.ok_or("missing the reference")?;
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
    let mut rows = ProfiledInput::open(input, profile)?;
    let mut out = RowWriter::new(std::io::BufWriter::new(output));
    let write_failed = |e: &std::io::Error| Fatal::io("writing the output", e);
    let mut heading = rows.passthrough_names();
    heading.extend(OUTPUT);
    out.text_row(&heading).map_err(|e| write_failed(&e))?;
    let mut summary = Summary::default();
    while let Some(ProfiledRow {
        line,
        passthrough,
        raw,
    }) = rows.next_row()?
    {
        let qc = raw.as_ref().ok().map(|raw| {
            let readings = Readings::from_array(profile.to_model(*raw, reference));
            limits.judge(&readings, recovery, reference)
        });
        let fields: Vec<&str> = passthrough.iter().map(String::as_str).collect();
        let result = match (&qc, &raw) {
            (Some(qc), _) => Ok(qc),
            (None, Err(why)) => Err(why.as_str()),
            (None, Ok(_)) => Err(""),
        };
        out.qc_row(&fields, result).map_err(|e| write_failed(&e))?;
        let undefined = qc.as_ref().is_none_or(|q| q.status.name() == "undefined");
        summary.count(undefined.then_some(line));
    }
    out.flush().map_err(|e| write_failed(&e))?;
    Ok(summary)
}
