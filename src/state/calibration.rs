//! The calibration tab's inputs: the mode, the simulated stand's plan or survey's size, what is
//! fitted, the noise and the seed — plain data, with their address keys (`calib_…`).

use fluxgate_model::{ChannelKey, Orientation};
use fluxgate_review::calibrate::{FitKey, plan};
use serde::{Deserialize, Serialize};

use crate::i18n::tx;

/// Which stand plan a simulated stand is taken on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum StandPlan {
    /// Down, level and up at four toolfaces.
    Classic12,
    /// θ 30°, 90°, 150° at eight toolfaces.
    #[default]
    Classic24,
}

impl StandPlan {
    /// Both.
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
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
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

/// The calibration tab's inputs (serde: part of the saved state; address keys `calib_mode`,
/// `calib_plan`, `calib_stations`, `calib_fit`, `calib_fit_dip`, `calib_noise`, `calib_seed`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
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
    /// Applies the address pair `key=value` if `key` is one of the tab's (`None` if not).
    ///
    /// # Errors
    /// What the key takes, in English (the address translates it).
    pub fn apply(&mut self, key: &str, value: &str) -> Option<Result<(), &'static str>> {
        let result = match key {
            "calib_mode" => match value {
                "stand" => Ok(false),
                "field" => Ok(true),
                _ => Err(tx("stand or field")),
            }
            .map(|field| self.field = field),
            "calib_plan" => StandPlan::ALL
                .into_iter()
                .find(|p| p.name() == value)
                .map(|p| self.plan = p)
                .ok_or(tx("classic12 or classic24")),
            "calib_stations" => value
                .parse::<usize>()
                .ok()
                .filter(|n| SURVEY_STATIONS.contains(n))
                .map(|n| self.stations = n)
                .ok_or(tx("a number of stations from 10 to 500")),
            "calib_fit" => FitSet::ALL
                .into_iter()
                .find(|f| f.name() == value)
                .map(|f| self.fit = f)
                .ok_or(tx("deviations, fluxgates or all")),
            "calib_fit_dip" => crate::value::switch(value).map(|on| self.fit_dip = on),
            "calib_noise" => crate::value::number_in(
                value,
                &(0.0..=MAX_NOISE),
                tx("a reading noise from 0 to 0.05 (a fraction of the field)"),
            )
            .map(|x| self.noise = x),
            "calib_seed" => value
                .parse::<u64>()
                .map(|s| self.seed = s)
                .map_err(|_| tx("a whole number from 0 to 18446744073709551615")),
            _ => return None,
        };
        Some(result)
    }

    /// The address pairs of the settings that differ from the defaults.
    #[must_use]
    pub fn to_pairs(&self) -> Vec<(&'static str, String)> {
        let d = Self::default();
        let mut pairs = Vec::new();
        if self.field != d.field {
            pairs.push(("calib_mode", "field".to_owned()));
        }
        if self.plan != d.plan {
            pairs.push(("calib_plan", self.plan.name().to_owned()));
        }
        if self.stations != d.stations {
            pairs.push(("calib_stations", self.stations.to_string()));
        }
        if self.fit != d.fit {
            pairs.push(("calib_fit", self.fit.name().to_owned()));
        }
        if self.fit_dip != d.fit_dip {
            pairs.push(("calib_fit_dip", "1".to_owned()));
        }
        if self.noise.to_bits() != d.noise.to_bits() {
            pairs.push(("calib_noise", self.noise.to_string()));
        }
        if self.seed != d.seed {
            pairs.push(("calib_seed", self.seed.to_string()));
        }
        pairs
    }
}

/// The largest reading noise the tab takes (a fraction of the field).
pub const MAX_NOISE: f64 = 0.05;

/// The field survey's size, as the tab allows.
pub const SURVEY_STATIONS: std::ops::RangeInclusive<usize> = 10..=500;
