//! The options of the design-review commands: `sweep`, `budget` and `housing`.

use std::path::PathBuf;

use fluxgate_model::Method;
use fluxgate_review::Span;
use lexopt::prelude::*;

use crate::angles::Angle;

/// `fluxgate sweep`.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepArgs {
    /// The layout the instrument believes (`--layout`).
    pub believed: PathBuf,
    /// The layout as built (`--built`; default: the believed one).
    pub built: Option<PathBuf>,
    /// The recovery method.
    pub method: Method,
    /// α, θ, φ and ν, degrees.
    pub alpha: Span,
    /// θ.
    pub theta: Span,
    /// φ.
    pub phi: Span,
    /// ν.
    pub dip: Span,
}

/// What `fluxgate budget` prints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BudgetOutput {
    /// One row per quantity.
    Summary,
    /// One row per trial.
    Samples,
    /// One row per tolerance term.
    Contributions,
}

/// `fluxgate budget`.
#[derive(Clone, Debug, PartialEq)]
pub struct BudgetArgs {
    /// The believed layout.
    pub layout: PathBuf,
    /// The tolerance file.
    pub tolerance: PathBuf,
    /// The recovery method.
    pub method: Method,
    /// Trials.
    pub samples: u64,
    /// Seed.
    pub seed: u64,
    /// θ range, degrees.
    pub theta: (f64, f64),
    /// Dip, degrees.
    pub dip: f64,
    /// What to print.
    pub output: BudgetOutput,
}

/// `fluxgate housing`.
#[derive(Clone, Debug, PartialEq)]
pub struct HousingArgs {
    /// Core length, mm.
    pub length: f64,
    /// Core diameter, mm.
    pub diameter: f64,
    /// β values, degrees.
    pub beta: Span,
    /// The budget whose p95 |α error| is the `p95_abs_alpha` column (`--tolerance` and the
    /// options with it), if asked for.
    pub budget: Option<HousingBudget>,
}

/// `fluxgate housing --tolerance …`: the budget run at each tilt.
#[derive(Clone, Debug, PartialEq)]
pub struct HousingBudget {
    /// The believed layout (its β1, β2 replaced by each tilt).
    pub layout: PathBuf,
    /// The tolerance file.
    pub tolerance: PathBuf,
    /// The recovery method.
    pub method: Method,
    /// Trials per tilt.
    pub samples: u64,
    /// Seed.
    pub seed: u64,
    /// θ range, degrees.
    pub theta: (f64, f64),
    /// Dip, degrees.
    pub dip: f64,
}

pub(crate) fn text(parser: &mut lexopt::Parser) -> Result<String, String> {
    parser
        .value()
        .map_err(|e| e.to_string())?
        .string()
        .map_err(|e| e.to_string())
}

pub(crate) fn set_once<T>(slot: &mut Option<T>, flag: &str, value: T) -> Result<(), String> {
    if slot.replace(value).is_some() {
        Err(format!("{flag} given more than once"))
    } else {
        Ok(())
    }
}

pub(crate) fn method(parser: &mut lexopt::Parser, slot: &mut Option<Method>) -> Result<(), String> {
    let name = text(parser)?;
    let parsed = name
        .parse::<Method>()
        .map_err(|e| format!("`{}`: {e}", crate::angles::short(&name)))?;
    set_once(slot, "--method", parsed)
}

fn span(parser: &mut lexopt::Parser, flag: &str, slot: &mut Option<Span>) -> Result<(), String> {
    let value = text(parser)?;
    let parsed = value.parse::<Span>().map_err(|e| format!("{flag}: {e}"))?;
    set_once(slot, flag, parsed)
}

pub(crate) fn number<T: std::str::FromStr>(
    parser: &mut lexopt::Parser,
    flag: &str,
    what: &str,
    slot: &mut Option<T>,
) -> Result<(), String> {
    let value = text(parser)?;
    let parsed = value
        .trim()
        .parse::<T>()
        .map_err(|_| format!("{flag}: `{}` is not {what}", crate::angles::short(&value)))?;
    set_once(slot, flag, parsed)
}

/// `--dip D`: a dip from −90 to 90 degrees, once.
pub(crate) fn dip_degrees(
    parser: &mut lexopt::Parser,
    slot: &mut Option<f64>,
) -> Result<(), String> {
    let value = text(parser)?;
    let d = value
        .trim()
        .parse::<f64>()
        .ok()
        .filter(|d| d.abs() <= 90.0)
        .ok_or_else(|| {
            format!(
                "--dip: `{}` is not a dip from -90 to 90 degrees",
                crate::angles::short(&value)
            )
        })?;
    set_once(slot, "--dip", d)
}

pub(crate) fn path(
    parser: &mut lexopt::Parser,
    flag: &str,
    slot: &mut Option<PathBuf>,
) -> Result<(), String> {
    let value = parser.value().map_err(|e| e.to_string())?;
    // `--layout --method exact`: the FILE left out, the next option taken for it (and then
    // `exact` named as unexpected). A file whose name starts with `--` can be given as ./--….
    if let Some(option) = value.to_str().filter(|v| v.starts_with("--")) {
        return Err(format!(
            "{flag}: missing its FILE (the next argument, `{}`, is an option)",
            crate::angles::short(option)
        ));
    }
    set_once(slot, flag, PathBuf::from(value))
}

const METHOD_MISSING: &str =
    "missing required option --method METHOD (exact, paper, nominal or orthogonal)";

/// Parses `fluxgate sweep`'s options. `Ok(None)` means `--help`.
///
/// # Errors
/// A usage message.
pub fn sweep(parser: &mut lexopt::Parser) -> Result<Option<SweepArgs>, String> {
    let (mut believed, mut built, mut m) = (None, None, None);
    let (mut alpha, mut theta, mut phi, mut dip) = (None, None, None, None);
    while let Some(arg) = parser.next().map_err(|e| e.to_string())? {
        match arg {
            Short('h') | Long("help") => return Ok(None),
            Long("layout") => path(parser, "--layout", &mut believed)?,
            Long("built") => path(parser, "--built", &mut built)?,
            Long("method") => method(parser, &mut m)?,
            Long("alpha") => span(parser, "--alpha", &mut alpha)?,
            Long("theta") => span(parser, "--theta", &mut theta)?,
            Long("phi") => span(parser, "--phi", &mut phi)?,
            Long("dip") => span(parser, "--dip", &mut dip)?,
            _ => return Err(arg.unexpected().to_string()),
        }
    }
    let required =
        |flag: &str| format!("missing required option {flag} (a value or start:stop:step)");
    let args = SweepArgs {
        believed: believed.ok_or("missing required option --layout FILE (the believed layout)")?,
        built,
        method: m.ok_or(METHOD_MISSING)?,
        alpha: alpha.ok_or_else(|| required("--alpha"))?,
        theta: theta.ok_or_else(|| required("--theta"))?,
        phi: phi.ok_or_else(|| required("--phi"))?,
        dip: dip.ok_or_else(|| required("--dip"))?,
    };
    for (flag, span, angle) in [
        ("--alpha", &args.alpha, Angle::Alpha),
        ("--theta", &args.theta, Angle::Theta),
        ("--phi", &args.phi, Angle::Phi),
        ("--dip", &args.dip, Angle::Dip),
    ] {
        in_range(flag, span, angle)?;
    }
    Ok(Some(args))
}

/// Every value of `span` is one `angle` takes: a span is monotonic, so its ends tell. The
/// last value may be `start + n·step` rounded a little past the range (`0:180:0.00002` ends
/// at 180.00000000000003): within 1e-9° of it is taken.
fn in_range(flag: &str, span: &Span, angle: Angle) -> Result<(), String> {
    const ROUNDING_DEG: f64 = 1e-9;
    for end in [span.start(), span.value(span.len() - 1)] {
        if angle.takes(end - ROUNDING_DEG) || angle.takes(end + ROUNDING_DEG) {
            continue;
        }
        angle.check(end).map_err(|why| format!("{flag}: {why}"))?;
    }
    Ok(())
}

/// `A:B`, two numbers of degrees.
pub(crate) fn theta_range(
    parser: &mut lexopt::Parser,
    slot: &mut Option<(f64, f64)>,
) -> Result<(), String> {
    let value = text(parser)?;
    let bad = || {
        format!(
            "--theta: `{}` is not a range A:B of degrees (e.g. 5:175)",
            crate::angles::short(&value)
        )
    };
    let (a, b) = value.split_once(':').ok_or_else(bad)?;
    let (a, b) = (
        a.trim().parse::<f64>().map_err(|_| bad())?,
        b.trim().parse::<f64>().map_err(|_| bad())?,
    );
    if !(a >= 0.0 && a <= b && b <= 180.0) {
        return Err(format!(
            "--theta: `{}` must satisfy 0 ≤ A ≤ B ≤ 180",
            crate::angles::short(&value)
        ));
    }
    set_once(slot, "--theta", (a, b))
}

/// Parses `fluxgate budget`'s options. `Ok(None)` means `--help`.
///
/// # Errors
/// A usage message.
pub fn budget(parser: &mut lexopt::Parser) -> Result<Option<BudgetArgs>, String> {
    let (mut layout, mut tolerance, mut m) = (None, None, None);
    let (mut samples, mut seed, mut theta, mut dip, mut output) = (None, None, None, None, None);
    while let Some(arg) = parser.next().map_err(|e| e.to_string())? {
        match arg {
            Short('h') | Long("help") => return Ok(None),
            Long("layout") => path(parser, "--layout", &mut layout)?,
            Long("tolerance") => path(parser, "--tolerance", &mut tolerance)?,
            Long("method") => method(parser, &mut m)?,
            Long("samples") => number(
                parser,
                "--samples",
                "a whole number of trials",
                &mut samples,
            )?,
            Long("seed") => number(parser, "--seed", "a whole number 0 to 2^64 - 1", &mut seed)?,
            Long("theta") => theta_range(parser, &mut theta)?,
            Long("dip") => number(parser, "--dip", "a number of degrees", &mut dip)?,
            Long("output") => {
                let value = text(parser)?;
                let parsed = match value.as_str() {
                    "summary" => BudgetOutput::Summary,
                    "samples" => BudgetOutput::Samples,
                    "contributions" => BudgetOutput::Contributions,
                    _ => {
                        return Err(format!(
                            "--output: `{}` is not one of summary, samples, contributions",
                            crate::angles::short(&value)
                        ));
                    }
                };
                set_once(&mut output, "--output", parsed)?;
            }
            _ => return Err(arg.unexpected().to_string()),
        }
    }
    let samples = samples.unwrap_or(100_000);
    if !(1..=fluxgate_review::MAX_POINTS).contains(&samples) {
        return Err(format!(
            "--samples: must be 1 to {}, got {samples}",
            fluxgate_review::MAX_POINTS
        ));
    }
    let dip: f64 = dip.unwrap_or(70.0);
    if dip.is_nan() || dip.abs() > 90.0 {
        return Err(format!(
            "--dip: must be a finite angle within ±90 degrees, got {}",
            crate::angles::shown(dip)
        ));
    }
    Ok(Some(BudgetArgs {
        layout: layout.ok_or("missing required option --layout FILE (the believed layout)")?,
        tolerance: tolerance
            .ok_or("missing required option --tolerance FILE (1σ per term, JSON)")?,
        method: m.ok_or(METHOD_MISSING)?,
        samples,
        seed: seed.unwrap_or(1),
        theta: theta.unwrap_or((5.0, 175.0)),
        dip,
        output: output.unwrap_or(BudgetOutput::Summary),
    }))
}

/// Parses `fluxgate housing`'s options. `Ok(None)` means `--help`.
///
/// # Errors
/// A usage message.
pub fn housing(parser: &mut lexopt::Parser) -> Result<Option<HousingArgs>, String> {
    let (mut length, mut diameter, mut beta) = (None, None, None);
    let (mut layout, mut tolerance, mut m) = (None, None, None);
    let (mut samples, mut seed, mut theta, mut dip) = (None, None, None, None);
    while let Some(arg) = parser.next().map_err(|e| e.to_string())? {
        match arg {
            Short('h') | Long("help") => return Ok(None),
            Long("length") => number(parser, "--length", "a number of millimetres", &mut length)?,
            Long("diameter") => {
                number(
                    parser,
                    "--diameter",
                    "a number of millimetres",
                    &mut diameter,
                )?;
            }
            Long("beta") => span(parser, "--beta", &mut beta)?,
            Long("layout") => path(parser, "--layout", &mut layout)?,
            Long("tolerance") => path(parser, "--tolerance", &mut tolerance)?,
            Long("method") => method(parser, &mut m)?,
            Long("samples") => number(
                parser,
                "--samples",
                "a whole number of trials",
                &mut samples,
            )?,
            Long("seed") => number(parser, "--seed", "a whole number 0 to 2^64 - 1", &mut seed)?,
            Long("theta") => theta_range(parser, &mut theta)?,
            Long("dip") => dip_degrees(parser, &mut dip)?,
            _ => return Err(arg.unexpected().to_string()),
        }
    }
    let length = length.ok_or("missing required option --length L (core length, mm)")?;
    let diameter = diameter.ok_or("missing required option --diameter d (core diameter, mm)")?;
    let beta =
        beta.ok_or("missing required option --beta R (degrees: a value or start:stop:step)")?;
    let budget = match tolerance {
        None => {
            if layout.is_some()
                || m.is_some()
                || samples.is_some()
                || seed.is_some()
                || theta.is_some()
                || dip.is_some()
            {
                return Err(
                    "--layout, --method, --samples, --seed, --theta and --dip are the \
                            p95 column's budget: give --tolerance FILE with them"
                        .to_owned(),
                );
            }
            None
        }
        Some(tolerance) => {
            let samples = samples.unwrap_or(fluxgate_review::TILT_TRIALS);
            if !(1..=fluxgate_review::MAX_POINTS).contains(&samples) {
                return Err(format!(
                    "--samples: must be 1 to {}, got {samples}",
                    fluxgate_review::MAX_POINTS
                ));
            }
            Some(HousingBudget {
                layout: layout
                    .ok_or("missing required option --layout FILE (the believed layout)")?,
                tolerance,
                method: m.ok_or(METHOD_MISSING)?,
                samples,
                seed: seed.unwrap_or(1),
                theta: theta.unwrap_or((5.0, 175.0)),
                dip: dip.unwrap_or(70.0),
            })
        }
    };
    Ok(Some(HousingArgs {
        length,
        diameter,
        beta,
        budget,
    }))
}
