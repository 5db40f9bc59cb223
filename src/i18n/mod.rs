//! English and Russian: the language of the whole UI, in one place.
//!
//! The English text is written where it is used, and is the key: `lang.tr("Angles")` is
//! `"Angles"` in English and the Russian table's entry for it in Russian. Text with values in
//! it is a template: `lang.fill("{} of {}", &[&a, &b])`, whose `{}` are filled in order (or
//! `{0}`, `{1}`… by position, where Russian needs another word order). Text that is chosen in
//! one place and translated in another is marked with [`tx`], so the tests find it.
//!
//! The Russian table is [`ru`]; it uses the paper's terms (визирный угол, зенитный угол,
//! магнитное наклонение, феррозонд…). Tests (`tests/language.rs` and this module's) fail when
//! text the code asks for has no Russian, when an entry is empty, untranslated or has other
//! placeholders than its English, and when English is left on a screen in Russian.

pub mod ru;

pub use crate::lang::{Lang, tx};
use std::collections::HashMap;
use std::fmt::Display;
use std::sync::OnceLock;

/// What each language says.
impl Lang {
    /// `english` in this language. English text that has no entry is shown as it is (and
    /// recorded, for the tests: [`missing`]).
    #[must_use]
    pub fn tr(self, english: &'static str) -> &'static str {
        match self {
            Self::En => english,
            Self::Ru => russian(english),
        }
    }

    /// Like [`Lang::tr`], for text that is not `'static` (a name from a file): its entry if
    /// it has one, else itself.
    #[must_use]
    pub fn tr_str(self, english: &str) -> &str {
        match self {
            Self::En => english,
            Self::Ru => table().get(english).copied().unwrap_or(english),
        }
    }

    /// The short form of `english` where room is scarce (a table's row names in lecture
    /// mode): its entry in [`ru::SHORT`] in Russian, else [`Lang::tr`]. English has no short
    /// forms: its words fit where they are used.
    #[must_use]
    pub fn tr_short(self, english: &'static str) -> &'static str {
        match self {
            Self::En => english,
            Self::Ru => ru::SHORT
                .iter()
                .find(|(en, _)| *en == english)
                .map_or_else(|| russian(english), |(_, short)| short),
        }
    }

    /// The template `english`, in this language, with its placeholders filled by `values`.
    #[must_use]
    pub fn fill(self, english: &'static str, values: &[&dyn Display]) -> String {
        fill(self.tr(english), values)
    }
}

/// Fills a template's placeholders: `{}` takes the next value, `{N}` the N-th (from 0);
/// `{{` and `}}` are braces. A placeholder without a value is left as it is.
#[must_use]
pub fn fill(template: &str, values: &[&dyn Display]) -> String {
    use std::fmt::Write as _;
    let mut out = String::with_capacity(template.len() + 16 * values.len());
    let mut next = 0;
    let mut rest = template;
    while let Some(open) = rest.find(['{', '}']) {
        out.push_str(&rest[..open]);
        let tail = &rest[open..];
        if tail.starts_with("{{") || tail.starts_with("}}") {
            out.push_str(&tail[..1]);
            rest = &tail[2..];
            continue;
        }
        let close = match tail.find('}') {
            Some(c) if tail.starts_with('{') => c,
            _ => {
                out.push_str(&tail[..1]);
                rest = &tail[1..];
                continue;
            }
        };
        let inside = &tail[1..close];
        let index = if inside.is_empty() {
            next += 1;
            Some(next - 1)
        } else {
            inside.parse::<usize>().ok()
        };
        match index.and_then(|i| values.get(i)) {
            Some(value) => {
                let _ = write!(out, "{value}");
            }
            None => out.push_str(&tail[..=close]),
        }
        rest = &tail[close + 1..];
    }
    out.push_str(rest);
    out
}

/// The placeholders of a template, in order (`{}` numbered by position), for the tests.
#[must_use]
pub fn placeholders(template: &str) -> Vec<usize> {
    let mut found = Vec::new();
    let mut next = 0;
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        let tail = &rest[open..];
        if let Some(after) = tail.strip_prefix("{{") {
            rest = after;
            continue;
        }
        let Some(close) = tail.find('}') else { break };
        let inside = &tail[1..close];
        if inside.is_empty() {
            found.push(next);
            next += 1;
        } else if let Ok(i) = inside.parse() {
            found.push(i);
        }
        rest = &tail[close + 1..];
    }
    found.sort_unstable();
    found
}

/// English → Russian, built once from [`ru::ENTRIES`].
fn table() -> &'static HashMap<&'static str, &'static str> {
    static TABLE: OnceLock<HashMap<&'static str, &'static str>> = OnceLock::new();
    TABLE.get_or_init(|| ru::entries().collect())
}

fn russian(english: &'static str) -> &'static str {
    if let Some(found) = table().get(english) {
        return found;
    }
    record_missing(english);
    english
}

fn missing_set() -> &'static std::sync::Mutex<Vec<&'static str>> {
    static MISSING: OnceLock<std::sync::Mutex<Vec<&'static str>>> = OnceLock::new();
    MISSING.get_or_init(Default::default)
}

fn record_missing(english: &'static str) {
    if let Ok(mut missing) = missing_set().lock()
        && !missing.contains(&english)
    {
        missing.push(english);
    }
}

/// The English text asked for in Russian since the program started that has no Russian
/// entry (empty when every text shown so far was translated).
#[must_use]
pub fn missing() -> Vec<&'static str> {
    missing_set().lock().map(|m| m.clone()).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fill_takes_values_in_order_or_by_position() {
        assert_eq!(fill("{} of {}", &[&1, &"two"]), "1 of two");
        assert_eq!(fill("{1} из {0}", &[&1, &"two"]), "two из 1");
        assert_eq!(fill("{{literal}} {}", &[&3.5]), "{literal} 3.5");
        assert_eq!(fill("no value {}", &[]), "no value {}");
        assert_eq!(fill("a } b", &[]), "a } b");
    }

    #[test]
    fn placeholders_are_counted_as_positions() {
        assert_eq!(placeholders("{} and {}"), vec![0, 1]);
        assert_eq!(placeholders("{1} и {0}"), vec![0, 1]);
        assert_eq!(placeholders("{{x}}"), Vec::<usize>::new());
    }

    #[test]
    fn locales_choose_the_language() {
        for tag in ["ru", "ru-RU", "ru_RU.UTF-8", "RU"] {
            assert_eq!(Lang::from_locale(tag), Lang::Ru, "{tag}");
        }
        for tag in ["en-US", "de", "", "C.UTF-8", "run"] {
            assert_eq!(Lang::from_locale(tag), Lang::En, "{tag}");
        }
        for lang in Lang::ALL {
            assert_eq!(Lang::from_name(lang.name()), Some(lang));
        }
        assert_eq!(Lang::from_name("fr"), None);
    }

    #[test]
    fn every_short_form_is_shorter_than_its_entry() {
        for (en, short) in ru::SHORT {
            let full = table()
                .get(en)
                .unwrap_or_else(|| panic!("{en:?} has no entry"));
            assert!(
                short.chars().count() < full.chars().count(),
                "{en:?}: {short:?} is not shorter than {full:?}"
            );
            assert_eq!(Lang::Ru.tr_short(en), *short);
            assert_eq!(Lang::En.tr_short(en), *en);
        }
        assert_eq!(Lang::Ru.tr_short("exact"), Lang::Ru.tr("exact"));
    }

    #[test]
    fn every_entry_is_translated_once_with_the_same_placeholders() {
        let mut seen = std::collections::HashSet::new();
        for (en, ru) in ru::entries() {
            assert!(seen.insert(en), "two entries for {en:?}");
            assert!(!ru.trim().is_empty(), "empty Russian for {en:?}");
            assert!(
                ru != en || ru::SAME_IN_BOTH.contains(&en),
                "not translated: {en:?}"
            );
            assert_eq!(
                placeholders(en),
                placeholders(ru),
                "placeholders differ: {en:?} → {ru:?}"
            );
            let cyrillic = ru
                .chars()
                .any(|c| matches!(c, 'а'..='я' | 'А'..='Я' | 'ё' | 'Ё'));
            let words = ru.chars().any(char::is_alphabetic);
            assert!(
                cyrillic || !words || ru::SAME_IN_BOTH.contains(&en),
                "no Cyrillic in the Russian for {en:?}: {ru:?}"
            );
        }
    }

    #[test]
    fn english_is_the_key_and_russian_its_entry() {
        assert_eq!(Lang::En.tr("Angles"), "Angles");
        assert_eq!(Lang::Ru.tr("Angles"), "Углы");
        assert_eq!(
            Lang::Ru.fill("Set {} back to the defaults", &[&"α"]),
            "Вернуть значения по умолчанию: α"
        );
        assert_eq!(Lang::Ru.tr_str("not an entry"), "not an entry");
    }
}
