//! The live sensor's settings, as plain state (the address: `live=off|sim|serial`,
//! `live_baud`, `live_rate`, `live_noise`, `live_motion=still|tumble`, `live_window`). The
//! stream itself (its port, pipeline, stations, recording) is the Live tab's own state
//! ([`crate::panels::live`]).

use crate::lang::tx;
use crate::value::{named, number_in};

use super::setting::{Setting, apart, name_apart, number_apart};

/// Where the live readings come from, as the address says it (a replay is opened, not
/// linked).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LiveSource {
    /// No live source: the simulation.
    #[default]
    Off,
    /// The simulated board.
    Sim,
    /// The platform's serial port (Web Serial in the browser).
    Serial,
}

impl LiveSource {
    /// All three.
    pub const ALL: [Self; 3] = [Self::Off, Self::Sim, Self::Serial];

    /// The name in the address and in `state().live.source`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Off => "off",
            Self::Sim => "sim",
            Self::Serial => "serial",
        }
    }
}

/// How the simulated board moves.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SimMotion {
    /// Held at the orientation the sliders had when it started.
    #[default]
    Still,
    /// The slow scripted tumble (`fluxgate_review::board::tumble`).
    Tumble,
}

impl SimMotion {
    /// Both.
    pub const ALL: [Self; 2] = [Self::Still, Self::Tumble];

    /// The name in the address.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Still => "still",
            Self::Tumble => "tumble",
        }
    }
}

/// The longest smoothing window, readings.
pub const MAX_WINDOW: usize = 1000;

/// The baud rates offered, 9600 to 2 000 000.
pub const BAUDS: [u32; 9] = [
    9600, 19_200, 38_400, 57_600, 115_200, 230_400, 460_800, 921_600, 2_000_000,
];

/// The live sensor's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiveSettings {
    /// The source on.
    pub source: LiveSource,
    /// The serial port's baud rate.
    pub baud: u32,
    /// The simulated board's lines per second.
    pub rate_hz: f64,
    /// The simulated board's reading noise, 1σ per channel as a fraction of |G| and |M|.
    pub noise: f64,
    /// How the simulated board moves.
    pub motion: SimMotion,
    /// The smoothing window, readings.
    pub window: usize,
}

impl Default for LiveSettings {
    fn default() -> Self {
        Self {
            source: LiveSource::Off,
            baud: 115_200,
            rate_hz: 50.0,
            noise: 1e-3,
            motion: SimMotion::Still,
            window: 10,
        }
    }
}

impl LiveSettings {
    /// The address settings: `live`, `live_baud`, `live_rate`, `live_noise`, `live_motion`,
    /// `live_window`.
    pub const SETTINGS: &[Setting<Self>] = &[
        Setting::one(
            "live",
            |s, v| {
                named(
                    v,
                    &LiveSource::ALL,
                    LiveSource::name,
                    tx("off, sim or serial"),
                )
                .map(|x| s.source = x)
            },
            |s, d| name_apart(s.source, d.source, LiveSource::name),
        ),
        Setting::one(
            "live_baud",
            |s, v| {
                v.parse::<u32>()
                    .ok()
                    .filter(|b| BAUDS.contains(b))
                    .map(|b| s.baud = b)
                    .ok_or(tx(
                        "a baud rate: 9600, 19200, 38400, 57600, 115200, 230400, 460800, \
                         921600 or 2000000",
                    ))
            },
            |s, d| apart(s.baud, d.baud),
        ),
        Setting::one(
            "live_rate",
            |s, v| {
                number_in(
                    v,
                    &(1.0..=2000.0),
                    tx("a rate from 1 to 2000 (lines per second)"),
                )
                .map(|x| s.rate_hz = x)
            },
            |s, d| number_apart(s.rate_hz, d.rate_hz),
        ),
        Setting::one(
            "live_noise",
            |s, v| {
                number_in(
                    v,
                    &(0.0..=0.05),
                    tx("a noise from 0 to 0.05 (of |G| and |M|)"),
                )
                .map(|x| s.noise = x)
            },
            |s, d| number_apart(s.noise, d.noise),
        ),
        Setting::one(
            "live_motion",
            |s, v| {
                named(v, &SimMotion::ALL, SimMotion::name, tx("still or tumble"))
                    .map(|x| s.motion = x)
            },
            |s, d| name_apart(s.motion, d.motion, SimMotion::name),
        ),
        Setting::one(
            "live_window",
            |s, v| {
                v.parse::<usize>()
                    .ok()
                    .filter(|n| (1..=MAX_WINDOW).contains(n))
                    .map(|n| s.window = n)
                    .ok_or(tx("a window of 1 to 1000 readings"))
            },
            |s, d| apart(s.window, d.window),
        ),
    ];
}
