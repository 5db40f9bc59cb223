//! CSV plumbing shared by both commands: finding columns by name, parsing numbers from
//! bytes, and printing them in shortest round-trip form.

use std::io::{self, Read};

use csv::ByteRecord;

/// Input buffer size: large reads keep the per-record cost down.
const READ_BUFFER: usize = 1 << 16;

/// A CSV reader over `input`: comma-separated, first row the header, rows of any length
/// (a short row becomes an error for that row, not for the stream).
///
/// Records end at `\n` only, so that a `\r\n` line ending is consumed with its record and
/// [`first_line`] can tell each record's line exactly; the `\r` stays at the end of the last
/// field, where the blanks around every name and value are trimmed anyway.
pub fn reader<R: Read>(input: R) -> csv::Reader<Tally<R>> {
    csv::ReaderBuilder::new()
        .flexible(true)
        .terminator(csv::Terminator::Any(b'\n'))
        .buffer_capacity(READ_BUFFER)
        .from_reader(Tally {
            inner: input,
            bytes: 0,
            last: None,
        })
}

/// The input as the csv reader sees it, counting what it has read: enough to tell whether a
/// record ended at a `\n` or at the end of the input.
pub struct Tally<R> {
    inner: R,
    bytes: u64,
    last: Option<u8>,
}

impl<R: Read> Read for Tally<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        if let Some(&last) = buf[..n].last() {
            self.bytes += n as u64;
            self.last = Some(last);
        }
        Ok(n)
    }
}

/// Whether `record` is a blank line (nothing but blanks, or a lone `\r`): skipped, as the
/// csv crate skips empty lines.
#[must_use]
pub fn is_blank(record: &ByteRecord) -> bool {
    record.len() == 1 && record[0].trim_ascii().is_empty()
}

/// The line (1 = the header) on which `record`, just read by `reader`, starts.
///
/// The csv crate's own `record.position()` is where the *read* started, before any blank
/// lines it skipped; so it is counted back from where the record ended instead: the lines
/// it ended on, less the line breaks inside it (in quoted fields) and its own `\n`.
#[must_use]
pub fn first_line<R: Read>(record: &ByteRecord, reader: &csv::Reader<Tally<R>>) -> u64 {
    let end = reader.position();
    let tally = reader.get_ref();
    let ended_at_eof = end.byte() == tally.bytes && tally.last != Some(b'\n');
    let fields = record.as_slice();
    // `contains` is a memchr: the usual record, without a line break, costs next to nothing.
    // The rare one is a hundred bytes or so: counting them plainly is not worth a dependency.
    #[allow(clippy::naive_bytecount)]
    let inside = if fields.contains(&b'\n') {
        fields.iter().filter(|&&b| b == b'\n').count() as u64
    } else {
        0
    };
    end.line() - inside - u64::from(!ended_at_eof)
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
        let mut values = [0.0; N];
        for ((value, &index), name) in values.iter_mut().zip(&self.indices).zip(self.names) {
            let Some(field) = record.get(index) else {
                return Err(format!(
                    "line {line}, column {name}: missing (the row has {} field{}, the header \
                     more)",
                    record.len(),
                    if record.len() == 1 { "" } else { "s" }
                ));
            };
            *value = number(field).ok_or_else(|| {
                if field.trim_ascii().is_empty() {
                    format!("line {line}, column {name}: empty, expected a number")
                } else {
                    format!(
                        "line {line}, column {name}: {} is not a number",
                        shown(field)
                    )
                }
            })?;
        }
        Ok(values)
    }
}

/// The header as one comma-joined line, for messages.
fn header_line(header: &ByteRecord) -> String {
    let fields: Vec<_> = header.iter().map(String::from_utf8_lossy).collect();
    fields.join(",")
}

/// A number from a CSV field: optional blanks around a decimal or scientific literal; `NaN`
/// and `inf` parse too (the model then reports them). Anything else is `None`.
///
/// Parsed from the bytes directly (no UTF-8 check first: a non-ASCII byte is simply not part
/// of a number), correctly rounded like `str::parse`.
#[must_use]
pub fn number(field: &[u8]) -> Option<f64> {
    fast_float2::parse(field.trim_ascii()).ok()
}

/// A field's text quoted for a message, cut short if long.
fn shown(field: &[u8]) -> String {
    const MAX: usize = 40;
    let text = String::from_utf8_lossy(field.trim_ascii());
    if text.chars().count() <= MAX {
        format!("\"{text}\"")
    } else {
        format!("\"{}…\"", text.chars().take(MAX).collect::<String>())
    }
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
