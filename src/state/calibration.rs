//! The calibration tab's inputs: the mode, the simulated stand's plan or survey's size, what is
//! fitted, the noise and the seed — plain data, with their address keys (`calib_…`).

use fluxgate_model::{ChannelKey, Orientation};
use fluxgate_review::calibrate::{FitKey, plan};

use crate::lang::tx;
use crate::value::{named, number_in, switch, whole_in};

use super::setting::{Setting, apart, name_apart, number_apart, switch_apart};

/// Which stand plan a simulated stand is taken on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum StandPlan {
    /// Down, level and up at four toolfaces.
    Classic12,
    /// θ 30°, 90°, 150° at eight toolfaces.
    #[default]
    Classic24,
}

impl StandPlan {
    /// Both plans, in the order the stand-plan menu lists them.
    pub const ALL: [Self; 2] = [Self::Classic12, Self::Classic24];

    /// The name in the address (`calib_plan=…`), as `fluxgate stations --plan` takes it.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Classic12 => "classic12",
            Self::Classic24 => "classic24",
        }
    }

    /// What the selector says, in English.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::Classic12 => tx("12 stations: down, level, up × 4 toolfaces"),
            Self::Classic24 => tx("24 stations: θ 30°, 90°, 150° × 8 toolfaces"),
        }
    }

    /// Its orientations.
    #[must_use]
    pub fn orientations(self) -> Vec<Orientation> {
        match self {
            Self::Classic12 => plan::classic_12(),
            Self::Classic24 => plan::classic_24(),
        }
    }
}

/// Which terms are fitted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FitSet {
    /// The six build deviations.
    Deviations,
    /// The deviations and the fluxgates' biases and scales (`fluxgate calibrate`'s default).
    #[default]
    Fluxgates,
    /// Those and the accelerometers' biases and scales.
    All,
}

impl FitSet {
    /// All three.
    pub const ALL: [Self; 3] = [Self::Deviations, Self::Fluxgates, Self::All];

    /// The name in the address (`calib_fit=…`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Deviations => "deviations",
            Self::Fluxgates => "fluxgates",
            Self::All => "all",
        }
    }

    /// What the selector says, in English.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::Deviations => tx("the six deviations"),
            Self::Fluxgates => tx("deviations, fluxgate biases and scales (12)"),
            Self::All => tx("and the accelerometers' biases and scales (18)"),
        }
    }

    /// The terms.
    #[must_use]
    pub fn keys(self) -> Vec<FitKey> {
        let mut keys = FitKey::STAND_DEFAULT.to_vec();
        match self {
            Self::Deviations => keys.retain(|k| matches!(k, FitKey::Layout(_))),
            Self::Fluxgates => {}
            Self::All => keys.extend(
                ChannelKey::ALL
                    .into_iter()
                    .filter(|k| !k.is_fluxgate())
                    .map(FitKey::Channel),
            ),
        }
        keys
    }
}

/// The calibration tab's inputs (address keys `calib_mode`,
/// `calib_plan`, `calib_stations`, `calib_fit`, `calib_fit_dip`, `calib_noise`, `calib_seed`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CalibrationSettings {
    /// Stand (known orientations) or field (unknown).
    pub field: bool,
    /// The simulated stand's plan.
    pub plan: StandPlan,
    /// The simulated field survey's stations.
    pub stations: usize,
    /// What is fitted.
    pub fit: FitSet,
    /// Whether the field mode fits the dip too (else holds ν).
    pub fit_dip: bool,
    /// 1σ of each simulated reading's noise, a fraction of the field.
    pub noise: f64,
    /// The noise's (and the survey's orientations') seed.
    pub seed: u64,
}

impl Default for CalibrationSettings {
    fn default() -> Self {
        Self {
            field: false,
            plan: StandPlan::Classic24,
            stations: 100,
            fit: FitSet::Fluxgates,
            fit_dip: false,
            noise: 2e-4,
            seed: 1,
        }
    }
}

impl CalibrationSettings {
    /// The address settings: `calib_mode`, `calib_plan`, `calib_stations`, `calib_fit`,
    /// `calib_fit_dip`, `calib_noise`, `calib_seed`.
    pub const SETTINGS: &[Setting<Self>] = &[
        Setting::one(
            "calib_mode",
            |c, v| named(v, &[false, true], mode_name, tx("stand or field")).map(|f| c.field = f),
            |c, d| name_apart(c.field, d.field, mode_name),
        ),
        Setting::one(
            "calib_plan",
            |c, v| {
                named(
                    v,
                    &StandPlan::ALL,
                    StandPlan::name,
                    tx("classic12 or classic24"),
                )
                .map(|p| c.plan = p)
            },
            |c, d| name_apart(c.plan, d.plan, StandPlan::name),
        ),
        Setting::one(
            "calib_stations",
            |c, v| {
                whole_in(
                    v,
                    &SURVEY_STATIONS,
                    tx("a number of stations from 10 to 500"),
                )
                .map(|n| c.stations = n)
            },
            |c, d| apart(c.stations, d.stations),
        ),
        Setting::one(
            "calib_fit",
            |c, v| {
                named(
                    v,
                    &FitSet::ALL,
                    FitSet::name,
                    tx("deviations, fluxgates or all"),
                )
                .map(|f| c.fit = f)
            },
            |c, d| name_apart(c.fit, d.fit, FitSet::name),
        ),
        Setting::one(
            "calib_fit_dip",
            |c, v| switch(v).map(|on| c.fit_dip = on),
            |c, d| switch_apart(c.fit_dip, d.fit_dip),
        ),
        Setting::one(
            "calib_noise",
            |c, v| {
                number_in(
                    v,
                    &(0.0..=MAX_NOISE),
                    tx("a reading noise from 0 to 0.05 (a fraction of the field)"),
                )
                .map(|x| c.noise = x)
            },
            |c, d| number_apart(c.noise, d.noise),
        ),
        Setting::one(
            "calib_seed",
            |c, v| {
                whole_in(
                    v,
                    &(0..=u64::MAX),
                    tx("a whole number from 0 to 18446744073709551615"),
                )
                .map(|s| c.seed = s)
            },
            |c, d| apart(c.seed, d.seed),
        ),
    ];
}

/// The mode's name in the address (`calib_mode=…`): a field survey or a stand.
const fn mode_name(field: bool) -> &'static str {
    if field { "field" } else { "stand" }
}

/// The largest reading noise the tab takes (a fraction of the field).
pub const MAX_NOISE: f64 = 0.05;

/// The field survey's size, as the tab allows.
pub const SURVEY_STATIONS: std::ops::RangeInclusive<usize> = 10..=500;
