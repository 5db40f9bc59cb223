//! Theme and lecture mode as egui and the 3D view take them: how the lab looks, for a laptop,
//! a projector or the back row. The choices themselves are plain state
//! ([`crate::state::appearance`]).

use eframe::egui;

use crate::scene::Palette;
pub use crate::state::appearance::{Appearance, Theme};

/// What a theme means to the 3D view and to egui.
impl Theme {
    /// The 3D view's colours for this theme.
    #[must_use]
    pub const fn palette(self) -> &'static Palette {
        match self {
            Self::Dark => &Palette::DARK,
            Self::Light => &Palette::LIGHT,
        }
    }

    const fn egui(self) -> egui::Theme {
        match self {
            Self::Dark => egui::Theme::Dark,
            Self::Light => egui::Theme::Light,
        }
    }
}

/// What an appearance asks of egui.
impl Appearance {
    /// The theme in force: the chosen one, else the system's, else dark.
    #[must_use]
    pub fn theme(&self, ctx: &egui::Context) -> Theme {
        self.theme.unwrap_or(match ctx.system_theme() {
            Some(egui::Theme::Light) => Theme::Light,
            _ => Theme::Dark,
        })
    }

    /// Makes egui look like this (theme, zoom, screen-reader output); cheap when nothing
    /// changed. `zoom_correction` multiplies the zoom (the page glue's fix for a browser whose
    /// pixel ratio disagrees with its canvas; 1 otherwise).
    pub fn apply(&self, ctx: &egui::Context, zoom_correction: f32) {
        let theme = self.theme(ctx).egui();
        if ctx.theme() != theme {
            ctx.set_theme(theme);
        }
        // The window at zoom 1 (the content rectangle is in points at the zoom in force).
        let window = ctx.content_rect().size() * ctx.zoom_factor() / zoom_correction;
        let zoom = self.zoom_for(window.x, window.y) * zoom_correction;
        if (ctx.zoom_factor() - zoom).abs() > f32::EPSILON {
            ctx.set_zoom_factor(zoom);
        }
        if ctx.options(|o| o.screen_reader) != self.speak {
            ctx.options_mut(|o| o.screen_reader = self.speak);
        }
    }
}
