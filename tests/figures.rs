//! A figure's PNG is that figure, whole, whichever tab is shown (issue 17, item 5): from
//! another tab it is drawn on top for its picture and the user's tab stays; a curve still
//! being computed is taken once it is done; the calibration's picture holds its whole table;
//! what cannot be drawn is refused by name.
#![cfg(not(target_arch = "wasm32"))]

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::analysis::Analysis;
use fluxgate_lab::export::Action;
use fluxgate_lab::figures::{Figure, Taken};

mod support;
use support::lab_at;

/// Asks for `figure`'s PNG and runs frames until it has been taken (kept in memory).
fn take(harness: &mut Harness<'static, FluxgateLab>, figure: Figure) -> Taken {
    let ctx = harness.ctx.clone();
    let figures = &mut harness.state_mut().figures;
    figures.keep_in_memory = true;
    figures.taken = None;
    harness
        .state_mut()
        .perform(&ctx, Action::Png(figure))
        .expect("asked for");
    for _ in 0..400 {
        harness.step();
        if let Some(taken) = harness.state().figures.taken {
            return taken;
        }
    }
    panic!("{figure:?} was not taken in 400 frames");
}

#[test]
fn a_figure_is_taken_whichever_tab_is_shown_and_the_tab_stays() {
    let mut harness = lab_at("", egui::vec2(1440.0, 900.0));
    harness.get_by_role_and_label(Role::Button, "Map").click();
    harness.run_steps(3);
    let map_in_tab = take(&mut harness, Figure::Map);
    assert!(
        !map_in_tab.on_top,
        "the map is on screen: taken where it is"
    );
    harness.get_by_role_and_label(Role::Button, "Sweep").click();
    harness.run_steps(3);
    let sweep = take(&mut harness, Figure::Sweep);
    // From the Sweep tab: the map drawn (on top, for the frames the picture takes), not a cut
    // of the sweep where the map once was.
    let map = take(&mut harness, Figure::Map);
    assert_eq!(map.figure, Figure::Map);
    assert!(map.on_top, "drawn on top for its picture");
    let aspect = |t: &Taken| t.size[0] as f32 / t.size[1] as f32;
    assert!(
        (aspect(&map) / aspect(&map_in_tab) - 1.0).abs() < 0.1,
        "the map's shape: {:?} on top, {:?} in its tab",
        map.size,
        map_in_tab.size
    );
    assert_ne!(map.size, sweep.size, "not the sweep's picture");
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.analysis.shown,
        Analysis::Sweep,
        "the user's tab is still shown"
    );
    assert!(!harness.state().figures.is_pending());
    // The housing's error curve, never computed (its tab was not opened): taken once the
    // whole curve is, not half-way.
    assert!(harness.state().panels.housing.tilt_errors.points.is_empty());
    let housing = take(&mut harness, Figure::Housing);
    assert!(housing.on_top && housing.size[1] > 200, "{housing:?}");
    assert_eq!(
        harness.state().panels.housing.tilt_errors.points.len(),
        17,
        "the whole curve is in the picture"
    );
    // The budget, never run, is refused by name.
    let ctx = harness.ctx.clone();
    let why = harness
        .state_mut()
        .perform(&ctx, Action::Png(Figure::Budget))
        .expect_err("no budget has been run");
    assert_eq!(why, "run the budget first");
    assert_eq!(harness.state().state.analysis.shown, Analysis::Sweep);
}

/// The calibration's PNG holds all of its results — the table of terms to its last row, the
/// residuals, the correlations — even where the tab shows them scrolled partly out of view:
/// the results are drawn whole, on top, for the picture.
#[test]
fn the_calibration_picture_holds_the_whole_results_table() {
    let mut harness = lab_at("analysis=calibration", egui::vec2(1440.0, 1200.0));
    harness.get_by_role_and_label(Role::Button, "Fit").click();
    let mut fit = None;
    for _ in 0..400 {
        harness.step();
        let run = harness.state().panels.calibration.run.as_ref();
        if let Some(Some(Ok(done))) = run.map(|r| r.result.clone()) {
            fit = Some(done);
            break;
        }
    }
    let fit = fit.expect("a fit in 400 frames");
    harness.run_steps(2);
    let last = fluxgate_lab::calibration_run::symbol(fit.parameters.last().expect("terms").key);
    let ctx = harness.ctx.clone();
    let figures = &mut harness.state_mut().figures;
    figures.keep_in_memory = true;
    harness
        .state_mut()
        .perform(&ctx, Action::Png(Figure::Calibration))
        .expect("asked for");
    let mut taken = None;
    for _ in 0..12 {
        harness.step();
        taken = harness.state().figures.taken;
        if taken.is_some() {
            break;
        }
    }
    let taken = taken.expect("taken in 12 frames");
    let window = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1440.0, 1200.0));
    assert!(window.contains_rect(taken.rect), "{taken:?}");
    // This frame drew the results the picture was cut from: the last row of the table is in it.
    let rows: Vec<egui::Rect> = harness.query_all_by_label(last).map(|n| n.rect()).collect();
    assert!(
        rows.iter().any(|r| taken.rect.contains_rect(*r)),
        "the row of {last} ({rows:?}) is in the picture ({:?})",
        taken.rect
    );
    let term = harness
        .query_all_by_label("term")
        .map(|n| n.rect())
        .collect::<Vec<_>>();
    assert!(
        term.iter().any(|r| taken.rect.contains_rect(*r)),
        "the table's header ({term:?}) is in the picture ({:?})",
        taken.rect
    );
}

/// The Sweep tab's picture is the whole figure: the plot, its legend and the note under it
/// (it ended just past the legend, with the note's first line cut through in the PNG).
#[test]
fn the_sweeps_picture_holds_its_note_whole() {
    let mut harness = lab_at("analysis=sweep", egui::vec2(1440.0, 900.0));
    harness.run_steps(3);
    let taken = take(&mut harness, Figure::Sweep);
    assert!(!taken.on_top);
    let note = harness
        .get_by_label_contains("Error = recovered − true. Gaps:")
        .rect();
    assert!(
        taken.rect.contains_rect(note),
        "the note {note:?} in the picture {:?}",
        taken.rect
    );
    // Nothing of the next row (the Export button) is in it but the edge of the picture's
    // 4-point margin.
    let export = harness.get_by_role_and_label(Role::Button, "Export").rect();
    assert!(
        taken.rect.bottom() <= export.top() + 1.5,
        "{:?} against the Export button {export:?}",
        taken.rect
    );
}
