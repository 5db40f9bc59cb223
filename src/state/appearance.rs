//! How the lab looks, sounds and speaks — the theme, lecture mode, the screen reader, the
//! language — as plain data, with its address keys (`theme`, `lecture`, `speak`, `lang`).
//! Making egui look like it is [`crate::appearance`]'s.

use crate::lang::{Lang, tx};
use crate::value::{named, switch};

use super::setting::{Setting, switch_apart};

/// The colour theme.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Theme {
    /// Light text on dark panels (the default where the system has no preference).
    #[default]
    Dark,
    /// Dark text on light panels: projectors wash dark themes out.
    Light,
}

impl Theme {
    /// Both, as the address names them.
    pub const ALL: [Self; 2] = [Self::Dark, Self::Light];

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
        Self::ALL.into_iter().find(|t| t.name() == name)
    }
}

/// How the lab looks (and sounds, and which language it speaks). Part of the UI state; the
/// address keys are `theme=light|dark`, `lecture=1|0`, `speak=1|0` and `lang=en|ru`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Appearance {
    /// The theme; `None` follows the system's (the browser's) preference.
    pub theme: Option<Theme>,
    /// Lecture mode: larger text and thicker lines for the back row, less on screen.
    pub lecture: bool,
    /// Read the focused control aloud (egui's screen-reader output; in the browser through
    /// its speech synthesis, since eframe's web backend has no AccessKit yet).
    pub speak: bool,
    /// The UI's language; `None` follows the system's (the browser's) language.
    pub lang: Option<Lang>,
}

impl Appearance {
    /// egui's zoom in lecture mode.
    pub const LECTURE_ZOOM: f32 = 1.5;
    /// How much thicker the 3D view's vectors are in lecture mode.
    pub const LECTURE_THICKNESS: f32 = 1.8;

    /// The address settings: `theme`, `lecture`, `speak`, `lang`.
    pub const SETTINGS: &[Setting<Self>] = &[
        Setting::one(
            "theme",
            |a, v| {
                named(v, &Theme::ALL, Theme::name, tx("light or dark")).map(|t| a.theme = Some(t))
            },
            |a, d| chosen(a.theme, d.theme).map(|t| t.name().to_owned()),
        ),
        Setting::one(
            "lecture",
            |a, v| switch(v).map(|on| a.lecture = on),
            |a, d| switch_apart(a.lecture, d.lecture),
        ),
        Setting::one(
            "speak",
            |a, v| switch(v).map(|on| a.speak = on),
            |a, d| switch_apart(a.speak, d.speak),
        ),
        Setting::one(
            "lang",
            |a, v| named(v, &Lang::ALL, Lang::name, tx("en or ru")).map(|l| a.lang = Some(l)),
            |a, d| chosen(a.lang, d.lang).map(|l| l.name().to_owned()),
        ),
    ];

    /// The least room (points, at the lecture zoom) lecture mode leaves: the wide arrangement's
    /// width (1200, `Arrangement::WIDE_FROM`), so that the view keeps the middle
    /// with the angles and the readouts beside it, and a height that keeps the readouts' error
    /// table on screen.
    pub const LECTURE_ROOM: [f32; 2] = [1200.0, 640.0];

    /// The zoom factor this appearance asks of egui, in a window `width` × `height` points at
    /// zoom 1: 1 normally; in lecture mode the largest up to [`Self::LECTURE_ZOOM`] that still
    /// leaves [`Self::LECTURE_ROOM`], and never below 1 (issue 17, item 8: at 1.5 a 1440×900
    /// projector fell to the medium arrangement, the view small and its labels piled up).
    ///
    /// ```
    /// use fluxgate_lab::state::appearance::Appearance;
    /// let lecture = Appearance { lecture: true, ..Appearance::default() };
    /// assert_eq!(lecture.zoom_for(1920.0, 1080.0), 1.5);
    /// assert_eq!(lecture.zoom_for(1440.0, 900.0), 1.2);
    /// assert_eq!(lecture.zoom_for(1280.0, 720.0), 1.06);
    /// assert_eq!(lecture.zoom_for(800.0, 600.0), 1.0);
    /// assert_eq!(Appearance::default().zoom_for(1920.0, 1080.0), 1.0);
    /// ```
    #[must_use]
    pub fn zoom_for(&self, width: f32, height: f32) -> f32 {
        if !self.lecture {
            return 1.0;
        }
        let [w, h] = Self::LECTURE_ROOM;
        // In hundredths, rounded down: a zoom a hair too large would leave 1199.99 points.
        let fits = ((width / w).min(height / h) * 100.0).floor() / 100.0;
        if fits.is_finite() {
            fits.clamp(1.0, Self::LECTURE_ZOOM)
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
}

/// A choice to write: the one made, where it is not the default's (`None` follows the system
/// and is never written).
fn chosen<T: PartialEq + Copy>(choice: Option<T>, default: Option<T>) -> Option<T> {
    choice.filter(|&c| Some(c) != default)
}
