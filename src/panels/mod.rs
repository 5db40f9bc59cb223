//! One module per panel, each a `ui` function over the app's plain state. Where a panel is
//! placed is [`crate::layout`]'s business, not theirs.

pub mod budget;
pub mod controls;
pub mod help;
pub mod housing;
pub mod map;
pub mod readouts;
pub mod sweep;
pub mod toolbar;
pub mod view;

use eframe::egui;

use crate::analysis::Analysis;
use crate::app::FluxgateLab;

/// The analysis panel: a row of tabs (readouts, sweep, map, budget, housing) and the chosen one.
pub fn analysis(app: &mut FluxgateLab, ui: &mut egui::Ui) {
    ui.horizontal(|ui| {
        for tab in Analysis::ALL {
            ui.selectable_value(&mut app.state.analysis.shown, tab, tab.title());
        }
    });
    ui.separator();
    match app.state.analysis.shown {
        Analysis::Readouts => readouts::ui(app, ui),
        Analysis::Sweep => sweep::ui(app, ui),
        Analysis::Map => map::ui(app, ui),
        Analysis::Budget => budget::ui(app, ui),
        Analysis::Housing => housing::ui(app, ui),
    }
}
