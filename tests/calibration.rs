//! The calibration tab under egui_kittest: a noise-free stand gives the build back and, made
//! the believed layout, leaves the exact method exact; a noisy one stays within its σ; the
//! inputs come from the address and bad ones are named.
#![cfg(not(target_arch = "wasm32"))]

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::panels::calibration::{CalibrationSettings, StandPlan};
use fluxgate_model::{LayoutKey, Method};

fn harness(address: &str) -> Harness<'static, FluxgateLab> {
    let address = address.to_owned();
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1440.0, 1000.0))
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = FluxgateLab::new(cc);
            app.apply_query(&address);
            app
        });
    harness.run_steps(3);
    harness
}

fn take_readings(harness: &mut Harness<'static, FluxgateLab>) {
    harness
        .get_by_role_and_label(Role::Button, "Take the stand's readings and fit")
        .click();
    harness.run_steps(3);
}

#[test]
fn a_noise_free_stand_gives_the_build_back_and_the_believed_layout_follows() {
    // The default build has every deviation non-zero; the instrument believes the drawing.
    let mut harness = harness(
        "analysis=calibration&calib_noise=0&cal_beta1=35&cal_beta2=35&cal_dbeta1=0&cal_dbeta2=0\
         &cal_delta_x=0&cal_delta_y=0&cal_lambda=0&cal_epsilon=0",
    );
    assert!(
        harness.state().notices.is_empty(),
        "{:?}",
        harness.state().notices
    );
    take_readings(&mut harness);
    let built = harness.state().state.params.layout();
    {
        let app = harness.state();
        let fit = app
            .stand
            .as_ref()
            .expect("a run")
            .result
            .as_ref()
            .expect("a fit");
        assert_eq!(fit.station_rms.len(), 24);
        for p in &fit.parameters {
            let fluxgate_review::calibrate::FitKey::Layout(key) = p.key else {
                panic!("the lab fits angles only")
            };
            assert!(
                (p.estimate - built.get(key).degrees()).abs() < 1e-9,
                "{key}: {p:?}"
            );
            assert!(p.nominal.abs() < 1e-12, "from the drawing");
        }
    }
    harness.snapshot("calibration");
    harness
        .get_by_role_and_label(Role::Button, "Use the fit as the believed layout")
        .click();
    harness.run_steps(3);
    let app = harness.state_mut();
    let believed = app.state.params.believed.expect("its own layout");
    for key in LayoutKey::ALL {
        assert!(
            (believed.get(key) - built.get(key).degrees()).abs() < 1e-9,
            "{key}"
        );
    }
    let readout = app.readout().clone();
    let exact = readout.solution(Method::Exact).expect("computed");
    let error = readout
        .error_degrees(exact, fluxgate_lab::readout::Reported::Azimuth)
        .expect("defined");
    assert!(
        error.abs() < 1e-8,
        "after calibration, exact again: {error}"
    );
}

#[test]
fn a_noisy_stand_stays_within_its_sigma_and_bad_inputs_are_named() {
    let mut harness =
        harness("analysis=calibration&calib_plan=classic12&calib_noise=0.0005&calib_seed=7");
    let settings = harness.state().state.calibration;
    assert_eq!(settings.plan, StandPlan::Classic12);
    assert!((settings.noise - 0.0005).abs() < 1e-15 && settings.seed == 7);
    take_readings(&mut harness);
    let app = harness.state();
    let built = app.state.params.layout();
    let fit = app.stand.as_ref().unwrap().result.as_ref().expect("a fit");
    assert_eq!(fit.station_rms.len(), 12);
    for p in &fit.parameters {
        let fluxgate_review::calibrate::FitKey::Layout(key) = p.key else {
            continue;
        };
        let e = p.estimate - built.get(key).degrees();
        assert!(
            e.abs() < 5.0 * p.sigma && p.sigma > 0.0,
            "{key}: {e} vs σ {}",
            p.sigma
        );
    }
    let address = fluxgate_lab::address::to_query(&app.state);
    assert!(
        address.contains("calib_plan=classic12") && address.contains("calib_seed=7"),
        "{address}"
    );
    let bad = harness_with_errors("calib_plan=spiral&calib_noise=1&calib_seed=-1");
    assert_eq!(bad.len(), 3, "{bad:?}");
    assert!(
        bad[0].contains("classic12 or classic24") && bad[1].contains("0 to 0.05"),
        "{bad:?}"
    );
}

fn harness_with_errors(address: &str) -> Vec<String> {
    let harness = harness(address);
    let app = harness.state();
    assert_eq!(
        app.state.calibration,
        CalibrationSettings::default(),
        "nothing changed"
    );
    app.notices.iter().flat_map(|n| n.lines.clone()).collect()
}
