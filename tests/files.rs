//! Layout files, the saved state and "reset everything": a dropped file shows up in the
//! sliders, a file named *believed* becomes the believed layout, a broken or foreign file
//! changes nothing and says why, what the lab saves is what `fluxgate` reads, and the whole
//! plain state survives the trip through the address.
#![allow(clippy::float_cmp)]
// values from a file must arrive exactly
// A dropped file's bytes are read natively here; the browser's drop is `web/e2e.mjs`'s.
#![cfg(not(target_arch = "wasm32"))]

use std::sync::Arc;

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use fluxgate_lab::app::NoticeKind;
use fluxgate_lab::files::{self, LayoutTarget};
use fluxgate_lab::{FluxgateLab, Param, UiState};
use fluxgate_model::{ChannelKey, LayoutKey};
use fluxgate_review::layout_file;

mod support;
use support::{Dropped, drop_file};

fn new_harness() -> Harness<'static, FluxgateLab> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1440.0, 1400.0))
        .wgpu()
        .build_eframe(|cc| FluxgateLab::new(cc));
    harness.run_steps(2);
    harness
}

fn slider_value(harness: &Harness<'_, FluxgateLab>, param: Param) -> f64 {
    harness
        .get_by_role_and_label(Role::Slider, &param.label())
        .accesskit_node()
        .numeric_value()
        .expect("a slider has a value")
}

fn notice(harness: &Harness<'_, FluxgateLab>) -> (NoticeKind, String) {
    let app = harness.state();
    let n = app.notices().last().cloned().expect("a notice");
    (
        n.kind,
        format!(
            "{}: {}",
            n.source.english(),
            n.lines_in(fluxgate_lab::i18n::Lang::En).join("; ")
        ),
    )
}

#[test]
fn a_dropped_layout_file_shows_up_in_the_sliders() {
    let mut harness = new_harness();
    drop_file(
        &mut harness,
        "sensor-7.json",
        r#"{"beta1": 42.5, "beta2": -30, "dbeta1": 0.25, "epsilon": -1.5}"#,
    );
    let params = harness.state().state.params;
    assert_eq!(params.built.get(LayoutKey::Beta1), 42.5);
    assert_eq!(params.built.get(LayoutKey::Beta2), -30.0);
    assert_eq!(
        params.built.get(LayoutKey::Dbeta2),
        0.0,
        "a missing key is 0"
    );
    assert!(
        params.believed.is_none(),
        "the instrument still believes the build"
    );
    assert_eq!(
        slider_value(&harness, Param::Layout(LayoutKey::Beta1)),
        42.5
    );
    assert_eq!(
        slider_value(&harness, Param::Layout(LayoutKey::Epsilon)),
        -1.5
    );
    let (kind, text) = notice(&harness);
    assert_eq!(kind, NoticeKind::Done);
    assert!(
        text.contains("sensor-7.json") && text.contains("as built"),
        "{text}"
    );
    harness.get_by_label_contains("opened as the layout as built");
}

#[test]
fn a_file_named_believed_becomes_the_believed_layout() {
    let mut harness = new_harness();
    let built = harness.state().state.params.built;
    drop_file(
        &mut harness,
        "layout-believed.json",
        r#"{"beta1": 35, "beta2": 35}"#,
    );
    let params = harness.state().state.params;
    assert_eq!(params.built, built, "the build is untouched");
    let believed = params.believed.expect("believes otherwise now");
    assert_eq!(believed.get(LayoutKey::Beta1), 35.0);
    assert_eq!(believed.get(LayoutKey::Dbeta1), 0.0);
    assert_eq!(
        slider_value(&harness, Param::Believed(LayoutKey::Beta2)),
        35.0
    );
}

#[test]
fn a_file_with_biases_and_scales_sets_the_channel_sliders() {
    let mut harness = new_harness();
    drop_file(
        &mut harness,
        "fitted-believed.json",
        r#"{"beta1": 35, "beta2": 35, "bias_y": -0.0014, "scale_z": 1.0016, "gbias_x": 0.0004}"#,
    );
    let params = harness.state().state.params;
    let believed = params.believed.expect("believes otherwise now");
    assert_eq!(believed.channel(ChannelKey::BiasY), -0.0014);
    assert_eq!(believed.channel(ChannelKey::ScaleZ), 1.0016);
    assert_eq!(believed.channel(ChannelKey::GbiasX), 0.0004);
    assert_eq!(
        believed.channel(ChannelKey::ScaleX),
        1.0,
        "a missing key is ideal"
    );
    assert!(params.built.ideal_channels(), "the build is untouched");
    assert_eq!(params.believed_layout().channels.fluxgate_scale.z, 1.0016);
    // The address carries them, and only them.
    let query = fluxgate_lab::address::to_query(&harness.state().state);
    assert!(
        query.contains("cal_bias_y=-0.0014") && !query.contains("&bias_y"),
        "{query}"
    );
}

#[test]
fn a_broken_or_foreign_file_changes_nothing_and_says_why() {
    let mut harness = new_harness();
    for (name, text, why) in [
        ("cut.json", r#"{"beta1": 30,"#, "not valid JSON"),
        (
            "angles.csv",
            "alpha,theta,phi,dip\n30,60,45,70\n",
            "no `gx` column",
        ),
        ("list.json", "[30, 30]", "expected a JSON object"),
        (
            "other.json",
            r#"{"beta1": 30, "gain": 2}"#,
            "unknown key `gain`",
        ),
        (
            "text.json",
            r#"{"beta2": "thirty"}"#,
            "`beta2` must be a number",
        ),
        ("flat.json", r#"{"beta1": 90}"#, "degenerate"),
        ("steep.json", r#"{"beta1": 80}"#, "outside its range"),
        ("big.json", r#"{"dbeta1": 12}"#, "outside its range"),
        (
            "gain.json",
            r#"{"scale_x": 2.5}"#,
            "a sensor's scale is within 0.5 to 2",
        ),
        ("dead.json", r#"{"scale_y": 0}"#, "scale_y"),
    ] {
        let before = harness.state().state.clone();
        drop_file(&mut harness, name, text);
        assert_eq!(
            harness.state().state.clone(),
            before,
            "{name} changed the state"
        );
        let (kind, message) = notice(&harness);
        assert_eq!(kind, NoticeKind::Refused, "{name}");
        assert!(
            message.contains(name) && message.contains(why),
            "{name}: {message}"
        );
    }
    harness.get_by_label_contains("Nothing was changed.");
    // Not text at all.
    let before = harness.state().state.clone();
    harness.input_mut().dropped_files.push(Arc::new(Dropped {
        path: "/tmp/picture.png".into(),
        bytes: vec![0x89, b'P', b'N', b'G', 0xff, 0xfe],
    }));
    harness.run_steps(3);
    assert_eq!(harness.state().state.clone(), before);
    assert!(notice(&harness).1.contains("not a text file"));
    // The notice goes when dismissed.
    let count = harness.state().notices().len();
    harness.get_by_label("×").click();
    harness.run_steps(2);
    assert_eq!(harness.state().notices().len(), count - 1);
}

#[test]
fn what_the_lab_saves_is_a_layout_file_that_reads_back() {
    let mut harness = new_harness();
    harness.state_mut().apply_query(
        "cal_beta1=20&cal_lambda=-0.75&bias_x=0.0123&gscale_z=0.999&cal_scale_y=1.0016",
    );
    harness.run_steps(2);
    let app = harness.state();
    let params = app.state.params;
    for (target, degrees) in [
        (LayoutTarget::Built, params.built),
        (LayoutTarget::Believed, params.believed.expect("set")),
    ] {
        let text = files::layout_text(&app.state.params, target);
        assert_eq!(
            layout_file::parse_values(&text).map(|v| v.degrees),
            Ok(degrees.degrees),
            "{target:?}"
        );
        // `fluxgate` reads the same text as the same layout.
        assert_eq!(
            layout_file::parse(&text),
            Ok(degrees.layout()),
            "{target:?}"
        );
    }
    // And opening the two saved files in a fresh lab restores both layouts.
    let (built, believed) = (
        files::layout_text(&app.state.params, LayoutTarget::Built),
        files::layout_text(&app.state.params, LayoutTarget::Believed),
    );
    let expected = app.state.params;
    let mut fresh = new_harness();
    drop_file(&mut fresh, LayoutTarget::Built.file_name(), &built);
    drop_file(&mut fresh, LayoutTarget::Believed.file_name(), &believed);
    let params = fresh.state().state.params;
    assert_eq!(
        (params.built, params.believed),
        (expected.built, expected.believed)
    );
}

#[test]
fn the_whole_plain_state_survives_the_address_and_reset_forgets_it() {
    let mut harness = new_harness();
    harness.state_mut().apply_query(
        "alpha=12&cal_dbeta2=0.5&theme=light&analysis=budget&tol_beta2=0.3&budget_seed=7\
         &budget_theta=20:70&core_length=31&map_method=paper",
    );
    harness.run_steps(2);
    assert!(harness.state().notices().is_empty());
    let state = harness.state().state.clone();
    let stored = fluxgate_lab::address::to_query(&state);
    let mut restored = new_harness();
    restored.state_mut().restore(&stored);
    restored.run_steps(2);
    let mut expected = state;
    expected.camera = restored.state().state.camera;
    expected.panels = restored.state().state.panels;
    assert_eq!(restored.state().state, expected);

    // Reset everything: through the File menu, with its confirmation.
    harness.get_by_label("File").click();
    harness.run_steps(2);
    harness.get_by_label("Reset everything…").hover();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Button, "Reset everything")
        .click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.clone(), UiState::default());
}
