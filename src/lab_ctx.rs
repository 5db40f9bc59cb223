//! What a panel is given besides the state it shows and changes: this frame's context — the
//! language, the numbers of the state's parameters, how much background work the frame may
//! take. Panels that take a [`LabCtx`] and `&mut` [`crate::state::UiState`] (rather than the
//! whole app) cannot reach what is not theirs.

use crate::i18n::Lang;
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
}
