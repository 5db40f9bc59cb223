//! Each analysis's Export menu: its data as CSV (what `fluxgate` prints), its figure as PNG.
//! Choosing an item posts its [`Action`] for the shell ([`crate::export::perform`]), the same
//! actions scripts name (`fluxgateLab.export('csv:map')`).

use eframe::egui;

pub use crate::export::Action;
use crate::figures::Figure;
use crate::lab_ctx::LabCtx;

/// An Export menu offering `items` (label, what it does) and the PNG of `figure`.
pub fn ui(ctx: &LabCtx<'_>, ui: &mut egui::Ui, figure: Figure, items: &[(String, Action)]) {
    let lang = ctx.lang;
    ui.menu_button(lang.tr("Export"), |ui| {
        for (label, action) in items {
            if ui.button(label).clicked() {
                ctx.export(*action);
                ui.close();
            }
        }
        if !items.is_empty() {
            ui.separator();
        }
        if ui.button(lang.tr(figure.menu_item())).clicked() {
            ctx.export(Action::Png(figure));
            ui.close();
        }
    });
}
