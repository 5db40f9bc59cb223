//! One module per panel, each a `ui` function over the app's plain state. Where a panel is
//! placed is [`crate::arrangement`]'s business, not theirs.

pub mod budget;
pub mod calibration;
pub mod calibration_results;
pub mod controls;
pub mod equations;
pub mod export_menu;
pub mod file_menu;
pub mod help;
pub mod housing;
pub mod map;
pub mod place;
pub mod readouts;
pub mod rotations;
pub mod singular;
pub mod sweep;
pub mod toolbar;
pub mod tour;
pub mod view;

use eframe::egui;

use crate::analysis::Analysis;
use crate::app::FluxgateLab;

/// The analysis panel: a row of tabs (readouts, sweep, map, budget, housing) and the chosen one.
pub fn analysis(app: &mut FluxgateLab, ui: &mut egui::Ui) {
    let lang = app.lang();
    // Wrapped, not cut: seven tabs are wider than a narrow panel.
    ui.horizontal_wrapped(|ui| {
        for tab in Analysis::ALL {
            ui.selectable_value(&mut app.state.analysis.shown, tab, lang.tr(tab.title()));
        }
    });
    ui.separator();
    match app.state.analysis.shown {
        Analysis::Readouts => {
            let readout = app.readout().clone();
            let ctx = lab_ctx(lang, &readout, ui);
            app.readouts.ui(&mut app.state, &ctx, ui);
        }
        Analysis::Rotations => {
            let readout = app.readout().clone();
            let ctx = lab_ctx(lang, &readout, ui);
            app.rotations.ui(&mut app.state, &ctx, ui);
        }
        Analysis::Sweep => sweep::ui(app, ui),
        Analysis::Map => map::ui(app, ui),
        Analysis::Budget => budget::ui(app, ui),
        Analysis::Housing => housing::ui(app, ui),
        Analysis::Calibration => calibration::ui(app, ui),
    }
}

/// This frame's context for a panel of `ui`.
fn lab_ctx<'a>(
    lang: crate::i18n::Lang,
    readout: &'a crate::readout::Readout,
    ui: &egui::Ui,
) -> crate::lab_ctx::LabCtx<'a> {
    crate::lab_ctx::LabCtx {
        lang,
        readout,
        work_budget_ms: crate::clock::frame_work_budget_ms(ui),
    }
}

/// While files are dragged over the window: what dropping them does.
pub fn drop_hint(ctx: &egui::Context, lang: crate::i18n::Lang) {
    if ctx.input(|i| i.raw.hovered_files.is_empty()) {
        return;
    }
    let screen = ctx.content_rect();
    let painter = ctx.layer_painter(egui::LayerId::new(
        egui::Order::Foreground,
        egui::Id::unique("drop hint"),
    ));
    painter.rect_filled(screen, 0.0, egui::Color32::from_black_alpha(180));
    painter.text(
        screen.center(),
        egui::Align2::CENTER_CENTER,
        lang.tr(
            "Drop a layout file (JSON, as `fluxgate` reads):\nit becomes the layout as built —\n\
             or, if its name says \"believed\", the layout as believed.",
        ),
        egui::FontId::proportional(20.0),
        egui::Color32::WHITE,
    );
}
