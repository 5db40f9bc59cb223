//! The inverse model: from `g` and `m` in Rb to the angles (eqs. 4–5, corrected).

use glam::DVec3;
use thiserror::Error;

use crate::angle::Angle;
use crate::forward::{Reading, Readings};
use crate::frame::{Body, Vector};
use crate::math;
use crate::recovery::Recovery;

/// Below this `sin θ` the tool counts as vertical and α, φ are not reported separately.
///
/// The rounding in φ = atan2(g_y, −g_x) is about 1e-16 / sin θ rad, and α inherits it; this
/// limit keeps it near 1e-10 rad, inside the model's promise of 1e-9 rad. (θ < 0.2″.)
pub const VERTICAL_SIN_ZENITH: f64 = 1e-6;

/// Below this ratio `|H| / |M|` (= |cos ν|) there is no horizontal field to take α from.
///
/// α's rounding error is about 1e-16 / |cos ν| rad; as for [`VERTICAL_SIN_ZENITH`], the
/// limit keeps it near 1e-10 rad. (|ν| > 89.99994°.)
pub const MIN_HORIZONTAL_FIELD: f64 = 1e-6;

/// Every angle the instrument reports, all defined.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angles {
    /// α in `[0, 2π)`.
    pub azimuth: Angle,
    /// θ in `[0, π]`.
    pub zenith: Angle,
    /// φ in `[0, 2π)`.
    pub visir: Angle,
    /// ν in `[−π/2, π/2]`.
    pub dip: Angle,
    /// The magnetic toolface α + φ, in `[0, 2π)`.
    pub toolface_mag: Angle,
}

/// The angles that some readings determine; `None` where undefined.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PartialAngles {
    /// α, when defined.
    pub azimuth: Option<Angle>,
    /// θ, when defined.
    pub zenith: Option<Angle>,
    /// φ, when defined.
    pub visir: Option<Angle>,
    /// ν, when defined.
    pub dip: Option<Angle>,
    /// α + φ, when defined.
    pub toolface_mag: Option<Angle>,
}

impl From<Angles> for PartialAngles {
    fn from(a: Angles) -> Self {
        Self {
            azimuth: Some(a.azimuth),
            zenith: Some(a.zenith),
            visir: Some(a.visir),
            dip: Some(a.dip),
            toolface_mag: Some(a.toolface_mag),
        }
    }
}

impl PartialAngles {
    /// What `result` determines: all of [`Angles`], or what its error still knows.
    #[must_use]
    pub fn of(result: &Result<Angles, SolveError>) -> Self {
        match result {
            Ok(angles) => (*angles).into(),
            Err(e) => e.known_angles(),
        }
    }
}

/// Readings from which some or all of the angles cannot be recovered. The message says what
/// and why; no NaN is ever returned in its place.
///
/// The variants that still determine some angles carry them: see
/// [`SolveError::known_angles`].
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum SolveError {
    /// A raw reading is NaN or infinite.
    #[error("reading {reading} is not a finite number")]
    NonFiniteReading {
        /// The offending reading.
        reading: Reading,
    },
    /// The recovered field overflowed (readings too large for the recovery matrix).
    #[error("the recovered field is not finite: readings too large for this layout")]
    NonFiniteField,
    /// `g_x = g_y = g_z = 0`.
    #[error("the accelerometer readings are all zero: no gravity, so no inclination or toolface")]
    ZeroGravity,
    /// The recovered field is exactly zero.
    #[error("the fluxgate readings give a zero magnetic field: no azimuth or dip")]
    ZeroField,
    /// The tool points straight down (θ ≈ 0): α and φ are not separately defined.
    #[error(
        "the tool is vertical (θ = {:.6}°, sin θ below {VERTICAL_SIN_ZENITH:e}): azimuth α and \
         visir φ are not separately defined, only the magnetic toolface α + φ",
        zenith.degrees()
    )]
    Vertical {
        /// θ, still defined.
        zenith: Angle,
        /// ν, still defined.
        dip: Angle,
        /// α + φ in `[0, 2π)`, still defined.
        toolface_mag: Angle,
    },
    /// The tool points straight up (θ ≈ 180°): only φ − α is defined, not α + φ.
    #[error(
        "the tool points straight up (θ = {:.6}°, sin θ below {VERTICAL_SIN_ZENITH:e}): \
         azimuth α, visir φ and the magnetic toolface α + φ are undefined; only φ − α is \
         ({:.6}°)",
        zenith.degrees(),
        visir_minus_azimuth.full_turn_degrees()
    )]
    VerticalUp {
        /// θ, still defined.
        zenith: Angle,
        /// ν, still defined.
        dip: Angle,
        /// φ − α in `[0, 2π)`, the one combination still defined.
        visir_minus_azimuth: Angle,
    },
    /// No horizontal field (at a magnetic pole, |cos ν| ≈ 0): α is undefined.
    #[error(
        "no horizontal magnetic field (|cos ν| below {MIN_HORIZONTAL_FIELD:e}, as at a magnetic \
         pole): azimuth α and magnetic toolface are undefined"
    )]
    NoHorizontalField {
        /// θ, still defined.
        zenith: Angle,
        /// φ, defined unless the tool is also vertical.
        visir: Option<Angle>,
        /// ν (±90°), still defined.
        dip: Angle,
    },
}

impl SolveError {
    /// The angles that these readings still determine.
    #[must_use]
    pub fn known_angles(&self) -> PartialAngles {
        use PartialAngles as P;
        match *self {
            Self::NonFiniteReading { .. }
            | Self::NonFiniteField
            | Self::ZeroGravity
            | Self::ZeroField => P::default(),
            Self::Vertical {
                zenith,
                dip,
                toolface_mag,
            } => P {
                zenith: Some(zenith),
                dip: Some(dip),
                toolface_mag: Some(toolface_mag),
                ..P::default()
            },
            Self::VerticalUp { zenith, dip, .. } => P {
                zenith: Some(zenith),
                dip: Some(dip),
                ..P::default()
            },
            Self::NoHorizontalField { zenith, visir, dip } => P {
                zenith: Some(zenith),
                visir,
                dip: Some(dip),
                ..P::default()
            },
        }
    }
}

/// `v` scaled so that its largest component is ±1, or `None` when it is zero. Makes every
/// later square safe from overflow and underflow, and the model scale-free.
fn unit_scaled(v: DVec3) -> Option<DVec3> {
    let largest = v.abs().max_element();
    (largest > 0.0).then(|| v / largest)
}

/// Recovers the angles from gravity and the field in Rb (any units; only directions count).
///
/// φ and θ by eq. (4) (with atan2); α and ν by eq. (5), corrected: with
///
/// ```text
/// north = m_z sin θ + cos θ (m_x cos φ − m_y sin φ)   (= |M| cos ν cos α)
/// east  = −(m_x sin φ + m_y cos φ)                    (= |M| cos ν sin α)
/// down  = m_z cos θ + sin θ (m_y sin φ − m_x cos φ)    (= |M| sin ν)
/// ```
///
/// `α = atan2(east, north)` and `ν = atan2(down, √(north² + east²))`. The paper prints
/// `down` as α's denominator; see [`crate::printed::azimuth_as_printed`].
///
/// # Errors
/// [`SolveError`] for non-finite or zero input, a vertical tool (θ or ν and toolface still
/// given) or no horizontal field.
pub fn solve(
    gravity_in_body: Vector<Body>,
    field_in_body: Vector<Body>,
) -> Result<Angles, SolveError> {
    if !gravity_in_body.is_finite() {
        let g = gravity_in_body.components();
        let reading = [(g.x, Reading::Gx), (g.y, Reading::Gy)]
            .into_iter()
            .find_map(|(v, r)| (!v.is_finite()).then_some(r))
            .unwrap_or(Reading::Gz);
        return Err(SolveError::NonFiniteReading { reading });
    }
    if !field_in_body.is_finite() {
        return Err(SolveError::NonFiniteField);
    }
    let g = unit_scaled(gravity_in_body.components()).ok_or(SolveError::ZeroGravity)?;
    let m = unit_scaled(field_in_body.components()).ok_or(SolveError::ZeroField)?;
    let (g_len, m_len) = (g.length(), m.length());

    let across = math::hypot(g.x, g.y);
    let zenith = Angle::from_radians(math::atan2(across, g.z));
    if across / g_len < VERTICAL_SIN_ZENITH {
        return Err(vertical(g / g_len, m / m_len, zenith));
    }
    // Eq. (4): φ = atan2(g_y, −g_x); its sine and cosine straight from g.
    let visir = Angle::from_radians(math::atan2(g.y, -g.x)).wrapped_full_turn();
    let (sf, cf) = (g.y / across, -g.x / across);
    let (st, ct) = (across / g_len, g.z / g_len);

    // Eq. (5), corrected.
    let north = m.z * st + ct * (m.x * cf - m.y * sf);
    let east = -(m.x * sf + m.y * cf);
    let down = m.z * ct + st * (m.y * sf - m.x * cf);
    let horizontal = math::hypot(north, east);
    let dip = Angle::from_radians(math::atan2(down, horizontal));
    if horizontal / m_len < MIN_HORIZONTAL_FIELD {
        return Err(SolveError::NoHorizontalField {
            zenith,
            visir: Some(visir),
            dip,
        });
    }
    let azimuth = Angle::from_radians(math::atan2(east, north)).wrapped_full_turn();
    Ok(Angles {
        azimuth,
        zenith,
        visir,
        dip,
        toolface_mag: (azimuth + visir).wrapped_full_turn(),
    })
}

/// Eq. (5)'s three sums, corrected, for the field `m` in Rb seen at zenith angle θ and visir
/// angle φ: `[north, east, down]`, which are `|M| (cos ν cos α, cos ν sin α, sin ν)` — the
/// field in the level frame turned to the tool's azimuth. [`solve`] takes α and ν from the
/// same sums (with θ's and φ's sines and cosines straight from `g`); this form is for showing
/// them.
///
/// ```
/// use fluxgate_model::{forward, eq5_sums, Field, Orientation};
/// let truth = Orientation::from_degrees(30.0, 60.0, 45.0);
/// let field = Field::from_dip_degrees(70.0);
/// let m = forward::field_in_body(&truth, &field);
/// let [north, east, down] = eq5_sums(m, truth.zenith, truth.visir);
/// let (a, n) = (30f64.to_radians(), 70f64.to_radians());
/// assert!((north - n.cos() * a.cos()).abs() < 1e-15);
/// assert!((east - n.cos() * a.sin()).abs() < 1e-15);
/// assert!((down - n.sin()).abs() < 1e-15);
/// ```
#[must_use]
pub fn eq5_sums(field_in_body: Vector<Body>, zenith: Angle, visir: Angle) -> [f64; 3] {
    let m = field_in_body.components();
    let (sf, cf) = (visir.sin(), visir.cos());
    let (st, ct) = (zenith.sin(), zenith.cos());
    [
        m.z * st + ct * (m.x * cf - m.y * sf),
        -(m.x * sf + m.y * cf),
        m.z * ct + st * (m.y * sf - m.x * cf),
    ]
}

/// The vertical case, from unit `g` and unit `m` in Rb, without φ.
///
/// The rotation `R = body_from_reference` has columns north, east, down in Rb:
/// `down = ĝ`, `north = ĝ × (m × ĝ) / |m × ĝ|`, `east = (ĝ × m) / |m × ĝ|`. From the product
/// `A(z, φ) A(y, θ) A(z, α)`, `R01 − R10 = (1 + cos θ) sin(α + φ)` and
/// `R00 + R11 = (1 + cos θ) cos(α + φ)`, well defined at θ = 0; likewise
/// `R01 + R10 = (1 − cos θ) sin(φ − α)`, `R11 − R00 = (1 − cos θ) cos(φ − α)` at θ = π.
fn vertical(down: DVec3, m: DVec3, zenith: Angle) -> SolveError {
    let m_cross_down = m.cross(down);
    let horizontal = m_cross_down.length();
    let dip = Angle::from_radians(math::atan2(m.dot(down), horizontal));
    if horizontal < MIN_HORIZONTAL_FIELD {
        return SolveError::NoHorizontalField {
            zenith,
            visir: None,
            dip,
        };
    }
    let north = down.cross(m_cross_down) / horizontal;
    let east = down.cross(m) / horizontal;
    if down.z > 0.0 {
        SolveError::Vertical {
            zenith,
            dip,
            toolface_mag: Angle::from_radians(math::atan2(east.x - north.y, north.x + east.y))
                .wrapped_full_turn(),
        }
    } else {
        SolveError::VerticalUp {
            zenith,
            dip,
            visir_minus_azimuth: Angle::from_radians(math::atan2(
                east.x + north.y,
                east.y - north.x,
            ))
            .wrapped_full_turn(),
        }
    }
}

/// The whole inverse chain for one set of raw readings: the channels' bias and scale undone,
/// `m = P F` by `recovery`, then [`solve`].
///
/// # Errors
/// [`SolveError::NonFiniteReading`] names the first bad raw reading; otherwise as
/// [`solve`].
pub fn survey(readings: &Readings, recovery: &Recovery) -> Result<Angles, SolveError> {
    if let Some(reading) = readings.first_non_finite() {
        return Err(SolveError::NonFiniteReading { reading });
    }
    solve(
        recovery.gravity_in_body(readings.gravity),
        recovery.field_in_body(readings.fluxgates),
    )
}
