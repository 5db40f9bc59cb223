//! The four ways to turn the fluxgate readings `F` back into the field `m` in Rb.
//!
//! Every method is linear, `m = P F`; they differ in the matrix `P` and in what they know
//! about the layout. [`Recovery`] builds `P` once per layout, so a batch costs one 3×3
//! product per row.

use crate::channels::Channels;
use crate::frame::{Body, Fluxgates, Transform, Vector};
use crate::layout::{Layout, LayoutError, MIN_PIVOT};
use crate::math;
use crate::method::Method;

/// A method prepared for one layout: the matrix `P` of `m = P F`, and the layout's channels
/// (bias and scale), which every method undoes first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Recovery {
    method: Method,
    body_from_fluxgates: Transform<Body, Fluxgates>,
    channels: Channels,
}

impl Recovery {
    /// Prepares `method` for `layout`.
    ///
    /// # Errors
    /// [`LayoutError`] when the method cannot invert this layout: `exact` when `K` is
    /// degenerate ([`Layout::check`]); `nominal` when `cos β1` or `cos β2` is below
    /// [`MIN_PIVOT`]; `paper` when `k_x`, `l_y` or `n_z` is. `orthogonal` never fails, but
    /// every method refuses a layout with a non-finite angle or an unusable channel.
    pub fn new(method: Method, layout: &Layout) -> Result<Self, LayoutError> {
        let checked = layout.check();
        if let Err(e @ (LayoutError::NonFinite { .. } | LayoutError::BadChannel { .. })) = checked {
            return Err(e);
        }
        let body_from_fluxgates = match method {
            Method::Orthogonal => Transform::from_matrix(glam::DMat3::IDENTITY),
            Method::Nominal => nominal_matrix(layout)?,
            Method::Paper => paper_matrix(layout)?,
            Method::Exact => {
                checked?;
                layout.fluxgates_from_body().inverse()
            }
        };
        Ok(Self {
            method,
            body_from_fluxgates,
            channels: layout.channels,
        })
    }

    /// The method this recovery applies.
    #[must_use]
    pub const fn method(&self) -> Method {
        self.method
    }

    /// The matrix `P` of `m = P F`.
    #[must_use]
    pub const fn body_from_fluxgates(&self) -> Transform<Body, Fluxgates> {
        self.body_from_fluxgates
    }

    /// The field in Rb as this method recovers it from the readings `fluxgates`: the
    /// channels' bias and scale undone, then `P`.
    #[must_use]
    pub fn field_in_body(&self, fluxgates: Vector<Fluxgates>) -> Vector<Body> {
        let ideal = self.channels.undo_fluxgates(fluxgates.components());
        self.body_from_fluxgates * Vector::new(ideal)
    }

    /// Gravity in Rb from the accelerometer readings: their bias and scale undone.
    #[must_use]
    pub fn gravity_in_body(&self, accelerometers: Vector<Body>) -> Vector<Body> {
        Vector::new(self.channels.undo_gravity(accelerometers.components()))
    }

    /// The channels this recovery undoes.
    #[must_use]
    pub const fn channels(&self) -> &Channels {
        &self.channels
    }
}

fn check_pivot(method: Method, divisor: &'static str, value: f64) -> Result<f64, LayoutError> {
    if math::abs(value) < MIN_PIVOT {
        Err(LayoutError::DivisionByZero {
            method,
            divisor,
            value,
        })
    } else {
        Ok(value)
    }
}

/// Eq. (7) as a matrix: rows `(1/c1, 0, s1/c1)`, `(0, 1/c2, −s2/c2)`, `(0, 0, 1)`.
fn nominal_matrix(layout: &Layout) -> Result<Transform<Body, Fluxgates>, LayoutError> {
    let c1 = check_pivot(Method::Nominal, "cos β1", layout.beta1.cos())?;
    let c2 = check_pivot(Method::Nominal, "cos β2", layout.beta2.cos())?;
    let (s1, s2) = (layout.beta1.sin(), layout.beta2.sin());
    Ok(Transform::from_rows([
        [1.0 / c1, 0.0, s1 / c1],
        [0.0, 1.0 / c2, -s2 / c2],
        [0.0, 0.0, 1.0],
    ]))
}

/// Eq. (10) as printed, as a matrix:
///
/// ```text
/// m_x = [M_x − (l_x/l_y) M_y − (n_x/n_z) M_z] / k_x
/// m_y = [M_y − (k_y/k_x) M_x − (n_y/n_z) M_z] / l_y
/// m_z = [M_z − (l_z/l_y) M_y − (k_z/k_x) M_x] / n_z
/// ```
fn paper_matrix(layout: &Layout) -> Result<Transform<Body, Fluxgates>, LayoutError> {
    let c = layout.coefficients();
    let k_x = check_pivot(Method::Paper, "k_x = cos(β1+Δβ1)·cos δx", c.k_x)?;
    let l_y = check_pivot(Method::Paper, "l_y = cos(β2+Δβ2)·cos δy", c.l_y)?;
    let n_z = check_pivot(Method::Paper, "n_z = cos λ·cos ε", c.n_z)?;
    Ok(Transform::from_rows([
        [1.0 / k_x, -(c.l_x / l_y) / k_x, -(c.n_x / n_z) / k_x],
        [-(c.k_y / k_x) / l_y, 1.0 / l_y, -(c.n_y / n_z) / l_y],
        [-(c.k_z / k_x) / n_z, -(c.l_z / l_y) / n_z, 1.0 / n_z],
    ]))
}
