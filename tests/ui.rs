//! Native UI tests: the whole app under egui_kittest, rendered by wgpu (Mesa lavapipe here),
//! widgets found by their accessibility role and label.
#![allow(clippy::float_cmp)] // values set through the UI must arrive exactly

use eframe::egui::accesskit::Role;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use egui_kittest::{Harness, SnapshotOptions};
use fluxgate_lab::{FluxgateLab, Param, Params};
use fluxgate_review::layout_file::LayoutValues;

fn harness() -> Harness<'static, FluxgateLab> {
    let mut harness = Harness::builder()
        .with_size(eframe::egui::vec2(1440.0, 900.0))
        .wgpu()
        .build_eframe(|cc| FluxgateLab::new(cc));
    harness.run();
    harness
}

#[test]
fn every_angle_has_a_slider() {
    let harness = harness();
    for param in Param::ALL {
        let label = param.label();
        let slider = harness.get_by_role_and_label(Role::Slider, &label);
        let shown: f64 = slider
            .accesskit_node()
            .numeric_value()
            .expect("a slider has a value");
        assert_eq!(shown, Params::default().get(param), "{param}");
    }
}

#[test]
fn moving_alpha_changes_the_shown_azimuth() {
    let mut harness = harness();
    let shown = |h: &Harness<'_, FluxgateLab>| h.query_all_by_label("123.450°").count();
    assert_eq!(shown(&harness), 0);

    harness
        .get_by_role_and_label(Role::Slider, &Param::Alpha.label())
        .set_value_accesskit(123.45);
    harness.run();

    assert_eq!(harness.state().state.params.alpha, 123.45);
    // The true α and the exact method's α (the others depend on the deviations).
    assert!(shown(&harness) >= 2, "the new azimuth is on screen");
    let readout = harness.state_mut().readout().clone();
    let exact = readout
        .solution(fluxgate_model::Method::Exact)
        .and_then(|s| s.degrees(fluxgate_lab::readout::Reported::Azimuth))
        .expect("defined");
    assert!((exact - 123.45).abs() < 1e-9);
}

#[test]
fn a_degenerate_layout_explains_itself() {
    let mut harness = harness();
    {
        // Past the sliders' range on purpose: F_x turned onto −z_b, parallel to F_z.
        let params = &mut harness.state_mut().state.params;
        *params = Params {
            built: LayoutValues::angles([90.0, 35.0, 0.0, -0.5, 0.0, -0.3, 0.0, 0.0]),
            ..Params::default()
        };
    }
    harness.run();
    let message = harness.get_by_label_contains("exact: degenerate layout");
    let node = message.accesskit_node();
    let text = node.label().or_else(|| node.value()).unwrap_or_default();
    assert!(
        text.contains("F_x and F_z"),
        "names the parallel axes: {text}"
    );
    assert!(harness.query_by_label_contains("NaN").is_none());
}

#[test]
fn a_vertical_tool_explains_the_undefined_azimuth() {
    let mut harness = harness();
    harness
        .get_by_role_and_label(Role::Slider, &Param::Theta.label())
        .set_value_accesskit(0.0);
    harness.run();
    assert!(
        harness
            .query_by_label_contains("exact: the tool is vertical")
            .is_some()
    );
    assert!(harness.query_by_label_contains("NaN").is_none());
}

#[test]
fn a_bad_address_is_named_and_the_rest_applied() {
    let mut harness = harness();
    harness
        .state_mut()
        .apply_query("#alpha=12.5&bogus=1&theta=oops");
    harness.run();
    assert_eq!(harness.state().state.params.alpha, 12.5);
    assert!(
        harness
            .query_by_label_contains("unknown key `bogus`")
            .is_some()
    );
    assert!(
        harness
            .query_by_label_contains("`theta`: `oops` is not a number")
            .is_some()
    );
}

#[test]
fn the_3d_view_renders() {
    let mut harness = harness();
    let image = harness.render().expect("renders");
    // The middle of the window is the 3D view: not one flat colour.
    let (w, h) = image.dimensions();
    let mut colours = std::collections::HashSet::new();
    for y in (h / 4..3 * h / 4).step_by(7) {
        for x in (w * 2 / 5..w * 3 / 5).step_by(7) {
            colours.insert(image.get_pixel(x, y).0);
        }
    }
    assert!(
        colours.len() > 30,
        "only {} colours in the view",
        colours.len()
    );
    harness.snapshot_options(
        "fluxgate_lab",
        &SnapshotOptions::new()
            .threshold(2.0)
            .max_failed_pixels(2000),
    );
}

#[test]
fn the_view_buttons_move_the_camera() {
    let mut harness = harness();
    let default = harness.state().state.camera;
    harness
        .get_by_role_and_label(Role::Button, "Along z_b")
        .click();
    harness.run();
    let along = harness.state().state.camera;
    assert_ne!(along, default);
    // Looking along z_b: the eye lies on the tool's axis, behind its top end.
    let params = harness.state().state.params;
    let readout = fluxgate_lab::readout::Readout::compute(&params);
    let scene = fluxgate_lab::scene::Scene::build(&params, &readout.readings);
    let eye = along.eye().normalize();
    assert!(
        eye.dot(-scene.tool_axis) > 0.999,
        "eye {eye} axis {}",
        scene.tool_axis
    );

    harness
        .get_by_role_and_label(Role::Button, "Reset view")
        .click();
    harness.run();
    assert_eq!(harness.state().state.camera, default);
}
