//! The place on Earth: latitude, longitude, altitude and date → the local geomagnetic field
//! from the World Magnetic Model 2025 (the `world_magnetic_model` crate, NOAA/BGS's model):
//! the dip ν the model needs, the declination D that turns a magnetic azimuth into a true one
//! (α_true = α + D), the field's strength and parts, and WMM's warning zones.
//!
//! Units and conventions, as WMM's: geodetic latitude and longitude in degrees on WGS 84
//! (north and east positive), altitude in km above the WGS 84 ellipsoid, declination positive
//! east of true north, dip positive down, intensities in nT. Dates are calendar days; WMM's
//! decimal year is `year + (day of year − 1) / days in that year`. Only WMM2025's own span,
//! 2025-01-01 to 2029-12-31, is accepted.

use crate::shown::{number, text as shown_text};
use core::fmt;

use world_magnetic_model::GeomagneticField;
use world_magnetic_model::time::{Date, Month};
use world_magnetic_model::uom::si::angle::degree;
use world_magnetic_model::uom::si::f32::{Angle, Length};
use world_magnetic_model::uom::si::length::kilometer;
use world_magnetic_model::uom::si::magnetic_flux_density::nanotesla;

/// Where and when.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Place {
    /// Geodetic latitude, degrees, −90 to 90.
    pub latitude_deg: f64,
    /// Longitude, degrees east; −180 to 360 (taken modulo a turn).
    pub longitude_deg: f64,
    /// Altitude above the WGS 84 ellipsoid, km, −1 to 850.
    pub altitude_km: f64,
    /// The day, as `(year, month, day)`.
    pub date: (i32, u8, u8),
}

/// WMM's warning zones, by the horizontal intensity H.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Zone {
    /// H ≥ 6000 nT: the declination can be trusted to the model's accuracy.
    Ok,
    /// 2000 ≤ H < 6000 nT: use a compass with caution.
    Caution,
    /// H < 2000 nT: around a magnetic pole, the declination is not reliable.
    Blackout,
}

impl Zone {
    /// Its name in `fluxgate field`'s output: `ok`, `caution`, `blackout`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Ok => "ok",
            Self::Caution => "caution",
            Self::Blackout => "blackout",
        }
    }
}

/// The field at a place.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlaceField {
    /// D, degrees, positive east of true north.
    pub declination_deg: f64,
    /// ν (WMM's inclination I), degrees, positive down.
    pub dip_deg: f64,
    /// F, nT.
    pub total_nt: f64,
    /// H, nT.
    pub horizontal_nt: f64,
    /// Z, nT, positive down.
    pub vertical_nt: f64,
    /// WMM's zone.
    pub zone: Zone,
}

/// Why a place has no field.
#[derive(Clone, Debug, PartialEq)]
pub enum PlaceError {
    /// Latitude outside −90 to 90 (or not a number).
    Latitude(f64),
    /// Longitude outside −180 to 360 (or not a number).
    Longitude(f64),
    /// Altitude outside −1 to 850 km (or not a number).
    Altitude(f64),
    /// Not a calendar date (`YYYY-MM-DD`).
    Date(String),
    /// A real date outside WMM2025's span.
    OutsideModel(String),
}

impl fmt::Display for PlaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Latitude(v) => write!(f, "latitude {}° is not within −90° to 90°", number(*v)),
            Self::Longitude(v) => {
                write!(f, "longitude {}° is not within −180° to 360°", number(*v))
            }
            Self::Altitude(v) => write!(
                f,
                "altitude {} km is not within −1 to 850 km above the WGS 84 ellipsoid",
                number(*v)
            ),
            Self::Date(why) => write!(f, "{why}"),
            Self::OutsideModel(date) => write!(
                f,
                "{date} is outside WMM2025's span, 2025-01-01 to 2029-12-31"
            ),
        }
    }
}

impl std::error::Error for PlaceError {}

/// The first and last day of WMM2025.
const SPAN: [(i32, u8, u8); 2] = [(2025, 1, 1), (2029, 12, 31)];

/// Reads an ISO date, `YYYY-MM-DD`.
///
/// # Errors
/// [`PlaceError::Date`] naming what is wrong.
pub fn parse_date(text: &str) -> Result<(i32, u8, u8), PlaceError> {
    let bad = || PlaceError::Date(format!("`{}` is not a date YYYY-MM-DD", shown_text(text)));
    let mut parts = text.trim().split('-');
    let (Some(y), Some(m), Some(d), None) =
        (parts.next(), parts.next(), parts.next(), parts.next())
    else {
        return Err(bad());
    };
    if y.len() != 4 || m.len() != 2 || d.len() != 2 {
        return Err(bad());
    }
    let date = (
        y.parse().map_err(|_| bad())?,
        m.parse().map_err(|_| bad())?,
        d.parse().map_err(|_| bad())?,
    );
    calendar_date(date).map_err(|_| {
        PlaceError::Date(format!(
            "`{}` is not a day of the calendar",
            shown_text(text)
        ))
    })?;
    Ok(date)
}

fn calendar_date((y, m, d): (i32, u8, u8)) -> Result<Date, PlaceError> {
    let month =
        Month::try_from(m).map_err(|_| PlaceError::Date(format!("month {m} does not exist")))?;
    Date::from_calendar_date(y, month, d)
        .map_err(|_| PlaceError::Date(format!("{y:04}-{m:02}-{d:02} is not a day of the calendar")))
}

/// WMM's decimal year of a day: `year + (day of year − 1) / days in that year`.
///
/// ```
/// use fluxgate_review::place::decimal_year;
/// assert_eq!(decimal_year((2025, 1, 1)), Ok(2025.0));
/// assert_eq!(decimal_year((2028, 7, 2)), Ok(2028.5)); // 2028 is a leap year: day 184 of 366
/// ```
///
/// # Errors
/// [`PlaceError::Date`] for a day that does not exist.
pub fn decimal_year(date: (i32, u8, u8)) -> Result<f64, PlaceError> {
    let day = calendar_date(date)?;
    let days = if world_magnetic_model::time::util::is_leap_year(date.0) {
        366.0
    } else {
        365.0
    };
    Ok(f64::from(date.0) + f64::from(day.ordinal() - 1) / days)
}

/// The model's `f32` as the `f64` of its shortest decimal form (14.243644, not
/// 14.243643760681152): the digits the model has, no more.
fn widen(x: f32) -> f64 {
    x.to_string().parse().unwrap_or(f64::from(x))
}

/// The field at `place`, from WMM2025.
///
/// # Errors
/// [`PlaceError`] naming the input that is out of range, or a date outside WMM2025.
pub fn field_at(place: &Place) -> Result<PlaceField, PlaceError> {
    let Place {
        latitude_deg: lat,
        longitude_deg: lon,
        altitude_km: alt,
        date,
    } = *place;
    if !(-90.0..=90.0).contains(&lat) {
        return Err(PlaceError::Latitude(lat));
    }
    if !(-180.0..=360.0).contains(&lon) {
        return Err(PlaceError::Longitude(lon));
    }
    if !(-1.0..=850.0).contains(&alt) {
        return Err(PlaceError::Altitude(alt));
    }
    let day = calendar_date(date)?;
    if date < SPAN[0] || date > SPAN[1] {
        let (y, m, d) = date;
        return Err(PlaceError::OutsideModel(format!("{y:04}-{m:02}-{d:02}")));
    }
    // Into (−180, 180], as the model takes it.
    let lon = if lon > 180.0 { lon - 360.0 } else { lon };
    #[allow(clippy::cast_possible_truncation)] // the model computes in f32
    let field = GeomagneticField::new(
        Length::new::<kilometer>(alt as f32),
        Angle::new::<degree>(lat as f32),
        Angle::new::<degree>(lon as f32),
        day,
    )
    // Every input was checked above, so the model's own refusal (whose message would pull a
    // date formatter into the browser bundle) cannot come; were it to, it is the date's.
    .map_err(|_| {
        let (y, m, d) = date;
        PlaceError::OutsideModel(format!("{y:04}-{m:02}-{d:02}"))
    })?;
    let h = widen(field.h().get::<nanotesla>());
    Ok(PlaceField {
        declination_deg: widen(field.declination().get::<degree>()),
        dip_deg: widen(field.inclination().get::<degree>()),
        total_nt: widen(field.f().get::<nanotesla>()),
        horizontal_nt: h,
        vertical_nt: widen(field.z().get::<nanotesla>()),
        zone: if h < 2000.0 {
            Zone::Blackout
        } else if h < 6000.0 {
            Zone::Caution
        } else {
            Zone::Ok
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The WMM2025 technical report's test values: decimal year, altitude km, latitude,
    /// longitude, X, Y, Z (nT, to 0.1) and D (degrees, to 0.01).
    const REPORT: [[f64; 8]; 12] = [
        [2025.0, 0.0, 80.0, 0.0, 6521.6, 145.9, 54791.5, 1.28],
        [2025.0, 0.0, 0.0, 120.0, 39677.8, -109.6, -10580.2, -0.16],
        [2025.0, 0.0, -80.0, 240.0, 6117.5, 15751.9, -52022.5, 68.78],
        [2025.0, 100.0, 80.0, 0.0, 6216.0, 92.4, 52598.8, 0.85],
        [2025.0, 100.0, 0.0, 120.0, 37688.6, -96.2, -10152.1, -0.15],
        [
            2025.0, 100.0, -80.0, 240.0, 5907.6, 14780.3, -49540.7, 68.21,
        ],
        [2027.5, 0.0, 80.0, 0.0, 6500.8, 294.5, 54869.4, 2.59],
        [2027.5, 0.0, 0.0, 120.0, 39701.6, -167.4, -10381.8, -0.24],
        [2027.5, 0.0, -80.0, 240.0, 6200.7, 15730.3, -51783.7, 68.49],
        [2027.5, 100.0, 80.0, 0.0, 6196.7, 233.8, 52670.5, 2.16],
        [2027.5, 100.0, 0.0, 120.0, 37711.5, -148.7, -9969.8, -0.23],
        [
            2027.5, 100.0, -80.0, 240.0, 5984.0, 14760.1, -49317.7, 67.93,
        ],
    ];

    #[test]
    fn the_official_test_values() {
        for [year, alt, lat, lon, x, y, z, d] in REPORT {
            // 2027.5 is not a calendar day: 2027-07-02 is 2027.4986, 0.0014 years early,
            // which secular variation (≤ 150 nT/yr here) turns into ≤ 0.2 nT.
            let (date, slack) = if year < 2026.0 {
                ((2025, 1, 1), 0.06)
            } else {
                ((2027, 7, 2), 0.3)
            };
            let place = Place {
                latitude_deg: lat,
                longitude_deg: lon,
                altitude_km: alt,
                date,
            };
            let f = field_at(&place).unwrap();
            let h = x.hypot(y);
            let row = format!("{year} {alt} km {lat} {lon}");
            assert!(
                (f.vertical_nt - z).abs() <= slack,
                "{row}: Z {} vs {z}",
                f.vertical_nt
            );
            assert!(
                (f.horizontal_nt - h).abs() <= slack + 0.05,
                "{row}: H {} vs {h}",
                f.horizontal_nt
            );
            assert!(
                (f.total_nt - h.hypot(z)).abs() <= slack + 0.05,
                "{row}: F {}",
                f.total_nt
            );
            assert!(
                (f.declination_deg - d).abs()
                    <= 0.0051 + 0.003 * f64::from(u8::from(year > 2026.0)),
                "{row}: D {} vs {d}",
                f.declination_deg
            );
            let dip = z.atan2(h).to_degrees();
            assert!(
                (f.dip_deg - dip).abs() <= 0.005,
                "{row}: I {} vs {dip}",
                f.dip_deg
            );
            assert_eq!(f.zone, Zone::Ok, "{row}");
        }
        // WMM2025_TestValues.txt, 2025.0, 65 km, 43° N 93° E: to 6 decimals there.
        let f = field_at(&Place {
            latitude_deg: 43.0,
            longitude_deg: 93.0,
            altitude_km: 65.0,
            date: (2025, 1, 1),
        })
        .unwrap();
        assert!(
            (f.total_nt - 55_626.621_348).abs() < 0.05,
            "F {}",
            f.total_nt
        );
        assert!(
            (f.vertical_nt - 50_037.923_998).abs() < 0.05,
            "Z {}",
            f.vertical_nt
        );
        assert!((f.declination_deg - 0.50).abs() < 0.005 && (f.dip_deg - 64.10).abs() < 0.005);
    }

    #[test]
    fn the_zones_near_a_magnetic_pole() {
        // Near the north magnetic pole (~85.8° N, 139° E in 2025) H is a few hundred nT.
        let near = field_at(&Place {
            latitude_deg: 85.8,
            longitude_deg: 139.0,
            altitude_km: 0.0,
            date: (2025, 6, 1),
        })
        .unwrap();
        assert_eq!(near.zone, Zone::Blackout, "H {}", near.horizontal_nt);
        assert!(near.dip_deg > 85.0);
        // Prudhoe Bay, Alaska: weak but usable.
        let prudhoe = field_at(&Place {
            latitude_deg: 70.26,
            longitude_deg: -148.6,
            altitude_km: 0.0,
            date: (2026, 1, 1),
        })
        .unwrap();
        assert!(
            prudhoe.horizontal_nt > 6000.0 && prudhoe.dip_deg > 80.0,
            "{prudhoe:?}"
        );
    }

    #[test]
    fn bad_places_and_dates_are_named() {
        let good = Place {
            latitude_deg: 61.0,
            longitude_deg: 73.4,
            altitude_km: 0.0,
            date: (2026, 3, 1),
        };
        assert!(field_at(&good).is_ok());
        for (place, why) in [
            (
                Place {
                    latitude_deg: 91.0,
                    ..good
                },
                "latitude 91°",
            ),
            (
                Place {
                    latitude_deg: f64::NAN,
                    ..good
                },
                "latitude NaN°",
            ),
            (
                Place {
                    longitude_deg: 400.0,
                    ..good
                },
                "longitude 400°",
            ),
            (
                Place {
                    altitude_km: 900.0,
                    ..good
                },
                "altitude 900 km",
            ),
            (
                Place {
                    date: (2024, 12, 31),
                    ..good
                },
                "2024-12-31 is outside WMM2025's span",
            ),
            (
                Place {
                    date: (2030, 1, 1),
                    ..good
                },
                "2030-01-01 is outside",
            ),
            (
                Place {
                    date: (2026, 2, 30),
                    ..good
                },
                "not a day of the calendar",
            ),
        ] {
            let err = field_at(&place).unwrap_err().to_string();
            assert!(err.contains(why), "{place:?}: {err}");
        }
        assert_eq!(parse_date(" 2026-03-01 "), Ok((2026, 3, 1)));
        for bad in [
            "2026-3-1",
            "2026/03/01",
            "26-03-01",
            "2026-13-01",
            "2026-02-29",
            "x",
        ] {
            assert!(parse_date(bad).is_err(), "{bad}");
        }
        assert_eq!(parse_date("2028-02-29"), Ok((2028, 2, 29)));
    }
}
