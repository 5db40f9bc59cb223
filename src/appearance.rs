//! Theme and lecture mode: how the lab looks, for a laptop, a projector or the back row.

use eframe::egui;
use serde::{Deserialize, Serialize};

use crate::scene::Palette;

/// The colour theme.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Theme {
    /// Light text on dark panels (the default where the system has no preference).
    #[default]
    Dark,
    /// Dark text on light panels: projectors wash dark themes out.
    Light,
}

impl Theme {
    /// `dark` or `light`, as in the address.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Dark => "dark",
            Self::Light => "light",
        }
    }

    /// The theme named `name` (`dark` or `light`).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "dark" => Some(Self::Dark),
            "light" => Some(Self::Light),
            _ => None,
        }
    }

    /// The 3D view's colours for this theme.
    #[must_use]
    pub const fn palette(self) -> &'static Palette {
        match self {
            Self::Dark => &Palette::DARK,
            Self::Light => &Palette::LIGHT,
        }
    }

    fn egui(self) -> egui::Theme {
        match self {
            Self::Dark => egui::Theme::Dark,
            Self::Light => egui::Theme::Light,
        }
    }
}

/// How the lab looks (and sounds, and which language it speaks). Part of the UI state; the
/// address keys are `theme=light|dark`, `lecture=1|0`, `speak=1|0` and `lang=en|ru`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct Appearance {
    /// The theme; `None` follows the system's (the browser's) preference.
    pub theme: Option<Theme>,
    /// Lecture mode: larger text and thicker lines for the back row, less on screen.
    pub lecture: bool,
    /// Read the focused control aloud (egui's screen-reader output; in the browser through
    /// its speech synthesis, since eframe's web backend has no AccessKit yet).
    pub speak: bool,
    /// The UI's language; `None` follows the system's (the browser's) language.
    pub lang: Option<crate::i18n::Lang>,
}

impl Appearance {
    /// egui's zoom in lecture mode.
    pub const LECTURE_ZOOM: f32 = 1.5;
    /// How much thicker the 3D view's vectors are in lecture mode.
    pub const LECTURE_THICKNESS: f32 = 1.8;

    /// The theme in force: the chosen one, else the system's, else dark.
    #[must_use]
    pub fn theme(&self, ctx: &egui::Context) -> Theme {
        self.theme.unwrap_or(match ctx.system_theme() {
            Some(egui::Theme::Light) => Theme::Light,
            _ => Theme::Dark,
        })
    }

    /// The zoom factor this appearance asks of egui.
    #[must_use]
    pub const fn zoom(&self) -> f32 {
        if self.lecture {
            Self::LECTURE_ZOOM
        } else {
            1.0
        }
    }

    /// The 3D view's line-thickness factor.
    #[must_use]
    pub const fn thickness(&self) -> f32 {
        if self.lecture {
            Self::LECTURE_THICKNESS
        } else {
            1.0
        }
    }

    /// Makes egui look like this (theme, zoom, screen-reader output); cheap when nothing
    /// changed. `zoom_correction` multiplies the zoom (the page glue's fix for a browser whose
    /// pixel ratio disagrees with its canvas; 1 otherwise).
    pub fn apply(&self, ctx: &egui::Context, zoom_correction: f32) {
        let theme = self.theme(ctx).egui();
        if ctx.theme() != theme {
            ctx.set_theme(theme);
        }
        let zoom = self.zoom() * zoom_correction;
        if (ctx.zoom_factor() - zoom).abs() > f32::EPSILON {
            ctx.set_zoom_factor(zoom);
        }
        if ctx.options(|o| o.screen_reader) != self.speak {
            ctx.options_mut(|o| o.screen_reader = self.speak);
        }
    }
}
