//! Readings from data — a survey's station or a live sensor — shown in place of the
//! simulated ones. Plain data: the readings in the model's units (the profile applied and the
//! reference magnitudes divided out by whoever made them), where they came from, and the
//! truth where one is known (a simulated board). Not part of the address or the saved
//! state: a link opens the simulation; a survey or a stream is opened again.

use fluxgate_model::Readings;

/// Where measured readings came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeasuredSource {
    /// A station of the survey open in the Survey tab (0-based row of the file's data).
    Survey {
        /// The station's index among the survey's rows.
        station: usize,
    },
    /// The live sensor (a serial board, the simulated board or a replay).
    Live,
}

/// The orientation and dip a reading was made at, degrees, where it is known.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Truth {
    /// α, degrees.
    pub alpha: f64,
    /// θ, degrees.
    pub theta: f64,
    /// φ, degrees.
    pub phi: f64,
    /// ν, degrees.
    pub dip: f64,
}

/// Readings from data, shown as the lab's current readings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// The six readings in the model's units (|G| ≈ |M| ≈ 1).
    pub readings: Readings,
    /// Where they came from.
    pub source: MeasuredSource,
    /// The truth they were made at, where known (the simulated board); `None` for real data:
    /// the readouts then show no errors, only what each method recovers.
    pub truth: Option<Truth>,
}

/// The orientation and dip of the simulation, degrees, kept while measured readings move the
/// sliders.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimulatedAngles {
    /// α, degrees.
    pub alpha: f64,
    /// θ, degrees.
    pub theta: f64,
    /// φ, degrees.
    pub phi: f64,
    /// ν, degrees.
    pub dip: f64,
}
