//! The calibration tab under egui_kittest: a noise-free stand gives the build back — angles,
//! biases and scales — and, made the believed layout, leaves the exact method exact; a noisy
//! one stays within its σ; a field survey is fitted over several frames; a stations file
//! dropped on the window is fitted; the inputs come from the address and bad ones are named.
#![cfg(not(target_arch = "wasm32"))]

use std::fmt::Write as _;

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::panels::calibration::{CalibrationSettings, FitSet, StandPlan};
use fluxgate_model::{ChannelKey, LayoutKey, Method};
use fluxgate_review::calibrate::{Calibration, FitKey};

mod support;
use support::{drop_file, lab_at};

/// The drawing (β 35°, no deviations, ideal channels) as the instrument's belief.
const BELIEVES_THE_DRAWING: &str = "cal_beta1=35&cal_beta2=35&cal_dbeta1=0&cal_dbeta2=0\
     &cal_delta_x=0&cal_delta_y=0&cal_lambda=0&cal_epsilon=0";

/// Channel terms of the build (the default build has every deviation non-zero already).
const BUILT_CHANNELS: &str = "bias_x=0.012&bias_y=-0.004&bias_z=0.0021&scale_x=1.003\
     &scale_y=0.9984&scale_z=1.0012";

fn harness(address: &str) -> Harness<'static, FluxgateLab> {
    let harness = lab_at(address, egui::vec2(1440.0, 1200.0));
    assert!(
        harness.state().notices().is_empty() || address_is_bad(harness.state()),
        "{:?}",
        harness.state().notices()
    );
    harness
}

fn address_is_bad(app: &FluxgateLab) -> bool {
    app.notices()
        .iter()
        .any(|n| n.source.english().contains("address"))
}

/// Presses Fit and runs frames until the fit is done.
fn fit(harness: &mut Harness<'static, FluxgateLab>) -> Calibration {
    harness.get_by_role_and_label(Role::Button, "Fit").click();
    for _ in 0..400 {
        harness.run_steps(1);
        let run = harness
            .state()
            .panels
            .calibration
            .run
            .as_ref()
            .expect("a run");
        if let Some(result) = run.result.clone() {
            harness.run_steps(2);
            return result.expect("a fit");
        }
    }
    panic!("the fit did not finish in 400 frames");
}

#[test]
fn a_noise_free_stand_gives_the_build_back_and_the_believed_layout_follows() {
    let mut harness = harness(&format!(
        "analysis=calibration&calib_noise=0&{BELIEVES_THE_DRAWING}&{BUILT_CHANNELS}"
    ));
    let fit = fit(&mut harness);
    let built = harness.state().state.params.layout();
    assert_eq!(fit.station_rms.len(), 24);
    assert_eq!(
        fit.parameters.len(),
        12,
        "the deviations, biases and scales"
    );
    for p in &fit.parameters {
        assert!(
            (p.estimate - p.key.value(&built)).abs() < 1e-9,
            "{}: {p:?}",
            p.key.name()
        );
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
    for key in ChannelKey::ALL.into_iter().filter(|k| k.is_fluxgate()) {
        assert!(
            (believed.channel(key) - built.channels.get(key)).abs() < 1e-9,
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
    // The channel sliders show what is believed now, and the address carries it.
    let address = fluxgate_lab::address::to_query(&app.state);
    assert!(
        address.contains("&bias_x=0.012&") && address.contains("cal_scale_x=1.00"),
        "{address}"
    );
    // The fit is what is believed now: said so, not "the inputs changed: fit again".
    harness.run_steps(2);
    assert!(
        harness
            .query_by_label_contains("The fit is the believed layout now")
            .is_some()
    );
    assert!(harness.query_by_label_contains("fit again").is_none());
    // A field survey chosen: the stand's results are not shown as the survey's.
    harness.get_by_label("Field survey").click();
    harness.run_steps(2);
    assert!(
        harness
            .query_by_label_contains("These results are of a test stand")
            .is_some()
    );
    assert!(harness.query_by_label("believed when fitted").is_none());
}

#[test]
fn a_noisy_stand_stays_within_its_sigma_and_bad_inputs_are_named() {
    let mut harness = harness(
        "analysis=calibration&calib_plan=classic12&calib_noise=0.0005&calib_seed=7\
         &calib_fit=deviations",
    );
    let settings = harness.state().state.calibration;
    assert_eq!(settings.plan, StandPlan::Classic12);
    assert_eq!(settings.fit, FitSet::Deviations);
    assert!((settings.noise - 0.0005).abs() < 1e-15 && settings.seed == 7);
    let fit = fit(&mut harness);
    let app = harness.state();
    let built = app.state.params.layout();
    assert_eq!(fit.station_rms.len(), 12);
    assert_eq!(fit.parameters.len(), 6);
    for p in &fit.parameters {
        let e = p.estimate - p.key.value(&built);
        assert!(
            e.abs() < 5.0 * p.sigma && p.sigma > 0.0,
            "{}: {e} vs σ {}",
            p.key.name(),
            p.sigma
        );
    }
    let address = fluxgate_lab::address::to_query(&app.state);
    assert!(
        address.contains("calib_plan=classic12")
            && address.contains("calib_seed=7")
            && address.contains("calib_fit=deviations"),
        "{address}"
    );
    let bad = harness_with_errors(
        "calib_plan=spiral&calib_noise=1&calib_seed=-1&calib_mode=sky&calib_stations=3\
         &calib_fit=everything&calib_fit_dip=maybe",
    );
    assert_eq!(bad.len(), 7, "{bad:?}");
    for (line, expected) in bad.iter().zip([
        "classic12 or classic24",
        "0 to 0.05",
        "whole number",
        "stand or field",
        "10 to 500",
        "deviations, fluxgates or all",
        "1 or 0",
    ]) {
        assert!(line.contains(expected), "{line}: {expected}");
    }
}

fn harness_with_errors(address: &str) -> Vec<String> {
    let harness = harness(address);
    let app = harness.state();
    assert_eq!(
        app.state.calibration,
        CalibrationSettings::default(),
        "nothing changed"
    );
    app.notices()
        .iter()
        .flat_map(|n| n.lines_in(fluxgate_lab::i18n::Lang::En))
        .collect()
}

#[test]
fn a_field_survey_is_fitted_over_frames_and_gives_the_build_back() {
    let mut harness = harness(&format!(
        "analysis=calibration&calib_mode=field&calib_stations=80&calib_noise=0\
         &{BELIEVES_THE_DRAWING}&{BUILT_CHANNELS}"
    ));
    let fit = fit(&mut harness);
    let built = harness.state().state.params.layout();
    assert_eq!(fit.station_rms.len(), 80);
    assert_eq!(fit.azimuths.len(), 80, "an azimuth per station");
    for p in &fit.parameters {
        assert!(
            (p.estimate - p.key.value(&built)).abs() < 1e-7,
            "{}: {p:?}",
            p.key.name()
        );
    }
    // The survey's stations are drawn where they were taken.
    let run = harness
        .state()
        .panels
        .calibration
        .run
        .as_ref()
        .expect("a run");
    assert_eq!(run.stations.orientations().len(), 80);
}

#[test]
fn the_fit_runs_an_iteration_at_a_time_and_can_be_stopped() {
    use fluxgate_lab::calibration_run::{CalibrationRun, simulate};
    use fluxgate_lab::i18n::Lang;
    let settings = CalibrationSettings {
        field: true,
        stations: 60,
        ..CalibrationSettings::default()
    };
    let params = fluxgate_lab::params::Params::default();
    let stations = simulate(&settings, &params);
    let of = (settings, params, None);
    // A clock that is always past the budget: one iteration per call.
    let late = {
        let t = std::cell::Cell::new(0.0);
        move || {
            t.set(t.get() + 1e9);
            t.get()
        }
    };
    let mut run = CalibrationRun::start(of.clone(), stations.clone(), Lang::En);
    let mut frames = 0;
    while run.result.is_none() {
        run.advance(10.0, &late, Lang::En);
        frames += 1;
        if run.result.is_none() {
            assert_eq!(run.progress().map(|p| p.0), Some(frames), "one a frame");
        }
    }
    assert!(frames > 2, "{frames} frames");
    let stepped = run.result.clone().expect("done").expect("a fit");
    let fluxgate_lab::calibration_run::Stations::Field(readings, _) = &stations else {
        panic!("a survey")
    };
    let at_once = fluxgate_review::calibrate::calibrate_field(
        &params.believed_layout(),
        &FitSet::Fluxgates.keys(),
        readings,
        fluxgate_review::calibrate::DipInput::Known(params.field().dip),
    )
    .expect("a fit");
    assert_eq!(stepped, at_once, "the same fit, a frame at a time");
    // Stopped: named, and nothing half-done is used.
    let mut run = CalibrationRun::start(of, stations, Lang::En);
    run.advance(10.0, &late, Lang::En);
    run.cancel(Lang::En);
    assert_eq!(
        run.result,
        Some(Err("stopped before it converged".to_owned()))
    );
}

/// A stand's stations file, as `fluxgate simulate` writes it for `fluxgate stations`' plan:
/// the default build (its deviations) read noise-free at the classic 24 stations.
fn stand_file(with_orientations: bool) -> String {
    let params = fluxgate_lab::params::Params::default();
    let field = params.field();
    let mut text = if with_orientations {
        "alpha,theta,phi,dip,gx,gy,gz,Fx,Fy,Fz\n".to_owned()
    } else {
        "gx,gy,gz,Fx,Fy,Fz\n".to_owned()
    };
    for o in fluxgate_review::calibrate::plan::classic_24() {
        let r = fluxgate_model::forward::simulate(&o, &field, &params.layout()).to_array();
        if with_orientations {
            let _ = write!(
                text,
                "{},{},{},{},",
                o.azimuth.degrees(),
                o.zenith.degrees(),
                o.visir.degrees(),
                params.dip
            );
        }
        let cells: Vec<String> = r.iter().map(ToString::to_string).collect();
        text += &cells.join(",");
        text.push('\n');
    }
    text
}

#[test]
fn a_dropped_stations_file_is_fitted_and_a_bad_one_is_named() {
    let mut harness = harness(&format!("calib_fit=deviations&{BELIEVES_THE_DRAWING}"));
    drop_file(&mut harness, "stand-7.csv", &stand_file(true));
    {
        let app = harness.state();
        let note = app.notices().last().cloned().expect("a notice");
        assert!(
            note.lines_in(fluxgate_lab::i18n::Lang::En)
                .join(" ")
                .contains("24 stations for the calibration tab"),
            "{note:?}"
        );
        assert_eq!(
            app.state.analysis.shown,
            fluxgate_lab::analysis::Analysis::Calibration,
            "the tab opens"
        );
        assert!(app.panels.calibration.use_file);
    }
    harness.get_by_label_contains("the file stand-7.csv");
    let fit = fit(&mut harness);
    let built = harness.state().state.params.layout();
    assert_eq!(
        harness
            .state()
            .panels
            .calibration
            .run
            .as_ref()
            .unwrap()
            .of
            .2
            .as_deref(),
        Some("stand-7.csv")
    );
    for p in &fit.parameters {
        let FitKey::Layout(key) = p.key else {
            panic!("deviations only")
        };
        assert!(
            (p.estimate - built.get(key).degrees()).abs() < 1e-9,
            "{key}: {p:?}"
        );
    }
    // A file of readings only cannot be a stand: the tab says so, and the field mode fits it.
    drop_file(&mut harness, "survey.csv", &stand_file(false));
    assert!(
        harness.state().state.calibration.field,
        "readings only: the field mode"
    );
    harness.get_by_label("Test stand").click();
    harness.run_steps(2);
    harness.get_by_role_and_label(Role::Button, "Fit").click();
    harness.run_steps(2);
    let problem = harness
        .state()
        .panels
        .calibration
        .problem_said(fluxgate_lab::i18n::Lang::En)
        .expect("named");
    assert!(
        problem.contains("no alpha, theta, phi, dip columns"),
        "{problem}"
    );
    // More field stations than the lab fits in a frame an iteration: named, with the CLI's
    // command for them.
    let row = "0.1,0.2,0.97,0.3,0.1,0.9\n";
    let many = format!("gx,gy,gz,Fx,Fy,Fz\n{}", row.repeat(2001));
    drop_file(&mut harness, "many.csv", &many);
    harness.get_by_role_and_label(Role::Button, "Fit").click();
    harness.run_steps(2);
    let problem = harness
        .state()
        .panels
        .calibration
        .problem_said(fluxgate_lab::i18n::Lang::En)
        .expect("named");
    assert!(
        problem.contains("2001 field stations are more than the 2000 the lab fits")
            && problem.contains("fluxgate calibrate --mode field"),
        "{problem}"
    );
    // A broken file changes nothing and says where.
    let before = harness.state().panels.calibration.file.clone();
    drop_file(
        &mut harness,
        "broken.csv",
        "gx,gy,gz,Fx,Fy,Fz\n0,0,1,0.3,0,0.9\n0,0,1,0.3,zero,0.9\n",
    );
    assert_eq!(harness.state().panels.calibration.file, before);
    let note = harness.state().notices().last().cloned().expect("a notice");
    assert!(
        note.lines_in(fluxgate_lab::i18n::Lang::En)
            .join(" ")
            .contains("line 3, column Fy: `zero` is not a number"),
        "{note:?}"
    );
    // Reset everything forgets the file and the fit too.
    harness.state_mut().reset_everything();
    harness.run_steps(2);
    let app = harness.state();
    assert!(
        app.panels.calibration.file.is_none()
            && app.panels.calibration.run.is_none()
            && !app.panels.calibration.use_file
    );
}

#[test]
fn the_stations_and_the_fit_export_as_fluxgate_calibrate_reads_and_writes_them() {
    use fluxgate_lab::export::{fitted_layout, stations_csv};
    use fluxgate_review::calibrate::{DipInput, calibrate_field, calibrate_stand, stations_file};
    // Before any fit: named.
    let mut lab = harness(&format!(
        "analysis=calibration&calib_plan=classic12&calib_noise=0.0003&{BELIEVES_THE_DRAWING}"
    ));
    let why = stations_csv(None).unwrap_err();
    assert!(why.english().contains("fit first"), "{}", why.english());
    let stand = fit(&mut lab);
    let app = lab.state();
    let run = app.panels.calibration.run.as_ref();
    let file = stations_csv(run).expect("stations");
    assert_eq!(file.name, "calibration-stations.csv");
    let fitted = fitted_layout(run).expect("a fit");
    assert!(
        fitted
            .command
            .starts_with("fluxgate calibrate --layout layout-believed.json --fit dbeta1,")
            && fitted.command.ends_with(" < calibration-stations.csv"),
        "{}",
        fitted.command
    );
    // Read back as `fluxgate calibrate` reads it, the same stations give the same fit.
    let stations = stations_file::read_stand(file.bytes.as_slice()).expect("a stand file");
    let again = calibrate_stand(
        &app.state.params.believed_layout(),
        &FitSet::Fluxgates.keys(),
        &stations,
    )
    .expect("a fit");
    for (a, b) in stand.parameters.iter().zip(&again.parameters) {
        assert!(
            (a.estimate - b.estimate).abs() <= 1e-9 * (1.0 + a.estimate.abs()),
            "{a:?} {b:?}"
        );
    }
    // The fitted layout file is the fit, every key (angles in degrees: exact to rounding).
    let parsed = fluxgate_review::layout_file::parse(std::str::from_utf8(&fitted.bytes).unwrap())
        .expect("a layout file");
    for p in &stand.parameters {
        assert!(
            (p.key.value(&parsed) - p.estimate).abs() <= 1e-12,
            "{}",
            p.key.name()
        );
    }
    assert_eq!(
        parsed.channels, stand.layout.channels,
        "biases and scales exactly"
    );
    // A field survey saves its readings alone, and the command says the mode and the dip.
    let mut lab =
        harness("analysis=calibration&calib_mode=field&calib_stations=40&calib_fit_dip=1");
    let field = fit(&mut lab);
    let app = lab.state();
    let file = stations_csv(app.panels.calibration.run.as_ref()).expect("stations");
    let text = std::str::from_utf8(&file.bytes).unwrap();
    assert!(text.starts_with("gx,gy,gz,Fx,Fy,Fz\n"), "{text}");
    let command = fitted_layout(app.panels.calibration.run.as_ref())
        .expect("a fit")
        .command;
    assert!(
        command.contains("--mode field --dip 70 --fit ") && command.contains(",dip <"),
        "{command}"
    );
    let readings = stations_file::read_field(file.bytes.as_slice()).expect("readings");
    let again = calibrate_field(
        &app.state.params.believed_layout(),
        &FitSet::Fluxgates.keys(),
        &readings,
        DipInput::Fitted(app.state.params.field().dip),
    )
    .expect("a fit");
    assert_eq!(
        again, field,
        "readings saved exactly: the same fit, bit for bit"
    );
}

#[test]
fn a_typed_station_count_outside_the_range_is_clamped_and_said() {
    let mut harness = harness("analysis=calibration&calib_mode=field");
    harness
        .get_by_role_and_label(Role::SpinButton, "stations in the survey")
        .click();
    harness.run_steps(2);
    harness
        .input_mut()
        .events
        .push(egui::Event::Text("99999".to_owned()));
    harness.run_steps(1);
    harness.key_press(egui::Key::Enter);
    harness.run_steps(2);
    assert_eq!(harness.state().state.calibration.stations, 500);
    assert!(
        harness
            .query_by_label_contains("99999 is outside the range: set to 500")
            .is_some()
    );
}

/// Issue 17, item 6: a simulated survey of 100 stations at noise 2e-4 once flagged 36 stations
/// beyond 3σ in the tab, the CLI 1 on a comparable survey. The tab and the CLI share one engine
/// (the export test above holds the tab's fit to the CLI's path bit for bit, outliers
/// included); this holds the count to chance. With per-sensor σ and leverage-standardised
/// residuals, a station is flagged when any of its `k` residuals is beyond 3σ, which happens by
/// chance with probability 1 − (1 − 0.0027)^k: over eight seeded surveys, well under 1 in 100.
#[test]
fn a_noisy_survey_flags_as_many_outliers_as_chance_gives() {
    const P_BEYOND_3_SIGMA: f64 = 0.002_699_796; // erfc(3/√2)
    let (mut flagged, mut stations, mut expected) = (0usize, 0usize, 0.0);
    for seed in 1..=8 {
        let mut lab = harness(&format!(
            "analysis=calibration&calib_mode=field&calib_stations=100&calib_noise=0.0002\
             &calib_seed={seed}"
        ));
        let fit = fit(&mut lab);
        let k = i32::try_from(fit.channel_rms.len()).expect("a few channels");
        expected += 100.0 * (1.0 - (1.0 - P_BEYOND_3_SIGMA).powi(k));
        assert!(fit.outliers.len() <= 5, "seed {seed}: {:?}", fit.outliers);
        flagged += fit.outliers.len();
        stations += fit.station_rms.len();
    }
    assert_eq!(stations, 800);
    // A Poisson count of mean `expected` (about 6): 3× is far in its tail, 36 per survey far
    // beyond.
    #[allow(clippy::cast_precision_loss)]
    let flagged_f = flagged as f64;
    assert!(
        flagged_f <= 3.0 * expected + 3.0,
        "{flagged} of 800 flagged, chance gives {expected:.1}"
    );
    eprintln!("{flagged} of 800 flagged, chance gives {expected:.1}");
}
