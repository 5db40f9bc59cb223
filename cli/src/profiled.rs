//! What `qc`, `solve` and `simulate` share for real readings: the tool profile
//! ([`fluxgate_review::profile`]) by name or file, the reference magnitudes (`--place`, or
//! `--field-total`, `--dip`, `--gravity`), and a reader of a survey's rows through the
//! profile, the columns it does not use kept to be copied ahead of the results.

use std::io::Read;

use csv::ByteRecord;
use fluxgate_review::delimiter::{Delimiter, Numbers};
use fluxgate_review::gravity::normal_gravity;
use fluxgate_review::place::{Place, field_at, parse_date};
use fluxgate_review::profile::{ProfileError, Reference, STANDARD_GRAVITY, ToolProfile};

use crate::review_args::{dip_degrees, set_once, text};
use crate::table::{self, Tally};
use crate::{Fatal, layout_file};

/// Where the reference comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum ReferenceArgs {
    /// `--place LAT,LON,ALT_KM,DATE`: WMM2025 and normal gravity there.
    Place(Place),
    /// `--field-total NT --dip DEG [--gravity M_S2]`.
    Given(Reference),
}

/// A positive number below `max` for `flag`.
pub(crate) fn positive(parser: &mut lexopt::Parser, flag: &str, max: f64) -> Result<f64, String> {
    let value = text(parser)?;
    value
        .trim()
        .parse::<f64>()
        .ok()
        .filter(|v| *v > 0.0 && *v < max)
        .ok_or_else(|| {
            format!(
                "{flag}: `{}` is not a positive number below {max}",
                crate::angles::short(&value)
            )
        })
}

/// `LAT,LON,ALT_KM,DATE`.
pub(crate) fn place_of(value: &str) -> Result<Place, String> {
    let parts: Vec<&str> = value.split(',').map(str::trim).collect();
    let [lat, lon, alt, date] = parts[..] else {
        return Err(format!(
            "--place: `{}` is not LAT,LON,ALT_KM,DATE (e.g. 57.1,-2.1,0,2026-06-01)",
            crate::angles::short(value)
        ));
    };
    let number = |name: &str, t: &str| {
        t.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                format!(
                    "--place: the {name} `{}` is not a number",
                    crate::angles::short(t)
                )
            })
    };
    Ok(Place {
        latitude_deg: number("latitude", lat)?,
        longitude_deg: number("longitude", lon)?,
        altitude_km: number("altitude", alt)?,
        date: parse_date(date).map_err(|e| format!("--place: {e}"))?,
    })
}

/// The reference the arguments give.
///
/// # Errors
/// [`Fatal::Usage`] for a place WMM2025 does not cover.
pub fn reference(args: &ReferenceArgs) -> Result<Reference, Fatal> {
    match args {
        ReferenceArgs::Given(r) => Ok(*r),
        ReferenceArgs::Place(place) => {
            let field = field_at(place).map_err(|e| Fatal::Usage(format!("--place: {e}")))?;
            Ok(Reference {
                gravity: normal_gravity(place.latitude_deg, place.altitude_km),
                field: field.total_nt,
                dip: field.dip_deg,
            })
        }
    }
}

/// A profile by name or from a file.
///
/// # Errors
/// [`Fatal::Usage`] naming the problem.
pub fn profile(name: Option<&str>) -> Result<ToolProfile, Fatal> {
    let Some(name) = name else {
        return Ok(ToolProfile::normalised());
    };
    if let Ok(p) = ToolProfile::built_in(name) {
        return Ok(p);
    }
    let path = std::path::Path::new(name);
    if !path.exists() {
        return Err(Fatal::Usage(format!(
            "--profile: {}",
            ProfileError::UnknownBuiltIn(fluxgate_review::shown::text(name))
        )));
    }
    let text = layout_file::read_text(path, "profile file").map_err(Fatal::Usage)?;
    ToolProfile::parse(&text)
        .map_err(|e| Fatal::Usage(format!("profile file {}: {e}", path.display())))
}

/// A fitted bias `value` (a fraction of |M| or |G|) in the profile's unit: `(value, unit)`;
/// `None` for a scale, an angle, or a profile in the reference's own unit.
#[must_use]
pub fn bias_in_unit(
    profile: &ToolProfile,
    reference: &Reference,
    key: fluxgate_review::calibrate::FitKey,
    value: f64,
) -> Option<(f64, &'static str)> {
    let fluxgate_review::calibrate::FitKey::Channel(channel) = key else {
        return None;
    };
    if channel.is_scale() {
        return None;
    }
    if channel.is_fluxgate() {
        let unit = profile.field.unit;
        unit.in_si()
            .map(|si| (value * reference.field / si, unit.name()))
    } else {
        let unit = profile.gravity.unit;
        unit.in_si()
            .map(|si| (value * reference.gravity / si, unit.name()))
    }
}

/// The reference for `solve` when none is given: the angles do not depend on the readings'
/// scale, so readings in units need no reference — unless the layout's channel biases (which
/// are fractions of |M| and |G|) must be undone first.
///
/// # Errors
/// A usage message when the profile has units and the layout has channel terms.
pub fn unit_reference(
    profile: &ToolProfile,
    layout: &fluxgate_model::Layout,
) -> Result<Reference, String> {
    if profile.in_units() && layout.channels != fluxgate_model::Channels::IDENTITY {
        return Err(
            "the layout's channel biases are fractions of |G| and |M|, and the profile's \
                    readings are in units: give the reference (--place LAT,LON,ALT_KM,DATE or \
                    --field-total NT [--gravity M_S2])"
                .into(),
        );
    }
    Ok(Reference::UNIT)
}

/// The reference flags as given, before they are checked against each other.
#[derive(Debug, Default)]
pub struct ReferenceFlags {
    place: Option<Place>,
    total: Option<f64>,
    dip: Option<f64>,
    gravity: Option<f64>,
}

impl ReferenceFlags {
    /// The long flags [`ReferenceFlags::take`] takes.
    pub const FLAGS: [&str; 4] = ["place", "field-total", "dip", "gravity"];

    /// Takes the value of `--{flag}`, one of [`ReferenceFlags::FLAGS`].
    ///
    /// # Errors
    /// A usage message for a bad or repeated value.
    pub fn take(&mut self, flag: &str, parser: &mut lexopt::Parser) -> Result<(), String> {
        match flag {
            "place" => set_once(&mut self.place, "--place", place_of(&text(parser)?)?)?,
            "field-total" => set_once(
                &mut self.total,
                "--field-total",
                positive(parser, "--field-total", 1e6)?,
            )?,
            "gravity" => {
                set_once(
                    &mut self.gravity,
                    "--gravity",
                    positive(parser, "--gravity", 100.0)?,
                )?;
            }
            _ => dip_degrees(parser, &mut self.dip)?,
        }
        Ok(())
    }

    /// [`ReferenceFlags::finish`] for a command whose field's dip matters though the
    /// reference is optional (`emit`: the board's field): `--field-total` without `--dip` is
    /// named, not read as a dip of 0.
    ///
    /// # Errors
    /// As [`ReferenceFlags::finish`], and `--field-total` without `--dip`.
    pub fn finish_with_dip(self) -> Result<Option<ReferenceArgs>, String> {
        if self.total.is_some() && self.dip.is_none() {
            return Err(
                "--field-total goes with --dip DEG: the field's dip is part of it \
                        (without either, 50000 nT and 70 deg)"
                    .into(),
            );
        }
        self.finish(false)
    }

    /// The reference: `--place`, or `--field-total` with `--dip` (and `--gravity`, 9.80665
    /// unless given). Without any flag, `None` (`required` makes that an error). Where it is
    /// not required the dip is taken as 0 without `--dip`: `solve` and `simulate` use the
    /// magnitudes only.
    ///
    /// # Errors
    /// A usage message for flags that do not go together, or a missing one.
    pub fn finish(mut self, required: bool) -> Result<Option<ReferenceArgs>, String> {
        if !required && self.total.is_some() && self.dip.is_none() {
            // `solve` needs the magnitudes only.
            self.dip = Some(0.0);
        }
        let missing = "missing the reference: --place LAT,LON,ALT_KM,DATE, or --field-total NT \
                       and --dip DEG (with --gravity M_S2 if not 9.80665)";
        match (self.place, self.total, self.dip) {
            (Some(place), None, None) if self.gravity.is_none() => {
                Ok(Some(ReferenceArgs::Place(place)))
            }
            (None, Some(field), Some(dip)) => Ok(Some(ReferenceArgs::Given(Reference {
                gravity: self.gravity.unwrap_or(STANDARD_GRAVITY),
                field,
                dip,
            }))),
            (Some(_), _, _) => Err(
                "--place gives the reference: --field-total, --dip and --gravity go without it"
                    .into(),
            ),
            (None, None, None) if self.gravity.is_none() && !required => Ok(None),
            (None, _, _) => Err(missing.into()),
        }
    }
}

/// One data row read through a profile (or by named columns).
#[derive(Debug)]
pub struct ProfiledRow<const N: usize = 6> {
    /// Its first line.
    pub line: u64,
    /// The fields of the columns the profile does not use, in their order.
    pub passthrough: Vec<String>,
    /// The raw values (for a profile, the six in the model's reading order), or why they
    /// cannot be read.
    pub raw: Result<[f64; N], String>,
}

/// The input with its first bytes read ahead (to find its separator) and given back first.
type Peeked<R> = std::io::Chain<std::io::Cursor<Vec<u8>>, R>;

/// The input from its header on: its separator, how many blank lines came before the header
/// (taken out, with a byte-order mark before them: the csv crate would read a line of blanks
/// or a lone `\r` as a header of one empty column), and the rest.
struct Start<R> {
    delimiter: Delimiter,
    lines_before: u64,
    input: Peeked<R>,
}

/// Reads `input` up to the end of its header line (its first line that is not blank), or at
/// most [`table::MAX_RECORD`] bytes, to find its separator ([`Delimiter::of_text`]) and the
/// blank lines before the header; gives back the rest from the header on.
fn start<R: Read>(input: R) -> Result<Start<R>, Fatal> {
    let (delimiter, mut input) = peek(input)?;
    let peeked = input.get_mut().0.get_mut();
    let text = peeked.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(peeked);
    let mut blank = 0;
    let mut lines_before = 0;
    for line in text.split_inclusive(|&b| b == b'\n') {
        if !(line.ends_with(b"\n") && line.trim_ascii().is_empty()) {
            break;
        }
        blank += line.len();
        lines_before += 1;
    }
    if lines_before > 0 {
        let mark = peeked.len() - text.len();
        peeked.drain(..mark + blank);
    }
    Ok(Start {
        delimiter,
        lines_before,
        input,
    })
}

/// The reader of `input` from its header on, parted by its separator, and the header.
type Headed<R> = (csv::Reader<Tally<Peeked<R>>>, Delimiter, ByteRecord);

/// Reads `input`'s header ([`start`]): the reader, its separator, the header record.
fn read_header<R: Read>(input: R) -> Result<Headed<R>, Fatal> {
    let Start {
        delimiter,
        lines_before,
        input,
    } = start(input)?;
    let mut reader = table::reader_delimited(input, delimiter, lines_before);
    let header = table::header(&mut reader)?;
    Ok((reader, delimiter, header))
}

/// A header's names, trimmed (bytes that are not UTF-8 as `�`).
fn trimmed(header: &ByteRecord) -> Vec<String> {
    header
        .iter()
        .map(|f| String::from_utf8_lossy(f).trim().to_owned())
        .collect()
}

/// Reads `input` up to the end of its header line (its first line that is not blank), or at
/// most [`table::MAX_RECORD`] bytes, to find its separator ([`Delimiter::of_text`]); gives
/// the input back whole.
fn peek<R: Read>(mut input: R) -> Result<(Delimiter, Peeked<R>), Fatal> {
    let mut start = Vec::new();
    let mut chunk = [0u8; 8192];
    while !header_ended(&start) && start.len() as u64 <= table::MAX_RECORD {
        let n = match input.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(Fatal::Io(format!("reading the input: {e}"))),
        };
        start.extend_from_slice(&chunk[..n]);
    }
    let delimiter = Delimiter::of_text(&start);
    Ok((delimiter, std::io::Cursor::new(start).chain(input)))
}

/// Whether `start` holds a line that is not blank (after a byte-order mark), ended.
fn header_ended(start: &[u8]) -> bool {
    let start = start.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(start);
    let Some(end) = start.iter().rposition(|&b| b == b'\n') else {
        return false;
    };
    start[..end]
        .split(|&b| b == b'\n')
        .any(|line| !line.trim_ascii().is_empty())
}

/// A survey file read row by row through a profile (the csv crate, one record at a time:
/// memory flat in the row count), its fields parted by the separator its header line has
/// (`,`, `;` or a tab: [`Delimiter`]; after `;` or a tab a number may have a decimal comma).
pub struct ProfiledInput<R: Read, const N: usize = 6> {
    reader: csv::Reader<Tally<Peeked<R>>>,
    numbers: Numbers,
    at: [usize; N],
    passthrough: Vec<usize>,
    names: Vec<String>,
    columns: [String; N],
    record: ByteRecord,
}

impl<R: Read> ProfiledInput<R, 6> {
    /// Reads the header and finds the profile's columns in it.
    ///
    /// # Errors
    /// [`Fatal::Usage`] naming a column the header lacks; [`Fatal::Io`] when reading fails.
    pub fn open(input: R, profile: &ToolProfile) -> Result<Self, Fatal> {
        let (reader, delimiter, header) = read_header(input)?;
        let names = trimmed(&header);
        if header.is_empty() {
            // As the other readers say it (the profile's own message read "is not in the
            // header ()").
            return Err(Fatal::Usage(format!(
                "the input is empty (no header line): expected the columns {}",
                profile.column_names().join(",")
            )));
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let at = profile.find(&refs).map_err(|e| {
            // Which separator parted the header: `GX, mg` in a header of as many `;` as `,`
            // is two names, not one.
            Fatal::Usage(format!(
                "{e}; the header's {} fields were parted by `{}`, the separator it has most of \
                 (`,`, `;` or tab; a tie is `,`)",
                names.len(),
                delimiter.name()
            ))
        })?;
        Ok(Self::with(
            (reader, delimiter),
            names,
            at,
            profile.column_names().map(str::to_owned),
        ))
    }
}

impl<R: Read, const N: usize> ProfiledInput<R, N> {
    fn with(
        (reader, delimiter): (csv::Reader<Tally<Peeked<R>>>, Delimiter),
        names: Vec<String>,
        at: [usize; N],
        columns: [String; N],
    ) -> Self {
        let passthrough = (0..names.len()).filter(|i| !at.contains(i)).collect();
        Self {
            reader,
            numbers: Numbers::new(delimiter),
            at,
            passthrough,
            columns,
            names,
            record: ByteRecord::new(),
        }
    }

    /// Reads the header and finds the columns `required` in it (the others pass through).
    ///
    /// # Errors
    /// [`Fatal::Usage`] naming the columns the header lacks; [`Fatal::Io`] when reading fails.
    pub fn named(input: R, required: [&'static str; N]) -> Result<Self, Fatal> {
        let (reader, delimiter, header) = read_header(input)?;
        let found = table::Columns::find(&header, required).map_err(Fatal::Usage)?;
        let names = trimmed(&header);
        let at = found.indices();
        Ok(Self::with(
            (reader, delimiter),
            names,
            at,
            required.map(str::to_owned),
        ))
    }

    /// The names of the columns copied ahead, in their order.
    #[must_use]
    pub fn passthrough_names(&self) -> Vec<&str> {
        self.passthrough
            .iter()
            .map(|&i| self.names[i].as_str())
            .collect()
    }

    /// The next data row, or `None` at the end.
    ///
    /// # Errors
    /// [`Fatal::Io`] when reading fails or a record is too long.
    pub fn next_row(&mut self) -> Result<Option<ProfiledRow<N>>, Fatal> {
        let Some(place) = table::next_record(&mut self.reader, &mut self.record)? else {
            return Ok(None);
        };
        let line = place.line;
        let record = &self.record;
        let raw = place.check().and_then(|()| {
            let mut raw = [0.0; N];
            for (k, value) in raw.iter_mut().enumerate() {
                *value = table::cell_in(
                    record.get(self.at[k]),
                    &mut self.numbers,
                    &self.columns[k],
                    line,
                    || record.len(),
                )?;
            }
            Ok(raw)
        });
        let passthrough = self
            .passthrough
            .iter()
            .map(|&i| {
                String::from_utf8_lossy(record.get(i).unwrap_or_default())
                    .trim()
                    .to_owned()
            })
            .collect();
        Ok(Some(ProfiledRow {
            line,
            passthrough,
            raw,
        }))
    }
}

#[cfg(test)]
mod tests {
    use std::io::Read as _;

    use super::{Delimiter, header_ended, peek};

    /// An input that gives a byte at a time.
    struct Trickle<'a>(&'a [u8]);

    impl std::io::Read for Trickle<'_> {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            let Some((&first, rest)) = self.0.split_first() else {
                return Ok(0);
            };
            buf[0] = first;
            self.0 = rest;
            Ok(1)
        }
    }

    #[test]
    fn the_header_is_read_ahead_to_its_end_and_the_input_given_back_whole() {
        assert!(!header_ended(b""));
        assert!(!header_ended(b"GX;GY"), "not ended");
        assert!(
            !header_ended(b"\xEF\xBB\xBF\n \r\n"),
            "a mark and blank lines"
        );
        assert!(header_ended(b"\n\nGX;GY\r\n1"));
        // A reader that gives a byte at a time: read ahead to the header's end, not further
        // than it needs, and nothing lost.
        let text = b"\xEF\xBB\xBF\n station\tGX\tGY\n1\t0,5\t2\n";
        let (delimiter, mut input) = peek(Trickle(text)).unwrap();
        assert_eq!(delimiter, Delimiter::Tab);
        assert_eq!(
            input.get_ref().0.get_ref().len(),
            19,
            "to the header's end: no further"
        );
        let mut all = Vec::new();
        input.read_to_end(&mut all).unwrap();
        assert_eq!(all, text);
    }
}
