//! One module per panel. A panel with state of its own is a struct (gathered in [`Panels`])
//! whose `ui(&mut self, state, ctx, ui)` shows and changes the plain [`UiState`], given this
//! frame's [`LabCtx`]; a panel without is a function of the same. No panel sees the app:
//! what only the shell can do (an export, a reset) is posted to the context's outbox. Where a
//! panel is placed is [`crate::arrangement`]'s business, not theirs.

pub mod axes;
pub mod budget;
pub mod calibration;
pub mod calibration_results;
pub mod compare;
pub mod controls;
pub mod equations;
pub mod export_menu;
pub mod file_menu;
pub mod help;
pub mod housing;
pub mod legend;
pub mod live;
pub mod map;
pub mod notices;
pub mod place;
pub mod readouts;
pub mod rotations;
pub mod singular;
pub mod survey;
pub mod sweep;
pub mod toolbar;
pub mod tour;
pub mod typed;
pub mod view;

use eframe::egui;

use crate::analysis::Analysis;
use crate::lab_ctx::LabCtx;
use crate::state::UiState;

/// Every panel's own state: what only that panel uses (a job, a texture, a player), kept
/// apart from the plain [`UiState`] that every panel shows and changes.
#[derive(Default)]
pub struct Panels {
    /// The angles panel.
    pub controls: controls::Controls,
    /// The Readouts tab (the equation a hovered readout came from).
    pub readouts: readouts::Readouts,
    /// The Rotations tab (playing the walk through the rotations).
    pub rotations: rotations::Rotations,
    /// The Sweep tab.
    pub sweep: sweep::Sweep,
    /// The Map tab.
    pub map: map::Map,
    /// The Budget tab.
    pub budget: budget::Budget,
    /// The Housing tab.
    pub housing: housing::Housing,
    /// The Calibration tab.
    pub calibration: calibration::Calibration,
    /// The Live tab (the stream runs whichever tab is shown).
    pub live: live::Live,
    /// The Survey tab.
    pub survey: survey::Survey,
    /// The Compare tab.
    pub compare: compare::Compare,
    /// The 3D view.
    pub view: view::View,
    /// The tour window.
    pub tour: tour::TourWindow,
    /// Whether the help overlay is open.
    pub help_open: bool,
}

impl Panels {
    /// Forgets the analyses' results, for *Reset everything*: the budget's run, the
    /// calibration's fit and file, the survey and the live stations. Every panel is named, so that a new one cannot be
    /// forgotten here; the others keep only caches of the state (recomputed when it changes)
    /// or what is the user's rather than the state's.
    pub fn reset_results(&mut self) {
        let Self {
            controls: _,  // where the sliders were drawn
            readouts: _,  // the equation hovered
            rotations: _, // the player (the walk itself is in the state)
            sweep: _,     // a cache of the state's curves
            map: _,       // a cache of the state's map
            budget,
            housing: _, // a cache of the state's curve
            calibration,
            live, // its stations; a reset turns its source off through the state
            survey,
            compare: _, // a cache of the state's candidates' runs
            view: _,    // the renderer
            tour,
            help_open: _,
        } = self;
        // The tour opened stays (its step is in the state); what it would bring back goes, so
        // that closing it cannot undo the reset.
        tour.before = None;
        *budget = budget::Budget::default();
        *calibration = calibration::Calibration::default();
        *survey = survey::Survey::default();
        live.forget_stations();
    }

    /// The analysis panel's row of tabs (readouts, rotations, sweep, map, budget, housing,
    /// calibration, survey, live, compare), above the scrolled content so that it does not
    /// move with it.
    pub fn analysis_tabs(state: &mut UiState, lang: crate::i18n::Lang, ui: &mut egui::Ui) {
        // Wrapped, not cut: eight tabs are wider than a narrow panel.
        ui.horizontal_wrapped(|ui| {
            for tab in Analysis::ALL {
                ui.selectable_value(&mut state.analysis.shown, tab, lang.tr(tab.title()));
            }
        });
        ui.separator();
    }

    /// The analysis tab chosen ([`Panels::analysis_tabs`]).
    pub fn analysis_tab(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        match state.analysis.shown {
            Analysis::Readouts => self.readouts.ui(state, ctx, ui),
            Analysis::Rotations => self.rotations.ui(state, ctx, ui),
            Analysis::Sweep => self.sweep.ui(state, ctx, ui),
            Analysis::Map => self.map.ui(state, ctx, ui),
            Analysis::Budget => self.budget.ui(state, ctx, ui),
            Analysis::Housing => self.housing.ui(state, ctx, ui),
            Analysis::Calibration => self.calibration.ui(state, ctx, ui),
            Analysis::Live => {
                self.live.ui(state, ctx, ui);
                if let Some(file) = self.live.to_calibration.take() {
                    self.calibration.take_file(file);
                }
            }
            Analysis::Survey => {
                // *Calibrate from these stations*: the Survey tab hands them over.
                if let Some(stations) = self.survey.ui(state, ctx, ui) {
                    self.calibration.take_file(stations);
                }
            }
            Analysis::Compare => self.compare.ui(state, ctx, ui),
        }
    }
}

/// The height of a scroll area's horizontal bar, which floats over the content: the room a
/// table that scrolls sideways leaves under its last row, so that the bar covers no part of it
/// (a click there would move the bar instead of reaching the row).
#[must_use]
pub fn scroll_bar_room(ui: &egui::Ui) -> f32 {
    let bar = &ui.spacing().scroll;
    bar.bar_inner_margin + bar.bar_width + bar.bar_outer_margin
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
