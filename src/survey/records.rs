//! A survey file's records as `fluxgate qc` reads them: the csv crate's own state machine
//! (`csv-core`, which the csv crate's `Reader` is built on), set as the CLI sets its reader.

use fluxgate_review::delimiter::Delimiter;

/// The longest record `fluxgate qc` reads, in bytes, with the blank lines before it (its
/// `MAX_RECORD`): the CLI stops at a longer one, and so does the lab.
pub const MAX_RECORD: usize = 1 << 16;

/// The CSV reader the CLI's is built on, set as the CLI sets it: `delimiter` between fields
/// (the header's, [`Delimiter::of_text`]), `"…"` quoting with `""` for a quote, records ended
/// by `\n` only (a `\r` before it stays in the last field, where blanks are trimmed anyway),
/// empty lines skipped, a byte-order mark at the start of the file skipped.
pub(super) fn csv_reader(delimiter: Delimiter) -> csv_core::Reader {
    csv_core::ReaderBuilder::new()
        .delimiter(delimiter.byte())
        .terminator(csv_core::Terminator::Any(b'\n'))
        .build()
}

/// The same reader, for reading on from a record inside the text: a fresh reader skips a
/// byte-order mark where it starts, as at the start of a file, and a row's first field may
/// begin with one (the CLI keeps it there).
pub(super) fn reader_within(delimiter: Delimiter) -> csv_core::Reader {
    let mut reader = csv_reader(delimiter);
    // An empty line, which the reader skips, marks it as having read.
    let _ = reader.read_record(b"\n", &mut [], &mut []);
    reader
}

/// One record's fields, as the reader unquoted them.
#[derive(Clone, Debug, Default)]
pub(super) struct Fields {
    /// The fields' bytes, one after another (a buffer: only `..ends.last()` is the record).
    bytes: Vec<u8>,
    /// Where each field ends in `bytes`.
    ends: Vec<usize>,
}

impl Fields {
    pub(super) fn len(&self) -> usize {
        self.ends.len()
    }

    /// Field `i`, `None` past the last. The reader splits at ASCII bytes only and takes out
    /// quotes, so the fields of a `str` are `str`s.
    pub(super) fn get(&self, i: usize) -> Option<&str> {
        let end = *self.ends.get(i)?;
        let start = if i == 0 { 0 } else { self.ends[i - 1] };
        Some(std::str::from_utf8(&self.bytes[start..end]).unwrap_or(""))
    }

    pub(super) fn iter(&self) -> impl Iterator<Item = &str> {
        (0..self.len()).filter_map(|i| self.get(i))
    }

    /// A blank line: nothing but blanks, or a lone `\r` (skipped, as the CLI skips it).
    pub(super) fn is_blank(&self) -> bool {
        self.len() == 1 && self.get(0).is_some_and(|f| f.trim_ascii().is_empty())
    }

    /// The line breaks the record's quoted fields hold.
    // A record is a hundred bytes or so: counting plainly is not worth a dependency.
    #[allow(clippy::naive_bytecount)]
    pub(super) fn breaks(&self) -> u64 {
        let used = self.ends.last().copied().unwrap_or(0);
        self.bytes[..used].iter().filter(|&&b| b == b'\n').count() as u64
    }
}

/// Reads the record of `text` starting at byte `from` (at a record's start) into `fields`;
/// returns where the next one starts, or `None` when no record is left.
pub(super) fn read_record(
    reader: &mut csv_core::Reader,
    text: &str,
    from: usize,
    fields: &mut Fields,
) -> Option<usize> {
    use csv_core::ReadRecordResult;
    let input = text.as_bytes();
    if fields.bytes.is_empty() {
        fields.bytes.resize(256, 0);
    }
    fields.ends.resize(fields.ends.capacity().max(16), 0);
    let (mut at, mut used, mut ended) = (from, 0, 0);
    loop {
        // All the rest is given: the reader asks for more only at the end (empty input).
        let (result, nin, nout, nend) = reader.read_record(
            &input[at.min(input.len())..],
            &mut fields.bytes[used..],
            &mut fields.ends[ended..],
        );
        at += nin;
        used += nout;
        ended += nend;
        match result {
            ReadRecordResult::InputEmpty => {}
            ReadRecordResult::OutputFull => fields.bytes.resize(2 * fields.bytes.len(), 0),
            ReadRecordResult::OutputEndsFull => fields.ends.resize(2 * fields.ends.len(), 0),
            ReadRecordResult::Record => {
                fields.ends.truncate(ended);
                return Some(at);
            }
            ReadRecordResult::End => {
                fields.ends.clear();
                return None;
            }
        }
    }
}

/// The `\n`s in `text` (a record and the blank lines before it).
#[allow(clippy::naive_bytecount)]
pub(super) fn newlines(text: &str) -> u64 {
    text.bytes().filter(|&b| b == b'\n').count() as u64
}

/// Whether every record of `text` from byte `from` on is blank (its fields parted by
/// `delimiter`).
pub(super) fn only_blank_after(text: &str, from: usize, delimiter: Delimiter) -> bool {
    let mut reader = csv_reader(delimiter);
    let mut fields = Fields::default();
    let mut at = from;
    while let Some(next) = read_record(&mut reader, text, at, &mut fields) {
        if !fields.is_blank() {
            return false;
        }
        at = next;
    }
    true
}
