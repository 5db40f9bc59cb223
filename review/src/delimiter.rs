//! The field separator of a survey file, found from its header line: `,` (CSV), `;` (what a
//! spreadsheet in a locale with a decimal comma writes, and then `1,5` is one and a half) or a
//! tab. `fluxgate qc` (and `solve`/`simulate --profile`) and the lab's Survey tab read a
//! survey file through it, so the two agree on every file.
//!
//! The rule, stated once: the header's separator is the one of `,`, `;` and tab it has most
//! of outside quotes (a tie, or none: `,`). Where it is `;` or a tab, a number may have a
//! decimal comma (`-8,269`, `1,5e-3`): a `,` cannot part fields there. A field with both a
//! `,` and a `.` is not a number then (`1,000.5`: a thousands separator is not guessed at),
//! and a file keeps to one decimal mark ([`Numbers`]).
//!
//! ```
//! use fluxgate_review::delimiter::Delimiter;
//! let semicolon = Delimiter::of_header(b"station;depth_m;GX;GY;GZ;HX;HY;HZ");
//! assert_eq!(semicolon, Delimiter::Semicolon);
//! assert_eq!(semicolon.number(b" -8,25 "), Some(-8.25));
//! assert_eq!(Delimiter::Comma.number(b"-8,25"), None);
//! assert_eq!(Delimiter::of_header(b"GX\tGY\tGZ"), Delimiter::Tab);
//! assert_eq!(Delimiter::of_header(b"GX"), Delimiter::Comma);
//! ```

/// A survey file's field separator.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Delimiter {
    /// `,`: CSV, with `.` for the decimal point.
    #[default]
    Comma,
    /// `;`, with a decimal comma or point.
    Semicolon,
    /// A tab, with a decimal comma or point.
    Tab,
}

impl Delimiter {
    /// The three, in the order a tie is broken.
    pub const ALL: [Self; 3] = [Self::Comma, Self::Semicolon, Self::Tab];

    /// The separator of a file whose header line (its first line that is not blank, without
    /// the line's end) is `header`: the one it has most of outside `"…"` (a tie, or none:
    /// [`Delimiter::Comma`]).
    #[must_use]
    pub fn of_header(header: &[u8]) -> Self {
        let mut counts = [0usize; 3];
        let mut quoted = false;
        for &b in header {
            match b {
                b'"' => quoted = !quoted,
                _ if quoted => {}
                _ => {
                    if let Some(k) = Self::ALL.iter().position(|d| d.byte() == b) {
                        counts[k] += 1;
                    }
                }
            }
        }
        let mut best = Self::Comma;
        for (k, d) in Self::ALL.into_iter().enumerate() {
            if counts[k] > counts[best as usize] {
                best = d;
            }
        }
        best
    }

    /// The separator of the file whose text begins with `start`: [`Delimiter::of_header`] of
    /// its first line that is not blank (after a UTF-8 byte-order mark). `start` needs to hold
    /// that line only.
    #[must_use]
    pub fn of_text(start: &[u8]) -> Self {
        let start = start.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(start);
        start
            .split(|&b| b == b'\n')
            .find(|line| !line.trim_ascii().is_empty())
            .map_or(Self::Comma, Self::of_header)
    }

    /// The byte.
    #[must_use]
    pub const fn byte(self) -> u8 {
        match self {
            Self::Comma => b',',
            Self::Semicolon => b';',
            Self::Tab => b'\t',
        }
    }

    /// How a message names it: `,`, `;` or `tab`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Comma => ",",
            Self::Semicolon => ";",
            Self::Tab => "tab",
        }
    }

    /// Whether a number's `,` is its decimal point: for `;` and tab.
    #[must_use]
    pub const fn decimal_comma(self) -> bool {
        !matches!(self, Self::Comma)
    }

    /// A number from a field of a file with this separator: optional ASCII blanks around a
    /// decimal or scientific literal, its decimal point a `.` or, where
    /// [`Delimiter::decimal_comma`], one `,` (a field with both is not a number); `NaN` and
    /// `inf` parse too. As `str::parse` reads it, correctly rounded.
    #[must_use]
    pub fn number(self, field: &[u8]) -> Option<f64> {
        let field = field.trim_ascii();
        match memchr_comma(field) {
            None => parse(field),
            Some(at) if self.decimal_comma() && !field.contains(&b'.') => {
                // At most one comma, written as the point it is.
                if field[at + 1..].contains(&b',') {
                    return None;
                }
                let mut text = [0u8; 64];
                let copy = text.get_mut(..field.len())?;
                copy.copy_from_slice(field);
                copy[at] = b'.';
                parse(copy)
            }
            Some(_) => None,
        }
    }
}

/// A number's decimal mark.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DecimalMark {
    /// `,` (after `;` or a tab only).
    Comma,
    /// `.`.
    Point,
}

impl DecimalMark {
    /// How a message names it.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Comma => "a decimal comma",
            Self::Point => "a decimal point",
        }
    }
}

/// Why a field gave no number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Misread {
    /// It is not a number ([`Delimiter::number`]).
    NotANumber,
    /// Its decimal mark is not the one the file's numbers before it have (the file's is
    /// given): after `-8,269` the field `48.597` is a thousands separator as likely as a
    /// point.
    OtherMark(DecimalMark),
}

/// The numbers of one file, read in order: its separator, and the decimal mark its numbers
/// have had. A file whose fields are parted by `;` or a tab may write `-8,269` or `-8.269`,
/// but not both: once one number has a mark, a number with the other is refused
/// ([`Misread::OtherMark`]) rather than read as what it may not be (a German spreadsheet
/// writes 48597 as `48.597` beside `-8,269`).
///
/// ```
/// use fluxgate_review::delimiter::{DecimalMark, Delimiter, Misread, Numbers};
/// let mut numbers = Numbers::new(Delimiter::Semicolon);
/// assert_eq!(numbers.read(b"-8,25"), Ok(-8.25));
/// assert_eq!(numbers.read(b"1e3"), Ok(1000.0), "no mark: either");
/// assert_eq!(numbers.read(b"48.597"), Err(Misread::OtherMark(DecimalMark::Comma)));
/// assert_eq!(Numbers::new(Delimiter::Comma).read(b"1,5"), Err(Misread::NotANumber));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Numbers {
    delimiter: Delimiter,
    mark: Option<DecimalMark>,
}

impl Numbers {
    /// A file's numbers, none read yet.
    #[must_use]
    pub const fn new(delimiter: Delimiter) -> Self {
        Self {
            delimiter,
            mark: None,
        }
    }

    /// The file's separator.
    #[must_use]
    pub const fn delimiter(&self) -> Delimiter {
        self.delimiter
    }

    /// The number in `field`, the next of the file's ([`Delimiter::number`]), its mark held to
    /// the file's.
    ///
    /// # Errors
    /// [`Misread`]: not a number, or a number with the other mark.
    pub fn read(&mut self, field: &[u8]) -> Result<f64, Misread> {
        let x = self.delimiter.number(field).ok_or(Misread::NotANumber)?;
        if !self.delimiter.decimal_comma() {
            return Ok(x);
        }
        let mark = if field.contains(&b',') {
            Some(DecimalMark::Comma)
        } else if field.contains(&b'.') {
            Some(DecimalMark::Point)
        } else {
            None
        };
        match (self.mark, mark) {
            (Some(file), Some(this)) if file != this => Err(Misread::OtherMark(file)),
            (None, Some(this)) => {
                self.mark = Some(this);
                Ok(x)
            }
            _ => Ok(x),
        }
    }
}

/// `str::parse` of ASCII bytes (a byte that is not is not part of a number).
fn parse(field: &[u8]) -> Option<f64> {
    core::str::from_utf8(field).ok()?.parse().ok()
}

/// Where the first `,` of `field` is.
fn memchr_comma(field: &[u8]) -> Option<usize> {
    field.iter().position(|&b| b == b',')
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // the same parse, bit for bit
mod tests {
    use super::*;

    #[test]
    fn the_header_names_its_separator() {
        for (header, want) in [
            (&b"station,depth_m,GX,GY,GZ,HX,HY,HZ"[..], Delimiter::Comma),
            (b"station;depth_m;GX;GY;GZ;HX;HY;HZ", Delimiter::Semicolon),
            (b"station\tdepth_m\tGX\tGY\tGZ\tHX\tHY\tHZ", Delimiter::Tab),
            // A `,` inside a quoted name does not count; a `;` in one neither.
            (b"\"depth, m\";GX;GY", Delimiter::Semicolon),
            (b"\"a;b;c\",GX,GY", Delimiter::Comma),
            // A tie or nothing: CSV.
            (b"a,b;c", Delimiter::Comma),
            (b"GX", Delimiter::Comma),
            (b"", Delimiter::Comma),
        ] {
            assert_eq!(
                Delimiter::of_header(header),
                want,
                "{}",
                String::from_utf8_lossy(header)
            );
        }
        assert_eq!(
            Delimiter::of_text(b"\xEF\xBB\xBF\n  \r\nGX;GY;GZ\r\n1,0;2;3\n"),
            Delimiter::Semicolon,
            "after a byte-order mark and blank lines"
        );
        assert_eq!(Delimiter::of_text(b""), Delimiter::Comma);
    }

    #[test]
    fn a_decimal_comma_reads_where_a_comma_cannot_part_fields() {
        for d in Delimiter::ALL {
            assert_eq!(
                d.number(b" 1001.5765102422046 "),
                Some(1_001.576_510_242_204_6)
            );
            assert_eq!(d.number(b"-1e-3"), Some(-1e-3));
            assert_eq!(d.number(b"abc"), None);
            assert_eq!(d.number(b""), None);
            assert!(d.number(b"NaN").is_some_and(f64::is_nan));
        }
        let s = Delimiter::Semicolon;
        assert_eq!(
            s.number(b"-8,269071309227519"),
            Some(-8.269_071_309_227_519)
        );
        assert_eq!(s.number(b"1,5e-3"), Some(1.5e-3));
        assert_eq!(Delimiter::Tab.number(b"48596,822"), Some(48596.822));
        for bad in [&b"1,000.5"[..], b"1,0,0", b",", b"1,"] {
            let read = s.number(bad);
            assert!(
                read.is_none() || bad == b"1,",
                "{}: {read:?}",
                String::from_utf8_lossy(bad)
            );
        }
        assert_eq!(s.number(b"1,"), Some(1.0), "as `1.` reads");
        assert_eq!(Delimiter::Comma.number(b"1,5"), None);
        // Longer than any number: not one (and no allocation to find out).
        assert_eq!(s.number(&[b'1'; 100]).map(|_| ()), Some(()));
        let mut long = vec![b'1'; 100];
        long[50] = b',';
        assert_eq!(s.number(&long), None);
    }

    #[test]
    fn a_file_keeps_to_one_decimal_mark() {
        let mut points = Numbers::new(Delimiter::Tab);
        assert_eq!(points.read(b"12"), Ok(12.0));
        assert_eq!(points.read(b"-8.25"), Ok(-8.25));
        assert_eq!(
            points.read(b"1,5"),
            Err(Misread::OtherMark(DecimalMark::Point))
        );
        assert_eq!(points.read(b"x"), Err(Misread::NotANumber));
        assert_eq!(points.read(b"0.5"), Ok(0.5), "a refusal changes nothing");
        let mut commas = Numbers::new(Delimiter::Semicolon);
        assert_eq!(commas.read(b"NaN").map(f64::is_nan), Ok(true));
        assert_eq!(commas.read(b"1,5"), Ok(1.5));
        assert_eq!(
            commas.read(b"1.002"),
            Err(Misread::OtherMark(DecimalMark::Comma))
        );
        let mut csv = Numbers::new(Delimiter::Comma);
        for _ in 0..3 {
            assert_eq!(csv.read(b"1.5"), Ok(1.5));
        }
        assert_eq!(csv.delimiter(), Delimiter::Comma);
    }

    #[test]
    fn every_double_reads_back_with_a_decimal_comma() {
        let mut x = 0.1f64;
        for _ in 0..2000 {
            x = x * -1.618_033_988_749_895 + 0.3;
            let point = format!("{x:e}");
            let comma = point.replacen('.', ",", 1);
            assert_eq!(
                Delimiter::Semicolon.number(comma.as_bytes()),
                Some(x),
                "{comma}"
            );
            assert_eq!(
                Delimiter::Comma.number(point.as_bytes()),
                Some(x),
                "{point}"
            );
        }
    }
}
