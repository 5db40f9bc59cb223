//! The housing panel's inputs: the fluxgate core whose bore and axial extent it shows.

use serde::{Deserialize, Serialize};

/// The housing panel's inputs (serde: part of the saved state).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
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
