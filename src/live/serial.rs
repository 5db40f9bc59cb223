//! The platform's serial port as a [`Port`]: Web Serial in the browser, a serial device (or
//! stdin) on the desktop. This is the hook *Connect a sensor…* and `set({live: 'serial'})`
//! call; its body is the platform's.

use super::port::Port;

/// Opens the platform's serial port at `baud`.
///
/// # Errors
/// Why there is no port, in a sentence the Live tab shows.
pub fn open_serial(baud: u32) -> Result<Box<dyn Port>, String> {
    let _ = baud;
    Err(
        "A serial port is not available in this build of the lab: use the simulated board \
         or replay a recording."
            .to_owned(),
    )
}
