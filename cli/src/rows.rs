//! The input side of both commands: a reader thread that reads and parses CSV records in
//! batches while the calling thread computes and writes.
//!
//! Reading and parsing is about half of the work of `fluxgate solve`; the model and the
//! output the other half. On two cores, running them side by side is what brings a million
//! rows under a second. Memory stays bounded: at most [`BATCHES_IN_FLIGHT`] batches of
//! [`BATCH_ROWS`] rows exist at once, whatever the input's length.

use std::io::Read;
use std::sync::mpsc;

use csv::ByteRecord;

use crate::Fatal;
use crate::table::{self, Columns};

/// Rows per batch sent from the reader thread: large enough that the channel costs nothing
/// per row, small enough to stay in cache.
const BATCH_ROWS: usize = 1024;
/// Batches queued between the threads before the reader waits.
const BATCHES_IN_FLIGHT: usize = 4;

/// One data row: its line number (the header is line 1) and its values, or why they could
/// not be read.
pub type Row<const N: usize> = (u64, Result<[f64; N], String>);

/// What the reader thread sends.
enum Batch<const N: usize> {
    Rows(Vec<Row<N>>),
    Failed(Fatal),
}

/// Calls `each` on every data row of `reader`, in order, on the calling thread, while a
/// second thread reads and parses ahead. Stops at the first error `each` returns.
///
/// # Errors
/// [`Fatal::Io`] when reading fails, or what `each` returns.
pub fn for_each<R, const N: usize>(
    reader: csv::Reader<R>,
    columns: Columns<N>,
    mut each: impl FnMut(Row<N>) -> Result<(), Fatal>,
) -> Result<(), Fatal>
where
    R: Read + Send,
{
    let (sender, receiver) = mpsc::sync_channel(BATCHES_IN_FLIGHT);
    std::thread::scope(|scope| {
        scope.spawn(move || read_batches(reader, columns, &sender));
        // The reader stops when this receiver is dropped (on an early return) or at the end.
        for batch in receiver {
            match batch {
                Batch::Rows(rows) => rows.into_iter().try_for_each(&mut each)?,
                Batch::Failed(fatal) => return Err(fatal),
            }
        }
        Ok(())
    })
}

fn read_batches<R: Read, const N: usize>(
    mut reader: csv::Reader<R>,
    columns: Columns<N>,
    sender: &mpsc::SyncSender<Batch<N>>,
) {
    let mut record = ByteRecord::new();
    loop {
        let mut rows = Vec::with_capacity(BATCH_ROWS);
        let mut failure = None;
        while rows.len() < BATCH_ROWS {
            match reader.read_byte_record(&mut record) {
                Ok(true) => {
                    let line = table::line_of(&record);
                    rows.push((line, columns.parse(&record, line)));
                }
                Ok(false) => break,
                Err(e) => {
                    failure = Some(Fatal::csv("reading the input", &e));
                    break;
                }
            }
        }
        let last = rows.len() < BATCH_ROWS;
        if !rows.is_empty() && sender.send(Batch::Rows(rows)).is_err() {
            return; // the consumer stopped
        }
        if let Some(fatal) = failure {
            let _ = sender.send(Batch::Failed(fatal));
            return;
        }
        if last {
            return;
        }
    }
}
