//! Error sweeps and maps: the instrument's errors over a grid of orientations and dips.

use fluxgate_model::{Field, Orientation};
use thiserror::Error;

use crate::instrument::{Instrument, Outcome};
use crate::span::{MAX_POINTS, Span};

/// A grid too large to sweep.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
#[error(
    "the grid has {} points (α × θ × φ × ν), more than the limit of {MAX_POINTS}",
    crate::shown::number(*points)
)]
pub struct GridTooLarge {
    /// α × θ × φ × ν points (a float: each span holds up to 1e7, the product up to 1e28).
    pub points: f64,
}

/// One grid point, in degrees as given: α, θ, φ and the dip ν.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridPoint {
    /// α, degrees.
    pub alpha: f64,
    /// θ, degrees.
    pub theta: f64,
    /// φ, degrees.
    pub phi: f64,
    /// ν, degrees.
    pub dip: f64,
}

impl GridPoint {
    /// The orientation at this point.
    #[must_use]
    pub fn orientation(&self) -> Orientation {
        Orientation::from_degrees(self.alpha, self.theta, self.phi)
    }

    /// The field at this point.
    #[must_use]
    pub fn field(&self) -> Field {
        Field::from_dip_degrees(self.dip)
    }
}

/// The grid of a sweep: α outermost, then θ, φ, and ν innermost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// α values, degrees.
    pub alpha: Span,
    /// θ values, degrees.
    pub theta: Span,
    /// φ values, degrees.
    pub phi: Span,
    /// ν values, degrees.
    pub dip: Span,
}

impl Grid {
    /// The grid of all four spans.
    ///
    /// # Errors
    /// [`GridTooLarge`] past [`MAX_POINTS`] points in all.
    pub fn new(alpha: Span, theta: Span, phi: Span, dip: Span) -> Result<Self, GridTooLarge> {
        #[allow(clippy::cast_precision_loss)] // each ≤ 1e7; the product's rounding is harmless
        let points = [alpha, theta, phi, dip]
            .iter()
            .fold(1.0, |n, s| n * s.len() as f64);
        #[allow(clippy::cast_precision_loss)] // 1e7: exact
        if points > MAX_POINTS as f64 {
            return Err(GridTooLarge { points });
        }
        Ok(Self {
            alpha,
            theta,
            phi,
            dip,
        })
    }

    /// How many points.
    #[must_use]
    pub fn len(&self) -> u64 {
        self.alpha.len() * self.theta.len() * self.phi.len() * self.dip.len()
    }

    /// Always false: every span holds a value.
    #[must_use]
    pub const fn is_empty(&self) -> bool {
        false
    }

    /// Every point, α outermost and ν innermost.
    pub fn points(&self) -> impl Iterator<Item = GridPoint> + '_ {
        self.alpha.values().flat_map(move |alpha| {
            self.theta.values().flat_map(move |theta| {
                self.phi.values().flat_map(move |phi| {
                    self.dip.values().map(move |dip| GridPoint {
                        alpha,
                        theta,
                        phi,
                        dip,
                    })
                })
            })
        })
    }
}

/// The instrument's outcome at every point of `grid`, in grid order. Lazy: a grid of
/// millions of points costs no memory.
///
/// ```
/// use fluxgate_model::{Angle, Layout, Method};
/// use fluxgate_review::{Grid, Instrument, Span, sweep};
/// let drawing = Layout::tilted(Angle::from_degrees(45.0), Angle::from_degrees(45.0));
/// let built = Layout { delta_x: Angle::from_degrees(0.3), ..drawing };
/// let instrument = Instrument::new(Method::Nominal, &built, &drawing)?;
/// let grid = Grid::new("0:350:10".parse()?, "30".parse()?, "0".parse()?, "70".parse()?)?;
/// let worst = sweep(&instrument, &grid)
///     .filter_map(|(_, outcome)| outcome.errors.azimuth)
///     .fold(0.0_f64, |w, e| w.max(e.abs()));
/// assert!(worst > 0.1 && worst < 2.0, "{worst}");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn sweep<'a>(
    instrument: &'a Instrument,
    grid: &'a Grid,
) -> impl Iterator<Item = (GridPoint, Outcome)> + 'a {
    grid.points().map(move |point| {
        (
            point,
            instrument.outcome(&point.orientation(), &point.field()),
        )
    })
}
