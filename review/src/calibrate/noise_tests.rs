//! Each sensor's noise from its own residuals: the reported 1σ against the Gauss–Newton σ
//! (`noise² (JᵀJ)⁻¹` at the truth, computed independently by [`plan::predicted_sigma`]) and
//! against the spread of repeated fits, whatever the other sensor's noise; a fit that leaves a
//! sensor no degree of freedom, or whose numbers overflow, is refused by name.

use fluxgate_model::{Angle, ChannelKey, Field, Orientation, Readings, forward};
use glam::DVec3;

use super::plan::{Noise, classic_24, predicted_sigma};
use super::*;
use crate::Draws;

use super::tests::{built, nominal};

fn dip() -> Angle {
    Angle::from_degrees(60.0)
}

/// `exact` with independent normal noise: `sigma_g` on each accelerometer, `sigma_m` on
/// each fluxgate.
fn noisy(exact: Readings, sigma_g: f64, sigma_m: f64, d: &mut Draws) -> Readings {
    let mut n = |s: f64| DVec3::new(d.normal(), d.normal(), d.normal()) * s;
    Readings {
        gravity: fluxgate_model::Vector::new(exact.gravity.components() + n(sigma_g)),
        fluxgates: fluxgate_model::Vector::new(exact.fluxgates.components() + n(sigma_m)),
    }
}

fn stand(plan: &[Orientation], sigma_g: f64, sigma_m: f64, d: &mut Draws) -> Vec<StandStation> {
    plan.iter()
        .map(|o| StandStation {
            orientation: *o,
            dip: dip(),
            readings: noisy(
                forward::simulate(o, &Field { dip: dip() }, &built()),
                sigma_g,
                sigma_m,
                d,
            ),
        })
        .collect()
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

#[test]
fn a_stand_fit_reports_the_gauss_newton_sigma_whatever_the_accelerometers_noise() {
    let plan = classic_24();
    let sigma_m = 2e-4;
    // The fluxgate terms' σ does not depend on the accelerometers' noise on a stand (their
    // orientation is known): any gravity noise gives the same prediction.
    let predicted = predicted_sigma(
        &nominal(),
        &FitKey::STAND_DEFAULT,
        &plan,
        dip(),
        Noise {
            gravity: 1.0,
            field: sigma_m,
        },
    )
    .expect("a plan that determines the terms");
    // Noise-free accelerometers (where a pooled variance reported 0.66 of the truth), equal
    // noise, and accelerometers ten times noisier.
    for sigma_g in [0.0, sigma_m, 10.0 * sigma_m] {
        let mut draws = Draws::new(11);
        let mut ratios = Vec::new();
        for _ in 0..72 {
            let fit = calibrate_stand(
                &nominal(),
                &FitKey::STAND_DEFAULT,
                &stand(&plan, sigma_g, sigma_m, &mut draws),
            )
            .expect("fits");
            assert_eq!(
                fit.noise.len(),
                1,
                "only the fluxgates are moved: {:?}",
                fit.noise
            );
            assert_eq!(fit.noise[0].sensor, "fluxgate");
            assert!(
                (fit.noise[0].dof - 60.0).abs() < 1e-6,
                "72 readings, 12 terms"
            );
            ratios.extend(
                fit.parameters
                    .iter()
                    .zip(&predicted)
                    .map(|(p, s)| p.sigma / s),
            );
        }
        // s² on 60 degrees of freedom: the median of s/σ is 0.994.
        let m = median(ratios);
        assert!(
            (0.95..1.05).contains(&m),
            "σ_g = {sigma_g}: reported / Gauss–Newton {m}"
        );
    }
}

#[test]
fn each_sensor_has_its_own_sigma_when_both_are_fitted() {
    let plan = classic_24();
    let (sigma_g, sigma_m) = (3e-3, 1e-4);
    let mut keys = FitKey::STAND_DEFAULT.to_vec();
    keys.extend([ChannelKey::GbiasX, ChannelKey::GbiasY, ChannelKey::GscaleZ].map(FitKey::Channel));
    let predicted = predicted_sigma(
        &nominal(),
        &keys,
        &plan,
        dip(),
        Noise {
            gravity: sigma_g,
            field: sigma_m,
        },
    )
    .expect("determined");
    let mut draws = Draws::new(5);
    let mut ratios = vec![Vec::new(); keys.len()];
    for _ in 0..60 {
        let fit = calibrate_stand(
            &nominal(),
            &keys,
            &stand(&plan, sigma_g, sigma_m, &mut draws),
        )
        .expect("fits");
        let sensors: Vec<_> = fit.noise.iter().map(|n| n.sensor).collect();
        assert_eq!(sensors, ["fluxgate", "accelerometer"]);
        for (i, (p, s)) in fit.parameters.iter().zip(&predicted).enumerate() {
            ratios[i].push(p.sigma / s);
        }
    }
    for (key, r) in keys.iter().zip(ratios) {
        let m = median(r);
        assert!((0.9..1.1).contains(&m), "{}: {m}", key.name());
    }
}

/// `count` stations at random orientations (θ 10°–170°).
fn orientations(count: usize, seed: u64) -> Vec<Orientation> {
    let mut d = Draws::new(seed);
    (0..count)
        .map(|_| {
            Orientation::from_degrees(
                360.0 * d.uniform(),
                10.0 + 160.0 * d.uniform(),
                360.0 * d.uniform(),
            )
        })
        .collect()
}

/// Over repeated field fits of fresh noise at the same orientations: each term's mean
/// reported σ over the spread of its estimates.
fn field_sigma_over_spread(keys: &[FitKey], sigma_g: f64, sigma_m: f64, trials: u64) -> Vec<f64> {
    let truth = built();
    let places = orientations(100, 3);
    let exact: Vec<Readings> = places
        .iter()
        .map(|o| forward::simulate(o, &Field { dip: dip() }, &truth))
        .collect();
    let n = keys.len();
    let (mut sum, mut sum_sq, mut sigma) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut d = Draws::new(17);
    for _ in 0..trials {
        let readings: Vec<Readings> = exact
            .iter()
            .map(|r| noisy(*r, sigma_g, sigma_m, &mut d))
            .collect();
        let fit =
            calibrate_field(&nominal(), keys, &readings, DipInput::Known(dip())).expect("fits");
        for (i, p) in fit.parameters.iter().enumerate() {
            let e = p.estimate - p.key.value(&truth);
            sum[i] += e;
            sum_sq[i] += e * e;
            sigma[i] += p.sigma;
        }
    }
    #[allow(clippy::cast_precision_loss)]
    let t = trials as f64;
    (0..n)
        .map(|i| {
            let mean = sum[i] / t;
            (sigma[i] / t) / libm::sqrt(sum_sq[i] / t - mean * mean)
        })
        .collect()
}

/// MWD-grade noise in the unit fields: 0.004 m/s² of 9.81, 70 nT of 50 000.
const MWD_G: f64 = 0.004 / 9.81;
const MWD_M: f64 = 70.0 / 50_000.0;

#[test]
fn a_field_fit_reports_the_spread_with_noise_free_or_noisy_accelerometers() {
    for sigma_g in [0.0, MWD_G] {
        let ratios = field_sigma_over_spread(&FitKey::STAND_DEFAULT, sigma_g, MWD_M, 120);
        for (key, r) in FitKey::STAND_DEFAULT.iter().zip(ratios) {
            assert!(
                (0.8..1.25).contains(&r),
                "σ_g = {sigma_g}, {}: σ / spread {r}",
                key.name()
            );
        }
    }
}

#[test]
fn a_field_fit_of_both_sensors_weights_each_by_its_own_noise() {
    // The accelerometers' terms move both sensors' residuals here (θ and φ come from g), so
    // the fit itself depends on the weights.
    let mut keys = FitKey::STAND_DEFAULT.to_vec();
    keys.extend([ChannelKey::GbiasX, ChannelKey::GbiasZ, ChannelKey::GscaleY].map(FitKey::Channel));
    let ratios = field_sigma_over_spread(&keys, MWD_G, MWD_M, 120);
    for (key, r) in keys.iter().zip(ratios) {
        assert!((0.8..1.25).contains(&r), "{}: σ / spread {r}", key.name());
    }
}

#[test]
fn no_degree_of_freedom_left_is_named_and_one_is_enough() {
    let places = orientations(5, 9);
    let stations = |n: usize| {
        places[..n]
            .iter()
            .map(|o| StandStation {
                orientation: *o,
                dip: dip(),
                readings: forward::simulate(o, &Field { dip: dip() }, &built()),
            })
            .collect::<Vec<_>>()
    };
    // Four stations: twelve fluxgate readings for twelve fluxgate terms.
    let err = calibrate_stand(&nominal(), &FitKey::STAND_DEFAULT, &stations(4)).unwrap_err();
    assert_eq!(
        err,
        CalibrationError::NoDegreesOfFreedom {
            sensors: "fluxgate",
            readings: 12,
            unknowns: 12
        }
    );
    assert!(
        err.to_string().starts_with("sigma cannot be estimated"),
        "{err}"
    );
    let fit = calibrate_stand(&nominal(), &FitKey::STAND_DEFAULT, &stations(5)).expect("3 dof");
    assert!((fit.noise[0].dof - 3.0).abs() < 1e-6, "{:?}", fit.noise);
}

#[test]
fn readings_far_outside_the_unit_fields_are_refused_by_name() {
    let mut stations = stand(&classic_24(), 0.0, 0.0, &mut Draws::new(1));
    stations[2].readings.fluxgates = fluxgate_model::Vector::new(DVec3::splat(1e300));
    let err = calibrate_stand(&nominal(), &FitKey::STAND_DEFAULT, &stations).unwrap_err();
    assert!(
        err.to_string().starts_with("station 3: reading Fx = 1e300"),
        "{err}"
    );
    let mut readings: Vec<Readings> = stations.iter().map(|s| s.readings).collect();
    readings[2] = Readings {
        gravity: fluxgate_model::Vector::new(DVec3::splat(-1e300)),
        fluxgates: fluxgate_model::Vector::new(DVec3::Z),
    };
    let err = calibrate_field(
        &nominal(),
        &FitKey::STAND_DEFAULT,
        &readings,
        DipInput::Known(dip()),
    )
    .unwrap_err();
    assert!(
        err.to_string()
            .starts_with("station 3: reading gx = -1e300"),
        "{err}"
    );
}

#[test]
fn a_large_field_survey_fits_and_its_unknowns_stay_per_station() {
    // The Schur complement keeps memory and time linear in the stations: 3000 stations (over
    // the old limit of 2000) fit the build back exactly.
    let truth = built();
    let readings: Vec<Readings> = orientations(3000, 4)
        .iter()
        .map(|o| forward::simulate(o, &Field { dip: dip() }, &truth))
        .collect();
    let fit = calibrate_field(
        &nominal(),
        &FitKey::STAND_DEFAULT,
        &readings,
        DipInput::Known(dip()),
    )
    .expect("fits");
    for p in &fit.parameters {
        assert!(
            (p.estimate - p.key.value(&truth)).abs() < 1e-8,
            "{}",
            p.key.name()
        );
    }
    assert_eq!(fit.azimuths.len(), 3000);
}
