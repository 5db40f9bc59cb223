//! The housing formula against a brute-force search over the core's surface, and the noise
//! gain against the model's own eq. (7) matrix.

use fluxgate_model::{Angle, Layout, Method, Recovery};
use fluxgate_review::{Core, HousingError};

use crate::support::Cases;

/// The largest distance from the housing axis (z) over the surface of a cylinder of length
/// `l` and diameter `d`, centred at the origin with its axis at β to the xy plane, by a
/// direct search: both end caps (rings at several radii) and the side (rings along the axis).
fn brute_force_bore(l: f64, d: f64, beta_deg: f64) -> f64 {
    let beta = beta_deg.to_radians();
    let u = [beta.cos(), 0.0, beta.sin()];
    let v = [-beta.sin(), 0.0, beta.cos()];
    let w = [0.0, 1.0, 0.0];
    let mut widest: f64 = 0.0;
    let (rings, turns) = (24, 3600);
    for ring in 0..=rings {
        let fraction = f64::from(ring) / f64::from(rings);
        // Side: rings along the axis at full radius; caps: rings at both ends, every radius.
        for (t, r) in [
            (l * (fraction - 0.5), d / 2.0),
            (l / 2.0, d / 2.0 * fraction),
            (-l / 2.0, d / 2.0 * fraction),
        ] {
            for k in 0..turns {
                let psi = std::f64::consts::TAU * f64::from(k) / f64::from(turns);
                let p: Vec<f64> = (0..3)
                    .map(|i| t * u[i] + r * (psi.cos() * v[i] + psi.sin() * w[i]))
                    .collect();
                widest = widest.max(p[0].hypot(p[1]));
            }
        }
    }
    2.0 * widest
}

review_test! {
    fn the_bore_formula_matches_brute_force() {
        let mut cases = Cases::new(21);
        let mut both_branches = [false; 2];
        for _ in 0..20 {
            let l = cases.uniform(5.0, 60.0);
            let d = cases.uniform(0.5, l.min(12.0));
            let beta = cases.uniform(-85.0, 85.0);
            let fit = Core::new(l, d).unwrap().fit(beta).unwrap();
            let brute = brute_force_bore(l, d, beta);
            both_branches[usize::from(l * beta.to_radians().tan().abs() > d)] = true;
            // The search steps ψ by 0.1°: it can fall short by at most r(1 − cos 0.05°).
            assert!(
                fit.inner_diameter >= brute - 1e-9 && fit.inner_diameter - brute < 1e-6 * l,
                "L={l} d={d} β={beta}: {} vs {brute}",
                fit.inner_diameter
            );
            let axial = l * beta.to_radians().sin().abs() + d * beta.to_radians().cos();
            assert!((fit.axial_extent - axial).abs() < 1e-12 * l);
        }
        assert_eq!(both_branches, [true, true], "both branches of the formula exercised");
        // Small tilts: the diagonal; at the switch both branches agree.
        let core = Core::new(30.0, 3.0).unwrap();
        let switch = (3.0_f64 / 30.0).atan().to_degrees();
        let at_switch = core.fit(switch).unwrap().inner_diameter;
        assert!((at_switch - 909.0_f64.sqrt()).abs() < 1e-9);
        assert!((brute_force_bore(30.0, 3.0, 0.0) - 909.0_f64.sqrt()).abs() < 1e-6);
        // Just past the switch (tan β = d/L, not sin β = d/L): the rim's end decides.
        let past = 5.739_f64;
        assert!(past.to_radians().tan() * 30.0 > 3.0 && past.to_radians().sin() * 30.0 < 3.0);
        let b = past.to_radians();
        let bore = core.fit(past).unwrap().inner_diameter;
        assert!((bore - (30.0 * b.cos() + 3.0 * b.sin())).abs() < 1e-12, "{bore}");
        assert!(bore < 909.0_f64.sqrt());
    }
}

review_test! {
    fn the_noise_gain_is_the_norm_of_eq_7s_first_row() {
        for beta in [-80.0, -45.0, -10.0, 0.0, 15.0, 30.0, 60.0, 89.0] {
            let layout = Layout::tilted(Angle::from_degrees(beta), Angle::ZERO);
            let p = Recovery::new(Method::Nominal, &layout).unwrap().body_from_fluxgates().matrix();
            // m_x = row · (F_x, F_y, F_z): with independent unit noise, its σ is the row's norm.
            let expected = p.row(0).length();
            let gain = Core::new(30.0, 3.0).unwrap().fit(beta).unwrap().noise_gain;
            assert!((gain - expected).abs() < 1e-12 * expected, "β={beta}: {gain} vs {expected}");
        }
    }
}

review_test! {
    fn bad_cores_and_tilts_are_refused_by_name() {
        assert_eq!(Core::new(0.0, 1.0), Err(HousingError::Length(0.0)));
        assert_eq!(Core::new(-3.0, 1.0), Err(HousingError::Length(-3.0)));
        assert_eq!(Core::new(10.0, 0.0), Err(HousingError::Diameter(0.0)));
        assert!(matches!(Core::new(f64::NAN, 1.0), Err(HousingError::Length(_))));
        assert_eq!(
            Core::new(2.0, 3.0),
            Err(HousingError::Squat { length: 2.0, diameter: 3.0 })
        );
        assert!(Core::new(3.0, 3.0).is_ok());
        let core = Core::new(30.0, 3.0).unwrap();
        for beta in [90.0, -90.0, 120.0, f64::INFINITY] {
            assert!(matches!(core.fit(beta), Err(HousingError::Tilt(_))), "{beta}");
        }
        assert!(core.fit(89.999).is_ok());
        assert!(HousingError::Squat { length: 2.0, diameter: 3.0 }.to_string().contains("d ≤ L"));
    }
}
