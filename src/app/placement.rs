//! Where the shell puts each panel in a frame, for the window's arrangement
//! ([`crate::arrangement`]), and the context each panel is given ([`Shared::ctx`]).

use eframe::egui;

use crate::arrangement::{Arrangement, ContentWidth, LayoutRects, Tab, narrow_view_height};
use crate::clock::now_ms;
use crate::files::Inbox;
use crate::i18n::Lang;
use crate::lab_ctx::{LabCtx, Outbox};
use crate::panels::{self, Panels};
use crate::params::Params;
use crate::readout::Readout;
use crate::state::UiState;
use crate::state::measured::Measured;

/// Places every panel for `arrangement` — the toolbar, then the angles, the analysis and the
/// view where the arrangement puts them — and returns where they went and the milliseconds
/// spent in the angles panel, the analysis panel and the view.
pub fn place(
    state: &mut UiState,
    panels: &mut Panels,
    shared: &mut Shared<'_>,
    ui: &mut egui::Ui,
    arrangement: Arrangement,
) -> (LayoutRects, [f64; 3]) {
    let window = ui.max_rect();
    let mut rects = LayoutRects {
        arrangement,
        window,
        ..LayoutRects::default()
    };
    rects.toolbar = egui::Panel::top("toolbar")
        .show(ui, |ui| {
            let ctx = shared.ctx(state, ui);
            panels::toolbar::ui(state, &ctx, ui, arrangement, &mut panels.help_open);
        })
        .response
        .rect;
    let times = match arrangement {
        Arrangement::Wide | Arrangement::Medium => {
            side_by_side(state, panels, shared, ui, &mut rects)
        }
        Arrangement::Narrow => stacked(state, panels, shared, ui, &mut rects),
    };
    (rects, times)
}

/// A scroll area that fills its panel. It scrolls both ways: content wider than the panel
/// (a Russian label, a matrix) scrolls sideways instead of widening the panel, so a panel's
/// width is its default for the arrangement or what the user dragged it to, and nothing in it
/// or beside it moves when its content changes (issue 17, item 3). Text wraps at the width.
fn scrolled(id: &'static str) -> egui::ScrollArea {
    egui::ScrollArea::both().id_salt(id).auto_shrink(false)
}

/// The 3D view, with the calibration's, the survey's or the Live tab's captured stations when
/// that tab is shown; returns where it was drawn.
fn view(
    state: &mut UiState,
    panels: &mut Panels,
    shared: &mut Shared<'_>,
    ui: &mut egui::Ui,
) -> egui::Rect {
    let ctx = shared.ctx(state, ui);
    let stations = match state.analysis.shown {
        crate::analysis::Analysis::Calibration => panels
            .calibration
            .run
            .as_ref()
            .map(|r| r.stations.orientations())
            .unwrap_or_default(),
        crate::analysis::Analysis::Survey => panels.survey.orientations(),
        crate::analysis::Analysis::Live => panels.live.station_orientations(),
        _ => Vec::new(),
    };
    panels.view.ui(state, &ctx, ui, &stations)
}

/// The wide and medium arrangements: the angles on the left, the analysis on the right (or
/// below), the view in the middle. Returns the milliseconds spent in each.
fn side_by_side(
    state: &mut UiState,
    panels: &mut Panels,
    shared: &mut Shared<'_>,
    ui: &mut egui::Ui,
    rects: &mut LayoutRects,
) -> [f64; 3] {
    let (arrangement, window) = (rects.arrangement, rects.window);
    let side_max = (window.width() * arrangement.side_panel_max_fraction()).max(200.0);
    let mut times = [0.0; 3];
    let t = now_ms();
    let mut open = state.panels.controls_open;
    rects.controls = egui::Panel::left("controls")
        .resizable(true)
        // Wide enough for every English slider label beside its slider.
        .default_size(if arrangement == Arrangement::Wide {
            350.0
        } else {
            330.0
        })
        .size_range(220.0..=side_max)
        .show_collapsible(ui, &mut open, |ui| {
            let shown = scrolled("controls").show(ui, |ui| {
                let ctx = shared.ctx(state, ui);
                panels.controls.ui(state, &ctx, ui);
            });
            rects.controls_content = Some(ContentWidth::of(&shown));
        })
        .map(|r| r.response.rect);
    state.panels.controls_open = open;
    times[0] = now_ms() - t;
    let t = now_ms();
    let mut open = state.panels.readouts_open;
    let readouts = if arrangement == Arrangement::Wide {
        egui::Panel::right("readouts")
            .resizable(true)
            // Wide enough for the error table in English beside a view of useful size.
            .default_size(460.0)
            .size_range(260.0..=side_max)
    } else {
        let height = window.height();
        egui::Panel::bottom("readouts below")
            .resizable(true)
            .default_size(height * 0.38)
            .size_range(120.0..=height * 0.55)
    };
    rects.readouts = readouts
        .show_collapsible(ui, &mut open, |ui| {
            // The tab bar stays put; only the tab's content scrolls.
            Panels::analysis_tabs(state, shared.lang, ui);
            scrolled("readouts").show(ui, |ui| {
                let ctx = shared.ctx(state, ui);
                panels.analysis_tab(state, &ctx, ui);
            });
        })
        .map(|r| r.response.rect);
    state.panels.readouts_open = open;
    times[1] = now_ms() - t;
    let t = now_ms();
    egui::CentralPanel::default().show(ui, |ui| {
        rects.view = view(state, panels, shared, ui);
    });
    times[2] = now_ms() - t;
    times
}

/// The narrow arrangement: the view on top, the angles or the analysis (a tab) below.
/// Returns the milliseconds spent in each.
fn stacked(
    state: &mut UiState,
    panels: &mut Panels,
    shared: &mut Shared<'_>,
    ui: &mut egui::Ui,
    rects: &mut LayoutRects,
) -> [f64; 3] {
    let window = rects.window;
    let mut times = [0.0; 3];
    let t = now_ms();
    egui::Panel::top("view on top")
        .resizable(false)
        .exact_size(narrow_view_height(window.height()))
        .show(ui, |ui| rects.view = view(state, panels, shared, ui));
    times[2] = now_ms() - t;
    let t = now_ms();
    let tab = state.panels.tab;
    let below = egui::CentralPanel::default()
        .show(ui, |ui| {
            if tab == Tab::Readouts {
                // The tab bar stays put; only the tab's content scrolls.
                Panels::analysis_tabs(state, shared.lang, ui);
            }
            let shown = scrolled("tab").show(ui, |ui| {
                let ctx = shared.ctx(state, ui);
                match tab {
                    Tab::Angles => panels.controls.ui(state, &ctx, ui),
                    Tab::Readouts => panels.analysis_tab(state, &ctx, ui),
                }
            });
            if tab == Tab::Angles {
                rects.controls_content = Some(ContentWidth::of(&shown));
            }
        })
        .response
        .rect;
    match tab {
        Tab::Angles => rects.controls = Some(below),
        Tab::Readouts => rects.readouts = Some(below),
    }
    times[usize::from(tab == Tab::Readouts)] = now_ms() - t;
    times
}

/// What every panel's context is made from: borrowed from the shell for one frame's panels.
pub struct Shared<'a> {
    /// The UI's language.
    pub lang: Lang,
    /// The readout, refreshed for each panel.
    pub readout: &'a mut Readout,
    /// What `readout` is of.
    pub readout_of: &'a mut ReadoutOf,
    /// Where the panels post.
    pub outbox: &'a Outbox,
    /// Where file pickers put what they read.
    pub inbox: &'a Inbox,
}

impl Shared<'_> {
    /// The context for a panel about to draw into `ui`, with the readout of the state's
    /// parameters and measured readings as they are now (a panel drawn earlier this frame may
    /// have moved them).
    pub fn ctx(&mut self, state: &UiState, ui: &egui::Ui) -> LabCtx<'_> {
        refresh(
            self.readout,
            self.readout_of,
            &(state.params, state.measured),
        );
        LabCtx {
            lang: self.lang,
            readout: self.readout,
            work_budget_ms: crate::clock::frame_work_budget_ms(ui),
            outbox: self.outbox,
            inbox: self.inbox,
        }
    }
}

/// What a readout is of: the parameters, and the measured readings shown in place of the
/// simulated ones.
pub type ReadoutOf = (Params, Option<Measured>);

/// `readout`, recomputed if it is not of `of` (`readout_of`).
pub fn refresh<'a>(
    readout: &'a mut Readout,
    readout_of: &mut ReadoutOf,
    of: &ReadoutOf,
) -> &'a Readout {
    if readout_of != of {
        *readout = Readout::of(&of.0, of.1.as_ref());
        *readout_of = *of;
    }
    readout
}
