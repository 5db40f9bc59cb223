//! A live session: a source's port, the pipeline behind it, and what the Live tab keeps of
//! the stream — the strip chart's last 30 s, the last second's readings (is the board still?),
//! the captured stations and their coverage of the sphere, the QC against the place, a
//! recording. Plain, no UI: stepped once a frame with the frame's time.

use std::collections::VecDeque;

use fluxgate_model::{Angle, Layout, Method, Orientation, PartialAngles, Readings, Recovery};
use fluxgate_review::line_protocol::LineFormat;
use fluxgate_review::profile::{Reference, ToolProfile};
use fluxgate_review::qc::{self, Limits, StationQc};

use super::pipeline::{FormatChoice, Pipeline};
use super::port::{Port, PortEvent};
use super::record::Recording;
use super::replay::ReplayPort;
use super::sim::SimPort;
use crate::state::measured::{Measured, MeasuredSource, Truth};

/// Bytes taken from a port per frame.
pub const MAX_BYTES_PER_FRAME: usize = 1 << 18;

/// How long the strip chart reaches back, s.
pub const HISTORY_S: f64 = 30.0;

/// How near two stations' gravity or field directions may be, degrees, for an automatic
/// capture to count the second as new.
pub const NEW_STATION_DEG: f64 = 10.0;

/// How far a direction may be from every station's tool axis to count as covered, degrees.
pub const COVERED_DEG: f64 = 30.0;

/// Where a session's bytes come from.
pub enum Source {
    /// The simulated board.
    Sim(Box<SimPort>),
    /// A recording.
    Replay(Box<ReplayPort>),
    /// The platform's serial port.
    Serial(Box<dyn Port>),
}

impl Source {
    fn port(&mut self) -> &mut dyn Port {
        match self {
            Self::Sim(p) => p.as_mut(),
            Self::Replay(p) => p.as_mut(),
            Self::Serial(p) => p.as_mut(),
        }
    }

    /// The name in `state().live.source`: `sim`, `replay` or `serial`.
    #[must_use]
    pub const fn name(&self) -> &'static str {
        match self {
            Self::Sim(_) => "sim",
            Self::Replay(_) => "replay",
            Self::Serial(_) => "serial",
        }
    }
}

/// One point of the strip chart: the smoothed reading's angles, degrees, and |B|, nT.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Seconds on the session's clock.
    pub t_s: f64,
    /// α, θ, φ, |B| (nT) and ν, where defined.
    pub values: [Option<f64>; 5],
}

/// A captured station.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Station {
    /// The smoothed readings at the capture.
    pub readings: [f64; 6],
    /// The orientation they give (α 0 where vertical), if θ is defined.
    pub orientation: Option<Orientation>,
}

/// A live session.
pub struct Session {
    /// The source.
    pub source: Source,
    /// The port's name, once it opened.
    pub name: Option<String>,
    /// Whether the port is open.
    pub connected: bool,
    /// Why the port closed, when it was not asked to (an unplugged board).
    pub closed_because: Option<String>,
    /// The pipeline.
    pub pipeline: Pipeline,
    /// The session's clock, ms (the frames' time summed).
    pub clock_ms: f64,
    /// The strip chart's samples, the last [`HISTORY_S`].
    pub history: VecDeque<Sample>,
    last_second: VecDeque<(f64, [f64; 6])>,
    /// The stations captured.
    pub stations: Vec<Station>,
    /// Whether a still board is captured by itself.
    pub auto_capture: bool,
    /// The stillness under which the board counts as still: the rms over the six channels of
    /// their standard deviation over the last second, a fraction of |G| and |M|.
    pub still_below: f64,
    /// The recording under way.
    pub recording: Option<Recording>,
    /// The last smoothed QC.
    pub qc: Option<StationQc>,
    /// The QC's limits.
    pub limits: Limits,
}

impl Session {
    /// A session reading `source` in `choice`'s format (CSV under `csv`), divided by
    /// `reference`, smoothed over `window` readings.
    #[must_use]
    pub fn new(
        source: Source,
        choice: FormatChoice,
        csv: ToolProfile,
        reference: Reference,
        window: usize,
    ) -> Self {
        Self {
            source,
            name: None,
            connected: false,
            closed_because: None,
            pipeline: Pipeline::new(choice, csv, reference, window),
            clock_ms: 0.0,
            history: VecDeque::new(),
            last_second: VecDeque::new(),
            stations: Vec::new(),
            auto_capture: true,
            still_below: 3e-3,
            recording: None,
            qc: None,
            limits: Limits::default(),
        }
    }

    /// Reads the stream in another format from now on (counters, stations and recording
    /// kept; the line under way is lost).
    pub fn set_format(&mut self, choice: FormatChoice, csv: ToolProfile) {
        let reference = *self.pipeline.reference();
        let window = self.pipeline.window_len();
        self.pipeline = Pipeline::new(choice, csv, reference, window);
        self.recording = None;
    }

    /// Lets `dt_ms` pass, reads what the port has, and returns the readings to show (the
    /// smoothed ones, recovered with `believed`), if there are any.
    pub fn step(&mut self, dt_ms: f64, believed: &Layout) -> Option<Measured> {
        let dt_ms = if dt_ms.is_finite() {
            dt_ms.max(0.0)
        } else {
            0.0
        };
        self.clock_ms += dt_ms;
        match &mut self.source {
            Source::Sim(p) => p.advance(dt_ms),
            Source::Replay(p) => p.advance(dt_ms),
            Source::Serial(_) => {}
        }
        for event in self.source.port().poll(MAX_BYTES_PER_FRAME) {
            match event {
                PortEvent::Opened { name } => {
                    self.name = Some(name);
                    self.connected = true;
                    self.closed_because = None;
                }
                PortEvent::Bytes(bytes) => self.pipeline.feed(&bytes, self.clock_ms),
                PortEvent::Closed { reason } => {
                    self.connected = false;
                    self.closed_because = reason;
                }
            }
        }
        for r in self.pipeline.drain() {
            if let Some(rec) = &mut self.recording {
                rec.push(r.t_ms, &r.line);
            }
            self.last_second.push_back((r.t_ms, r.values));
        }
        while self
            .last_second
            .front()
            .is_some_and(|(t, _)| *t < self.clock_ms - 1000.0)
            || self.last_second.len() > super::pipeline::QUEUE
        {
            self.last_second.pop_front();
        }
        let smoothed = self.pipeline.smoothed()?;
        let readings = Readings::from_array(smoothed);
        let recovery = Recovery::new(Method::Exact, believed).ok()?;
        let reference = *self.pipeline.reference();
        let check = qc::check(&readings, &recovery, &reference, &self.limits);
        self.sample(&check);
        self.qc = Some(check);
        if self.auto_capture && self.is_still() && self.is_new(&smoothed) {
            self.capture();
        }
        let truth = match &self.source {
            Source::Sim(p) => p.truth(),
            _ => None,
        };
        Some(Measured {
            readings,
            source: MeasuredSource::Live,
            truth: truth.map(|t: Truth| Truth { ..t }),
        })
    }

    fn sample(&mut self, check: &StationQc) {
        let a: PartialAngles = check.angles;
        let t_s = self.clock_ms / 1000.0;
        self.history.push_back(Sample {
            t_s,
            values: [
                a.azimuth.map(Angle::full_turn_degrees),
                a.zenith.map(Angle::degrees),
                a.visir.map(Angle::full_turn_degrees),
                check.btotal,
                a.dip.map(Angle::degrees),
            ],
        });
        while self
            .history
            .front()
            .is_some_and(|s| s.t_s < t_s - HISTORY_S)
        {
            self.history.pop_front();
        }
    }

    /// The rms over the six channels of their standard deviation over the last second;
    /// `None` with fewer than 5 readings in it.
    #[must_use]
    pub fn stillness(&self) -> Option<f64> {
        let n = self.last_second.len();
        if n < 5 {
            return None;
        }
        #[allow(clippy::cast_precision_loss)]
        let nf = n as f64;
        let mut total = 0.0;
        for k in 0..6 {
            let mean = self.last_second.iter().map(|(_, v)| v[k]).sum::<f64>() / nf;
            total += self
                .last_second
                .iter()
                .map(|(_, v)| (v[k] - mean).powi(2))
                .sum::<f64>()
                / nf;
        }
        Some((total / 6.0).sqrt()).filter(|s| s.is_finite())
    }

    /// Whether the board is still: [`Session::stillness`] under [`Session::still_below`].
    #[must_use]
    pub fn is_still(&self) -> bool {
        self.stillness().is_some_and(|s| s < self.still_below)
    }

    /// Whether `readings`' gravity or field points more than [`NEW_STATION_DEG`] from each
    /// captured station's.
    fn is_new(&self, readings: &[f64; 6]) -> bool {
        let angle = |a: &[f64], b: &[f64]| {
            let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
            let na: f64 = a.iter().map(|x| x * x).sum::<f64>().sqrt();
            let nb: f64 = b.iter().map(|x| x * x).sum::<f64>().sqrt();
            (dot / (na * nb)).clamp(-1.0, 1.0).acos().to_degrees()
        };
        self.stations.iter().all(|s| {
            angle(&s.readings[..3], &readings[..3]) > NEW_STATION_DEG
                || angle(&s.readings[3..], &readings[3..]) > NEW_STATION_DEG
        })
    }

    /// Captures the smoothed readings as a station; `false` when there are none yet.
    pub fn capture(&mut self) -> bool {
        let (Some(readings), Some(check)) = (self.pipeline.smoothed(), &self.qc) else {
            return false;
        };
        self.stations.push(Station {
            readings,
            orientation: check.orientation(),
        });
        true
    }

    /// Starts a recording of the stream in its format (none while it is being detected).
    pub fn start_recording(&mut self) -> bool {
        let Some(format) = self.pipeline.format().cloned() else {
            return false;
        };
        self.recording = Some(Recording::new(&format, self.pipeline.header()));
        true
    }

    /// The stream's format, when known.
    #[must_use]
    pub fn format(&self) -> Option<&LineFormat> {
        self.pipeline.format()
    }

    /// Closes the port.
    pub fn close(&mut self) {
        self.source.port().close();
    }
}

/// The fraction of the sphere's directions farther than [`COVERED_DEG`] from every one of
/// `stations`' tool axes (1 with none): the stations' coverage, shown while a stream is on and
/// while the stations are kept with none on.
#[must_use]
pub fn uncovered_by(stations: &[Station]) -> f64 {
    let axes: Vec<[f64; 3]> = stations
        .iter()
        .filter_map(|s| s.orientation)
        .map(|o| {
            let (st, ct) = o.zenith.radians().sin_cos();
            let (sa, ca) = o.azimuth.radians().sin_cos();
            [st * ca, st * sa, ct]
        })
        .collect();
    uncovered(&axes)
}

/// The fraction of 2 000 evenly spread directions farther than [`COVERED_DEG`] from every one
/// of `axes` (unit vectors).
#[must_use]
pub fn uncovered(axes: &[[f64; 3]]) -> f64 {
    const N: u32 = 2000;
    let cos_limit = COVERED_DEG.to_radians().cos();
    let golden = core::f64::consts::PI * (3.0 - 5f64.sqrt());
    let mut out = 0u32;
    for i in 0..N {
        let z = 1.0 - 2.0 * (f64::from(i) + 0.5) / f64::from(N);
        let r = (1.0 - z * z).sqrt();
        let (s, c) = (golden * f64::from(i)).sin_cos();
        let d = [r * c, r * s, z];
        if !axes
            .iter()
            .any(|a| a[0] * d[0] + a[1] * d[1] + a[2] * d[2] >= cos_limit)
        {
            out += 1;
        }
    }
    f64::from(out) / f64::from(N)
}

#[cfg(test)]
mod tests;
