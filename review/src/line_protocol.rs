//! A live sensor's line protocol: bytes in chunks of any size → lines → readings in SI units.
//! Pure, no I/O: the CLI feeds it stdin or a serial device, the lab the browser's Web Serial.
//!
//! Formats (the board's x, y, z are the body axes x_b, y_b, z_b; its magnetometer's axes are
//! three orthogonal fluxgates F_x, F_y, F_z; a profile remaps axes and signs for boards whose
//! sensors disagree):
//! - [`LineFormat::MotionCal`]: PJRC MotionCal's `Raw:ax,ay,az,gx,gy,gz,mx,my,mz`, integers:
//!   1/8192 g per count for the accelerometer, 0.1 µT per count for the magnetometer (the gyro
//!   ignored).
//! - [`LineFormat::Uni`]: the same sketches' `Uni:ax,ay,az,gx,gy,gz,mx,my,mz`, floats: m/s²,
//!   rad/s, µT.
//! - [`LineFormat::Csv`]: CSV under a tool profile ([`crate::profile`]): a header line naming
//!   the columns, or, without one, the values in the profile's column order.
//!
//! **Specific force.** An accelerometer at rest reads +1 g *upward* (it measures specific
//! force, the reaction to gravity), so the model's gravity reading, which points down, is
//! `g = −a` for the `Raw:` and `Uni:` lines. A CSV profile's gravity columns are the model's
//! gravity as they are (a survey tool's convention; a profile's signs flip them if not).
//!
//! CR, LF and CRLF each end a line. A line longer than [`MAX_LINE`] bytes is dropped whole and
//! counted as malformed; the splitter never holds more than that, whatever the input.

use crate::profile::{Columns, FieldUnit, GravityUnit, Reference, ToolProfile};

/// The longest line kept, bytes; longer ones are malformed.
pub const MAX_LINE: usize = 4096;

/// How a board's lines are written.
#[derive(Clone, Debug, PartialEq)]
pub enum LineFormat {
    /// `Raw:` lines of integer counts (PJRC MotionCal).
    MotionCal,
    /// `Uni:` lines of floats in m/s², rad/s and µT.
    Uni,
    /// CSV under a tool profile.
    Csv(Box<ToolProfile>),
}

impl LineFormat {
    /// The name the CLI and the lab use: `motioncal`, `uni` or `csv`.
    #[must_use]
    pub const fn name(&self) -> &'static str {
        match self {
            Self::MotionCal => "motioncal",
            Self::Uni => "uni",
            Self::Csv(_) => "csv",
        }
    }

    /// The names a recording gives a `Raw:` or `Uni:` line's nine values, in the line's order
    /// (`None` for CSV, whose lines are kept as they are).
    #[must_use]
    pub const fn nine_columns(&self) -> Option<[&'static str; 9]> {
        match self {
            Self::MotionCal => Some(["ax", "ay", "az", "wx", "wy", "wz", "mx", "my", "mz"]),
            Self::Uni => Some([
                "ax_mps2", "ay_mps2", "az_mps2", "wx_radps", "wy_radps", "wz_radps", "mx_uT",
                "my_uT", "mz_uT",
            ]),
            Self::Csv(_) => None,
        }
    }

    /// The tool profile that reads this format's values: for `Raw:` and `Uni:` lines, their
    /// accelerometer and magnetometer under [`LineFormat::nine_columns`]' names, with the
    /// signs that make the specific force the model's gravity (`g = −a`) and the units and
    /// scales of the counts or floats; for CSV, its own profile. The parser converts the
    /// `Raw:` and `Uni:` lines through it, so that a recording of them read by `fluxgate
    /// solve --profile` gives the lines' readings to the last bit.
    #[must_use]
    pub fn profile(&self) -> ToolProfile {
        let Some(names) = self.nine_columns() else {
            return match self {
                Self::Csv(p) => (**p).clone(),
                Self::MotionCal | Self::Uni => ToolProfile::normalised(),
            };
        };
        let columns = |k: [usize; 3]| k.map(|i| names[i].to_owned());
        let counts = *self == Self::MotionCal;
        ToolProfile {
            // Specific force: the model's gravity is −a. Counts: 1/8192 g and 0.1 µT.
            gravity: Columns {
                names: columns([0, 1, 2]),
                signs: [-1.0; 3],
                unit: if counts {
                    GravityUnit::G
                } else {
                    GravityUnit::MetresPerSecondSquared
                },
                scale: if counts { 1.0 / 8192.0 } else { 1.0 },
            },
            field: Columns {
                names: columns([6, 7, 8]),
                signs: [1.0; 3],
                unit: FieldUnit::MicroTesla,
                scale: if counts { 0.1 } else { 1.0 },
            },
        }
    }
}

/// What one line was.
#[derive(Clone, Debug, PartialEq)]
pub enum Line {
    /// A reading in the model's units (`g_x … F_z`, fractions of the reference magnitudes).
    Reading([f64; 6]),
    /// A CSV header (the columns found in it), or a line of another kind the format knows and
    /// skips (MotionCal's `Cal1:`, blank lines).
    Skipped,
    /// Not a line of the format: why.
    Malformed(String),
}

/// Counts of what the lines were.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Lines ended (overlong ones included).
    pub lines: u64,
    /// Readings parsed.
    pub parsed: u64,
    /// Lines skipped (headers, other kinds, blank).
    pub skipped: u64,
    /// Lines that were not the format's (overlong ones included).
    pub malformed: u64,
}

/// Splits bytes into lines at CR, LF or CRLF, across chunk boundaries.
#[derive(Clone, Debug, Default)]
pub struct LineSplitter {
    pending: Vec<u8>,
    /// The pending line ran over [`MAX_LINE`]: the rest of it is dropped.
    overlong: bool,
    /// The last byte was a CR (so an LF right after it ends nothing).
    after_cr: bool,
}

/// A line out of the splitter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Split<'a> {
    /// A line's bytes, without its ending.
    Line(&'a [u8]),
    /// A line longer than [`MAX_LINE`] ended (its bytes dropped).
    Overlong,
}

impl LineSplitter {
    /// Feeds `chunk`, calling `each` for every line it completes, in order.
    pub fn feed(&mut self, chunk: &[u8], mut each: impl FnMut(Split<'_>)) {
        for &b in chunk {
            let after_cr = core::mem::replace(&mut self.after_cr, b == b'\r');
            if b == b'\n' && after_cr {
                continue;
            }
            if b == b'\r' || b == b'\n' {
                if self.overlong {
                    each(Split::Overlong);
                } else {
                    each(Split::Line(&self.pending));
                }
                self.pending.clear();
                self.overlong = false;
            } else if self.pending.len() < MAX_LINE {
                self.pending.push(b);
            } else {
                self.overlong = true;
            }
        }
    }

    /// Bytes held for the line under way.
    #[must_use]
    pub fn pending(&self) -> usize {
        self.pending.len()
    }
}

/// Parses lines of one format: keeps the CSV header's columns once seen.
#[derive(Clone, Debug)]
pub struct LineParser {
    format: LineFormat,
    /// The profile `Raw:` and `Uni:` values are converted through ([`LineFormat::profile`]).
    nine: ToolProfile,
    reference: Reference,
    /// For CSV: where each of the profile's six columns is, once a header named them.
    columns: Option<[usize; 6]>,
    /// What the lines were so far.
    pub tally: Tally,
}

impl LineParser {
    /// A parser of `format`'s lines, readings divided by `reference`'s magnitudes.
    #[must_use]
    pub fn new(format: LineFormat, reference: Reference) -> Self {
        Self {
            nine: format.profile(),
            format,
            reference,
            columns: None,
            tally: Tally {
                lines: 0,
                parsed: 0,
                skipped: 0,
                malformed: 0,
            },
        }
    }

    /// The format parsed.
    #[must_use]
    pub const fn format(&self) -> &LineFormat {
        &self.format
    }

    /// One split line, counted.
    pub fn line(&mut self, split: Split<'_>) -> Line {
        self.tally.lines += 1;
        let line = match split {
            Split::Overlong => Line::Malformed(format!("a line longer than {MAX_LINE} bytes")),
            Split::Line(bytes) => match core::str::from_utf8(bytes) {
                Err(_) => Line::Malformed("not text (a byte that is not UTF-8)".into()),
                Ok(text) => self.text(text.trim()),
            },
        };
        match &line {
            Line::Reading(_) => self.tally.parsed += 1,
            Line::Skipped => self.tally.skipped += 1,
            Line::Malformed(_) => self.tally.malformed += 1,
        }
        line
    }

    fn text(&mut self, text: &str) -> Line {
        if text.is_empty() {
            return Line::Skipped;
        }
        match &self.format {
            LineFormat::MotionCal => match text.strip_prefix("Raw:") {
                // Counts: 1/8192 g; 0.1 µT = 100 nT. g = −a (the profile's signs).
                Some(rest) => nine(rest, true).map_or_else(Line::Malformed, |r| self.nine(r)),
                None if is_other_kind(text) => Line::Skipped,
                None => Line::Malformed(format!("not a `Raw:` line: {}", shown(text))),
            },
            LineFormat::Uni => match text.strip_prefix("Uni:") {
                Some(rest) => nine(rest, false).map_or_else(Line::Malformed, |r| self.nine(r)),
                None if is_other_kind(text) => Line::Skipped,
                None => Line::Malformed(format!("not a `Uni:` line: {}", shown(text))),
            },
            LineFormat::Csv(profile) => {
                let fields: Vec<&str> = text.split(',').map(str::trim).collect();
                if let Ok(at) = profile.find(&fields) {
                    self.columns = Some(at);
                    return Line::Skipped;
                }
                let at = self.columns.unwrap_or([0, 1, 2, 3, 4, 5]);
                let mut raw = [0.0; 6];
                for (k, value) in raw.iter_mut().enumerate() {
                    let Some(field) = fields.get(at[k]) else {
                        return Line::Malformed(format!(
                            "{} fields, the profile's columns need {}",
                            fields.len(),
                            at.iter().max().map_or(6, |m| m + 1)
                        ));
                    };
                    match field.parse::<f64>() {
                        Ok(v) if v.is_finite() => *value = v,
                        _ => return Line::Malformed(format!("{} is not a number", shown(field))),
                    }
                }
                Line::Reading(profile.to_model(raw, &self.reference))
            }
        }
    }

    /// A `Raw:` or `Uni:` line's accelerometer and magnetometer values, in the model's units,
    /// as its recording's profile converts them.
    fn nine(&self, [a, m]: [[f64; 3]; 2]) -> Line {
        Line::Reading(
            self.nine
                .to_model([a[0], a[1], a[2], m[0], m[1], m[2]], &self.reference),
        )
    }
}

/// MotionCal's other lines (`Cal1:`, `Cal2:`): known, skipped.
fn is_other_kind(text: &str) -> bool {
    text.starts_with("Cal1:") || text.starts_with("Cal2:")
}

/// Nine comma-separated numbers (integers when `counts`): the accelerometer's three and the
/// magnetometer's three (the gyro's, in the middle, read and ignored).
fn nine(rest: &str, counts: bool) -> Result<[[f64; 3]; 2], String> {
    let mut values = [0.0; 9];
    let mut n = 0;
    for field in rest.split(',') {
        let field = field.trim();
        if n == 9 {
            return Err("more than nine values".into());
        }
        let value = if counts {
            field.parse::<i32>().ok().map(f64::from)
        } else {
            field.parse::<f64>().ok().filter(|v| v.is_finite())
        };
        values[n] = value.ok_or_else(|| {
            let what = if counts { "a whole number" } else { "a number" };
            format!("{} is not {what}", shown(field))
        })?;
        n += 1;
    }
    if n < 9 {
        return Err(format!("{n} values, nine expected"));
    }
    Ok([
        [values[0], values[1], values[2]],
        [values[6], values[7], values[8]],
    ])
}

/// A text for a message, short.
fn shown(text: &str) -> String {
    format!("`{}`", crate::shown::text(text))
}

/// The format of a stream from its first lines: the one that reads most of them (ties to the
/// earlier of MotionCal, Uni, CSV under `csv`); `None` when none reads any.
#[must_use]
pub fn detect(lines: &[&[u8]], csv: &ToolProfile, reference: &Reference) -> Option<LineFormat> {
    let candidates = [
        LineFormat::MotionCal,
        LineFormat::Uni,
        LineFormat::Csv(Box::new(csv.clone())),
    ];
    let mut best: Option<(u64, LineFormat)> = None;
    for format in candidates {
        let mut parser = LineParser::new(format.clone(), *reference);
        for line in lines {
            parser.line(Split::Line(line));
        }
        let parsed = parser.tally.parsed;
        if parsed > 0 && best.as_ref().is_none_or(|(b, _)| parsed > *b) {
            best = Some((parsed, format));
        }
    }
    best.map(|(_, f)| f)
}

#[cfg(test)]
mod tests;
