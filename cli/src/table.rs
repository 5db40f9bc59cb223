//! CSV plumbing shared by both commands: finding columns by name, parsing numbers from
//! bytes, and printing them in shortest round-trip form.

use std::io::{self, Read};

use csv::ByteRecord;
use fluxgate_review::delimiter::{Delimiter, Numbers};
use fluxgate_review::row_error::RowError;

use crate::Fatal;

/// Input buffer size: large reads keep the per-record cost down.
const READ_BUFFER: usize = 1 << 16;

/// The longest record (with any blank lines before it) the commands read, in bytes: a
/// line of numbers is a few hundred bytes at most, and a line without an end (`< /dev/zero`)
/// must stop with a message, not take all memory.
pub const MAX_RECORD: u64 = 1 << 16;

/// A CSV reader over `input`: comma-separated, first row the header, rows of any length
/// (a short row becomes an error for that row, not for the stream).
///
/// Records end at `\n` only, so that a `\r\n` line ending is consumed with its record and
/// [`next_record`] can tell each record's line exactly; the `\r` stays at the end of the last
/// field, where the blanks around every name and value are trimmed anyway.
pub fn reader<R: Read>(input: R) -> csv::Reader<Tally<R>> {
    reader_from_line(input, 0, true)
}

/// [`reader`] with `delimiter` between fields (a survey file's, [`Delimiter::of_text`]), over
/// an input whose first `lines_before` lines were taken out.
pub fn reader_delimited<R: Read>(
    input: R,
    delimiter: Delimiter,
    lines_before: u64,
) -> csv::Reader<Tally<R>> {
    builder(true)
        .delimiter(delimiter.byte())
        .from_reader(Tally::new(input, lines_before))
}

/// The same reader over the rest of an input whose first `lines_before` lines were read
/// elsewhere (its lines are numbered from `lines_before + 1`), with or without a header.
pub fn reader_from_line<R: Read>(
    input: R,
    lines_before: u64,
    has_header: bool,
) -> csv::Reader<Tally<R>> {
    builder(has_header).from_reader(Tally::new(input, lines_before))
}

/// The settings every reader here shares.
fn builder(has_header: bool) -> csv::ReaderBuilder {
    let mut builder = csv::ReaderBuilder::new();
    builder
        .has_headers(has_header)
        .flexible(true)
        .terminator(csv::Terminator::Any(b'\n'))
        .buffer_capacity(READ_BUFFER);
    builder
}

/// The input as the csv reader sees it, counting what it has read: enough to tell whether a
/// record ended at a `\n` or at the end of the input, and to stop a record that never ends
/// before it fills memory.
pub struct Tally<R> {
    inner: R,
    bytes: u64,
    last: Option<u8>,
    before_last: Option<u8>,
    /// Bytes read since the current record's read began.
    this_record: u64,
    /// The line on which it began.
    record_line: u64,
    /// Lines of the input before this reader's first (read elsewhere).
    lines_before: u64,
}

impl<R> Tally<R> {
    /// `input`, nothing read yet, its first line numbered `lines_before + 1`.
    const fn new(input: R, lines_before: u64) -> Self {
        Self {
            inner: input,
            bytes: 0,
            last: None,
            before_last: None,
            this_record: 0,
            record_line: 1,
            lines_before,
        }
    }

    /// Marks the start of a record's read, at `line`.
    fn begin(&mut self, line: u64) {
        self.this_record = 0;
        self.record_line = line;
    }
}

impl<R: Read> Read for Tally<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        if let Some(&last) = buf[..n].last() {
            self.bytes += n as u64;
            self.before_last = if n >= 2 { Some(buf[n - 2]) } else { self.last };
            self.last = Some(last);
            self.this_record += n as u64;
            // The reader's buffer may hold up to READ_BUFFER bytes read ahead: beyond that,
            // the record itself is longer than MAX_RECORD.
            if self.this_record > MAX_RECORD + READ_BUFFER as u64 {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidData,
                    TooLong {
                        line: self.record_line,
                    },
                ));
            }
        }
        Ok(n)
    }
}

/// A record longer than [`MAX_RECORD`] bytes.
#[derive(Debug)]
pub struct TooLong {
    /// The line on which its read began.
    pub line: u64,
}

impl std::fmt::Display for TooLong {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "line {}: a record longer than {MAX_RECORD} bytes (a line without its end, or a \
             quoted field that never closes); stopped reading there",
            self.line
        )
    }
}

impl std::error::Error for TooLong {}

/// Whether a csv error is a [`TooLong`] record.
fn too_long(error: &csv::Error) -> Option<&TooLong> {
    match error.kind() {
        csv::ErrorKind::Io(e) => e.get_ref()?.downcast_ref::<TooLong>(),
        _ => None,
    }
}

/// Reads the header (line 1).
///
/// # Errors
/// [`Fatal::Usage`] when it is longer than [`MAX_RECORD`]; [`Fatal::Io`] when reading fails.
pub fn header<R: Read>(reader: &mut csv::Reader<Tally<R>>) -> Result<ByteRecord, Fatal> {
    reader.get_mut().begin(1);
    let read = reader.byte_headers().cloned();
    match read {
        Ok(_) if reader.position().byte() > MAX_RECORD => {
            Err(Fatal::Usage(TooLong { line: 1 }.to_string()))
        }
        Ok(header) => Ok(header),
        Err(e) => Err(too_long(&e).map_or_else(
            || Fatal::csv("reading the input", &e),
            |t| Fatal::Usage(t.to_string()),
        )),
    }
}

/// A data record just read: the line it starts on (1 = the header), and why it cannot be
/// used whatever its values, if so (it runs over line breaks in a quoted field).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Place {
    /// The line it starts on.
    pub line: u64,
    /// A quoted field in it holds this many line breaks (numbers need none).
    pub breaks: u64,
}

impl Place {
    /// The error of a row whose values were read: none, unless it runs over lines.
    ///
    /// # Errors
    /// A message naming the lines, when a quoted field holds a line break.
    pub fn check(&self) -> Result<(), String> {
        if self.breaks == 0 {
            return Ok(());
        }
        Err(RowError::RunsOverLines {
            line: self.line,
            breaks: self.breaks,
        }
        .to_string())
    }
}

/// Reads the next data record into `record`, skipping blank lines: `Ok(None)` at the end.
///
/// The csv crate's own `record.position()` is where the *read* started, before any blank
/// lines it skipped; so the line is counted back from where the record ended instead: the
/// lines it ended on, less the line breaks inside it (in quoted fields) and its own `\n`.
///
/// # Errors
/// [`Fatal::Io`] when reading fails or the record is longer than [`MAX_RECORD`] bytes.
pub fn next_record<R: Read>(
    reader: &mut csv::Reader<Tally<R>>,
    record: &mut ByteRecord,
) -> Result<Option<Place>, Fatal> {
    loop {
        let start = reader.position().byte();
        let line = reader.position().line() + reader.get_ref().lines_before;
        reader.get_mut().begin(line);
        match reader.read_byte_record(record) {
            Ok(true) => {}
            Ok(false) => return Ok(None),
            Err(e) => {
                return Err(too_long(&e).map_or_else(
                    || Fatal::csv("reading the input", &e),
                    |t| Fatal::Io(format!("reading the input: {t}")),
                ));
            }
        }
        if reader.position().byte() - start > MAX_RECORD {
            return Err(Fatal::Io(format!(
                "reading the input: {}",
                TooLong { line }
            )));
        }
        if is_blank(record) {
            continue;
        }
        return Ok(Some(place(record, reader)));
    }
}

/// Whether `record` is a blank line (nothing but blanks, or a lone `\r`): skipped, as the
/// csv crate skips empty lines.
#[must_use]
fn is_blank(record: &ByteRecord) -> bool {
    record.len() == 1 && record[0].trim_ascii().is_empty()
}

/// Where `record`, just read by `reader`, starts, and how many line breaks it holds.
fn place<R: Read>(record: &ByteRecord, reader: &csv::Reader<Tally<R>>) -> Place {
    let end = reader.position();
    let tally = reader.get_ref();
    let fields = record.as_slice();
    // `contains` is a memchr: the usual record, without a line break, costs next to nothing.
    // The rare one is a hundred bytes or so: counting them plainly is not worth a dependency.
    #[allow(clippy::naive_bytecount)]
    let breaks = if fields.contains(&b'\n') {
        fields.iter().filter(|&&b| b == b'\n').count() as u64
    } else {
        0
    };
    // Whether the record ended at a `\n` of its own, not at the end of the input. A last
    // `\n` that the record's last field holds was inside a quote that never closed, unless a
    // closing quote came just before it (`"a\n"\n`).
    let at_end = end.byte() == tally.bytes;
    let last_field = record.iter().next_back().unwrap_or_default();
    let swallowed = last_field.last() == Some(&b'\n') && tally.before_last != Some(b'"');
    let own_break = !at_end || (tally.last == Some(b'\n') && !swallowed);
    Place {
        line: tally.lines_before + end.line() - breaks - u64::from(own_break),
        breaks,
    }
}

/// The positions of `N` required columns, found by name in a header.
#[derive(Clone, Copy, Debug)]
pub struct Columns<const N: usize> {
    names: [&'static str; N],
    indices: [usize; N],
}

impl<const N: usize> Columns<N> {
    /// Finds `names` in `header` (exact, case-sensitive, surrounding blanks ignored). Other
    /// columns are ignored; the order does not matter.
    ///
    /// # Errors
    /// A message saying which required columns are missing (or repeated), and what the
    /// header holds.
    pub fn find(header: &ByteRecord, names: [&'static str; N]) -> Result<Self, String> {
        let mut indices = [0; N];
        let mut missing = Vec::new();
        for (slot, name) in indices.iter_mut().zip(names) {
            let mut found = header
                .iter()
                .enumerate()
                .filter(|(_, h)| h.trim_ascii() == name.as_bytes())
                .map(|(i, _)| i);
            match (found.next(), found.next()) {
                (Some(i), None) => *slot = i,
                (Some(_), Some(_)) => {
                    return Err(format!(
                        "column `{name}` appears more than once in the input's header"
                    ));
                }
                (None, _) => missing.push(format!("`{name}`")),
            }
        }
        if missing.is_empty() {
            return Ok(Self { names, indices });
        }
        let found = if header.is_empty() {
            "the input is empty (no header line)".to_owned()
        } else {
            format!("its header is `{}`", header_line(header))
        };
        Err(format!(
            "the input lacks the required column{} {}: its first line must be a header naming \
             {} (in any order, other columns ignored); {found}",
            if missing.len() == 1 { "" } else { "s" },
            missing.join(", "),
            names.join(","),
        ))
    }

    /// Where each required column is in the header.
    #[must_use]
    pub const fn indices(&self) -> [usize; N] {
        self.indices
    }

    /// How many fields a row needs to hold every required column.
    #[must_use]
    pub fn width(&self) -> usize {
        self.indices.iter().max().map_or(0, |&i| i + 1)
    }

    /// The raw field of the `k`-th required column in `record`, if the row has it.
    #[must_use]
    pub fn raw<'r>(&self, record: &'r ByteRecord, k: usize) -> Option<&'r [u8]> {
        record.get(*self.indices.get(k)?)
    }

    /// The `N` values of `record`, whose first line is `line`.
    ///
    /// # Errors
    /// A message naming the line and the column of the first value that is missing, empty
    /// or not a number.
    pub fn parse(&self, record: &ByteRecord, line: u64) -> Result<[f64; N], String> {
        self.parse_fields(|i| record.get(i), || record.len(), line)
    }

    /// The same for a row whose `i`-th field is `field(i)` (`None` past its end), of
    /// `len()` fields (asked only for the message when a field is missing).
    ///
    /// # Errors
    /// As [`Columns::parse`].
    pub fn parse_fields<'f>(
        &self,
        field: impl Fn(usize) -> Option<&'f [u8]>,
        len: impl FnOnce() -> usize,
        line: u64,
    ) -> Result<[f64; N], String> {
        let mut values = [0.0; N];
        let mut len = Some(len);
        for ((value, &index), name) in values.iter_mut().zip(&self.indices).zip(self.names) {
            *value = cell(field(index), name, line, || len.take().map_or(0, |l| l()))?;
        }
        Ok(values)
    }
}

/// The number in `field` of the column `name` on line `line` (`None`: the row has only
/// `len()` fields).
///
/// # Errors
/// A message naming the line and the column when the field is missing, empty, not a number
/// or not a finite one (`NaN`, `inf`: no reading or angle is).
pub fn cell(
    field: Option<&[u8]>,
    name: &str,
    line: u64,
    len: impl FnOnce() -> usize,
) -> Result<f64, String> {
    RowError::number(line, name, field, len, number).map_err(|e| e.to_string())
}

/// [`cell`] for the next field of a file read through `numbers` (its separator, and the
/// decimal mark its numbers have had): where the separator is `;` or a tab, a decimal comma
/// reads too, and a file keeps to one mark ([`Numbers`]).
///
/// # Errors
/// As [`cell`], and a number with the other decimal mark.
pub fn cell_in(
    field: Option<&[u8]>,
    numbers: &mut Numbers,
    name: &str,
    line: u64,
    len: impl FnOnce() -> usize,
) -> Result<f64, String> {
    if !numbers.delimiter().decimal_comma() {
        return cell(field, name, line, len);
    }
    RowError::number_of(line, name, field, len, numbers).map_err(|e| e.to_string())
}

/// The header as one comma-joined line, for messages.
fn header_line(header: &ByteRecord) -> String {
    let fields: Vec<_> = header.iter().map(String::from_utf8_lossy).collect();
    fields.join(",")
}

/// A number from a CSV field: optional blanks around a decimal or scientific literal; `NaN`
/// and `inf` parse too ([`cell`] names them as not finite). Anything else is `None`.
///
/// Parsed from the bytes directly (no UTF-8 check first: a non-ASCII byte is simply not part
/// of a number), correctly rounded like `str::parse`.
#[must_use]
pub fn number(field: &[u8]) -> Option<f64> {
    fast_float2::parse(field.trim_ascii()).ok()
}

pub use fluxgate_review::table::RowWriter;

#[cfg(test)]
mod tests {
    use super::*;

    fn record(fields: &[&str], line: u64) -> ByteRecord {
        let mut r = ByteRecord::from(fields.to_vec());
        let mut p = csv::Position::new();
        p.set_line(line);
        r.set_position(Some(p));
        r
    }

    #[test]
    fn columns_by_name_in_any_order() {
        let header = record(&["x", " b ", "a"], 1);
        let columns = Columns::find(&header, ["a", "b"]).unwrap();
        assert_eq!(columns.indices, [2, 1]);
        let row = record(&["junk", "2.5", " -1e3 "], 2);
        assert_eq!(columns.parse(&row, 2), Ok([-1000.0, 2.5]));
    }

    #[test]
    fn missing_and_repeated_columns() {
        let err = Columns::find(&record(&["a", "c"], 1), ["a", "b", "d"]).unwrap_err();
        assert!(
            err.contains("columns `b`, `d`") && err.contains("`a,c`"),
            "{err}"
        );
        let err = Columns::find(&record(&["a", "a"], 1), ["a"]).unwrap_err();
        assert!(err.contains("more than once"), "{err}");
        let err = Columns::find(&ByteRecord::new(), ["a"]).unwrap_err();
        assert!(err.contains("empty"), "{err}");
    }

    #[test]
    fn bad_fields_name_line_and_column() {
        let columns = Columns::find(&record(&["a", "b"], 1), ["a", "b"]).unwrap();
        let err = columns.parse(&record(&["1", "x1"], 7), 7).unwrap_err();
        assert_eq!(err, "line 7, column b: \"x1\" is not a number");
        let err = columns.parse(&record(&["", "1"], 3), 3).unwrap_err();
        assert_eq!(err, "line 3, column a: empty, expected a number");
        let err = columns.parse(&record(&["1"], 4), 4).unwrap_err();
        assert!(err.starts_with("line 4, column b: missing"), "{err}");
        assert!(number(b"NaN").unwrap().is_nan());
        for (text, value) in [("+1.5", 1.5), (".5", 0.5), ("2.", 2.0), ("-1E-3", -1e-3)] {
            assert_eq!(number(text.as_bytes()), Some(value), "{text}");
        }
        for text in ["", "1,5", "0x10", "1e", "--1", "1 2", "١"] {
            assert_eq!(number(text.as_bytes()), None, "{text}");
        }
    }
}
