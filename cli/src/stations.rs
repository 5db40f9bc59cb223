//! `fluxgate stations`: a test stand's plan — the classic sequences or a D-optimal one — and,
//! with a reading noise, the 1σ each fitted term would have
//! ([`fluxgate_review::calibrate::plan`]).

use std::fmt::Write as _;
use std::path::PathBuf;

use fluxgate_model::{Angle, Layout};
use fluxgate_review::calibrate::FitKey;
use fluxgate_review::calibrate::plan::{self, Noise};
use lexopt::prelude::*;

use crate::Fatal;
use crate::review_args::{dip_degrees, path, set_once, text};

/// Which plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlanKind {
    /// The 12-position sequence.
    Classic12,
    /// The 24-position sequence.
    Classic24,
    /// Greedy D-optimal over the candidate grid.
    Optimal,
}

/// `fluxgate stations …`.
#[derive(Clone, Debug, PartialEq)]
pub struct StationsArgs {
    /// Which plan.
    pub plan: PlanKind,
    /// How many stations (the optimal plan's size).
    pub count: Option<usize>,
    /// The nominal layout (default: orthogonal).
    pub layout: Option<PathBuf>,
    /// A tolerance file whose `noise_g`, `noise_m` are the reading noise.
    pub tolerance: Option<PathBuf>,
    /// The stand's dip, degrees.
    pub dip: f64,
    /// `--profile P` with a reference: each bias's predicted 1σ in the profile's unit too.
    pub units: Option<(String, crate::profiled::ReferenceArgs)>,
}

/// Parses the options. `Ok(None)` means `--help`.
///
/// # Errors
/// A usage message.
pub fn parse(parser: &mut lexopt::Parser) -> Result<Option<StationsArgs>, String> {
    let (mut plan_kind, mut count, mut layout, mut tolerance, mut dip) =
        (None, None, None, None, None);
    let (mut profile, mut flags) = (None, crate::profiled::ReferenceFlags::default());
    while let Some(arg) = parser.next().map_err(|e| e.to_string())? {
        match arg {
            Short('h') | Long("help") => return Ok(None),
            Long("profile") => set_once(&mut profile, "--profile", text(parser)?)?,
            Long(flag)
                if flag != "dip" && crate::profiled::ReferenceFlags::FLAGS.contains(&flag) =>
            {
                let flag = flag.to_owned();
                flags.take(&flag, parser)?;
            }
            Long("layout") => path(parser, "--layout", &mut layout)?,
            Long("tolerance") => path(parser, "--tolerance", &mut tolerance)?,
            Long("plan") => {
                let value = text(parser)?;
                let kind = match value.as_str() {
                    "classic12" => PlanKind::Classic12,
                    "classic24" => PlanKind::Classic24,
                    "optimal" => PlanKind::Optimal,
                    _ => {
                        return Err(format!(
                            "--plan: `{}` is not classic12, classic24 or optimal",
                            crate::angles::short(&value)
                        ));
                    }
                };
                set_once(&mut plan_kind, "--plan", kind)?;
            }
            Long("count") => {
                let value = text(parser)?;
                let n = value
                    .trim()
                    .parse::<usize>()
                    .ok()
                    .filter(|n| (1..=1000).contains(n))
                    .ok_or_else(|| {
                        format!(
                            "--count: `{}` is not a whole number 1 to 1000",
                            crate::angles::short(&value)
                        )
                    })?;
                set_once(&mut count, "--count", n)?;
            }
            Long("dip") => dip_degrees(parser, &mut dip)?,
            _ => return Err(arg.unexpected().to_string()),
        }
    }
    let plan_kind = plan_kind.unwrap_or(PlanKind::Optimal);
    let fixed = match plan_kind {
        PlanKind::Classic12 => Some(12),
        PlanKind::Classic24 => Some(24),
        PlanKind::Optimal => None,
    };
    match (fixed, count) {
        (None, None) => {
            return Err("missing required option --count N (stations in the plan)".into());
        }
        (Some(f), Some(n)) if f != n => {
            return Err(format!("--count {n}: the classic{f} plan has {f} stations"));
        }
        _ => {}
    }
    let units = match (profile, flags.finish(false)?) {
        (None, None) => None,
        (Some(p), Some(r)) => Some((p, r)),
        _ => {
            return Err(
                "--profile and the reference (--place LAT,LON,ALT_KM,DATE or \
                        --field-total NT [--gravity M_S2]) go together: the biases' 1 sigma \
                        in the profile's units needs both"
                    .into(),
            );
        }
    };
    Ok(Some(StationsArgs {
        plan: plan_kind,
        count: count.or(fixed),
        layout,
        tolerance,
        dip: dip.unwrap_or(70.0),
        units,
    }))
}

/// The plan as CSV (`alpha,theta,phi,dip`, ready for `fluxgate simulate`) and, with a
/// tolerance, the predicted 1σ of each default term as a report.
///
/// # Errors
/// [`Fatal::Usage`]: an unreadable file, a zero noise, a plan that cannot determine the terms.
pub fn run(args: &StationsArgs) -> Result<(String, Option<String>), Fatal> {
    let nominal = match &args.layout {
        Some(p) => crate::layout_file::read(p).map_err(Fatal::Usage)?,
        None => Layout::ORTHOGONAL,
    };
    let noise = match &args.tolerance {
        Some(p) => {
            let text = crate::layout_file::read_text(p, "tolerance file").map_err(Fatal::Usage)?;
            let t = fluxgate_review::Tolerance::from_json(&text)
                .map_err(|e| Fatal::Usage(format!("tolerance file {}: {e}", p.display())))?;
            Some(Noise {
                gravity: t.sigma(fluxgate_review::Term::NoiseG),
                field: t.sigma(fluxgate_review::Term::NoiseM),
            })
        }
        None => None,
    };
    let dip = Angle::from_degrees(args.dip);
    let keys = FitKey::STAND_DEFAULT;
    let usage = |e: fluxgate_review::calibrate::CalibrationError| Fatal::Usage(e.to_string());
    let stations = match args.plan {
        PlanKind::Classic12 => plan::classic_12(),
        PlanKind::Classic24 => plan::classic_24(),
        PlanKind::Optimal => {
            // Only the ratio of the two noises shapes the plan: equal ones without a file.
            let shape = noise.unwrap_or(Noise {
                gravity: 1e-3,
                field: 1e-3,
            });
            plan::d_optimal(&nominal, &keys, args.count.unwrap_or(24), dip, shape).map_err(usage)?
        }
    };
    let mut csv = String::from("alpha,theta,phi,dip\n");
    for s in &stations {
        let _ = writeln!(
            csv,
            "{},{},{},{}",
            round(s.azimuth.degrees()),
            round(s.zenith.degrees()),
            round(s.visir.degrees()),
            args.dip
        );
    }
    let report = match noise {
        Some(noise) => {
            let sigma =
                plan::predicted_sigma(&nominal, &keys, &stations, dip, noise).map_err(usage)?;
            let mut out = format!(
                "predicted 1 sigma of each term from these {} stations (noise_g {}, noise_m {}):\n",
                stations.len(),
                noise.gravity,
                noise.field
            );
            let units = match &args.units {
                Some((p, r)) => Some((
                    crate::profiled::profile(Some(p))?,
                    crate::profiled::reference(r)?,
                )),
                None => None,
            };
            for (key, s) in keys.iter().zip(sigma) {
                let unit = if matches!(key, FitKey::Layout(_)) {
                    "°"
                } else {
                    ""
                };
                let _ = write!(out, "{:<10} {s:.6e}{unit}", key.name());
                if let Some((value, unit)) = units
                    .as_ref()
                    .and_then(|(p, r)| crate::profiled::bias_in_unit(p, r, *key, s))
                {
                    let _ = write!(out, " ({value:.2} {unit})");
                }
                out.push('\n');
            }
            Some(out)
        }
        None => None,
    };
    Ok((csv, report))
}

/// Degrees as the plan writes them: rounded to 1e-9 (the grids are whole degrees; this only
/// drops the last bits of the radian round trip).
fn round(deg: f64) -> f64 {
    let r = (deg * 1e9).round() / 1e9;
    r + 0.0
}
