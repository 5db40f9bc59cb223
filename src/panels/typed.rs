//! What a person types into a number field (a slider's or a drag value's text): a direction
//! that goes round is wrapped (α = 400° is 40°), a number outside the field's range is
//! clamped, text that is not a number is refused — and each is said in a note just under the
//! field, for a few seconds, so that nothing is changed silently. The note floats, so nothing
//! else moves.

use std::cell::Cell;

use eframe::egui::{self, Color32, RichText};

use crate::i18n::Lang;

/// How long a note stays under its field, seconds.
pub const NOTE_FOR_S: f64 = 6.0;

/// What became of a typed value that was not taken as typed.
#[derive(Clone, Debug, PartialEq)]
pub enum Typed {
    /// Not a number: refused, the value kept.
    NotANumber(String),
    /// Outside the range: set to its nearest end.
    Clamped {
        /// What was typed.
        typed: f64,
        /// What the field took.
        to: f64,
    },
    /// A direction past a full turn: the same direction within the range.
    Wrapped {
        /// What was typed.
        typed: f64,
        /// What the field took.
        to: f64,
    },
}

impl Typed {
    /// The note in `lang`; `unit` is the field's (`°`, or empty).
    #[must_use]
    pub fn said(&self, lang: Lang, unit: &str) -> String {
        match self {
            Self::NotANumber(text) => lang.fill(
                "“{}” is not a number: nothing changed",
                &[&fluxgate_review::shown::text(text)],
            ),
            Self::Clamped { typed, to } => lang.fill(
                "{}{} is outside the range: set to {}{}",
                &[&shown(*typed), &unit, &shown(*to), &unit],
            ),
            Self::Wrapped { typed, to } => lang.fill(
                "{}{} is the same direction as {}{}",
                &[&shown(*typed), &unit, &shown(*to), &unit],
            ),
        }
    }
}

/// A number as typed, without needless digits; in exponent form beyond everyday magnitudes
/// (1e308, not its 309 digits).
fn shown(x: f64) -> String {
    if x.abs() >= 1e9 {
        return fluxgate_review::shown::number(x);
    }
    let text = format!("{x:.6}");
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// Reads `text` for a field of `lo..=hi` (`wraps`: a direction, `hi` the same as `lo`),
/// allowing the unit after the number (`30°`): the value to take, and what became of it
/// when it was not taken as typed.
#[must_use]
pub fn read(text: &str, lo: f64, hi: f64, wraps: bool, unit: &str) -> (Option<f64>, Option<Typed>) {
    let trimmed = text.trim();
    let number = trimmed
        .strip_suffix(unit.trim())
        .filter(|_| !unit.trim().is_empty())
        .unwrap_or(trimmed)
        .trim()
        .replace(',', ".");
    let Some(typed) = number.parse::<f64>().ok().filter(|x| x.is_finite()) else {
        return (None, Some(Typed::NotANumber(text.trim().to_owned())));
    };
    let inside = if wraps {
        (lo..hi).contains(&typed)
    } else {
        (lo..=hi).contains(&typed)
    };
    if inside {
        return (Some(typed), None);
    }
    if wraps {
        let to = lo + (typed - lo).rem_euclid(hi - lo);
        return (Some(to), Some(Typed::Wrapped { typed, to }));
    }
    let to = typed.clamp(lo, hi);
    (Some(to), Some(Typed::Clamped { typed, to }))
}

/// A parser for a field's `custom_parser` that keeps what became of the value in `outcome`.
pub fn parser<'a>(
    outcome: &'a Cell<Option<Typed>>,
    lo: f64,
    hi: f64,
    wraps: bool,
    unit: &'a str,
) -> impl Fn(&str) -> Option<f64> + 'a {
    move |text| {
        let (value, typed) = read(text, lo, hi, wraps, unit);
        outcome.set(typed);
        value
    }
}

/// A number field for `value` within `range`, dragged at `speed`: a typed value outside the
/// range is clamped and text refused, each said in a note under the field ([`note`]).
pub fn drag<N: egui::emath::Numeric>(
    ui: &mut egui::Ui,
    value: &mut N,
    range: std::ops::RangeInclusive<N>,
    speed: f64,
    unit: &'static str,
) -> egui::Response {
    drag_field(ui, value, range, Outside::Clamp, unit, |d| d.speed(speed))
}

/// What a number field does with a typed value outside its range.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outside {
    /// Sets it to the nearest end of the range.
    Clamp,
    /// A direction: takes the same direction in the full turn from the range's start (a
    /// longitude of 200° is -160° in a range from -180°).
    Wrap,
}

/// A number field for `value` within `range`, `outside` saying what becomes of a typed value
/// outside it; `style` sets the field's speed, decimals and so on. What was not taken as
/// typed (wrapped, clamped, or text refused) is said in a note under the field ([`note`]).
pub fn drag_field<N: egui::emath::Numeric>(
    ui: &mut egui::Ui,
    value: &mut N,
    range: std::ops::RangeInclusive<N>,
    outside: Outside,
    unit: &'static str,
    style: impl FnOnce(egui::DragValue<'_>) -> egui::DragValue<'_>,
) -> egui::Response {
    let outcome = Cell::new(None);
    let (lo, hi) = (range.start().to_f64(), range.end().to_f64());
    let parse = |text: &str| {
        let (mut value, mut typed) = read(text, lo, hi, false, unit);
        if let (Outside::Wrap, Some(Typed::Clamped { typed: t, .. })) = (outside, &typed) {
            let to = lo + (t - lo).rem_euclid(360.0);
            (value, typed) = (Some(to), Some(Typed::Wrapped { typed: *t, to }));
        }
        outcome.set(typed);
        value
    };
    let field = egui::DragValue::new(value).range(range).suffix(unit);
    let response = ui.add(style(field).custom_parser(parse));
    note(ui, &response, outcome.take(), unit);
    response
}

/// Where the notes are kept between frames (egui's memory): each field's note, where it
/// goes, and since when.
fn notes_id() -> egui::Id {
    egui::Id::unique("typed notes")
}

/// A note under a field.
#[derive(Clone, Debug)]
struct Note {
    field: egui::Id,
    at: egui::Pos2,
    typed: Typed,
    unit: &'static str,
    since: f64,
}

/// After the field `response` was drawn: keeps a new note (from its parser's `outcome`), and
/// where the field's note goes now. The notes are drawn by [`show`], over everything.
pub fn note(ui: &egui::Ui, response: &egui::Response, outcome: Option<Typed>, unit: &'static str) {
    let now = ui.input(|i| i.time);
    let at = response.rect.left_bottom() + egui::vec2(0.0, 2.0);
    ui.data_mut(|d| {
        let notes = d.get_temp_mut_or_default::<Vec<Note>>(notes_id());
        if let Some(typed) = outcome {
            // One note at a time: two at once (α's, then θ's just under it) lay over each
            // other.
            notes.clear();
            notes.push(Note {
                field: response.id,
                at,
                typed,
                unit,
                since: now,
            });
        } else if let Some(n) = notes.iter_mut().find(|n| n.field == response.id) {
            n.at = at; // the field may have moved (a scroll)
        }
    });
}

/// Shows every note younger than [`NOTE_FOR_S`] just under its field, in `lang`, over
/// everything (so that nothing moves); forgets the older ones.
pub fn show(ctx: &egui::Context, lang: Lang) {
    let now = ctx.input(|i| i.time);
    let notes = ctx.data_mut(|d| {
        let notes = d.get_temp_mut_or_default::<Vec<Note>>(notes_id());
        notes.retain(|n| now - n.since <= NOTE_FOR_S);
        notes.clone()
    });
    for note in notes {
        let left = NOTE_FOR_S - (now - note.since);
        #[allow(clippy::cast_possible_truncation)] // seconds
        ctx.request_repaint_after(std::time::Duration::from_secs_f32(left.max(0.05) as f32));
        egui::Area::new(note.field.with("typed note"))
            .order(egui::Order::Foreground)
            .fixed_pos(note.at)
            .interactable(false) // the pointer reaches the field under it
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.set_max_width(320.0);
                    let text = note.typed.said(lang, note.unit);
                    ui.label(RichText::new(text).color(Color32::from_rgb(0xE6, 0x9F, 0x00)));
                });
            });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::float_cmp)] // the values are taken exactly as typed
    fn a_typed_value_is_taken_wrapped_clamped_or_refused_and_said() {
        assert_eq!(read("40", 0.0, 360.0, true, "°"), (Some(40.0), None));
        assert_eq!(read(" 40° ", 0.0, 360.0, true, "°"), (Some(40.0), None));
        assert_eq!(
            read("400", 0.0, 360.0, true, "°"),
            (
                Some(40.0),
                Some(Typed::Wrapped {
                    typed: 400.0,
                    to: 40.0
                })
            )
        );
        assert_eq!(
            read("-30", 0.0, 360.0, true, "°"),
            (
                Some(330.0),
                Some(Typed::Wrapped {
                    typed: -30.0,
                    to: 330.0
                })
            )
        );
        assert_eq!(
            read("360", 0.0, 360.0, true, "°"),
            (
                Some(0.0),
                Some(Typed::Wrapped {
                    typed: 360.0,
                    to: 0.0
                })
            )
        );
        assert_eq!(read("180", 0.0, 180.0, false, "°"), (Some(180.0), None));
        assert_eq!(
            read("-20", 0.0, 180.0, false, "°"),
            (
                Some(0.0),
                Some(Typed::Clamped {
                    typed: -20.0,
                    to: 0.0
                })
            )
        );
        assert_eq!(
            read("abc", 0.0, 180.0, false, "°"),
            (None, Some(Typed::NotANumber("abc".into())))
        );
        assert_eq!(read("inf", 0.0, 1.0, false, "").0, None);
        assert_eq!(
            read("0,5", 0.0, 1.0, false, "").0,
            Some(0.5),
            "a decimal comma"
        );
        let said = Typed::Clamped {
            typed: -20.0,
            to: 0.0,
        }
        .said(Lang::En, "°");
        assert_eq!(said, "-20° is outside the range: set to 0°");
        // A huge number as 1e308 (the note printed its 309 digits), a long text cut.
        let (_, huge) = read("1e308", 0.0, 360.0, true, "°");
        let said = huge.unwrap().said(Lang::En, "°");
        assert!(
            said.starts_with("1e308° is the same direction as ") && said.len() < 60,
            "{said}"
        );
        let (_, long) = read(&"x".repeat(5000), 0.0, 1.0, false, "");
        assert!(long.unwrap().said(Lang::En, "").chars().count() < 80);
        assert_ne!(
            Typed::NotANumber("x".into()).said(Lang::Ru, ""),
            Typed::NotANumber("x".into()).said(Lang::En, "")
        );
    }
}
