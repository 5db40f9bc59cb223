//! The closed-form derivatives against central finite differences of the model itself.

use fluxgate_model::{Angle, Body, Layout, LayoutKey, PartialAngles, Vector, solve};
use fluxgate_review::linear::{AngleGradients, axes_derivative};
use glam::DVec3;

use crate::support::Cases;

/// The five angles as the model's `solve` gives them, in radians (unwrapped near `reference`).
fn angles(g: DVec3, m: DVec3, reference: &[f64; 5]) -> [f64; 5] {
    let got = PartialAngles::of(&solve(Vector::<Body>::new(g), Vector::<Body>::new(m)));
    let all = [
        got.azimuth,
        got.zenith,
        got.visir,
        got.dip,
        got.toolface_mag,
    ];
    core::array::from_fn(|i| {
        let a = all[i]
            .expect("defined away from the singular places")
            .radians();
        reference[i]
            + Angle::from_radians(a - reference[i])
                .wrapped_half_turn()
                .radians()
    })
}

review_test! {
    fn angle_gradients_match_finite_differences_of_solve() {
        let mut cases = Cases::new(11);
        let h = 1e-6;
        for _ in 0..400 {
            // Gravity and field of any scale, away from vertical and from the poles.
            let o = cases.orientation();
            let g = DVec3::new(-o.visir.cos() * o.zenith.sin(), o.visir.sin() * o.zenith.sin(), o.zenith.cos())
                * cases.uniform(0.5, 2.0);
            let m = DVec3::new(cases.uniform(-1.0, 1.0), cases.uniform(-1.0, 1.0), cases.uniform(-1.0, 1.0));
            let m = m * cases.uniform(0.5, 2.0);
            let cos_dip = g.normalize().cross(m.normalize()).length();
            if cos_dip < 0.05 {
                continue;
            }
            let at = angles(g, m, &[0.0; 5]);
            let gradients = AngleGradients::at(g, m);
            for axis in 0..6 {
                let mut dg = DVec3::ZERO;
                let mut dm = DVec3::ZERO;
                if axis < 3 { dg[axis] = 1.0 } else { dm[axis - 3] = 1.0 }
                let plus = angles(g + dg * h, m + dm * h, &at);
                let minus = angles(g - dg * h, m - dm * h, &at);
                let analytic = gradients.change(dg, dm);
                for q in 0..5 {
                    let numeric = (plus[q] - minus[q]) / (2.0 * h);
                    let scale = 1.0 + numeric.abs();
                    assert!(
                        (analytic[q] - numeric).abs() < 1e-7 * scale,
                        "quantity {q}, axis {axis}: {} vs {numeric} at g={g}, m={m}",
                        analytic[q]
                    );
                }
            }
        }
    }
}

review_test! {
    fn axes_derivatives_match_finite_differences_of_k() {
        let mut cases = Cases::new(12);
        let h = 1e-6;
        for _ in 0..200 {
            let layout: Layout = cases.layout();
            for key in LayoutKey::ALL {
                let shifted = |by: f64| {
                    let mut l = layout;
                    *l.get_mut(key) = l.get(key) + Angle::from_radians(by);
                    l.fluxgates_from_body().matrix()
                };
                let (plus, minus) = (shifted(h), shifted(-h));
                let analytic = axes_derivative(&layout, key);
                for (row, derivative) in analytic.iter().enumerate() {
                    let numeric = (plus.row(row) - minus.row(row)) / (2.0 * h);
                    assert!(
                        (*derivative - numeric).length() < 1e-9,
                        "{key}, row {row}: {derivative} vs {numeric}"
                    );
                }
            }
        }
    }
}
