//! `fluxgate field`: places on Earth in, the geomagnetic field at each out — WMM2025 through
//! [`fluxgate_review::place`]: the dip the model needs and the declination that makes a
//! magnetic azimuth true.

use std::io::{Read, Write};

use csv::ByteRecord;
use fluxgate_review::place::{Place, field_at, parse_date};

use crate::table::{self, Columns, RowWriter};
use crate::{Fatal, Summary};

/// The input's columns.
pub const INPUT: [&str; 4] = ["lat", "lon", "alt_km", "date"];

/// The output's columns: the place as read, then the field, then why it is missing.
pub const OUTPUT: [&str; 11] = [
    "lat",
    "lon",
    "alt_km",
    "date",
    "declination",
    "dip",
    "total_nT",
    "horizontal_nT",
    "vertical_nT",
    "zone",
    "error",
];

/// Reads `lat,lon,alt_km,date` rows and writes one output row per input row, in order. A row
/// that cannot be read, or a place or date the model does not cover, keeps its place: its
/// number cells are empty (the date is kept when it is one) and `error` says why (counted as
/// a failed row).
///
/// # Errors
/// [`Fatal::Usage`] when the header lacks a required column; [`Fatal::Io`] when reading or
/// writing fails.
pub fn run<R: Read, W: Write>(input: R, output: W) -> Result<Summary, Fatal> {
    let mut reader = table::reader(input);
    let header = table::header(&mut reader)?;
    let all = Columns::find(&header, INPUT).map_err(Fatal::Usage)?;
    let numbers = Columns::find(&header, ["lat", "lon", "alt_km"]).map_err(Fatal::Usage)?;
    let mut out = RowWriter::new(std::io::BufWriter::new(output));
    let write_failed = |e: &std::io::Error| Fatal::io("writing the output", e);
    out.text_row(&OUTPUT).map_err(|e| write_failed(&e))?;
    let mut summary = Summary::default();
    let mut record = ByteRecord::new();
    while let Some(place) = table::next_record(&mut reader, &mut record)? {
        let line = place.line;
        // Running over lines first, as `solve` and `simulate` check it.
        let values = place.check().and_then(|()| numbers.parse(&record, line));
        let date_text = all
            .raw(&record, 3)
            .map(|f| String::from_utf8_lossy(f.trim_ascii()).into_owned());
        let result = values.and_then(|[lat, lon, alt]| {
            let date = date_text
                .as_deref()
                .ok_or_else(|| format!("line {line}, column date: missing"))
                .and_then(|d| {
                    parse_date(d).map_err(|e| format!("line {line}, column date: {e}"))
                })?;
            let place = Place {
                latitude_deg: lat,
                longitude_deg: lon,
                altitude_km: alt,
                date,
            };
            field_at(&place)
                .map(|f| ([lat, lon, alt], f))
                .map_err(|e| format!("line {line}: {e}"))
        });
        (|| {
            // A bad row's number cells are empty, as `solve` leaves them: never a NaN, an
            // inf or a megabyte of digits written back. Its date is echoed if it is one.
            let place_cells = match &result {
                Ok((place, _)) => place.map(Some),
                Err(_) => [None; 3],
            };
            for cell in place_cells {
                out.maybe(cell)?;
            }
            let date_cell = date_text
                .as_deref()
                .filter(|d| result.is_ok() || parse_date(d).is_ok());
            out.text(date_cell.unwrap_or_default())?;
            match &result {
                Ok((_, f)) => {
                    for x in [
                        f.declination_deg,
                        f.dip_deg,
                        f.total_nt,
                        f.horizontal_nt,
                        f.vertical_nt,
                    ] {
                        out.number(x)?;
                    }
                    out.text(f.zone.name())?;
                    out.empty()?;
                }
                Err(why) => {
                    for _ in 0..6 {
                        out.empty()?;
                    }
                    out.text(why)?;
                }
            }
            out.end_row()
        })()
        .map_err(|e| write_failed(&e))?;
        summary.count(result.is_err().then_some(line));
    }
    out.flush().map_err(|e| write_failed(&e))?;
    Ok(summary)
}
