//! Survey quality control: the industry's gross-error check of each station's measured total
//! gravity, total field and dip against what the Earth has at the place (ISCWSA eBook
//! §22.1; common defaults 2.5 mg, 300 nT, 0.45°).
//!
//! The measured magnitudes are those of the accelerometer vector and of the field the method
//! recovers in the body frame (the believed channels undone, `m = P F`), in the reference's
//! units; the dip is the angle the method recovers. Each delta is measured − reference.

use fluxgate_model::{Angle, PartialAngles, Readings, Recovery, SolveError, survey};
use serde_json::Value;
use thiserror::Error;

use crate::json::{self, describe};
use crate::profile::{Reference, STANDARD_GRAVITY};
use crate::shown;

/// The limits of the three checks; a station passes when each |delta| is within its limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Total gravity, mg.
    pub gtotal_mg: f64,
    /// Total field, nT.
    pub btotal_nt: f64,
    /// Dip, degrees.
    pub dip_deg: f64,
}

impl Default for Limits {
    /// 2.5 mg, 300 nT, 0.45°: the common defaults (ISCWSA eBook §22.1 gives 300 nT and
    /// 0.25° for the field and dip alone).
    fn default() -> Self {
        Self {
            gtotal_mg: 2.5,
            btotal_nt: 300.0,
            dip_deg: 0.45,
        }
    }
}

/// Why a limits file cannot be used.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum LimitsError {
    /// Not JSON, or a key given twice.
    #[error("not valid JSON: {0}")]
    NotJson(String),
    /// Not an object.
    #[error(
        "expected a JSON object such as {{\"gtotal_mg\": 2.5, \"btotal_nT\": 300, \"dip_deg\": 0.45}}, found {0}"
    )]
    NotAnObject(String),
    /// A key that is not a limit.
    #[error("unknown key `{0}`; the keys are `gtotal_mg`, `btotal_nT`, `dip_deg`")]
    UnknownKey(String),
    /// A limit that is not a positive finite number.
    #[error("`{key}` must be a positive number, found {found}")]
    BadLimit {
        /// The key.
        key: &'static str,
        /// What was found.
        found: String,
    },
}

impl Limits {
    /// Reads `{"gtotal_mg": …, "btotal_nT": …, "dip_deg": …}`; a missing key keeps its
    /// default.
    ///
    /// ```
    /// use fluxgate_review::qc::Limits;
    /// let limits = Limits::parse(r#"{"btotal_nT": 250}"#)?;
    /// assert_eq!((limits.btotal_nt, limits.dip_deg), (250.0, 0.45));
    /// # Ok::<(), fluxgate_review::qc::LimitsError>(())
    /// ```
    ///
    /// # Errors
    /// [`LimitsError`], naming the key.
    pub fn parse(text: &str) -> Result<Self, LimitsError> {
        let entries = match json::object(text) {
            json::Read::NotJson(e) => return Err(LimitsError::NotJson(e)),
            json::Read::NotAnObject(found) => return Err(LimitsError::NotAnObject(found)),
            json::Read::Entries(entries) => entries,
        };
        let mut limits = Self::default();
        for (key, value) in entries {
            let (name, slot): (&'static str, &mut f64) = match key.as_str() {
                "gtotal_mg" => ("gtotal_mg", &mut limits.gtotal_mg),
                "btotal_nT" => ("btotal_nT", &mut limits.btotal_nt),
                "dip_deg" => ("dip_deg", &mut limits.dip_deg),
                _ => return Err(LimitsError::UnknownKey(shown::text(&key))),
            };
            *slot = value
                .as_f64()
                .filter(|v| v.is_finite() && *v > 0.0)
                .ok_or_else(|| LimitsError::BadLimit {
                    key: name,
                    found: describe(&value),
                })?;
        }
        Ok(limits)
    }

    /// The limits as a file.
    #[must_use]
    pub fn to_json(&self) -> String {
        let v = |x: f64| Value::from(x).to_string();
        format!(
            "{{\"gtotal_mg\": {}, \"btotal_nT\": {}, \"dip_deg\": {}}}",
            v(self.gtotal_mg),
            v(self.btotal_nt),
            v(self.dip_deg)
        )
    }
}

/// One of the three checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Check {
    /// Total gravity.
    Gtotal,
    /// Total field.
    Btotal,
    /// Dip.
    Dip,
}

impl Check {
    /// The name in the QC table's `reason` column.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Gtotal => "gtotal",
            Self::Btotal => "btotal",
            Self::Dip => "dip",
        }
    }
}

/// A station's verdict.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// Every check within its limit.
    Pass,
    /// These checks beyond their limits, in the order gtotal, btotal, dip.
    Fail(Vec<Check>),
    /// The readings give no magnitudes or no dip to check, or no limits to hold them to.
    Undefined(Undefined),
}

/// Why a station cannot be judged. Kept (not only its words) so that a reader can say it in
/// another language; [`Display`](std::fmt::Display) is the English of `fluxgate qc`'s `reason`.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum Undefined {
    /// The readings determine no dip (or not all the angles): the model's error.
    #[error("{0}")]
    Solve(SolveError),
    /// The readings determine the angles but no magnitude to check (a zero or non-finite
    /// total).
    #[error("the readings give no magnitude to check")]
    NoMagnitude,
    /// The tolerance file gives the station no limit ([`NO_BUDGET_LIMIT`]).
    #[error("{NO_BUDGET_LIMIT}")]
    NoBudgetLimit,
}

impl Status {
    /// `pass`, `fail` or `undefined`.
    #[must_use]
    pub const fn name(&self) -> &'static str {
        match self {
            Self::Pass => "pass",
            Self::Fail(_) => "fail",
            Self::Undefined(_) => "undefined",
        }
    }

    /// The failing checks, space-separated; why when undefined (in English, as `fluxgate qc`
    /// writes it); empty for a pass.
    #[must_use]
    pub fn reason(&self) -> String {
        match self {
            Self::Pass => String::new(),
            Self::Fail(checks) => checks
                .iter()
                .map(|c| c.name())
                .collect::<Vec<_>>()
                .join(" "),
            Self::Undefined(why) => why.to_string(),
        }
    }
}

/// One station's QC.
#[derive(Clone, Debug, PartialEq)]
pub struct StationQc {
    /// The angles the readings determine.
    pub angles: PartialAngles,
    /// φ − α where the tool points straight up (θ = 180°: α, φ and α + φ are undefined, their
    /// difference is not); `None` elsewhere.
    pub up_visir_minus_azimuth: Option<Angle>,
    /// Measured total gravity, m/s²; `None` when not finite.
    pub gtotal: Option<f64>,
    /// Measured total field, nT; `None` when not finite.
    pub btotal: Option<f64>,
    /// Measured − reference total gravity, mg.
    pub d_gtotal_mg: Option<f64>,
    /// Measured − reference total field, nT.
    pub d_btotal_nt: Option<f64>,
    /// Measured − reference dip, degrees.
    pub d_dip_deg: Option<f64>,
    /// The limits the station was held to.
    pub limits: Limits,
    /// The verdict.
    pub status: Status,
}

/// Checks one station's readings (in the model's units: fractions of `reference`'s
/// magnitudes) recovered by `recovery` against `reference`, within `limits`.
///
/// ```
/// use fluxgate_model::{forward, Field, Layout, Method, Orientation, Recovery};
/// use fluxgate_review::profile::Reference;
/// use fluxgate_review::qc::{check, Limits, Status};
/// let layout = Layout::ORTHOGONAL;
/// let truth = Orientation::from_degrees(30.0, 60.0, 45.0);
/// let readings = forward::simulate(&truth, &Field::from_dip_degrees(70.0), &layout);
/// let recovery = Recovery::new(Method::Exact, &layout).unwrap();
/// let earth = Reference { gravity: 9.81, field: 50_000.0, dip: 70.0 };
/// let qc = check(&readings, &recovery, &earth, &Limits::default());
/// assert_eq!(qc.status, Status::Pass);
/// assert!(qc.d_btotal_nt.unwrap().abs() < 1e-9 && qc.d_dip_deg.unwrap().abs() < 1e-12);
/// ```
#[must_use]
pub fn check(
    readings: &Readings,
    recovery: &Recovery,
    reference: &Reference,
    limits: &Limits,
) -> StationQc {
    let result = survey(readings, recovery);
    let angles = PartialAngles::of(&result);
    let g = recovery.gravity_in_body(readings.gravity).components();
    let m = recovery.field_in_body(readings.fluxgates).components();
    let finite = |x: f64| x.is_finite().then_some(x);
    let gtotal = finite(g.length() * reference.gravity);
    let btotal = finite(m.length() * reference.field);
    let d_gtotal_mg = gtotal.map(|g| (g - reference.gravity) / STANDARD_GRAVITY * 1e3);
    let d_btotal_nt = btotal.map(|b| b - reference.field);
    let d_dip_deg = angles.dip.map(|d| Angle::degrees(d) - reference.dip);
    let status = judge(
        [gtotal, btotal],
        [d_gtotal_mg, d_btotal_nt, d_dip_deg],
        limits,
        || {
            result
                .err()
                .map_or(Undefined::NoMagnitude, Undefined::Solve)
        },
    );
    let up_visir_minus_azimuth = match result {
        Err(SolveError::VerticalUp {
            visir_minus_azimuth,
            ..
        }) => Some(visir_minus_azimuth),
        _ => None,
    };
    StationQc {
        angles,
        up_visir_minus_azimuth,
        gtotal,
        btotal,
        d_gtotal_mg,
        d_btotal_nt,
        d_dip_deg,
        limits: *limits,
        status,
    }
}

mod budget_limits;
mod source;

pub use budget_limits::{limits_from, sigmas};
pub use source::{LimitSource, NO_BUDGET_LIMIT, NO_LIMITS};

/// The verdict on the deltas within `limits`; `why` says why when there is nothing to judge.
fn judge(
    [gtotal, btotal]: [Option<f64>; 2],
    deltas: [Option<f64>; 3],
    limits: &Limits,
    why: impl FnOnce() -> Undefined,
) -> Status {
    let [Some(dg), Some(db), Some(dd)] = deltas else {
        return Status::Undefined(why());
    };
    if !(gtotal.is_some_and(|g| g > 0.0) && btotal.is_some_and(|b| b > 0.0)) {
        return Status::Undefined(why());
    }
    // A check without a limit (NaN: no term of a tolerance moves it) is not judged.
    let over = |delta: f64, limit: f64| limit.is_finite() && delta.abs() > limit;
    let failing: Vec<Check> = [
        (Check::Gtotal, over(dg, limits.gtotal_mg)),
        (Check::Btotal, over(db, limits.btotal_nt)),
        (Check::Dip, over(dd, limits.dip_deg)),
    ]
    .into_iter()
    .filter_map(|(c, over)| over.then_some(c))
    .collect();
    if failing.is_empty() {
        Status::Pass
    } else {
        Status::Fail(failing)
    }
}

impl StationQc {
    /// The same station held to other `limits` (a station's own, from its tolerance budget).
    #[must_use]
    pub fn within(mut self, limits: &Limits) -> Self {
        if !matches!(self.status, Status::Undefined(_)) {
            self.status = judge(
                [self.gtotal, self.btotal],
                [self.d_gtotal_mg, self.d_btotal_nt, self.d_dip_deg],
                limits,
                || Undefined::NoMagnitude,
            );
        }
        self.limits = *limits;
        self
    }

    /// The orientation the station was read at, as far as the readings tell it: α taken as 0
    /// and φ as the magnetic toolface α + φ when vertical (where only their sum is known), and
    /// as φ − α when pointing up (where only their difference is: Rz(α) Ry(π) Rz(φ) is
    /// Rz(α − φ) Ry(π)); `None` without θ.
    #[must_use]
    pub fn orientation(&self) -> Option<fluxgate_model::Orientation> {
        let a = self.angles;
        let zenith = a.zenith?;
        let zero = Angle::from_radians(0.0);
        let (azimuth, visir) = match (a.azimuth, a.visir) {
            (Some(az), Some(v)) => (az, v),
            (None, Some(v)) => (zero, v),
            _ => match (a.toolface_mag, self.up_visir_minus_azimuth) {
                (Some(sum), _) => (zero, sum),
                (None, Some(difference)) => (zero, difference),
                (None, None) => return None,
            },
        };
        Some(fluxgate_model::Orientation {
            azimuth,
            zenith,
            visir,
        })
    }
}

#[cfg(test)]
mod tests;
