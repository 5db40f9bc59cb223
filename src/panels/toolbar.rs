//! The toolbar along the top: the panels' switches, lecture mode, theme and help. It wraps
//! onto a second line rather than cut a button off.

use eframe::egui::{self, RichText};

use crate::app::FluxgateLab;
use crate::appearance::Theme;
use crate::layout::{Arrangement, Tab};

/// The toolbar, for `arrangement`.
pub fn ui(app: &mut FluxgateLab, ui: &mut egui::Ui, arrangement: Arrangement) {
    let theme_now = app.state.appearance.theme(ui.ctx());
    ui.horizontal_wrapped(|ui| {
        ui.strong("Fluxgate Lab");
        ui.separator();
        let panels = &mut app.state.panels;
        if arrangement == Arrangement::Narrow {
            ui.selectable_value(&mut panels.tab, Tab::Angles, "Angles")
                .on_hover_text("Show the angles under the view ([)");
            ui.selectable_value(&mut panels.tab, Tab::Readouts, "Analysis")
                .on_hover_text("Show the readouts, the sweep or the map under the view (])");
        } else {
            ui.toggle_value(&mut panels.controls_open, "Angles")
                .on_hover_text("Show or hide the angles panel ([)");
            ui.toggle_value(&mut panels.readouts_open, "Analysis")
                .on_hover_text("Show or hide the analysis panel: readouts, sweep, map (])");
        }
        crate::panels::file_menu::ui(app, ui);
        ui.menu_button("Presets", |ui| {
            for preset in crate::presets::PRESETS {
                if ui.button(preset.name).on_hover_text(preset.about).clicked() {
                    app.state.params = preset.params;
                    ui.close();
                }
            }
        });
        let touring = app.state.tour_step.is_some();
        if ui
            .selectable_label(touring, "Tour")
            .on_hover_text("A guided tour of the sensor and the lab, step by step")
            .clicked()
        {
            app.state.tour_step = if touring { None } else { Some(0) };
        }
        ui.separator();
        ui.toggle_value(&mut app.state.appearance.lecture, "Lecture")
            .on_hover_text("Lecture mode: larger text, thicker lines, less on screen (L)");
        let (label, next) = match theme_now {
            Theme::Dark => ("Light theme", Theme::Light),
            Theme::Light => ("Dark theme", Theme::Dark),
        };
        if ui
            .button(label)
            .on_hover_text("Switch between the dark and the light theme (T)")
            .clicked()
        {
            app.state.appearance.theme = Some(next);
        }
        ui.toggle_value(&mut app.state.appearance.speak, "Speak")
            .on_hover_text(
                "Read the focused control aloud as you move with Tab (the browser's speech)",
            );
        if ui
            .button(RichText::new("?").strong())
            .on_hover_text("Keyboard shortcuts and help (?)")
            .clicked()
        {
            app.help_open = !app.help_open;
        }
    });
}
