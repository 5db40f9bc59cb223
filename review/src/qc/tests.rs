//! The QC deltas against an independent computation, the limits' edges, and what cannot be
//! checked.

use fluxgate_model::{Field, Method, Orientation, Readings, Recovery, forward};

use super::{Check, Limits, LimitsError, Status, check};
use crate::layout_file;
use crate::profile::{Reference, STANDARD_GRAVITY};

const EARTH: Reference = Reference {
    gravity: 9.806_2,
    field: 48_500.0,
    dip: 66.5,
};

/// Readings of a station at `dip`, with the field and gravity scaled.
fn station(
    layout: &fluxgate_model::Layout,
    o: &Orientation,
    dip: f64,
    field_scale: f64,
    gravity_scale: f64,
) -> Readings {
    let r = forward::simulate(o, &Field::from_dip_degrees(dip), layout);
    Readings {
        gravity: fluxgate_model::Vector::new(r.gravity.components() * gravity_scale),
        fluxgates: fluxgate_model::Vector::new(r.fluxgates.components() * field_scale),
    }
}

/// For the orthogonal sensor the readings are the vectors themselves: |g|, |F| and
/// ν = asin(ĝ·F̂) by glam, against the QC's deltas; a tilted sensor with deviations, recovered
/// exactly, gives the same deltas as the scale and dip it was read at.
#[test]
fn deltas_against_an_independent_computation() {
    let tilted = layout_file::parse(
        r#"{"beta1": 35, "beta2": 35, "dbeta1": 1, "dbeta2": -0.5, "delta_x": 0.5, "delta_y": -0.3, "lambda": 0.2, "epsilon": 0.4}"#,
    )
    .expect("a layout");
    let orthogonal = fluxgate_model::Layout::ORTHOGONAL;
    for (i, (a, t, p)) in [(30.0, 60.0, 45.0), (200.0, 5.0, 300.0), (95.0, 120.0, 10.0)]
        .into_iter()
        .enumerate()
    {
        let o = Orientation::from_degrees(a, t, p);
        #[allow(clippy::cast_precision_loss)]
        let (dip, fs, gs) = (
            66.5 + 0.1 * i as f64,
            1.0 + 0.004 * i as f64,
            0.9997 + 1e-4 * i as f64,
        );
        for layout in [orthogonal, tilted] {
            let r = station(&layout, &o, dip, fs, gs);
            let qc = check(
                &r,
                &Recovery::new(Method::Exact, &layout).unwrap(),
                &EARTH,
                &Limits::default(),
            );
            let (g, f) = if layout == orthogonal {
                let (g, f) = (r.gravity.components(), r.fluxgates.components());
                (g.length(), f.length())
            } else {
                (gs, fs)
            };
            let nu = if layout == orthogonal {
                let (g, f) = (r.gravity.components(), r.fluxgates.components());
                g.normalize().dot(f.normalize()).asin().to_degrees()
            } else {
                dip
            };
            let dg = (g * EARTH.gravity - EARTH.gravity) / STANDARD_GRAVITY * 1e3;
            let db = f * EARTH.field - EARTH.field;
            assert!((qc.d_gtotal_mg.unwrap() - dg).abs() < 1e-9, "{qc:?} {dg}");
            assert!((qc.d_btotal_nt.unwrap() - db).abs() < 1e-8, "{qc:?} {db}");
            assert!(
                (qc.d_dip_deg.unwrap() - (nu - EARTH.dip)).abs() < 1e-9,
                "{qc:?}"
            );
            assert!((qc.gtotal.unwrap() - g * EARTH.gravity).abs() < 1e-12);
        }
    }
}

#[test]
fn each_limit_is_held_at_its_edge_and_the_failing_checks_named_in_order() {
    let layout = fluxgate_model::Layout::ORTHOGONAL;
    let recovery = Recovery::new(Method::Exact, &layout).unwrap();
    let o = Orientation::from_degrees(30.0, 60.0, 45.0);
    let limits = Limits::default();
    // 299 nT and 301 nT; 2.4 and 2.6 mg; 0.44° and 0.46°.
    let fs = |nt: f64| 1.0 + nt / EARTH.field;
    let gs = |mg: f64| 1.0 + mg * 1e-3 * STANDARD_GRAVITY / EARTH.gravity;
    let cases = [
        ((0.0, 299.0, 2.4), Status::Pass),
        ((0.0, 301.0, 0.0), Status::Fail(vec![Check::Btotal])),
        (
            (0.0, -301.0, -2.6),
            Status::Fail(vec![Check::Gtotal, Check::Btotal]),
        ),
        ((0.44, 0.0, 0.0), Status::Pass),
        (
            (-0.46, 0.0, 2.6),
            Status::Fail(vec![Check::Gtotal, Check::Dip]),
        ),
    ];
    for ((dd, db, dg), expected) in cases {
        let r = station(&layout, &o, EARTH.dip + dd, fs(db), gs(dg));
        let qc = check(&r, &recovery, &EARTH, &limits);
        assert_eq!(qc.status, expected, "{qc:?}");
    }
    let failed = Status::Fail(vec![Check::Gtotal, Check::Btotal, Check::Dip]);
    assert_eq!(
        (failed.name(), failed.reason().as_str()),
        ("fail", "gtotal btotal dip")
    );
    assert_eq!(
        (Status::Pass.name(), Status::Pass.reason().as_str()),
        ("pass", "")
    );
}

#[test]
fn a_vertical_station_is_checked_and_unreadable_ones_are_undefined() {
    let layout = fluxgate_model::Layout::ORTHOGONAL;
    let recovery = Recovery::new(Method::Exact, &layout).unwrap();
    // Vertical: no azimuth, but the magnitudes and the dip are there to check.
    let r = station(
        &layout,
        &Orientation::from_degrees(0.0, 0.0, 0.0),
        EARTH.dip,
        1.0,
        1.0,
    );
    let qc = check(&r, &recovery, &EARTH, &Limits::default());
    assert_eq!(qc.status, Status::Pass);
    assert!(qc.angles.azimuth.is_none() && qc.angles.dip.is_some());
    for readings in [
        [0.0, 0.0, 0.0, 0.3, 0.1, 0.9],
        [0.1, 0.2, 0.9, 0.0, 0.0, 0.0],
        [f64::NAN, 0.2, 0.9, 0.3, 0.1, 0.9],
    ] {
        let qc = check(
            &Readings::from_array(readings),
            &recovery,
            &EARTH,
            &Limits::default(),
        );
        let Status::Undefined(why) = &qc.status else {
            panic!("{qc:?}")
        };
        assert!(
            !why.to_string().is_empty() && qc.d_dip_deg.is_none(),
            "{qc:?}"
        );
        assert!(!qc.status.reason().contains("NaN"));
    }
}

#[test]
fn limits_files_are_read_and_bad_ones_named() {
    assert_eq!(Limits::parse("{}"), Ok(Limits::default()));
    let l = Limits::parse(r#"{"gtotal_mg": 1, "btotal_nT": 150, "dip_deg": 0.2}"#).unwrap();
    assert_eq!(Limits::parse(&l.to_json()), Ok(l));
    for (text, expected) in [
        ("[]", "expected a JSON object"),
        (r#"{"btotal_nt": 1}"#, "unknown key `btotal_nt`"),
        (
            r#"{"dip_deg": 0}"#,
            "`dip_deg` must be a positive number, found a number, 0",
        ),
        (r#"{"dip_deg": -1}"#, "`dip_deg` must be a positive number"),
        (
            r#"{"dip_deg": "1"}"#,
            "`dip_deg` must be a positive number, found a string",
        ),
        (r#"{"dip_deg": 1, "dip_deg": 2}"#, "given twice"),
    ] {
        let e: LimitsError = Limits::parse(text).unwrap_err();
        assert!(e.to_string().contains(expected), "{text}: {e}");
    }
}

/// `--limits-from`: the linearised σ of |g|, |m| and the dip at a station against the spread
/// of Monte Carlo builds of the same tolerance (the MWD-grade preset with reading noise), read
/// at that station and checked by [`check`] itself.
#[test]
fn limits_from_a_tolerance_match_monte_carlo_per_station() {
    use crate::Draws;
    use crate::qc::{limits_from, sigmas};
    use crate::tolerance::{Term, Tolerance};
    use fluxgate_model::{Angle, ChannelKey, LayoutKey};

    let believed = layout_file::parse(r#"{"beta1": 35, "beta2": 35, "dbeta1": 0.4}"#).unwrap();
    let recovery = Recovery::new(Method::Exact, &believed).unwrap();
    let mut tolerance = Tolerance::mwd_grade();
    tolerance.set(Term::NoiseG, 2e-4).unwrap();
    tolerance.set(Term::NoiseM, 1e-3).unwrap();
    let unit = Reference {
        gravity: 1.0,
        field: 1.0,
        dip: EARTH.dip,
    };
    let field = Field::from_dip_degrees(EARTH.dip);
    let mut draws = Draws::new(7);
    for (a, t, p) in [
        (30.0, 60.0, 45.0),
        (200.0, 10.0, 300.0),
        (95.0, 120.0, 10.0),
    ] {
        let o = Orientation::from_degrees(a, t, p);
        let linear = sigmas(&tolerance, &believed, &recovery, &o, EARTH.dip).expect("σ");
        let n = 6000;
        let mut sums = [[0.0; 2]; 3];
        for _ in 0..n {
            let mut built = believed;
            for key in LayoutKey::ALL {
                let s = tolerance.sigma(Term::Layout(key));
                *built.get_mut(key) = built.get(key) + Angle::from_degrees(s * draws.normal());
            }
            let mut channels = believed.channels;
            for key in ChannelKey::ALL {
                *channels.get_mut(key) += tolerance.sigma(Term::Channel(key)) * draws.normal();
            }
            let exact = forward::simulate_with(&o, &field, built.fluxgates_from_body(), &channels);
            let noise =
                |d: &mut Draws, s: f64| glam::DVec3::new(d.normal(), d.normal(), d.normal()) * s;
            let readings = Readings {
                gravity: fluxgate_model::Vector::new(
                    exact.gravity.components() + noise(&mut draws, tolerance.sigma(Term::NoiseG)),
                ),
                fluxgates: fluxgate_model::Vector::new(
                    exact.fluxgates.components() + noise(&mut draws, tolerance.sigma(Term::NoiseM)),
                ),
            };
            let qc = check(&readings, &recovery, &unit, &Limits::default());
            let values = [
                qc.gtotal.unwrap(),
                qc.btotal.unwrap(),
                qc.d_dip_deg.unwrap().to_radians(),
            ];
            for (s, v) in sums.iter_mut().zip(values) {
                s[0] += v;
                s[1] += v * v;
            }
        }
        #[allow(clippy::cast_precision_loss)]
        let n = f64::from(n);
        for (k, ([sum, sum2], lin)) in sums.iter().zip(linear).enumerate() {
            let mean = sum / n;
            let sd = (sum2 / n - mean * mean).max(0.0).sqrt();
            // Sampling error of a σ from 6000 draws is about 1 %.
            assert!(
                (sd / lin - 1.0).abs() < 0.05,
                "check {k} at {o:?}: MC {sd}, linear {lin}"
            );
        }
        // In the QC's units: 3σ.
        let l = limits_from(&tolerance, &believed, &recovery, &o, &EARTH).unwrap();
        assert!((l.btotal_nt - 3.0 * linear[1] * EARTH.field).abs() < 1e-9);
        assert!((l.dip_deg - 3.0 * linear[2].to_degrees()).abs() < 1e-12);
        assert!(
            (l.gtotal_mg - 3.0 * linear[0] * EARTH.gravity / STANDARD_GRAVITY * 1e3).abs() < 1e-9
        );
    }
    // A tolerance that moves nothing gives no limits (a zero limit would fail every reading).
    let o = Orientation::from_degrees(30.0, 60.0, 45.0);
    assert!(limits_from(&Tolerance::ZERO, &believed, &recovery, &o, &EARTH).is_none());
}

/// `--limits-from` with a tolerance of fluxgate build terms only (`fluxgate qc`'s users' usual
/// file): they move the total field and the dip, not the total gravity. Those two are judged
/// against their 3σ; the gravity has no limit and is not judged, so a station is not made
/// undefined for it. (Every station was undefined before: a check without σ took the others'
/// limits away.)
#[test]
fn a_tolerance_that_moves_only_some_checks_limits_those() {
    use crate::qc::{LimitSource, limits_from};
    use crate::tolerance::Tolerance;

    let believed = layout_file::parse(r#"{"beta1": 35, "beta2": 35}"#).unwrap();
    let recovery = Recovery::new(Method::Exact, &believed).unwrap();
    let tolerance =
        Tolerance::from_json(r#"{"dbeta1": 0.2, "dbeta2": 0.2, "delta_x": 0.1, "delta_y": 0.1}"#)
            .unwrap();
    let o = Orientation::from_degrees(30.0, 60.0, 45.0);
    let l = limits_from(&tolerance, &believed, &recovery, &o, &EARTH).unwrap();
    assert!(l.gtotal_mg.is_nan(), "{l:?}");
    assert!(l.btotal_nt > 0.0 && l.dip_deg > 0.0, "{l:?}");

    let source = LimitSource::Budget(Box::new((tolerance, believed)));
    let unit = Reference {
        gravity: 1.0,
        field: 1.0,
        ..EARTH
    };
    let judge = |dip: f64, gravity_scale: f64| {
        let r = station(&believed, &o, dip, 1.0, gravity_scale);
        source.judge(&r, &recovery, &unit)
    };
    // On the reference: a pass, with the gravity's limit empty.
    let on = judge(EARTH.dip, 1.0);
    assert_eq!(on.status, Status::Pass);
    assert!(on.limits.gtotal_mg.is_nan() && on.limits.dip_deg > 0.0);
    // The dip off by more than its limit fails the dip alone; gravity 1 % off is not judged.
    let off = judge(EARTH.dip + 2.0 * on.limits.dip_deg, 1.01);
    assert_eq!(off.status, Status::Fail(vec![Check::Dip]), "{off:?}");
    assert!(off.d_gtotal_mg.is_some_and(|d| d.abs() > 1.0), "{off:?}");
}

/// Pointing straight up (θ = 180°) α, φ and α + φ are undefined, but φ − α is not, and the
/// station's own limits need only the orientation's rotation: they are the limits at the
/// orientation it was read at (they were "the tolerance gives this station no limit", false
/// for a tolerance that moves all three checks).
#[test]
fn a_station_pointing_up_has_its_own_limits_from_the_budget() {
    use crate::qc::{LimitSource, limits_from};
    use crate::tolerance::Tolerance;

    let believed = layout_file::parse(r#"{"beta1": 35, "beta2": 35}"#).unwrap();
    let recovery = Recovery::new(Method::Exact, &believed).unwrap();
    let tolerance = Tolerance::mwd_grade();
    let source = LimitSource::Budget(Box::new((tolerance, believed)));
    let unit = Reference {
        gravity: 1.0,
        field: 1.0,
        ..EARTH
    };
    for (alpha, phi) in [(30.0, 50.0), (0.0, 0.0), (300.0, 10.0)] {
        let truth = Orientation::from_degrees(alpha, 180.0, phi);
        let readings = station(&believed, &truth, EARTH.dip, 1.0, 1.0);
        let qc = source.judge(&readings, &recovery, &unit);
        assert_eq!(qc.status, Status::Pass, "({alpha}, {phi}): {qc:?}");
        // The orientation told: the same rotation as the truth's.
        let told = qc.orientation().expect("θ and φ − α are known");
        let (r_told, r_true) = (
            told.body_from_reference().matrix(),
            truth.body_from_reference().matrix(),
        );
        for (a, b) in r_told.to_cols_array().iter().zip(r_true.to_cols_array()) {
            assert!((a - b).abs() < 1e-12, "({alpha}, {phi}): {told:?}");
        }
        let own = limits_from(&tolerance, &believed, &recovery, &truth, &unit).unwrap();
        for (got, want) in [
            (qc.limits.gtotal_mg, own.gtotal_mg),
            (qc.limits.btotal_nt, own.btotal_nt),
            (qc.limits.dip_deg, own.dip_deg),
        ] {
            assert!(
                (got - want).abs() <= 1e-9 * want,
                "({alpha}, {phi}): {got} {want}"
            );
        }
    }
}
