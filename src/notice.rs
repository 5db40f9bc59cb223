//! The notices at the top of the angles panel — what an address, a `set()` call, a file or an
//! export reports — and [`Said`], a message for both its readers (scripts in English, the
//! user in the UI's language). Plain data and i18n only: any layer may post a notice.

use crate::i18n::Lang;

/// What a notice reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoticeKind {
    /// Some values were bad; every other one was applied (an address, a `set()` call).
    Partial,
    /// Nothing was changed (a file that does not parse).
    Refused,
    /// Done as asked (a file opened or saved).
    Done,
}

/// A message to show at the top of the angles panel until it is dismissed or replaced.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    /// Where it came from (`address`, `set() call`, ``file `x.json` ``).
    pub source: String,
    /// What it reports.
    pub kind: NoticeKind,
    /// One line per problem (or the one line of news).
    pub lines: Vec<String>,
}

/// The notices being shown, oldest first; one per source.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Notices(pub Vec<Notice>);

impl Notices {
    /// Replaces the notice from `source` by `lines` of `kind` (no lines: removes it).
    pub fn notify(&mut self, source: String, kind: NoticeKind, lines: Vec<String>) {
        self.0.retain(|n| n.source != source);
        if !lines.is_empty() {
            self.0.push(Notice {
                source,
                kind,
                lines,
            });
        }
    }

    /// Replaces the notices of files by this one: only the latest file's news is worth
    /// showing (in either language: the notice of a file opened before the language changed
    /// goes too).
    pub fn notify_file(&mut self, lang: Lang, name: &str, kind: NoticeKind, line: String) {
        self.0.retain(|n| !is_file_source(&n.source));
        self.notify(file_source(lang, name), kind, vec![line]);
    }

    /// Forgets every notice.
    pub fn clear(&mut self) {
        self.0.clear();
    }
}

impl std::ops::Deref for Notices {
    type Target = [Notice];

    /// The notices, oldest first.
    fn deref(&self) -> &[Notice] {
        &self.0
    }
}

/// A message for both its readers: in English for scripts (what `fluxgateLab.export()`
/// returns, the same words as ever), in the UI's language for the notice.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Said {
    /// In English.
    pub english: String,
    /// In the UI's language.
    pub shown: String,
}

impl Said {
    /// The message `say` writes, in English and in `lang`.
    pub fn new(lang: Lang, say: impl Fn(Lang) -> String) -> Self {
        Self {
            english: say(Lang::En),
            shown: say(lang),
        }
    }

    /// The English text `english`, and its entry in `lang`.
    #[must_use]
    pub fn tr(lang: Lang, english: &'static str) -> Self {
        Self {
            english: english.to_owned(),
            shown: lang.tr(english).to_owned(),
        }
    }

    /// Text that is not the lab's (the system's or the browser's words, a path), the same for
    /// both.
    #[must_use]
    pub fn same(text: String) -> Self {
        Self {
            shown: text.clone(),
            english: text,
        }
    }
}

/// The notices' name for the file `name`.
#[must_use]
pub fn file_source(lang: Lang, name: &str) -> String {
    lang.fill("file `{}`", &[&name])
}

/// Whether a notice's `source` is a file's ([`file_source`], in either language).
#[must_use]
pub fn is_file_source(source: &str) -> bool {
    Lang::ALL.into_iter().any(|lang| {
        let template = lang.tr("file `{}`");
        source.starts_with(template.split("{}").next().unwrap_or(template))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn i18n_file_notices_are_known_in_either_language() {
        assert_eq!(file_source(Lang::En, "a.json"), "file `a.json`");
        for lang in Lang::ALL {
            assert!(is_file_source(&file_source(lang, "a.json")), "{lang:?}");
        }
        assert!(file_source(Lang::Ru, "a.json").contains("a.json"));
        assert!(!is_file_source("export") && !is_file_source(Lang::Ru.tr("export")));
        let said = Said::tr(Lang::Ru, "the budget is still running");
        assert_eq!(said.english, "the budget is still running");
        assert_ne!(said.shown, said.english);
    }

    #[test]
    fn a_file_notice_replaces_the_last_file_s_in_either_language() {
        let mut notices = Notices::default();
        notices.notify("address".to_owned(), NoticeKind::Partial, vec!["x".into()]);
        notices.notify_file(Lang::Ru, "a.json", NoticeKind::Done, "открыт".into());
        notices.notify_file(Lang::En, "b.json", NoticeKind::Refused, "bad".into());
        let sources: Vec<&str> = notices.iter().map(|n| n.source.as_str()).collect();
        assert_eq!(sources, ["address", "file `b.json`"]);
        notices.notify("address".to_owned(), NoticeKind::Partial, Vec::new());
        assert_eq!(notices.0.len(), 1, "no lines: the address's notice goes");
    }
}
