//! Panels keep their width unless the user drags it (issue 17, item 3) under egui_kittest:
//! ticking the Rotations switch, switching tabs and switching the language en → ru → en move
//! no panel edge, no button and no slider.
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)
#![allow(clippy::float_cmp)] // rectangles must come back exactly

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::analysis::Analysis;
use fluxgate_lab::arrangement::LayoutRects;
use fluxgate_lab::i18n::Lang;
use fluxgate_lab::{FluxgateLab, Param};

mod support;

fn lab(address: &str) -> Harness<'static, FluxgateLab> {
    let mut harness = support::lab_at(address, egui::vec2(1440.0, 900.0));
    harness.run();
    harness
}

/// Where a button labelled `label` is.
fn button(harness: &Harness<'_, FluxgateLab>, label: &str) -> egui::Rect {
    harness.get_by_role_and_label(Role::Button, label).rect()
}

/// Where the sliders are.
fn sliders(harness: &Harness<'_, FluxgateLab>) -> Vec<(Param, egui::Rect)> {
    harness.state().panels.controls.slider_rects.clone()
}

fn layout(harness: &Harness<'_, FluxgateLab>) -> LayoutRects {
    harness.state().layout
}

#[test]
fn ticking_the_walk_switch_moves_neither_the_panel_nor_its_buttons() {
    let mut harness = lab("#analysis=rotations");
    let before = layout(&harness);
    harness
        .get_by_role_and_label(
            Role::CheckBox,
            "Step through the rotations, R0 to Rb (eq. 1)",
        )
        .click();
    // The first frame with the walk's buttons, and where they are once everything settled.
    harness.run_steps(1);
    let play = button(&harness, "Play");
    let back = button(&harness, "< turn");
    harness.run();
    assert_eq!(button(&harness, "Play"), play, "Play stays put");
    assert_eq!(button(&harness, "< turn"), back, "< turn stays put");
    let after = layout(&harness);
    assert_eq!(after.readouts, before.readouts, "the analysis panel");
    assert_eq!(after.view, before.view, "the 3D view");
    assert_eq!(after.controls, before.controls, "the angles panel");
}

#[test]
fn switching_tabs_moves_no_panel_edge() {
    let mut harness = lab("#walk=1.5");
    let before = layout(&harness);
    let alpha = sliders(&harness);
    for tab in Analysis::ALL.into_iter().chain([Analysis::Readouts]) {
        let panel = before.readouts.expect("shown");
        harness
            .get_all_by_role_and_label(Role::Button, tab.title())
            .find(|b| panel.contains_rect(b.rect()))
            .unwrap_or_else(|| panic!("the {tab:?} tab"))
            .click();
        // The map refines and the budget runs over several frames.
        harness.run_steps(6);
        assert_eq!(harness.state().state.analysis.shown, tab);
        let now = layout(&harness);
        assert_eq!(
            now.readouts, before.readouts,
            "the analysis panel on {tab:?}"
        );
        assert_eq!(now.controls, before.controls, "the angles panel on {tab:?}");
        assert_eq!(now.view, before.view, "the 3D view on {tab:?}");
        assert_eq!(sliders(&harness), alpha, "the sliders on {tab:?}");
    }
}

#[test]
fn english_russian_and_back_leaves_every_panel_as_it_was() {
    let mut harness = lab("");
    let before = layout(&harness);
    let english = sliders(&harness);
    harness
        .get_by_role_and_label(Role::Button, Lang::Ru.endonym())
        .click();
    harness.run();
    assert_eq!(harness.state().lang(), Lang::Ru);
    let russian = layout(&harness);
    assert_eq!(
        russian.controls, before.controls,
        "the angles panel in Russian"
    );
    assert_eq!(
        russian.readouts, before.readouts,
        "the analysis panel in Russian"
    );
    // The view's row of camera presets may wrap in Russian; its sides stay.
    assert_eq!(
        russian.view.x_range(),
        before.view.x_range(),
        "the 3D view in Russian"
    );
    harness
        .get_by_role_and_label(Role::Button, Lang::En.endonym())
        .click();
    harness.run();
    assert_eq!(harness.state().lang(), Lang::En);
    let after = layout(&harness);
    assert_eq!(after, before, "every panel back where it was");
    assert_eq!(sliders(&harness), english, "every slider back where it was");
    // And the view's labels are all there again (x0 north was cut off on the left).
    let labels = &harness.state().panels.view.labels;
    assert!(labels.iter().any(|l| l.text == "x0 north"), "{labels:?}");
}
