//! The fluxgates' layout in the housing: intended tilts β1, β2 and six small deviations.

use core::fmt;
use core::str::FromStr;

use glam::DVec3;
use thiserror::Error;

use crate::angle::Angle;
use crate::channels::{ChannelKey, Channels, MIN_SCALE};
use crate::frame::{Body, Fluxgates, Transform, Vector};
use crate::math;
use crate::method::Method;
use crate::rotation::{Axis, plane_rotation};

/// Largest Frobenius condition number `‖K‖·‖K⁻¹‖` a recovery matrix may have.
///
/// The model promises angles to 1e-9 rad. Rounding in the readings (~1e-16 relative) is
/// amplified by at most the condition number in the recovered field, so 1e6 keeps that
/// amplified rounding near 1e-10 — inside the promise with a margin. A layout past it
/// (for instance β1 = 90°, which puts F_x along −z_b, parallel to F_z) is degenerate.
pub const MAX_CONDITION: f64 = 1e6;

/// Below this sine of the angle between two sensitivity axes, a degenerate layout is blamed
/// on that pair (rather than on all three being coplanar). `1/MAX_CONDITION` scale: a pair
/// this close alone nearly exhausts the condition budget.
pub const PARALLEL_AXES_SIN: f64 = 1e-4;

/// Smallest magnitude of a coefficient that eq. (10) divides by (`k_x`, `l_y`, `n_z`):
/// `1/MAX_CONDITION`, the same budget as [`MAX_CONDITION`].
pub const MIN_PIVOT: f64 = 1.0 / MAX_CONDITION;

/// One of the three fluxgates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fluxgate {
    /// F_x: nominally in the x_b z_b plane, at β1 to x_b.
    X,
    /// F_y: nominally in the y_b z_b plane, at β2 to y_b.
    Y,
    /// F_z: nominally along z_b.
    Z,
}

impl Fluxgate {
    /// The three, in reading order.
    pub const ALL: [Self; 3] = [Self::X, Self::Y, Self::Z];

    /// The paper's name: `F_x`, `F_y`, `F_z`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::X => "F_x",
            Self::Y => "F_y",
            Self::Z => "F_z",
        }
    }

    const fn index(self) -> usize {
        match self {
            Self::X => 0,
            Self::Y => 1,
            Self::Z => 2,
        }
    }
}

impl fmt::Display for Fluxgate {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Where the three fluxgates' sensitivity axes point in the housing.
///
/// `beta1`, `beta2` are the intended tilts (eq. 6); the rest are the small deviations of a
/// real build (eqs. 8–9). All zero is the classic orthogonal sensor.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Layout {
    /// β1: F_x's intended tilt from x_b towards −z_b, in the x_b z_b plane.
    pub beta1: Angle,
    /// β2: F_y's intended tilt from y_b towards +z_b, in the y_b z_b plane.
    pub beta2: Angle,
    /// Δβ1: error of β1 as built.
    pub dbeta1: Angle,
    /// Δβ2: error of β2 as built.
    pub dbeta2: Angle,
    /// δx: F_x turned out of the x_b z_b plane, about z_b.
    pub delta_x: Angle,
    /// δy: F_y turned out of the y_b z_b plane, about z_b.
    pub delta_y: Angle,
    /// λ: F_z tilted off z_b by a turn about x_b, i.e. in the y_b z_b plane (towards −y_b).
    /// The paper's prose places λ in the x_b z_b plane; its matrix `A(x, λ)` does not.
    pub lambda: Angle,
    /// ε: F_z tilted off z_b by a turn about y_b, i.e. in the x_b z_b plane (towards +x_b).
    /// The paper's prose places ε in the y_b z_b plane; its matrix `A(y, ε)` does not.
    pub epsilon: Angle,
    /// The six channels' bias and scale (ideal: [`Channels::IDENTITY`], the paper's model).
    pub channels: Channels,
}

/// The entries of `K` (eqs. 8–10), row by row: `F = K m`, with rows `(k_x, l_x, n_x)`,
/// `(k_y, l_y, n_y)`, `(k_z, l_z, n_z)` — each row is one fluxgate's unit sensitivity axis
/// in Rb.
#[allow(missing_docs)] // each field is named exactly as in the paper; see the type's doc
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    pub k_x: f64,
    pub l_x: f64,
    pub n_x: f64,
    pub k_y: f64,
    pub l_y: f64,
    pub n_y: f64,
    pub k_z: f64,
    pub l_z: f64,
    pub n_z: f64,
}

impl Layout {
    /// The classic sensor: all three fluxgates along the body axes.
    pub const ORTHOGONAL: Self = Self {
        beta1: Angle::ZERO,
        beta2: Angle::ZERO,
        dbeta1: Angle::ZERO,
        dbeta2: Angle::ZERO,
        delta_x: Angle::ZERO,
        delta_y: Angle::ZERO,
        lambda: Angle::ZERO,
        epsilon: Angle::ZERO,
        channels: Channels::IDENTITY,
    };

    /// Tilted by `beta1`, `beta2` exactly as drawn (no deviations).
    #[must_use]
    pub fn tilted(beta1: Angle, beta2: Angle) -> Self {
        Self {
            beta1,
            beta2,
            ..Self::ORTHOGONAL
        }
    }

    /// The layout as drawn: the same β1, β2 with all deviations zero and ideal channels.
    /// What the `nominal` recovery believes about the axes.
    #[must_use]
    pub fn as_drawn(&self) -> Self {
        Self::tilted(self.beta1, self.beta2)
    }

    /// Whether all six deviations are exactly zero and the channels ideal.
    #[must_use]
    pub fn has_no_deviations(&self) -> bool {
        *self == self.as_drawn()
    }

    /// The angle stored under `key`.
    #[must_use]
    pub fn get(&self, key: LayoutKey) -> Angle {
        match key {
            LayoutKey::Beta1 => self.beta1,
            LayoutKey::Beta2 => self.beta2,
            LayoutKey::Dbeta1 => self.dbeta1,
            LayoutKey::Dbeta2 => self.dbeta2,
            LayoutKey::DeltaX => self.delta_x,
            LayoutKey::DeltaY => self.delta_y,
            LayoutKey::Lambda => self.lambda,
            LayoutKey::Epsilon => self.epsilon,
        }
    }

    /// The angle stored under `key`, for writing.
    pub fn get_mut(&mut self, key: LayoutKey) -> &mut Angle {
        match key {
            LayoutKey::Beta1 => &mut self.beta1,
            LayoutKey::Beta2 => &mut self.beta2,
            LayoutKey::Dbeta1 => &mut self.dbeta1,
            LayoutKey::Dbeta2 => &mut self.dbeta2,
            LayoutKey::DeltaX => &mut self.delta_x,
            LayoutKey::DeltaY => &mut self.delta_y,
            LayoutKey::Lambda => &mut self.lambda,
            LayoutKey::Epsilon => &mut self.epsilon,
        }
    }

    /// The coefficients `k, l, n` in closed form, as the paper defines them after eq. (10):
    ///
    /// ```text
    /// k_x = cos(β1+Δβ1) cos δx   l_x = cos(β1+Δβ1) sin δx   n_x = −sin(β1+Δβ1)
    /// k_y = −cos(β2+Δβ2) sin δy  l_y = cos(β2+Δβ2) cos δy   n_y =  sin(β2+Δβ2)
    /// k_z = cos λ sin ε          l_z = −sin λ               n_z =  cos λ cos ε
    /// ```
    #[must_use]
    pub fn coefficients(&self) -> Coefficients {
        let b1 = self.beta1 + self.dbeta1;
        let b2 = self.beta2 + self.dbeta2;
        Coefficients {
            k_x: b1.cos() * self.delta_x.cos(),
            l_x: b1.cos() * self.delta_x.sin(),
            n_x: -b1.sin(),
            k_y: -b2.cos() * self.delta_y.sin(),
            l_y: b2.cos() * self.delta_y.cos(),
            n_y: b2.sin(),
            k_z: self.lambda.cos() * self.epsilon.sin(),
            l_z: -self.lambda.sin(),
            n_z: self.lambda.cos() * self.epsilon.cos(),
        }
    }

    /// `K`, from the rotation matrices of eqs. (8)–(9):
    /// row x = `e1ᵀ A(y, β1+Δβ1) A(z, δx)`, row y = `e2ᵀ A(x, β2+Δβ2) A(z, δy)`,
    /// row z = `e3ᵀ A(x, λ) A(y, ε)`. Maps the field in Rb to the three readings.
    #[must_use]
    pub fn fluxgates_from_body(&self) -> Transform<Fluxgates, Body> {
        let row_x = (plane_rotation(Axis::Y, self.beta1 + self.dbeta1)
            * plane_rotation(Axis::Z, self.delta_x))
        .row(0);
        let row_y = (plane_rotation(Axis::X, self.beta2 + self.dbeta2)
            * plane_rotation(Axis::Z, self.delta_y))
        .row(1);
        let row_z =
            (plane_rotation(Axis::X, self.lambda) * plane_rotation(Axis::Y, self.epsilon)).row(2);
        Transform::from_rows([row_x.to_array(), row_y.to_array(), row_z.to_array()])
    }

    /// Fluxgate `which`'s unit sensitivity axis in Rb, as built.
    #[must_use]
    pub fn axis_in_body(&self, which: Fluxgate) -> Vector<Body> {
        Vector::new(self.fluxgates_from_body().row(which.index()))
    }

    /// Fluxgate `which`'s unit sensitivity axis in Rb, as drawn (β only).
    #[must_use]
    pub fn drawn_axis_in_body(&self, which: Fluxgate) -> Vector<Body> {
        self.as_drawn().axis_in_body(which)
    }

    /// The Frobenius condition number of `K` (`∞` when singular).
    #[must_use]
    pub fn condition_number(&self) -> f64 {
        frobenius_condition(self.fluxgates_from_body())
    }

    /// Checks that the layout can be inverted: every angle finite, every channel usable
    /// ([`Channels::first_unusable`]) and `K` within [`MAX_CONDITION`]. The error says which
    /// angle, channel or axes are to blame.
    ///
    /// # Errors
    /// [`LayoutError::NonFinite`], [`LayoutError::BadChannel`],
    /// [`LayoutError::ParallelAxes`] or [`LayoutError::CoplanarAxes`].
    pub fn check(&self) -> Result<(), LayoutError> {
        if let Some(key) = LayoutKey::ALL
            .into_iter()
            .find(|&k| !self.get(k).is_finite())
        {
            return Err(LayoutError::NonFinite { key });
        }
        if let Some((key, value)) = self.channels.first_unusable() {
            return Err(LayoutError::BadChannel { key, value });
        }
        let k = self.fluxgates_from_body();
        let condition = frobenius_condition(k);
        if condition <= MAX_CONDITION {
            return Ok(());
        }
        Err(self.blame_axes(condition))
    }

    /// Names the axes behind a degenerate `K` with the given condition number.
    fn blame_axes(&self, condition: f64) -> LayoutError {
        let axis = |f| self.axis_in_body(f).components();
        let pairs = [
            (Fluxgate::X, Fluxgate::Y),
            (Fluxgate::X, Fluxgate::Z),
            (Fluxgate::Y, Fluxgate::Z),
        ];
        let closest = pairs
            .into_iter()
            .map(|(a, b)| (a, b, axis(a).cross(axis(b)).length(), axis(a).dot(axis(b))))
            .min_by(|p, q| p.2.total_cmp(&q.2));
        match closest {
            Some((first, second, sin, cos)) if sin < PARALLEL_AXES_SIN => {
                LayoutError::ParallelAxes {
                    first,
                    second,
                    angle_deg: math::atan2(sin, math::abs(cos)).to_degrees(),
                    opposite: cos < 0.0,
                }
            }
            _ => LayoutError::CoplanarAxes { condition },
        }
    }
}

/// A layout that cannot be inverted, or that one recovery method cannot use. The message
/// says what and why; no NaN is ever returned in its place.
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
struct ShowNumber(f64);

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

/// `‖A‖_F ‖A⁻¹‖_F`, or `∞` when `A` is singular (or the product overflows).
#[must_use]
pub(crate) fn frobenius_condition<To, From>(a: Transform<To, From>) -> f64
where
    To: crate::frame::Frame,
    From: crate::frame::Frame,
{
    let m = a.matrix();
    let det = m.determinant();
    if det == 0.0 || !det.is_finite() {
        return f64::INFINITY;
    }
    let frobenius = |m: glam::DMat3| {
        let [c0, c1, c2] = [m.x_axis, m.y_axis, m.z_axis];
        math::sqrt(c0.length_squared() + c1.length_squared() + c2.length_squared())
    };
    let condition = frobenius(m) * frobenius(m.inverse());
    if condition.is_finite() {
        condition
    } else {
        f64::INFINITY
    }
}

/// The names of a layout's angles, as used in layout files and the app's address.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LayoutKey {
    /// `beta1`: β1.
    Beta1,
    /// `beta2`: β2.
    Beta2,
    /// `dbeta1`: Δβ1.
    Dbeta1,
    /// `dbeta2`: Δβ2.
    Dbeta2,
    /// `delta_x`: δx.
    DeltaX,
    /// `delta_y`: δy.
    DeltaY,
    /// `lambda`: λ.
    Lambda,
    /// `epsilon`: ε.
    Epsilon,
}

impl LayoutKey {
    /// All eight, in the documented order.
    pub const ALL: [Self; 8] = [
        Self::Beta1,
        Self::Beta2,
        Self::Dbeta1,
        Self::Dbeta2,
        Self::DeltaX,
        Self::DeltaY,
        Self::Lambda,
        Self::Epsilon,
    ];

    /// The key as written in files: `beta1`, `beta2`, `dbeta1`, `dbeta2`, `delta_x`,
    /// `delta_y`, `lambda`, `epsilon`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Beta1 => "beta1",
            Self::Beta2 => "beta2",
            Self::Dbeta1 => "dbeta1",
            Self::Dbeta2 => "dbeta2",
            Self::DeltaX => "delta_x",
            Self::DeltaY => "delta_y",
            Self::Lambda => "lambda",
            Self::Epsilon => "epsilon",
        }
    }

    /// The paper's symbol: β1, β2, Δβ1, Δβ2, δx, δy, λ, ε.
    #[must_use]
    pub const fn symbol(self) -> &'static str {
        match self {
            Self::Beta1 => "β1",
            Self::Beta2 => "β2",
            Self::Dbeta1 => "Δβ1",
            Self::Dbeta2 => "Δβ2",
            Self::DeltaX => "δx",
            Self::DeltaY => "δy",
            Self::Lambda => "λ",
            Self::Epsilon => "ε",
        }
    }

    /// Whether this is one of the six small deviations (not β1 or β2).
    #[must_use]
    pub const fn is_deviation(self) -> bool {
        !matches!(self, Self::Beta1 | Self::Beta2)
    }
}

impl fmt::Display for LayoutKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A key that is not one of [`LayoutKey::ALL`]'s names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnknownLayoutKey;

impl FromStr for LayoutKey {
    type Err = UnknownLayoutKey;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or(UnknownLayoutKey)
    }
}

/// Unit vector helper for tests and callers that want `K`'s rows as plain vectors.
impl Coefficients {
    /// The three rows of `K` as vectors.
    #[must_use]
    pub fn rows(&self) -> [DVec3; 3] {
        [
            DVec3::new(self.k_x, self.l_x, self.n_x),
            DVec3::new(self.k_y, self.l_y, self.n_y),
            DVec3::new(self.k_z, self.l_z, self.n_z),
        ]
    }
}
