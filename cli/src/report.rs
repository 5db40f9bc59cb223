//! `fluxgate report`: the design review's deliverable ([`fluxgate_review::report`]) — the
//! candidates side by side, each requirement judged, as one self-contained HTML file or as
//! JSON, with the inputs embedded verbatim and the commands that regenerate every number.

use std::path::PathBuf;

use fluxgate_model::Method;
use fluxgate_review::Core;
use fluxgate_review::report::json::{Provenance, to_json};
use fluxgate_review::report::{
    Candidate, MAX_CANDIDATES, ReportSpec, Requirements, html::to_html, report,
};
use lexopt::prelude::*;

use crate::profiled::{self, ReferenceArgs, ReferenceFlags};
use crate::review_args::{method, number, path, set_once, text, theta_range};
use crate::{Fatal, layout_file};

/// `fluxgate report …`.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportArgs {
    /// `NAME=LAYOUT[,TOLERANCE]`, in order.
    pub candidates: Vec<(String, PathBuf, Option<PathBuf>)>,
    /// The default tolerance file.
    pub tolerance: PathBuf,
    /// The core, length and diameter in mm.
    pub core: (f64, f64),
    /// The requirements file.
    pub requirements: Option<PathBuf>,
    /// The method.
    pub method: Method,
    /// θ range, degrees.
    pub theta: (f64, f64),
    /// The dip (or the place that gives it).
    pub dip: Option<f64>,
    /// `--place`.
    pub place: Option<ReferenceArgs>,
    /// Trials per budget.
    pub samples: u64,
    /// The seed.
    pub seed: u64,
    /// `html` or `json`.
    pub json: bool,
    /// Where to write it (stdout when `None`).
    pub output: Option<PathBuf>,
    /// A date to print in it (none by default: the same inputs, the same bytes).
    pub date: Option<String>,
    /// The arguments as given, for the report's reproduction command.
    pub command: String,
}

/// Parses the options. `Ok(None)` means `--help`.
///
/// # Errors
/// A usage message.
pub fn parse(parser: &mut lexopt::Parser, command: String) -> Result<Option<ReportArgs>, String> {
    let mut candidates = Vec::new();
    let (mut tolerance, mut core, mut requirements, mut m) = (None, None, None, None);
    let (mut theta, mut dip, mut samples, mut seed) = (None, None, None, None);
    let (mut format, mut output, mut date) = (None, None, None);
    let mut flags = ReferenceFlags::default();
    while let Some(arg) = parser.next().map_err(|e| e.to_string())? {
        match arg {
            Short('h') | Long("help") => return Ok(None),
            Long("candidate") => candidates.push(candidate(&text(parser)?)?),
            Long("tolerance") => path(parser, "--tolerance", &mut tolerance)?,
            Long("requirements") => path(parser, "--requirements", &mut requirements)?,
            Long("core") => set_once(&mut core, "--core", core_of(&text(parser)?)?)?,
            Long("method") => method(parser, &mut m)?,
            Long("theta") => theta_range(parser, &mut theta)?,
            Long("dip") => crate::review_args::dip_degrees(parser, &mut dip)?,
            Long("place") => flags.take("place", parser)?,
            Long("samples") => number(
                parser,
                "--samples",
                "a whole number of trials",
                &mut samples,
            )?,
            Long("seed") => number(parser, "--seed", "a whole number 0 to 2^64 - 1", &mut seed)?,
            Long("format") => set_once(&mut format, "--format", text(parser)?)?,
            Long("output") => path(parser, "--output", &mut output)?,
            Long("date") => set_once(&mut date, "--date", text(parser)?)?,
            _ => return Err(arg.unexpected().to_string()),
        }
    }
    if candidates.is_empty() || candidates.len() > MAX_CANDIDATES {
        return Err(format!(
            "a report compares 1 to {MAX_CANDIDATES} candidates (--candidate NAME=LAYOUT[,TOLERANCE]), got {}",
            candidates.len()
        ));
    }
    let place = flags.finish(false)?;
    if place.is_some() && dip.is_some() {
        return Err("--dip and --place: give one (the place gives the dip)".into());
    }
    let json = match format.as_deref() {
        None | Some("html") => false,
        Some("json") => true,
        Some(other) => {
            return Err(format!(
                "--format: `{}` is not html or json",
                crate::angles::short(other)
            ));
        }
    };
    let samples = samples.unwrap_or(20_000);
    if !(1..=fluxgate_review::MAX_POINTS).contains(&samples) {
        return Err(format!(
            "--samples: must be 1 to {}, got {samples}",
            fluxgate_review::MAX_POINTS
        ));
    }
    Ok(Some(ReportArgs {
        candidates,
        tolerance: tolerance
            .ok_or("missing required option --tolerance FILE (1σ per term, JSON)")?,
        core: core.ok_or("missing required option --core LENGTH_MM,DIAMETER_MM")?,
        requirements,
        method: m.unwrap_or(Method::Exact),
        theta: theta.unwrap_or((5.0, 175.0)),
        dip,
        place,
        samples,
        seed: seed.unwrap_or(1),
        json,
        output,
        date,
        command,
    }))
}

/// `NAME=LAYOUT[,TOLERANCE]`.
fn candidate(value: &str) -> Result<(String, PathBuf, Option<PathBuf>), String> {
    let bad = || {
        format!(
            "--candidate: `{}` is not NAME=LAYOUT_FILE[,TOLERANCE_FILE]",
            crate::angles::short(value)
        )
    };
    let (name, files) = value.split_once('=').ok_or_else(bad)?;
    let name = name.trim();
    if name.is_empty() || files.trim().is_empty() {
        return Err(bad());
    }
    let (layout, tolerance) = match files.split_once(',') {
        Some((l, t)) => (PathBuf::from(l.trim()), Some(PathBuf::from(t.trim()))),
        None => (PathBuf::from(files.trim()), None),
    };
    Ok((name.to_owned(), layout, tolerance))
}

/// `LENGTH_MM,DIAMETER_MM`.
fn core_of(value: &str) -> Result<(f64, f64), String> {
    let parsed = value
        .split_once(',')
        .and_then(|(l, d)| Some((l.trim().parse::<f64>().ok()?, d.trim().parse::<f64>().ok()?)));
    let (l, d) = parsed.ok_or_else(|| {
        format!(
            "--core: `{}` is not LENGTH_MM,DIAMETER_MM (e.g. 20,2)",
            crate::angles::short(value)
        )
    })?;
    Core::new(l, d).map_err(|e| format!("--core: {e}"))?;
    Ok((l, d))
}

/// Makes the report: the file's text.
///
/// # Errors
/// [`Fatal::Usage`] for a file that does not read or parse, or a report the engine refuses,
/// with nothing written.
pub fn run(args: &ReportArgs) -> Result<String, Fatal> {
    let mut files: Vec<(String, String)> = Vec::new();
    let mut read = |path: &PathBuf, what: &str| -> Result<String, Fatal> {
        let text = layout_file::read_text(path, what).map_err(Fatal::Usage)?;
        let name = path.display().to_string();
        if !files.iter().any(|(n, _)| *n == name) {
            files.push((name, text.clone()));
        }
        Ok(text)
    };
    let tolerance_of = |text: &str, path: &PathBuf| {
        fluxgate_review::Tolerance::from_json(text)
            .map_err(|e| Fatal::Usage(format!("tolerance file {}: {e}", path.display())))
    };
    let default_text = read(&args.tolerance, "tolerance file")?;
    let default_tolerance = tolerance_of(&default_text, &args.tolerance)?;
    let mut candidates = Vec::new();
    for (name, layout_path, tolerance_path) in &args.candidates {
        let text = read(layout_path, "layout file")?;
        let layout = fluxgate_review::layout_file::parse(&text).map_err(|e| {
            Fatal::Usage(format!(
                "candidate `{name}`: layout file {}: {e}",
                layout_path.display()
            ))
        })?;
        let tolerance = match tolerance_path {
            Some(p) => {
                let t = read(p, "tolerance file")?;
                tolerance_of(&t, p)?
            }
            None => default_tolerance,
        };
        candidates.push(Candidate {
            name: name.clone(),
            layout,
            tolerance,
        });
    }
    let requirements = match &args.requirements {
        Some(p) => {
            let t = read(p, "requirements file")?;
            Requirements::parse(&t)
                .map_err(|e| Fatal::Usage(format!("requirements file {}: {e}", p.display())))?
        }
        None => Requirements::default(),
    };
    let dip = match &args.place {
        Some(place) => profiled::reference(place)?.dip,
        None => args.dip.unwrap_or(70.0),
    };
    let core =
        Core::new(args.core.0, args.core.1).map_err(|e| Fatal::Usage(format!("--core: {e}")))?;
    let spec = ReportSpec {
        candidates,
        core,
        requirements,
        method: args.method,
        theta_deg: args.theta,
        dip_deg: dip,
        samples: args.samples,
        seed: args.seed,
    };
    let made = report(&spec).map_err(|e| Fatal::Usage(e.to_string()))?;
    let mut commands = vec![args.command.clone()];
    for (name, layout, tolerance) in &args.candidates {
        let tolerance = tolerance.as_ref().unwrap_or(&args.tolerance);
        commands.push(format!(
            "fluxgate budget --layout {} --tolerance {} --method {} --samples {} --seed {} --theta {}:{} --dip {}   # {name}",
            layout.display(), tolerance.display(), args.method, args.samples, args.seed,
            args.theta.0, args.theta.1, dip
        ));
    }
    let provenance = Provenance {
        files,
        version: format!(
            "{}{}",
            env!("CARGO_PKG_VERSION"),
            args.date
                .as_ref()
                .map_or(String::new(), |d| format!(", {d}"))
        ),
        commands,
    };
    Ok(if args.json {
        to_json(&made, &provenance)
    } else {
        to_html(&made, &provenance)
    })
}
