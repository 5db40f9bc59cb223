//! Which language the UI speaks — plain data, below everything — and [`tx`], the mark on
//! English text that is translated where it is shown. What each language says (the Russian
//! table, `tr`, `fill`) is [`crate::i18n`]'s.

/// The UI's language.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Lang {
    /// English (the default where the system's language is not Russian).
    #[default]
    En,
    /// Russian, the paper's language.
    Ru,
}

/// Marks English text that is translated elsewhere (where it is shown), so the tests that
/// look for text without Russian find it. Returns its argument.
#[must_use]
pub const fn tx(english: &'static str) -> &'static str {
    english
}

impl Lang {
    /// Both languages, in the order the switch shows them.
    pub const ALL: [Self; 2] = [Self::En, Self::Ru];

    /// `en` or `ru`, as in the address.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::En => "en",
            Self::Ru => "ru",
        }
    }

    /// The language's own name for itself, for the switch.
    #[must_use]
    pub const fn endonym(self) -> &'static str {
        match self {
            Self::En => "English",
            Self::Ru => "Русский",
        }
    }

    /// The language named `name` (`en` or `ru`).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "en" => Some(Self::En),
            "ru" => Some(Self::Ru),
            _ => None,
        }
    }

    /// The language of a locale tag (`ru`, `ru-RU`, `ru_RU.UTF-8`, `en-GB`…): Russian for
    /// Russian, English for everything else.
    #[must_use]
    pub fn from_locale(tag: &str) -> Self {
        let primary = tag.split(['-', '_', '.']).next().unwrap_or_default();
        if primary.eq_ignore_ascii_case("ru") {
            Self::Ru
        } else {
            Self::En
        }
    }
}
