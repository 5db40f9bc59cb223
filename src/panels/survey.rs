//! The Survey tab: a survey file (CSV with a header) opened or dropped, read through a tool
//! profile (a built-in or a profile file) against the reference (the *Place on Earth*
//! section's place and date, or numbers) and checked station by station as `fluxgate qc`
//! does ([`crate::survey`]), a slice of rows a frame with the progress shown; the QC table and
//! a plot of a delta against the station or a passthrough column with the limits as a band.
//! Selecting a station (a row, or a point of the plot) makes its readings the lab's current
//! readings ([`crate::readout::show_measured`]).

mod plot;
mod table;

use eframe::egui::{self, RichText};
use fluxgate_model::Orientation;
use fluxgate_review::gravity::normal_gravity;
use fluxgate_review::profile::{Reference, STANDARD_GRAVITY, ToolProfile};
use fluxgate_review::qc::Limits;

use crate::calibration_run::StationsFile;
use crate::format::{WARN, on_theme};
use crate::i18n::Lang;
use crate::i18n::tx;
use crate::lab_ctx::LabCtx;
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
}

impl ProfileChoice {
    /// The profile.
    #[must_use]
    pub fn profile(&self) -> ToolProfile {
        match self {
            Self::BuiltIn("si") => ToolProfile::si(),
            Self::BuiltIn(_) => ToolProfile::normalised(),
            Self::File(_, p) => (**p).clone(),
        }
    }

    /// What `fluxgate qc --profile` is given for it: the built-in's name, or the file's.
    #[must_use]
    pub fn argument(&self) -> &str {
        match self {
            Self::BuiltIn(name) => name,
            Self::File(..) => PROFILE_FILE,
        }
    }
}

pub use crate::survey::PROFILE_FILE;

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
    /// The reading (or read) survey, or why the file cannot be read.
    pub read: Option<Result<SurveyRead, String>>,
    /// The station selected (an index into the rows).
    pub selected: Option<usize>,
    /// The plot's quantity (0 d_btotal, 1 d_dip, 2 d_gtotal) and its x axis (`None`: the
    /// station's number; `Some(k)`: passthrough column k).
    pub plot_of: (usize, Option<usize>),
    /// What the reading was started with (or why it could not be).
    read_with: Option<Result<SurveySetup, String>>,
}

impl Default for Survey {
    fn default() -> Self {
        Self {
            source: None,
            profile: ProfileChoice::BuiltIn("normalised"),
            reference: ReferenceChoice::Place,
            read: None,
            selected: None,
            plot_of: (0, None),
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
        self.profile = ProfileChoice::File(name, Box::new(profile));
    }

    /// The survey read so far, if it could be opened.
    #[must_use]
    pub fn survey(&self) -> Option<&SurveyRead> {
        self.read.as_ref().and_then(|r| r.as_ref().ok())
    }

    /// What the survey is checked with now, or why there is no reference.
    ///
    /// # Errors
    /// The place's problem (WMM2025 does not cover it), in `lang`.
    pub fn setup(&self, state: &UiState, lang: Lang) -> Result<SurveySetup, String> {
        let (reference, flags) = match self.reference {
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
        };
        Ok(SurveySetup {
            profile: self.profile.profile(),
            reference,
            limits: Limits::default(),
            believed: state.params.believed_layout(),
            flags: format!("--profile {} {flags}", self.profile.argument()),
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
    /// No such station, or a row whose readings could not be read (why).
    pub fn select(&mut self, state: &mut UiState, i: usize) -> Result<(), String> {
        let read = self.survey().ok_or("no survey is open")?;
        let row = read
            .rows
            .get(i)
            .ok_or_else(|| format!("no station {i}: the survey has {} rows", read.rows.len()))?;
        let readings = row.readings.clone()?;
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
        self.choices(state, lang, ui);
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
                ui.menu_button(lang.tr("Export"), |ui| {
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
                });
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
                vec![crate::notice::Said::same(why)],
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

    /// The profile and the reference.
    fn choices(&mut self, state: &UiState, lang: Lang, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label(lang.tr("Profile:"));
            for name in ["normalised", "si"] {
                let chosen = self.profile == ProfileChoice::BuiltIn(name);
                if ui.selectable_label(chosen, name).clicked() {
                    self.profile = ProfileChoice::BuiltIn(name);
                }
            }
            if let ProfileChoice::File(name, _) = &self.profile {
                let _ = ui.selectable_label(true, name.as_str());
            }
        })
        .response
        .on_hover_text(lang.tr(
            "normalised: gx … Fz in the model's units (fractions of the reference); si: the same \
             columns in m/s² and nT; or drop a profile file (JSON) naming the columns, signs \
             and units",
        ));
        ui.horizontal_wrapped(|ui| {
            ui.label(lang.tr("Reference:"));
            let from_place = self.reference == ReferenceChoice::Place;
            if ui
                .selectable_label(from_place, lang.tr("the place and date"))
                .on_hover_text(lang.tr("WMM2025 and WGS 84 normal gravity at the Place on Earth section's place and date"))
                .clicked()
            {
                self.reference = ReferenceChoice::Place;
            }
            if ui
                .selectable_label(!from_place, lang.tr("numbers"))
                .clicked()
                && from_place
            {
                let now = self.setup(state, lang).map_or(
                    Reference {
                        gravity: STANDARD_GRAVITY,
                        field: 50_000.0,
                        dip: 70.0,
                    },
                    |s| s.reference,
                );
                self.reference = ReferenceChoice::Given(now);
            }
        });
        if let ReferenceChoice::Given(r) = &mut self.reference {
            ui.horizontal_wrapped(|ui| {
                ui.label(lang.tr("field (nT)"));
                ui.add(
                    egui::DragValue::new(&mut r.field)
                        .range(1.0..=1e6)
                        .speed(10.0),
                );
                ui.label(lang.tr("dip (°)"));
                ui.add(
                    egui::DragValue::new(&mut r.dip)
                        .range(-90.0..=90.0)
                        .speed(0.01),
                );
                ui.label(lang.tr("gravity (m/s²)"));
                ui.add(
                    egui::DragValue::new(&mut r.gravity)
                        .range(1.0..=100.0)
                        .speed(0.001),
                );
            });
        } else if let Ok(setup) = self.setup(state, lang) {
            let r = setup.reference;
            ui.label(
                RichText::new(lang.fill(
                    "the Earth there: {} nT, dip {}°, gravity {} m/s²",
                    &[
                        &format!("{:.0}", r.field),
                        &format!("{:.2}", r.dip),
                        &format!("{:.5}", r.gravity),
                    ],
                ))
                .small(),
            );
        }
        let l = Limits::default();
        ui.label(
            RichText::new(lang.fill(
                "limits: {} mg, {} nT, {}° (the common defaults)",
                &[&l.gtotal_mg, &l.btotal_nt, &l.dip_deg],
            ))
            .small()
            .weak(),
        );
    }
}
