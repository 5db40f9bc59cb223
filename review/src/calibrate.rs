//! Calibration on a test stand: the layout terms (build deviations, channel biases and scales)
//! that best explain readings taken at known orientations, by nonlinear least squares
//! (Levenberg–Marquardt), with each estimate's 1σ, their correlations, and the stations that
//! do not fit.
//!
//! The residual of a station is the six readings the model predicts for the trial layout at
//! that station's orientation and dip, minus the six measured (all in the model's unit
//! fields). The solver is written out here rather than taken from a crate: the problem is
//! small and dense (≤ 20 parameters), the lab will run it in the browser, whose bundle has no
//! room for a linear-algebra crate, and every step is checked by the tests (exact recovery
//! from noise-free readings; the reported σ against the spread of repeated noisy fits).

use fluxgate_model::{
    Angle, ChannelKey, Field, Layout, LayoutError, LayoutKey, Orientation, Readings, forward,
};
use thiserror::Error;

mod field;
mod job;
mod normal;
pub mod plan;
mod report;
mod solver;
pub mod stations_file;

pub use field::{DipInput, calibrate_field};
pub use job::CalibrationJob;

pub use normal::Dense;

/// A term the fit can estimate: a layout angle (degrees) or a channel's bias or scale.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitKey {
    /// A layout angle, in degrees.
    Layout(LayoutKey),
    /// A channel term, as in the layout file.
    Channel(ChannelKey),
}

impl FitKey {
    /// What a stand fit estimates by default: the six deviations and the fluxgates' biases
    /// and scales (β1, β2 stay nominal: only their sums with Δβ1, Δβ2 enter the model), in
    /// [`LayoutKey::ALL`]'s and [`ChannelKey::ALL`]'s orders.
    pub const STAND_DEFAULT: [Self; STAND_DEFAULT_COUNT] = stand_default();

    /// The key as in the layout file.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Layout(key) => key.name(),
            Self::Channel(key) => key.name(),
        }
    }

    /// The key named `name`, if the fit can estimate it (`beta1` and `beta2` cannot: only
    /// their sums with `dbeta1`, `dbeta2` enter the model).
    #[must_use]
    pub fn parse(name: &str) -> Option<Self> {
        if let Ok(key) = name.parse::<LayoutKey>() {
            return key.is_deviation().then_some(Self::Layout(key));
        }
        name.parse::<ChannelKey>().ok().map(Self::Channel)
    }

    /// Its value in `layout` (degrees for an angle).
    #[must_use]
    pub fn value(self, layout: &Layout) -> f64 {
        match self {
            Self::Layout(key) => layout.get(key).degrees(),
            Self::Channel(key) => layout.channels.get(key),
        }
    }

    fn set(self, layout: &mut Layout, value: f64) {
        match self {
            Self::Layout(key) => *layout.get_mut(key) = Angle::from_degrees(value),
            Self::Channel(key) => *layout.channels.get_mut(key) = value,
        }
    }

    /// The finite-difference step for the Jacobian (in the key's unit).
    const fn step(self) -> f64 {
        match self {
            Self::Layout(_) => 1e-5,
            Self::Channel(_) => 1e-7,
        }
    }
}

/// Whether a stand fit estimates `key` by default: a deviation (not β1, β2).
const fn stand_fits_layout(key: LayoutKey) -> bool {
    key.is_deviation()
}

/// Whether a stand fit estimates `key` by default: a fluxgate's bias or scale (the
/// accelerometers' are not).
const fn stand_fits_channel(key: ChannelKey) -> bool {
    key.is_fluxgate()
}

/// How many terms [`FitKey::STAND_DEFAULT`] has.
const STAND_DEFAULT_COUNT: usize = {
    let mut n = 0;
    let mut i = 0;
    while i < LayoutKey::ALL.len() {
        if stand_fits_layout(LayoutKey::ALL[i]) {
            n += 1;
        }
        i += 1;
    }
    let mut i = 0;
    while i < ChannelKey::ALL.len() {
        if stand_fits_channel(ChannelKey::ALL[i]) {
            n += 1;
        }
        i += 1;
    }
    n
};

/// [`FitKey::STAND_DEFAULT`], built from the model's key tables.
const fn stand_default() -> [FitKey; STAND_DEFAULT_COUNT] {
    let mut out = [FitKey::Layout(LayoutKey::ALL[0]); STAND_DEFAULT_COUNT];
    let mut n = 0;
    let mut i = 0;
    while i < LayoutKey::ALL.len() {
        if stand_fits_layout(LayoutKey::ALL[i]) {
            out[n] = FitKey::Layout(LayoutKey::ALL[i]);
            n += 1;
        }
        i += 1;
    }
    let mut i = 0;
    while i < ChannelKey::ALL.len() {
        if stand_fits_channel(ChannelKey::ALL[i]) {
            out[n] = FitKey::Channel(ChannelKey::ALL[i]);
            n += 1;
        }
        i += 1;
    }
    out
}

/// One station of a test stand: its known orientation and dip, and what the instrument read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StandStation {
    /// The stand's orientation.
    pub orientation: Orientation,
    /// The local dip.
    pub dip: Angle,
    /// The six readings.
    pub readings: Readings,
}

/// One fitted term.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitParameter {
    /// The term.
    pub key: FitKey,
    /// Its value in the nominal layout.
    pub nominal: f64,
    /// The estimate.
    pub estimate: f64,
    /// Its 1σ, from the covariance at the solution scaled by the residual.
    pub sigma: f64,
}

/// How the stations were taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// On a test stand, at known orientations.
    Stand,
    /// In the field: orientations unknown, tied together by the field's strength and dip.
    Field,
}

impl Mode {
    /// `stand` or `field`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Stand => "stand",
            Self::Field => "field",
        }
    }
}

/// An estimate of a quantity that is not a layout term (the field mode's dip).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// Where the fit started.
    pub start: f64,
    /// The estimate.
    pub estimate: f64,
    /// Its 1σ.
    pub sigma: f64,
}

/// A sensor's reading noise as the fit estimates it from its own residuals.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorNoise {
    /// `fluxgate` or `accelerometer`.
    pub sensor: &'static str,
    /// The residuals' 1σ, `√(RSS / dof)`, in the model's unit fields.
    pub sigma: f64,
    /// Its degrees of freedom: the sensor's readings less the unknowns they determine.
    pub dof: f64,
}

/// The result of a fit.
#[derive(Clone, Debug, PartialEq)]
pub struct Calibration {
    /// How the stations were taken.
    pub mode: Mode,
    /// The dip, degrees, when the field mode fitted it.
    pub dip: Option<Estimate>,
    /// Each station's azimuth, degrees, as the field mode fitted it (empty on a stand).
    pub azimuths: Vec<f64>,
    /// The nominal layout with every fitted term at its estimate.
    pub layout: Layout,
    /// The fitted terms, in the order asked for.
    pub parameters: Vec<FitParameter>,
    /// Levenberg–Marquardt iterations taken.
    pub iterations: usize,
    /// Whether the last step was below the tolerance (rather than the iteration limit).
    pub converged: bool,
    /// The residual's root mean square over every reading.
    pub residual_rms: f64,
    /// Its RMS per residual channel: `gx` … `Fz` on a stand; `Fx`, `Fy`, `Fz` and `|g|`
    /// (the accelerometers' magnitude against 1) in the field.
    pub channel_rms: Vec<(&'static str, f64)>,
    /// Its RMS per station.
    pub station_rms: Vec<f64>,
    /// Every pair's correlation, the largest |r| first.
    pub correlations: Vec<(FitKey, FitKey, f64)>,
    /// Stations (from 0) with a reading more than 3σ off the fit (its sensor's σ, and its
    /// own leverage).
    pub outliers: Vec<usize>,
    /// The noise of each sensor some fitted term moves, as estimated: every 1σ is scaled by
    /// its own sensor's (fluxgates first).
    pub noise: Vec<SensorNoise>,
}

/// The most stations the field mode takes. Each station's azimuth is eliminated from the
/// normal equations (a Schur complement), so time and memory grow as the stations: 50 000
/// stations hold the Jacobian in about 32 MB (20 terms) and fit in seconds natively.
pub const MAX_FIELD_STATIONS: usize = 50_000;

/// A reading off the fit by less than this (in the unit fields) is never an outlier.
pub const OUTLIER_FLOOR: f64 = 1e-12;

/// Above this |r|, two terms are not separable with these stations.
pub const NOT_SEPARABLE: f64 = 0.9;

/// Why a fit cannot be made.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum CalibrationError {
    /// Fewer readings than terms to fit.
    #[error(
        "{stations} {} {} readings, fewer than the {parameters} terms to fit \
         (each station gives six)",
        if *stations == 1 { "station gives" } else { "stations give" },
        6 * stations
    )]
    TooFewStations {
        /// Stations given.
        stations: usize,
        /// Terms asked for.
        parameters: usize,
    },
    /// More field stations than the field mode takes.
    #[error(
        "{stations} field stations are more than {max}, the most the field mode takes (fit a \
         sample of the survey)"
    )]
    TooManyStations {
        /// Stations given.
        stations: usize,
        /// The most the field mode takes ([`MAX_FIELD_STATIONS`]).
        max: usize,
    },
    /// A sensor's readings leave no degree of freedom over the unknowns they determine, so
    /// its noise, and every σ, cannot be estimated.
    #[error(
        "sigma cannot be estimated: the {readings} {sensors} readings leave no degrees of \
         freedom over the {unknowns} unknowns they determine (add stations)"
    )]
    NoDegreesOfFreedom {
        /// The sensor: `fluxgate` or `accelerometer`.
        sensors: &'static str,
        /// Its readings (residual rows).
        readings: usize,
        /// The unknowns they determine.
        unknowns: usize,
    },
    /// The fit's numbers overflowed: readings far outside the model's unit fields.
    #[error(
        "the fit is unusable: its {0} is not a finite number (are the readings in the model's \
         unit fields, |G| = |M| = 1?)"
    )]
    NotFinite(&'static str),
    /// A station with a non-finite reading or angle, or a dip outside ±90°.
    #[error("station {station}: {why}")]
    BadStation {
        /// The station, from 1.
        station: usize,
        /// What is wrong.
        why: String,
    },
    /// A term that no station's reading depends on.
    #[error("no station excites `{0}`: the readings do not depend on it (add stations that do)")]
    NotExcited(&'static str),
    /// Two terms the stations cannot tell apart.
    #[error(
        "the stations cannot tell `{0}` from `{1}` (their effects on the readings are the \
         same): add stations at other orientations, or fit one of them only"
    )]
    NotSeparable(&'static str, &'static str),
    /// A plan judged against a reading noise that is zero (or not finite).
    #[error(
        "the reading noise must be finite and above zero on both sensors to predict a 1σ \
         (noise_g = {gravity}, noise_m = {field} in the tolerance file)"
    )]
    Noise {
        /// On the accelerometers.
        gravity: f64,
        /// On the fluxgates.
        field: f64,
    },
    /// The field mode's dip outside ±90°.
    #[error("the dip {0} is outside -90 to 90 degrees")]
    Dip(f64),
    /// A key asked for twice.
    #[error("`{0}` is asked for twice")]
    Duplicate(&'static str),
    /// The nominal layout, or a trial one, cannot be used.
    #[error("layout: {0}")]
    Layout(#[from] LayoutError),
}

/// Fits `keys` of `nominal` to the stations by Levenberg–Marquardt.
///
/// # Errors
/// [`CalibrationError`]: too few stations, a bad station, a key asked twice, a term the
/// stations do not excite or cannot separate from another, or an unusable layout.
pub fn calibrate_stand(
    nominal: &Layout,
    keys: &[FitKey],
    stations: &[StandStation],
) -> Result<Calibration, CalibrationError> {
    CalibrationJob::stand(nominal, keys, stations)?.run()
}

/// The residual channels of a stand station.
const STAND_CHANNELS: [&str; 6] = ["gx", "gy", "gz", "Fx", "Fy", "Fz"];

/// What both modes check first: a usable nominal layout, and each key asked for once.
fn check_layout_and_keys(nominal: &Layout, keys: &[FitKey]) -> Result<(), CalibrationError> {
    nominal.check()?;
    for (i, key) in keys.iter().enumerate() {
        if keys[..i].contains(key) {
            return Err(CalibrationError::Duplicate(key.name()));
        }
    }
    Ok(())
}

fn check_inputs(
    nominal: &Layout,
    keys: &[FitKey],
    stations: &[StandStation],
) -> Result<(), CalibrationError> {
    check_layout_and_keys(nominal, keys)?;
    if 6 * stations.len() < keys.len() {
        return Err(CalibrationError::TooFewStations {
            stations: stations.len(),
            parameters: keys.len(),
        });
    }
    for (i, s) in stations.iter().enumerate() {
        let bad = |why: &str| CalibrationError::BadStation {
            station: i + 1,
            why: why.to_owned(),
        };
        if let Some(why) = reading_problem(&s.readings) {
            return Err(bad(&why));
        }
        let o = &s.orientation;
        if !(o.azimuth.is_finite() && o.zenith.is_finite() && o.visir.is_finite()) {
            return Err(bad("an angle is not a finite number"));
        }
        // θ = 200 is not θ = 160 without turning α and φ too: a stand's station outside
        // [0, 180] is a mistake in the file, as `fluxgate simulate` says of such a row. The
        // margin takes the round trip through radians (180° may come back as 180.00000000000003).
        let zenith = o.zenith.degrees();
        if !(-1e-9..=180.0 + 1e-9).contains(&zenith) {
            return Err(bad(&format!(
                "the zenith angle {} is outside 0 to 180 degrees",
                crate::shown::number(zenith)
            )));
        }
        if !(s.dip.is_finite() && s.dip.degrees().abs() <= 90.0) {
            return Err(bad(&format!(
                "the dip {} is outside -90 to 90 degrees",
                s.dip.degrees()
            )));
        }
    }
    Ok(())
}

/// The largest reading a station may have, in the model's unit fields: a real one is about 1
/// (|G| = |M| = 1, times a scale near 1, plus a bias), so one past this is in other units.
pub const MAX_READING: f64 = 100.0;

/// What is wrong with a station's readings: one not finite, or far outside the unit fields.
fn reading_problem(readings: &Readings) -> Option<String> {
    if let Some(reading) = readings.first_non_finite() {
        return Some(format!("reading {reading} is not a finite number"));
    }
    let (name, value) = fluxgate_model::Reading::ALL
        .into_iter()
        .zip(readings.to_array())
        .find(|(_, v)| v.abs() > MAX_READING)?;
    Some(format!(
        "reading {name} = {value:e} is far outside the model's unit fields (|G| = |M| = 1; \
         divide the readings by the field's strength)"
    ))
}

/// The least-squares problem: parameters → residuals.
#[derive(Clone, Debug)]
pub(crate) struct Problem {
    nominal: Layout,
    keys: Vec<FitKey>,
    stations: Vec<StandStation>,
}

/// `nominal` with each of `keys` at its value in `p` (further values of `p` ignored).
fn layout_with(nominal: &Layout, keys: &[FitKey], p: &[f64]) -> Layout {
    let mut layout = *nominal;
    for (key, &v) in keys.iter().zip(p) {
        key.set(&mut layout, v);
    }
    layout
}

impl Problem {
    fn layout(&self, p: &[f64]) -> Layout {
        layout_with(&self.nominal, &self.keys, p)
    }

    /// The residuals (predicted − read), six per station, or why the layout is unusable.
    fn stand_residuals(&self, p: &[f64]) -> Result<Vec<f64>, LayoutError> {
        let layout = self.layout(p);
        layout.check()?;
        let k = layout.fluxgates_from_body();
        let mut r = Vec::with_capacity(6 * self.stations.len());
        for s in &self.stations {
            let field = Field { dip: s.dip };
            let predicted =
                forward::simulate_with(&s.orientation, &field, k, &layout.channels).to_array();
            for (p, m) in predicted.iter().zip(s.readings.to_array()) {
                r.push(p - m);
            }
        }
        Ok(r)
    }
}

/// The sensor of each of a stand station's residuals ([`STAND_CHANNELS`]).
const STAND_GROUPS: [solver::Group; 6] = {
    use solver::Group::{Accelerometers as A, Fluxgates as F};
    [A, A, A, F, F, F]
};

impl solver::LeastSquares for Problem {
    fn residuals(&self, p: &[f64]) -> Result<Vec<f64>, LayoutError> {
        self.stand_residuals(p)
    }

    fn groups(&self) -> &'static [solver::Group] {
        &STAND_GROUPS
    }

    fn step(&self, i: usize) -> f64 {
        self.keys[i].step()
    }

    fn name(&self, i: usize) -> &'static str {
        self.keys[i].name()
    }
}

#[cfg(test)]
mod noise_tests;
#[cfg(test)]
mod tests;
