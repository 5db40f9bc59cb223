//! The row pipeline `simulate` and `solve` share: a reader thread cuts the input into chunks
//! of whole lines, worker threads (one per core) each split, parse, compute and format a
//! chunk, and the calling thread writes the chunks out in input order.
//!
//! Splitting the CSV, parsing and printing the numbers are most of the work, the model per
//! row about a quarter: all of it is done chunk by chunk on every core, so the wall time on an
//! idle machine is about the CPU time over the cores (docs/budgets.md). Memory stays bounded whatever the input's length: at most
//! [`CHUNKS_IN_FLIGHT`] chunks of about [`CHUNK_BYTES`] (and their output) exist at once.
//! Rows keep their order: each chunk carries its number, and the calling thread writes
//! chunk `k` only after chunk `k − 1`.
//!
//! **Two ways of reading, one result.** Numbers need no quotes, and without a `"` byte a CSV
//! record is just a line and its fields are what lies between the commas: the workers split
//! such chunks themselves (`memchr`), which is several times faster than a CSV parser. The
//! first chunk that holds a `"` anywhere, and everything after it, goes through the csv
//! crate as before ([`table::next_record`]), on the reader thread, in batches of parsed rows;
//! so does a whole input whose header line is unusual (quoted, blank, or longer than
//! [`table::MAX_RECORD`]). Both ways give the same rows, line numbers and messages; a test
//! below runs random inputs through both.

use std::collections::BTreeMap;
use std::io::{self, Chain, Cursor, Read, Write};
use std::sync::Mutex;
use std::sync::mpsc::{self, Receiver, Sender};

use csv::ByteRecord;

use crate::table::{self, Columns, MAX_RECORD, RowWriter, Tally, TooLong};
use crate::{Fatal, Summary};

/// Bytes of input per chunk: a few hundred kB at most in flight, and channels that cost
/// nothing per row. More than [`MAX_RECORD`], so the longest record allowed always fits.
const CHUNK_BYTES: usize = 1 << 17;
/// Chunks read, being worked on or waiting to be written, at most.
const CHUNKS_IN_FLIGHT: usize = 6;
/// Rows per batch when the csv crate reads.
const BATCH_ROWS: usize = 1024;

/// One data row: its line number (the header is line 1) and its values, or why they could
/// not be read.
pub type Row<const N: usize> = (u64, Result<[f64; N], String>);

/// The input after its header: read by the workers while it holds no `"`
/// ([`Source::Lines`]), else by the csv crate.
pub enum Source<R> {
    /// Quote-free so far: `rest` holds the bytes read past the header, line 2 on.
    Lines {
        /// Bytes already read, starting at line 2.
        rest: Vec<u8>,
        /// The input after them.
        input: R,
    },
    /// The csv crate reads the whole input.
    Csv(csv::Reader<Tally<Chain<Cursor<Vec<u8>>, R>>>),
}

/// Reads the header of `input`: its fields, and what follows it.
///
/// The header line is read by the csv crate whichever way the rows are read, so a UTF-8
/// byte-order mark, blanks and the length cap are handled as they always were.
///
/// # Errors
/// [`Fatal::Usage`] when the header is longer than [`MAX_RECORD`]; [`Fatal::Io`] when
/// reading fails.
pub fn open<R: Read>(mut input: R) -> Result<(Source<R>, ByteRecord), Fatal> {
    let max_record = usize::try_from(MAX_RECORD).unwrap_or(usize::MAX);
    let mut prefix = Vec::new();
    let mut newline = None;
    while newline.is_none() && prefix.len() <= max_record {
        let from = prefix.len();
        if fill(&mut input, &mut prefix, from + (1 << 16))? == 0 {
            break;
        }
        newline = memchr::memchr(b'\n', &prefix[from..]).map(|i| from + i);
    }
    let usual = newline.filter(|&end| {
        let line = &prefix[..end];
        let line = line.strip_prefix("\u{feff}".as_bytes()).unwrap_or(line);
        end < max_record && !line.contains(&b'"') && !line.trim_ascii().is_empty()
    });
    let Some(end) = usual else {
        let mut reader = table::reader(Cursor::new(prefix).chain(input));
        let header = table::header(&mut reader)?;
        return Ok((Source::Csv(reader), header));
    };
    let rest = prefix.split_off(end + 1);
    let mut reader = table::reader(prefix.as_slice());
    let header = table::header(&mut reader)?;
    Ok((Source::Lines { rest, input }, header))
}

/// Reads from `input` onto the end of `buffer` until it holds `up_to` bytes or the input
/// ends; returns how many bytes were added.
fn fill<R: Read>(input: &mut R, buffer: &mut Vec<u8>, up_to: usize) -> Result<usize, Fatal> {
    let start = buffer.len();
    if up_to <= start {
        return Ok(0);
    }
    buffer.resize(up_to, 0);
    let mut filled = start;
    while filled < up_to {
        match input.read(&mut buffer[filled..]) {
            Ok(0) => break,
            Ok(n) => filled += n,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) => {
                buffer.truncate(filled);
                return Err(Fatal::io("reading the input", &e));
            }
        }
    }
    buffer.truncate(filled);
    Ok(filled - start)
}

/// What a chunk of work is.
enum Work<const N: usize> {
    /// Whole lines (the job's input), the first of them `line`, after `lead` bytes of empty
    /// lines that belong to its first record (the csv crate counts them into its length).
    Lines { line: u64, lead: u64 },
    /// Rows the csv crate read.
    Rows(Vec<Row<N>>),
    /// Reading stopped here.
    Failed(Fatal),
}

/// A chunk of work, numbered in input order, with its input buffer (also the token that
/// bounds the chunks in flight).
struct Job<const N: usize> {
    seq: u64,
    input: Vec<u8>,
    work: Work<N>,
}

/// A chunk done: its output, what its rows came to, and its input buffer back for reuse.
struct Done {
    seq: u64,
    output: Vec<u8>,
    input: Vec<u8>,
    tally: Counted,
    /// The chunk ended the stream with this error, after its rows.
    fatal: Option<Fatal>,
}

/// What one chunk's rows came to.
#[derive(Default)]
struct Counted {
    rows: u64,
    failed: u64,
    first_failed_line: Option<u64>,
    /// The messages of the first failed rows, as many as asked for.
    messages: Vec<String>,
}

/// What the caller does with each row: writes it to the output row writer and says why it
/// failed, if it did (`None`: it went through).
trait Each<const N: usize>:
    Fn(Row<N>, &mut RowWriter<&mut Vec<u8>>) -> io::Result<Option<String>> + Sync
{
}

impl<T, const N: usize> Each<N> for T where
    T: Fn(Row<N>, &mut RowWriter<&mut Vec<u8>>) -> io::Result<Option<String>> + Sync
{
}

/// Streams every data row of `source` through `each` on the worker threads, writing
/// `header` and then each row's output to `output` in input order, and tells the caller of
/// the first `messages` failed rows, in order, through `report` (with how many failed before).
/// Stops at the first error, with the rows before it written.
///
/// # Errors
/// [`Fatal::Io`] (or [`Fatal::BrokenPipe`]) when reading or writing fails or a record is
/// too long, or what `report` returns.
pub fn run<R, W, const N: usize>(
    source: Source<R>,
    columns: Columns<N>,
    output: W,
    header: &[&str],
    each: &(impl Fn(Row<N>, &mut RowWriter<&mut Vec<u8>>) -> io::Result<Option<String>> + Sync),
    messages: usize,
    report: impl FnMut(u64, &str) -> Result<(), Fatal>,
) -> Result<Summary, Fatal>
where
    R: Read + Send,
    W: Write,
{
    run_with(
        source,
        &Plan {
            columns,
            chunk_bytes: CHUNK_BYTES,
            messages,
            workers: workers(),
        },
        output,
        header,
        each,
        report,
    )
}

/// Worker threads: one per core the process may use, two to four.
fn workers() -> usize {
    std::thread::available_parallelism().map_or(2, |n| n.get().clamp(2, 4))
}

/// How [`run_with`] reads.
struct Plan<const N: usize> {
    columns: Columns<N>,
    chunk_bytes: usize,
    messages: usize,
    workers: usize,
}

fn run_with<R, W, const N: usize>(
    source: Source<R>,
    plan: &Plan<N>,
    mut output: W,
    header: &[&str],
    each: &impl Each<N>,
    mut report: impl FnMut(u64, &str) -> Result<(), Fatal>,
) -> Result<Summary, Fatal>
where
    R: Read + Send,
    W: Write,
{
    let write_failed = |e: io::Error| Fatal::io("writing the output", &e);
    let mut head = Vec::new();
    RowWriter::new(&mut head)
        .text_row(header)
        .map_err(write_failed)?;
    output.write_all(&head).map_err(write_failed)?;

    // Input buffers double as tokens: the reader takes one per chunk, the writer gives it
    // back once the chunk is written, so at most CHUNKS_IN_FLIGHT chunks exist.
    let (free_in, free) = mpsc::sync_channel(CHUNKS_IN_FLIGHT);
    for _ in 0..CHUNKS_IN_FLIGHT {
        let _ = free_in.send(Vec::with_capacity(plan.chunk_bytes + (1 << 16)));
    }
    let (jobs_in, jobs) = mpsc::channel::<Job<N>>();
    let jobs = Mutex::new(jobs);
    let (done_in, done) = mpsc::channel::<Done>();
    let (free_out_in, free_out) = mpsc::channel::<Vec<u8>>();
    let free_out = Mutex::new(free_out);

    std::thread::scope(|scope| {
        // Owned here, so that returning early drops them: the reader, blocked on a token or
        // the workers on a job, then stops, and the scope can end.
        let (free_in, free_out_in) = (free_in, free_out_in);
        scope.spawn(move || read_chunks(source, plan, &free, &jobs_in));
        for _ in 0..plan.workers {
            let done_in = done_in.clone();
            let (jobs, free_out) = (&jobs, &free_out);
            scope.spawn(move || work(plan, each, jobs, free_out, &done_in));
        }
        drop(done_in);

        // The calling thread writes the chunks in order.
        let mut summary = Summary::default();
        let mut waiting = BTreeMap::new();
        let mut next = 0;
        for chunk in done {
            waiting.insert(chunk.seq, chunk);
            while let Some(chunk) = waiting.remove(&next) {
                next += 1;
                output.write_all(&chunk.output).map_err(write_failed)?;
                let tally = chunk.tally;
                for (i, message) in tally.messages.iter().enumerate() {
                    let before = summary.failed + i as u64;
                    if before < plan.messages as u64 {
                        report(before, message)?;
                    }
                }
                summary.rows += tally.rows;
                summary.failed += tally.failed;
                if summary.first_failed_line.is_none() {
                    summary.first_failed_line = tally.first_failed_line;
                }
                if let Some(fatal) = chunk.fatal {
                    output.flush().map_err(write_failed)?;
                    return Err(fatal);
                }
                let _ = free_out_in.send(chunk.output);
                // A job without a token (a failure) brings an empty buffer: never one too many.
                let _ = free_in.try_send(chunk.input);
            }
        }
        output.flush().map_err(write_failed)?;
        Ok(summary)
        // Returning early drops the channels: the reader and the workers stop.
    })
}

/// The reader thread: cuts the input into chunks of whole lines, or has the csv crate read
/// it from the first chunk that holds a quote.
fn read_chunks<R: Read, const N: usize>(
    source: Source<R>,
    plan: &Plan<N>,
    free: &Receiver<Vec<u8>>,
    jobs: &Sender<Job<N>>,
) {
    let mut seq = 0;
    let mut send = |input, work| {
        let sent = jobs.send(Job { seq, input, work }).is_ok();
        seq += 1;
        sent
    };
    let (mut carry, mut input) = match source {
        Source::Lines { rest, input } => (rest, input),
        Source::Csv(reader) => return read_records(reader, &plan.columns, free, &mut send),
    };
    let mut line = 2; // the first line of `carry`
    let mut lead = 0; // bytes of empty lines just before it, after the last record
    loop {
        let Ok(mut chunk) = free.recv() else { return };
        chunk.clear();
        chunk.append(&mut carry);
        let at_end = match fill(&mut input, &mut chunk, plan.chunk_bytes) {
            Ok(_) => chunk.len() < plan.chunk_bytes,
            Err(fatal) => {
                // The rows before the failure are written.
                send(Vec::new(), Work::Failed(fatal));
                return;
            }
        };
        // A quote, or a line longer than a chunk (too long to be a record): the csv crate
        // reads from here on, as it reads everything when the header is unusual.
        let cut = if at_end {
            Some(chunk.len())
        } else {
            memchr::memrchr(b'\n', &chunk).map(|i| i + 1)
        };
        let Some(cut) = cut.filter(|_| memchr::memchr(b'"', &chunk).is_none()) else {
            // The empty lines just before belong to the csv crate's first read (a cap keeps
            // memory flat; past it the crate stops with a too-long record anyway).
            let lead = lead.min(MAX_RECORD + (1 << 16) + 1);
            let mut bytes = vec![b'\n'; usize::try_from(lead).unwrap_or(0)];
            bytes.append(&mut chunk);
            let from = Cursor::new(bytes).chain(input);
            let reader = table::reader_from_line(from, line - 1 - lead, false);
            return read_records(reader, &plan.columns, free, &mut send);
        };
        carry.extend_from_slice(&chunk[cut..]);
        chunk.truncate(cut);
        if chunk.is_empty() {
            return;
        }
        let lines = memchr::memchr_iter(b'\n', &chunk).count() as u64;
        let trailing = chunk.iter().rev().take_while(|&&b| b == b'\n').count() as u64;
        let next_lead = if trailing == chunk.len() as u64 {
            lead + trailing
        } else {
            trailing.saturating_sub(1)
        };
        if !send(chunk, Work::Lines { line, lead }) {
            return;
        }
        line += lines;
        lead = next_lead;
        if at_end {
            // Empty lines at the end: the csv crate stopped with a too-long record when they
            // ran past its read-ahead as well.
            if lead > MAX_RECORD + (1 << 16) {
                let line = line - lead;
                let fatal = Fatal::Io(format!("reading the input: {}", TooLong { line }));
                send(Vec::new(), Work::Failed(fatal));
            }
            return;
        }
    }
}

/// The csv crate's way: records read and parsed here, sent in batches of rows.
fn read_records<R: Read, const N: usize>(
    mut reader: csv::Reader<Tally<R>>,
    columns: &Columns<N>,
    free: &Receiver<Vec<u8>>,
    send: &mut impl FnMut(Vec<u8>, Work<N>) -> bool,
) {
    let mut record = ByteRecord::new();
    loop {
        // A token per batch, as per chunk.
        let Ok(token) = free.recv() else { return };
        let mut rows = Vec::with_capacity(BATCH_ROWS);
        let mut failure = None;
        while rows.len() < BATCH_ROWS {
            match table::next_record(&mut reader, &mut record) {
                Ok(Some(place)) => {
                    // Running over lines first: the field a `"` left open is all the
                    // lines after it, not a number to name.
                    let values = place
                        .check()
                        .and_then(|()| columns.parse(&record, place.line));
                    rows.push((place.line, values));
                }
                Ok(None) => break,
                Err(fatal) => {
                    failure = Some(fatal);
                    break;
                }
            }
        }
        let last = rows.len() < BATCH_ROWS;
        if !rows.is_empty() && !send(token, Work::Rows(rows)) {
            return; // the writer stopped
        }
        if let Some(fatal) = failure {
            send(Vec::new(), Work::Failed(fatal));
            return;
        }
        if last {
            return;
        }
    }
}

/// A worker thread: takes the next job, computes its rows, hands them to the writer.
fn work<const N: usize>(
    plan: &Plan<N>,
    each: &impl Each<N>,
    jobs: &Mutex<Receiver<Job<N>>>,
    free_output: &Mutex<Receiver<Vec<u8>>>,
    done: &Sender<Done>,
) {
    loop {
        let job = {
            let Ok(jobs) = jobs.lock() else { return };
            match jobs.recv() {
                Ok(job) => job,
                Err(_) => return, // the reader is done
            }
        };
        let mut output = free_output
            .lock()
            .ok()
            .and_then(|free| free.try_recv().ok())
            .unwrap_or_default();
        output.clear();
        let mut tally = Counted::default();
        let mut out = RowWriter::new(&mut output);
        let mut row = |row: Row<N>, out: &mut RowWriter<&mut Vec<u8>>| {
            let line = row.0;
            let failed = each(row, out).map_err(|e| Fatal::io("writing the output", &e))?;
            tally.rows += 1;
            if let Some(message) = failed {
                tally.failed += 1;
                tally.first_failed_line.get_or_insert(line);
                if tally.messages.len() < plan.messages {
                    tally.messages.push(message);
                }
            }
            Ok(())
        };
        // A panic (a bug) ends the stream with a message instead of leaving the writer
        // waiting for this chunk.
        let fatal = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| match job.work {
            Work::Lines { line, lead } => {
                lines(&job.input, line, lead, &plan.columns, |r| row(r, &mut out)).err()
            }
            Work::Rows(rows) => rows.into_iter().try_for_each(|r| row(r, &mut out)).err(),
            Work::Failed(fatal) => Some(fatal),
        }))
        .unwrap_or_else(|_| Some(Fatal::Io("a worker thread panicked".to_owned())));
        let chunk = Done {
            seq: job.seq,
            output,
            input: job.input,
            tally,
            fatal,
        };
        if done.send(chunk).is_err() {
            return; // the writer stopped
        }
    }
}

/// Splits `bytes` (whole lines, the first of them `line`, after `lead` bytes of empty lines)
/// into records as the csv crate would, without quotes: each line is a record, its fields
/// what lies between the commas, and a line of nothing but blanks is skipped. Hands each
/// row to `row`, parsed.
///
/// # Errors
/// [`Fatal::Io`] at a record longer than [`MAX_RECORD`] bytes with the empty lines before
/// it (as [`table::next_record`] counts), or what `row` returns.
fn lines<const N: usize>(
    bytes: &[u8],
    mut line: u64,
    lead: u64,
    columns: &Columns<N>,
    mut row: impl FnMut(Row<N>) -> Result<(), Fatal>,
) -> Result<(), Fatal> {
    let width = columns.width();
    let mut fields: Vec<&[u8]> = Vec::with_capacity(width);
    // Where the csv crate's read of the next record begins: its length runs from there.
    let mut read_from = 0_u64;
    let mut read_line = line - lead;
    let mut read_lead = lead;
    // The record being read: where it starts, where its next field starts, its commas.
    let (mut start, mut field_start, mut commas) = (0, 0, 0_usize);
    // One pass over the chunk finds every comma and every line's end (a search per line
    // and per field was 8 % of `solve`); the chunk's end ends its last line.
    let stops = memchr::memchr2_iter(b',', b'\n', bytes).chain(std::iter::once(bytes.len()));
    for stop in stops {
        if stop < bytes.len() && bytes[stop] == b',' {
            commas += 1;
            if fields.len() < width {
                fields.push(&bytes[field_start..stop]);
            }
            field_start = stop + 1;
            continue;
        }
        if start >= bytes.len() {
            break; // the chunk ended with its last line's end
        }
        let record = &bytes[start..stop];
        let next = (stop + 1).min(bytes.len());
        let this_line = line;
        line += 1;
        let record_commas = commas;
        let last_field = &bytes[field_start..stop];
        (start, field_start, commas) = (next, next, 0);
        if record.is_empty() {
            continue; // an empty line is part of the next record's read
        }
        if read_lead + next as u64 - read_from > MAX_RECORD {
            let line = read_line;
            return Err(Fatal::Io(format!(
                "reading the input: {}",
                TooLong { line }
            )));
        }
        read_from = next as u64;
        read_line = line;
        read_lead = 0;
        if record_commas == 0 && record.trim_ascii().is_empty() {
            continue; // a blank line
        }
        if fields.len() < width {
            fields.push(last_field);
        }
        let values =
            columns.parse_fields(|i| fields.get(i).copied(), || record_commas + 1, this_line);
        fields.clear();
        row((this_line, values))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use std::fmt::Write as _;

    use super::*;

    /// What a run gave: the output's bytes, the summary or the error, and the messages.
    type Outcome = (String, Result<Summary, String>, Vec<(u64, String)>);

    const COLUMNS: [&str; 3] = ["a", "b", "c"];

    /// Writes each row's line and values (or its error) and fails the rows with an error.
    fn each(
        (line, values): Row<3>,
        out: &mut RowWriter<&mut Vec<u8>>,
    ) -> io::Result<Option<String>> {
        out.integer(line)?;
        match values {
            Ok(values) => {
                for x in values {
                    out.number(x)?;
                }
                out.end_row()?;
                Ok(None)
            }
            Err(message) => {
                out.text(&message)?;
                out.end_row()?;
                Ok(Some(message))
            }
        }
    }

    fn outcome(
        source: Source<&[u8]>,
        header: &ByteRecord,
        chunk_bytes: usize,
        workers: usize,
    ) -> Outcome {
        let columns = match Columns::find(header, COLUMNS) {
            Ok(columns) => columns,
            Err(message) => return (String::new(), Err(message), Vec::new()),
        };
        let plan = Plan {
            columns,
            chunk_bytes,
            messages: 5,
            workers,
        };
        let mut output = Vec::new();
        let mut messages = Vec::new();
        let result = run_with(
            source,
            &plan,
            &mut output,
            &["line", "a", "b", "c"],
            &each,
            |k, m| {
                messages.push((k, m.to_owned()));
                Ok(())
            },
        );
        let result = result.map_err(|fatal| format!("{fatal:?}"));
        (String::from_utf8(output).unwrap(), result, messages)
    }

    /// The csv crate's way, for the whole input: the way of old.
    fn by_csv(input: &[u8]) -> Outcome {
        let mut reader = table::reader(Cursor::new(Vec::new()).chain(input));
        match table::header(&mut reader) {
            Ok(header) => outcome(Source::Csv(reader), &header, CHUNK_BYTES, 1),
            Err(fatal) => (String::new(), Err(format!("{fatal:?}")), Vec::new()),
        }
    }

    /// The new way: chunks of lines while there is no quote.
    fn by_lines(input: &[u8], chunk_bytes: usize, workers: usize) -> Outcome {
        match open(input) {
            Ok((source, header)) => outcome(source, &header, chunk_bytes, workers),
            Err(fatal) => (String::new(), Err(format!("{fatal:?}")), Vec::new()),
        }
    }

    /// splitmix64, seeded.
    struct Random(u64);

    impl Random {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        }

        fn below(&mut self, n: u64) -> u64 {
            self.next() % n
        }
    }

    /// A CSV input of `rows` lines with every oddity the readers must agree on: blanks,
    /// empty and blank lines, CRLF, short and long rows, bad numbers, a BOM, a header in
    /// another order with other columns; a quote only when `quotes`.
    fn input(random: &mut Random, rows: usize, quotes: bool) -> Vec<u8> {
        let mut text = String::new();
        if random.below(4) == 0 {
            text.push('\u{feff}');
        }
        text.push_str(if random.below(2) == 0 {
            "a,b,c\n"
        } else {
            "x, c ,a,b\r\n"
        });
        for _ in 0..rows {
            match random.below(40) {
                0 => text.push('\n'),
                1 => text.push_str("  \n"),
                2 => text.push_str("\r\n"),
                3 => text.push_str("1,2\n"),
                4 => text.push_str(",,,\n"),
                5 if quotes => text.push_str("\"1\",2,3\n"),
                6 if quotes => text.push_str("1,\"2\n3\",4\n"),
                _ => {
                    let fields = 3 + random.below(3);
                    for k in 0..fields {
                        if k > 0 {
                            text.push(',');
                        }
                        match random.below(30) {
                            0 => text.push_str("oops"),
                            1 => {}
                            2 => text.push_str(" 1e-7 "),
                            3 => text.push_str("NaN"),
                            _ => {
                                let x = (random.next() >> 11) as f64 / (1_u64 << 53) as f64;
                                text.push_str(&(x * 720.0 - 360.0).to_string());
                            }
                        }
                    }
                    text.push_str(if random.below(8) == 0 { "\r\n" } else { "\n" });
                }
            }
        }
        if random.below(3) == 0 {
            text.push_str("1,2,3"); // no line end
        }
        text.into_bytes()
    }

    #[test]
    fn chunks_of_lines_read_as_the_csv_crate_reads() {
        let mut random = Random(18);
        for case in 0..60 {
            let quotes = case % 3 == 2;
            let rows = [0, 1, 50, 3000][case % 4];
            let input = input(&mut random, rows, quotes);
            let expected = by_csv(&input);
            for (chunk_bytes, workers) in [(64, 2), (1000, 3), (CHUNK_BYTES, 2)] {
                let got = by_lines(&input, chunk_bytes, workers);
                assert_eq!(
                    got,
                    expected,
                    "case {case}, {chunk_bytes}-byte chunks, input {:?}",
                    String::from_utf8_lossy(&input[..input.len().min(300)])
                );
            }
        }
    }

    #[test]
    fn rows_keep_their_order_across_chunks_and_workers() {
        // Lines of very different costs and lengths, so the workers finish out of order.
        let mut text = String::from("a,b,c\n");
        for i in 0..20_000 {
            if i % 997 == 0 {
                text.push_str("bad,1,2\n");
            } else {
                let ones = "1".repeat(i % 50 + 1);
                writeln!(text, "{i},{},{ones}", i % 7).unwrap();
            }
        }
        let (output, summary, messages) = by_lines(text.as_bytes(), 200, 4);
        let summary = summary.unwrap();
        assert_eq!(summary.rows, 20_000);
        assert_eq!(summary.failed, 21);
        assert_eq!(summary.first_failed_line, Some(2));
        assert_eq!(messages.len(), 5);
        assert_eq!(
            messages[4],
            (4, "line 3990, column a: \"bad\" is not a number".to_owned())
        );
        for (k, row) in output.lines().skip(1).enumerate() {
            let line = k + 2;
            assert!(row.starts_with(&format!("{line},")), "row {k}: {row}");
            if k % 997 != 0 {
                assert!(row.starts_with(&format!("{line},{k}.0,")), "row {k}: {row}");
            }
        }
        assert_eq!(by_csv(text.as_bytes()), by_lines(text.as_bytes(), 200, 4));
    }

    #[test]
    fn a_long_record_stops_the_stream_at_its_line_either_way() {
        let mut random = Random(7);
        for (lines, long) in [(10, 70_000), (3000, 66_000), (3000, 65_530), (500, 200_000)] {
            let mut input = input(&mut random, lines, false);
            input.extend_from_slice(b"\n1,2,");
            input.extend(std::iter::repeat_n(b'1', long));
            input.extend_from_slice(b"\n4,5,6\n");
            let expected = by_csv(&input);
            for chunk_bytes in [1000, CHUNK_BYTES] {
                assert_eq!(
                    by_lines(&input, chunk_bytes, 2),
                    expected,
                    "{lines}, {long}"
                );
            }
        }
        // Empty lines count into the next record's length.
        let mut input = b"a,b,c\n1,2,3\n".to_vec();
        input.extend(std::iter::repeat_n(b'\n', 70_000));
        input.extend_from_slice(b"4,5,6\n");
        assert!(
            by_csv(&input)
                .1
                .unwrap_err()
                .contains("line 3: a record longer")
        );
        for chunk_bytes in [1000, CHUNK_BYTES] {
            assert_eq!(by_lines(&input, chunk_bytes, 2), by_csv(&input));
        }
    }
}
