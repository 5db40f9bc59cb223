//! *Connect a sensor…*: a serial port as a [`Port`]. In the browser, the Web Serial API
//! (Chromium browsers, in a secure context: `crate::web::serial`); on the desktop, the device
//! or standard input named on the command line (`--serial PATH --baud N`, [`super::device`]).
//!
//! The errors and the reasons a port gives for closing are English sentences with a Russian
//! entry ([`crate::i18n::tx`]), some followed by the system's or the browser's own words in
//! parentheses: show them with [`in_lang`].

use super::port::Port;
use crate::i18n::{Lang, tx};

pub use super::port::{BAUD_DEFAULT, BAUD_MAX, BAUD_MIN};

/// Opens the serial port at `baud`: in the browser, the port the user picks in the browser's
/// port picker (call it from the click on *Connect a sensor…*: the picker needs the user's
/// gesture); on the desktop, the device or stdin named on the command line. The port reports
/// [`super::port::PortEvent::Opened`] once it streams; a port picked and then refused
/// (cancelled, busy) closes with the reason.
///
/// # Errors
/// A sentence saying why no port can be opened here, offering the other sources: a baud rate
/// out of range; a browser without Web Serial; a page not in a secure context; a desktop lab
/// started without `--serial`.
pub fn open_serial(baud: u32) -> Result<Box<dyn Port>, String> {
    if !(BAUD_MIN..=BAUD_MAX).contains(&baud) {
        return Err(tx("The baud rate must be from 9600 to 2 000 000.").to_owned());
    }
    open_here(baud)
}

#[cfg(target_arch = "wasm32")]
fn open_here(baud: u32) -> Result<Box<dyn Port>, String> {
    crate::web::serial::open(baud).map(|port| Box::new(port) as Box<dyn Port>)
}

#[cfg(not(target_arch = "wasm32"))]
fn open_here(baud: u32) -> Result<Box<dyn Port>, String> {
    let Some(device) = super::device::chosen() else {
        return Err(tx(
            "No serial device was named: start the lab with `--serial PATH --baud N` (or \
             `--serial -` to read standard input), or use the simulated board or a recording.",
        )
        .to_owned());
    };
    Ok(Box::new(super::device::open(&device, baud)))
}

/// A port's error or closing reason in `lang`: its sentence translated; the system's or the
/// browser's own words after it (`sentence (words)`), and reasons that are only those words
/// (a device path and the system's error), as they are.
#[must_use]
pub fn in_lang(reason: &str, lang: Lang) -> String {
    let whole = lang.tr_str(reason);
    if lang == Lang::En || whole != reason {
        return whole.to_owned();
    }
    reason
        .match_indices(" (")
        .map(|(at, _)| at)
        .find_map(|at| {
            let head = &reason[..at];
            let said = lang.tr_str(head);
            (said != head).then(|| format!("{said}{}", &reason[at..]))
        })
        .unwrap_or_else(|| reason.to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_baud_rate_out_of_range_is_refused_by_a_sentence() {
        for baud in [0, 300, BAUD_MIN - 1, BAUD_MAX + 1] {
            let Err(why) = open_serial(baud) else {
                panic!("{baud} baud opened");
            };
            assert!(why.contains("9600 to 2 000 000"), "{why}");
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn without_a_device_on_the_command_line_the_desktop_says_how_to_name_one() {
        // This test binary's command line names none (and nothing here chooses one).
        let Err(why) = open_serial(BAUD_DEFAULT) else {
            panic!("a port opened without a device");
        };
        assert!(why.contains("`--serial PATH --baud N`"), "{why}");
        assert!(in_lang(&why, Lang::Ru).contains("`--serial PATH --baud N`"));
        assert_ne!(in_lang(&why, Lang::Ru), why);
    }

    #[test]
    fn a_reason_is_translated_and_the_browsers_own_words_kept() {
        let sentence = "The port could not be opened: is another program (an Arduino serial \
                        monitor, MotionCal) using it?";
        let said = in_lang(
            &format!("{sentence} (Failed to open serial port.)"),
            Lang::Ru,
        );
        assert_eq!(
            said,
            format!(
                "{} (Failed to open serial port.)",
                Lang::Ru.tr_str(sentence)
            )
        );
        assert_ne!(Lang::Ru.tr_str(sentence), sentence);
        let device = "/dev/ttyACM0: No such file or directory (os error 2)";
        assert_eq!(in_lang(device, Lang::Ru), device);
        assert_eq!(in_lang(device, Lang::En), device);
        assert_eq!(
            in_lang("No port was chosen.", Lang::En),
            "No port was chosen."
        );
    }
}
