//! What can go wrong, each with a message that says what and why. No NaN is ever returned in
//! their place.

use thiserror::Error;

use crate::Angle;
use crate::channels::{ChannelKey, MIN_SCALE};
use crate::forward::Reading;
use crate::layout::{Fluxgate, LayoutKey, MAX_CONDITION, MIN_PIVOT};
use crate::recovery::Method;
use crate::solve::{MIN_HORIZONTAL_FIELD, VERTICAL_SIN_ZENITH};

/// A layout that cannot be inverted, or that one recovery method cannot use.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum LayoutError {
    /// An angle of the layout is NaN or infinite.
    #[error("layout angle `{key}` is not a finite number")]
    NonFinite {
        /// The offending angle.
        key: LayoutKey,
    },
    /// A channel's bias is not finite, or its scale is not finite or below [`MIN_SCALE`]
    /// (what the model cannot compute with); or, where a layout is read from a file, a value
    /// outside [`ChannelKey::sensor_range`] (what no sensor has). The message says which.
    #[error("channel `{key}` = {} cannot be used: {}", ShowNumber(*value), why_unusable(*key, *value))]
    BadChannel {
        /// The offending bias or scale.
        key: ChannelKey,
        /// Its value.
        value: f64,
    },
    /// Two sensitivity axes (nearly) coincide, so their readings cannot be told apart.
    #[error(
        "degenerate layout: the {first} and {second} sensitivity axes are parallel \
         ({angle_deg:.4}° apart{}), so the field components along them cannot be told apart",
        if *opposite { ", pointing opposite ways" } else { "" }
    )]
    ParallelAxes {
        /// One of the two fluxgates.
        first: Fluxgate,
        /// The other.
        second: Fluxgate,
        /// Angle between the two axes (as lines), degrees.
        angle_deg: f64,
        /// Whether they point in opposite directions.
        opposite: bool,
    },
    /// The three sensitivity axes (nearly) lie in one plane.
    #[error(
        "degenerate layout: F_x, F_y and F_z lie (nearly) in one plane (condition number of K \
         {}, limit {MAX_CONDITION:e}), so the field across that plane cannot be measured",
        ShowCondition(*condition)
    )]
    CoplanarAxes {
        /// `‖K‖·‖K⁻¹‖`; infinite when `K` is exactly singular.
        condition: f64,
    },
    /// A recovery method divides by a coefficient that is (nearly) zero for this layout.
    #[error(
        "the {method} method divides by {divisor} = {value:.3e}, which is below {MIN_PIVOT:e}: \
         it cannot recover the field for this layout"
    )]
    DivisionByZero {
        /// The method that cannot be used.
        method: Method,
        /// The divisor, as a formula (e.g. `cos β1`).
        divisor: &'static str,
        /// Its value.
        value: f64,
    },
}

/// Why a channel's value cannot be used.
fn why_unusable(key: ChannelKey, value: f64) -> &'static str {
    if !value.is_finite() {
        "it is not a finite number"
    } else if key.is_scale() && value < MIN_SCALE {
        "a scale below 0.001 reads (almost) nothing, or reads backwards"
    } else if key.is_scale() {
        "a sensor's scale is within 0.5 to 2 (ideal 1)"
    } else {
        "a sensor's bias is within -0.5 to 0.5 of the field (ideal 0)"
    }
}

/// A number short whatever its size: as written for everyday magnitudes, in exponent form
/// beyond them (`1e300`, not three hundred digits).
pub(crate) struct ShowNumber(pub f64);

impl core::fmt::Display for ShowNumber {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let magnitude = self.0.abs();
        if self.0 == 0.0 || (1e-5..1e16).contains(&magnitude) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:?}", self.0)
        }
    }
}

/// Shows a condition number, or says that the matrix is singular.
struct ShowCondition(f64);

impl core::fmt::Display for ShowCondition {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        if self.0.is_finite() {
            write!(f, "{:.3e}", self.0)
        } else {
            f.write_str("infinite: K is singular")
        }
    }
}

/// Readings from which some or all of the angles cannot be recovered.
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
    pub fn known_angles(&self) -> crate::PartialAngles {
        use crate::PartialAngles as P;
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
