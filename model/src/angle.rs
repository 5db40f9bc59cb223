//! [`Angle`]: a plane angle, radians inside, degrees at the edges.

use core::f64::consts::{PI, TAU};
use core::ops::{Add, Neg, Sub};

use crate::math;

/// A plane angle. Stored in radians; construct and read it in either unit.
///
/// ```
/// use fluxgate_model::Angle;
/// let a = Angle::from_degrees(90.0);
/// assert!((a.radians() - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// assert_eq!(Angle::from_radians(-0.5 * core::f64::consts::PI).full_turn_degrees(), 270.0);
/// // Wrapping never yields −0 (which would print as "-0"):
/// assert!(Angle::from_radians(-0.0).full_turn_degrees().is_sign_positive());
/// assert!(Angle::from_radians(-0.0).wrapped_full_turn().radians().is_sign_positive());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
pub struct Angle {
    radians: f64,
}

impl Angle {
    /// The zero angle.
    pub const ZERO: Self = Self { radians: 0.0 };

    /// An angle of `radians` radians.
    #[must_use]
    pub const fn from_radians(radians: f64) -> Self {
        Self { radians }
    }

    /// An angle of `degrees` degrees.
    #[must_use]
    pub fn from_degrees(degrees: f64) -> Self {
        Self {
            radians: degrees.to_radians(),
        }
    }

    /// The angle in radians, as stored.
    #[must_use]
    pub const fn radians(self) -> f64 {
        self.radians
    }

    /// The angle in degrees.
    #[must_use]
    pub fn degrees(self) -> f64 {
        self.radians.to_degrees()
    }

    /// Sine of the angle.
    #[must_use]
    pub fn sin(self) -> f64 {
        math::sin(self.radians)
    }

    /// Cosine of the angle.
    #[must_use]
    pub fn cos(self) -> f64 {
        math::cos(self.radians)
    }

    /// The same direction, wrapped into `[0, 2π)`.
    #[must_use]
    pub fn wrapped_full_turn(self) -> Self {
        Self::from_radians(math::wrap(self.radians, TAU))
    }

    /// The same direction, wrapped into `(−π, π]`.
    #[must_use]
    pub fn wrapped_half_turn(self) -> Self {
        let r = math::wrap(self.radians, TAU);
        Self::from_radians(if r > PI { r - TAU } else { r })
    }

    /// The direction in degrees, wrapped into `[0, 360)` — in degrees, so that rounding
    /// never yields `360` itself.
    #[must_use]
    pub fn full_turn_degrees(self) -> f64 {
        math::wrap(self.degrees(), 360.0)
    }

    /// Whether the stored value is finite (neither NaN nor infinite).
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.radians.is_finite()
    }

    /// The smallest rotation from `other` to `self` as a signed angle in `(−π, π]`:
    /// the error of a recovered direction, ignoring whole turns.
    #[must_use]
    pub fn difference(self, other: Self) -> Self {
        (self - other).wrapped_half_turn()
    }
}

impl Add for Angle {
    type Output = Self;
    fn add(self, rhs: Self) -> Self {
        Self::from_radians(self.radians + rhs.radians)
    }
}

impl Sub for Angle {
    type Output = Self;
    fn sub(self, rhs: Self) -> Self {
        Self::from_radians(self.radians - rhs.radians)
    }
}

impl Neg for Angle {
    type Output = Self;
    fn neg(self) -> Self {
        Self::from_radians(-self.radians)
    }
}
