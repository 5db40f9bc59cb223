//! Where the instrument is: the place on Earth and the day, for WMM2025's field and dip.

use fluxgate_review::place::{self, Place, PlaceError, PlaceField};

use crate::lang::tx;
use crate::value::{number_in, switch};

use super::setting::{Setting, number_apart, switch_apart};

/// Where the instrument is (the address: `lat`, `lon`, `alt_km`, `date`,
/// `dip_from_place`).
#[derive(Clone, Copy, Debug, PartialEq)]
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
    /// The address settings: `lat`, `lon`, `alt_km`, `date`, `dip_from_place`.
    pub const SETTINGS: &[Setting<Self>] = &[
        Setting::one(
            "lat",
            |p, v| {
                number_in(v, &(-90.0..=90.0), tx("a latitude from -90 to 90 (°)"))
                    .map(|x| p.latitude = x)
            },
            |p, d| number_apart(p.latitude, d.latitude),
        ),
        Setting::one(
            "lon",
            |p, v| {
                number_in(v, &(-180.0..=360.0), tx("a longitude from -180 to 360 (°)"))
                    .map(|x| p.longitude = x)
            },
            |p, d| number_apart(p.longitude, d.longitude),
        ),
        Setting::one(
            "alt_km",
            |p, v| {
                number_in(v, &(-1.0..=850.0), tx("an altitude from -1 to 850 (km)"))
                    .map(|x| p.altitude_km = x)
            },
            |p, d| number_apart(p.altitude_km, d.altitude_km),
        ),
        Setting::one(
            "date",
            |p, v| {
                place::parse_date(v)
                    .map(|date| p.date = date)
                    .map_err(|_| tx("a date YYYY-MM-DD"))
            },
            |p, d| (p.date != d.date).then(|| p.date_text()),
        ),
        Setting::one(
            "dip_from_place",
            |p, v| switch(v).map(|on| p.dip_from_place = on),
            |p, d| switch_apart(p.dip_from_place, d.dip_from_place),
        ),
    ];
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
