//! The equations with today's numbers under egui_kittest: each result is the readouts' (the
//! model's) number, *as printed* shows the printed eq. 3 m_y and eq. 5 α with their errors and
//! the printed α moving with ν, and hovering a readout lights its equation.

use eframe::egui;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use egui_kittest::{Harness, SnapshotOptions};
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::panels::equations::Equation;
use fluxgate_model::{Method, eq5_sums, forward, printed};

fn n(x: f64) -> String {
    format!("{x:+.6}")
}

fn new_harness(query: &str) -> Harness<'static, FluxgateLab> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1440.0, 1600.0))
        .wgpu()
        .build_eframe(|cc| FluxgateLab::new(cc));
    harness.run_steps(2);
    harness.state_mut().apply_query(query);
    harness.run_steps(2);
    harness
        .get_by_label("The equations, with today's numbers")
        .click();
    harness.run_steps(3);
    harness
}

#[test]
fn every_result_is_the_readouts_number() {
    let mut harness = new_harness("#alpha=30");
    let readout = harness.state_mut().readout().clone();
    let g = readout.readings.gravity.components();
    harness.get_by_label(&format!("g = ({}, {}, {})", n(g.x), n(g.y), n(g.z)));
    let f = readout.readings.fluxgates.components();
    harness.get_by_label(&format!("F = K m = ({}, {}, {})", n(f.x), n(f.y), n(f.z)));
    let params = harness.state().state.params;
    let m = forward::field_in_body(&params.orientation(), &params.field()).components();
    harness.get_by_label(&format!("m = ({}, {}, {})", n(m.x), n(m.y), n(m.z)));
    let exact = readout.solution(Method::Exact).expect("computed");
    let m_hat = exact.field_in_body.expect("exact works");
    let c = m_hat.components();
    harness.get_by_label(&format!("m = P F = ({}, {}, {})", n(c.x), n(c.y), n(c.z)));
    let angles = exact.angles;
    let [north, east, down] = eq5_sums(m_hat, angles.zenith.unwrap(), angles.visir.unwrap());
    harness.get_by_label(&format!(
        "north = {}, east = {}, down = {}",
        n(north),
        n(east),
        n(down)
    ));
    let alpha = angles.azimuth.unwrap().full_turn_degrees();
    harness.get_by_label(&format!("α = atan2(east, north) = {alpha:.3}°"));
    // Another method, its own matrix.
    // The method selector is drawn after the readouts' own "paper" row.
    harness
        .get_all_by_label("paper")
        .last()
        .expect("the selector")
        .click();
    harness.run_steps(2);
    harness.get_by_label_contains("eq. 10  the paper's refined recovery");
}

#[test]
fn as_printed_shows_the_misprints_and_the_printed_azimuth_moves_with_the_dip() {
    let mut harness = new_harness("#printed=1&dip=40");
    let params = harness.state().state.params;
    let (o, field) = (params.orientation(), params.field());
    let printed_y = printed::field_y_in_body_as_printed(&o, &field);
    harness.get_by_label_contains(&format!(
        "as printed (… − sin φ sin α): m_y = {}",
        n(printed_y)
    ));
    let printed_at = |harness: &Harness<'_, FluxgateLab>| {
        harness
            .get_by_label_contains("as printed, α = atan2(east, down)")
            .accesskit_node()
            .value()
            .unwrap_or_default()
    };
    let at_40 = printed_at(&harness);
    let corrected_40 = harness
        .get_by_label_contains("α = atan2(east, north) =")
        .accesskit_node()
        .value();
    harness.state_mut().apply_query("dip=75");
    harness.run_steps(3);
    let at_75 = printed_at(&harness);
    let corrected_75 = harness
        .get_by_label_contains("α = atan2(east, north) =")
        .accesskit_node()
        .value();
    assert_ne!(at_40, at_75, "the printed α depends on the dip");
    assert_eq!(corrected_40, corrected_75, "the corrected α does not");
    harness.snapshot_options(
        "equations_printed",
        &SnapshotOptions::new()
            .threshold(2.0)
            .max_failed_pixels(2000),
    );
}

#[test]
fn hovering_a_readout_lights_its_equation() {
    let mut harness = new_harness("#alpha=30");
    let readout = harness.state_mut().readout().clone();
    let g = readout.readings.gravity.components();
    let shown = fluxgate_lab::format::number(g.x);
    harness
        .get_all_by_label(&shown)
        .next()
        .expect("g_x shown")
        .hover();
    harness.run_steps(2);
    assert_eq!(
        harness.state().panels.readouts.lit_equation,
        Some(Equation::Gravity)
    );
    let f = readout.readings.fluxgates.components();
    harness
        .get_all_by_label(&fluxgate_lab::format::number(f.y))
        .next()
        .expect("F_y")
        .hover();
    harness.run_steps(2);
    assert_eq!(
        harness.state().panels.readouts.lit_equation,
        Some(Equation::Readings)
    );
}

#[test]
fn with_biases_and_scales_the_equations_show_each_channel_step() {
    let channels = "bias_x=0.01&scale_y=1.002&gbias_z=0.003&gscale_x=0.999";
    let believed = "cal_beta1=35&cal_beta2=35&cal_dbeta1=1&cal_dbeta2=-0.5&cal_delta_x=0.5\
                    &cal_delta_y=-0.3&cal_lambda=0.2&cal_epsilon=0.4&cal_bias_x=0.01\
                    &cal_scale_y=1.002&cal_gbias_z=0.003&cal_gscale_x=0.999";
    let mut harness = new_harness(&format!("#alpha=30&{channels}&{believed}"));
    assert!(
        harness.state().notices().is_empty(),
        "{:?}",
        harness.state().notices()
    );
    let params = harness.state().state.params;
    let readout = harness.state_mut().readout().clone();
    let o = params.orientation();
    // Forward: the ideal g and K m, then what the channels as built read.
    let g = forward::gravity_in_body(&o).components();
    harness.get_by_label(&format!("g = ({}, {}, {})", n(g.x), n(g.y), n(g.z)));
    let read = readout.readings.gravity.components();
    harness.get_by_label_contains(&format!(
        "read: diag(s_g) g + b_g = ({}, {}, {})",
        n(read.x),
        n(read.y),
        n(read.z)
    ));
    let f = readout.readings.fluxgates.components();
    harness.get_by_label_contains(&format!(
        "read: F = diag(s) K m + b = ({}, {}, {})",
        n(f.x),
        n(f.y),
        n(f.z)
    ));
    // Inverse: the believed channels undone, then P, then eq. 4 on the undone g.
    let undone = params.believed_layout().channels.undo_fluxgates(f);
    harness.get_by_label_contains(&format!(
        "F′ = (F − b) / s = ({}, {}, {})",
        n(undone.x),
        n(undone.y),
        n(undone.z)
    ));
    let exact = readout.solution(Method::Exact).expect("computed");
    let m = exact.field_in_body.expect("exact works").components();
    harness.get_by_label(&format!("m = P F′ = ({}, {}, {})", n(m.x), n(m.y), n(m.z)));
    let g_undone = params.believed_layout().channels.undo_gravity(read);
    harness.get_by_label_contains(&format!(
        "g = (read − b_g) / s_g = ({}, {}, {})",
        n(g_undone.x),
        n(g_undone.y),
        n(g_undone.z)
    ));
    // Believed exactly: the exact method recovers the truth, channels and all.
    let alpha = exact.angles.azimuth.unwrap().full_turn_degrees();
    assert!((alpha - 30.0).abs() < 1e-9, "{alpha}");
}
