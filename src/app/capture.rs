//! A figure's picture taken whichever tab is shown: the shell draws the figure's tab on top
//! of the window, unscrolled, for the frames the screenshot takes
//! ([`crate::figures::Figures::on_top`]); the user's tab and its scroll stay as they were.

use eframe::egui;

use crate::arrangement::LayoutRects;
use crate::figures::Figure;
use crate::panels::Panels;
use crate::state::UiState;

use super::placement::Shared;

/// How wide the figure is drawn when the analysis panel is closed, points.
const CLOSED_PANEL_WIDTH: f32 = 430.0;

/// Draws `figure`'s tab (for the calibration, its results alone) on top of the window, as wide
/// as the analysis panel and from the window's top, so that as much of it as possible fits;
/// it records where the figure went, as the tab does.
pub fn draw_on_top(
    state: &mut UiState,
    panels: &mut Panels,
    shared: &mut Shared<'_>,
    ctx: &egui::Context,
    layout: &LayoutRects,
    figure: Figure,
) {
    let window = layout.window;
    let width = layout
        .readouts
        .map_or(CLOSED_PANEL_WIDTH, |r| r.width())
        .min(window.width());
    let left = layout
        .readouts
        .map_or(window.left(), |r| r.left())
        .min(window.right() - width);
    egui::Area::new(egui::Id::unique("figure on top"))
        .order(egui::Order::Foreground)
        .fixed_pos(egui::pos2(left, window.top()))
        .interactable(false)
        .fade_in(false)
        .show(ctx, |ui| {
            egui::Frame::new()
                .fill(ui.visuals().panel_fill)
                .inner_margin(8.0)
                .show(ui, |ui| {
                    ui.set_width(width - 16.0);
                    let lab = shared.ctx(state, ui);
                    match figure {
                        Figure::View => {}
                        Figure::Sweep => panels.sweep.ui(state, &lab, ui),
                        Figure::Map => panels.map.ui(state, &lab, ui),
                        Figure::Budget => panels.budget.ui(state, &lab, ui),
                        Figure::Housing => panels.housing.ui(state, &lab, ui),
                        Figure::Calibration => panels.calibration.results_figure(&lab, ui),
                    }
                });
        });
}
