//! The guided tour under egui_kittest: the toolbar opens it at step 1 in that step's state,
//! Next and Back move through the steps, a link opens a step, a teacher's tour file dropped
//! onto the lab replaces it, and a broken one changes nothing.
#![allow(clippy::float_cmp)] // values set from addresses arrive exactly
#![cfg(not(target_arch = "wasm32"))] // the drop reads the file natively

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::analysis::Analysis;
use fluxgate_lab::readout::Reported;
use fluxgate_lab::tour::Tour;
use fluxgate_model::LayoutKey;
use fluxgate_review::conventions::Conditioning;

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
    // Past the last step: the last, and said (it opened the tenth without a word).
    harness.state_mut().apply_query("#tour=99");
    harness.run_steps(3);
    assert_eq!(harness.state().state.tour_step, Some(9));
    let said = notices_said(&harness);
    assert!(
        said.iter()
            .any(|l| l == "step 99 asked, and the tour has 10: its last step shown"),
        "{said:?}"
    );
    // A step then shown as asked (Back, here) makes that old news: the notice goes.
    harness.get_by_label("Back").click();
    harness.run_steps(3);
    assert_eq!(harness.state().state.tour_step, Some(8));
    let said = notices_said(&harness);
    assert!(
        !said.iter().any(|l| l.contains("its last step shown")),
        "{said:?}"
    );
}

/// Every line of the notices shown, in English.
fn notices_said(harness: &Harness<'_, FluxgateLab>) -> Vec<String> {
    harness
        .state()
        .notices()
        .iter()
        .flat_map(|n| n.lines_in(fluxgate_lab::i18n::Lang::En))
        .collect()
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
    let state = harness.state().state.clone();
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
    let state = harness.state().state.clone();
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
        harness.state().state.clone(),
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
            harness.state().state.clone(),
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
    let before = harness.state().state.clone();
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
    let after = harness.state().state.clone();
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

/// The lab at tour step `n` (from 1), and the step's English words.
fn at_step(n: usize) -> (Harness<'static, FluxgateLab>, String) {
    let mut harness = new_harness();
    harness.state_mut().apply_query(&format!("#tour={n}"));
    harness.run_steps(4);
    assert_eq!(harness.state().state.tour_step, Some(n - 1));
    (harness, Tour::default_tour().steps[n - 1].text.en.clone())
}

/// Each method's |error| of `which` at the orientation shown, by method name.
fn errors(h: &mut Harness<'_, FluxgateLab>, which: Reported) -> HashMap<&'static str, f64> {
    let readout = h.state_mut().readout().clone();
    let solutions = readout.solutions.iter();
    solutions
        .map(|s| {
            (
                s.method.name(),
                readout.error_degrees(s, which).map_or(f64::NAN, f64::abs),
            )
        })
        .collect()
}

#[test]
fn steps_1_to_5_show_what_their_words_say() {
    // 1: "every method recovers α, θ, φ and ν exactly".
    let (mut harness, words) = at_step(1);
    assert!(words.contains("every method recovers α, θ, φ and ν exactly"));
    for which in [
        Reported::Azimuth,
        Reported::Zenith,
        Reported::Visir,
        Reported::Dip,
    ] {
        let e = errors(&mut harness, which);
        assert!(
            e.len() == 4 && e.values().all(|e| *e < 1e-9),
            "{which:?}: {e:?}"
        );
    }
    // 2: "Here θ is half turned".
    let (harness, words) = at_step(2);
    assert!(words.contains("Here θ is half turned"));
    harness.get_by_label_contains("30.00° of 60.00°");
    // 3: "g = (−cos φ sin θ, sin φ sin θ, cos θ)", at the step's θ and φ.
    let (mut harness, words) = at_step(3);
    assert!(words.contains("g = (−cos φ sin θ, sin φ sin θ, cos θ)"));
    let p = harness.state().state.params;
    let (t, f) = (p.theta.to_radians(), p.phi.to_radians());
    let g = harness.state_mut().readout().readings.gravity.components();
    let formula = [-f.cos() * t.sin(), f.sin() * t.sin(), t.cos()];
    assert!((g.x - formula[0]).abs() + (g.y - formula[1]).abs() + (g.z - formula[2]).abs() < 1e-12);
    // 4: "F_x reads cos β1 m_x − sin β1 m_z: the orthogonal method is badly wrong, while eq. 7
    // … undoes the tilt exactly ('nominal')".
    let (mut harness, words) = at_step(4);
    assert!(words.contains("F_x reads cos β1 m_x − sin β1 m_z"));
    let p = harness.state().state.params;
    let m = fluxgate_model::forward::field_in_body(&p.orientation(), &p.field()).components();
    let b = p.built.get(LayoutKey::Beta1).to_radians();
    let fx = harness
        .state_mut()
        .readout()
        .readings
        .fluxgates
        .components()
        .x;
    assert!((fx - (b.cos() * m.x - b.sin() * m.z)).abs() < 1e-12, "{fx}");
    let e = errors(&mut harness, Reported::Azimuth);
    assert!(e["nominal"] < 1e-9 && e["orthogonal"] > 5.0, "{e:?}");
    // 5: "the nominal azimuth is now off by more than a degree … The exact method … is exact".
    let (mut harness, words) = at_step(5);
    assert!(words.contains("off by more than a degree"));
    let e = errors(&mut harness, Reported::Azimuth);
    assert!(e["nominal"] > 1.0 && e["exact"] < 1e-9, "{e:?}");
}

#[test]
fn step_7_gives_the_singular_places_own_numbers() {
    let (mut harness, words) = at_step(7);
    assert_eq!(harness.state().state.analysis.shown, Analysis::Readouts);
    let readout = harness.state_mut().readout().clone();
    let m = readout
        .solution(fluxgate_model::Method::Exact)
        .unwrap()
        .field_in_body
        .unwrap();
    let c = Conditioning::at(readout.readings.gravity, m).expect("θ = 0.5° is not vertical");
    let (a, v, t) = (
        c.azimuth_per_gravity,
        c.visir_per_gravity,
        c.toolface_per_error,
    );
    // "moves α by up to A° and φ by up to V° … while α + φ moves by at most T°": the numbers
    // the box under the readouts shows.
    let said = format!("moves α by up to {a:.2}° and φ by up to {v:.2}°");
    assert!(words.contains(&said), "{said} / {words}");
    assert!(
        words.contains(&format!("α + φ moves by at most {t:.3}°")),
        "{t} / {words}"
    );
    // The box's own words (the tour's are shorter).
    harness.get_by_label_contains(&format!(
        "accelerometers moves α by up to {a:.2}° and φ by up to {v:.2}°, growing like 1 / sin θ as \
         θ goes to 0, while α + φ (the magnetic toolface, 75.000°) moves by at most {t:.3}°"
    ));
    // "Set θ to 0 and the tables show α and φ as — while α + φ keeps its value".
    harness.state_mut().apply_query("#theta=0");
    harness.run_steps(3);
    let readout = harness.state_mut().readout().clone();
    for s in &readout.solutions {
        assert!(s.degrees(Reported::Azimuth).is_none() && s.degrees(Reported::Visir).is_none());
        assert!(s.degrees(Reported::ToolfaceMag).is_some(), "{:?}", s.method);
    }
}

#[test]
fn step_8_opens_the_equations_and_its_printed_azimuths_are_the_screens() {
    let (mut harness, words) = at_step(8);
    let analysis = harness.state().state.analysis;
    assert!(analysis.equations_open && analysis.printed, "{analysis:?}");
    for (dip, shown) in [(40.0, "30.790°"), (70.0, "10.314°")] {
        harness.state_mut().apply_query(&format!("#dip={dip}"));
        harness.run_steps(3);
        let p = harness.state().state.params;
        let o = p.orientation();
        let m = fluxgate_model::forward::field_in_body(&o, &p.field());
        let printed = fluxgate_model::printed::azimuth_as_printed(m, o.zenith, o.visir);
        assert_eq!(format!("{:.3}°", printed.full_turn_degrees()), shown);
        assert!(
            words.contains(&format!("ν = {dip:.0}°")) && words.contains(shown),
            "{words}"
        );
        let printed_line = format!("as printed, α = atan2(east, down) = {shown}");
        let line = harness.get_by_label_contains(&printed_line);
        // On the screen: the panel scrolled down to eq. 5 when the step opened the section.
        assert!(line.rect().max.y < 900.0, "{:?}", line.rect());
    }
    // "The corrected α stays at 30°".
    let readout = harness.state_mut().readout().clone();
    let exact = readout.solution(fluxgate_model::Method::Exact).unwrap();
    assert!((exact.degrees(Reported::Azimuth).unwrap() - 30.0).abs() < 1e-9);
}

#[test]
fn steps_9_and_10_show_what_their_words_say() {
    // 9: "a core tilted by β needs a smaller bore. The Housing tab plots the bore against β
    // above the 95th-percentile azimuth error … for your core's length and diameter".
    let (mut harness, words) = at_step(9);
    assert!(words.contains("a core tilted by β needs a smaller bore"));
    assert_eq!(harness.state().state.analysis.shown, Analysis::Housing);
    harness.get_by_role_and_label(Role::SpinButton, "core length L");
    harness.get_by_role_and_label(Role::SpinButton, "diameter d");
    let housing = harness.state().state.housing;
    let core = fluxgate_review::Core::new(housing.length, housing.diameter).expect("a core");
    let bore = |beta: f64| core.fit(beta).expect("fits").inner_diameter;
    assert!(bore(60.0) < bore(30.0) && bore(30.0) < bore(0.0));
    for _ in 0..40 {
        if harness.state().panels.housing.tilt_errors.points.len() == 17 {
            break;
        }
        harness.run_steps(1);
    }
    let p95 = harness.state().panels.housing.tilt_errors.points.clone();
    assert_eq!(p95.len(), 17, "the error curve, every tilt");
    assert!(p95[16][1] > p95[0][1], "what the tilt costs: {p95:?}");
    // 10: "The Budget tab … (MWD-grade by default) … Press Run".
    let (harness, words) = at_step(10);
    assert!(words.contains("MWD-grade by default"));
    assert_eq!(harness.state().state.analysis.shown, Analysis::Budget);
    let tolerance = harness.state().state.budget.tolerance();
    assert_eq!(tolerance, fluxgate_review::Tolerance::mwd_grade());
    harness.get_by_role_and_label(Role::Button, "Run");
}
