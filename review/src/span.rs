//! A value or an evenly spaced range of values, written `45` or `start:stop:step`.

use core::fmt;
use core::str::FromStr;

use thiserror::Error;

use crate::shown;

/// Most points a [`Span`] (or a whole grid of them) may hold.
pub const MAX_POINTS: u64 = 10_000_000;

/// How close (in steps) the last point must come to `stop` to count as landing on it.
const LANDING: f64 = 1e-9;

/// Why a span cannot be used.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum SpanError {
    /// Not a number, nor three numbers joined by `:`.
    #[error(
        "`{}` is neither a value (45) nor a range start:stop:step (0:360:5)",
        shown::text(text)
    )]
    Malformed {
        /// The text as given.
        text: String,
    },
    /// A part is not a number.
    #[error("`{}` in `{}` is not a number", shown::text(part), shown::text(text))]
    NotANumber {
        /// The offending part.
        part: String,
        /// The whole text.
        text: String,
    },
    /// A value is NaN or infinite.
    #[error("`{}`: every value must be finite", shown::text(text))]
    NonFinite {
        /// The whole text.
        text: String,
    },
    /// `step ≤ 0`.
    #[error(
        "`{}`: the step must be positive, got {}",
        shown::text(text),
        shown::number(*step)
    )]
    Step {
        /// The whole text.
        text: String,
        /// The step given.
        step: f64,
    },
    /// `stop < start`.
    #[error(
        "`{}`: stop {} is before start {}",
        shown::text(text),
        shown::number(*stop),
        shown::number(*start)
    )]
    Backwards {
        /// The whole text.
        text: String,
        /// Start.
        start: f64,
        /// Stop.
        stop: f64,
    },
    /// More than [`MAX_POINTS`].
    #[error(
        "`{}` has {} points, more than the limit of {MAX_POINTS}",
        shown::text(text),
        shown::number(*count)
    )]
    TooMany {
        /// The whole text.
        text: String,
        /// How many points it would hold (a float: 1e301 is a count too).
        count: f64,
    },
}

/// `start, start + step, …` up to and including `stop` where the grid lands on it (within
/// 1e-9 of a step; the last point is then `stop` exactly). A single value is a span of one.
///
/// ```
/// use fluxgate_review::Span;
/// let span: Span = "0:1:0.25".parse()?;
/// assert_eq!(span.values().collect::<Vec<_>>(), [0.0, 0.25, 0.5, 0.75, 1.0]);
/// // 0.1 · 3 is 0.30000000000000004: within 1e-9 of a step of the stop, so it is the stop.
/// assert_eq!("0:0.3:0.1".parse::<Span>()?.values().last(), Some(0.3));
/// assert_eq!("0:1:0.3".parse::<Span>()?.len(), 4); // 0, 0.3, 0.6, 0.9
/// assert_eq!("45".parse::<Span>()?.len(), 1);
/// assert!("0:360:0".parse::<Span>().is_err());
/// # Ok::<(), fluxgate_review::SpanError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    start: f64,
    step: f64,
    stop: f64,
    len: u64,
}

impl Span {
    /// A span of one value.
    ///
    /// # Errors
    /// [`SpanError::NonFinite`].
    pub fn single(value: f64) -> Result<Self, SpanError> {
        if !value.is_finite() {
            return Err(SpanError::NonFinite {
                text: value.to_string(),
            });
        }
        Ok(Self {
            start: value,
            step: 1.0,
            stop: value,
            len: 1,
        })
    }

    /// `start:stop:step`.
    ///
    /// # Errors
    /// A non-finite value, `step ≤ 0`, `stop < start`, more than [`MAX_POINTS`].
    pub fn range(start: f64, stop: f64, step: f64) -> Result<Self, SpanError> {
        let text = || format!("{start}:{stop}:{step}");
        Self::checked_range(start, stop, step, &text)
    }

    fn checked_range(
        start: f64,
        stop: f64,
        step: f64,
        text: &dyn Fn() -> String,
    ) -> Result<Self, SpanError> {
        if !(start.is_finite() && stop.is_finite() && step.is_finite()) {
            return Err(SpanError::NonFinite { text: text() });
        }
        if step <= 0.0 {
            return Err(SpanError::Step { text: text(), step });
        }
        if stop < start {
            return Err(SpanError::Backwards {
                text: text(),
                start,
                stop,
            });
        }
        // 0 ≤ steps, possibly huge (1e301) or infinite (an overflowing quotient).
        let steps = libm::floor((stop - start) / step + LANDING);
        #[allow(clippy::cast_precision_loss)] // 1e7: exact
        if steps >= MAX_POINTS as f64 {
            return Err(SpanError::TooMany {
                text: text(),
                count: steps + 1.0,
            });
        }
        // 0 ≤ steps < MAX_POINTS: exact.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let steps = steps as u64;
        let len = steps + 1;
        Ok(Self {
            start,
            step,
            stop,
            len,
        })
    }

    /// How many values.
    #[must_use]
    pub const fn len(&self) -> u64 {
        self.len
    }

    /// Always false: a span holds at least one value.
    #[must_use]
    pub const fn is_empty(&self) -> bool {
        false
    }

    /// The first value.
    #[must_use]
    pub const fn start(&self) -> f64 {
        self.start
    }

    /// The `i`-th value (`start + i·step`; the last is `stop` when the grid lands on it).
    #[must_use]
    pub fn value(&self, i: u64) -> f64 {
        let x = self.start + i as f64 * self.step;
        if i + 1 == self.len && i > 0 && libm::fabs(x - self.stop) <= LANDING * self.step {
            self.stop
        } else {
            x
        }
    }

    /// Every value, in order.
    #[must_use]
    pub fn values(&self) -> impl ExactSizeIterator<Item = f64> + '_ {
        #[allow(clippy::cast_possible_truncation)] // len ≤ MAX_POINTS
        (0..self.len as usize).map(|i| self.value(i as u64))
    }
}

impl FromStr for Span {
    type Err = SpanError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let text = s.trim();
        let number = |part: &str| {
            part.trim()
                .parse::<f64>()
                .map_err(|_| SpanError::NotANumber {
                    part: part.trim().to_owned(),
                    text: text.to_owned(),
                })
        };
        let parts: Vec<&str> = text.split(':').collect();
        match parts[..] {
            [value] if !value.is_empty() => {
                let value = number(value)?;
                Self::single(value).map_err(|_| SpanError::NonFinite {
                    text: text.to_owned(),
                })
            }
            [start, stop, step] => {
                let (start, stop, step) = (number(start)?, number(stop)?, number(step)?);
                Self::checked_range(start, stop, step, &|| text.to_owned())
            }
            _ => Err(SpanError::Malformed {
                text: text.to_owned(),
            }),
        }
    }
}

impl fmt::Display for Span {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.len == 1 {
            write!(f, "{}", self.start)
        } else {
            write!(f, "{}:{}:{}", self.start, self.stop, self.step)
        }
    }
}
