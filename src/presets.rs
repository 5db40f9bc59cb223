//! Named scenarios a reviewer or a teacher starts from: each sets the angles (and what the
//! instrument believes).

use fluxgate_review::layout_file::LayoutValues;

use crate::i18n::tx;
use crate::params::Params;

/// One scenario.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Preset {
    /// Its name in the menu (English; the menu shows it in the UI's language).
    pub name: &'static str,
    /// What it shows, for the hover text (English, as [`Preset::name`]).
    pub about: &'static str,
    /// The parameters it sets.
    pub params: Params,
}

/// β1, β2 as drawn with no deviations.
const fn drawn(beta: f64) -> LayoutValues {
    LayoutValues::angles([beta, beta, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
}

/// A realistic small build error around a tilt (tenths of a degree).
const fn as_built(beta: f64) -> LayoutValues {
    LayoutValues::angles([beta, beta, 0.3, -0.2, 0.15, -0.1, 0.08, 0.12])
}

const fn scenario(
    built: LayoutValues,
    believed: Option<LayoutValues>,
    theta: f64,
    dip: f64,
) -> Params {
    Params {
        alpha: 30.0,
        theta,
        phi: 45.0,
        dip,
        built,
        believed,
    }
}

/// Every preset, in menu order.
pub const PRESETS: [Preset; 7] = [
    Preset {
        name: tx("Classic orthogonal"),
        about: tx("Fluxgates along the body axes, no deviations: every method is exact."),
        params: scenario(drawn(0.0), None, 60.0, 70.0),
    },
    Preset {
        name: tx("Tilted 30°"),
        about: tx("β1 = β2 = 30° as drawn: the orthogonal formulas fail, eq. 7 is exact."),
        params: scenario(drawn(30.0), None, 60.0, 70.0),
    },
    Preset {
        name: tx("Compact 45°"),
        about: tx("β1 = β2 = 45°: a smaller housing, noise amplified √1.5/cos 45° = 1.73 times."),
        params: scenario(drawn(45.0), None, 60.0, 70.0),
    },
    Preset {
        name: tx("Near vertical (θ = 1°)"),
        about: tx(
            "Azimuth and visir dissolve; only the magnetic toolface α + φ stays well defined.",
        ),
        params: scenario(as_built(35.0), None, 1.0, 70.0),
    },
    Preset {
        name: tx("Near the magnetic pole (ν = 89°)"),
        about: tx("Almost no horizontal field: tiny errors in m become large azimuth errors."),
        params: scenario(as_built(35.0), None, 60.0, 89.0),
    },
    Preset {
        name: tx("As built (realistic deviations)"),
        about: tx(
            "Tenths of a degree of build error on a 35° layout, known exactly to the instrument.",
        ),
        params: scenario(as_built(35.0), None, 60.0, 70.0),
    },
    Preset {
        name: tx("Believed = drawing"),
        about: tx(
            "Built with those deviations, but the instrument knows only β: what the build costs.",
        ),
        params: scenario(as_built(35.0), Some(drawn(35.0)), 60.0, 70.0),
    },
];
