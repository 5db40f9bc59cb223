//! The layout system under egui_kittest (rendered by wgpu on lavapipe): the arrangement at
//! narrow, medium and wide sizes (snapshots), the collapse buttons, the keyboard (slider
//! nudges, shortcuts, the help overlay) and the light theme (lecture mode: tests/lecture.rs).
#![allow(clippy::float_cmp)] // values stepped through the UI must arrive exactly

use eframe::egui::{self, Key, Modifiers, accesskit::Role};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::{Harness, SnapshotOptions};
use fluxgate_lab::arrangement::{Arrangement, LayoutRects, Tab};
use fluxgate_lab::{FluxgateLab, Param};

fn harness(width: f32, height: f32) -> Harness<'static, FluxgateLab> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(width, height))
        .wgpu()
        .build_eframe(|cc| FluxgateLab::new(cc));
    harness.run();
    harness
}

/// The view is inside the window, of useful size, and no panel covers it.
fn assert_view_uncovered(rects: &LayoutRects, min_fraction: f32) {
    let window = rects.window;
    let view = rects.view;
    assert!(
        window.contains_rect(view),
        "view {view:?} outside the window {window:?}"
    );
    assert!(
        view.area() >= min_fraction * window.area(),
        "view {view:?} is under {min_fraction} of the window {window:?}"
    );
    for panel in [Some(rects.toolbar), rects.controls, rects.readouts]
        .into_iter()
        .flatten()
    {
        assert!(
            window.contains_rect(panel.shrink(0.5)),
            "panel {panel:?} leaves the window"
        );
        let overlap = panel.intersect(view);
        assert!(
            overlap.width() <= 1.0 || overlap.height() <= 1.0,
            "panel {panel:?} covers the view {view:?}"
        );
    }
}

fn snapshot(harness: &mut Harness<'_, FluxgateLab>, name: &str) {
    harness.snapshot_options(
        name,
        &SnapshotOptions::new()
            .threshold(2.0)
            .max_failed_pixels(2000),
    );
}

#[test]
fn a_wide_window_puts_the_view_between_the_panels() {
    check_arrangement(1440.0, 900.0, Arrangement::Wide, "layout_wide");
}

#[test]
fn a_small_laptop_puts_the_readouts_under_the_view() {
    check_arrangement(1024.0, 768.0, Arrangement::Medium, "layout_medium");
}

#[test]
fn a_phone_gets_one_column_with_the_view_on_top() {
    check_arrangement(412.0, 860.0, Arrangement::Narrow, "layout_narrow");
}

/// The arrangement at `width × height`, its geometry, and a snapshot.
fn check_arrangement(width: f32, height: f32, arrangement: Arrangement, name: &str) {
    {
        let mut harness = harness(width, height);
        let rects = harness.state().layout;
        assert_eq!(rects.arrangement, arrangement, "{width}×{height}");
        assert_view_uncovered(&rects, 0.2);
        // Every slider fits across the window (the narrow layout scrolls down, not across).
        for (param, rect) in &harness.state().panels.controls.slider_rects {
            assert!(
                rect.left() >= 0.0 && rect.right() <= width,
                "{width}×{height}: the {param} slider {rect:?} is cut off"
            );
        }
        match arrangement {
            Arrangement::Wide => {
                let (c, r) = (rects.controls.unwrap(), rects.readouts.unwrap());
                assert!(
                    c.right() <= rects.view.left() + 1.0 && rects.view.right() <= r.left() + 1.0
                );
            }
            Arrangement::Medium => {
                let r = rects.readouts.unwrap();
                assert!(
                    r.top() >= rects.view.bottom() - 1.0,
                    "readouts below the view"
                );
            }
            Arrangement::Narrow => {
                assert!(
                    rects.view.width() >= width - 20.0,
                    "the view spans the phone"
                );
                let below = rects.controls.unwrap();
                assert!(below.top() >= rects.view.bottom() - 1.0);
                assert!(rects.readouts.is_none());
            }
        }
        snapshot(&mut harness, name);
    }
}

/// Nothing in the angles panel reaches past its edge (where it would be clipped) at the
/// sizes of tablets either way up, small laptops and phones, in both languages: issue 15 found
/// the sliders' labels and the misprints' heading cut at 768×1024.
#[test]
fn the_angles_panel_clips_nothing_on_tablets_laptops_and_phones() {
    let sizes = [
        (360.0, 640.0),
        (600.0, 960.0),
        (768.0, 1024.0),
        (800.0, 1280.0),
        (1024.0, 640.0),
        (1024.0, 768.0),
        (1180.0, 820.0),
    ];
    for lang in ["en", "ru"] {
        for (width, height) in sizes {
            let mut harness = harness(width, height);
            harness.state_mut().apply_query(&format!("#lang={lang}"));
            harness.run();
            let rects = harness.state().layout;
            let panel = rects.controls.expect("the angles panel is shown");
            let content = rects.controls_content.expect("its content is measured");
            assert!(
                content.fits(),
                "{lang} {width}×{height}: the angles panel's content is wider than the panel: \
                 {content:?}"
            );
            for (param, rect) in &harness.state().panels.controls.slider_rects {
                assert!(
                    rect.left() >= panel.left() - 0.5 && rect.right() <= panel.right() + 0.5,
                    "{lang} {width}×{height}: the {param} slider {rect:?} reaches past the \
                     angles panel {panel:?}"
                );
            }
        }
    }
}

#[test]
fn the_narrow_tabs_switch_between_angles_and_readouts() {
    let mut harness = harness(412.0, 860.0);
    harness
        .get_by_role_and_label(Role::Button, "Analysis")
        .click();
    harness.run();
    assert_eq!(harness.state().state.panels.tab, Tab::Readouts);
    let rects = harness.state().layout;
    assert!(rects.readouts.is_some() && rects.controls.is_none());
    assert!(harness.query_by_label("Sensor readings").is_some());
    harness.key_press(Key::OpenBracket);
    harness.run();
    assert_eq!(harness.state().state.panels.tab, Tab::Angles);
}

#[test]
fn side_panels_collapse_by_button_and_by_key_and_the_view_grows() {
    let mut harness = harness(1440.0, 900.0);
    let before = harness.state().layout.view;
    harness
        .get_by_role_and_label(Role::Button, "Angles")
        .click();
    harness.run();
    let rects = harness.state().layout;
    assert!(!harness.state().state.panels.controls_open);
    assert!(rects.controls.is_none());
    assert!(
        rects.view.width() > before.width() + 200.0,
        "{:?} → {:?}",
        before,
        rects.view
    );
    harness.key_press(Key::CloseBracket);
    harness.run();
    assert!(harness.state().layout.readouts.is_none());
    assert_view_uncovered(&harness.state().layout, 0.6);
    // And back.
    harness.key_press(Key::OpenBracket);
    harness.key_press(Key::CloseBracket);
    harness.run();
    let rects = harness.state().layout;
    assert!(rects.controls.is_some() && rects.readouts.is_some());
}

#[test]
fn arrow_keys_nudge_a_focused_slider_by_its_step_and_shift_by_ten() {
    let mut harness = harness(1440.0, 900.0);
    let alpha = harness.state().state.params.alpha;
    let step = Param::Alpha.step();
    harness
        .get_by_role_and_label(Role::Slider, &Param::Alpha.label())
        .focus();
    harness.run();
    harness.key_press(Key::ArrowRight);
    harness.run();
    let once = harness.state().state.params.alpha;
    assert!((once - (alpha + step)).abs() < 1e-9, "{alpha} → {once}");
    harness.key_press_modifiers(Modifiers::SHIFT, Key::ArrowRight);
    harness.run();
    let ten = harness.state().state.params.alpha;
    assert!((ten - (once + 10.0 * step)).abs() < 1e-9, "{once} → {ten}");
    harness.key_press_modifiers(Modifiers::SHIFT, Key::ArrowLeft);
    harness.run();
    assert!((harness.state().state.params.alpha - once).abs() < 1e-9);
}

#[test]
fn the_help_overlay_lists_the_shortcuts_and_closes() {
    let mut harness = harness(1440.0, 900.0);
    harness.key_press(Key::Questionmark);
    harness.run();
    assert!(harness.state().panels.help_open);
    assert!(harness.query_by_label("Keyboard and help").is_some());
    for (keys, _) in fluxgate_lab::panels::help::SHORTCUTS {
        assert!(
            harness.query_by_label(keys).is_some(),
            "the help lacks {keys}"
        );
    }
    snapshot(&mut harness, "help_overlay");
    harness.key_press(Key::Escape);
    harness.run();
    assert!(!harness.state().panels.help_open);
    assert!(harness.query_by_label("Keyboard and help").is_none());
}

#[test]
fn view_shortcuts_move_the_camera() {
    let mut harness = harness(1440.0, 900.0);
    let default = harness.state().state.camera;
    harness.key_press(Key::A);
    harness.run();
    let above = harness.state().state.camera;
    assert_ne!(above, default);
    harness.key_press(Key::Z);
    harness.run();
    assert_ne!(harness.state().state.camera, above);
    harness.key_press(Key::R);
    harness.run();
    assert_eq!(harness.state().state.camera, default);
}

#[test]
fn the_light_theme_is_light_and_a_bad_setting_is_named() {
    let mut harness = harness(1440.0, 900.0);
    harness.state_mut().apply_query("#theme=light&alpha=40");
    harness.run();
    assert_eq!(harness.ctx.theme(), egui::Theme::Light);
    assert_eq!(harness.state().state.params.alpha, 40.0);
    snapshot(&mut harness, "layout_wide_light");
    harness.key_press(Key::T);
    harness.run();
    assert_eq!(harness.ctx.theme(), egui::Theme::Dark);
    harness
        .state_mut()
        .apply_query("#theme=sepia&lecture=maybe&alpha=41");
    harness.run();
    assert_eq!(
        harness.state().state.params.alpha,
        41.0,
        "the rest is applied"
    );
    assert!(
        harness
            .query_by_label_contains("`theme`: `sepia` is not light or dark")
            .is_some()
    );
    assert!(
        harness
            .query_by_label_contains("`lecture`: `maybe` is not 1 or 0")
            .is_some()
    );
}

#[test]
fn speak_turns_on_the_screen_reader_output() {
    let mut harness = harness(1440.0, 900.0);
    assert!(!harness.ctx.options(|o| o.screen_reader));
    harness.state_mut().apply_query("#speak=1");
    harness.run();
    assert!(harness.ctx.options(|o| o.screen_reader));
    assert!(harness.state().settings_query().contains("speak=1"));
    harness.get_by_role_and_label(Role::Button, "Speak").click();
    harness.run();
    assert!(!harness.ctx.options(|o| o.screen_reader));
}

#[test]
fn at_two_pixels_per_point_the_view_renders_at_device_pixels() {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1440.0, 900.0))
        .with_pixels_per_point(2.0)
        .wgpu()
        .build_eframe(|cc| FluxgateLab::new(cc));
    harness.run();
    let view = harness.state().layout.view;
    let [w, h] = harness.state().panels.view.target_px;
    assert!(
        (w as f32 - 2.0 * view.width()).abs() <= 1.0
            && (h as f32 - 2.0 * view.height()).abs() <= 1.0,
        "{w}×{h} texels for a {view:?} view"
    );
    assert_eq!(harness.state().layout.arrangement, Arrangement::Wide);
}

/// Two fingers on the 3D view, `gap` points apart horizontally about its centre; like the
/// platform integrations, the first finger also moves the pointer.
fn two_fingers(harness: &Harness<'_, FluxgateLab>, phase: egui::TouchPhase, gap: f32) {
    let centre = harness.state().layout.view.center();
    harness.event(egui::Event::PointerMoved(
        centre - egui::vec2(gap / 2.0, 0.0),
    ));
    for (id, dx) in [(1_u64, -gap / 2.0), (2, gap / 2.0)] {
        harness.event(egui::Event::Touch {
            device_id: egui::TouchDeviceId(7),
            id: egui::TouchId(id),
            phase,
            pos: centre + egui::vec2(dx, 0.0),
            force: None,
        });
    }
}

#[test]
fn a_two_finger_pinch_zooms_the_view_and_touch_sizes_the_controls() {
    let mut harness = harness(1440.0, 900.0);
    let before = harness.state().state.camera.distance;
    two_fingers(&harness, egui::TouchPhase::Start, 100.0);
    harness.run();
    for gap in [140.0, 180.0, 220.0] {
        two_fingers(&harness, egui::TouchPhase::Move, gap);
        harness.run();
    }
    two_fingers(&harness, egui::TouchPhase::End, 220.0);
    harness.run();
    let after = harness.state().state.camera.distance;
    assert!(
        after < before * 0.8,
        "spreading two fingers zooms in: {before} → {after}"
    );
    // Once a touch is seen, the controls are sized for fingers.
    assert!(harness.state().touch_seen);
    let (_, alpha) = harness.state().panels.controls.slider_rects[0];
    assert!(alpha.height() >= 36.0, "{alpha:?}");
}

#[test]
fn the_analysis_tab_bar_stays_put_while_its_content_scrolls() {
    // A short window: the readouts tab is taller than its panel and scrolls.
    let mut harness = harness(1440.0, 600.0);
    let tab =
        |h: &Harness<'_, FluxgateLab>| h.get_by_role_and_label(Role::Button, "Housing").rect();
    let before = tab(&harness);
    let panel = harness.state().layout.readouts.expect("the analysis panel");
    harness
        .input_mut()
        .events
        .push(egui::Event::PointerMoved(panel.center()));
    harness.input_mut().events.push(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, -400.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
        modifiers: Modifiers::NONE,
    });
    harness.run_steps(6);
    assert_eq!(
        tab(&harness),
        before,
        "a click where a tab was still hits that tab"
    );
    // …while the content did scroll (a readout's heading went up under the tab bar).
    let heading = harness.query_by_label("Sensor readings");
    let moved = heading.is_none_or(|h| h.rect().top() < before.bottom());
    assert!(moved, "the content scrolled under the tab bar");
}

#[test]
fn a_notice_floats_over_the_view_moves_no_control_and_goes_by_itself() {
    let mut harness = harness(1440.0, 900.0);
    let slider = |h: &Harness<'_, FluxgateLab>, param: Param| {
        h.state()
            .panels
            .controls
            .slider_rects
            .iter()
            .find(|(p, _)| *p == param)
            .map(|(_, r)| *r)
            .expect("drawn")
    };
    let (alpha, dip) = (slider(&harness, Param::Alpha), slider(&harness, Param::Dip));
    harness.state_mut().apply_query("#dip=95");
    harness.run_steps(2);
    let shown = harness.get_by_label_contains("is outside its range").rect();
    assert_eq!(
        (slider(&harness, Param::Alpha), slider(&harness, Param::Dip)),
        (alpha, dip),
        "the sliders stay where they were"
    );
    let view = harness.state().layout.view;
    assert!(
        view.contains_rect(shown),
        "over the view: {shown:?} in {view:?}"
    );
    // A problem stays a while (30 s), then goes by itself; kittest steps a quarter second.
    harness.run_steps(100);
    assert!(
        harness
            .query_by_label_contains("is outside its range")
            .is_some()
    );
    harness.run_steps(25);
    assert!(
        harness
            .query_by_label_contains("is outside its range")
            .is_none()
    );
    assert!(harness.state().notices().is_empty());
    // And one is dismissed by its ×.
    harness.state_mut().apply_query("#dip=96");
    harness.run_steps(2);
    harness.get_by_label("×").click();
    harness.run_steps(2);
    assert!(harness.state().notices().is_empty());
}

/// Types `text` into the number field of `param`'s slider and presses Enter.
fn type_into(harness: &mut Harness<'_, FluxgateLab>, param: Param, text: &str) {
    harness
        .get_by_role_and_label(Role::SpinButton, &param.label())
        .click();
    harness.run_steps(2);
    // The field's text is selected when it opens for editing: typing replaces it.
    harness
        .input_mut()
        .events
        .push(egui::Event::Text(text.to_owned()));
    harness.run_steps(1);
    harness.key_press(Key::Enter);
    harness.run_steps(2);
}

#[test]
fn a_typed_value_is_wrapped_clamped_or_refused_and_said_at_the_field() {
    let mut harness = harness(1440.0, 900.0);
    type_into(&mut harness, Param::Alpha, "400");
    assert!(
        (harness.state().state.params.alpha - 40.0).abs() < 1e-9,
        "a direction wraps"
    );
    assert!(
        harness
            .query_by_label_contains("is the same direction as 40°")
            .is_some()
    );
    type_into(&mut harness, Param::Theta, "-20");
    assert_eq!(harness.state().state.params.theta, 0.0);
    assert!(
        harness
            .query_by_label_contains("-20° is outside the range: set to 0°")
            .is_some()
    );
    // One note at a time: α's, just above, gave way to θ's (they lay over each other).
    assert!(
        harness
            .query_by_label_contains("is the same direction as 40°")
            .is_none()
    );
    let before = harness.state().state.params.phi;
    type_into(&mut harness, Param::Phi, "abc");
    assert_eq!(
        harness.state().state.params.phi,
        before,
        "text changes nothing"
    );
    assert!(
        harness
            .query_by_label_contains("“abc” is not a number")
            .is_some()
    );
    // The note goes after a few seconds.
    harness.run_steps(30);
    assert!(
        harness
            .query_by_label_contains("“abc” is not a number")
            .is_none()
    );
}
