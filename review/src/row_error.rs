//! Why a data row of a CSV input gives no numbers, worded once for every reader of one: the
//! `fluxgate` commands (`solve`, `qc`, `field`, `calibrate`, …) and the lab's Survey tab, whose
//! table is documented as "as `fluxgate qc` prints it" and must say it in the same words.

use std::fmt;

use crate::delimiter::{DecimalMark, Misread, Numbers};
use crate::shown;

/// Why a row cannot be used: the line it starts on, and what is wrong with it. Kept (not
/// only its words) so that a reader can say it in another language; [`Display`](fmt::Display)
/// is the English every reader prints.
///
/// ```
/// use fluxgate_review::row_error::RowError;
/// let why = RowError::of_field(7, "gz", Some(b" abc "), || 6);
/// assert_eq!(why.to_string(), r#"line 7, column gz: "abc" is not a number"#);
/// assert_eq!(
///     RowError::of_field(3, "Fx", None, || 1).to_string(),
///     "line 3, column Fx: missing (the row has 1 field, the header more)"
/// );
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RowError {
    /// A quoted field of the row holds line breaks (a `"` left open swallows the lines after
    /// it; numbers need no quotes).
    RunsOverLines {
        /// The line the row starts on.
        line: u64,
        /// How many line breaks its quoted fields hold (at least one).
        breaks: u64,
    },
    /// The row ends before the column.
    Missing {
        /// The line the row starts on.
        line: u64,
        /// The column's name, as the header has it.
        column: String,
        /// How many fields the row has.
        fields: usize,
    },
    /// The column's field is blank.
    Empty {
        /// The line the row starts on.
        line: u64,
        /// The column's name.
        column: String,
    },
    /// The column's field holds something other than a number.
    NotANumber {
        /// The line the row starts on.
        line: u64,
        /// The column's name.
        column: String,
        /// The field without its ASCII blanks, as text (bytes that are not UTF-8 as `�`), cut
        /// to its first [`shown::MAX_CHARS`] characters and `…`.
        field: String,
    },
    /// The column's field has the other decimal mark than the file's numbers before it
    /// ([`crate::delimiter::Numbers`]).
    OtherDecimalMark {
        /// The line the row starts on.
        line: u64,
        /// The column's name.
        column: String,
        /// The field, as [`RowError::NotANumber`] keeps it.
        field: String,
        /// The mark the file's numbers have.
        file: DecimalMark,
    },
    /// The column's field is a number, but not a finite one (`NaN`, `inf`, `1e400`): no
    /// reading is.
    NotFinite {
        /// The line the row starts on.
        line: u64,
        /// The column's name.
        column: String,
        /// The field without its ASCII blanks, as [`RowError::NotANumber`] keeps it.
        field: String,
    },
}

impl RowError {
    /// The next number of a file read through `numbers` (its separator, its decimal mark),
    /// from the field of `column`, or why there is none: as [`RowError::number`], and
    /// [`OtherDecimalMark`](Self::OtherDecimalMark).
    ///
    /// # Errors
    /// The [`RowError`], naming the line and the column.
    pub fn number_of(
        line: u64,
        column: &str,
        field: Option<&[u8]>,
        fields: impl FnOnce() -> usize,
        numbers: &mut Numbers,
    ) -> Result<f64, Self> {
        let mut other = None;
        let read = Self::number(line, column, field, fields, |f| match numbers.read(f) {
            Ok(x) => Some(x),
            Err(Misread::OtherMark(file)) => {
                other = Some(file);
                None
            }
            Err(Misread::NotANumber) => None,
        });
        match (read, other) {
            (Err(_), Some(file)) => Err(Self::OtherDecimalMark {
                line,
                column: column.to_owned(),
                field: shown_field(field.unwrap_or_default()),
                file,
            }),
            (read, _) => read,
        }
    }

    /// The number `parse` reads from the field of `column`, or why there is none: as
    /// [`RowError::of_field`], and [`NotFinite`](Self::NotFinite) for a `NaN` or an infinity.
    ///
    /// ```
    /// use fluxgate_review::row_error::RowError;
    /// let parse = |f: &[u8]| std::str::from_utf8(f).ok()?.trim().parse().ok();
    /// assert_eq!(RowError::number(2, "Bx", Some(b" 1.5"), || 6, parse), Ok(1.5));
    /// let why = RowError::number(2, "Bx", Some(b"NaN"), || 6, parse).unwrap_err();
    /// assert_eq!(why.to_string(), r#"line 2, column Bx: "NaN" is not a finite number"#);
    /// ```
    ///
    /// # Errors
    /// The [`RowError`], naming the line and the column.
    pub fn number(
        line: u64,
        column: &str,
        field: Option<&[u8]>,
        fields: impl FnOnce() -> usize,
        parse: impl FnOnce(&[u8]) -> Option<f64>,
    ) -> Result<f64, Self> {
        match field.and_then(parse) {
            Some(x) if x.is_finite() => Ok(x),
            Some(_) => Err(Self::NotFinite {
                line,
                column: column.to_owned(),
                field: shown_field(field.unwrap_or_default()),
            }),
            None => Err(Self::of_field(line, column, field, fields)),
        }
    }

    /// Why the field of `column` gave no number: [`Missing`](Self::Missing) when there is no
    /// field (the row has `fields()` of them, asked only then), [`Empty`](Self::Empty) when it
    /// is blank, else [`NotANumber`](Self::NotANumber).
    #[must_use]
    pub fn of_field(
        line: u64,
        column: &str,
        field: Option<&[u8]>,
        fields: impl FnOnce() -> usize,
    ) -> Self {
        let column = column.to_owned();
        match field.map(<[u8]>::trim_ascii) {
            None => Self::Missing {
                line,
                column,
                fields: fields(),
            },
            Some([]) => Self::Empty { line, column },
            Some(field) => Self::NotANumber {
                line,
                column,
                field: shown::text(&String::from_utf8_lossy(field)),
            },
        }
    }

    /// The line the row starts on.
    #[must_use]
    pub const fn line(&self) -> u64 {
        match self {
            Self::RunsOverLines { line, .. }
            | Self::Missing { line, .. }
            | Self::Empty { line, .. }
            | Self::NotANumber { line, .. }
            | Self::OtherDecimalMark { line, .. }
            | Self::NotFinite { line, .. } => *line,
        }
    }
}

/// A field for a message: without its ASCII blanks, as text, cut short.
fn shown_field(field: &[u8]) -> String {
    shown::text(&String::from_utf8_lossy(field.trim_ascii()))
}

/// `"s"` for any count but one.
const fn plural(count: u64) -> &'static str {
    if count == 1 { "" } else { "s" }
}

impl fmt::Display for RowError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::RunsOverLines { line, breaks } => write!(
                f,
                "line {line}: a quoted field runs over {breaks} line break{} (a `\"` without its \
                 closing `\"`?); numbers need no quotes, and every row is one line",
                plural(*breaks)
            ),
            Self::Missing {
                line,
                column,
                fields,
            } => write!(
                f,
                "line {line}, column {column}: missing (the row has {fields} field{}, the header \
                 more)",
                plural(*fields as u64)
            ),
            Self::Empty { line, column } => {
                write!(f, "line {line}, column {column}: empty, expected a number")
            }
            Self::NotANumber {
                line,
                column,
                field,
            } => write!(
                f,
                "line {line}, column {column}: \"{field}\" is not a number"
            ),
            Self::NotFinite {
                line,
                column,
                field,
            } => write!(
                f,
                "line {line}, column {column}: \"{field}\" is not a finite number"
            ),
            Self::OtherDecimalMark {
                line,
                column,
                field,
                file,
            } => {
                let this = match file {
                    DecimalMark::Comma => DecimalMark::Point,
                    DecimalMark::Point => DecimalMark::Comma,
                };
                write!(
                    f,
                    "line {line}, column {column}: \"{field}\" has {}, and the file's numbers \
                     before it {} (a thousands separator?)",
                    this.name(),
                    file.name()
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::RowError;

    #[test]
    fn each_kind_in_words() {
        let runs = |breaks| RowError::RunsOverLines { line: 5, breaks }.to_string();
        assert_eq!(
            runs(1),
            "line 5: a quoted field runs over 1 line break (a `\"` without its closing `\"`?); \
             numbers need no quotes, and every row is one line"
        );
        assert!(runs(2).contains("over 2 line breaks ("), "{}", runs(2));
        let field = |f: Option<&[u8]>| RowError::of_field(4, "gy", f, || 3).to_string();
        assert_eq!(
            field(None),
            "line 4, column gy: missing (the row has 3 fields, the header more)"
        );
        assert_eq!(
            field(Some(b" \t\r")),
            "line 4, column gy: empty, expected a number"
        );
        assert_eq!(
            field(Some(b"")),
            "line 4, column gy: empty, expected a number"
        );
        assert_eq!(
            field(Some(b" 1,5 ")),
            "line 4, column gy: \"1,5\" is not a number"
        );
    }

    #[test]
    fn a_number_of_the_other_decimal_mark_is_named_with_the_files() {
        use crate::delimiter::{Delimiter, Numbers};
        let mut numbers = Numbers::new(Delimiter::Semicolon);
        let mut read = |f: &[u8]| RowError::number_of(9, "HZ", Some(f), || 8, &mut numbers);
        assert_eq!(read(b"-8,25"), Ok(-8.25));
        let why = read(b" 48.597 ").unwrap_err();
        assert_eq!(
            why.to_string(),
            "line 9, column HZ: \"48.597\" has a decimal point, and the file's numbers before it \
             a decimal comma (a thousands separator?)"
        );
        assert_eq!(why.line(), 9);
        assert!(matches!(read(b"inf"), Err(RowError::NotFinite { .. })));
        assert!(matches!(read(b"x"), Err(RowError::NotANumber { .. })));
    }

    #[test]
    fn the_field_is_cut_short_and_never_fails_on_bytes() {
        let long = "9".repeat(100);
        let why = RowError::of_field(1, "a", Some(long.as_bytes()), || 1).to_string();
        assert_eq!(
            why,
            format!("line 1, column a: \"{}…\" is not a number", &long[..40])
        );
        // A non-breaking space is not an ASCII blank: it stays, and is shown.
        let nbsp = "1.5\u{a0}";
        let why = RowError::of_field(2, "a", Some(nbsp.as_bytes()), || 1).to_string();
        assert_eq!(why, "line 2, column a: \"1.5\u{a0}\" is not a number");
        let why = RowError::of_field(2, "a", Some(b"\xff1"), || 1).to_string();
        let replaced = char::REPLACEMENT_CHARACTER;
        assert_eq!(
            why,
            format!("line 2, column a: \"{replaced}1\" is not a number")
        );
    }

    #[test]
    fn the_count_is_asked_only_when_the_field_is_missing() {
        let why = RowError::of_field(1, "a", Some(b"x"), || unreachable!("not asked"));
        assert!(matches!(why, RowError::NotANumber { .. }));
    }
}
