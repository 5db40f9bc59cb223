//! The row pipeline both commands share: a reader thread reads and parses CSV records in
//! batches, the calling thread computes and formats each row, a writer thread writes the
//! formatted bytes out.
//!
//! Reading and parsing is about half of the CPU work of `fluxgate solve`; the model and the
//! formatting the other half; the kernel's copying of the output a tenth more. On two cores,
//! running them side by side is what brings a million rows well under a second. Memory
//! stays bounded whatever the input's length: at most [`BATCHES_IN_FLIGHT`] batches of
//! [`BATCH_ROWS`] rows and [`CHUNKS_IN_FLIGHT`] (+ 2) output chunks of [`CHUNK_BYTES`] exist
//! at once. Rows keep their order: each stage is a single thread and the channels are FIFO.

use std::io::{self, Read, Write};
use std::sync::mpsc::{self, Receiver, Sender, SyncSender};

use csv::ByteRecord;

use crate::Fatal;
use crate::table::{self, Columns, RowWriter, Tally};

/// Rows per batch sent from the reader thread: large enough that the channel costs nothing
/// per row, small enough to stay in cache.
const BATCH_ROWS: usize = 1024;
/// Batches queued between the reader and the calling thread.
const BATCHES_IN_FLIGHT: usize = 4;
/// Bytes of output handed to the writer thread at a time.
const CHUNK_BYTES: usize = 1 << 16;
/// Output chunks queued for the writer thread.
const CHUNKS_IN_FLIGHT: usize = 4;

/// One data row: its line number (the header is line 1) and its values, or why they could
/// not be read.
pub type Row<const N: usize> = (u64, Result<[f64; N], String>);

/// What the reader thread sends.
enum Batch<const N: usize> {
    Rows(Vec<Row<N>>),
    Failed(Fatal),
}

/// Streams every data row of `reader` through `each`, in order, on the calling thread, with
/// the required `columns` parsed on a reader thread and `each`'s output written to `output`
/// on a writer thread. Writes `header` first. Stops at the first error.
///
/// # Errors
/// [`Fatal::Io`] (or [`Fatal::BrokenPipe`]) when reading or writing fails, or what `each`
/// returns.
pub fn run<R, W, const N: usize>(
    reader: csv::Reader<Tally<R>>,
    columns: Columns<N>,
    output: W,
    header: &[&str],
    mut each: impl FnMut(Row<N>, &mut RowWriter<Chunks>) -> Result<(), Fatal>,
) -> Result<(), Fatal>
where
    R: Read + Send,
    W: Write + Send,
{
    let (batches, batches_in) = mpsc::sync_channel(BATCHES_IN_FLIGHT);
    let (chunks_out, chunks) = mpsc::sync_channel(CHUNKS_IN_FLIGHT);
    let (free_chunks_out, free_chunks) = mpsc::channel();
    std::thread::scope(|scope| {
        scope.spawn(move || read_batches(reader, columns, &batches));
        let writer = scope.spawn(move || write_chunks(output, &chunks, &free_chunks_out));

        let mut out = RowWriter::new(Chunks {
            buffer: Vec::with_capacity(CHUNK_BYTES),
            full: chunks_out,
            free: free_chunks,
        });
        let write_failed = |e: io::Error| Fatal::io("writing the output", &e);
        let computed = (|| {
            out.text_row(header).map_err(write_failed)?;
            // Dropped on return, so the reader stops early too if this stops early.
            for batch in batches_in {
                match batch {
                    Batch::Rows(rows) => {
                        for row in rows {
                            each(row, &mut out)?;
                        }
                    }
                    Batch::Failed(fatal) => {
                        // The rows before the failure are written.
                        out.flush().map_err(write_failed)?;
                        return Err(fatal);
                    }
                }
            }
            out.flush().map_err(write_failed)
        })();
        drop(out); // closes the chunk channel: the writer writes what it has and returns
        let written = writer
            .join()
            .unwrap_or_else(|_| Err(io::Error::other("the output thread panicked")));
        // A failed write is the cause of any failed hand-over: report it first.
        written.map_err(write_failed)?;
        computed
    })
}

fn read_batches<R: Read, const N: usize>(
    mut reader: csv::Reader<Tally<R>>,
    columns: Columns<N>,
    sender: &SyncSender<Batch<N>>,
) {
    let mut record = ByteRecord::new();
    loop {
        let mut rows = Vec::with_capacity(BATCH_ROWS);
        let mut failure = None;
        while rows.len() < BATCH_ROWS {
            match table::next_record(&mut reader, &mut record) {
                Ok(Some(place)) => {
                    let values = columns
                        .parse(&record, place.line)
                        .and_then(|v| place.check().map(|()| v));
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

fn write_chunks<W: Write>(
    mut output: W,
    chunks: &Receiver<Vec<u8>>,
    free: &Sender<Vec<u8>>,
) -> io::Result<()> {
    for mut chunk in chunks {
        output.write_all(&chunk)?;
        chunk.clear();
        let _ = free.send(chunk); // for reuse; the other side may be gone already
    }
    output.flush()
}

/// The calling thread's side of the output: a buffer that is handed to the writer thread
/// whenever it holds [`CHUNK_BYTES`], and on `flush`.
pub struct Chunks {
    buffer: Vec<u8>,
    full: SyncSender<Vec<u8>>,
    free: Receiver<Vec<u8>>,
}

impl Chunks {
    fn hand_over(&mut self) -> io::Result<()> {
        let next = self
            .free
            .try_recv()
            .unwrap_or_else(|_| Vec::with_capacity(CHUNK_BYTES));
        let full = std::mem::replace(&mut self.buffer, next);
        self.full
            .send(full)
            .map_err(|_| io::Error::new(io::ErrorKind::BrokenPipe, "the output thread stopped"))
    }
}

impl Write for Chunks {
    fn write(&mut self, data: &[u8]) -> io::Result<usize> {
        self.write_all(data)?;
        Ok(data.len())
    }

    fn write_all(&mut self, data: &[u8]) -> io::Result<()> {
        self.buffer.extend_from_slice(data);
        if self.buffer.len() >= CHUNK_BYTES {
            self.hand_over()?;
        }
        Ok(())
    }

    /// Hands what is buffered to the writer thread (which flushes the real output at the end).
    fn flush(&mut self) -> io::Result<()> {
        if self.buffer.is_empty() {
            Ok(())
        } else {
            self.hand_over()
        }
    }
}
