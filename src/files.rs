//! Files into the lab: the CLI's JSON layout file ([`fluxgate_review::layout_file`]), a tour
//! or a stations file, opened from a file picker or dropped onto the window, applied to the
//! state or handed back for its panel ([`Arrival`]); and the layout file's text for saving
//! (saving itself is [`crate::export`]'s). A file that does not parse, or holds an angle
//! outside its slider's range, changes nothing and says why.
//!
//! Which layout a file becomes: the one the menu item names; for a dropped file, the layout
//! as believed when its name says `believed` (as the lab's own `layout-believed.json`), else
//! the layout as built. So dropping the two files the lab saved restores both. A file with
//! `steps` is a tour ([`crate::tour`]) and opens as one. A `.csv` file is a stations file
//! for the calibration tab ([`crate::calibration_run::StationsFile`]) when its header has
//! any of its columns and the Survey tab is not shown, else a survey file for the Survey tab; a JSON
//! object with `gravity` and `field` is the Survey tab's tool profile, and one with a QC limit's
//! key (`gtotal_mg`, `btotal_nT`, `dip_deg`) or a name saying `limits` its limits file.

use std::cell::RefCell;
use std::rc::Rc;

use eframe::egui;
use fluxgate_review::layout_file;

use crate::calibration_run::StationsFile;
use crate::i18n::{Lang, tx};
use crate::notice::Said;
use crate::params::Params;
use crate::state::UiState;
use crate::tour::Tour;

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
    /// The Survey tab's survey file.
    Survey,
    /// The Survey tab's tool profile.
    Profile,
    /// The Survey tab's limits file (`fluxgate qc --limits`).
    Limits,
    /// A Live tab's recording, to replay (its first column `t_ms`, as Record saves it).
    Recording,
}

impl Destination {
    /// What a dropped file of this name becomes: stations for a table (`.csv`, or `.tsv` and
    /// `.txt`, as a survey with tabs or `;` between fields may be named; what it holds decides
    /// then), else a layout ([`LayoutTarget::for_dropped`]).
    #[must_use]
    pub fn for_dropped(name: &str) -> Self {
        let lower = name.to_ascii_lowercase();
        if [".csv", ".tsv", ".txt"].iter().any(|e| lower.ends_with(e)) {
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

/// The layout file's text for `target` of `params`: the sliders' degrees exactly, so that
/// opening it again gives the same sliders.
#[must_use]
pub fn layout_text(params: &Params, target: LayoutTarget) -> String {
    let degrees = match target {
        LayoutTarget::Built => params.built,
        LayoutTarget::Believed => params.believed.unwrap_or(params.built),
    };
    layout_file::values_to_json(&degrees) + "\n"
}

/// Reads `text` as a layout file for `target` and, if every value is good, applies it to
/// `params`.
///
/// # Errors
/// Why not: the layout file's own message ([`layout_file::parse_values`]) or a value outside
/// its slider's range; nothing is changed then.
pub fn apply_layout_text(
    params: &mut Params,
    text: &str,
    target: LayoutTarget,
) -> Result<(), Said> {
    let values = layout_file::parse_values(text)
        .map_err(|e| Said::new(move |l| crate::messages::layout_file_error(l, &e)))?;
    params
        .set_layout(target == LayoutTarget::Believed, &values)
        .map_err(|e| Said::new(move |l| crate::messages::param_error(l, &e)))
}

/// What a file brought that belongs to a panel rather than to the state: the shell hands it
/// on.
#[derive(Clone, Debug)]
pub enum Arrival {
    /// A tour, to show from its first step (the state's `tour_step` is set already).
    Tour(Tour),
    /// Stations for the calibration tab (the tab is shown and its mode set already).
    Stations(StationsFile),
    /// A Live tab's recording (a CSV whose first column is `t_ms`), to replay (the Live tab
    /// is shown already).
    Recording {
        /// The file's name.
        name: String,
        /// Its text.
        text: String,
    },
    /// A survey file for the Survey tab (shown already): its name and text.
    Survey(String, String),
    /// A tool profile for the Survey tab: the file's name and the profile.
    Profile(String, fluxgate_review::profile::ToolProfile),
    /// QC limits for the Survey tab: the file's name and the limits.
    Limits(String, fluxgate_review::qc::Limits),
}

/// A file opened: its name (empty for a dropped file without one), and its news (with what it
/// brought for a panel) or why it changed nothing.
#[derive(Clone, Debug)]
pub struct Opened {
    /// The file's name, as the browser or the system gave it.
    pub name: String,
    /// The notice's line, and what goes to a panel; or why nothing was changed.
    pub outcome: Result<(Said, Option<Arrival>), Said>,
}

/// Opens a file that arrived: a layout applied to `state`, a tour or a stations file handed
/// back for its panel; or why not (nothing is changed then). `lang` names a stations file
/// that has no name.
#[must_use]
pub fn open(state: &mut UiState, lang: Lang, file: IncomingFile) -> Opened {
    let destination = file
        .target
        .unwrap_or_else(|| Destination::for_dropped(&file.name));
    let text = file.bytes.map_err(Said::same).and_then(|bytes| {
        String::from_utf8(bytes).map_err(|_| Said::tr("not a text file (not UTF-8)"))
    });
    let name = file.name;
    let picked = file.target.is_some();
    let outcome = text.and_then(|text| {
        let destination = if picked {
            destination
        } else {
            by_contents(state, destination, &name, &text)
        };
        let target = match destination {
            Destination::Layout(target) => target,
            Destination::Recording if !is_recording(&text) => {
                return Err(Said::tr(tx(
                    "not a recording: its first column is not t_ms (as Record saves it)",
                )));
            }
            Destination::Recording => {
                state.analysis.shown = crate::analysis::Analysis::Live;
                let news = Said::tr("opened as a recording to replay on the Live tab");
                let arrival = Arrival::Recording {
                    name: name.clone(),
                    text,
                };
                return Ok((news, Some(arrival)));
            }
            Destination::Survey => return Ok(open_survey(state, &name, text)),
            Destination::Profile => return open_profile(&name, &text),
            Destination::Limits => return open_limits(&name, &text),
            Destination::Stations => {
                let shown = if name.is_empty() {
                    lang.tr("dropped file")
                } else {
                    &name
                };
                return open_stations(state, shown, &text);
            }
        };
        if Tour::is_tour_file(&text) {
            let tour = Tour::parse(&text)
                .map_err(|e| Said::new(move |l| crate::messages::tour_error(l, &e)))?;
            let (title, steps) = (tour.title.clone(), tour.steps.len());
            let news = Said::new(move |l| {
                l.fill("opened as a tour: {} ({} steps)", &[&title.get(l), &steps])
            });
            state.tour_step = Some(0);
            return Ok((news, Some(Arrival::Tour(tour))));
        }
        apply_layout_text(&mut state.params, &text, target)?;
        let news = Said::tr(match target {
            LayoutTarget::Built => tx("opened as the layout as built"),
            LayoutTarget::Believed => tx("opened as the layout as believed"),
        });
        Ok((news, None))
    });
    Opened { name, outcome }
}

/// Whether `text` is a Live tab's recording: its header's first column `t_ms`.
fn is_recording(text: &str) -> bool {
    text.trim_start_matches('\u{feff}').starts_with("t_ms,")
}

/// What a dropped file is by its contents, where its name does not say: a `.csv` is a survey
/// while the Survey tab is shown or when its header has none of the stations file's columns
/// (`gx … Fz`, `alpha`, `theta`, `phi`, `dip`); a Live tab's recording (its first column
/// `t_ms`) is replayed on the Live tab, unless the Survey tab is shown; a JSON object with
/// `gravity` and `field` is a tool profile, one with a QC limit's key a limits file.
fn by_contents(state: &UiState, by_name: Destination, name: &str, text: &str) -> Destination {
    match by_name {
        Destination::Stations => {
            let header = text.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
            let names: Vec<&str> = header.split(',').map(str::trim).collect();
            let stations = fluxgate_review::profile::READINGS
                .iter()
                .chain(&["alpha", "theta", "phi", "dip"])
                .any(|c| names.contains(c));
            // A Live tab's recording (`t_ms, …`) replays, unless the Survey tab is shown.
            if state.analysis.shown == crate::analysis::Analysis::Survey {
                Destination::Survey
            } else if is_recording(text) {
                Destination::Recording
            } else if stations {
                Destination::Stations
            } else {
                Destination::Survey
            }
        }
        Destination::Layout(_) if is_profile(text) => Destination::Profile,
        Destination::Layout(_) if is_limits(name, text) => Destination::Limits,
        other => other,
    }
}

/// Whether `text` is a JSON object with the profile's `gravity` and `field` keys.
fn is_profile(text: &str) -> bool {
    serde_json::from_str::<serde_json::Value>(text).is_ok_and(|v| {
        v.as_object()
            .is_some_and(|o| o.contains_key("gravity") && o.contains_key("field"))
    })
}

/// Whether `text` is a JSON object with a QC limit's key, or a JSON object in a file whose
/// name says `limits` (so that a limits file with a misspelt key is refused with the key
/// named, not read as a layout).
fn is_limits(name: &str, text: &str) -> bool {
    serde_json::from_str::<serde_json::Value>(text).is_ok_and(|v| {
        v.as_object().is_some_and(|o| {
            name.to_ascii_lowercase().contains("limits")
                || ["gtotal_mg", "btotal_nT", "dip_deg"]
                    .iter()
                    .any(|k| o.contains_key(*k))
        })
    })
}

/// Reads `text` as QC limits for the Survey tab (the review crate's parser, as `fluxgate qc
/// --limits` reads them).
fn open_limits(name: &str, text: &str) -> Result<(Said, Option<Arrival>), Said> {
    let limits = fluxgate_review::qc::Limits::parse(text)
        .map_err(|e| Said::new(move |l| crate::messages::limits_file_error(l, &e)))?;
    let news = Said::tr("opened as the Survey tab's limits file");
    Ok((news, Some(Arrival::Limits(name.to_owned(), limits))))
}

/// Hands `text` to the Survey tab as a survey file, and shows the tab (the rows are read a
/// slice a frame there; a file that cannot be read says so on the tab).
fn open_survey(state: &mut UiState, name: &str, text: String) -> (Said, Option<Arrival>) {
    state.analysis.shown = crate::analysis::Analysis::Survey;
    let news = Said::tr("opened as a survey file for the Survey tab");
    (news, Some(Arrival::Survey(name.to_owned(), text)))
}

/// Reads `text` as a tool profile for the Survey tab.
fn open_profile(name: &str, text: &str) -> Result<(Said, Option<Arrival>), Said> {
    let profile = fluxgate_review::profile::ToolProfile::parse(text)
        .map_err(|e| Said::new(move |l| crate::messages::profile_file_error(l, &e)))?;
    let news = Said::tr("opened as the Survey tab's tool profile");
    Ok((news, Some(Arrival::Profile(name.to_owned(), profile))))
}

/// Reads `text` as the calibration tab's stations, and shows the tab in their mode.
fn open_stations(
    state: &mut UiState,
    name: &str,
    text: &str,
) -> Result<(Said, Option<Arrival>), Said> {
    let file = StationsFile::parse(name, text)
        .map_err(|e| Said::new(move |l| crate::messages::stations_file_error(l, &e)))?;
    let (count, stand) = (file.readings.len(), file.stand.is_some());
    let news = Said::new(move |l| {
        l.fill(
            "opened as {} stations for the calibration tab ({})",
            &[
                &count,
                &l.tr(if stand {
                    tx("with their orientations: a stand")
                } else {
                    tx("readings only: a field survey")
                }),
            ],
        )
    });
    state.calibration.field = !stand;
    state.analysis.shown = crate::analysis::Analysis::Calibration;
    Ok((news, Some(Arrival::Stations(file))))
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
