//! Values as messages show them: short whatever they hold, so that an error about a
//! megabyte of input is not a megabyte long.

/// The most characters of a text a message quotes.
pub const MAX_CHARS: usize = 40;

/// A number for a message: as written for everyday magnitudes (`91`, `0.25`, `-3.5`), in
/// exponent form beyond them (`1e300`, `1e-300`, not three hundred digits), `NaN`, `inf`.
///
/// ```
/// use fluxgate_review::shown;
/// assert_eq!(shown::number(91.0), "91");
/// assert_eq!(shown::number(1e300), "1e300");
/// assert_eq!(shown::number(-1e-300), "-1e-300");
/// assert_eq!(shown::number(f64::NAN), "NaN");
/// ```
#[must_use]
pub fn number(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || (1e-5..1e16).contains(&magnitude) {
        format!("{x}")
    } else {
        // Debug switches to the exponent form for very large and very small magnitudes.
        format!("{x:?}")
    }
}

/// A text for a message: whole when short, else its first [`MAX_CHARS`] characters and `…`;
/// a control character is written as its escape (`\0`, `\n`, `\u{1b}`), so that a NUL or
/// a terminal's escape sequence in an input is named, not sent to the terminal.
///
/// ```
/// use fluxgate_review::shown;
/// assert_eq!(shown::text("beta1"), "beta1");
/// assert_eq!(shown::text(&"x".repeat(10_000)).chars().count(), 41);
/// assert_eq!(shown::text("a\0b\u{1b}[31m"), r"a\0b\u{1b}[31m");
/// ```
#[must_use]
pub fn text(s: &str) -> String {
    let (kept, cut) = match s.char_indices().nth(MAX_CHARS) {
        None => (s, false),
        Some((at, _)) => (&s[..at], true),
    };
    let mut out = String::with_capacity(kept.len() + 3);
    for c in kept.chars() {
        if c.is_control() {
            out.extend(c.escape_debug());
        } else {
            out.push(c);
        }
    }
    if cut {
        out.push('…');
    }
    out
}

/// `x` with `decimals` decimals, never `-0` (`-0.0001` to three decimals is `0.000`): the
/// fixed form the lab's numbers and the plots' ticks share.
///
/// ```
/// use fluxgate_review::shown;
/// assert_eq!(shown::fixed(-0.0001, 3), "0.000");
/// assert_eq!(shown::fixed(-0.5, 1), "-0.5");
/// assert_eq!(shown::fixed(2.0, 0), "2");
/// ```
#[must_use]
pub fn fixed(x: f64, decimals: usize) -> String {
    let text = format!("{x:.decimals$}");
    let unsigned = text.trim_start_matches('-');
    if unsigned.len() < text.len() && unsigned.bytes().all(|c| c == b'0' || c == b'.') {
        unsigned.to_owned()
    } else {
        text
    }
}
