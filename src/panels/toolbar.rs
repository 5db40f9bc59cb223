//! The toolbar along the top: the panels' switches, lecture mode, theme and help. It wraps
//! onto a second line rather than cut a button off.

use eframe::egui::{self, RichText};

use crate::appearance::Theme;
use crate::arrangement::{Arrangement, Tab};
use crate::i18n::Lang;
use crate::lab_ctx::LabCtx;
use crate::state::UiState;

/// The toolbar, for `arrangement`; `help_open` is whether the help overlay is open.
pub fn ui(
    state: &mut UiState,
    ctx: &LabCtx<'_>,
    ui: &mut egui::Ui,
    arrangement: Arrangement,
    help_open: &mut bool,
) {
    let theme_now = state.appearance.theme(ui.ctx());
    let lang = ctx.lang;
    ui.horizontal_wrapped(|ui| {
        ui.strong("Fluxgate Lab");
        ui.separator();
        let panels = &mut state.panels;
        if arrangement == Arrangement::Narrow {
            ui.selectable_value(&mut panels.tab, Tab::Angles, lang.tr("Angles"))
                .on_hover_text(lang.tr("Show the angles under the view ([)"));
            ui.selectable_value(&mut panels.tab, Tab::Readouts, lang.tr("Analysis"))
                .on_hover_text(
                    lang.tr("Show the readouts, the sweep or the map under the view (])"),
                );
        } else {
            ui.toggle_value(&mut panels.controls_open, lang.tr("Angles"))
                .on_hover_text(lang.tr("Show or hide the angles panel ([)"));
            ui.toggle_value(&mut panels.readouts_open, lang.tr("Analysis"))
                .on_hover_text(
                    lang.tr("Show or hide the analysis panel: readouts, sweep, map (])"),
                );
        }
        crate::panels::file_menu::ui(ctx, ui);
        ui.menu_button(lang.tr("Presets"), |ui| {
            for preset in crate::presets::PRESETS {
                if ui
                    .button(lang.tr(preset.name))
                    .on_hover_text(lang.tr(preset.about))
                    .clicked()
                {
                    state.params = preset.params;
                    ui.close();
                }
            }
        });
        let touring = state.tour_step.is_some();
        if ui
            .selectable_label(touring, lang.tr("Tour"))
            .on_hover_text(lang.tr(
                "A guided tour of the sensor and the lab, step by step: each step sets the lab; \
                 closing the tour brings your angles and settings back",
            ))
            .clicked()
        {
            state.tour_step = if touring { None } else { Some(0) };
        }
        ui.separator();
        ui.toggle_value(&mut state.appearance.lecture, lang.tr("Lecture"))
            .on_hover_text(lang.tr("Lecture mode: larger text, thicker lines, less on screen (L)"));
        let (label, next) = match theme_now {
            Theme::Dark => (lang.tr("Light theme"), Theme::Light),
            Theme::Light => (lang.tr("Dark theme"), Theme::Dark),
        };
        if ui
            .button(label)
            .on_hover_text(lang.tr("Switch between the dark and the light theme (T)"))
            .clicked()
        {
            state.appearance.theme = Some(next);
        }
        ui.toggle_value(&mut state.appearance.speak, lang.tr("Speak"))
            .on_hover_text(
                lang.tr(
                    "Read the focused control aloud as you move with Tab (the browser's speech)",
                ),
            );
        language_switch(state, ui, lang);
        if ui
            .button(RichText::new("?").strong())
            .on_hover_text(lang.tr("Keyboard shortcuts and help (?)"))
            .clicked()
        {
            *help_open = !*help_open;
        }
    });
}

/// The language switch: one button naming the other language in itself (`Русский` in
/// English, `English` in Russian), so a reader of either finds it.
fn language_switch(state: &mut UiState, ui: &mut egui::Ui, lang: Lang) {
    let other = match lang {
        Lang::En => Lang::Ru,
        Lang::Ru => Lang::En,
    };
    if ui
        .button(other.endonym())
        .on_hover_text(lang.tr("Switch the language of the whole lab (English / Russian)"))
        .clicked()
    {
        state.appearance.lang = Some(other);
    }
}
