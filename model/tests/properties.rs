//! Property tests (native only: proptest does not run on wasm32; the browser runs the seeded
//! sweeps in `tests/model/` instead, over the same domains).
#![cfg(not(target_arch = "wasm32"))]

use fluxgate_model::{
    Angle, Field, Layout, Method, Orientation, PartialAngles, Readings, Recovery, forward, survey,
};
use proptest::prelude::*;

fn degrees(lo: f64, hi: f64) -> impl Strategy<Value = Angle> {
    (lo..=hi).prop_map(Angle::from_degrees)
}

fn orientation() -> impl Strategy<Value = Orientation> {
    (
        degrees(0.0, 360.0),
        degrees(1.0, 179.0),
        degrees(0.0, 360.0),
    )
        .prop_map(|(azimuth, zenith, visir)| Orientation {
            azimuth,
            zenith,
            visir,
        })
}

fn field() -> impl Strategy<Value = Field> {
    degrees(-85.0, 85.0).prop_map(|dip| Field { dip })
}

fn tilted() -> impl Strategy<Value = Layout> {
    (degrees(-60.0, 60.0), degrees(-60.0, 60.0)).prop_map(|(b1, b2)| Layout::tilted(b1, b2))
}

fn layout() -> impl Strategy<Value = Layout> {
    let small = || degrees(-5.0, 5.0);
    (
        tilted(),
        small(),
        small(),
        small(),
        small(),
        small(),
        small(),
    )
        .prop_map(
            |(t, dbeta1, dbeta2, delta_x, delta_y, lambda, epsilon)| Layout {
                dbeta1,
                dbeta2,
                delta_x,
                delta_y,
                lambda,
                epsilon,
                ..t
            },
        )
}

fn err(a: Angle, b: Angle) -> f64 {
    a.difference(b).radians().abs()
}

const TOL: f64 = 1e-9;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    /// forward → exact recovers every angle to 1e-9 rad.
    #[test]
    fn exact_round_trip(o in orientation(), f in field(), layout in layout()) {
        let readings = forward::simulate(&o, &f, &layout);
        let angles = survey(&readings, &Recovery::new(Method::Exact, &layout).unwrap()).unwrap();
        prop_assert!(err(angles.azimuth, o.azimuth) < TOL, "α {:?}", angles);
        prop_assert!(err(angles.zenith, o.zenith) < TOL, "θ {:?}", angles);
        prop_assert!(err(angles.visir, o.visir) < TOL, "φ {:?}", angles);
        prop_assert!(err(angles.dip, f.dip) < TOL, "ν {:?}", angles);
        prop_assert!(err(angles.toolface_mag, o.azimuth + o.visir) < TOL);
    }

    /// Without deviations, paper = nominal = exact, in m and in the angles.
    #[test]
    fn paper_equals_nominal_equals_exact_without_deviations(
        o in orientation(), f in field(), layout in tilted()
    ) {
        let readings = forward::simulate(&o, &f, &layout);
        let solve = |method| survey(&readings, &Recovery::new(method, &layout).unwrap()).unwrap();
        let (paper, nominal, exact) = (solve(Method::Paper), solve(Method::Nominal), solve(Method::Exact));
        for (a, b) in [(paper, nominal), (nominal, exact)] {
            prop_assert!(err(a.azimuth, b.azimuth) < TOL);
            prop_assert!(err(a.zenith, b.zenith) < TOL);
            prop_assert!(err(a.visir, b.visir) < TOL);
            prop_assert!(err(a.dip, b.dip) < TOL);
        }
        prop_assert!(err(exact.azimuth, o.azimuth) < TOL);
    }

    /// The corrected closed forms equal the matrix products.
    #[test]
    fn closed_forms_equal_matrices(o in orientation(), f in field()) {
        let g = forward::gravity_in_body(&o).components();
        let m = forward::field_in_body(&o, &f).components();
        prop_assert!(g.abs_diff_eq(forward::closed_form::gravity_in_body(&o).components(), 1e-15));
        prop_assert!(m.abs_diff_eq(forward::closed_form::field_in_body(&o, &f).components(), 1e-15));
    }

    /// Any finite readings through any method on any layout give no NaN and no panic.
    #[test]
    fn arbitrary_readings_never_nan(
        values in prop::array::uniform6(prop::num::f64::NORMAL | prop::num::f64::ZERO | prop::num::f64::SUBNORMAL),
        layout in layout(),
    ) {
        let readings = Readings::from_array(values);
        for method in Method::ALL {
            let result = survey(&readings, &Recovery::new(method, &layout).unwrap());
            let known = PartialAngles::of(&result);
            for a in [known.azimuth, known.zenith, known.visir, known.dip, known.toolface_mag].into_iter().flatten() {
                prop_assert!(a.is_finite());
            }
        }
    }
}
