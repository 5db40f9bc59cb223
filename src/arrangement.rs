//! Where each panel goes on the window (not the model's `Layout`, where the fluxgates go in the housing): one place decides, for every window size, where each panel goes, so
//! that the 3D view is never covered and no widget is cut off. Panels only draw into the
//! `Ui` they are given ([`crate::panels`]); this module gives it to them.
//!
//! - **Wide** (≥ [`Arrangement::WIDE_FROM`] points): angles left, view centre, readouts right.
//! - **Medium**: angles left, readouts in a bottom panel under the view.
//! - **Narrow** (< [`Arrangement::NARROW_BELOW`] points, a phone held upright): one column,
//!   the view on top and the panels as tabs below it, scrolling.
//!
//! Side panels are resizable and collapsible (toolbar buttons, `[` and `]`); their largest
//! sizes are fractions of the window, so the view always keeps most of it.

use eframe::egui;

/// How the window is divided.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arrangement {
    /// Angles left, view centre, readouts right.
    Wide,
    /// Angles left; view above, readouts below.
    Medium,
    /// One column: view on top, the panels as tabs below.
    Narrow,
}

impl Arrangement {
    /// Below this width (points) the layout is one column.
    pub const NARROW_BELOW: f32 = 700.0;
    /// From this width (points) both side panels fit beside a view of useful size.
    pub const WIDE_FROM: f32 = 1200.0;

    /// The arrangement for a window `width` points wide.
    ///
    /// ```
    /// use fluxgate_lab::arrangement::Arrangement;
    /// assert_eq!(Arrangement::for_width(1440.0), Arrangement::Wide);
    /// assert_eq!(Arrangement::for_width(1024.0), Arrangement::Medium);
    /// assert_eq!(Arrangement::for_width(412.0), Arrangement::Narrow);
    /// ```
    #[must_use]
    pub fn for_width(width: f32) -> Self {
        if width < Self::NARROW_BELOW {
            Self::Narrow
        } else if width < Self::WIDE_FROM {
            Self::Medium
        } else {
            Self::Wide
        }
    }

    /// `wide`, `medium` or `narrow`, as reported to scripts.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Wide => "wide",
            Self::Medium => "medium",
            Self::Narrow => "narrow",
        }
    }

    /// The largest width of a side panel, as a fraction of the window's width.
    #[must_use]
    pub const fn side_panel_max_fraction(self) -> f32 {
        match self {
            Self::Wide => 0.34,
            Self::Medium | Self::Narrow => 0.42,
        }
    }
}

pub use crate::state::panels::{PanelState, Tab};

/// Where everything was drawn in the last frame, in points: for tests, and for scripts
/// through `window.fluxgateLab.layout()`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LayoutRects {
    /// The arrangement in force.
    pub arrangement: Arrangement,
    /// The whole window (the egui content rectangle).
    pub window: egui::Rect,
    /// The toolbar along the top.
    pub toolbar: egui::Rect,
    /// The angles panel, when shown.
    pub controls: Option<egui::Rect>,
    /// The readouts panel, when shown.
    pub readouts: Option<egui::Rect>,
    /// The 3D view's drawing area.
    pub view: egui::Rect,
    /// The angles panel's content, when shown: how wide it was laid out against how wide
    /// the panel shows it. Wider than shown means something in it is clipped.
    pub controls_content: Option<ContentWidth>,
}

/// How wide a scrolling panel's content was laid out, and how wide the panel shows it (points).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContentWidth {
    /// The width the content took.
    pub content: f32,
    /// The width the panel shows.
    pub visible: f32,
}

impl ContentWidth {
    /// The widths of a vertical scroll area's content and of what it shows.
    #[must_use]
    pub fn of<R>(output: &egui::scroll_area::ScrollAreaOutput<R>) -> Self {
        Self {
            content: output.content_size.x,
            visible: output.inner_rect.width(),
        }
    }

    /// Whether the content fits (to half a point).
    #[must_use]
    pub fn fits(self) -> bool {
        self.content <= self.visible + 0.5
    }
}

impl Default for LayoutRects {
    fn default() -> Self {
        Self {
            arrangement: Arrangement::Wide,
            window: egui::Rect::NOTHING,
            toolbar: egui::Rect::NOTHING,
            controls: None,
            readouts: None,
            view: egui::Rect::NOTHING,
            controls_content: None,
        }
    }
}

/// The 3D view's height in the narrow layout: most of a phone's screen, never a sliver.
#[must_use]
pub fn narrow_view_height(window_height: f32) -> f32 {
    (window_height * 0.45).clamp(200.0, 560.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::float_cmp)] // exact by construction (a product and two clamps)
    fn every_width_has_one_arrangement_and_the_edges_are_where_documented() {
        assert_eq!(Arrangement::for_width(360.0), Arrangement::Narrow);
        assert_eq!(Arrangement::for_width(699.9), Arrangement::Narrow);
        assert_eq!(Arrangement::for_width(700.0), Arrangement::Medium);
        assert_eq!(Arrangement::for_width(1199.0), Arrangement::Medium);
        assert_eq!(Arrangement::for_width(1200.0), Arrangement::Wide);
        assert_eq!(Arrangement::for_width(2560.0), Arrangement::Wide);
        assert_eq!(narrow_view_height(640.0), 288.0);
        assert_eq!(narrow_view_height(300.0), 200.0);
        assert_eq!(narrow_view_height(3000.0), 560.0);
    }
}
