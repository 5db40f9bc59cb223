//! Guided tours: a tour is data — a JSON file of steps, each a title, an address (the state
//! of the lab it shows, as a link would set it) and a few sentences — so a teacher can write
//! another and drop it onto the lab. The default tour is `tour/default.json`.
//!
//! ```json
//! {"title": "…", "steps": [{"title": "…", "address": "analysis=map&beta1=45", "text": "…"}]}
//! ```
//!
//! Every title and text is either a string (one language) or `{"en": "…", "ru": "…"}`; the
//! lab shows the UI's language where the file has it, else English.

use serde_json::Value;

use crate::i18n::Lang;
use crate::state::UiState;

/// A tour's text, in English and, where the file gives it, Russian.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Localized {
    /// The English (or the only) text.
    pub en: String,
    /// The Russian, if the file has it.
    pub ru: Option<String>,
}

impl Localized {
    /// The text in `lang`, or the English where the file has no Russian.
    #[must_use]
    pub fn get(&self, lang: Lang) -> &str {
        match lang {
            Lang::Ru => self.ru.as_deref().unwrap_or(&self.en),
            Lang::En => &self.en,
        }
    }

    /// A string, or an object with a string `en` and optionally `ru`.
    fn from_json(value: &Value) -> Option<Self> {
        match value {
            Value::String(en) => Some(Self {
                en: en.clone(),
                ru: None,
            }),
            Value::Object(map) => {
                let en = map.get("en")?.as_str()?.to_owned();
                let ru = match map.get("ru") {
                    None => None,
                    Some(v) => Some(v.as_str()?.to_owned()),
                };
                Some(Self { en, ru })
            }
            _ => None,
        }
    }
}

/// One step of a tour.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Step {
    /// Its heading.
    pub title: Localized,
    /// The lab's state at this step, as an address (applied to the defaults).
    pub address: String,
    /// What to look at.
    pub text: Localized,
}

/// Why a text is not a tour.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TourError {
    /// Not JSON (the parser's own words).
    #[error("not valid JSON: {0}")]
    NotJson(String),
    /// JSON without a list of steps.
    #[error("not a tour: a tour file is an object with a list of \"steps\"")]
    NotATour,
    /// An empty list of steps.
    #[error("the tour has no steps")]
    NoSteps,
    /// A step without its title, address or text.
    #[error("step {step} has no \"{key}\" (a string{})", if *key == "address" { "" } else { ", or {\"en\": …, \"ru\": …}" })]
    Missing {
        /// The step, from 1.
        step: usize,
        /// The missing key.
        key: &'static str,
    },
    /// A step whose address the lab does not take.
    #[error("step {step}'s address: {error}")]
    BadAddress {
        /// The step, from 1.
        step: usize,
        /// The address's first problem.
        error: crate::params::ParamError,
    },
}

/// A tour: a title and its steps.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Tour {
    /// Its title.
    pub title: Localized,
    /// The steps, in order (at least one).
    pub steps: Vec<Step>,
}

/// The tour the lab comes with.
pub const DEFAULT_TOUR: &str = include_str!("../tour/default.json");

impl Tour {
    /// The lab's own tour.
    ///
    /// # Panics
    /// Never: a test parses `tour/default.json` and checks every step's address.
    #[must_use]
    pub fn default_tour() -> Self {
        Self::parse(DEFAULT_TOUR).unwrap_or_else(|_| Self {
            title: Localized::default(),
            steps: Vec::new(),
        })
    }

    /// Reads a tour file, and checks that every step's address is one the lab takes.
    ///
    /// # Errors
    /// [`TourError`], naming the problem: not JSON, not a tour (no `steps`), a step without a
    /// title, address or text, or an address with a bad key (its step and the key named).
    pub fn parse(text: &str) -> Result<Self, TourError> {
        let value: Value =
            serde_json::from_str(text).map_err(|e| TourError::NotJson(e.to_string()))?;
        let steps = value
            .get("steps")
            .and_then(Value::as_array)
            .ok_or(TourError::NotATour)?;
        if steps.is_empty() {
            return Err(TourError::NoSteps);
        }
        let missing = |key: &'static str, i: usize| TourError::Missing { step: i + 1, key };
        let text_of = |v: &Value, key: &'static str, i: usize| {
            v.get(key)
                .and_then(Localized::from_json)
                .ok_or_else(|| missing(key, i))
        };
        let address_of = |v: &Value, i: usize| {
            v.get("address")
                .and_then(Value::as_str)
                .map(str::to_owned)
                .ok_or_else(|| missing("address", i))
        };
        let steps = steps
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let step = Step {
                    title: text_of(s, "title", i)?,
                    address: address_of(s, i)?,
                    text: text_of(s, "text", i)?,
                };
                let mut state = UiState::default();
                if let Some(e) = crate::address::apply(&mut state, &step.address).first() {
                    return Err(TourError::BadAddress {
                        step: i + 1,
                        error: e.clone(),
                    });
                }
                Ok(step)
            })
            .collect::<Result<Vec<_>, TourError>>()?;
        Ok(Self {
            title: value
                .get("title")
                .and_then(Localized::from_json)
                .unwrap_or_else(|| Localized {
                    en: "A tour".to_owned(),
                    ru: Some("Экскурсия".to_owned()),
                }),
            steps,
        })
    }

    /// Whether `text` looks like a tour file rather than a layout file (it has `steps`).
    #[must_use]
    pub fn is_tour_file(text: &str) -> bool {
        serde_json::from_str::<Value>(text).is_ok_and(|v| v.get("steps").is_some())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_tour_parses_and_every_address_applies_cleanly() {
        let tour = Tour::parse(DEFAULT_TOUR).expect("the default tour parses");
        assert!(
            (6..=10).contains(&tour.steps.len()),
            "{} steps",
            tour.steps.len()
        );
        for step in &tour.steps {
            let mut state = UiState::default();
            assert_eq!(
                crate::address::apply(&mut state, &step.address),
                vec![],
                "{}",
                step.title.en
            );
            for text in [&step.title, &step.text] {
                let ru = text.ru.as_deref().unwrap_or_default();
                assert!(
                    ru.chars().any(|c| matches!(c, 'а'..='я')),
                    "{}: no Russian",
                    text.en
                );
            }
            assert!(
                step.text.en.len() > 80,
                "{}: a few sentences",
                step.title.en
            );
            assert!(step.text.get(Lang::Ru).len() > 80, "{}", step.title.en);
        }
        assert!(tour.title.ru.is_some());
        assert!(Tour::is_tour_file(DEFAULT_TOUR));
        assert!(!Tour::is_tour_file(r#"{"beta1": 30}"#));
    }

    #[test]
    fn a_tour_in_one_language_is_shown_in_it() {
        let tour = Tour::parse(
            r#"{"title": "Poles", "steps": [{"title": "One", "address": "dip=89",
                "text": {"en": "English", "ru": "Русский"}}]}"#,
        )
        .expect("parses");
        assert_eq!(tour.title.get(Lang::Ru), "Poles", "no Russian: the English");
        assert_eq!(tour.steps[0].text.get(Lang::Ru), "Русский");
        assert_eq!(tour.steps[0].text.get(Lang::En), "English");
    }

    #[test]
    fn a_broken_tour_is_named() {
        for (text, why) in [
            ("{", "not valid JSON"),
            (r#"{"beta1": 3}"#, "not a tour"),
            (r#"{"steps": []}"#, "no steps"),
            (
                r#"{"steps": [{"title": "a", "text": "b"}]}"#,
                "step 1 has no \"address\"",
            ),
            (
                r#"{"steps": [{"title": {"ru": "а"}, "address": "alpha=1", "text": "b"}]}"#,
                "step 1 has no \"title\" (a string, or {\"en\"",
            ),
            (
                r#"{"steps": [{"title": "a", "address": "alpha=1", "text": "b"}, {"title": "c", "address": "theta=500", "text": "d"}]}"#,
                "step 2's address: `theta` = 500°",
            ),
        ] {
            let err = Tour::parse(text).unwrap_err();
            assert!(err.to_string().contains(why), "{text}: {err}");
            let ru = crate::messages::tour_error(Lang::Ru, &err);
            assert!(ru.chars().any(|c| matches!(c, 'а'..='я')), "{ru}");
        }
    }
}
