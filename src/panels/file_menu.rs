//! The toolbar's File menu: open and save the layouts as `fluxgate`'s layout files, open a
//! survey file for the Survey tab, and reset everything.

use eframe::egui;

use crate::files::LayoutTarget;
use crate::i18n::tx;
use crate::lab_ctx::LabCtx;
use crate::panels::export_menu::Action;

/// The File menu.
pub fn ui(ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
    let lang = ctx.lang;
    ui.menu_button(lang.tr("File"), |ui| {
        for target in [LayoutTarget::Built, LayoutTarget::Believed] {
            open_item(ctx, ui, target);
        }
        ui.label(
            egui::RichText::new(lang.tr("…or drop a layout file onto the window"))
                .small()
                .weak(),
        );
        // The Survey tab's file (shown when it arrives); its profile and limits on the tab.
        if crate::panels::survey::open_button(
            ctx,
            ui,
            tx("Open a survey file…"),
            crate::files::Destination::Survey,
        ) {
            ui.close();
        }
        ui.separator();
        for target in [LayoutTarget::Built, LayoutTarget::Believed] {
            let name = target.file_name();
            let (label, hint) = match target {
                LayoutTarget::Built => (
                    lang.fill("Save the layout as built ({})", &[&name]),
                    lang.tr("what the readings come from: `fluxgate sweep --built`"),
                ),
                LayoutTarget::Believed => (
                    lang.fill("Save the layout as believed ({})", &[&name]),
                    lang.tr(
                        "what the algorithm uses: `fluxgate … --layout` (the same as built \
                         unless the instrument believes otherwise)",
                    ),
                ),
            };
            if ui.button(label).on_hover_text(hint).clicked() {
                ctx.export(Action::Layout(target));
                ui.close();
            }
        }
        ui.separator();
        ui.menu_button(lang.tr("Reset everything…"), |ui| {
            ui.label(lang.tr(
                "Angles, both layouts, every panel's settings and the camera go back to a first \
                 visit's; the saved state is forgotten.",
            ));
            if ui.button(lang.tr("Reset everything")).clicked() {
                ctx.reset_everything();
                ui.close();
            }
        });
    });
}

fn open_item(ctx: &LabCtx<'_>, ui: &mut egui::Ui, target: LayoutTarget) {
    let lang = ctx.lang;
    let label = lang.tr(match target {
        LayoutTarget::Built => tx("Open the layout as built…"),
        LayoutTarget::Believed => tx("Open the layout as believed…"),
    });
    #[cfg(target_arch = "wasm32")]
    if ui
        .button(label)
        .on_hover_text(lang.tr("A JSON layout file, as `fluxgate` reads"))
        .clicked()
    {
        if let Err(why) = crate::web::files::pick(
            ctx.inbox,
            crate::files::Destination::Layout(target),
            ui.ctx(),
        ) {
            ctx.notify(
                crate::notice::Said::tr("file picker"),
                crate::notice::NoticeKind::Refused,
                vec![why],
            );
        }
        ui.close();
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        ui.add_enabled(false, egui::Button::new(label))
            .on_disabled_hover_text(lang.tr(
                "Drop the file onto the window (a file named *believed* becomes the layout as \
                 believed)",
            ));
    }
}
