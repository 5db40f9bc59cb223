//! Lecture mode on a projector (issue 17, item 8) under egui_kittest: from 1280×720 to
//! 1920×1080 the lab zooms as much as keeps the wide arrangement, with a large 3D view, the
//! readouts' error table on screen whole and the view's labels apart (at 800×600 too, issue
//! 17 item 10).
//!
//! kittest's window is a size in points whatever the zoom; a browser's is a size in pixels,
//! of which a zoom leaves fewer points. [`projector`] keeps the harness's size at the
//! window's pixels over the zoom, as a browser does.
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)
#![allow(clippy::float_cmp)] // zooms are chosen in hundredths, exactly

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::arrangement::Arrangement;
use fluxgate_lab::scene::declutter::any_overlap;
use fluxgate_lab::{FluxgateLab, Param};

mod support;

/// The lab at `address` in a window `width` × `height` pixels (at one pixel per point),
/// settled at the zoom it chose.
fn projector(address: &str, width: f32, height: f32) -> Harness<'static, FluxgateLab> {
    let pixels = egui::vec2(width, height);
    let mut harness = support::lab_at(address, pixels);
    resize(&mut harness, pixels);
    harness
}

/// Keeps `harness` at `pixels` over the zoom until the zoom settles.
fn resize(harness: &mut Harness<'_, FluxgateLab>, pixels: egui::Vec2) {
    for _ in 0..12 {
        harness.set_size(pixels / harness.ctx.zoom_factor());
        harness.run_steps(1);
    }
    harness.set_size(pixels / harness.ctx.zoom_factor());
    harness.run();
}

/// The labels the 3D view painted in the last frame: none covers another.
fn assert_labels_apart(harness: &Harness<'_, FluxgateLab>, at: &str) {
    let labels = &harness.state().panels.view.labels;
    assert!(
        labels.len() >= 8,
        "{at}: the view's labels are drawn: {labels:?}"
    );
    let rects: Vec<egui::Rect> = labels.iter().map(|l| l.rect).collect();
    assert!(
        !any_overlap(&rects),
        "{at}: labels over each other: {labels:#?}"
    );
    let view = harness.state().layout.view;
    for l in labels {
        assert!(
            view.contains_rect(l.rect),
            "{at}: {l:?} outside the view {view:?}"
        );
    }
}

#[test]
fn on_a_projector_the_view_stays_large_the_errors_on_screen_and_the_labels_apart() {
    for (width, height, zoom) in [
        (1280.0, 720.0, 1.06),
        (1440.0, 900.0, 1.2),
        (1600.0, 900.0, 1.33),
        (1920.0, 1080.0, 1.5),
    ] {
        let at = format!("{width}×{height}");
        // The default orientation and a turn in flight (x′, y0 east, y1; M, G, Z, z1).
        for address in ["#lecture=1", "#lecture=1&analysis=rotations&walk=1.5"] {
            let harness = projector(address, width, height);
            assert_eq!(harness.ctx.zoom_factor(), zoom, "{at}");
            let layout = harness.state().layout;
            assert_eq!(layout.arrangement, Arrangement::Wide, "{at}: {layout:?}");
            let (view, window) = (layout.view, layout.window);
            assert!(
                view.area() >= 0.3 * window.area() && view.height() >= 0.85 * window.height(),
                "{at}: the view {view:?} in {window:?}"
            );
            assert_labels_apart(&harness, &format!("{at} {address}"));
            if address == "#lecture=1" {
                let table = harness.state().panels.readouts.error_table.expect("drawn");
                let readouts = layout.readouts.expect("shown");
                assert!(
                    readouts.contains_rect(table),
                    "{at}: the error table {table:?} is cut or scrolled in {readouts:?}"
                );
            }
        }
    }
}

#[test]
fn in_a_small_window_the_labels_are_thinned_not_piled_up() {
    for address in ["", "#analysis=rotations&walk=1.5", "#lecture=1"] {
        let harness = projector(address, 800.0, 600.0);
        assert_labels_apart(&harness, &format!("800×600 {address}"));
    }
}

#[test]
fn lecture_mode_enlarges_everything_and_hides_the_renderer_line() {
    let pixels = egui::vec2(1440.0, 900.0);
    let mut harness = projector("", pixels.x, pixels.y);
    let slider = |h: &Harness<'_, FluxgateLab>| {
        h.state()
            .panels
            .controls
            .slider_rects
            .iter()
            .find(|(p, _)| *p == Param::Alpha)
            .map(|(_, r)| *r)
            .unwrap()
    };
    let normal = slider(&harness);
    assert!(harness.query_by_label_contains("Renderer:").is_some());
    harness.state_mut().apply_query("#lecture=1");
    resize(&mut harness, pixels);
    assert!(harness.state().state.appearance.lecture);
    assert_eq!(harness.ctx.zoom_factor(), 1.2);
    let big = slider(&harness);
    // Rectangles are in points; on screen a point is now 1.2 pixels.
    assert!(
        big.height() * 1.2 > normal.height() * 1.15,
        "{normal:?} → {big:?}"
    );
    assert!(harness.query_by_label_contains("Renderer:").is_none());
    harness.state_mut().apply_query("#lecture=0");
    resize(&mut harness, pixels);
    assert_eq!(harness.ctx.zoom_factor(), 1.0);
}

/// In Russian, whose words are longer, lecture mode on a projector keeps the readouts within
/// the panel: the error table whole (it was 14 pt wider than the panel at 1280×720 and
/// 1440×900 and scrolled sideways, the α+φ column cut), and every paragraph after it wrapped
/// at the panel's edge. (Both found by eye at 1440×900: «оранжевый <» cut at the edge.)
#[test]
fn in_russian_the_error_table_and_the_paragraphs_stay_within_their_panel() {
    for (width, height) in [(1280.0, 720.0), (1440.0, 900.0), (1920.0, 1080.0)] {
        let harness = projector("#lecture=1&lang=ru", width, height);
        let readouts = harness.state().layout.readouts.expect("shown");
        let table = harness.state().panels.readouts.error_table.expect("drawn");
        assert!(
            readouts.contains_rect(table),
            "{width}×{height}: the error table {table:?} is cut or scrolled in {readouts:?}"
        );
        let paragraphs: Vec<_> = support::painted::texts(&harness)
            .into_iter()
            .filter(|t| {
                readouts.contains(t.rect.center())
                    && t.angle == 0.0
                    && t.rect.min.y > table.max.y
                    && t.text.split_whitespace().count() > 4
            })
            .collect();
        assert!(
            !paragraphs.is_empty(),
            "{width}×{height}: no paragraph below the table"
        );
        for t in paragraphs {
            assert!(
                t.rect.max.x <= readouts.max.x + 0.5,
                "{width}×{height}: {:?} at {:?} runs past the panel {readouts:?}",
                t.text,
                t.rect
            );
        }
    }
}

/// The reference axes stay labelled in a narrow 3D view: at 1280 × 800 and in lecture mode
/// (views of aspect 0.66 and 0.63) x0 north ran past the view's left edge and its label was
/// dropped; the camera keeps the horizontal field of the 1440 × 900 view.
#[test]
fn north_stays_labelled_in_a_narrow_view() {
    for (query, size) in [
        ("", egui::vec2(1280.0, 800.0)),
        ("lecture=1", egui::vec2(1440.0, 900.0)),
        ("", egui::vec2(1440.0, 900.0)),
    ] {
        let mut harness = support::lab_at(query, size);
        harness.run_steps(4);
        let view = harness.state().layout.view;
        let north: Vec<_> = support::painted::texts(&harness)
            .into_iter()
            .filter(|t| t.text == "x0 north")
            .collect();
        assert!(
            north.iter().any(|t| view.contains_rect(t.rect)),
            "{query} {size:?}: x0 north in the view {view:?}: {north:?}"
        );
    }
}
