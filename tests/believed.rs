//! As built vs as believed in the lab: the section's switch, its sliders, its buttons, and
//! that every readout recovers with the believed layout from the built readings.
#![allow(clippy::float_cmp)] // values set through the UI must arrive exactly

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use fluxgate_lab::readout::Reported;
use fluxgate_lab::{FluxgateLab, Param};
use fluxgate_model::{LayoutKey, Method};

fn new_harness() -> Harness<'static, FluxgateLab> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1440.0, 1400.0))
        .wgpu()
        .build_eframe(|cc| FluxgateLab::new(cc));
    harness.run();
    harness
}

fn exact_alpha_error(harness: &mut Harness<'_, FluxgateLab>) -> f64 {
    let readout = harness.state_mut().readout().clone();
    let exact = readout.solution(Method::Exact).expect("computed");
    readout
        .error_degrees(exact, Reported::Azimuth)
        .expect("defined")
}

#[test]
fn by_default_the_instrument_believes_the_build() {
    let mut harness = new_harness();
    assert!(harness.state().state.params.believed.is_none());
    // No believed sliders until the switch is off; the exact method is exact.
    let label = Param::Believed(LayoutKey::Dbeta1).label();
    assert!(harness.query_by_label(&label).is_none());
    assert!(exact_alpha_error(&mut harness).abs() < 1e-9);
}

#[test]
fn believing_otherwise_shows_sliders_and_costs_accuracy() {
    let mut harness = new_harness();
    harness
        .get_by_role_and_label(Role::CheckBox, "the same as built")
        .click();
    harness.run();
    let params = harness.state().state.params;
    assert_eq!(
        params.believed,
        Some(params.built),
        "starts as a copy of the build"
    );
    for p in Param::BELIEVED {
        assert!(
            harness
                .query_by_role_and_label(Role::Slider, &p.label())
                .is_some(),
            "{p}"
        );
    }
    // The algorithm believes Δβ1 = 0 while the build has 1°: the exact method is now off.
    harness
        .get_by_role_and_label(Role::Slider, &Param::Believed(LayoutKey::Dbeta1).label())
        .set_value_accesskit(0.0);
    harness.run();
    assert_eq!(
        harness
            .state()
            .state
            .params
            .get(Param::Believed(LayoutKey::Dbeta1)),
        0.0
    );
    assert_eq!(
        harness
            .state()
            .state
            .params
            .get(Param::Layout(LayoutKey::Dbeta1)),
        1.0
    );
    let off = exact_alpha_error(&mut harness);
    assert!(off.abs() > 0.01, "{off}");
    // Copy from as built: exact again.
    harness
        .get_by_role_and_label(Role::Button, "Copy from as built")
        .click();
    harness.run();
    assert!(exact_alpha_error(&mut harness).abs() < 1e-9);
}

#[test]
fn believing_the_drawing_makes_exact_and_nominal_agree() {
    let mut harness = new_harness();
    harness
        .get_by_role_and_label(Role::CheckBox, "the same as built")
        .click();
    harness.run();
    harness
        .get_by_role_and_label(Role::Button, "The drawing")
        .click();
    harness.run();
    let believed = harness.state().state.params.believed.expect("set apart");
    assert_eq!(believed.get(LayoutKey::Beta1), 35.0);
    assert_eq!(believed.get(LayoutKey::Dbeta1), 0.0);
    let readout = harness.state_mut().readout().clone();
    let (exact, nominal) = (
        readout.solution(Method::Exact).unwrap(),
        readout.solution(Method::Nominal).unwrap(),
    );
    for which in Reported::ALL {
        let (e, n) = (
            exact.degrees(which).unwrap(),
            nominal.degrees(which).unwrap(),
        );
        assert!((e - n).abs() < 1e-9, "{which:?}: exact {e} vs nominal {n}");
    }
    // And back to believing the build.
    harness
        .get_by_role_and_label(Role::CheckBox, "the same as built")
        .click();
    harness.run();
    assert!(harness.state().state.params.believed.is_none());
}

#[test]
fn the_address_carries_the_believed_layout_and_old_links_believe_the_build() {
    let mut harness = new_harness();
    harness
        .state_mut()
        .apply_query("#alpha=50&cal_dbeta1=0.25&cal_lambda=-1");
    harness.run();
    let params = harness.state().state.params;
    let believed = params.believed.expect("cal_ keys set it apart");
    assert_eq!(believed.get(LayoutKey::Dbeta1), 0.25);
    assert_eq!(believed.get(LayoutKey::Lambda), -1.0);
    assert_eq!(
        believed.get(LayoutKey::Beta1),
        params.built.get(LayoutKey::Beta1)
    );
    assert!(params.to_query().contains("cal_dbeta1=0.25"));
    let mut old = new_harness();
    old.state_mut().apply_query("#alpha=50&beta1=20");
    old.run();
    assert!(old.state().state.params.believed.is_none());
    harness.state_mut().apply_query("#cal_beta1=80");
    harness.run();
    assert!(
        harness
            .query_by_label_contains("`cal_beta1` = 80° is outside its range")
            .is_some()
    );
}

#[test]
fn presets_set_the_sliders_and_the_belief() {
    let mut harness = new_harness();
    harness
        .get_by_role_and_label(Role::Button, "Presets")
        .click();
    harness.run();
    harness
        .get_by_role_and_label(Role::Button, "Believed = drawing")
        .click();
    harness.run();
    let params = harness.state().state.params;
    let believed = params.believed.expect("the drawing is believed");
    assert_eq!(believed.get(LayoutKey::Dbeta1), 0.0);
    assert_eq!(params.built.get(LayoutKey::Dbeta1), 0.3);
    assert!(
        exact_alpha_error(&mut harness).abs() > 0.01,
        "the build's deviations now cost"
    );
    // The slider shows the preset's value.
    let label = Param::Layout(LayoutKey::Dbeta1).label();
    let shown = harness
        .get_by_role_and_label(Role::Slider, &label)
        .accesskit_node()
        .numeric_value();
    assert_eq!(shown, Some(0.3));
    harness
        .get_by_role_and_label(Role::Button, "Presets")
        .click();
    harness.run();
    harness
        .get_by_role_and_label(Role::Button, "Classic orthogonal")
        .click();
    harness.run();
    let readout = harness.state_mut().readout().clone();
    let orthogonal = readout.solution(Method::Orthogonal).unwrap();
    let e = readout
        .error_degrees(orthogonal, Reported::Azimuth)
        .unwrap();
    assert!(
        e.abs() < 1e-9,
        "the classic sensor needs no correction: {e}"
    );
    for preset in fluxgate_lab::presets::PRESETS {
        let mut p = preset.params;
        assert!(
            p.apply_query(&p.to_query()).is_empty(),
            "{}: every value in range",
            preset.name
        );
    }
}
