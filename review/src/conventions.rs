//! The industry's toolface conventions beside the paper's angles, and how well the angles
//! are determined where the model has singular places.
//!
//! ## Toolfaces
//! In the paper's body frame (z_b along the tool, down-hole; x_b, y_b across it;
//! g = |G|·(−cos φ sin θ, sin φ sin θ, cos θ)):
//!
//! - **Gravity toolface, high-side reference** (the directional driller's GTF): the angle
//!   from the high side of the hole to the tool's reference axis x_b, clockwise looking
//!   down-hole. The high side is the part of −g across the tool, `(−g_x, −g_y)`; clockwise
//!   looking down +z_b is the turn from x_b towards y_b. So GTF = −atan2(−g_y, −g_x) =
//!   atan2(g_y, −g_x), which is eq. 4's **φ exactly** ([`Toolfaces::gravity_high_side`]).
//! - **welleng's `sensor_to_survey`** (jonnymaserati/welleng; the minimum-set MWD equations
//!   of Williamson, SPE-67616) returns `toolface = atan2(G_y, G_x)`. With G = g as the
//!   paper writes it (its inclination `atan2(√(G_x² + G_y²), G_z)` is 0 for a tool pointing
//!   down, so its G is gravity, not the accelerometers' specific force), that is the angle
//!   of the *low* side from x_b: **180° − φ** ([`Toolfaces::welleng`]). Its azimuth,
//!   `atan2(|G| (G_x B_y − G_y B_x), B_z (G_x² + G_y²) − G_z (G·B))`, is eq. 5's α (the
//!   same formula [`crate::linear`] differentiates).
//! - **Magnetic toolface, industry** (MTF): the angle from the field's part across the tool
//!   to x_b, clockwise looking down-hole: `atan2(−m_y, m_x)`. At θ = 0 it is the paper's
//!   α + φ exactly (there x_b is α + φ east of north); away from vertical they differ, which
//!   is why drillers switch from MTF to GTF once the hole is inclined a few degrees.
//!
//! ## Singular places
//! [`Conditioning`] measures how far the recovered α, φ, α + φ and ν move for a small error
//! in the readings at one orientation, from the closed-form gradients of [`crate::linear`]:
//! as θ → 0, α and φ blow up like 1/sin θ while α + φ stays finite; at a magnetic pole α
//! blows up like 1/cos ν.

use fluxgate_model::{Angle, Body, MIN_HORIZONTAL_FIELD, VERTICAL_SIN_ZENITH, Vector};
use glam::DVec3;

use crate::linear::AngleGradients;

/// The toolfaces of one set of readings, each in `[0, 2π)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Toolfaces {
    /// The driller's gravity toolface (high side to x_b, clockwise looking down-hole):
    /// equal to the paper's visir angle φ.
    pub gravity_high_side: Angle,
    /// welleng's `atan2(G_y, G_x)`: 180° − φ.
    pub welleng: Angle,
    /// The driller's magnetic toolface, `atan2(−m_y, m_x)`: the paper's α + φ at θ = 0.
    pub magnetic: Angle,
}

impl Toolfaces {
    /// The toolfaces from gravity `g` and the field `m`, both in Rb; `None` where they are
    /// undefined: the gravity toolfaces with no gravity across the tool (θ = 0 or 180°),
    /// the magnetic one with no field across it.
    #[must_use]
    pub fn of(g: Vector<Body>, m: Vector<Body>) -> Option<Self> {
        let (g, m) = (g.components(), m.components());
        let across = |v: DVec3| libm::hypot(v.x, v.y) > 1e-12 * v.length().max(f64::MIN_POSITIVE);
        if !(across(g) && across(m)) {
            return None;
        }
        let turn = |y: f64, x: f64| Angle::from_radians(libm::atan2(y, x)).wrapped_full_turn();
        Some(Self {
            gravity_high_side: turn(g.y, -g.x),
            welleng: turn(g.y, g.x),
            magnetic: turn(-m.y, m.x),
        })
    }
}

/// How much the recovered angles move per error in the readings, at one orientation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conditioning {
    /// Degrees of α per 1 % of |g| of error in the accelerometers (the worst direction).
    pub azimuth_per_gravity: f64,
    /// Degrees of α per 1 % of |m| of error in the recovered field (the worst direction).
    pub azimuth_per_field: f64,
    /// Degrees of φ per 1 % of |g| in the accelerometers.
    pub visir_per_gravity: f64,
    /// Degrees of α + φ per 1 % of |g| and of |m| together (the worst directions).
    pub toolface_per_error: f64,
}

impl Conditioning {
    /// The sensitivities at gravity `g` and field `m` in Rb; `None` where α is undefined
    /// (vertical, or no horizontal field, by the model's own thresholds
    /// [`VERTICAL_SIN_ZENITH`] and [`MIN_HORIZONTAL_FIELD`]) or a gradient is not finite.
    #[must_use]
    pub fn at(g: Vector<Body>, m: Vector<Body>) -> Option<Self> {
        let (g, m) = (g.components(), m.components());
        let (g_scale, m_scale) = (g.length(), m.length());
        let sin_zenith = libm::hypot(g.x, g.y) / g_scale;
        let cos_dip = g.cross(m).length() / (g_scale * m_scale);
        if !(sin_zenith >= VERTICAL_SIN_ZENITH && cos_dip >= MIN_HORIZONTAL_FIELD) {
            return None;
        }
        let gradients = AngleGradients::at(g, m);
        // Quantity::ALL order: α, θ, φ, ν, α + φ.
        let per_percent =
            |gradient: DVec3, scale: f64| (gradient.length() * scale * 0.01).to_degrees();
        let this = Self {
            azimuth_per_gravity: per_percent(gradients.by_gravity[0], g_scale),
            azimuth_per_field: per_percent(gradients.by_field[0], m_scale),
            visir_per_gravity: per_percent(gradients.by_gravity[2], g_scale),
            toolface_per_error: per_percent(gradients.by_gravity[4], g_scale)
                + per_percent(gradients.by_field[4], m_scale),
        };
        [
            this.azimuth_per_gravity,
            this.azimuth_per_field,
            this.visir_per_gravity,
            this.toolface_per_error,
        ]
        .iter()
        .all(|x| x.is_finite())
        .then_some(this)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fluxgate_model::{Field, Layout, Method, Orientation, Recovery, forward};

    fn readings(alpha: f64, theta: f64, phi: f64, dip: f64) -> (Vector<Body>, Vector<Body>) {
        let layout = Layout::tilted(Angle::from_degrees(0.0), Angle::from_degrees(0.0));
        let r = forward::simulate(
            &Orientation::from_degrees(alpha, theta, phi),
            &Field::from_dip_degrees(dip),
            &layout,
        );
        let recovery = Recovery::new(Method::Exact, &layout).expect("orthogonal inverts");
        (r.gravity, recovery.field_in_body(r.fluxgates))
    }

    #[test]
    fn alpha_blows_up_like_one_over_sin_theta_while_the_toolface_does_not() {
        let at = |theta: f64| {
            let (g, m) = readings(30.0, theta, 40.0, 60.0);
            Conditioning::at(g, m).expect("defined")
        };
        let (a, b) = (at(0.1), at(0.01));
        let ratio = b.azimuth_per_gravity / a.azimuth_per_gravity;
        let expected = 0.1_f64.to_radians().sin() / 0.01_f64.to_radians().sin();
        assert!(
            (ratio / expected - 1.0).abs() < 0.01,
            "{ratio} vs {expected}"
        );
        assert!(b.visir_per_gravity > 100.0 * at(60.0).visir_per_gravity);
        assert!(
            b.toolface_per_error < 2.0 * at(60.0).toolface_per_error,
            "{b:?}"
        );
        // At 1 % of |g| and 60° inclination α moves by about half a degree, not more.
        let mid = at(60.0);
        assert!((0.1..2.0).contains(&mid.azimuth_per_gravity), "{mid:?}");
    }

    #[test]
    fn near_a_pole_alpha_grows_like_one_over_cos_dip() {
        let at = |dip: f64| {
            let (g, m) = readings(30.0, 45.0, 40.0, dip);
            Conditioning::at(g, m).expect("defined")
        };
        let ratio = at(89.0).azimuth_per_field / at(80.0).azimuth_per_field;
        let expected = 80.0_f64.to_radians().cos() / 89.0_f64.to_radians().cos();
        assert!(
            (ratio / expected - 1.0).abs() < 0.05,
            "{ratio} vs {expected}"
        );
    }

    #[test]
    fn undefined_places_give_none_not_nan() {
        let (g, m) = readings(30.0, 0.0, 40.0, 60.0);
        assert!(Toolfaces::of(g, m).is_none());
        assert!(Conditioning::at(g, m).is_none());
        let (g, m) = readings(30.0, 45.0, 40.0, 90.0);
        assert!(Conditioning::at(g, m).is_none(), "no horizontal field");
    }

    /// The properties over random angles (proptest is a native dev-dependency).
    #[cfg(not(target_arch = "wasm32"))]
    mod properties {
        use super::*;
        use fluxgate_model::solve;
        use proptest::prelude::*;

        /// welleng's azimuth, written out from its published formula (not the model's eq. 5).
        fn welleng_azimuth(g: DVec3, b: DVec3) -> f64 {
            let num = (g.x * b.y - g.y * b.x) * g.length();
            let den = b.z * (g.x * g.x + g.y * g.y) - g.z * (g.x * b.x + g.y * b.y);
            libm::atan2(num, den)
        }

        fn close(a: Angle, b: Angle) -> f64 {
            a.difference(b).radians().abs()
        }

        proptest! {
            #[test]
            fn gravity_toolface_is_visir_and_welleng_is_its_supplement(
                alpha in 0.0..360.0_f64, theta in 1.0..179.0_f64, phi in 0.0..360.0_f64,
                dip in -80.0..80.0_f64,
            ) {
                let (g, m) = readings(alpha, theta, phi, dip);
                let t = Toolfaces::of(g, m).expect("inclined");
                let phi = Angle::from_degrees(phi);
                prop_assert!(close(t.gravity_high_side, phi) < 1e-9);
                prop_assert!(close(t.welleng, Angle::from_degrees(180.0) - phi) < 1e-9);
                // welleng's azimuth is the model's α.
                let angles = solve(g, m).expect("defined");
                let az = Angle::from_radians(welleng_azimuth(g.components(), m.components()));
                prop_assert!(close(az, angles.azimuth) < 1e-9);
                prop_assert!(close(az, Angle::from_degrees(alpha)) < 1e-9);
            }

            #[test]
            fn magnetic_toolface_tends_to_alpha_plus_phi_as_the_tool_stands_up(
                alpha in 0.0..360.0_f64, phi in 0.0..360.0_f64, dip in -70.0..70.0_f64,
            ) {
                let paper = Angle::from_degrees(alpha + phi);
                let mut last = f64::INFINITY;
                for theta in [8.0_f64, 4.0, 2.0, 1.0, 0.5, 0.0] {
                    let (g, m) = readings(alpha, theta, phi, dip);
                    let mtf = Toolfaces::of(g, m).map_or_else(
                        // At θ = 0 the gravity toolfaces are undefined; MTF is atan2(−m_y, m_x).
                        || Angle::from_radians(libm::atan2(-m.components().y, m.components().x)),
                        |t| t.magnetic,
                    );
                    // The gap is first order in θ, through the sin ν sin θ terms of eq. 3.
                    let gap = close(mtf, paper);
                    let t = theta.to_radians();
                    let bound = 2.0 * t * (dip.to_radians().tan().abs() + 1.0) + 1e-12;
                    prop_assert!(gap <= bound, "θ = {theta}: {gap} over {bound}");
                    last = gap;
                }
                let previous = last;
                prop_assert!(previous < 1e-9, "exact at θ = 0: {previous}");
            }
        }
    }
}
