//! How numbers are shown: never NaN, never −0, directions never 360, errors coloured.

use eframe::egui::Color32;

/// An error below 0.01°.
pub const GOOD: Color32 = Color32::from_rgb(110, 210, 110);
/// An error below 0.1°.
pub const FAIR: Color32 = Color32::from_rgb(225, 215, 90);
/// An error below 1°, or a warning.
pub const WARN: Color32 = Color32::from_rgb(240, 160, 70);
/// An error of 1° or more, or a failure.
pub const BAD: Color32 = Color32::from_rgb(250, 120, 110);

/// [`GOOD`] as drawn on a light theme.
pub const GOOD_ON_LIGHT: Color32 = Color32::from_rgb(0, 110, 0);
/// [`FAIR`] as drawn on a light theme (a dark yellow).
pub const FAIR_ON_LIGHT: Color32 = Color32::from_rgb(125, 95, 0);
/// [`WARN`] as drawn on a light theme.
pub const WARN_ON_LIGHT: Color32 = Color32::from_rgb(160, 70, 0);
/// [`BAD`] as drawn on a light theme.
pub const BAD_ON_LIGHT: Color32 = Color32::from_rgb(170, 20, 20);

/// `color` made readable on the current theme's background (see [`for_theme`]).
#[must_use]
pub fn on_theme(color: Color32, ui: &eframe::egui::Ui) -> Color32 {
    for_theme(color, ui.visuals().dark_mode)
}

/// `color` made readable on a dark (`dark_mode`) or light theme: as is on dark panels; on
/// light ones the status colours' own dark variants (each with a contrast of at least 4.5:1
/// on egui's light panels, also as seen with deuteranopia and protanopia,
/// `tests/readability.rs`), any other colour darkened.
#[must_use]
pub fn for_theme(color: Color32, dark_mode: bool) -> Color32 {
    if dark_mode {
        return color;
    }
    for (bright, dark) in [
        (GOOD, GOOD_ON_LIGHT),
        (FAIR, FAIR_ON_LIGHT),
        (WARN, WARN_ON_LIGHT),
        (BAD, BAD_ON_LIGHT),
    ] {
        if color == bright {
            return dark;
        }
    }
    let [r, g, b, a] = color.to_array();
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // within [0, 255]
    let darker = |c: u8| (f32::from(c) * 0.6) as u8;
    Color32::from_rgba_premultiplied(darker(r), darker(g), darker(b), a)
}

/// The colour of an error of `deg` degrees.
#[must_use]
pub fn error_color(deg: f64) -> Color32 {
    match deg.abs() {
        e if e < 0.01 => GOOD,
        e if e < 0.1 => FAIR,
        e if e < 1.0 => WARN,
        _ => BAD,
    }
}

/// `v` with `decimals` decimals, never `NaN` (a non-finite value shows as a dash).
#[must_use]
pub fn fixed(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        // Never "-0.000".
        fluxgate_review::shown::fixed(v, decimals)
    } else {
        "—".to_owned()
    }
}

/// A direction in `[0, 360)` with `decimals` decimals, as shown: a value that rounds up to
/// 360 (e.g. 359.99999999999994) is shown as 0, the same direction.
#[must_use]
pub fn direction(deg: f64, decimals: usize) -> String {
    let scale = 10f64.powi(i32::try_from(decimals).unwrap_or(6));
    let rounded = (deg * scale).round() / scale;
    fixed(
        if rounded >= 360.0 {
            rounded - 360.0
        } else {
            rounded
        },
        decimals,
    )
}

/// A reading with a sign and six decimals, never `NaN`.
#[must_use]
pub fn number(v: f64) -> String {
    if v.is_finite() {
        // A value that rounds to zero is +0.000000, never "-0.000000" (g_x at θ = 180°).
        let v = if (v * 1e6).round() == 0.0 { 0.0 } else { v };
        format!("{v:>+.6}")
    } else {
        "—".to_owned()
    }
}

/// An error in degrees as shown: `0` within rounding, scientific when tiny.
#[must_use]
pub fn error_text(deg: f64) -> String {
    if !deg.is_finite() {
        "—".to_owned()
    } else if deg.abs() < 1e-9 {
        "0°".to_owned()
    } else if deg.abs() < 1e-3 {
        format!("{deg:+.1e}°")
    } else {
        format!("{deg:+.3}°")
    }
}

/// A count with its thousands apart: `43 000`, `100 000`.
#[must_use]
pub fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readings_that_round_to_zero_have_no_minus() {
        assert_eq!(number(-1.2e-16), "+0.000000");
        assert_eq!(number(-0.0), "+0.000000");
        assert_eq!(number(-4e-7), "+0.000000");
        assert_eq!(number(-6e-7), "-0.000001");
        assert_eq!(number(0.5), "+0.500000");
    }

    #[test]
    fn counts_are_grouped_by_thousands() {
        assert_eq!(grouped(0), "0");
        assert_eq!(grouped(999), "999");
        assert_eq!(grouped(43_000), "43 000");
        assert_eq!(grouped(100_000), "100 000");
        assert_eq!(grouped(1_234_567), "1 234 567");
    }

    #[test]
    fn directions_never_show_a_full_turn() {
        assert_eq!(direction(359.999_999_999_999_94, 3), "0.000");
        assert_eq!(direction(359.9994, 3), "359.999");
        assert_eq!(direction(12.5, 3), "12.500");
        assert_eq!(fixed(-0.000_1, 3), "0.000");
        assert_eq!(fixed(f64::NAN, 3), "—");
    }
}
