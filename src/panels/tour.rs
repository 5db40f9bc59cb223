//! The tour window: the current step's title and sentences, Back and Next (each step sets the
//! lab to its address, keeping the appearance and the camera), and where it is. `tour=N` in
//! the address opens it at step N. The window's own words are in the UI's language; the
//! tour's texts are shown through [`crate::i18n::Lang::tr_str`] (as they are, unless the
//! table has them).

use eframe::egui::{self, RichText};

use crate::lab_ctx::LabCtx;
use crate::state::UiState;
use crate::tour::Tour;

/// The tour window: the tour shown (the lab's own, or one dropped onto it), the step the lab
/// was last set to, and the lab as it was before the tour, to bring back when it closes.
#[derive(Clone, Debug)]
pub struct TourWindow {
    /// The tour (the lab's own, or one dropped onto it).
    pub tour: Tour,
    /// The step the lab was last set to, to notice a link or a button asking for another.
    pub shown: Option<usize>,
    /// The state before the tour's first step replaced it: closing the tour (its ×, the
    /// toolbar's Tour, `tour=off`) brings it back, with the appearance, panels and camera
    /// as they are then.
    pub before: Option<UiState>,
    /// What the last move of the tour means for its notice, until the shell takes it
    /// ([`TourWindow::take_news`]).
    news: Option<TourNews>,
}

/// What a move of the tour says: a step past the last was asked (a notice names it), or a
/// step was shown or the tour closed (any such notice is old news).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TourNews {
    /// A step was shown as asked, or the tour closed.
    AsAsked,
    /// Step `asked` (1-based) was asked of a tour of `count`: its last step is shown.
    PastTheLast {
        /// The step asked, 1-based.
        asked: usize,
        /// The tour's steps.
        count: usize,
    },
}

impl Default for TourWindow {
    fn default() -> Self {
        Self {
            tour: Tour::default_tour(),
            shown: None,
            before: None,
            news: None,
        }
    }
}

impl TourWindow {
    /// Shows `tour` from now on (the state names its step: a file opened sets it to the
    /// first).
    pub fn open(&mut self, tour: Tour) {
        self.tour = tour;
        self.shown = None;
    }

    /// Sets the lab to step `index` of its tour (0-based, clamped), keeping the appearance, the
    /// panels and the camera. Past the last step: the last, with [`TourNews::PastTheLast`]
    /// for the shell's notice (`tour=99` of ten steps opened the tenth unsaid).
    pub fn go_to(&mut self, state: &mut UiState, index: usize) {
        let count = self.tour.steps.len();
        let last = count.saturating_sub(1);
        self.news = Some(if index > last && count > 0 {
            TourNews::PastTheLast {
                asked: index + 1,
                count,
            }
        } else {
            TourNews::AsAsked
        });
        let index = index.min(last);
        let Some(step) = self.tour.steps.get(index) else {
            state.tour_step = None;
            return;
        };
        let address = step.address.clone();
        if self.before.is_none() {
            self.before = Some(UiState {
                tour_step: None,
                ..state.clone()
            });
        }
        let kept = (state.appearance, state.panels, state.camera);
        *state = UiState::default();
        (state.appearance, state.panels, state.camera) = kept;
        // The tour was checked when it was read: its addresses apply cleanly.
        let _ = crate::address::apply(state, &address);
        state.tour_step = Some(index);
        self.shown = Some(index);
    }

    /// Brings the lab to the step the state names, when that changed (a link, a button), as
    /// [`TourWindow::go_to`]; or closes the tour when the state names none.
    pub fn follow(&mut self, state: &mut UiState) {
        if state.tour_step == self.shown {
            return;
        }
        if let Some(index) = state.tour_step {
            self.go_to(state, index);
        } else {
            self.close(state);
        }
    }

    /// What the tour's last move (a step shown, past the last or not, or the tour closed)
    /// means for its notice, once: `None` when it has not moved since.
    pub const fn take_news(&mut self) -> Option<TourNews> {
        self.news.take()
    }

    /// Closes the tour and brings back the lab as it was before it, keeping the appearance,
    /// the panels and the camera as they are now.
    pub fn close(&mut self, state: &mut UiState) {
        self.shown = None;
        self.news = Some(TourNews::AsAsked);
        state.tour_step = None;
        if let Some(before) = self.before.take() {
            let kept = (state.appearance, state.panels, state.camera);
            *state = before;
            (state.appearance, state.panels, state.camera) = kept;
        }
    }

    /// The tour window, while a tour is open.
    pub fn ui(&mut self, state: &mut UiState, lab: &LabCtx<'_>, ctx: &egui::Context) {
        let Some(index) = state.tour_step else {
            return;
        };
        let Some(step) = self.tour.steps.get(index).cloned() else {
            return;
        };
        let count = self.tour.steps.len();
        let lang = lab.lang;
        let mut next = None;
        let mut open = true;
        egui::Window::new(RichText::new(self.tour.title.get(lang)).strong())
            .id(egui::Id::unique("tour"))
            .open(&mut open)
            .collapsible(true)
            .resizable(true)
            .default_width(420.0)
            .anchor(egui::Align2::LEFT_BOTTOM, egui::vec2(12.0, -12.0))
            .show(ctx, |ui| {
                ui.label(RichText::new(step.title.get(lang)).heading());
                ui.label(step.text.get(lang));
                ui.label(
                    RichText::new(lang.fill("This step's address: #{}", &[&step.address]))
                        .small()
                        .weak(),
                );
                ui.label(
                    RichText::new(lang.tr(
                        "Each step sets the lab to its own state; closing the tour brings back \
                         your angles and settings as they were before it.",
                    ))
                    .small()
                    .weak(),
                );
                // Last, at the window's anchored bottom edge: Back and Next stay where they are
                // from step to step, however long a step's text.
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
                    ui.label(
                        RichText::new(lang.fill("step {} of {}", &[&(index + 1), &count])).weak(),
                    );
                });
            });
        if let Some(i) = next {
            self.go_to(state, i);
        }
        if !open {
            self.close(state);
        }
    }
}
