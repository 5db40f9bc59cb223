//! The desktop's serial port: a device (`/dev/ttyACM0`, a FIFO, a file) or standard input,
//! named on the command line (`fluxgate-lab --serial PATH --baud N`, `-` for stdin), read by
//! a thread that hands chunks over a bounded channel; a [`DevicePort`] drains it once a
//! frame. A terminal device is put in raw mode at the baud rate asked for (termios, through
//! `rustix`); other files are read as they are. The end of the input, an unplugged board (the
//! device hangs up) and a read error close the port with the reason.
//!
//! Reading waits on `poll` for at most [`WAKE_MS`] at a time, so a closed port's thread lets
//! the device go within that time (stdin included), and *Reconnect* can open it again.

use std::fs::File;
use std::io::{self, Read};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, TryRecvError, TrySendError, sync_channel};
use std::sync::{Arc, Mutex};

use super::port::{Port, PortEvent};
use crate::i18n::tx;

/// Chunks the channel holds before a new one is dropped (each at most [`CHUNK_BYTES`]):
/// 256 KiB in all, a few seconds of a board at 2 000 000 baud.
pub const CHANNEL_CHUNKS: usize = 64;
/// The most bytes one read takes.
pub const CHUNK_BYTES: usize = 4096;
/// How long the reading thread waits for bytes before it looks whether it was closed.
pub const WAKE_MS: u16 = 100;

/// What the command line named.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Device {
    /// `-`: the lab's standard input (`cat /dev/ttyACM0 | fluxgate-lab --serial -`).
    Stdin,
    /// A device or file by its path.
    Path(PathBuf),
}

impl Device {
    /// `-` is standard input; anything else a path.
    #[must_use]
    pub fn from_arg(arg: &str) -> Self {
        if arg == "-" {
            Self::Stdin
        } else {
            Self::Path(PathBuf::from(arg))
        }
    }

    /// How the user knows it: the path, or "standard input".
    #[must_use]
    pub fn name(&self) -> String {
        match self {
            Self::Stdin => tx("standard input").to_owned(),
            Self::Path(path) => path.display().to_string(),
        }
    }
}

/// `fluxgate-lab --help`.
pub const USAGE: &str = "\
usage: fluxgate-lab [--serial PATH|- [--baud N]]

  --serial PATH  a live sensor board's serial device (/dev/ttyACM0, /dev/cu.usbmodem…,
                 COM3), read as the lab's live source (docs/line-protocol.md); `-` reads
                 standard input (cat /dev/ttyACM0 | fluxgate-lab --serial -)
  --baud N       its baud rate, 9600 to 2000000 (default 115200)";

/// What the desktop lab's command line asks for: a serial device and its baud rate
/// (`--serial PATH --baud N`, `--serial=PATH`; the baud rate defaults to
/// [`super::port::BAUD_DEFAULT`]), or nothing.
///
/// # Errors
/// What is wrong with the arguments, in a sentence; an empty one for `--help`.
pub fn from_args(args: impl IntoIterator<Item = String>) -> Result<Option<(Device, u32)>, String> {
    use super::port::{BAUD_DEFAULT, BAUD_MAX, BAUD_MIN};
    let (mut device, mut baud) = (None, None);
    let mut args = args.into_iter();
    while let Some(arg) = args.next() {
        let (flag, inline) = match arg.split_once('=') {
            Some((flag, value)) if flag.starts_with("--") => {
                (flag.to_owned(), Some(value.to_owned()))
            }
            _ => (arg.clone(), None),
        };
        let mut value = || {
            inline
                .clone()
                .or_else(|| args.next())
                .ok_or_else(|| format!("{flag} needs a value"))
        };
        match flag.as_str() {
            "--serial" => device = Some(Device::from_arg(&value()?)),
            "--baud" => {
                let text = value()?;
                let n = text
                    .trim()
                    .parse::<u32>()
                    .ok()
                    .filter(|n| (BAUD_MIN..=BAUD_MAX).contains(n))
                    .ok_or_else(|| {
                        format!("--baud: `{text}` is not a baud rate from {BAUD_MIN} to {BAUD_MAX}")
                    })?;
                baud = Some(n);
            }
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument `{other}`")),
        }
    }
    match (device, baud) {
        (Some(device), baud) => Ok(Some((device, baud.unwrap_or(BAUD_DEFAULT)))),
        (None, Some(_)) => Err("--baud goes with --serial".to_owned()),
        (None, None) => Ok(None),
    }
}

static CHOSEN: Mutex<Option<Device>> = Mutex::new(None);

/// Names the device that *Connect a sensor…* opens ([`super::serial::open_serial`]): what
/// `--serial` said.
pub fn choose(device: Device) {
    if let Ok(mut chosen) = CHOSEN.lock() {
        *chosen = Some(device);
    }
}

/// The device named by [`choose`], if any.
#[must_use]
pub fn chosen() -> Option<Device> {
    CHOSEN.lock().ok().and_then(|c| c.clone())
}

/// What the reading thread sends.
enum Message {
    Opened(String),
    Bytes(Vec<u8>),
    Ended(String),
}

/// A device or stdin read by a thread; polled once a frame.
pub struct DevicePort {
    receiver: Receiver<Message>,
    /// Bytes received but not yet handed out (a chunk larger than a poll's `max_bytes`).
    leftover: Vec<u8>,
    /// Why the port closed, received but not yet reported (bytes before it go first).
    #[allow(clippy::option_option)] // outer: whether it closed; inner: as `PortEvent::Closed`
    ended: Option<Option<String>>,
    /// Whether `Closed` has been reported: nothing follows it.
    finished: bool,
    dropped: Arc<AtomicU64>,
    stop: Arc<AtomicBool>,
}

/// Opens `device` at `baud` (a terminal device; ignored for other files and stdin): the
/// opening and the reading happen on a thread, so this never blocks (a FIFO waits for its
/// writer, a tty may wait for its carrier); the port reports `Opened`, then the bytes, and
/// closes with the reason when the input ends or fails.
#[must_use]
pub fn open(device: &Device, baud: u32) -> DevicePort {
    let (sender, receiver) = sync_channel(CHANNEL_CHUNKS);
    let dropped = Arc::new(AtomicU64::new(0));
    let stop = Arc::new(AtomicBool::new(false));
    let feed = Feed {
        sender,
        dropped: Arc::clone(&dropped),
        stop: Arc::clone(&stop),
    };
    let device = device.clone();
    let spawned = std::thread::Builder::new()
        .name("fluxgate serial".to_owned())
        .spawn(move || read_device(&device, baud, &feed));
    let ended = spawned.err().map(|e| Some(format!("{e}")));
    DevicePort {
        receiver,
        leftover: Vec::new(),
        ended,
        finished: false,
        dropped,
        stop,
    }
}

impl Port for DevicePort {
    fn poll(&mut self, max_bytes: usize) -> Vec<PortEvent> {
        let mut events = Vec::new();
        if self.finished {
            return events;
        }
        let mut bytes: Vec<u8> = take_front(&mut self.leftover, max_bytes);
        while bytes.len() < max_bytes && self.ended.is_none() {
            match self.receiver.try_recv() {
                Ok(Message::Opened(name)) => {
                    if !bytes.is_empty() {
                        events.push(PortEvent::Bytes(std::mem::take(&mut bytes)));
                    }
                    events.push(PortEvent::Opened { name });
                }
                Ok(Message::Bytes(mut chunk)) => {
                    let room = max_bytes - bytes.len();
                    if chunk.len() > room {
                        self.leftover = chunk.split_off(room);
                    }
                    bytes.append(&mut chunk);
                }
                Ok(Message::Ended(why)) => self.ended = Some(Some(why)),
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => {
                    self.ended = Some(Some(tx("The serial port's reader stopped.").to_owned()));
                }
            }
        }
        if !bytes.is_empty() {
            events.push(PortEvent::Bytes(bytes));
        }
        if self.leftover.is_empty()
            && let Some(reason) = self.ended.take()
        {
            events.push(PortEvent::Closed { reason });
            self.finish();
        }
        events
    }

    fn dropped_bytes(&self) -> u64 {
        self.dropped.load(Ordering::Relaxed)
    }

    fn close(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if !self.finished {
            self.leftover.clear();
            self.ended = Some(None);
        }
    }
}

impl DevicePort {
    fn finish(&mut self) {
        self.finished = true;
        self.stop.store(true, Ordering::Relaxed);
    }
}

impl Drop for DevicePort {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}

/// The first `n` bytes of `bytes`, taken out of it.
fn take_front(bytes: &mut Vec<u8>, n: usize) -> Vec<u8> {
    if bytes.len() <= n {
        std::mem::take(bytes)
    } else {
        let rest = bytes.split_off(n);
        std::mem::replace(bytes, rest)
    }
}

/// The reading thread's end of the channel.
struct Feed {
    sender: SyncSender<Message>,
    dropped: Arc<AtomicU64>,
    stop: Arc<AtomicBool>,
}

impl Feed {
    fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    /// Hands a chunk over, or drops and counts it when the channel is full. False when the
    /// port is gone.
    fn bytes(&self, chunk: &[u8]) -> bool {
        match self.sender.try_send(Message::Bytes(chunk.to_vec())) {
            Ok(()) => true,
            Err(TrySendError::Full(_)) => {
                self.dropped
                    .fetch_add(chunk.len() as u64, Ordering::Relaxed);
                true
            }
            Err(TrySendError::Disconnected(_)) => false,
        }
    }
}

/// The thread: opens the device, then reads until the input ends, fails or the port closes.
fn read_device(device: &Device, baud: u32, feed: &Feed) {
    let name = device.name();
    let ended = match device {
        Device::Stdin => match stdin() {
            Ok(stdin) => {
                let _ = feed.sender.send(Message::Opened(name));
                pump(stdin, false, feed)
            }
            Err(e) => Some(format!("{e}")),
        },
        Device::Path(path) => match open_path(path, baud) {
            Ok((file, is_tty)) => {
                let _ = feed.sender.send(Message::Opened(name));
                pump(file, is_tty, feed)
            }
            Err(why) => Some(why),
        },
    };
    if let Some(why) = ended
        && !feed.stopped()
    {
        let _ = feed.sender.send(Message::Ended(why));
    }
}

/// Standard input, read straight from its descriptor (a copy of it): no buffer of its own
/// that `poll` would not see.
#[cfg(unix)]
fn stdin() -> io::Result<File> {
    use std::os::fd::AsFd as _;
    Ok(File::from(io::stdin().as_fd().try_clone_to_owned()?))
}

#[cfg(not(unix))]
fn stdin() -> io::Result<io::Stdin> {
    Ok(io::stdin())
}

/// Opens `path` for reading without waiting for a carrier and without making it the lab's
/// controlling terminal; a terminal device goes raw at `baud`. Also says whether it is one.
#[cfg(unix)]
fn open_path(path: &Path, baud: u32) -> Result<(File, bool), String> {
    use rustix::fs::{Mode, OFlags};
    let flags = OFlags::RDONLY | OFlags::NOCTTY | OFlags::NONBLOCK | OFlags::CLOEXEC;
    let fd = rustix::fs::open(path, flags, Mode::empty())
        .map_err(|e| format!("{}: {}", path.display(), io::Error::from(e)))?;
    let is_tty = rustix::termios::isatty(&fd);
    if is_tty {
        raw_at(&fd, baud).map_err(|e| format!("{}: {}", path.display(), io::Error::from(e)))?;
    }
    Ok((File::from(fd), is_tty))
}

/// Raw mode (no echo, no line editing, no CR/LF translation: the bytes as sent), 8N1, the
/// receiver on, modem lines ignored, at `baud` (any rate where the system takes one); what
/// was waiting in the input before is discarded.
#[cfg(unix)]
fn raw_at(fd: &std::os::fd::OwnedFd, baud: u32) -> rustix::io::Result<()> {
    use rustix::termios::{ControlModes, OptionalActions, QueueSelector};
    let mut termios = rustix::termios::tcgetattr(fd)?;
    termios.make_raw();
    termios.control_modes |= ControlModes::CLOCAL | ControlModes::CREAD;
    termios.control_modes -= ControlModes::CSTOPB | ControlModes::PARENB;
    termios.set_speed(baud)?;
    rustix::termios::tcsetattr(fd, OptionalActions::Now, &termios)?;
    rustix::termios::tcflush(fd, QueueSelector::IFlush)
}

#[cfg(not(unix))]
fn open_path(path: &Path, _baud: u32) -> Result<(File, bool), String> {
    // The port's own settings (its baud rate included) stay as the system has them.
    File::open(path)
        .map(|file| (file, false))
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// Whether `source` has bytes (or its end) to read, waiting at most [`WAKE_MS`].
#[cfg(unix)]
fn wait_readable(source: &impl std::os::fd::AsFd) -> io::Result<bool> {
    use rustix::event::{PollFd, PollFlags, Timespec};
    let mut fds = [PollFd::new(source, PollFlags::IN)];
    let timeout = Timespec {
        tv_sec: 0,
        tv_nsec: i64::from(WAKE_MS) * 1_000_000,
    };
    match rustix::event::poll(&mut fds, Some(&timeout)) {
        Ok(n) => Ok(n > 0),
        Err(rustix::io::Errno::INTR) => Ok(false),
        Err(e) => Err(e.into()),
    }
}

#[cfg(not(unix))]
fn wait_readable<T>(_source: &T) -> io::Result<bool> {
    Ok(true) // a blocking read: the thread lets go at the next chunk after a close
}

#[cfg(unix)]
trait Source: Read + std::os::fd::AsFd {}
#[cfg(unix)]
impl<T: Read + std::os::fd::AsFd> Source for T {}
#[cfg(not(unix))]
trait Source: Read {}
#[cfg(not(unix))]
impl<T: Read> Source for T {}

/// Reads `source` into the feed until it ends or fails (the reason) or the port is closed
/// (`None`).
fn pump(mut source: impl Source, is_tty: bool, feed: &Feed) -> Option<String> {
    let mut buffer = vec![0u8; CHUNK_BYTES];
    loop {
        if feed.stopped() {
            return None;
        }
        match wait_readable(&source) {
            Ok(false) => continue,
            Ok(true) => {}
            Err(e) => return Some(format!("{e}")),
        }
        if feed.stopped() {
            return None;
        }
        match source.read(&mut buffer) {
            Ok(0) if is_tty => {
                return Some(tx("The board was unplugged, or the device hung up.").to_owned());
            }
            Ok(0) => return Some(tx("The input ended.").to_owned()),
            Ok(n) => {
                if !feed.bytes(&buffer[..n]) {
                    return None;
                }
            }
            Err(e)
                if matches!(
                    e.kind(),
                    io::ErrorKind::WouldBlock | io::ErrorKind::Interrupted
                ) => {}
            // A terminal whose other end is gone (a USB board unplugged, a pty's master closed).
            Err(e) if is_tty && e.raw_os_error() == Some(5) => {
                return Some(tx("The board was unplugged, or the device hung up.").to_owned());
            }
            Err(e) => return Some(format!("{e}")),
        }
    }
}
