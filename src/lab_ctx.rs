//! What a panel is given besides the state it shows and changes: this frame's context — the
//! language, the numbers of the state's parameters, how much background work the frame may
//! take, where picked files go — and the [`Outbox`], where a panel posts what only the shell
//! can do (notices, exports, a reset, where a figure was drawn). Panels take a [`LabCtx`] and
//! `&mut` [`crate::state::UiState`], never the whole app, so they cannot reach what is not
//! theirs.

use std::cell::{Ref, RefCell, RefMut};

use eframe::egui;

use crate::export::Action;
use crate::figures::Figure;
use crate::files::Inbox;
use crate::i18n::Lang;
use crate::notice::{NoticeKind, Notices, Said};
use crate::readout::Readout;

/// This frame's context for a panel.
#[derive(Clone, Copy, Debug)]
pub struct LabCtx<'a> {
    /// The UI's language (the state's choice, else the system's).
    pub lang: Lang,
    /// Every number shown, computed by the model for the state's parameters.
    pub readout: &'a Readout,
    /// Milliseconds of background work (refinement, budgets, fits) this frame may take
    /// ([`crate::clock::frame_work_budget_ms`]).
    pub work_budget_ms: f64,
    /// What the panels post for the shell.
    pub outbox: &'a Outbox,
    /// Where a file picker puts the files it reads ([`crate::files::Inbox`]).
    pub inbox: &'a Inbox,
}

impl LabCtx<'_> {
    /// Replaces the notice from `source` by `lines` of `kind` (no lines: removes it).
    pub fn notify(&self, source: Said, kind: NoticeKind, lines: Vec<Said>) {
        self.outbox.notices().notify(source, kind, lines);
    }

    /// Asks the shell to do `action` after this frame's panels.
    pub fn export(&self, action: Action) {
        self.outbox.post(Request::Export(action));
    }

    /// Notes where `figure` was drawn into `ui` this frame (points), and whether all of it
    /// can be seen there (not scrolled or cut out of view), for its PNG.
    pub fn figure_drawn(&self, ui: &egui::Ui, figure: Figure, rect: egui::Rect) {
        let whole = ui.clip_rect().expand(0.5).contains_rect(rect);
        self.outbox.post(Request::FigureDrawn(figure, rect, whole));
    }

    /// Notes that `figure`, drawn this frame, is still being computed (a map being refined, a
    /// curve being filled in): its picture waits until it is done.
    pub fn figure_incomplete(&self, figure: Figure) {
        self.outbox.post(Request::FigureIncomplete(figure));
    }

    /// Asks the shell to put everything back as on a first visit.
    pub fn reset_everything(&self) {
        self.outbox.post(Request::ResetEverything);
    }
}

/// What a panel asks of the shell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Request {
    /// Export this (a file, or a figure's PNG).
    Export(Action),
    /// The figure was drawn here this frame (points); whether all of it can be seen.
    FigureDrawn(Figure, egui::Rect, bool),
    /// The figure drawn this frame is still being computed.
    FigureIncomplete(Figure),
    /// Reset everything (File ▸ Reset everything).
    ResetEverything,
}

/// The notices being shown, and the requests the panels posted this frame.
#[derive(Debug, Default)]
pub struct Outbox {
    notices: RefCell<Notices>,
    requests: RefCell<Vec<Request>>,
}

impl Outbox {
    /// The notices, to read, post or dismiss (not to be held across a call that posts one).
    pub fn notices(&self) -> RefMut<'_, Notices> {
        self.notices.borrow_mut()
    }

    /// The notices, to read.
    pub fn read_notices(&self) -> Ref<'_, Notices> {
        self.notices.borrow()
    }

    /// The notices, when the outbox is not shared.
    pub fn notices_mut(&mut self) -> &mut Notices {
        self.notices.get_mut()
    }

    /// Adds a request for the shell.
    pub fn post(&self, request: Request) {
        self.requests.borrow_mut().push(request);
    }

    /// Takes the requests posted so far, oldest first.
    pub fn take_requests(&mut self) -> Vec<Request> {
        std::mem::take(self.requests.get_mut())
    }
}
