//! Which panels are open, and which one the narrow layout shows: plain state, not in the
//! address (a link or a reload opens them as the defaults). Where the panels go is
//! [`crate::arrangement`]'s.

/// Which panel the narrow layout shows under the view.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Tab {
    /// The sliders.
    #[default]
    Angles,
    /// The readouts.
    Readouts,
}

/// Which side panels are open (and the narrow layout's tab).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PanelState {
    /// The angles panel (left).
    pub controls_open: bool,
    /// The readouts panel (right, or below the view).
    pub readouts_open: bool,
    /// The tab shown in the narrow layout.
    pub tab: Tab,
}

impl Default for PanelState {
    fn default() -> Self {
        Self {
            controls_open: true,
            readouts_open: true,
            tab: Tab::Angles,
        }
    }
}
