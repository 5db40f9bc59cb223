//! Where a QC run's limits come from: one set for every station (the defaults or a limits
//! file), or each station's own from the tool's tolerance budget ([`limits_from`]). The CLI's
//! `fluxgate qc` and the lab's Survey tab judge each station with [`LimitSource::judge`], so
//! their tables are equal byte for byte.

use fluxgate_model::{Layout, Readings, Recovery};

use super::{Limits, StationQc, Status, Undefined, check, limits_from};
use crate::profile::Reference;
use crate::tolerance::Tolerance;

/// The limits a run holds each station to.
#[derive(Clone, Debug, PartialEq)]
pub enum LimitSource {
    /// The same for every station.
    Fixed(Limits),
    /// 3σ of this tolerance around this believed layout, at each station's orientation.
    Budget(Box<(Tolerance, Layout)>),
}

/// Limits not known (the QC table writes them as empty cells).
pub const NO_LIMITS: Limits = Limits {
    gtotal_mg: f64::NAN,
    btotal_nt: f64::NAN,
    dip_deg: f64::NAN,
};

/// Why a station has no limits from the tolerance file (its `reason`).
pub const NO_BUDGET_LIMIT: &str = "the tolerance file gives this station no limit (no term in \
                                   it moves the total gravity, the total field or the dip here)";

impl Default for LimitSource {
    /// The common defaults for every station.
    fn default() -> Self {
        Self::Fixed(Limits::default())
    }
}

impl LimitSource {
    /// One station's readings (in the model's units) checked within these limits: for
    /// [`LimitSource::Budget`], measured first, then held to 3σ of the budget at the
    /// orientation the readings tell; a station the tolerance gives no limit is undefined,
    /// said why, its limits [`NO_LIMITS`].
    #[must_use]
    pub fn judge(
        &self,
        readings: &Readings,
        recovery: &Recovery,
        reference: &Reference,
    ) -> StationQc {
        match self {
            Self::Fixed(limits) => check(readings, recovery, reference, limits),
            Self::Budget(budget) => {
                let (tolerance, believed) = &**budget;
                let measured = check(readings, recovery, reference, &Limits::default());
                let own = measured
                    .orientation()
                    .and_then(|o| limits_from(tolerance, believed, recovery, &o, reference));
                match own {
                    Some(own) => measured.within(&own),
                    None if matches!(measured.status, Status::Undefined(_)) => StationQc {
                        limits: NO_LIMITS,
                        ..measured
                    },
                    None => StationQc {
                        limits: NO_LIMITS,
                        status: Status::Undefined(Undefined::NoBudgetLimit),
                        ..measured
                    },
                }
            }
        }
    }
}
