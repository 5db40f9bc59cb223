//! The tour window: the current step's title and sentences, Back and Next (each step sets the
//! lab to its address, keeping the appearance and the camera), and where it is. `tour=N` in
//! the address opens it at step N. The window's own words are in the UI's language; the
//! tour's texts are shown through [`crate::i18n::Lang::tr_str`] (as they are, unless the
//! table has them).

use eframe::egui::{self, RichText};

use crate::app::FluxgateLab;

/// Sets the lab to step `index` of its tour (0-based, clamped), keeping the appearance, the
/// panels and the camera.
pub fn go_to(app: &mut FluxgateLab, index: usize) {
    let last = app.tour.steps.len().saturating_sub(1);
    let index = index.min(last);
    let Some(step) = app.tour.steps.get(index) else {
        app.state.tour_step = None;
        return;
    };
    let address = step.address.clone();
    let kept = (app.state.appearance, app.state.panels, app.state.camera);
    app.state = crate::UiState::default();
    (app.state.appearance, app.state.panels, app.state.camera) = kept;
    // The tour was checked when it was read: its addresses apply cleanly.
    let _ = crate::address::apply(&mut app.state, &address);
    app.state.tour_step = Some(index);
    app.tour_shown = Some(index);
}

/// Brings the lab to the step the state names, when that changed (a link, a button).
pub fn follow(app: &mut FluxgateLab) {
    if app.state.tour_step != app.tour_shown {
        match app.state.tour_step {
            Some(index) => go_to(app, index),
            None => app.tour_shown = None,
        }
    }
}

/// The tour window, while a tour is open.
pub fn ui(app: &mut FluxgateLab, ctx: &egui::Context) {
    let Some(index) = app.state.tour_step else {
        return;
    };
    let Some(step) = app.tour.steps.get(index).cloned() else {
        return;
    };
    let count = app.tour.steps.len();
    let lang = app.lang();
    let mut next = None;
    let mut open = true;
    egui::Window::new(RichText::new(app.tour.title.get(lang)).strong())
        .id(egui::Id::unique("tour"))
        .open(&mut open)
        .collapsible(true)
        .resizable(true)
        .default_width(420.0)
        .anchor(egui::Align2::LEFT_BOTTOM, egui::vec2(12.0, -12.0))
        .show(ctx, |ui| {
            ui.label(RichText::new(step.title.get(lang)).heading());
            ui.label(step.text.get(lang));
            ui.horizontal(|ui| {
                if ui
                    .add_enabled(index > 0, egui::Button::new(lang.tr("Back")))
                    .clicked()
                {
                    next = Some(index - 1);
                }
                if ui
                    .add_enabled(index + 1 < count, egui::Button::new(lang.tr("Next")))
                    .clicked()
                {
                    next = Some(index + 1);
                }
                ui.label(RichText::new(lang.fill("step {} of {}", &[&(index + 1), &count])).weak());
            });
            ui.label(
                RichText::new(lang.fill("This step's address: #{}", &[&step.address]))
                    .small()
                    .weak(),
            );
        });
    if let Some(i) = next {
        go_to(app, i);
    }
    if !open {
        app.state.tour_step = None;
        app.tour_shown = None;
    }
}
