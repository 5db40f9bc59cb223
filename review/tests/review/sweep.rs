//! Sweeps against the model called directly: simulate with the built layout, solve with the
//! believed one, and take the error with the model's own `Angle::difference`.

use fluxgate_model::{Angle, Field, Method, PartialAngles, Recovery, forward, survey};
use fluxgate_review::{Grid, Instrument, Span, SpanError, sweep, wrap_half_turn_degrees};

use crate::support::{Cases, drawing};

fn span(text: &str) -> Span {
    text.parse().unwrap()
}

review_test! {
    fn sweep_rows_equal_simulate_with_built_then_solve_with_believed() {
        let mut cases = Cases::new(6);
        let grid = Grid::new(span("0:350:50"), span("0.5:179.5:30"), span("10:350:85"), span("-60:80:70"))
            .unwrap();
        for _ in 0..12 {
            let built = cases.layout();
            let believed = cases.layout();
            for method in Method::ALL {
                let Ok(instrument) = Instrument::new(method, &built, &believed) else { continue };
                let recovery = Recovery::new(method, &believed).unwrap();
                let mut rows = 0;
                for (point, outcome) in sweep(&instrument, &grid) {
                    rows += 1;
                    let orientation = point.orientation();
                    let field = Field::from_dip_degrees(point.dip);
                    let readings = forward::simulate(&orientation, &field, &built);
                    let result = survey(&readings, &recovery);
                    let got = PartialAngles::of(&result);
                    let expect = |recovered: Option<Angle>, truth: Angle| {
                        recovered.map(|r| r.difference(truth).degrees())
                    };
                    let truths = [
                        (got.azimuth, orientation.azimuth, outcome.errors.azimuth),
                        (got.zenith, orientation.zenith, outcome.errors.zenith),
                        (got.visir, orientation.visir, outcome.errors.visir),
                        (got.dip, field.dip, outcome.errors.dip),
                        (
                            got.toolface_mag,
                            orientation.azimuth + orientation.visir,
                            outcome.errors.toolface_mag,
                        ),
                    ];
                    for (recovered, truth, ours) in truths {
                        match (expect(recovered, truth), ours) {
                            (Some(e), Some(o)) => {
                                // ±180 are the same direction; the convention picks +180.
                                let d = wrap_half_turn_degrees(e - o);
                                assert!(d.abs() < 1e-9, "{method} {point:?}: {e} vs {o}");
                                assert!(o > -180.0 && o <= 180.0, "{o}");
                            }
                            (None, None) => {}
                            other => panic!("{method} {point:?}: definedness differs {other:?}"),
                        }
                    }
                    assert_eq!(outcome.error, result.err());
                }
                assert_eq!(rows, grid.len());
            }
        }
    }
}

review_test! {
    fn the_exact_method_knowing_the_build_has_no_error() {
        let mut cases = Cases::new(7);
        let grid = Grid::new(span("0:355:5"), span("5:175:10"), span("33"), span("70")).unwrap();
        for _ in 0..5 {
            let built = cases.layout();
            let instrument = Instrument::new(Method::Exact, &built, &built).unwrap();
            for (point, outcome) in sweep(&instrument, &grid) {
                for e in outcome.errors.to_array() {
                    assert!(e.unwrap().abs() < 1e-9, "{point:?}: {e:?}");
                }
            }
        }
    }
}

review_test! {
    fn undefined_angles_are_none_with_the_reason() {
        let instrument = Instrument::new(Method::Exact, &drawing(), &drawing()).unwrap();
        let grid = Grid::new(span("30"), span("0"), span("10"), span("70")).unwrap();
        let (_, vertical) = sweep(&instrument, &grid).next().unwrap();
        assert!(vertical.errors.azimuth.is_none() && vertical.errors.visir.is_none());
        assert!(vertical.errors.toolface_mag.unwrap().abs() < 1e-9);
        assert!(vertical.error.unwrap().to_string().contains("vertical"));
        let grid = Grid::new(span("30"), span("45"), span("10"), span("90")).unwrap();
        let (_, pole) = sweep(&instrument, &grid).next().unwrap();
        assert!(pole.errors.azimuth.is_none() && pole.errors.visir.is_some());
        assert!(pole.error.unwrap().to_string().contains("no horizontal"));
    }
}

review_test! {
    fn the_grid_is_nested_alpha_outermost_dip_innermost() {
        let grid = Grid::new(span("0:10:10"), span("20:30:10"), span("40"), span("50:60:10"))
            .unwrap();
        let points: Vec<[f64; 4]> = grid.points().map(|p| [p.alpha, p.theta, p.phi, p.dip]).collect();
        assert_eq!(
            points,
            [
                [0.0, 20.0, 40.0, 50.0],
                [0.0, 20.0, 40.0, 60.0],
                [0.0, 30.0, 40.0, 50.0],
                [0.0, 30.0, 40.0, 60.0],
                [10.0, 20.0, 40.0, 50.0],
                [10.0, 20.0, 40.0, 60.0],
                [10.0, 30.0, 40.0, 50.0],
                [10.0, 30.0, 40.0, 60.0],
            ]
        );
        assert_eq!(grid.len(), 8);
    }
}

review_test! {
    fn spans_land_on_the_stop_and_refuse_bad_text() {
        assert_eq!(span("0:360:5").len(), 73);
        assert_eq!(span("0.5:359.5:1").len(), 360);
        assert_eq!(span("0.5:359.5:1").values().last(), Some(359.5));
        // 0.1 × 3 overshoots 0.3 by 4e-17: within 1e-9 of a step, so 0.3 is the last point.
        assert_eq!(span("0:0.3:0.1").values().collect::<Vec<_>>(), [0.0, 0.1, 0.2, 0.3]);
        // Short of the stop by more than 1e-9 step: not included.
        assert_eq!(span("0:0.99999:0.1").len(), 10);
        assert_eq!(span(" 7 ").values().collect::<Vec<_>>(), [7.0]);
        assert_eq!(span("-10:10:20").values().collect::<Vec<_>>(), [-10.0, 10.0]);
        let err = |text: &str| text.parse::<Span>().unwrap_err();
        assert!(matches!(err("0:360:0"), SpanError::Step { .. }));
        assert!(matches!(err("0:360:-5"), SpanError::Step { .. }));
        assert!(matches!(err("10:0:1"), SpanError::Backwards { .. }));
        assert!(matches!(err("0:360"), SpanError::Malformed { .. }));
        assert!(matches!(err(""), SpanError::Malformed { .. }));
        assert!(matches!(err("0:x:1"), SpanError::NotANumber { .. }));
        assert!(matches!(err("abc"), SpanError::NotANumber { .. }));
        assert!(matches!(err("nan"), SpanError::NonFinite { .. }));
        assert!(matches!(err("0:inf:1"), SpanError::NonFinite { .. }));
        assert!(matches!(err("0:1e12:1"), SpanError::TooMany { .. }));
        assert!(err("0:1e12:1").to_string().contains("10000000"));
        // A count past u64 is said as a number, not as u64::MAX.
        assert!(err("0:1e300:1e-1").to_string().contains("has 1e301 points"));
        assert_eq!(span("0:9999999:1").len(), 10_000_000);
        assert!(matches!(err("0:10000000:1"), SpanError::TooMany { .. }));
    }
}

review_test! {
    fn a_grid_past_ten_million_points_is_refused() {
        let too_many = Grid::new(span("0:359:1"), span("0:179:1"), span("0:359:1"), span("70"));
        let err = too_many.unwrap_err();
        assert!((err.points - f64::from(360 * 180 * 360)).abs() < 0.5, "{err}");
        assert!(err.to_string().contains("the grid has 23328000 points"), "{err}");
        assert!(err.to_string().contains("more than the limit"));
        assert!(Grid::new(span("0:99:1"), span("0:99:1"), span("0:999:1"), span("70")).is_ok());
    }
}
