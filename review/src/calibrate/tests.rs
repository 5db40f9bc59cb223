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

fn nominal() -> Layout {
    Layout::tilted(Angle::from_degrees(35.0), Angle::from_degrees(35.0))
}

/// The nominal layout with every default term off by a realistic amount.
fn built() -> Layout {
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
