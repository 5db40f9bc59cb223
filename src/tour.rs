//! Guided tours: a tour is data — a JSON file of steps, each a title, an address (the state
//! of the lab it shows, as a link would set it) and a few sentences — so a teacher can write
//! another and drop it onto the lab. The default tour is `tour/default.json`.
//!
//! ```json
//! {"title": "…", "steps": [{"title": "…", "address": "analysis=map&beta1=45", "text": "…"}]}
//! ```

use serde_json::Value;

use crate::app::UiState;

/// One step of a tour.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Step {
    /// Its heading.
    pub title: String,
    /// The lab's state at this step, as an address (applied to the defaults).
    pub address: String,
    /// What to look at.
    pub text: String,
}

/// A tour: a title and its steps.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Tour {
    /// Its title.
    pub title: String,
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
            title: String::new(),
            steps: Vec::new(),
        })
    }

    /// Reads a tour file, and checks that every step's address is one the lab takes.
    ///
    /// # Errors
    /// A message naming the problem: not JSON, not a tour (no `steps`), a step without a
    /// title, address or text, or an address with a bad key (its step and the key named).
    pub fn parse(text: &str) -> Result<Self, String> {
        let value: Value =
            serde_json::from_str(text).map_err(|e| format!("not valid JSON: {e}"))?;
        let steps = value
            .get("steps")
            .and_then(Value::as_array)
            .ok_or("not a tour: a tour file is an object with a list of \"steps\"")?;
        if steps.is_empty() {
            return Err("the tour has no steps".to_owned());
        }
        let text_of = |v: &Value, key: &str, i: usize| {
            v.get(key)
                .and_then(Value::as_str)
                .map(str::to_owned)
                .ok_or_else(|| format!("step {} has no \"{key}\" (a string)", i + 1))
        };
        let steps = steps
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let step = Step {
                    title: text_of(s, "title", i)?,
                    address: text_of(s, "address", i)?,
                    text: text_of(s, "text", i)?,
                };
                let mut state = UiState::default();
                if let Some(e) = crate::address::apply(&mut state, &step.address).first() {
                    return Err(format!("step {}'s address: {e}", i + 1));
                }
                Ok(step)
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(Self {
            title: value
                .get("title")
                .and_then(Value::as_str)
                .unwrap_or("A tour")
                .to_owned(),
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
                step.title
            );
            assert!(step.text.len() > 80, "{}: a few sentences", step.title);
        }
        assert!(Tour::is_tour_file(DEFAULT_TOUR));
        assert!(!Tour::is_tour_file(r#"{"beta1": 30}"#));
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
                r#"{"steps": [{"title": "a", "address": "alpha=1", "text": "b"}, {"title": "c", "address": "theta=500", "text": "d"}]}"#,
                "step 2's address: `theta` = 500°",
            ),
        ] {
            let err = Tour::parse(text).unwrap_err();
            assert!(err.contains(why), "{text}: {err}");
        }
    }
}
