//! The walk through the rotations under egui_kittest: the tab's buttons and slider move it,
//! it plays and stops at Rb, its numbers are the model's, the address opens it at a position
//! and refuses a bad one, and the 3D view shows the frame in flight (snapshot).
#![allow(clippy::float_cmp)] // positions are set exactly

use eframe::egui::{self, accesskit::Role};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::{Harness, SnapshotOptions};
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::analysis::Analysis;

fn new_harness(query: &str) -> Harness<'static, FluxgateLab> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1440.0, 900.0))
        .wgpu()
        .build_eframe(|cc| FluxgateLab::new(cc));
    harness.run_steps(2);
    harness.state_mut().apply_query(query);
    harness.run_steps(3);
    harness
}

fn walk(harness: &Harness<'_, FluxgateLab>) -> Option<f64> {
    harness.state().state.walk
}

#[test]
fn the_switch_and_the_buttons_step_through_the_turns() {
    let mut harness = new_harness("#analysis=rotations");
    assert_eq!(harness.state().state.analysis.shown, Analysis::Rotations);
    assert_eq!(walk(&harness), None, "off until switched on");
    harness
        .get_by_role_and_label(
            Role::CheckBox,
            "Step through the rotations, R0 to Rb (eq. 1)",
        )
        .click();
    harness.run_steps(2);
    assert_eq!(walk(&harness), Some(0.0));
    harness.get_by_label_contains("R0: nothing turned yet.");
    for (button, expected) in [
        ("turn >", 1.0),
        ("turn >", 2.0),
        ("< turn", 1.0),
        ("Rb >|", 3.0),
        ("turn >", 3.0),
        ("|< R0", 0.0),
        ("< turn", 0.0),
    ] {
        harness.get_by_role_and_label(Role::Button, button).click();
        harness.run_steps(2);
        assert_eq!(walk(&harness), Some(expected), "after {button}");
    }
    harness.state_mut().apply_query("#walk=1");
    harness.run_steps(2);
    harness.get_by_label_contains("α = 30.00° turned about z0.");
}

#[test]
fn a_turn_in_flight_shows_the_models_numbers_and_the_frame() {
    let mut harness = new_harness("#analysis=rotations&walk=1.5");
    assert_eq!(walk(&harness), Some(1.5));
    // θ = 60° by default: half of it about y1.
    harness.get_by_label_contains("Turning θ about y1: 30.00° of 60.00°.");
    let params = harness.state().state.params;
    let w = params.orientation().walk(1.5).expect("in range");
    for row in 0..3 {
        for c in w.frame_from_reference.matrix().row(row).to_array() {
            harness
                .get_all_by_label(&format!("{c:+.6}"))
                .next()
                .unwrap_or_else(|| panic!("the running product's {c:+.6} is shown"));
        }
    }
    let g = w.gravity().components();
    harness
        .get_all_by_label(&format!("{:+.6}", g.x))
        .next()
        .expect("G's x in the frame");
    harness.snapshot_options(
        "walk_theta_half",
        &SnapshotOptions::new()
            .threshold(2.0)
            .max_failed_pixels(2000),
    );
}

#[test]
fn at_rb_g_and_m_are_the_readings_of_eq_2_and_eq_3() {
    let mut harness = new_harness("#analysis=rotations&walk=3");
    harness.get_by_label_contains("At Rb these are g (eq. 2) and m (eq. 3)");
    let readout = harness.state_mut().readout().clone();
    let g = readout.readings.gravity.components();
    for c in g.to_array() {
        harness
            .get_all_by_label(&format!("{c:+.6}"))
            .next()
            .unwrap_or_else(|| panic!("g's {c:+.6} is shown"));
    }
}

#[test]
fn playing_moves_on_and_stops_at_rb() {
    let mut harness = new_harness("#analysis=rotations&walk=2");
    harness.get_by_role_and_label(Role::Button, "Play").click();
    harness.run_steps(1);
    assert!(harness.state().panels.rotations.player.playing);
    harness.run_steps(1);
    let moved = walk(&harness).expect("on");
    assert!(
        harness.state().panels.rotations.player.playing,
        "at {moved}"
    );
    assert!(moved > 2.0 && moved < 3.0, "{moved}");
    harness.get_by_role_and_label(Role::Button, "Pause");
    harness.run_steps(80);
    assert_eq!(walk(&harness), Some(3.0), "stopped at Rb");
    assert!(!harness.state().panels.rotations.player.playing);
    // Play from Rb starts again at R0.
    harness.get_by_role_and_label(Role::Button, "Play").click();
    harness.run_steps(1);
    assert!(walk(&harness).expect("on") < 0.5);
}

#[test]
fn a_bad_walk_is_named_and_changes_nothing() {
    let mut harness = new_harness("#analysis=rotations&walk=2");
    for bad in ["walk=4", "walk=-0.5", "walk=half", "walk=NaN"] {
        harness.state_mut().apply_query(bad);
        harness.run_steps(2);
        assert_eq!(walk(&harness), Some(2.0), "{bad}");
        let message = harness.state().notices()[0]
            .lines_in(fluxgate_lab::i18n::Lang::En)
            .join(" ");
        assert!(
            message.contains("`walk`") && message.contains("from 0 (R0) to 3 (Rb)"),
            "{bad}: {message}"
        );
    }
    harness.state_mut().apply_query("walk=off");
    harness.run_steps(2);
    assert_eq!(walk(&harness), None);
    assert!(!fluxgate_lab::address::to_query(&harness.state().state).contains("walk"));
}

/// Clicks the analysis tab titled `title` (the one in the analysis panel).
fn tab(harness: &mut Harness<'_, FluxgateLab>, title: &str) {
    let panel = harness.state().layout.readouts.expect("shown");
    harness
        .get_all_by_role_and_label(Role::Button, title)
        .find(|b| panel.contains_rect(b.rect()))
        .unwrap_or_else(|| panic!("the {title} tab"))
        .click();
    harness.run_steps(3);
}

#[test]
fn leaving_the_tab_mid_turn_the_view_shows_the_full_orientation_as_the_tables_do() {
    let mut harness = new_harness("#analysis=rotations&walk=0.5");
    harness.get_by_role_and_label(Role::Button, "Play").click();
    harness.run_steps(2);
    let mid = walk(&harness).expect("on");
    assert!(mid > 0.5 && mid < 3.0, "{mid}");
    assert_eq!(
        harness.state().panels.view.walk,
        Some(mid),
        "the view follows"
    );
    let texts = |h: &Harness<'_, FluxgateLab>| -> Vec<String> {
        h.state()
            .panels
            .view
            .labels
            .iter()
            .map(|l| l.text.clone())
            .collect()
    };
    assert!(
        texts(&harness).contains(&"x'".to_owned()),
        "{:?}",
        texts(&harness)
    );
    tab(&mut harness, "Readouts");
    let paused = walk(&harness).expect("kept");
    harness.run_steps(3);
    let app = harness.state();
    assert_eq!(
        app.panels.view.walk, None,
        "the full orientation, as the tables"
    );
    assert!(!app.panels.rotations.player.playing, "the player paused");
    assert_eq!(
        walk(&harness),
        Some(paused),
        "where it was, for coming back"
    );
    let shown = texts(&harness);
    assert!(
        !shown.contains(&"x'".to_owned())
            && ["F_x", "F_y", "F_z"]
                .iter()
                .any(|f| shown.contains(&(*f).to_owned())),
        "the body and its fluxgates, not a frame in flight: {shown:?}"
    );
    tab(&mut harness, "Rotations");
    assert_eq!(
        harness.state().panels.view.walk,
        Some(paused),
        "the walk again"
    );
}
