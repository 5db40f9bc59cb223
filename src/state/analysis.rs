//! What the analyses show, as plain state: the readouts panel's tab, the sweep's axis and
//! quantity, the map's and the equations' methods — with their address keys (`analysis`,
//! `map_method`, `map_log`, `sweep_axis`, `sweep_quantity`, `eq_method`, `printed`,
//! `equations`). The
//! analyses themselves are [`crate::analysis`]'s.

use fluxgate_model::Method;
use fluxgate_review::Quantity;

use crate::lang::tx;
use crate::value::{named, switch};

use super::setting::{Setting, name_apart, switch_apart};

/// What the readouts panel shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Analysis {
    /// The numbers of the current orientation.
    #[default]
    Readouts,
    /// R0 → Rb one turn at a time.
    Rotations,
    /// Error against one angle, every method.
    Sweep,
    /// |α error| over (α, θ) for one method.
    Map,
    /// The tolerance budget.
    Budget,
    /// Housing size against tilt.
    Housing,
    /// A test stand's calibration.
    Calibration,
    /// A survey file's quality control.
    Survey,
    /// A live sensor.
    Live,
    /// The design review's candidates side by side.
    Compare,
}

impl Analysis {
    /// Every tab, in order.
    pub const ALL: [Self; 10] = [
        Self::Readouts,
        Self::Rotations,
        Self::Sweep,
        Self::Map,
        Self::Budget,
        Self::Housing,
        Self::Calibration,
        Self::Survey,
        Self::Live,
        Self::Compare,
    ];

    /// The name in the address (`analysis=…`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Readouts => "readouts",
            Self::Rotations => "rotations",
            Self::Sweep => "sweep",
            Self::Map => "map",
            Self::Budget => "budget",
            Self::Housing => "housing",
            Self::Calibration => "calibration",
            Self::Live => "live",
            Self::Survey => "survey",
            Self::Compare => "compare",
        }
    }

    /// The tab's title, in English (shown through `Lang::tr`).
    #[must_use]
    pub const fn title(self) -> &'static str {
        match self {
            Self::Readouts => tx("Readouts"),
            Self::Rotations => tx("Rotations"),
            Self::Sweep => tx("Sweep"),
            Self::Map => tx("Map"),
            Self::Budget => tx("Budget"),
            Self::Housing => tx("Housing"),
            Self::Calibration => tx("Calibration"),
            Self::Live => tx("Live"),
            Self::Survey => tx("Survey"),
            Self::Compare => tx("Compare"),
        }
    }
}

/// The angle a sweep runs along.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SweepAxis {
    /// α over 0–360°.
    #[default]
    Alpha,
    /// θ over 0–180°.
    Theta,
    /// φ over 0–360°.
    Phi,
}

impl SweepAxis {
    /// All three.
    pub const ALL: [Self; 3] = [Self::Alpha, Self::Theta, Self::Phi];

    /// The axis's label, in English (shown through `Lang::tr`).
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::Alpha => tx("true α (°)"),
            Self::Theta => tx("true θ (°)"),
            Self::Phi => tx("true φ (°)"),
        }
    }

    /// The name in the address (`sweep_axis=…`) and in file names.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Alpha => "alpha",
            Self::Theta => "theta",
            Self::Phi => "phi",
        }
    }

    /// The span swept, as `fluxgate sweep` takes it: `0:360:1`, for θ `0:180:1`.
    #[must_use]
    pub const fn span_text(self) -> &'static str {
        match self {
            Self::Theta => "0:180:1",
            Self::Alpha | Self::Phi => "0:360:1",
        }
    }
}

/// What the analyses show, as the UI state keeps it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AnalysisSettings {
    /// The readouts panel's tab.
    pub shown: Analysis,
    /// The sweep's axis.
    pub axis: SweepAxis,
    /// The swept quantity.
    pub quantity: Quantity,
    /// Which methods' curves the sweep draws, in [`Method::ALL`]'s order: the plot is scaled
    /// to them. By default not the orthogonal method, whose error on a tilted layout (tens of
    /// degrees) would flatten the others' onto zero.
    pub sweep_methods: [bool; 4],
    /// The map's method.
    pub map_method: Method,
    /// Whether the map's colours follow log10 |error|.
    pub map_log: bool,
    /// The equations' recovery method.
    pub equations_method: Method,
    /// Whether the equations also show the paper's printed eq. 3 m_y and eq. 5 α.
    pub printed: bool,
    /// Whether the section *The equations, with today's numbers* is open under the readouts
    /// (a tour step that talks about the equations opens it).
    pub equations_open: bool,
}

impl Default for AnalysisSettings {
    fn default() -> Self {
        Self {
            shown: Analysis::Readouts,
            axis: SweepAxis::Alpha,
            quantity: Quantity::Azimuth,
            sweep_methods: Method::ALL.map(|m| m != Method::Orthogonal),
            map_method: Method::Nominal, // the method whose errors a designer reviews first
            map_log: false,
            equations_method: Method::Exact,
            printed: false,
            equations_open: false,
        }
    }
}

/// Reads a list of methods (`exact,paper,nominal`), at least one, in any order.
fn method_set(value: &str) -> Result<[bool; 4], &'static str> {
    const EXPECTED: &str = tx(
        "a list of one or more of exact, paper, nominal, orthogonal, \
                              separated by commas",
    );
    let mut set = [false; 4];
    for name in value.split(',').map(str::trim) {
        let i = Method::ALL
            .iter()
            .position(|m| m.name() == name)
            .ok_or(EXPECTED)?;
        set[i] = true;
    }
    if set.contains(&true) {
        Ok(set)
    } else {
        Err(EXPECTED)
    }
}

/// The list of the methods in `set`, in [`Method::ALL`]'s order.
fn method_list(set: [bool; 4]) -> String {
    Method::ALL
        .iter()
        .zip(set)
        .filter(|(_, on)| *on)
        .map(|(m, _)| m.name())
        .collect::<Vec<_>>()
        .join(",")
}

/// What the method keys take.
const METHODS: &str = tx("exact, paper, nominal or orthogonal");

impl AnalysisSettings {
    /// The address settings: `analysis`, `map_method`, `map_log`, `sweep_axis`,
    /// `sweep_quantity`, `sweep_methods`, `eq_method`, `printed`, `equations` (the equations
    /// section open).
    pub const SETTINGS: &[Setting<Self>] = &[
        Setting::one(
            "analysis",
            |s, v| {
                named(
                    v,
                    &Analysis::ALL,
                    Analysis::name,
                    tx("readouts, rotations, sweep, map, budget, housing, calibration, survey, live or compare"),
                )
                .map(|a| s.shown = a)
            },
            |s, d| name_apart(s.shown, d.shown, Analysis::name),
        ),
        Setting::one(
            "map_method",
            |s, v| named(v, &Method::ALL, Method::name, METHODS).map(|m| s.map_method = m),
            |s, d| name_apart(s.map_method, d.map_method, Method::name),
        ),
        Setting::one(
            "map_log",
            |s, v| switch(v).map(|on| s.map_log = on),
            |s, d| switch_apart(s.map_log, d.map_log),
        ),
        Setting::one(
            "sweep_axis",
            |s, v| {
                named(
                    v,
                    &SweepAxis::ALL,
                    SweepAxis::name,
                    tx("alpha, theta or phi"),
                )
                .map(|a| s.axis = a)
            },
            |s, d| name_apart(s.axis, d.axis, SweepAxis::name),
        ),
        Setting::one(
            "sweep_quantity",
            |s, v| {
                named(
                    v,
                    &Quantity::ALL,
                    Quantity::name,
                    tx("alpha, theta, phi, dip or toolface_mag"),
                )
                .map(|q| s.quantity = q)
            },
            |s, d| name_apart(s.quantity, d.quantity, Quantity::name),
        ),
        Setting::one(
            "sweep_methods",
            |s, v| method_set(v).map(|set| s.sweep_methods = set),
            |s, d| (s.sweep_methods != d.sweep_methods).then(|| method_list(s.sweep_methods)),
        ),
        Setting::one(
            "eq_method",
            |s, v| named(v, &Method::ALL, Method::name, METHODS).map(|m| s.equations_method = m),
            |s, d| name_apart(s.equations_method, d.equations_method, Method::name),
        ),
        Setting::one(
            "printed",
            |s, v| switch(v).map(|on| s.printed = on),
            |s, d| switch_apart(s.printed, d.printed),
        ),
        Setting::one(
            "equations",
            |s, v| switch(v).map(|on| s.equations_open = on),
            |s, d| switch_apart(s.equations_open, d.equations_open),
        ),
    ];

    /// Whether the sweep draws `method`'s curve.
    #[must_use]
    pub fn sweep_shows(&self, method: Method) -> bool {
        Method::ALL
            .iter()
            .position(|&m| m == method)
            .is_some_and(|i| self.sweep_methods[i])
    }

    /// The swept quantity.
    #[must_use]
    pub const fn quantity(&self) -> Quantity {
        self.quantity
    }

    /// The map's method.
    #[must_use]
    pub const fn map_method(&self) -> Method {
        self.map_method
    }

    /// The equations' recovery method.
    #[must_use]
    pub const fn equations_method(&self) -> Method {
        self.equations_method
    }
}
