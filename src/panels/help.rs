//! The help overlay (`?`): the keyboard shortcuts and how to move around.

use eframe::egui::{self, RichText};

use crate::app::FluxgateLab;

/// Every shortcut, as `(keys, what it does)`.
pub const SHORTCUTS: [(&str, &str); 12] = [
    ("Tab / Shift+Tab", "move between controls"),
    ("← →", "nudge the focused slider by its step"),
    ("Shift + ← →", "nudge it by ten steps"),
    ("[", "show or hide the angles panel"),
    ("]", "show or hide the analysis panel"),
    ("Z", "view along the tool axis z_b"),
    ("S", "view the tool from the side"),
    ("A", "view from above"),
    ("R", "reset the view"),
    ("L", "lecture mode on or off"),
    ("T", "light or dark theme"),
    ("? / Esc", "this help, open or closed"),
];

/// The overlay, when open.
pub fn ui(app: &mut FluxgateLab, ctx: &egui::Context) {
    if !app.help_open {
        return;
    }
    let modal = egui::Modal::new(egui::Id::unique("help overlay")).show(ctx, |ui| {
        ui.set_max_width(460.0);
        ui.heading("Keyboard and help");
        ui.add_space(4.0);
        egui::Grid::new("shortcuts")
            .striped(true)
            .num_columns(2)
            .show(ui, |ui| {
                for (keys, what) in SHORTCUTS {
                    ui.label(RichText::new(keys).monospace().strong());
                    ui.label(what);
                    ui.end_row();
                }
            });
        ui.add_space(6.0);
        ui.label(
            "In the 3D view: drag (one finger) to orbit, wheel or pinch (two fingers) to \
             zoom, double-click to reset.",
        );
        ui.add_space(6.0);
        ui.vertical_centered(|ui| ui.button("Close").clicked())
            .inner
    });
    if modal.inner || modal.should_close() {
        app.help_open = false;
    }
}
