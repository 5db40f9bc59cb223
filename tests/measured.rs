//! Measured readings in place of the simulated ones (the foundation of the Survey tab and the
//! live sensor, issues 19 and 20) under egui_kittest: the angles panel says where the readings
//! came from and greys the orientation sliders, the readouts show what each method recovers
//! and no errors (real data has no truth), and *Back to the simulation* gives the sliders back
//! the simulation's angles.
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)

use eframe::egui::{self, accesskit::Role};
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use fluxgate_lab::readout::show_measured;
use fluxgate_lab::state::measured::{Measured, MeasuredSource};
use fluxgate_lab::{Param, Params};
use fluxgate_model::forward;

mod support;

fn shown(harness: &egui_kittest::Harness<'_, fluxgate_lab::FluxgateLab>) -> Vec<String> {
    support::painted::texts(harness)
        .into_iter()
        .map(|t| t.text)
        .collect()
}

#[test]
fn a_stations_readings_become_the_current_ones_until_the_user_goes_back() {
    let mut harness = support::lab_at("#", egui::vec2(1440.0, 900.0));
    harness.run();
    let truth = Params {
        alpha: 123.4,
        theta: 37.5,
        phi: 291.0,
        dip: 61.25,
        ..Params::default()
    };
    let readings = forward::simulate(&truth.orientation(), &truth.field(), &truth.layout());
    let state = &mut harness.state_mut().state;
    state.params.built = truth.built;
    state.params.believed = None;
    let problem = show_measured(
        state,
        Measured {
            readings,
            source: MeasuredSource::Survey { station: 6 },
            truth: None,
        },
    );
    assert_eq!(problem, None);
    harness.run();
    let texts = shown(&harness);
    assert!(
        texts
            .iter()
            .any(|t| t == "Readings from the survey, station 7"),
        "{texts:?}"
    );
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("Measured readings: there is no truth"))
    );
    assert!(!texts.iter().any(|t| t.trim() == "error"), "{texts:?}");
    assert!(!texts.iter().any(|t| t.contains("NaN")));
    let label = Param::Alpha.label();
    let alpha = harness.get_by_role_and_label(Role::Slider, &label);
    assert!(
        alpha.accesskit_node().is_disabled(),
        "the azimuth slider follows the data"
    );
    assert!((harness.state().state.params.alpha - 123.4).abs() < 1e-9);

    harness
        .get_by_role_and_label(Role::Button, "Back to the simulation")
        .click();
    harness.run();
    assert_eq!(harness.state().state.measured, None);
    assert!(
        !harness
            .get_by_role_and_label(Role::Slider, &Param::Alpha.label())
            .accesskit_node()
            .is_disabled()
    );
    let texts = shown(&harness);
    assert!(texts.iter().any(|t| t.trim() == "error"), "{texts:?}");
    // The sliders are the simulation's again, as they were before the station.
    let p = &harness.state().state.params;
    let default = Params::default();
    assert_eq!(
        (p.alpha, p.theta, p.phi, p.dip),
        (default.alpha, default.theta, default.phi, default.dip)
    );
}
