//! The help overlay (`?`): the keyboard shortcuts and how to move around.

use eframe::egui::{self, RichText};

use crate::i18n::Lang;
use crate::i18n::tx;

/// Every shortcut, as `(keys, what it does)`.
pub const SHORTCUTS: [(&str, &str); 12] = [
    ("Tab / Shift+Tab", tx("move between controls")),
    ("← →", tx("nudge the focused slider by its step")),
    ("Shift + ← →", tx("nudge it by ten steps")),
    ("[", tx("show or hide the angles panel")),
    ("]", tx("show or hide the analysis panel")),
    ("Z", tx("view along the tool axis z_b")),
    ("S", tx("view the tool from the side")),
    ("A", tx("view from above")),
    ("R", tx("reset the view")),
    ("L", tx("lecture mode on or off")),
    ("T", tx("light or dark theme")),
    ("? / Esc", tx("this help, open or closed")),
];

/// The overlay, when `open` (which its *Close* and Esc clear).
pub fn ui(open: &mut bool, lang: Lang, ctx: &egui::Context) {
    if !*open {
        return;
    }
    let modal = egui::Modal::new(egui::Id::unique("help overlay")).show(ctx, |ui| {
        ui.set_max_width(460.0);
        ui.heading(lang.tr("Keyboard and help"));
        ui.add_space(4.0);
        egui::Grid::new("shortcuts")
            .striped(true)
            .num_columns(2)
            .show(ui, |ui| {
                for (keys, what) in SHORTCUTS {
                    ui.label(RichText::new(keys).monospace().strong());
                    ui.label(lang.tr(what));
                    ui.end_row();
                }
            });
        ui.add_space(6.0);
        ui.label(lang.tr(
            "In the 3D view: drag (one finger) to orbit, wheel or pinch (two fingers) to \
             zoom, double-click to reset.",
        ));
        ui.add_space(6.0);
        ui.vertical_centered(|ui| ui.button(lang.tr("Close")).clicked())
            .inner
    });
    if modal.inner || modal.should_close() {
        *open = false;
    }
}
