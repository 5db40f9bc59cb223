//! Where the model breaks down: each case at and around its threshold, each with its own
//! error and the angles that are still defined. Never NaN, never a panic.

use core::f64::consts::PI;

use fluxgate_model::{
    Angle, Field, Fluxgate, Layout, LayoutError, MAX_CONDITION, MIN_HORIZONTAL_FIELD, Method,
    Orientation, PartialAngles, Reading, Readings, Recovery, SolveError, VERTICAL_SIN_ZENITH,
    forward, solve, survey,
};

use crate::support::{ANGLE_TOLERANCE_RAD, CASES, Sweep, angle_error};

fn solve_orientation(o: &Orientation, f: &Field) -> Result<fluxgate_model::Angles, SolveError> {
    solve(forward::gravity_in_body(o), forward::field_in_body(o, f))
}

model_test! {
    /// Vertical (θ = 0 and just inside the threshold): θ, ν and α + φ still come back.
    /// Just outside, everything is defined and accurate.
    fn vertical_at_and_around_threshold() {
        let f = Field::from_dip_degrees(55.0);
        for sin_theta in [0.0, 0.5 * VERTICAL_SIN_ZENITH, 0.99 * VERTICAL_SIN_ZENITH] {
            let o = Orientation {
                zenith: Angle::from_radians(sin_theta.asin()),
                ..Orientation::from_degrees(100.0, 0.0, 40.0)
            };
            match solve_orientation(&o, &f) {
                Err(SolveError::Vertical { zenith, dip, toolface_mag }) => {
                    assert!(angle_error(zenith, o.zenith) < 1e-12);
                    assert!(angle_error(dip, f.dip) < ANGLE_TOLERANCE_RAD);
                    assert!(angle_error(toolface_mag, Angle::from_degrees(140.0)) < ANGLE_TOLERANCE_RAD);
                }
                other => panic!("sin θ = {sin_theta}: expected Vertical, got {other:?}"),
            }
        }
        let o = Orientation {
            zenith: Angle::from_radians((1.01 * VERTICAL_SIN_ZENITH).asin()),
            ..Orientation::from_degrees(100.0, 0.0, 40.0)
        };
        let a = solve_orientation(&o, &f).expect("just outside the threshold");
        assert!(angle_error(a.azimuth, o.azimuth) < ANGLE_TOLERANCE_RAD, "{a:?}");
        assert!(angle_error(a.visir, o.visir) < ANGLE_TOLERANCE_RAD, "{a:?}");
        let message = SolveError::Vertical { zenith: Angle::ZERO, dip: f.dip, toolface_mag: Angle::ZERO }.to_string();
        assert!(message.contains("vertical") && message.contains("α + φ"), "{message}");
    }
}

model_test! {
    /// Pointing straight up (θ = 180°): only φ − α is defined.
    fn vertical_up() {
        let f = Field::from_dip_degrees(-30.0);
        for zenith in [PI, PI - 0.5 * VERTICAL_SIN_ZENITH] {
            let o = Orientation { zenith: Angle::from_radians(zenith), ..Orientation::from_degrees(20.0, 0.0, 70.0) };
            match solve_orientation(&o, &f) {
                Err(e @ SolveError::VerticalUp { zenith: z, dip, visir_minus_azimuth }) => {
                    assert!(angle_error(z, o.zenith) < 1e-12);
                    assert!(angle_error(dip, f.dip) < ANGLE_TOLERANCE_RAD);
                    assert!(angle_error(visir_minus_azimuth, Angle::from_degrees(50.0)) < ANGLE_TOLERANCE_RAD);
                    let known = e.known_angles();
                    assert!(known.toolface_mag.is_none() && known.azimuth.is_none() && known.visir.is_none());
                    assert!(e.to_string().contains("only φ − α is (50.000000°)"), "{e}");
                }
                other => panic!("θ = {zenith}: expected VerticalUp, got {other:?}"),
            }
        }
    }
}

model_test! {
    /// At a magnetic pole (|cos ν| below the threshold) α is undefined; θ, φ, ν are not.
    /// Just outside, α is accurate.
    fn magnetic_pole_at_and_around_threshold() {
        let o = Orientation::from_degrees(10.0, 45.0, 200.0);
        for cos_nu in [0.0, 0.5 * MIN_HORIZONTAL_FIELD, 0.99 * MIN_HORIZONTAL_FIELD] {
            for sign in [1.0, -1.0] {
                let f = Field { dip: Angle::from_radians(sign * cos_nu.acos()) };
                match solve_orientation(&o, &f) {
                    Err(e @ SolveError::NoHorizontalField { zenith, visir, dip }) => {
                        assert!(angle_error(zenith, o.zenith) < ANGLE_TOLERANCE_RAD);
                        assert!(angle_error(visir.unwrap(), o.visir) < ANGLE_TOLERANCE_RAD);
                        assert!(angle_error(dip, f.dip) < 1e-6);
                        assert!(e.known_angles().azimuth.is_none());
                        assert!(e.to_string().contains("magnetic pole"));
                    }
                    other => panic!("cos ν = {cos_nu}: expected NoHorizontalField, got {other:?}"),
                }
            }
        }
        let f = Field { dip: Angle::from_radians((1.01 * MIN_HORIZONTAL_FIELD).acos()) };
        let a = solve_orientation(&o, &f).expect("just outside the threshold");
        assert!(angle_error(a.azimuth, o.azimuth) < ANGLE_TOLERANCE_RAD, "{a:?}");
    }
}

model_test! {
    /// Vertical *and* at a pole: only θ and ν.
    fn vertical_at_pole() {
        let o = Orientation::from_degrees(10.0, 0.0, 20.0);
        let f = Field::from_dip_degrees(90.0);
        let e = solve_orientation(&o, &f).unwrap_err();
        assert!(matches!(e, SolveError::NoHorizontalField { visir: None, .. }), "{e:?}");
        let known = e.known_angles();
        assert!(known.zenith.is_some() && known.dip.is_some());
        assert!(known.azimuth.is_none() && known.visir.is_none() && known.toolface_mag.is_none());
    }
}

model_test! {
    /// Zero and non-finite readings: each named, nothing returned.
    fn zero_and_non_finite_readings() {
        let exact = Recovery::new(Method::Exact, &Layout::ORTHOGONAL).unwrap();
        let good = [0.1, 0.2, 0.9, 0.3, 0.1, 0.5];
        assert_eq!(survey(&Readings::from_array([0.0, 0.0, 0.0, 0.3, 0.1, 0.5]), &exact), Err(SolveError::ZeroGravity));
        assert_eq!(survey(&Readings::from_array([0.1, 0.2, 0.9, 0.0, 0.0, -0.0]), &exact), Err(SolveError::ZeroField));
        for (i, reading) in Reading::ALL.into_iter().enumerate() {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut values = good;
                values[i] = bad;
                let e = survey(&Readings::from_array(values), &exact).unwrap_err();
                assert_eq!(e, SolveError::NonFiniteReading { reading });
                assert!(e.to_string().contains(reading.name()));
                assert_eq!(e.known_angles(), PartialAngles::default());
            }
        }
        // Finite readings that overflow through a recovery matrix.
        let steep = Layout::tilted(Angle::from_degrees(89.99), Angle::ZERO);
        let nominal = Recovery::new(Method::Nominal, &steep).unwrap();
        let huge = Readings::from_array([0.1, 0.2, 0.9, f64::MAX, 0.0, f64::MAX]);
        assert_eq!(survey(&huge, &nominal), Err(SolveError::NonFiniteField));
    }
}

model_test! {
    /// β1 = 90° puts F_x along −z_b, opposite F_z: degenerate, and the message names both.
    /// The limit is the condition number of K, tested on both sides.
    fn parallel_axes_at_and_around_threshold() {
        let beta1_90 = Layout::tilted(Angle::from_degrees(90.0), Angle::ZERO);
        match beta1_90.check() {
            Err(e @ LayoutError::ParallelAxes { first: Fluxgate::X, second: Fluxgate::Z, opposite: true, .. }) => {
                let text = e.to_string();
                assert!(text.contains("F_x") && text.contains("F_z") && text.contains("parallel"), "{text}");
            }
            other => panic!("expected F_x ∥ F_z, got {other:?}"),
        }
        assert!(Recovery::new(Method::Exact, &beta1_90).is_err());
        // K = [[c,0,−s],[0,1,0],[0,0,1]] has condition √(3(2 + 1/c² + s²/c²)) ≈ √6 / c:
        // the limit 1e6 falls at c ≈ 2.449e-6.
        let with_cos = |c: f64| Layout::tilted(Angle::from_radians(c.acos()), Angle::ZERO);
        let c_limit = 6f64.sqrt() / MAX_CONDITION;
        assert!(with_cos(c_limit * 0.98).check().is_err());
        assert!(with_cos(c_limit * 1.02).check().is_ok());
        let condition = with_cos(1e-3).condition_number();
        let expected = (3.0_f64 * (2.0 + 1e6 + (1.0 - 1e-6) * 1e6)).sqrt();
        assert!((condition / expected - 1.0).abs() < 1e-9, "{condition} vs {expected}");
        // F_y parallel to F_z, pointing the same way.
        let beta2_90 = Layout::tilted(Angle::ZERO, Angle::from_degrees(90.0));
        assert!(matches!(beta2_90.check(), Err(LayoutError::ParallelAxes { first: Fluxgate::Y, second: Fluxgate::Z, opposite: false, .. })));
        // F_x parallel to F_y: δx = 90° turns F_x onto y_b.
        let x_on_y = Layout { delta_x: Angle::from_degrees(90.0), ..Layout::ORTHOGONAL };
        assert!(matches!(x_on_y.check(), Err(LayoutError::ParallelAxes { first: Fluxgate::X, second: Fluxgate::Y, .. })));
    }
}

model_test! {
    /// Three axes in one plane, no two of them close: blamed on all three.
    fn coplanar_axes() {
        // F_x = (1, 0, 1)/√2, F_y = (0, 1, 1)/√2; F_z = (cλ sε, −sλ, cλ cε) lies in their
        // plane when tan λ = sin ε − cos ε.
        let epsilon = Angle::from_degrees(30.0);
        let lambda = Angle::from_radians((epsilon.sin() - epsilon.cos()).atan());
        let layout = Layout {
            lambda,
            epsilon,
            ..Layout::tilted(Angle::from_degrees(-45.0), Angle::from_degrees(45.0))
        };
        let e = layout.check().unwrap_err();
        assert!(matches!(e, LayoutError::CoplanarAxes { .. }), "{e:?}");
        assert!(e.to_string().contains("one plane"), "{e}");
        // A little off the plane it is fine.
        let off = Layout { lambda: lambda + Angle::from_degrees(1.0), ..layout };
        assert!(off.check().is_ok());
    }
}

model_test! {
    /// Methods that divide by a coefficient refuse when it is (nearly) zero, naming it;
    /// the exact method is fine when K itself is well conditioned.
    fn method_pivots() {
        // β1 = 90° but Δβ1 = −30°: as built F_x is at 60°, fine for `exact`; eq. 7 divides
        // by cos β1 = 0.
        let layout = Layout {
            dbeta1: Angle::from_degrees(-30.0),
            ..Layout::tilted(Angle::from_degrees(90.0), Angle::ZERO)
        };
        assert!(Recovery::new(Method::Exact, &layout).is_ok());
        assert!(Recovery::new(Method::Paper, &layout).is_ok());
        assert!(Recovery::new(Method::Orthogonal, &layout).is_ok());
        let e = Recovery::new(Method::Nominal, &layout).unwrap_err();
        assert!(matches!(e, LayoutError::DivisionByZero { method: Method::Nominal, divisor: "cos β1", .. }));
        assert!(e.to_string().contains("nominal") && e.to_string().contains("cos β1"), "{e}");
        // Eq. 10 divides by k_x = cos(β1+Δβ1)·cos δx.
        let layout = Layout { delta_x: Angle::from_degrees(90.0), ..Layout::ORTHOGONAL };
        let e = Recovery::new(Method::Paper, &layout).unwrap_err();
        assert!(e.to_string().contains("k_x"), "{e}");
        // Non-finite layout angles are refused by every method, naming the key.
        let bad = Layout { lambda: Angle::from_radians(f64::NAN), ..Layout::ORTHOGONAL };
        for method in Method::ALL {
            let e = Recovery::new(method, &bad).unwrap_err();
            assert!(e.to_string().contains("lambda"), "{e}");
        }
    }
}

model_test! {
    /// No output angle is ever NaN: random readings, including zeros, tiny and huge values
    /// and exact verticals, through every method on random layouts.
    fn never_nan() {
        let mut sweep = Sweep::new(20);
        let specials = [0.0, -0.0, 1e-310, -1e-310, 1e300, -1e300, 1.0, -1.0];
        for case in 0..CASES {
            let layout = sweep.layout();
            let mut values = [0.0; 6];
            for v in &mut values {
                *v = if case % 3 == 0 {
                    sweep.pick(&specials)
                } else {
                    sweep.uniform(-2.0, 2.0)
                };
            }
            let readings = Readings::from_array(values);
            for method in Method::ALL {
                let recovery = Recovery::new(method, &layout).unwrap();
                let result = survey(&readings, &recovery);
                let known = PartialAngles::of(&result);
                for angle in [known.azimuth, known.zenith, known.visir, known.dip, known.toolface_mag].into_iter().flatten() {
                    assert!(angle.is_finite(), "{values:?} {method}: {result:?}");
                }
                if let Err(e) = result {
                    assert!(!e.to_string().is_empty());
                }
            }
        }
    }
}
