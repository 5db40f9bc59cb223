//! The notices shown over the 3D view — what an address, a `set()` call, a file or an export
//! reports — and [`Said`], a message for both its readers (scripts in English, the user in the
//! UI's language). Plain data and i18n only: any layer may post a notice.

use std::fmt;
use std::rc::Rc;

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

/// A message to show over the 3D view until it is dismissed, replaced or old, kept
/// as what it says rather than as text in one language: it is said in the UI's language when
/// it is shown.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    /// Where it came from (`address`, `set() call`, ``file `x.json` ``).
    pub source: Said,
    /// What it reports.
    pub kind: NoticeKind,
    /// One line per problem (or the one line of news).
    pub lines: Vec<Said>,
    /// Whether it is a file's news (only the latest file's is kept).
    pub from_file: bool,
    /// When it was first shown (egui's time, seconds): it goes by itself a while after.
    pub shown_since: Option<f64>,
}

impl Notice {
    /// Its lines in `lang`.
    #[must_use]
    pub fn lines_in(&self, lang: Lang) -> Vec<String> {
        self.lines.iter().map(|l| l.in_lang(lang)).collect()
    }
}

/// The notices being shown, oldest first; one per source.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Notices(pub Vec<Notice>);

impl Notices {
    /// Replaces the notice from `source` by `lines` of `kind` (no lines: removes it).
    pub fn notify(&mut self, source: Said, kind: NoticeKind, lines: Vec<Said>) {
        self.post(source, kind, lines, false);
    }

    /// Replaces the notices of files by this one about the file `name`: only the latest
    /// file's news is worth showing.
    pub fn notify_file(&mut self, name: &str, kind: NoticeKind, line: Said) {
        self.0.retain(|n| !n.from_file);
        let name = name.to_owned();
        let source = Said::new(move |l| {
            let shown = if name.is_empty() {
                l.tr("dropped file")
            } else {
                &name
            };
            file_source(l, shown)
        });
        self.post(source, kind, vec![line], true);
    }

    fn post(&mut self, source: Said, kind: NoticeKind, lines: Vec<Said>, from_file: bool) {
        self.0.retain(|n| n.source != source);
        if !lines.is_empty() {
            self.0.push(Notice {
                source,
                kind,
                lines,
                from_file,
                shown_since: None,
            });
        }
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

/// A message kept as a way of saying it, in any language: what a notice shows (in the UI's
/// language when it is shown) and what a script is told (in English, the same words as ever).
/// It holds the typed error or the values it words, never text in one language.
#[derive(Clone)]
pub struct Said(Rc<dyn Fn(Lang) -> String>);

impl Said {
    /// The message `say` writes in the language it is given.
    pub fn new(say: impl Fn(Lang) -> String + 'static) -> Self {
        Self(Rc::new(say))
    }

    /// The English text `english` (a key of the i18n table), in the language it is shown in.
    #[must_use]
    pub fn tr(english: &'static str) -> Self {
        Self::new(move |lang| lang.tr(english).to_owned())
    }

    /// Text that is not the lab's (the system's or the browser's words, a path, a name), the
    /// same in every language.
    #[must_use]
    pub fn same(text: String) -> Self {
        Self::new(move |_| text.clone())
    }

    /// The message in `lang`.
    #[must_use]
    pub fn in_lang(&self, lang: Lang) -> String {
        (self.0)(lang)
    }

    /// The message in English, as scripts get it.
    #[must_use]
    pub fn english(&self) -> String {
        self.in_lang(Lang::En)
    }
}

impl fmt::Debug for Said {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Said({:?})", self.english())
    }
}

/// Two messages are the same when they say the same in English.
impl PartialEq for Said {
    fn eq(&self, other: &Self) -> bool {
        self.english() == other.english()
    }
}

/// The notices' name for the file `name`.
#[must_use]
pub fn file_source(lang: Lang, name: &str) -> String {
    lang.fill("file `{}`", &[&name])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn i18n_a_message_is_said_in_the_language_it_is_shown_in() {
        assert_eq!(file_source(Lang::En, "a.json"), "file `a.json`");
        assert!(file_source(Lang::Ru, "a.json").contains("a.json"));
        let said = Said::tr("the budget is still running");
        assert_eq!(said.english(), "the budget is still running");
        assert_ne!(said.in_lang(Lang::Ru), said.english());
        let name = Said::same("x.json".to_owned());
        assert_eq!(name.in_lang(Lang::Ru), "x.json");
    }

    #[test]
    fn a_file_notice_replaces_the_last_file_s() {
        let mut notices = Notices::default();
        let address = || Said::tr("address");
        notices.notify(address(), NoticeKind::Partial, vec![Said::same("x".into())]);
        notices.notify_file(
            "a.json",
            NoticeKind::Done,
            Said::tr("opened as the layout as built"),
        );
        notices.notify_file("b.json", NoticeKind::Refused, Said::same("bad".into()));
        let sources: Vec<String> = notices.iter().map(|n| n.source.english()).collect();
        assert_eq!(sources, ["address", "file `b.json`"]);
        assert_eq!(
            notices[1].source.in_lang(Lang::Ru),
            file_source(Lang::Ru, "b.json"),
            "said in the language it is shown in"
        );
        notices.notify(address(), NoticeKind::Partial, Vec::new());
        assert_eq!(notices.len(), 1, "no lines: the address's notice goes");
        notices.notify_file("", NoticeKind::Done, Said::same("ok".into()));
        assert_eq!(notices[0].source.english(), "file `dropped file`");
    }
}
