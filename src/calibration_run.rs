//! The calibration tab's work, kept out of its drawing: where the stations come from (a
//! simulated stand or field survey of the sensor as built, with noise, or a stations file),
//! what is fitted, and the fit itself, run a few Levenberg–Marquardt iterations a frame so the
//! page never freezes (a 200-station field fit takes ~0.2 s in the browser).

use fluxgate_model::{Method, Orientation, Readings, Recovery, Vector};
use fluxgate_review::Draws;
use fluxgate_review::calibrate::{
    Calibration, CalibrationJob, DipInput, FitKey, Mode, StandStation,
};

use crate::i18n::Lang;
use crate::params::Params;
pub use crate::state::calibration::{
    CalibrationSettings, FitSet, MAX_NOISE, SURVEY_STATIONS, StandPlan,
};

/// Stations read from a file: a stand's (with orientations) when the file has them, and the
/// readings alone for the field mode.
#[derive(Clone, Debug, PartialEq)]
pub struct StationsFile {
    /// The file's name.
    pub name: String,
    /// The stand's stations, when the file has `alpha,theta,phi,dip`.
    pub stand: Option<Vec<StandStation>>,
    /// Every station's readings.
    pub readings: Vec<Readings>,
}

impl StationsFile {
    /// Reads `text` (see [`fluxgate_review::calibrate::stations_file`]).
    ///
    /// # Errors
    /// The reader's: a missing column, a value that is not a number, not CSV.
    pub fn parse(
        name: &str,
        text: &str,
    ) -> Result<Self, fluxgate_review::calibrate::stations_file::StationsFileError> {
        use fluxgate_review::calibrate::stations_file as file;
        // A stand's rows hold the readings too: the text is read once either way.
        let (stand, readings) = if file::has_orientations(text) {
            let stand = file::read_stand(text.as_bytes())?;
            let readings = stand.iter().map(|s| s.readings).collect();
            (Some(stand), readings)
        } else {
            (None, file::read_field(text.as_bytes())?)
        };
        Ok(Self {
            name: name.to_owned(),
            stand,
            readings,
        })
    }
}

/// The stations a fit is made from.
#[derive(Clone, Debug, PartialEq)]
pub enum Stations {
    /// Known orientations.
    Stand(Vec<StandStation>),
    /// Readings only, and the orientations to draw them at (the truth when simulated, the
    /// believed layout's recovery when read from a file).
    Field(Vec<Readings>, Vec<Orientation>),
}

impl Stations {
    /// The orientations to draw in the 3D view.
    #[must_use]
    pub fn orientations(&self) -> Vec<Orientation> {
        match self {
            Self::Stand(s) => s.iter().map(|s| s.orientation).collect(),
            Self::Field(_, o) => o.clone(),
        }
    }
}

/// Simulated stations: the sensor as built read at the plan's (or a seeded survey's)
/// orientations at the current dip, with the noise.
#[must_use]
pub fn simulate(settings: &CalibrationSettings, params: &Params) -> Stations {
    let built = params.layout();
    let field = params.field();
    let mut draws = Draws::new(settings.seed);
    let orientations = if settings.field {
        // A survey: azimuth and toolface anywhere, inclination spread over 0–90°.
        (0..settings.stations)
            .map(|_| {
                let (a, t, p) = (draws.uniform(), draws.uniform(), draws.uniform());
                Orientation::from_degrees(360.0 * a, 90.0 * t, 360.0 * p)
            })
            .collect()
    } else {
        settings.plan.orientations()
    };
    let readings: Vec<Readings> = orientations
        .iter()
        .map(|o| {
            let exact = fluxgate_model::forward::simulate(o, &field, &built);
            let mut noise = || {
                glam::DVec3::new(draws.normal(), draws.normal(), draws.normal()) * settings.noise
            };
            Readings {
                gravity: Vector::new(exact.gravity.components() + noise()),
                fluxgates: Vector::new(exact.fluxgates.components() + noise()),
            }
        })
        .collect();
    if settings.field {
        Stations::Field(readings, orientations)
    } else {
        Stations::Stand(
            orientations
                .iter()
                .zip(readings)
                .map(|(o, readings)| StandStation {
                    orientation: *o,
                    dip: field.dip,
                    readings,
                })
                .collect(),
        )
    }
}

/// The stations of `file` for the mode.
///
/// # Errors
/// A stand fit of a file without orientations; more field stations than the lab fits.
pub fn from_file(
    file: &StationsFile,
    settings: &CalibrationSettings,
    params: &Params,
) -> Result<Stations, StationsError> {
    if settings.field {
        if file.readings.len() > LAB_FIELD_STATIONS {
            return Err(StationsError::TooManyForTheLab {
                count: file.readings.len(),
                max: LAB_FIELD_STATIONS,
            });
        }
        let recovery = Recovery::new(Method::Exact, &params.believed_layout()).ok();
        let orientations = file
            .readings
            .iter()
            .filter_map(|r| {
                let a = fluxgate_model::survey(r, recovery.as_ref()?).ok()?;
                Some(Orientation {
                    azimuth: a.azimuth,
                    zenith: a.zenith,
                    visir: a.visir,
                })
            })
            .collect();
        return Ok(Stations::Field(file.readings.clone(), orientations));
    }
    file.stand
        .clone()
        .map(Stations::Stand)
        .ok_or(StationsError::NoOrientations)
}

/// Why the calibration tab cannot take a stations file's stations for a fit (said in the UI's
/// language by [`crate::messages::stations_error`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StationsError {
    /// More field stations than the lab fits a frame an iteration.
    #[error(
        "{count} field stations are more than the {max} the lab fits (each iteration takes one \
         frame, and the page must stay responsive): fit them with `fluxgate calibrate --mode \
         field`, which takes 50 000"
    )]
    TooManyForTheLab {
        /// The file's stations.
        count: usize,
        /// [`LAB_FIELD_STATIONS`].
        max: usize,
    },
    /// A stand fit of a file without the stations' orientations.
    #[error(
        "the file has no alpha, theta, phi, dip columns: a stand fit needs the stations' \
         orientations (fit it in the field mode)"
    )]
    NoOrientations,
}

/// The most field stations the lab fits: one Levenberg–Marquardt iteration runs in one frame,
/// and it grows with the stations (`fluxgate calibrate` takes up to
/// [`fluxgate_review::calibrate::MAX_FIELD_STATIONS`]).
pub const LAB_FIELD_STATIONS: usize = 2000;

/// A fit running or done: what it was made from, and how far it is.
#[derive(Clone, Debug)]
pub struct CalibrationRun {
    /// The settings and layouts it was made with, and the file's name if from a file.
    pub of: (CalibrationSettings, Params, Option<String>),
    /// The stations.
    pub stations: Stations,
    /// The fit under way.
    job: Option<CalibrationJob>,
    /// The fit, or why there is none; `None` while it runs.
    pub result: Option<Result<Calibration, String>>,
}

impl CalibrationRun {
    /// Starts fitting `stations` from the believed layout.
    #[must_use]
    pub fn start(
        of: (CalibrationSettings, Params, Option<String>),
        stations: Stations,
        lang: Lang,
    ) -> Self {
        let (settings, params) = (&of.0, &of.1);
        let believed = params.believed_layout();
        let keys = settings.fit.keys();
        let job = match &stations {
            Stations::Stand(s) => CalibrationJob::stand(&believed, &keys, s),
            Stations::Field(readings, _) => {
                let dip = params.field().dip;
                let dip = if settings.fit_dip {
                    DipInput::Fitted(dip)
                } else {
                    DipInput::Known(dip)
                };
                CalibrationJob::field(&believed, &keys, readings, dip)
            }
        };
        let (job, result) = match job {
            Ok(job) => (Some(job), None),
            Err(e) => (None, Some(Err(failed(lang, &e)))),
        };
        Self {
            of,
            stations,
            job,
            result,
        }
    }

    /// Iterates until `budget_ms` of `clock` has passed (at least one iteration); once the
    /// iterations are done, the next call finishes the fit (the covariance and the report)
    /// and does nothing else, so no frame carries both.
    pub fn advance(&mut self, budget_ms: f64, clock: &dyn Fn() -> f64, lang: Lang) {
        let start = clock();
        while let Some(job) = &mut self.job {
            if job.done() {
                if let Some(job) = self.job.take() {
                    self.result = Some(job.finish().map_err(|e| failed(lang, &e)));
                }
                return;
            }
            if let Err(e) = job.iterate() {
                self.job = None;
                self.result = Some(Err(failed(lang, &e)));
                return;
            }
            if clock() - start >= budget_ms {
                return;
            }
        }
    }

    /// While running: the iterations so far and the residual rms now.
    #[must_use]
    pub fn progress(&self) -> Option<(usize, f64)> {
        self.job
            .as_ref()
            .map(|j| (j.iterations(), j.residual_rms()))
    }

    /// Stops a fit under way (its result: stopped).
    pub fn cancel(&mut self, lang: Lang) {
        if self.job.take().is_some() {
            self.result = Some(Err(lang.tr("stopped before it converged").to_owned()));
        }
    }

    /// The fit's mode.
    #[must_use]
    pub fn mode(&self) -> Mode {
        match self.stations {
            Stations::Stand(_) => Mode::Stand,
            Stations::Field(..) => Mode::Field,
        }
    }
}

fn failed(lang: Lang, e: &fluxgate_review::calibrate::CalibrationError) -> String {
    lang.fill(
        "the fit failed: {}",
        &[&crate::messages::calibration_error(lang, e)],
    )
}

/// Whether `key` is a layout angle (shown in degrees) rather than a channel term.
#[must_use]
pub const fn is_angle(key: FitKey) -> bool {
    matches!(key, FitKey::Layout(_))
}

/// The symbol the tab shows for `key`: the paper's (Δβ1, δx, λ…) or the channel's (b_x, s_x).
#[must_use]
pub const fn symbol(key: FitKey) -> &'static str {
    match key {
        FitKey::Layout(key) => key.symbol(),
        FitKey::Channel(key) => key.symbol(),
    }
}
