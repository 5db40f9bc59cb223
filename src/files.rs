//! Layout files in and out of the lab: the CLI's JSON layout file
//! ([`fluxgate_review::layout_file`]), opened from a file picker or dropped onto the window,
//! saved as a download (natively: into the working directory). A file that does not parse,
//! or holds an angle outside its slider's range, changes nothing and says why.
//!
//! Which layout a file becomes: the one the menu item names; for a dropped file, the layout
//! as believed when its name says `believed` (as the lab's own `layout-believed.json`), else
//! the layout as built. So dropping the two files the lab saved restores both. A file with
//! `steps` is a tour ([`crate::tour`]) and opens as one. A `.csv` file is a stations file
//! for the calibration tab ([`crate::calibration_run::StationsFile`]).

use std::cell::RefCell;
use std::rc::Rc;

use eframe::egui;
use fluxgate_review::layout_file;

use crate::app::{FluxgateLab, NoticeKind};
use crate::i18n::{Lang, tx};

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

/// Which of the two layouts a file describes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LayoutTarget {
    /// The sensor as built: what the readings come from (`fluxgate sweep --built`).
    Built,
    /// The layout the instrument's algorithm uses (`fluxgate … --layout`).
    Believed,
}

impl LayoutTarget {
    /// The name the lab saves it under.
    #[must_use]
    pub const fn file_name(self) -> &'static str {
        match self {
            Self::Built => "layout-built.json",
            Self::Believed => "layout-believed.json",
        }
    }

    /// How a message names it (English; translate it where it is shown: `lang.tr(…)`).
    #[must_use]
    pub const fn description(self) -> &'static str {
        match self {
            Self::Built => tx("the layout as built"),
            Self::Believed => tx("the layout as believed"),
        }
    }

    /// The layout a dropped file of this name becomes.
    #[must_use]
    pub fn for_dropped(name: &str) -> Self {
        if name.to_ascii_lowercase().contains("believed") {
            Self::Believed
        } else {
            Self::Built
        }
    }
}

/// What a file is opened as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Destination {
    /// One of the two layouts (or a tour, which says so itself).
    Layout(LayoutTarget),
    /// The calibration tab's stations.
    Stations,
}

impl Destination {
    /// What a dropped file of this name becomes: stations for a `.csv`, else a layout
    /// ([`LayoutTarget::for_dropped`]).
    #[must_use]
    pub fn for_dropped(name: &str) -> Self {
        if name.to_ascii_lowercase().ends_with(".csv") {
            Self::Stations
        } else {
            Self::Layout(LayoutTarget::for_dropped(name))
        }
    }
}

/// A file that arrived (dropped, or picked), with its contents or why they could not be read.
#[derive(Clone, Debug)]
pub struct IncomingFile {
    /// Its name, as the browser or the system gives it.
    pub name: String,
    /// Its bytes.
    pub bytes: Result<Vec<u8>, String>,
    /// What it is for; `None`: decide by its name ([`Destination::for_dropped`]).
    pub target: Option<Destination>,
}

/// Files waiting to be opened at the next frame. Browsers read files asynchronously, so the
/// reader puts them here and asks for a repaint.
#[derive(Clone, Debug, Default)]
pub struct Inbox(Rc<RefCell<Vec<IncomingFile>>>);

impl Inbox {
    /// Adds a file.
    pub fn push(&self, file: IncomingFile) {
        self.0.borrow_mut().push(file);
    }

    /// Takes every waiting file.
    #[must_use]
    pub fn take(&self) -> Vec<IncomingFile> {
        std::mem::take(&mut *self.0.borrow_mut())
    }
}

/// The layout file's text for `target` of the current parameters: the sliders' degrees
/// exactly, so that opening it again gives the same sliders.
#[must_use]
pub fn layout_text(app: &FluxgateLab, target: LayoutTarget) -> String {
    let params = &app.state.params;
    let degrees = match target {
        LayoutTarget::Built => params.built,
        LayoutTarget::Believed => params.believed.unwrap_or(params.built),
    };
    layout_file::values_to_json(&degrees) + "\n"
}

/// Reads `text` as a layout file for `target` and, if every value is good, applies it.
///
/// # Errors
/// Why not: the layout file's own message ([`layout_file::parse_values`]) or a value outside
/// its slider's range; nothing is changed then.
pub fn apply_layout_text(
    app: &mut FluxgateLab,
    text: &str,
    target: LayoutTarget,
) -> Result<(), String> {
    let lang = app.lang();
    let values = layout_file::parse_values(text)
        .map_err(|e| crate::messages::layout_file_error(lang, &e))?;
    app.state
        .params
        .set_layout(target == LayoutTarget::Believed, &values)
        .map_err(|e| crate::messages::param_error(lang, &e))
}

/// Opens the files that arrived: each becomes its layout, or a notice says why not.
pub fn open_incoming(app: &mut FluxgateLab, files: Vec<IncomingFile>) {
    let lang = app.lang();
    for file in files {
        let destination = file
            .target
            .unwrap_or_else(|| Destination::for_dropped(&file.name));
        let result = file.bytes.and_then(|bytes| {
            String::from_utf8(bytes).map_err(|_| lang.tr("not a text file (not UTF-8)").to_owned())
        });
        let name = if file.name.is_empty() {
            lang.tr("dropped file")
        } else {
            file.name.as_str()
        };
        let source = file_source(lang, name);
        let result = result.and_then(|text| {
            let target = match destination {
                Destination::Layout(target) => target,
                Destination::Stations => return open_stations(app, name, &text),
            };
            if crate::tour::Tour::is_tour_file(&text) {
                let tour = crate::tour::Tour::parse(&text)
                    .map_err(|e| crate::messages::tour_error(lang, &e))?;
                let news = lang.fill(
                    "opened as a tour: {} ({} steps)",
                    &[&tour.title.get(lang), &tour.steps.len()],
                );
                app.tour = tour;
                app.state.tour_step = Some(0);
                app.tour_shown = None;
                return Ok(news);
            }
            apply_layout_text(app, &text, target)?;
            Ok(lang
                .tr(match target {
                    LayoutTarget::Built => tx("opened as the layout as built"),
                    LayoutTarget::Believed => tx("opened as the layout as believed"),
                })
                .to_owned())
        });
        forget_file_notices(app);
        match result {
            Ok(news) => app.notify(source, NoticeKind::Done, vec![news]),
            Err(why) => app.notify(source, NoticeKind::Refused, vec![why]),
        }
    }
}

/// Opens `text` as the calibration tab's stations, and shows the tab.
fn open_stations(app: &mut FluxgateLab, name: &str, text: &str) -> Result<String, String> {
    let lang = app.lang();
    let file = crate::calibration_run::StationsFile::parse(name, text, lang)?;
    let news = lang.fill(
        "opened as {} stations for the calibration tab ({})",
        &[
            &file.readings.len(),
            &lang.tr(if file.stand.is_some() {
                tx("with their orientations: a stand")
            } else {
                tx("readings only: a field survey")
            }),
        ],
    );
    app.state.calibration.field = file.stand.is_none();
    app.stations_file = Some(file);
    app.use_stations_file = true;
    app.state.analysis.shown = crate::analysis::Analysis::Calibration;
    Ok(news)
}

/// Moves the files dropped onto the window this frame into `inbox` (natively at once; in the
/// browser when it has read them).
pub fn collect_dropped(ctx: &egui::Context, inbox: &Inbox) {
    let dropped = ctx.input(|i| i.raw.dropped_files.clone());
    for file in dropped {
        // No name: the notice calls it a dropped file, in the UI's language.
        let name = file
            .path()
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        #[cfg(not(target_arch = "wasm32"))]
        inbox.push(IncomingFile {
            name,
            bytes: file.bytes(),
            target: None,
        });
        #[cfg(target_arch = "wasm32")]
        {
            let (inbox, ctx) = (inbox.clone(), ctx.clone());
            wasm_bindgen_futures::spawn_local(async move {
                let bytes = file.bytes_async().await;
                inbox.push(IncomingFile {
                    name,
                    bytes,
                    target: None,
                });
                ctx.request_repaint();
            });
        }
    }
}

/// Hands `bytes` to the user as a file called `name`: a download in the browser, a file in
/// the working directory natively. Returns where it went, in `lang`.
///
/// # Errors
/// Why it could not be saved.
pub fn save(lang: Lang, name: &str, mime: &str, bytes: &[u8]) -> Result<String, Said> {
    #[cfg(target_arch = "wasm32")]
    {
        crate::web::files::download(lang, name, mime, bytes)?;
        Ok(lang.fill("downloaded as {}", &[&name]))
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = mime;
        let path = std::env::current_dir()
            .map_err(|e| Said::new(lang, |l| l.fill("no working directory: {}", &[&e])))?
            .join(name);
        std::fs::write(&path, bytes).map_err(|e| Said::same(format!("{}: {e}", path.display())))?;
        Ok(lang.fill("saved to {}", &[&path.display()]))
    }
}

/// Only the latest file's news is worth showing (in either language: the notices of a file
/// opened before the language changed go too).
pub fn forget_file_notices(app: &mut FluxgateLab) {
    app.notices.retain(|n| !is_file_source(&n.source));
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
}
