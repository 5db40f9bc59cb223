//! Stations files: the CSV that `fluxgate stations` and `fluxgate simulate` write and that
//! `fluxgate calibrate` and the lab's Calibration tab read. A stand's stations need the columns
//! `alpha,theta,phi,dip` (degrees) and the six readings `gx,gy,gz,Fx,Fy,Fz` (in units of the
//! fields); field stations need only the readings. Other columns are ignored, the columns may
//! come in any order, and spaces around a value are allowed.

use std::io::Read;

use fluxgate_model::{Angle, Orientation, Readings};
use thiserror::Error;

use super::StandStation;

/// A stand station's columns: its orientation and dip, then its readings.
pub const STAND_COLUMNS: [&str; 10] = [
    "alpha", "theta", "phi", "dip", "gx", "gy", "gz", "Fx", "Fy", "Fz",
];

/// A field station's columns: the readings.
pub const FIELD_COLUMNS: [&str; 6] = ["gx", "gy", "gz", "Fx", "Fy", "Fz"];

/// Why a stations file cannot be read.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum StationsFileError {
    /// A column the mode needs is missing from the header.
    #[error("the input has no `{column}` column ({} {})", need(*.stand), columns(*.stand))]
    MissingColumn {
        /// The column.
        column: &'static str,
        /// Whether a stand's stations were being read (else field stations).
        stand: bool,
    },
    /// A value that is not a number, or not a finite one (`NaN`, `inf`).
    #[error("line {line}, column {column}: {}", not_a_number(value))]
    NotANumber {
        /// The line, from 1 (the header is line 1).
        line: usize,
        /// The column.
        column: &'static str,
        /// What was there.
        value: String,
    },
    /// Not CSV, not UTF-8, too large ([`MAX_BYTES`]), or not readable ([`READING_INPUT`]):
    /// what and where.
    #[error("{doing}: {why}")]
    Csv {
        /// What was being read: the header or the stations.
        doing: &'static str,
        /// The reader's message.
        why: String,
    },
}

/// The most bytes a stations file may hold: some hundred thousand stations, far more than a
/// fit takes, and a wrong input (`< /dev/zero`) stops with a message, not out of memory.
pub const MAX_BYTES: u64 = 32 << 20;

/// The `doing` of a [`StationsFileError::Csv`] when the input itself could not be read (an
/// I/O error), not when what it holds is wrong.
pub const READING_INPUT: &str = "reading the input";

/// What is wrong with a value that was not taken: not a number, or not a finite one.
fn not_a_number(value: &str) -> String {
    let shown = crate::shown::text(value);
    if value.parse::<f64>().is_ok() {
        format!("`{shown}` is not a finite number")
    } else {
        format!("`{shown}` is not a number")
    }
}

fn need(stand: bool) -> &'static str {
    if stand {
        "a stand's stations need"
    } else {
        "field stations need"
    }
}

fn columns(stand: bool) -> String {
    if stand {
        STAND_COLUMNS.join(",")
    } else {
        FIELD_COLUMNS.join(",")
    }
}

/// Whether the header line of `text` names every column a stand needs (so its stations can be
/// read with their orientations).
#[must_use]
pub fn has_orientations(text: &str) -> bool {
    records(text).next().is_some_and(|header| {
        header.is_ok_and(|(_, h)| STAND_COLUMNS.iter().all(|c| h.iter().any(|x| x == c)))
    })
}

/// The records of a CSV text as the csv crate reads them with `Trim::All` (RFC 4180: fields
/// split at commas, `"…"` quoting with `""` for a quote, records ended by `\n`, `\r\n` or
/// `\r`, blank lines skipped, spaces around a field trimmed), each with the line it starts on.
/// Written out rather than taken from the csv crate to keep the browser bundle small; a
/// property test holds it to the csv crate's records.
pub(crate) fn records(
    text: &str,
) -> impl Iterator<Item = Result<(usize, Vec<String>), StationsFileError>> + '_ {
    // A UTF-8 byte-order mark (spreadsheets on Windows save CSV with one) is skipped, as the
    // csv crate skips it: left, it made the first column's name unknown.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut chars = text.chars().peekable();
    let mut line = 1;
    let mut width = None;
    core::iter::from_fn(move || {
        loop {
            chars.peek()?;
            let start = line;
            let mut fields = Vec::new();
            let mut field = String::new();
            let mut quoted = false;
            let mut in_quotes = false;
            let mut at_field_start = true;
            while let Some(c) = chars.next() {
                if in_quotes {
                    if c == '"' {
                        if chars.peek() == Some(&'"') {
                            chars.next();
                            field.push('"');
                        } else {
                            in_quotes = false;
                        }
                    } else {
                        if c == '\n' || (c == '\r' && chars.peek() != Some(&'\n')) {
                            line += 1;
                        }
                        field.push(c);
                    }
                    continue;
                }
                match c {
                    '"' if at_field_start => {
                        in_quotes = true;
                        quoted = true;
                        at_field_start = false;
                    }
                    ',' => {
                        fields.push(finish(&mut field));
                        quoted = false;
                        at_field_start = true;
                    }
                    '\r' | '\n' => {
                        if c == '\r' && chars.peek() == Some(&'\n') {
                            chars.next();
                        }
                        line += 1;
                        break;
                    }
                    _ => {
                        field.push(c);
                        at_field_start = false;
                    }
                }
            }
            if fields.is_empty() && field.is_empty() && !quoted {
                // A blank line.
                continue;
            }
            fields.push(finish(&mut field));
            let expected = *width.get_or_insert(fields.len());
            if fields.len() != expected {
                return Some(Err(StationsFileError::Csv {
                    doing: if start == 1 {
                        "reading the header"
                    } else {
                        "reading the stations"
                    },
                    why: format!(
                        "line {start} has {} fields, but the header has {expected}",
                        fields.len()
                    ),
                }));
            }
            return Some(Ok((start, fields)));
        }
    })
}

/// The field read so far, trimmed (the csv crate's `Trim::All` trims quoted fields too).
fn finish(field: &mut String) -> String {
    let out = field.trim().to_owned();
    field.clear();
    out
}

/// Reads a stand's stations.
///
/// # Errors
/// [`StationsFileError`]: a missing column, a value that is not a number (by line and
/// column), text that is not CSV.
pub fn read_stand(input: impl Read) -> Result<Vec<StandStation>, StationsFileError> {
    Ok(read_columns(input, &STAND_COLUMNS, true)?
        .into_iter()
        .map(|v| StandStation {
            orientation: Orientation::from_degrees(v[0], v[1], v[2]),
            dip: Angle::from_degrees(v[3]),
            readings: Readings::from_array([v[4], v[5], v[6], v[7], v[8], v[9]]),
        })
        .collect())
}

/// Reads field stations (the readings; any orientation columns are ignored).
///
/// # Errors
/// As [`read_stand`].
pub fn read_field(input: impl Read) -> Result<Vec<Readings>, StationsFileError> {
    Ok(read_columns(input, &FIELD_COLUMNS, false)?
        .into_iter()
        .map(|v| Readings::from_array([v[0], v[1], v[2], v[3], v[4], v[5]]))
        .collect())
}

/// The whole input as text: at most [`MAX_BYTES`], UTF-8 (the line of the first byte that is
/// not is named).
fn read_text(input: &mut impl Read) -> Result<String, StationsFileError> {
    let mut bytes = Vec::new();
    input
        .take(MAX_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| StationsFileError::Csv {
            doing: READING_INPUT,
            why: e.to_string(),
        })?;
    if bytes.len() as u64 > MAX_BYTES {
        return Err(StationsFileError::Csv {
            doing: "reading the stations",
            why: format!(
                "the input is larger than {} MB, the most a stations file may hold",
                MAX_BYTES >> 20
            ),
        });
    }
    String::from_utf8(bytes).map_err(|e| {
        let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        // Once, on a bad file: counting plainly is not worth a dependency.
        #[allow(clippy::naive_bytecount)]
        let line = 1 + good.iter().filter(|&&b| b == b'\n').count();
        let column = 1 + good.iter().rev().take_while(|&&b| b != b'\n').count();
        StationsFileError::Csv {
            doing: if line == 1 {
                "reading the header"
            } else {
                "reading the stations"
            },
            why: format!("line {line}, byte {column}: not UTF-8 text"),
        }
    })
}

/// The `columns` of every row, as numbers.
fn read_columns(
    mut input: impl Read,
    columns: &[&'static str],
    stand: bool,
) -> Result<Vec<Vec<f64>>, StationsFileError> {
    let text = read_text(&mut input)?;
    let mut records = records(&text);
    let header = match records.next() {
        Some(header) => header?.1,
        None => Vec::new(),
    };
    let index: Vec<usize> = columns
        .iter()
        .map(|&column| {
            header
                .iter()
                .position(|h| h == column)
                .ok_or(StationsFileError::MissingColumn { column, stand })
        })
        .collect::<Result<_, _>>()?;
    let mut rows = Vec::new();
    for record in records {
        let (line, record) = record?;
        let values = index
            .iter()
            .zip(columns)
            .map(|(&i, &column)| {
                let field = record[i].as_str();
                // NaN and inf parse, and would reach the fit: named here, by line and column.
                field
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| StationsFileError::NotANumber {
                        line,
                        column,
                        value: crate::shown::text(field),
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        rows.push(values);
    }
    Ok(rows)
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // values must come back exactly
mod tests {
    use super::*;

    /// The csv crate's records of `text` (`Trim::All`, no headers, not flexible).
    fn csv_records(text: &str) -> Result<Vec<Vec<String>>, ()> {
        csv::ReaderBuilder::new()
            .has_headers(false)
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes())
            .records()
            .map(|r| {
                r.map(|r| r.iter().map(str::to_owned).collect())
                    .map_err(|_| ())
            })
            .collect()
    }

    fn ours(text: &str) -> Result<Vec<Vec<String>>, ()> {
        records(text)
            .map(|r| r.map(|(_, f)| f).map_err(|_| ()))
            .collect()
    }

    #[test]
    fn the_records_are_the_csv_crates() {
        for text in [
            "a,b\n1,2\n",
            "a,b\r\n1,2\r\n\r\n3,4",
            "a,b\r1,2\r",
            " a , b \n\n\n 1 ,2\n",
            "\"a,1\",\"b\"\"q\"\n\"x\ny\",2\n",
            "a,b\n1\n",
            "a\n\"\"\n",
            "a,b\n,\n",
            "",
            "\n\n",
        ] {
            assert_eq!(ours(text), csv_records(text), "{text:?}");
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    proptest::proptest! {
        #[test]
        fn random_tables_read_as_the_csv_crate_reads_them(
            cells in proptest::collection::vec(
                proptest::collection::vec("[ 0-9a-z.,\"\r\n-]{0,6}", 3),
                1..6,
            ),
            crlf: bool,
            quote_all: bool,
        ) {
            let end = if crlf { "\r\n" } else { "\n" };
            let text: String = cells
                .iter()
                .map(|row| {
                    row.iter()
                        .map(|c| {
                            if quote_all || c.contains([',', '"', '\r', '\n']) {
                                format!("\"{}\"", c.replace('"', "\"\""))
                            } else {
                                c.clone()
                            }
                        })
                        .collect::<Vec<_>>()
                        .join(",")
                        + end
                })
                .collect();
            proptest::prop_assert_eq!(ours(&text), csv_records(&text), "{:?}", text);
        }
    }

    #[test]
    fn columns_in_any_order_with_spaces_and_extras() {
        let text = "note, Fz,Fy,Fx,gz,gy,gx,dip,phi,theta,alpha\n\
                    a, 6,5,4,3,2,1,70,45,60,30\n\
                    \"b, quoted\",-6,-5,-4,-3,-2,-1e-3,-70,0,0,0\n";
        let stand = read_stand(text.as_bytes()).unwrap();
        assert_eq!(stand.len(), 2);
        assert_eq!(stand[0].readings.to_array(), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert!((stand[0].orientation.azimuth.degrees() - 30.0).abs() < 1e-12);
        assert!((stand[1].dip.degrees() + 70.0).abs() < 1e-12);
        assert_eq!(stand[1].readings.gravity.components().x, -1e-3);
        assert!(has_orientations(text));
        let field = read_field(text.as_bytes()).unwrap();
        assert_eq!(field[1].to_array(), stand[1].readings.to_array());
        // After a byte-order mark, the same (`the input has no 'alpha' column` before).
        let marked = format!("\u{feff}{text}");
        assert!(has_orientations(&marked));
        assert_eq!(read_stand(marked.as_bytes()).unwrap(), stand);
        assert_eq!(read_field(marked.as_bytes()).unwrap(), field);
    }

    #[test]
    fn non_finite_values_non_utf8_text_and_huge_inputs_are_named() {
        let text = "gx,gy,gz,Fx,Fy,Fz\n0,0,1,0.3,0,0.9\n0,0,1,0.3,NaN,0.9\n";
        assert_eq!(
            read_field(text.as_bytes()).unwrap_err().to_string(),
            "line 3, column Fy: `NaN` is not a finite number"
        );
        let text = "alpha,theta,phi,dip,gx,gy,gz,Fx,Fy,Fz\n0,90,0,inf,0,0,1,1,0,0\n";
        assert_eq!(
            read_stand(text.as_bytes()).unwrap_err().to_string(),
            "line 2, column dip: `inf` is not a finite number"
        );
        let mut bytes = b"gx,gy,gz,Fx,Fy,Fz\n0,0,1,0.3,0,0.9\n0,0,\xff".to_vec();
        bytes.extend(b"1,0,0,0\n");
        assert_eq!(
            read_field(bytes.as_slice()).unwrap_err().to_string(),
            "reading the stations: line 3, byte 5: not UTF-8 text"
        );
        let long = format!("gx,gy,gz,Fx,Fy,Fz\n0,0,1,0.3,0,{}\n", "9x".repeat(1000));
        let said = read_field(long.as_bytes()).unwrap_err().to_string();
        assert!(said.len() < 100, "{said}");
        let endless = std::io::repeat(b'0').take(MAX_BYTES + 10);
        let said = read_field(endless).unwrap_err().to_string();
        assert!(said.contains("larger than 32 MB"), "{said}");
    }

    #[test]
    fn a_field_file_is_not_a_stand_file_and_bad_values_are_named() {
        let text = "gx,gy,gz,Fx,Fy,Fz\n0,0,1,0.3,0,0.9\n0,0,1,x,0,0.9\n";
        assert!(!has_orientations(text));
        assert_eq!(
            read_stand(text.as_bytes()).unwrap_err().to_string(),
            "the input has no `alpha` column (a stand's stations need \
             alpha,theta,phi,dip,gx,gy,gz,Fx,Fy,Fz)"
        );
        assert_eq!(
            read_field(text.as_bytes()).unwrap_err(),
            StationsFileError::NotANumber {
                line: 3,
                column: "Fx",
                value: "x".into()
            }
        );
        let ragged = "gx,gy,gz,Fx,Fy,Fz\n0,0,1\n";
        assert!(matches!(
            read_field(ragged.as_bytes()),
            Err(StationsFileError::Csv {
                doing: "reading the stations",
                ..
            })
        ));
        assert_eq!(
            read_field("Fx\n1\n".as_bytes()).unwrap_err().to_string(),
            "the input has no `gx` column (field stations need gx,gy,gz,Fx,Fy,Fz)"
        );
        assert!(read_field("".as_bytes()).is_err());
    }
}
