//! The guided tour under egui_kittest: the toolbar opens it at step 1 in that step's state,
//! Next and Back move through the steps, a link opens a step, a teacher's tour file dropped
//! onto the lab replaces it, and a broken one changes nothing.
#![allow(clippy::float_cmp)] // values set from addresses arrive exactly
#![cfg(not(target_arch = "wasm32"))] // the drop reads the file natively

use std::path::{Path, PathBuf};
use std::sync::Arc;

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::analysis::Analysis;
use fluxgate_lab::tour::Tour;
use fluxgate_model::LayoutKey;

#[derive(Debug)]
struct Dropped(PathBuf, String);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.0
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        Ok(self.1.clone().into_bytes())
    }
}

fn new_harness() -> Harness<'static, FluxgateLab> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1440.0, 900.0))
        .wgpu()
        .build_eframe(|cc| FluxgateLab::new(cc));
    harness.run_steps(2);
    harness
}

#[test]
fn the_tour_steps_through_its_states() {
    let mut harness = new_harness();
    let tour = Tour::default_tour();
    harness.get_by_role_and_label(Role::Button, "Tour").click();
    harness.run_steps(3);
    assert_eq!(harness.state().state.tour_step, Some(0));
    harness.get_by_label(&tour.steps[0].title.en);
    assert_eq!(
        harness.state().state.params.built.get(LayoutKey::Beta1),
        0.0,
        "orthogonal"
    );
    harness.get_by_label("Next").click();
    harness.run_steps(3);
    assert_eq!(harness.state().state.tour_step, Some(1));
    harness.get_by_label(&tour.steps[1].title.en);
    assert_eq!(harness.state().state.analysis.shown, Analysis::Rotations);
    assert_eq!(harness.state().state.walk, Some(1.5));
    harness.get_by_label("Back").click();
    harness.run_steps(3);
    assert_eq!(harness.state().state.walk, None, "step 1's state again");
    harness.get_by_label("step 1 of 10");
    // A link to step 4.
    harness.state_mut().apply_query("#tour=4");
    harness.run_steps(3);
    harness.get_by_label(&tour.steps[3].title.en);
    let params = harness.state().state.params;
    assert_eq!(
        (
            params.built.get(LayoutKey::Beta1),
            params.built.get(LayoutKey::Dbeta1)
        ),
        (35.0, 0.0)
    );
    harness.state_mut().apply_query("#tour=off");
    harness.run_steps(3);
    assert!(
        harness.query_by_label(&tour.steps[3].title.en).is_none(),
        "closed"
    );
    harness.state_mut().apply_query("#tour=0");
    harness.run_steps(2);
    assert!(
        harness.state().notices()[0].lines_in(fluxgate_lab::i18n::Lang::En)[0]
            .contains("a step of the tour from 1")
    );
}

#[test]
fn the_calibration_tour_opens_the_calibration_tab_with_a_build_to_find() {
    let mut harness = new_harness();
    let file = include_str!("../tour/calibration.json");
    harness.input_mut().dropped_files.push(Arc::new(Dropped(
        "/tmp/calibration.json".into(),
        file.to_owned(),
    )));
    harness.run_steps(4);
    let tour = harness.state().panels.tour.tour.clone();
    assert_eq!(
        (tour.title.en.as_str(), tour.steps.len()),
        ("Calibration", 2)
    );
    harness.get_by_label(&tour.steps[0].title.en);
    let state = harness.state().state;
    assert_eq!(state.analysis.shown, Analysis::Calibration);
    assert_eq!(
        state
            .params
            .built
            .channel(fluxgate_model::ChannelKey::BiasX),
        0.004
    );
    let believed = state.params.believed.expect("the drawing");
    assert!(believed.ideal_channels() && believed.get(LayoutKey::Dbeta1) == 0.0);
    harness.get_by_label("Next").click();
    harness.run_steps(3);
    let state = harness.state().state;
    assert!(state.calibration.field && state.calibration.stations == 120);
}

#[test]
fn a_teachers_tour_file_replaces_the_tour_and_a_broken_one_changes_nothing() {
    let mut harness = new_harness();
    let file = r#"{"title": "Poles", "steps": [
        {"title": "At the pole", "address": "dip=90&analysis=readouts", "text": "No horizontal field: no azimuth."},
        {"title": "Nearly there", "address": "dip=89", "text": "A degree from the pole."}]}"#;
    harness
        .input_mut()
        .dropped_files
        .push(Arc::new(Dropped("/tmp/poles.json".into(), file.to_owned())));
    harness.run_steps(4);
    assert_eq!(harness.state().panels.tour.tour.title.en, "Poles");
    harness.get_by_label("At the pole");
    assert_eq!(harness.state().state.params.dip, 90.0);
    let before = (
        harness.state().state,
        harness.state().panels.tour.tour.clone(),
    );
    let broken = r#"{"steps": [{"title": "x", "address": "dip=100", "text": "y"}]}"#;
    harness
        .input_mut()
        .dropped_files
        .push(Arc::new(Dropped("/tmp/bad.json".into(), broken.to_owned())));
    harness.run_steps(4);
    assert_eq!(
        (
            harness.state().state,
            harness.state().panels.tour.tour.clone()
        ),
        before
    );
    let notice = &harness.state().notices()[0];
    assert!(
        notice.lines_in(fluxgate_lab::i18n::Lang::En)[0].contains("step 1's address"),
        "{:?}",
        notice.lines
    );
}

#[test]
fn closing_the_tour_brings_back_the_users_layouts() {
    let mut harness = new_harness();
    // The user's own work: a tilted build, a believed layout of its own, the map.
    harness
        .state_mut()
        .apply_query("#beta1=20&beta2=25&cal_beta1=35&analysis=map&lang=en");
    harness.run_steps(2);
    let before = harness.state().state;
    assert_eq!(before.params.built.get(LayoutKey::Beta1), 20.0);
    harness.get_by_role_and_label(Role::Button, "Tour").click();
    harness.run_steps(3);
    assert_eq!(
        harness.state().state.params.built.get(LayoutKey::Beta1),
        0.0,
        "the tour's first step: the orthogonal sensor"
    );
    harness.get_by_label_contains("closing the tour brings back");
    harness.get_by_label("Next").click();
    harness.run_steps(3);
    // Closed from the toolbar: the user's state again, the theme chosen meanwhile kept.
    harness.state_mut().state.appearance.lecture = true;
    harness.get_by_role_and_label(Role::Button, "Tour").click();
    harness.run_steps(3);
    let after = harness.state().state;
    assert_eq!(after.params, before.params);
    assert_eq!(after.analysis, before.analysis);
    assert_eq!(after.tour_step, None);
    assert!(after.appearance.lecture, "the appearance is as it is now");
    // Closed by a link, the same; and a reset during the tour is not undone by closing it.
    harness.state_mut().apply_query("#tour=3");
    harness.run_steps(3);
    harness.state_mut().apply_query("#tour=off");
    harness.run_steps(3);
    assert_eq!(harness.state().state.params, before.params);
    harness.state_mut().apply_query("#tour=2");
    harness.run_steps(3);
    harness.state_mut().reset_everything();
    harness.run_steps(3);
    assert_eq!(
        harness.state().state.params,
        fluxgate_lab::Params::default()
    );
}

/// The worst |α error| of each method on the sweep the lab shows, by method name.
fn sweep_worst(harness: &Harness<'_, FluxgateLab>) -> std::collections::HashMap<&'static str, f64> {
    let (_, curves) = harness
        .state()
        .panels
        .sweep
        .last
        .clone()
        .expect("the sweep is shown");
    curves
        .iter()
        .map(|c| (c.method.name(), c.worst.unwrap_or(f64::NAN)))
        .collect()
}

#[test]
fn step_6_shows_what_its_words_say() {
    let mut harness = new_harness();
    harness.state_mut().apply_query("#tour=6");
    harness.run_steps(4);
    assert_eq!(harness.state().state.analysis.shown, Analysis::Sweep);
    let at_60 = sweep_worst(&harness);
    let words = &Tour::default_tour().steps[5].text.en;
    assert!(
        words.contains("about 0.9°") && words.contains("about 3.6°"),
        "{words}"
    );
    // "the exact one is flat at zero"
    assert!(at_60["exact"] < 1e-9, "{at_60:?}");
    // "eq. 10 leaves about 0.9° … the nominal method about 3.6°": the words' numbers, to the
    // first decimal, and the plot scaled so that both can be read.
    assert!((at_60["paper"] - 0.9).abs() < 0.05, "{at_60:?}");
    assert!((at_60["nominal"] - 3.6).abs() < 0.1, "{at_60:?}");
    let [lo, hi] = harness.state().panels.sweep.y_range.expect("drawn");
    assert!(hi - lo < 10.0, "the curves fill the plot: {lo}..{hi}");
    // "Set β1 and β2 back towards 0 and watch eq. 10's curve shrink"
    harness.state_mut().apply_query("#beta1=10&beta2=10");
    harness.run_steps(3);
    let at_10 = sweep_worst(&harness);
    assert!(
        at_10["paper"] < at_60["paper"] / 3.0,
        "{at_10:?} against {at_60:?}"
    );
}

#[test]
fn next_stays_under_the_pointer_from_step_to_step() {
    let mut harness = new_harness();
    harness.get_by_role_and_label(Role::Button, "Tour").click();
    harness.run_steps(3);
    let next = |h: &Harness<'_, FluxgateLab>| h.get_by_role_and_label(Role::Button, "Next").rect();
    let first = next(&harness);
    for step in 2..=5 {
        harness.get_by_role_and_label(Role::Button, "Next").click();
        harness.run_steps(4);
        let at = next(&harness);
        assert!(
            (at.center() - first.center()).length() < 1.0,
            "step {step}: Next at {at:?}, was at {first:?}"
        );
    }
}
