//! The housing panel's inputs: the fluxgate core whose bore and axial extent it shows, with
//! their address keys (`core_length`, `core_diameter`, millimetres).

use crate::lang::tx;
use crate::value::number_in;

use super::setting::{Setting, number_apart};

/// Core length, millimetres, as the housing panel allows.
pub const CORE_LENGTH: std::ops::RangeInclusive<f64> = 1.0..=200.0;
/// Core diameter, millimetres, as the housing panel allows.
pub const CORE_DIAMETER: std::ops::RangeInclusive<f64> = 0.1..=50.0;

/// The housing panel's inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HousingSettings {
    /// Core length, mm.
    pub length: f64,
    /// Core diameter, mm.
    pub diameter: f64,
}

impl Default for HousingSettings {
    fn default() -> Self {
        Self {
            length: 25.0,
            diameter: 3.0,
        }
    }
}

impl HousingSettings {
    /// The address settings: `core_length`, `core_diameter`.
    pub const SETTINGS: &[Setting<Self>] = &[
        Setting::one(
            "core_length",
            |h, v| {
                number_in(v, &CORE_LENGTH, tx("a length from 1 to 200 (mm)")).map(|x| h.length = x)
            },
            |h, d| number_apart(h.length, d.length),
        ),
        Setting::one(
            "core_diameter",
            |h, v| {
                number_in(v, &CORE_DIAMETER, tx("a diameter from 0.1 to 50 (mm)"))
                    .map(|x| h.diameter = x)
            },
            |h, d| number_apart(h.diameter, d.diameter),
        ),
    ];
}
