//! The toolbar's File menu: open and save the layouts as `fluxgate`'s layout files, and reset
//! everything.

use eframe::egui;

use crate::app::FluxgateLab;
use crate::files::LayoutTarget;
use crate::panels::export_menu::{self, Action};

/// The File menu.
pub fn ui(app: &mut FluxgateLab, ui: &mut egui::Ui) {
    ui.menu_button("File", |ui| {
        for target in [LayoutTarget::Built, LayoutTarget::Believed] {
            open_item(app, ui, target);
        }
        ui.label(
            egui::RichText::new("…or drop a layout file onto the window")
                .small()
                .weak(),
        );
        ui.separator();
        for target in [LayoutTarget::Built, LayoutTarget::Believed] {
            let name = target.file_name();
            let hint = match target {
                LayoutTarget::Built => "what the readings come from: `fluxgate sweep --built`",
                LayoutTarget::Believed => {
                    "what the algorithm uses: `fluxgate … --layout` (the same as built \
                     unless the instrument believes otherwise)"
                }
            };
            if ui
                .button(format!("Save {} ({name})", target.description()))
                .on_hover_text(hint)
                .clicked()
            {
                let _ = export_menu::perform(app, &ui.ctx().clone(), Action::Layout(target));
                ui.close();
            }
        }
        ui.separator();
        ui.menu_button("Reset everything…", |ui| {
            ui.label("Angles, both layouts, every panel's settings and the camera go back to a first visit's; the saved state is forgotten.");
            if ui.button("Reset everything").clicked() {
                app.reset_everything();
                ui.close();
            }
        });
    });
}

fn open_item(app: &mut FluxgateLab, ui: &mut egui::Ui, target: LayoutTarget) {
    let label = format!("Open {}…", target.description());
    #[cfg(target_arch = "wasm32")]
    if ui
        .button(label)
        .on_hover_text("A JSON layout file, as `fluxgate` reads")
        .clicked()
    {
        if let Err(why) = crate::web::files::pick(&app.inbox, target, ui.ctx()) {
            app.notify(
                "file picker".to_owned(),
                crate::app::NoticeKind::Refused,
                vec![why],
            );
        }
        ui.close();
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = app;
        ui.add_enabled(false, egui::Button::new(label))
            .on_disabled_hover_text(
                "Drop the file onto the window (a file named *believed* becomes the layout as believed)",
            );
    }
}
