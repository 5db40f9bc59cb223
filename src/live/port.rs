//! Where a live stream's bytes come from: a [`Port`] is polled once a frame for what arrived
//! since — bytes in chunks of any size, and its opening and closing. The line protocol's parser
//! (`fluxgate_review::line_protocol`) turns the bytes into readings; every source (the
//! browser's Web Serial, a serial device or stdin on the desktop, the simulated board, a
//! replay) is a `Port`, so all of them run the same pipeline.

/// The slowest baud rate offered.
pub const BAUD_MIN: u32 = 9600;
/// The fastest baud rate offered.
pub const BAUD_MAX: u32 = 2_000_000;
/// The baud rate of PJRC MotionCal's sketches, and the one offered first.
pub const BAUD_DEFAULT: u32 = 115_200;

/// What a port reports when polled.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PortEvent {
    /// The port is open and streaming; `name` is how the user knows it (a device path, the
    /// browser's port, "simulated board", a recording's file name).
    Opened {
        /// The port's name, as shown.
        name: String,
    },
    /// Bytes received, in order, in a chunk of any size.
    Bytes(Vec<u8>),
    /// The port closed: `None` when asked to (or a recording ended), else why (the board was
    /// unplugged, the device could not be read), in words.
    Closed {
        /// Why, when it was not asked to close.
        reason: Option<String>,
    },
}

/// A source of bytes, polled once a frame. Never blocks: a port that reads a device does so
/// elsewhere (a thread, the browser's stream reader) and hands over what arrived.
pub trait Port {
    /// What arrived since the last poll, in order; at most `max_bytes` of bytes (the rest stay
    /// for the next poll, or, where the port cannot hold them, are dropped and counted in
    /// [`Port::dropped_bytes`]).
    fn poll(&mut self, max_bytes: usize) -> Vec<PortEvent>;
    /// Bytes this port had to drop because they came faster than they were polled.
    fn dropped_bytes(&self) -> u64 {
        0
    }
    /// Asks the port to close; a later poll reports [`PortEvent::Closed`] with no reason.
    fn close(&mut self);
}
