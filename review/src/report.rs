//! The design review's deliverable: candidate layouts side by side, each with its tolerance
//! budget, the housing its cores need and a verdict per requirement — as data
//! ([`Report`], [`json`]) and as one self-contained HTML file ([`html`]).
//!
//! Every number comes from the engine's own analyses with the given seed: the budget and its
//! contributions are exactly [`crate::budget()`] and [`crate::contributions`] (what `fluxgate budget`
//! prints), the housing is [`Core::fit`] over the candidate's cores, the noise gain and the
//! condition number are those of its `K` (the module `linalg`).

mod drawing;
mod linalg;
mod run;

pub mod html;
pub mod json;

pub use run::CandidateRun;

use fluxgate_model::{Layout, Method};
use thiserror::Error;

use crate::budget::{BudgetError, BudgetSpec, BudgetSummary, Contribution};
use crate::housing::{Core, HousingError};
use crate::instrument::Quantity;
use crate::tolerance::Tolerance;

pub use linalg::{condition_number, noise_gain};

/// At most this many candidates in one report.
pub const MAX_CANDIDATES: usize = 8;
/// The contributions listed per candidate.
pub const TOP_CONTRIBUTIONS: usize = 10;
/// The θ bands of the budget against θ, degrees.
pub const THETA_BAND: f64 = 5.0;

/// One candidate layout.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    /// Its name in the report.
    pub name: String,
    /// The layout as drawn (channel terms allowed).
    pub layout: Layout,
    /// Its tolerance.
    pub tolerance: Tolerance,
}

/// The requirements, each a maximum; `None` where not required.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Requirements {
    /// p95 |Δα|, degrees.
    pub p95_abs_alpha: Option<f64>,
    /// p95 |Δθ|, degrees.
    pub p95_abs_theta: Option<f64>,
    /// rms Δα, degrees.
    pub rms_alpha: Option<f64>,
    /// max |Δα|, degrees.
    pub max_abs_alpha: Option<f64>,
    /// The bore the cores need, mm.
    pub bore_mm: Option<f64>,
    /// The noise gain of the recovery.
    pub noise_gain: Option<f64>,
}

/// The requirement keys, in the report's order.
pub const REQUIREMENT_KEYS: [&str; 6] = [
    "p95_abs_alpha",
    "p95_abs_theta",
    "rms_alpha",
    "max_abs_alpha",
    "bore_mm",
    "noise_gain",
];

impl Requirements {
    /// Reads a requirements file: `{"p95_abs_alpha": 0.5, "bore_mm": 30, …}`, each a maximum
    /// (positive), any subset of [`REQUIREMENT_KEYS`].
    ///
    /// ```
    /// use fluxgate_review::report::Requirements;
    /// let r = Requirements::parse(r#"{"p95_abs_alpha": 0.5, "bore_mm": 30}"#)?;
    /// assert_eq!((r.p95_abs_alpha, r.bore_mm, r.rms_alpha), (Some(0.5), Some(30.0), None));
    /// assert!(Requirements::parse(r#"{"p95_alpha": 1}"#).is_err());
    /// # Ok::<(), String>(())
    /// ```
    ///
    /// # Errors
    /// A message naming the key: not JSON, an unknown key, a limit that is not a positive
    /// number.
    pub fn parse(text: &str) -> Result<Self, String> {
        let entries = match crate::json::object(text) {
            crate::json::Read::NotJson(e) => return Err(format!("not valid JSON: {e}")),
            crate::json::Read::NotAnObject(found) => {
                return Err(format!(
                    "expected a JSON object such as {{\"p95_abs_alpha\": 0.5}}, found {found}"
                ));
            }
            crate::json::Read::Entries(entries) => entries,
        };
        let mut requirements = Self::default();
        for (key, value) in entries {
            let Some(slot) = requirements.slot(&key) else {
                return Err(format!(
                    "unknown requirement `{}`; the requirements are {}",
                    crate::shown::text(&key),
                    REQUIREMENT_KEYS.map(|k| format!("`{k}`")).join(", ")
                ));
            };
            let limit = value.as_f64().filter(|v| v.is_finite() && *v > 0.0);
            *slot = Some(limit.ok_or_else(|| {
                format!(
                    "`{key}` must be a positive number (a maximum), found {}",
                    crate::json::describe(&value)
                )
            })?);
        }
        Ok(requirements)
    }

    /// The limit of `key` (one of [`REQUIREMENT_KEYS`]).
    #[must_use]
    pub fn get(&self, key: &str) -> Option<f64> {
        match key {
            "p95_abs_alpha" => self.p95_abs_alpha,
            "p95_abs_theta" => self.p95_abs_theta,
            "rms_alpha" => self.rms_alpha,
            "max_abs_alpha" => self.max_abs_alpha,
            "bore_mm" => self.bore_mm,
            "noise_gain" => self.noise_gain,
            _ => None,
        }
    }

    /// The limit of `key`, for writing; `None` for an unknown key.
    pub fn slot(&mut self, key: &str) -> Option<&mut Option<f64>> {
        match key {
            "p95_abs_alpha" => Some(&mut self.p95_abs_alpha),
            "p95_abs_theta" => Some(&mut self.p95_abs_theta),
            "rms_alpha" => Some(&mut self.rms_alpha),
            "max_abs_alpha" => Some(&mut self.max_abs_alpha),
            "bore_mm" => Some(&mut self.bore_mm),
            "noise_gain" => Some(&mut self.noise_gain),
            _ => None,
        }
    }
}

/// What a report is made of, besides the candidates.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportSpec {
    /// The candidates, one to [`MAX_CANDIDATES`].
    pub candidates: Vec<Candidate>,
    /// The fluxgate core, length and diameter in mm.
    pub core: Core,
    /// The requirements.
    pub requirements: Requirements,
    /// The recovery method.
    pub method: Method,
    /// θ range of the budget's orientations, degrees.
    pub theta_deg: (f64, f64),
    /// The dip, degrees.
    pub dip_deg: f64,
    /// Monte Carlo trials per budget.
    pub samples: u64,
    /// The seed.
    pub seed: u64,
}

/// Why a report cannot be made.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ReportError {
    /// No candidate, or more than [`MAX_CANDIDATES`].
    #[error("a report compares 1 to {MAX_CANDIDATES} candidates, got {0}")]
    Count(usize),
    /// Two candidates with one name.
    #[error("two candidates are named `{0}`: each needs a name of its own")]
    SameName(String),
    /// A candidate's budget cannot be run.
    #[error("candidate `{name}`: {source}")]
    Budget {
        /// The candidate.
        name: String,
        /// Why.
        source: BudgetError,
    },
    /// A candidate's cores do not fit.
    #[error("candidate `{name}`: {source}")]
    Housing {
        /// The candidate.
        name: String,
        /// Why.
        source: HousingError,
    },
}

/// The budget over one θ band.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThetaBand {
    /// The band's low edge, degrees.
    pub theta_lo: f64,
    /// Its high edge, degrees.
    pub theta_hi: f64,
    /// Trials in it.
    pub samples: usize,
    /// p95 |Δα| over the band's trials where α is defined.
    pub p95_abs_alpha: Option<f64>,
    /// p95 |Δθ| over the band's trials.
    pub p95_abs_theta: Option<f64>,
}

/// A requirement judged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Verdict {
    /// The requirement's key.
    pub key: &'static str,
    /// The limit (a maximum).
    pub limit: f64,
    /// The candidate's value; `None` when undefined (a budget no trial defined).
    pub value: Option<f64>,
    /// `value ≤ limit`.
    pub pass: bool,
}

/// One candidate's figures.
#[derive(Clone, Debug, PartialEq)]
pub struct CandidateReport {
    /// The candidate.
    pub candidate: Candidate,
    /// Its budget: what `fluxgate budget` prints.
    pub budget: BudgetSummary,
    /// Its largest contributions (by α's rms), at most [`TOP_CONTRIBUTIONS`].
    pub contributions: Vec<Contribution>,
    /// The budget in [`THETA_BAND`]° bands of θ.
    pub by_theta: Vec<ThetaBand>,
    /// The bore its three cores need, mm: the largest of the two tilted cores' and the axial
    /// one's (its diameter).
    pub bore_mm: f64,
    /// The cores' axial extent stacked one after another along the housing, mm.
    pub axial_extent_mm: f64,
    /// The noise gain of the exact recovery: the largest row norm of `K⁻¹`.
    pub noise_gain: f64,
    /// `K`'s condition number in the 2-norm.
    pub condition: f64,
    /// Each requirement judged, in [`REQUIREMENT_KEYS`]' order (only those required).
    pub verdicts: Vec<Verdict>,
}

impl CandidateReport {
    /// The value a requirement is held to.
    #[must_use]
    pub fn value(&self, key: &str) -> Option<f64> {
        let alpha = self.budget.get(Quantity::Azimuth).stats;
        let theta = self.budget.get(Quantity::Zenith).stats;
        match key {
            "p95_abs_alpha" => alpha.map(|s| s.p95_abs),
            "p95_abs_theta" => theta.map(|s| s.p95_abs),
            "rms_alpha" => alpha.map(|s| s.rms),
            "max_abs_alpha" => alpha.map(|s| s.max_abs),
            "bore_mm" => Some(self.bore_mm),
            "noise_gain" => Some(self.noise_gain),
            _ => None,
        }
    }
}

/// A report.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// What it was made from.
    pub spec: ReportSpec,
    /// Each candidate's figures, in the spec's order.
    pub candidates: Vec<CandidateReport>,
}

/// The budget of `candidate` under `spec`.
#[must_use]
pub fn budget_spec(spec: &ReportSpec, candidate: &Candidate) -> BudgetSpec {
    BudgetSpec {
        believed: candidate.layout,
        tolerance: candidate.tolerance,
        method: spec.method,
        samples: spec.samples,
        seed: spec.seed,
        theta_deg: spec.theta_deg,
        dip_deg: spec.dip_deg,
    }
}

/// Makes the report.
///
/// # Errors
/// [`ReportError`], naming the candidate.
pub fn report(spec: &ReportSpec) -> Result<Report, ReportError> {
    let n = spec.candidates.len();
    if n == 0 || n > MAX_CANDIDATES {
        return Err(ReportError::Count(n));
    }
    for (i, c) in spec.candidates.iter().enumerate() {
        if spec.candidates[..i].iter().any(|d| d.name == c.name) {
            return Err(ReportError::SameName(crate::shown::text(&c.name)));
        }
    }
    let candidates = spec
        .candidates
        .iter()
        .map(|c| candidate(spec, c))
        .collect::<Result<_, _>>()?;
    Ok(Report {
        spec: spec.clone(),
        candidates,
    })
}

fn candidate(spec: &ReportSpec, c: &Candidate) -> Result<CandidateReport, ReportError> {
    let mut run = CandidateRun::start(spec, c)?;
    run.run_to_end();
    // Run to its end, the run has its report.
    Ok(run
        .report(&spec.requirements)
        .unwrap_or_else(|| run.known().clone()))
}

/// Each requirement of `requirements` judged for `candidate`, in [`REQUIREMENT_KEYS`]' order:
/// a pass when the value is at most the limit.
#[must_use]
pub fn verdicts(candidate: &CandidateReport, requirements: &Requirements) -> Vec<Verdict> {
    REQUIREMENT_KEYS
        .iter()
        .filter_map(|&key| {
            let limit = requirements.get(key)?;
            let value = candidate.value(key);
            Some(Verdict {
                key,
                limit,
                value,
                pass: value.is_some_and(|v| v <= limit),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests;
