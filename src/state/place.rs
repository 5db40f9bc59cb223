//! Where the instrument is: the place on Earth and the day, for WMM2025's field and dip.

use fluxgate_review::place::{self, Place, PlaceError, PlaceField};
use serde::{Deserialize, Serialize};

/// Where the instrument is (serde and the address: `lat`, `lon`, `alt_km`, `date`,
/// `dip_from_place`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PlaceSettings {
    /// Latitude, degrees north.
    pub latitude: f64,
    /// Longitude, degrees east.
    pub longitude: f64,
    /// Altitude above the WGS 84 ellipsoid, km.
    pub altitude_km: f64,
    /// The day, `(year, month, day)`.
    pub date: (i32, u8, u8),
    /// Whether the dip follows the place (else the slider sets it).
    pub dip_from_place: bool,
}

impl Default for PlaceSettings {
    /// Surgut, in the West Siberian fields, at the start of 2026; the dip left to the slider.
    fn default() -> Self {
        Self {
            latitude: 61.25,
            longitude: 73.4,
            altitude_km: 0.0,
            date: (2026, 1, 1),
            dip_from_place: false,
        }
    }
}

impl PlaceSettings {
    /// The place for the model.
    #[must_use]
    pub const fn place(&self) -> Place {
        Place {
            latitude_deg: self.latitude,
            longitude_deg: self.longitude,
            altitude_km: self.altitude_km,
            date: self.date,
        }
    }

    /// The field there, or why there is none.
    ///
    /// # Errors
    /// The place's or the date's problem.
    pub fn field(&self) -> Result<PlaceField, PlaceError> {
        place::field_at(&self.place())
    }

    /// The date as `YYYY-MM-DD`.
    #[must_use]
    pub fn date_text(&self) -> String {
        let (y, m, d) = self.date;
        format!("{y:04}-{m:02}-{d:02}")
    }
}
