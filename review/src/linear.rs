//! First-order error propagation: the derivatives of the five reported angles with respect
//! to gravity `g` and the recovered field `m` in Rb, and of `K` with respect to each layout
//! angle — in closed form, so that a tolerance budget's linearised figure costs a few
//! dozen multiplications per orientation. The tests hold both against finite differences
//! of the model itself.
//!
//! The angles are written here in a form free of the intermediate φ and θ (an independent
//! route from the model's eqs. 4–5):
//!
//! ```text
//! φ = atan2(g_y, −g_x)          θ = atan2(√(g_x² + g_y²), g_z)
//! α = atan2(|g| (g × m)_z,  |g|² m_z − (m·g) g_z)
//! ν = atan2(m·g, |g × m|)        toolface = α + φ
//! ```
//!
//! (α: the tool axis z_b projected on the horizontal plane, measured from the horizontal
//! part of `m`, which points to magnetic north, towards `ĝ × north`, which is east.)

use fluxgate_model::{Layout, LayoutKey};
use glam::DVec3;

/// `∂q/∂g` and `∂q/∂m` for each of the five quantities (α, θ, φ, ν, α + φ, in
/// [`crate::Quantity::ALL`] order), in radians per unit of `g` and `m`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AngleGradients {
    /// `∂q/∂g`, per quantity.
    pub by_gravity: [DVec3; 5],
    /// `∂q/∂m`, per quantity.
    pub by_field: [DVec3; 5],
}

impl AngleGradients {
    /// The gradients at gravity `g` and field `m` (both in Rb, any scale). Meaningful where
    /// the angle is defined: an angle that is undefined there (α and φ when vertical, α at a
    /// magnetic pole) gets a non-finite or meaningless gradient.
    #[must_use]
    pub fn at(g: DVec3, m: DVec3) -> Self {
        let rho2 = g.x * g.x + g.y * g.y;
        let rho = libm::sqrt(rho2);
        let n2 = g.length_squared();
        let n = libm::sqrt(n2);

        // φ = atan2(g_y, −g_x).
        let visir_g = DVec3::new(g.y / rho2, -g.x / rho2, 0.0);
        // θ = atan2(ρ, g_z).
        let zenith_g = DVec3::new(g.z * g.x / (rho * n2), g.z * g.y / (rho * n2), -rho / n2);

        // α = atan2(Y, X), Y = |g| (g × m)_z, X = |g|² m_z − (m·g) g_z.
        let cross_z = g.x * m.y - g.y * m.x;
        let m_dot_g = m.dot(g);
        let y = n * cross_z;
        let x = n2 * m.z - m_dot_g * g.z;
        let y_g = g * (cross_z / n) + DVec3::new(m.y, -m.x, 0.0) * n;
        let y_m = DVec3::new(-g.y, g.x, 0.0) * n;
        let x_g = g * (2.0 * m.z) - m * g.z - DVec3::Z * m_dot_g;
        let x_m = DVec3::Z * n2 - g * g.z;
        let r2 = x * x + y * y;
        let azimuth_g = (y_g * x - x_g * y) / r2;
        let azimuth_m = (y_m * x - x_m * y) / r2;

        // ν = atan2(s, q), s = m·g, q = |w|, w = g × m.
        let w = g.cross(m);
        let q = w.length();
        let s = m_dot_g;
        let d2 = s * s + q * q;
        let q_g = m.cross(w) / q;
        let q_m = w.cross(g) / q;
        let dip_g = (m * q - q_g * s) / d2;
        let dip_m = (g * q - q_m * s) / d2;

        Self {
            by_gravity: [azimuth_g, zenith_g, visir_g, dip_g, azimuth_g + visir_g],
            by_field: [azimuth_m, DVec3::ZERO, DVec3::ZERO, dip_m, azimuth_m],
        }
    }

    /// The change of each quantity, in radians, for a small change `dg` of gravity and `dm`
    /// of the field.
    #[must_use]
    pub fn change(&self, dg: DVec3, dm: DVec3) -> [f64; 5] {
        core::array::from_fn(|i| self.by_gravity[i].dot(dg) + self.by_field[i].dot(dm))
    }
}

/// `∂K/∂key` at `layout`, per radian of that angle, as the three rows of the matrix (each
/// the derivative of one fluxgate's unit sensitivity axis in Rb). β1 and Δβ1 enter `K` only
/// through their sum, and so share a derivative; likewise β2 and Δβ2.
#[must_use]
pub fn axes_derivative(layout: &Layout, key: LayoutKey) -> [DVec3; 3] {
    let b1 = layout.beta1 + layout.dbeta1;
    let b2 = layout.beta2 + layout.dbeta2;
    let (s1, c1) = (b1.sin(), b1.cos());
    let (s2, c2) = (b2.sin(), b2.cos());
    let (sdx, cdx) = (layout.delta_x.sin(), layout.delta_x.cos());
    let (sdy, cdy) = (layout.delta_y.sin(), layout.delta_y.cos());
    let (sl, cl) = (layout.lambda.sin(), layout.lambda.cos());
    let (se, ce) = (layout.epsilon.sin(), layout.epsilon.cos());
    let zero = DVec3::ZERO;
    match key {
        // Row x = (cos b1 cos δx, cos b1 sin δx, −sin b1).
        LayoutKey::Beta1 | LayoutKey::Dbeta1 => [DVec3::new(-s1 * cdx, -s1 * sdx, -c1), zero, zero],
        LayoutKey::DeltaX => [DVec3::new(-c1 * sdx, c1 * cdx, 0.0), zero, zero],
        // Row y = (−cos b2 sin δy, cos b2 cos δy, sin b2).
        LayoutKey::Beta2 | LayoutKey::Dbeta2 => [zero, DVec3::new(s2 * sdy, -s2 * cdy, c2), zero],
        LayoutKey::DeltaY => [zero, DVec3::new(-c2 * cdy, -c2 * sdy, 0.0), zero],
        // Row z = (cos λ sin ε, −sin λ, cos λ cos ε).
        LayoutKey::Lambda => [zero, zero, DVec3::new(-sl * se, -cl, -sl * ce)],
        LayoutKey::Epsilon => [zero, zero, DVec3::new(cl * ce, 0.0, -cl * se)],
    }
}
