//! The Survey tab: a survey file (CSV with a header) opened or dropped, read through a tool
//! profile (a built-in or a profile file) against the reference (the *Place on Earth*
//! section's place and date, or numbers) and checked station by station as `fluxgate qc`
//! does ([`crate::survey`]), a slice of rows a frame with the progress shown; the QC table and
//! a plot of a delta against the station or a passthrough column with the limits as a band.
//! Selecting a station (a row, or a point of the plot) makes its readings the lab's current
//! readings ([`crate::readout::show_measured`]).

pub mod plot;
mod setup;

pub use setup::open_button;
mod table;

use eframe::egui::{self, RichText};
use fluxgate_model::Orientation;
use fluxgate_review::gravity::normal_gravity;
use fluxgate_review::profile::{Reference, ToolProfile};
use fluxgate_review::qc::{LimitSource, Limits};

use crate::calibration_run::StationsFile;
use crate::format::{WARN, on_theme};
use crate::i18n::Lang;
use crate::i18n::tx;
use crate::lab_ctx::LabCtx;
use crate::notice::Said;
use crate::state::UiState;
use crate::state::measured::{Measured, MeasuredSource};
use crate::survey::{SurveyRead, SurveySetup};

/// Which profile the survey is read with.
#[derive(Clone, Debug, PartialEq)]
pub enum ProfileChoice {
    /// A built-in by name (`normalised`, `si`).
    BuiltIn(&'static str),
    /// A profile file opened (its name, and the profile).
    File(String, Box<ToolProfile>),
    /// The columns, signs, units and scales picked in the tab (saved as [`PROFILE_FILE`]).
    Picked(Box<ToolProfile>),
}

impl ProfileChoice {
    /// The profile.
    #[must_use]
    pub fn profile(&self) -> ToolProfile {
        match self {
            Self::BuiltIn("si") => ToolProfile::si(),
            Self::BuiltIn(_) => ToolProfile::normalised(),
            Self::File(_, p) | Self::Picked(p) => (**p).clone(),
        }
    }

    /// What `fluxgate qc --profile` is given for it: the built-in's name, or the file's.
    #[must_use]
    pub fn argument(&self) -> &str {
        match self {
            Self::BuiltIn(name) => name,
            Self::File(..) | Self::Picked(_) => PROFILE_FILE,
        }
    }
}

pub use crate::survey::PROFILE_FILE;

/// The name the Survey tab saves a limits file under (and names in the QC table's command).
pub const LIMITS_FILE: &str = "survey-limits.json";

/// The name the Survey tab saves the Budget tab's tolerance under for `--limits-from` (the
/// Budget tab's own export's name).
pub const TOLERANCE_FILE: &str = "tolerance.json";

/// Where the limits come from.
#[derive(Clone, Debug, PartialEq)]
pub enum LimitsChoice {
    /// The common defaults (2.5 mg, 300 nT, 0.45°).
    Defaults,
    /// A limits file opened (its name, and the limits): `--limits`.
    File(String, Limits),
    /// Each station's own, 3σ of the Budget tab's tolerance at its orientation:
    /// `--limits-from`.
    Budget,
}

/// Where the reference comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ReferenceChoice {
    /// WMM2025 and WGS 84 normal gravity at the *Place on Earth* section's place and date.
    Place,
    /// These numbers.
    Given(Reference),
}

/// The Survey tab: the file opened, how it is read, the reading and the station selected.
#[derive(Clone, Debug)]
pub struct Survey {
    /// The survey file opened: its name and text.
    pub source: Option<(String, String)>,
    /// The profile it is read with.
    pub profile: ProfileChoice,
    /// The reference.
    pub reference: ReferenceChoice,
    /// The limits.
    pub limits: LimitsChoice,
    /// The last profile file opened, to choose again.
    pub profile_file: Option<(String, Box<ToolProfile>)>,
    /// The last limits file opened, to choose again.
    pub limits_file: Option<(String, Limits)>,
    /// The reading (or read) survey, or why the file cannot be read.
    pub read: Option<Result<SurveyRead, String>>,
    /// The station selected (an index into the rows).
    pub selected: Option<usize>,
    /// The plots' x axis (`None`: the station's number; `Some(k)`: passthrough column k).
    pub plot_against: Option<usize>,
    /// What the reading was started with (or why it could not be).
    read_with: Option<Result<SurveySetup, String>>,
}

impl Default for Survey {
    fn default() -> Self {
        Self {
            source: None,
            profile: ProfileChoice::BuiltIn("normalised"),
            reference: ReferenceChoice::Place,
            limits: LimitsChoice::Defaults,
            profile_file: None,
            limits_file: None,
            read: None,
            selected: None,
            plot_against: None,
            read_with: None,
        }
    }
}

impl Survey {
    /// Takes a survey file that was opened: read from the next frame, nothing selected.
    pub fn take_file(&mut self, name: String, text: String) {
        self.source = Some((name, text));
        self.read = None;
        self.selected = None;
    }

    /// Takes a profile file that was opened: the survey is read again with it.
    pub fn take_profile(&mut self, name: String, profile: ToolProfile) {
        let profile = Box::new(profile);
        self.profile = ProfileChoice::File(name.clone(), profile.clone());
        self.profile_file = Some((name, profile));
    }

    /// Takes a limits file that was opened: the survey is checked again within them.
    pub fn take_limits(&mut self, name: String, limits: Limits) {
        self.limits = LimitsChoice::File(name.clone(), limits);
        self.limits_file = Some((name, limits));
    }

    /// The survey read so far, if it could be opened.
    #[must_use]
    pub fn survey(&self) -> Option<&SurveyRead> {
        self.read.as_ref().and_then(|r| r.as_ref().ok())
    }

    /// The reference and the flags that say it (`--place …` or `--field-total …`).
    fn reference_flags(&self, state: &UiState, lang: Lang) -> Result<(Reference, String), String> {
        Ok(match self.reference {
            ReferenceChoice::Given(r) => (
                r,
                format!(
                    "--field-total {} --dip {} --gravity {}",
                    r.field, r.dip, r.gravity
                ),
            ),
            ReferenceChoice::Place => {
                let place = &state.place;
                let field = place
                    .field()
                    .map_err(|e| super::place::place_error(lang, &e))?;
                let flags = format!(
                    "--place {},{},{},{}",
                    place.latitude,
                    place.longitude,
                    place.altitude_km,
                    place.date_text()
                );
                let reference = Reference {
                    gravity: normal_gravity(place.latitude, place.altitude_km),
                    field: field.total_nt,
                    dip: field.dip_deg,
                };
                (reference, flags)
            }
        })
    }

    /// The reference in use now.
    ///
    /// # Errors
    /// The place's problem (WMM2025 does not cover it), in `lang`.
    pub fn reference_now(&self, state: &UiState, lang: Lang) -> Result<Reference, String> {
        self.reference_flags(state, lang).map(|(r, _)| r)
    }

    /// What the survey is checked with now, or why it cannot be: the reference's problem, or
    /// a profile picked in the tab that the review crate's parser refuses (the key named).
    ///
    /// # Errors
    /// The place's problem (WMM2025 does not cover it), or the picked profile's, in `lang`.
    pub fn setup(&self, state: &UiState, lang: Lang) -> Result<SurveySetup, String> {
        let (reference, mut flags) = self.reference_flags(state, lang)?;
        let mut files = Vec::new();
        let profile = match &self.profile {
            ProfileChoice::BuiltIn(_) => self.profile.profile(),
            ProfileChoice::File(_, p) => (**p).clone(),
            // The file the CLI will read, read back by its parser: what it refuses, the lab
            // refuses (a column picked twice, a zero scale), the key named.
            ProfileChoice::Picked(p) => ToolProfile::parse(&p.to_json()).map_err(|e| {
                lang.fill(
                    "the profile picked here cannot be used: {}",
                    &[&crate::messages::profile_file_error(lang, &e)],
                )
            })?,
        };
        if !matches!(self.profile, ProfileChoice::BuiltIn(_)) {
            files.push((PROFILE_FILE.to_owned(), profile.to_json() + "\n"));
        }
        let believed = state.params.believed_layout();
        let limits = match &self.limits {
            LimitsChoice::Defaults => LimitSource::default(),
            LimitsChoice::File(_, l) => {
                flags.push_str(" --limits ");
                flags.push_str(LIMITS_FILE);
                files.push((LIMITS_FILE.to_owned(), l.to_json() + "\n"));
                LimitSource::Fixed(*l)
            }
            LimitsChoice::Budget => {
                let tolerance = state.budget.tolerance();
                flags.push_str(" --limits-from ");
                flags.push_str(TOLERANCE_FILE);
                files.push((TOLERANCE_FILE.to_owned(), tolerance.to_json() + "\n"));
                LimitSource::Budget(Box::new((tolerance, believed)))
            }
        };
        Ok(SurveySetup {
            profile,
            reference,
            limits,
            believed,
            flags: format!("--profile {} {flags}", self.profile.argument()),
            files,
        })
    }

    /// Opens the file again when what it is read with has changed, and reads a slice of it.
    pub fn advance(&mut self, state: &UiState, lang: Lang, budget_ms: f64) {
        let Some((name, text)) = &self.source else {
            return;
        };
        let setup = self.setup(state, lang);
        let stale = self.read.is_none() || self.read_with.as_ref() != Some(&setup);
        if stale {
            self.read_with = Some(setup.clone());
            self.read = Some(setup.and_then(|setup| {
                SurveyRead::open(name, text.clone(), setup)
                    .map_err(|e| crate::messages::survey_error(lang, &e))
            }));
        }
        if let Some(Ok(read)) = &mut self.read
            && !read.done()
        {
            read.advance(budget_ms, &crate::clock::now_ms);
        }
    }

    /// Selects station `i`: its readings become the lab's current readings.
    ///
    /// # Errors
    /// No such station, or a row whose readings could not be read (why, its line and column
    /// named).
    pub fn select(&mut self, state: &mut UiState, i: usize) -> Result<(), Said> {
        let read = self
            .survey()
            .ok_or_else(|| Said::tr(tx("no survey is open")))?;
        let rows = read.rows.len();
        let row = read.rows.get(i).ok_or_else(|| {
            Said::new(move |lang| lang.fill("no station {}: the survey has {} rows", &[&i, &rows]))
        })?;
        let readings = row
            .readings
            .clone()
            .map_err(|why| Said::new(move |lang| crate::messages::row_error(lang, &why)))?;
        self.selected = Some(i);
        let _ = crate::readout::show_measured(
            state,
            Measured {
                readings,
                source: MeasuredSource::Survey { station: i },
                truth: None,
            },
        );
        Ok(())
    }

    /// The orientations of the stations (as the readings tell them), for the 3D view.
    #[must_use]
    pub fn orientations(&self) -> Vec<Orientation> {
        let Some(read) = self.survey() else {
            return Vec::new();
        };
        // A station's orientation is its QC's; a few thousand are drawn at most.
        (0..read.rows.len().min(5000))
            .filter_map(|i| read.station(i)?.ok()?.orientation())
            .collect()
    }

    /// The survey's readable stations as a field survey's stations file for the calibration
    /// tab (in the model's units: the reference magnitudes divided out), and that tab shown in
    /// the field mode.
    ///
    /// # Errors
    /// No survey read whole, or no station in it with readings.
    pub fn calibrate_from(&self, state: &mut UiState) -> Result<StationsFile, &'static str> {
        let read = self
            .survey()
            .filter(|r| r.done())
            .ok_or(tx("open a survey file on the Survey tab first"))?;
        let readings: Vec<_> = read
            .rows
            .iter()
            .filter_map(|r| r.readings.as_ref().ok().copied())
            .collect();
        if readings.is_empty() {
            return Err(tx("the survey has no station with readings"));
        }
        state.calibration.field = true;
        state.analysis.shown = crate::analysis::Analysis::Calibration;
        Ok(StationsFile {
            name: read.name.clone(),
            stand: None,
            readings,
        })
    }

    /// The tab; returns the stations to hand to the calibration tab when *Calibrate from
    /// these stations* was pressed.
    pub fn ui(
        &mut self,
        state: &mut UiState,
        ctx: &LabCtx<'_>,
        ui: &mut egui::Ui,
    ) -> Option<StationsFile> {
        let lang = ctx.lang;
        ui.label(lang.tr(
            "A survey file (CSV with a header, in the tool's own columns and units) checked \
             station by station against the Earth's field and gravity at the place, as \
             `fluxgate qc` does: total gravity, total field and dip within the limits. Drop \
             the file onto the window, and its profile (JSON) if it is not in the model's \
             units.",
        ));
        setup::ui(self, state, ctx, ui);
        self.advance(state, lang, ctx.work_budget_ms);
        let Some(read) = &self.read else {
            ui.label(RichText::new(lang.tr("No survey is open: drop a survey file (CSV).")).weak());
            return None;
        };
        let read = match read {
            Ok(read) => read,
            Err(why) => {
                ui.label(RichText::new(why).color(on_theme(WARN, ui)));
                return None;
            }
        };
        let mut handed = None;
        let c = read.counts;
        ui.label(lang.fill(
            "{}: {} stations — {} pass, {} fail, {} undefined",
            &[&read.name, &read.rows.len(), &c.pass, &c.fail, &c.undefined],
        ));
        if read.delimiter.decimal_comma() {
            let by = match read.delimiter {
                fluxgate_review::delimiter::Delimiter::Tab => lang.tr("a tab").to_owned(),
                other => format!("`{}`", other.name()),
            };
            ui.label(lang.fill(
                "Fields parted by {}: a number's decimal point may be a comma (-8,25), as \
                 fluxgate qc reads it",
                &[&by],
            ));
        }
        if let Some(line) = read.stopped_at {
            ui.label(
                RichText::new(lang.fill(
                    "Stopped reading at line {}: a record longer than {} bytes (a line without \
                     its end, or a quoted field that never closes), where fluxgate qc stops too",
                    &[&line, &crate::survey::MAX_RECORD],
                ))
                .color(on_theme(WARN, ui)),
            );
        }
        if read.done() {
            ui.horizontal(|ui| {
                if ui
                    .button(lang.tr("Calibrate from these stations"))
                    .on_hover_text(lang.tr(
                        "The stations' readings (divided by the reference's magnitudes) go to \
                         the Calibration tab as a field survey, to fit there",
                    ))
                    .clicked()
                {
                    handed = Some(());
                }
                ui.menu_button(lang.tr("Export"), |ui| export_menu(read, ctx, ui));
            });
        } else {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label(lang.fill(
                    "reading and checking: {}%",
                    &[&format!("{:.0}", 100.0 * read.progress())],
                ));
            });
            ui.ctx().request_repaint();
        }
        let mut clicked = plot::ui(self, ui, lang);
        clicked = table::ui(self, ui, lang).or(clicked);
        if let Some(i) = clicked
            && let Err(why) = self.select(state, i)
        {
            ctx.notify(
                crate::notice::Said::tr("survey"),
                crate::notice::NoticeKind::Refused,
                vec![why],
            );
        }
        handed?;
        match self.calibrate_from(state) {
            Ok(stations) => Some(stations),
            Err(why) => {
                ctx.notify(
                    crate::notice::Said::tr("survey"),
                    crate::notice::NoticeKind::Refused,
                    vec![crate::notice::Said::tr(why)],
                );
                None
            }
        }
    }
}

/// The Export menu: the QC table (the command it is what of, in the hover), the profile file,
/// and the limits' file where the command names one.
fn export_menu(read: &SurveyRead, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
    let lang = ctx.lang;
    let command = read.command();
    if ui
        .button(lang.tr("CSV: the QC table"))
        .on_hover_text(lang.fill("what `{}` prints", &[&command]))
        .clicked()
    {
        ctx.export(crate::export::Action::SurveyQc);
        ui.close();
    }
    if ui
        .button(lang.tr("The profile file (JSON)"))
        .on_hover_text(PROFILE_FILE)
        .clicked()
    {
        ctx.export(crate::export::Action::SurveyProfile);
        ui.close();
    }
    if let Some((name, _)) = read
        .setup
        .files
        .iter()
        .find(|(name, _)| name != PROFILE_FILE)
        && ui
            .button(lang.tr("The limits' file (JSON)"))
            .on_hover_text(lang.fill("{}: what the QC table's command names", &[name]))
            .clicked()
    {
        ctx.export(crate::export::Action::SurveyLimits);
        ui.close();
    }
}
