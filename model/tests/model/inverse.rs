//! The inverse model: round trips, the methods against each other, and eq. (5)'s misprint.

use fluxgate_model::{
    Angle, Body, Field, Layout, Method, Orientation, Readings, Recovery, Vector, forward, printed,
    solve, survey,
};
use glam::DVec3;

use crate::support::{ANGLE_TOLERANCE_RAD, CASES, Sweep, angle_error};

fn assert_recovers(truth: &Orientation, field: &Field, recovered: &fluxgate_model::Angles) {
    let errors = [
        angle_error(recovered.azimuth, truth.azimuth),
        angle_error(recovered.zenith, truth.zenith),
        angle_error(recovered.visir, truth.visir),
        angle_error(recovered.dip, field.dip),
        angle_error(recovered.toolface_mag, truth.azimuth + truth.visir),
    ];
    assert!(
        errors.iter().all(|&e| e < ANGLE_TOLERANCE_RAD),
        "errors {errors:?} for {truth:?} {field:?} -> {recovered:?}"
    );
}

model_test! {
    /// forward → exact recovers α, θ, φ, ν (and α + φ) to 1e-9 rad over random
    /// orientations and layouts with deviations.
    fn exact_round_trip() {
        let mut sweep = Sweep::new(10);
        for _ in 0..CASES {
            let (o, f, layout) = (sweep.orientation(), sweep.field(), sweep.layout());
            let readings = forward::simulate(&o, &f, &layout);
            let exact = Recovery::new(Method::Exact, &layout).expect("well-conditioned layout");
            let angles = survey(&readings, &exact).expect("solvable");
            assert_recovers(&o, &f, &angles);
        }
    }
}

model_test! {
    /// Recovered angles lie in their documented ranges.
    fn recovered_angles_are_in_range() {
        use core::f64::consts::{FRAC_PI_2, PI, TAU};
        let mut sweep = Sweep::new(11);
        for _ in 0..CASES {
            let (o, f, layout) = (sweep.orientation(), sweep.field(), sweep.layout());
            let exact = Recovery::new(Method::Exact, &layout).unwrap();
            let a = survey(&forward::simulate(&o, &f, &layout), &exact).unwrap();
            for full in [a.azimuth, a.visir, a.toolface_mag] {
                assert!((0.0..TAU).contains(&full.radians()));
            }
            assert!((0.0..=PI).contains(&a.zenith.radians()));
            assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&a.dip.radians()));
        }
    }
}

model_test! {
    /// With no deviations, the paper's eq. (10) reduces to eq. (7): `paper` = `nominal`,
    /// and both equal `exact` (eq. 7 is the exact inverse of eq. 6).
    fn paper_nominal_exact_agree_without_deviations() {
        let mut sweep = Sweep::new(12);
        for _ in 0..CASES {
            let (o, f, layout) = (sweep.orientation(), sweep.field(), sweep.tilted_layout());
            let readings = forward::simulate(&o, &f, &layout);
            let m = |method| {
                Recovery::new(method, &layout).unwrap().field_in_body(readings.fluxgates).components()
            };
            let (paper, nominal, exact) = (m(Method::Paper), m(Method::Nominal), m(Method::Exact));
            assert!(paper.abs_diff_eq(nominal, 1e-14), "{paper} vs {nominal}");
            assert!(nominal.abs_diff_eq(exact, 1e-14), "{nominal} vs {exact}");
            for method in [Method::Paper, Method::Nominal] {
                let angles = survey(&readings, &Recovery::new(method, &layout).unwrap()).unwrap();
                assert_recovers(&o, &f, &angles);
            }
        }
    }
}

model_test! {
    /// On the orthogonal layout every method is the identity.
    fn all_methods_agree_on_orthogonal_layout() {
        let mut sweep = Sweep::new(13);
        for _ in 0..CASES {
            let (o, f) = (sweep.orientation(), sweep.field());
            let readings = forward::simulate(&o, &f, &Layout::ORTHOGONAL);
            for method in Method::ALL {
                let angles = survey(&readings, &Recovery::new(method, &Layout::ORTHOGONAL).unwrap());
                assert_recovers(&o, &f, &angles.unwrap());
            }
        }
    }
}

model_test! {
    /// Eq. (10) as printed, term by term, equals the `paper` recovery's matrix.
    fn paper_matrix_is_eq_10() {
        let mut sweep = Sweep::new(14);
        for _ in 0..CASES {
            let layout = sweep.layout();
            let c = layout.coefficients();
            let big_m = DVec3::new(sweep.uniform(-1.0, 1.0), sweep.uniform(-1.0, 1.0), sweep.uniform(-1.0, 1.0));
            let (mx_, my_, mz_) = (big_m.x, big_m.y, big_m.z);
            let eq10 = DVec3::new(
                (mx_ - c.l_x / c.l_y * my_ - c.n_x / c.n_z * mz_) / c.k_x,
                (my_ - c.k_y / c.k_x * mx_ - c.n_y / c.n_z * mz_) / c.l_y,
                (mz_ - c.l_z / c.l_y * my_ - c.k_z / c.k_x * mx_) / c.n_z,
            );
            let paper = Recovery::new(Method::Paper, &layout).unwrap();
            let by_matrix = paper.field_in_body(Vector::new(big_m)).components();
            assert!(by_matrix.abs_diff_eq(eq10, 1e-13), "{by_matrix} vs {eq10}");
        }
    }
}

model_test! {
    /// The paper's eq. (10) is one decoupling step, not K⁻¹: with deviations its error is
    /// second order in them for β = 0, and much larger for a tilted layout — the gap the
    /// app shows. The exact method has no such error.
    fn paper_error_grows_with_tilt() {
        let deviations = |beta: f64| Layout {
            dbeta1: Angle::from_degrees(1.0),
            dbeta2: Angle::from_degrees(-1.0),
            delta_x: Angle::from_degrees(1.0),
            delta_y: Angle::from_degrees(1.0),
            lambda: Angle::from_degrees(1.0),
            epsilon: Angle::from_degrees(1.0),
            ..Layout::tilted(Angle::from_degrees(beta), Angle::from_degrees(beta))
        };
        let o = Orientation::from_degrees(75.0, 60.0, 30.0);
        let f = Field::from_dip_degrees(65.0);
        let azimuth_error = |layout: Layout| {
            let readings = forward::simulate(&o, &f, &layout);
            let paper = survey(&readings, &Recovery::new(Method::Paper, &layout).unwrap()).unwrap();
            angle_error(paper.azimuth, o.azimuth).to_degrees()
        };
        let (flat, tilted) = (azimuth_error(deviations(0.0)), azimuth_error(deviations(45.0)));
        assert!(flat > 0.0 && flat < 0.05, "β = 0: {flat}°");
        assert!(tilted > 5.0 * flat, "β = 45°: {tilted}° vs {flat}°");
    }
}

model_test! {
    /// The inverse is scale-free: readings in any consistent units give the same angles.
    fn solve_is_scale_free() {
        let mut sweep = Sweep::new(15);
        for _ in 0..CASES {
            let (o, f, layout) = (sweep.orientation(), sweep.field(), sweep.layout());
            let readings = forward::simulate(&o, &f, &layout);
            let exact = Recovery::new(Method::Exact, &layout).unwrap();
            let reference = survey(&readings, &exact).unwrap();
            for (g_scale, m_scale) in [(9.81, 5.0e4), (1e-300, 1e300), (1e300, 1e-300)] {
                let [gx, gy, gz, fx, fy, fz] = readings.to_array();
                let scaled = Readings::from_array([
                    gx * g_scale, gy * g_scale, gz * g_scale, fx * m_scale, fy * m_scale, fz * m_scale,
                ]);
                let angles = survey(&scaled, &exact).unwrap();
                assert!(angle_error(angles.azimuth, reference.azimuth) < 1e-12);
                assert!(angle_error(angles.dip, reference.dip) < 1e-12);
                assert!(angle_error(angles.zenith, reference.zenith) < 1e-12);
            }
        }
    }
}

model_test! {
    /// ν does not depend on the orientation, and α does not depend on ν (eq. 5's remark).
    /// The azimuth as printed (east over *down*) does depend on ν: the misprint, pinned.
    fn dip_and_azimuth_invariances_and_printed_azimuth() {
        let mut sweep = Sweep::new(16);
        let mut printed_depends_on_dip = false;
        for _ in 0..CASES {
            let o = sweep.orientation();
            let (f1, f2) = (sweep.field(), sweep.field());
            let a1 = solve(forward::gravity_in_body(&o), forward::field_in_body(&o, &f1)).unwrap();
            let a2 = solve(forward::gravity_in_body(&o), forward::field_in_body(&o, &f2)).unwrap();
            assert!(angle_error(a1.azimuth, a2.azimuth) < ANGLE_TOLERANCE_RAD);
            assert!(angle_error(a1.dip, f1.dip) < ANGLE_TOLERANCE_RAD);
            let p1 = printed::azimuth_as_printed(forward::field_in_body(&o, &f1), o.zenith, o.visir);
            let p2 = printed::azimuth_as_printed(forward::field_in_body(&o, &f2), o.zenith, o.visir);
            if angle_error(p1, p2) > 1e-3 {
                printed_depends_on_dip = true;
            }
        }
        assert!(printed_depends_on_dip);
        // And at a generic point the printed azimuth is simply wrong.
        let o = Orientation::from_degrees(40.0, 30.0, 10.0);
        let f = Field::from_dip_degrees(60.0);
        let printed = printed::azimuth_as_printed(forward::field_in_body(&o, &f), o.zenith, o.visir);
        assert!(angle_error(printed, o.azimuth).to_degrees() > 1.0);
    }
}

model_test! {
    /// The magnetic toolface by the rotation-matrix route used at the vertical equals α + φ
    /// computed separately, wherever both are defined (θ up to 90° here).
    fn toolface_by_two_routes() {
        let mut sweep = Sweep::new(17);
        for _ in 0..CASES {
            let mut o = sweep.orientation();
            o.zenith = Angle::from_degrees(sweep.uniform(1e-4, 90.0));
            let f = sweep.field();
            let g = forward::gravity_in_body(&o);
            let m = forward::field_in_body(&o, &f);
            let angles = solve(g, m).unwrap();
            // The same α, φ with the tool within the vertical threshold (θ < 1e-6 rad, down
            // to exactly 0): the toolface comes from the rotation-matrix route there.
            let vertical = Orientation { zenith: Angle::from_radians(sweep.uniform(0.0, 0.9e-6)), ..o };
            let err = solve(forward::gravity_in_body(&vertical), forward::field_in_body(&vertical, &f))
                .unwrap_err();
            let known = err.known_angles();
            assert!(angle_error(known.toolface_mag.unwrap(), o.azimuth + o.visir) < ANGLE_TOLERANCE_RAD);
            assert!(angle_error(angles.toolface_mag, o.azimuth + o.visir) < ANGLE_TOLERANCE_RAD);
        }
    }
}

model_test! {
    /// `Vector<Body>` inputs built from plain components give the same answer as the
    /// forward model's (guards the typed-frame plumbing).
    fn solve_from_plain_components() {
        let o = Orientation::from_degrees(200.0, 100.0, 300.0);
        let f = Field::from_dip_degrees(-40.0);
        let g = forward::gravity_in_body(&o).components();
        let m = forward::field_in_body(&o, &f).components();
        let a = solve(Vector::<Body>::new(g), Vector::<Body>::new(m)).unwrap();
        assert!(angle_error(a.azimuth, o.azimuth) < ANGLE_TOLERANCE_RAD);
        assert!(angle_error(a.zenith, o.zenith) < ANGLE_TOLERANCE_RAD);
        assert!(angle_error(a.visir, o.visir) < ANGLE_TOLERANCE_RAD);
    }
}
