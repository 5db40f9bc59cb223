//! The stand fit against what it must do: recover a known build exactly from noise-free
//! readings, report σ that the spread of repeated noisy fits bears out, keep the truth inside
//! ±3σ, and name what it cannot do.

use fluxgate_model::{Angle, ChannelKey, Layout, LayoutKey, Orientation, Readings, forward};
use glam::DVec3;

use super::*;
use crate::Draws;

/// 24 stations: θ at 30°, 90° and 150°, eight toolfaces each, the azimuth turning too.
fn plan() -> Vec<(Orientation, Angle)> {
    let mut stations = Vec::new();
    for (t, theta) in [30.0, 90.0, 150.0].into_iter().enumerate() {
        for k in 0..8 {
            let k = f64::from(k);
            let alpha = 20.0 + 45.0 * k + 15.0 * f64::from(u8::try_from(t).unwrap_or(0));
            stations.push((
                Orientation::from_degrees(alpha % 360.0, theta, 45.0 * k),
                Angle::from_degrees(60.0),
            ));
        }
    }
    stations
}

pub(super) fn nominal() -> Layout {
    Layout::tilted(Angle::from_degrees(35.0), Angle::from_degrees(35.0))
}

/// The nominal layout with every default term off by a realistic amount.
pub(super) fn built() -> Layout {
    let mut layout = nominal();
    let offsets = [
        0.8, -0.5, 0.3, -0.4, 0.2, 0.35, 0.004, -0.003, 0.002, 0.006, -0.004, 0.003,
    ];
    for (key, offset) in FitKey::STAND_DEFAULT.into_iter().zip(offsets) {
        let v = key.value(&layout) + offset;
        key.set(&mut layout, v);
    }
    layout
}

fn stations(layout: &Layout, noise: f64, draws: &mut Draws) -> Vec<StandStation> {
    plan()
        .into_iter()
        .map(|(orientation, dip)| {
            let exact = forward::simulate(&orientation, &Field { dip }, layout);
            let mut n = || DVec3::new(draws.normal(), draws.normal(), draws.normal()) * noise;
            StandStation {
                orientation,
                dip,
                readings: Readings {
                    gravity: fluxgate_model::Vector::new(exact.gravity.components() + n()),
                    fluxgates: fluxgate_model::Vector::new(exact.fluxgates.components() + n()),
                },
            }
        })
        .collect()
}

#[test]
fn the_stand_default_is_the_deviations_and_the_fluxgate_channels_in_the_models_order() {
    // Spelled out: the lab's and the CLI's default fit, and the order of its report, depend
    // on it.
    assert_eq!(
        FitKey::STAND_DEFAULT.map(FitKey::name),
        [
            "dbeta1", "dbeta2", "delta_x", "delta_y", "lambda", "epsilon", "bias_x", "bias_y",
            "bias_z", "scale_x", "scale_y", "scale_z",
        ]
    );
}

#[test]
fn noise_free_readings_give_the_build_back_exactly() {
    let truth = built();
    let fit = calibrate_stand(
        &nominal(),
        &FitKey::STAND_DEFAULT,
        &stations(&truth, 0.0, &mut Draws::new(1)),
    )
    .expect("fits");
    assert!(fit.converged, "{fit:?}");
    for p in &fit.parameters {
        let want = p.key.value(&truth);
        let tolerance = match p.key {
            FitKey::Layout(_) => 1e-9, // degrees
            FitKey::Channel(_) => 1e-11,
        };
        assert!(
            (p.estimate - want).abs() < tolerance,
            "{}: {} vs {want}",
            p.key.name(),
            p.estimate
        );
        assert!((p.nominal - p.key.value(&nominal())).abs() < 1e-15);
    }
    assert!(fit.residual_rms < 1e-12, "{}", fit.residual_rms);
    assert!(fit.outliers.is_empty());
    // The fitted layout is the nominal one with the estimates: β untouched.
    assert_eq!(fit.layout.beta1, nominal().beta1);
}

#[test]
fn the_reported_sigma_is_the_spread_and_the_truth_stays_within_three() {
    let truth = built();
    let noise = 2e-4;
    let trials = 300;
    let n = FitKey::STAND_DEFAULT.len();
    let mut draws = Draws::new(7);
    let (mut inside, mut count) = (0_usize, 0_usize);
    let mut sum = vec![0.0; n];
    let mut sum_sq = vec![0.0; n];
    let mut sigma_sum = vec![0.0; n];
    for _ in 0..trials {
        let fit = calibrate_stand(
            &nominal(),
            &FitKey::STAND_DEFAULT,
            &stations(&truth, noise, &mut draws),
        )
        .expect("fits");
        for (i, p) in fit.parameters.iter().enumerate() {
            let e = p.estimate - p.key.value(&truth);
            sum[i] += e;
            sum_sq[i] += e * e;
            sigma_sum[i] += p.sigma;
            count += 1;
            if e.abs() <= 3.0 * p.sigma {
                inside += 1;
            }
        }
    }
    #[allow(clippy::cast_precision_loss)]
    let (t, c) = (f64::from(trials), count as f64);
    #[allow(clippy::cast_precision_loss)]
    let share = inside as f64 / c;
    assert!(share >= 0.99, "inside ±3σ: {share}");
    for (i, key) in FitKey::STAND_DEFAULT.iter().enumerate() {
        let mean = sum[i] / t;
        let spread = libm::sqrt(sum_sq[i] / t - mean * mean);
        let reported = sigma_sum[i] / t;
        let ratio = reported / spread;
        assert!(
            (0.8..1.2).contains(&ratio),
            "{}: σ {reported} vs spread {spread}",
            key.name()
        );
    }
}

#[test]
fn what_the_stations_cannot_tell_is_named() {
    let truth = built();
    let good = stations(&truth, 0.0, &mut Draws::new(1));
    // Too few stations.
    let err = calibrate_stand(&nominal(), &FitKey::STAND_DEFAULT, &good[..1]).unwrap_err();
    assert!(
        matches!(
            err,
            CalibrationError::TooFewStations {
                stations: 1,
                parameters: 12
            }
        ),
        "{err}"
    );
    // All stations vertical at one toolface: the readings cannot tell the terms apart.
    let vertical: Vec<StandStation> = (0..6)
        .map(|_| {
            let orientation = Orientation::from_degrees(0.0, 0.0, 0.0);
            let dip = Angle::from_degrees(60.0);
            StandStation {
                orientation,
                dip,
                readings: forward::simulate(&orientation, &Field { dip }, &truth),
            }
        })
        .collect();
    let err = calibrate_stand(&nominal(), &FitKey::STAND_DEFAULT, &vertical).unwrap_err();
    assert!(
        matches!(
            err,
            CalibrationError::NotSeparable(..) | CalibrationError::NotExcited(_)
        ),
        "{err}"
    );
    // A gravity term does not move the fluxgates' residual... it moves the accelerometers':
    // but an accelerometer scale on an axis that always reads 0 is not excited.
    let level: Vec<StandStation> = (0..4)
        .map(|k| {
            let orientation = Orientation::from_degrees(0.0, 0.0, 90.0 * f64::from(k));
            let dip = Angle::from_degrees(60.0);
            StandStation {
                orientation,
                dip,
                readings: forward::simulate(&orientation, &Field { dip }, &truth),
            }
        })
        .collect();
    let err =
        calibrate_stand(&nominal(), &[FitKey::Channel(ChannelKey::GscaleX)], &level).unwrap_err();
    assert_eq!(err, CalibrationError::NotExcited("gscale_x"));
    // A reading knocked far off is flagged as an outlier (its station, from 0).
    let mut knocked = stations(&truth, 1e-5, &mut Draws::new(3));
    knocked[5].readings.fluxgates =
        fluxgate_model::Vector::new(knocked[5].readings.fluxgates.components() + DVec3::X * 0.01);
    let fit = calibrate_stand(&nominal(), &FitKey::STAND_DEFAULT, &knocked).expect("fits");
    assert_eq!(fit.outliers, vec![5], "{:?}", fit.station_rms);
    // A bad station and a key asked twice.
    let mut bad = good.clone();
    bad[3].readings.fluxgates = fluxgate_model::Vector::new(DVec3::new(f64::NAN, 0.0, 0.0));
    let err = calibrate_stand(&nominal(), &FitKey::STAND_DEFAULT, &bad).unwrap_err();
    assert!(
        err.to_string().starts_with("station 4: reading Fx"),
        "{err}"
    );
    let twice = [
        FitKey::Layout(LayoutKey::Dbeta1),
        FitKey::Layout(LayoutKey::Dbeta1),
    ];
    assert_eq!(
        calibrate_stand(&nominal(), &twice, &good).unwrap_err(),
        CalibrationError::Duplicate("dbeta1")
    );
    assert_eq!(
        FitKey::parse("beta1"),
        None,
        "only the sum with dbeta1 enters the model"
    );
    assert_eq!(
        FitKey::parse("scale_y"),
        Some(FitKey::Channel(ChannelKey::ScaleY))
    );
}

mod planning {
    use super::*;
    use crate::calibrate::plan::{Noise, classic_12, classic_24, d_optimal, predicted_sigma};

    const NOISE: Noise = Noise {
        gravity: 2e-4,
        field: 2e-4,
    };

    fn dip() -> Angle {
        Angle::from_degrees(60.0)
    }

    #[test]
    fn the_predicted_sigma_is_what_a_fit_on_that_plan_reports() {
        let predicted = predicted_sigma(
            &nominal(),
            &FitKey::STAND_DEFAULT,
            &classic_24(),
            dip(),
            NOISE,
        )
        .expect("determined");
        // The noisy fits' reported σ, averaged (the same plan as `plan()`).
        let mut draws = Draws::new(11);
        let mut mean = vec![0.0; predicted.len()];
        for _ in 0..50 {
            let fit = calibrate_stand(
                &nominal(),
                &FitKey::STAND_DEFAULT,
                &stations(&built(), 2e-4, &mut draws),
            )
            .expect("fits");
            for (m, p) in mean.iter_mut().zip(&fit.parameters) {
                *m += p.sigma / 50.0;
            }
        }
        for ((key, p), m) in FitKey::STAND_DEFAULT.iter().zip(&predicted).zip(&mean) {
            // At the nominal layout vs at the build: a few percent apart.
            assert!(
                (p / m - 1.0).abs() < 0.1,
                "{}: predicted {p}, fits {m}",
                key.name()
            );
        }
    }

    #[test]
    fn the_d_optimal_plan_beats_the_classic_ones_of_its_size() {
        let keys = FitKey::STAND_DEFAULT;
        let log_sum = |sigma: &[f64]| sigma.iter().map(|s| libm::log(*s)).sum::<f64>();
        for (classic, name) in [(classic_12(), "12"), (classic_24(), "24")] {
            let optimal =
                d_optimal(&nominal(), &keys, classic.len(), dip(), NOISE).expect("a plan");
            assert_eq!(optimal.len(), classic.len());
            let o = predicted_sigma(&nominal(), &keys, &optimal, dip(), NOISE).unwrap();
            let c = predicted_sigma(&nominal(), &keys, &classic, dip(), NOISE).unwrap();
            // D-optimal minimises the determinant of the covariance: Σ log σ is a proxy that
            // the greedy choice should not lose on.
            assert!(log_sum(&o) <= log_sum(&c) + 0.5, "{name}: {o:?} vs {c:?}");
        }
    }

    #[test]
    fn a_plan_that_cannot_determine_the_terms_is_named() {
        let vertical = vec![Orientation::from_degrees(0.0, 0.0, 0.0); 6];
        let err = predicted_sigma(&nominal(), &FitKey::STAND_DEFAULT, &vertical, dip(), NOISE)
            .unwrap_err();
        assert!(
            matches!(
                err,
                CalibrationError::NotSeparable(..) | CalibrationError::NotExcited(_)
            ),
            "{err}"
        );
        let silent = Noise {
            gravity: 0.0,
            field: 2e-4,
        };
        assert!(
            predicted_sigma(
                &nominal(),
                &FitKey::STAND_DEFAULT,
                &classic_24(),
                dip(),
                silent
            )
            .unwrap_err()
            .to_string()
            .contains("noise")
        );
    }
}

mod field_mode {
    use super::*;
    use crate::calibrate::{DipInput, Mode, calibrate_field};

    /// `count` stations at random orientations (θ 10°–170°), read by `layout` with `noise`.
    fn field_readings(layout: &Layout, count: usize, noise: f64, seed: u64) -> Vec<Readings> {
        let mut d = Draws::new(seed);
        (0..count)
            .map(|_| {
                let o = Orientation::from_degrees(
                    360.0 * d.uniform(),
                    10.0 + 160.0 * d.uniform(),
                    360.0 * d.uniform(),
                );
                let r = forward::simulate(
                    &o,
                    &Field {
                        dip: Angle::from_degrees(60.0),
                    },
                    layout,
                );
                let mut n = || DVec3::new(d.normal(), d.normal(), d.normal()) * noise;
                Readings {
                    gravity: fluxgate_model::Vector::new(r.gravity.components() + n()),
                    fluxgates: fluxgate_model::Vector::new(r.fluxgates.components() + n()),
                }
            })
            .collect()
    }

    #[test]
    fn noise_free_field_readings_give_the_build_back() {
        let truth = built();
        let readings = field_readings(&truth, 60, 0.0, 21);
        for dip in [
            DipInput::Known(Angle::from_degrees(60.0)),
            DipInput::Fitted(Angle::from_degrees(55.0)),
        ] {
            let fit =
                calibrate_field(&nominal(), &FitKey::STAND_DEFAULT, &readings, dip).expect("fits");
            assert_eq!(fit.mode, Mode::Field);
            assert!(fit.converged, "{fit:?}");
            for p in &fit.parameters {
                let want = p.key.value(&truth);
                let tolerance = match p.key {
                    FitKey::Layout(_) => 1e-8,
                    FitKey::Channel(_) => 1e-10,
                };
                assert!(
                    (p.estimate - want).abs() < tolerance,
                    "{dip:?} {}: {} vs {want}",
                    p.key.name(),
                    p.estimate
                );
            }
            if let DipInput::Fitted(_) = dip {
                let d = fit.dip.expect("fitted");
                assert!((d.estimate - 60.0).abs() < 1e-8, "{d:?}");
            }
            assert_eq!(fit.azimuths.len(), 60);
        }
    }

    #[test]
    fn noisy_field_fits_keep_the_truth_within_their_sigma() {
        let truth = built();
        let (mut inside, mut count) = (0, 0);
        for seed in 0..40 {
            let readings = field_readings(&truth, 80, 2e-4, 100 + seed);
            let fit = calibrate_field(
                &nominal(),
                &FitKey::STAND_DEFAULT,
                &readings,
                DipInput::Known(Angle::from_degrees(60.0)),
            )
            .expect("fits");
            for p in &fit.parameters {
                count += 1;
                if (p.estimate - p.key.value(&truth)).abs() <= 3.0 * p.sigma {
                    inside += 1;
                }
            }
        }
        #[allow(clippy::cast_precision_loss)]
        let share = f64::from(inside) / f64::from(count);
        assert!(share >= 0.97, "inside ±3σ: {share}");
    }

    #[test]
    fn all_vertical_stations_cannot_tell_a_turn_about_z_b_from_the_azimuth() {
        let truth = built();
        let field = Field {
            dip: Angle::from_degrees(60.0),
        };
        let readings: Vec<Readings> = (0..30)
            .map(|k| {
                let o = Orientation::from_degrees(12.0 * f64::from(k), 0.0, 0.0);
                forward::simulate(&o, &field, &truth)
            })
            .collect();
        let err = calibrate_field(
            &nominal(),
            &FitKey::STAND_DEFAULT,
            &readings,
            DipInput::Known(field.dip),
        )
        .unwrap_err();
        assert!(
            matches!(
                err,
                CalibrationError::NotSeparable(..) | CalibrationError::NotExcited(_)
            ),
            "{err}"
        );
        let err = calibrate_field(
            &nominal(),
            &FitKey::STAND_DEFAULT,
            &readings[..2],
            DipInput::Known(field.dip),
        )
        .unwrap_err();
        assert!(
            matches!(err, CalibrationError::TooFewStations { .. }),
            "{err}"
        );
        let err = calibrate_field(
            &nominal(),
            &FitKey::STAND_DEFAULT,
            &readings,
            DipInput::Known(Angle::from_degrees(95.0)),
        )
        .unwrap_err();
        assert_eq!(err, CalibrationError::Dip(95.0));
        // A survey too large is refused before anything is built.
        let many = vec![readings[0]; super::super::MAX_FIELD_STATIONS + 1];
        let err = calibrate_field(
            &nominal(),
            &FitKey::STAND_DEFAULT,
            &many,
            DipInput::Known(field.dip),
        )
        .unwrap_err();
        assert_eq!(
            err,
            CalibrationError::TooManyStations {
                stations: super::super::MAX_FIELD_STATIONS + 1,
                max: super::super::MAX_FIELD_STATIONS
            }
        );
    }
}
