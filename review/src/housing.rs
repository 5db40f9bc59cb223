//! Housing size against tilt: the bore a tilted fluxgate core needs, and what the tilt
//! costs in noise (the paper's reason to tilt, quantified).
//!
//! A core is a solid cylinder of length `L` and diameter `d`, centred on the housing axis,
//! its own axis tilted by β out of the housing's cross-section plane. Put the core's axis at
//! `u = (cos β, 0, sin β)` (housing axis along z); a point of its end rim is
//! `±(L/2) u + (d/2)(cos ψ v + sin ψ w)` with `v = (−sin β, 0, cos β)`, `w = (0, 1, 0)`. Its
//! squared distance from the housing axis is
//!
//! ```text
//! r²(ψ) = ((L/2) cos β − (d/2) sin β cos ψ)² + (d/2)² sin² ψ
//!       = (L²cos²β + d²)/4 − (L d/2) cos β sin β cos ψ − (d²/4) cos²β cos²ψ
//! ```
//!
//! — concave in `x = cos ψ`, largest at `x* = −L tan β / d`. When `L tan|β| ≤ d` that lies in
//! `[−1, 1]` and the bore is `2 r(x*) = √(L² + d²)` (the core's diagonal: the rim's far
//! point swings round to the side); otherwise at `x = −1`, `2 r = L cos|β| + d sin|β|`.
//! Interior points lie inside the rim's reach (`r` grows with the radius and with `|t|`), so
//! the rim decides. Along the housing the core spans `L sin|β| + d cos|β|`.
//!
//! The noise price: eq. (7) recovers `m_x = (M_x + M_z sin β)/cos β`, so independent equal
//! noise σ on `F_x` and `F_z` becomes `σ √(1 + sin²β) / cos β` in `m_x`.

use fluxgate_model::{Angle, Layout};
use thiserror::Error;

use crate::budget::{BudgetSpec, budget};
use crate::instrument::Quantity;
use crate::shown;

/// Trials of each tilt's budget for the error curve (the lab's Housing tab, `fluxgate
/// housing --tolerance`'s default): enough for a p95 to a few per cent.
pub const TILT_TRIALS: u64 = 4000;

/// The p95 |α error| (degrees) of `base`'s budget with its believed layout's β1 and β2 set to
/// `beta_deg` (every other term as `base` has it): what tilting the cores costs in azimuth.
/// `None` where the budget cannot be run at that tilt (the method cannot invert the layout)
/// or no trial's azimuth is defined.
///
/// ```
/// use fluxgate_review::{BudgetSpec, Tolerance, tilt_p95};
/// let base = BudgetSpec { samples: 500, tolerance: Tolerance::mwd_grade(), ..BudgetSpec::default() };
/// let (flat, steep) = (tilt_p95(&base, 0.0).unwrap(), tilt_p95(&base, 70.0).unwrap());
/// assert!(steep > flat, "{flat} then {steep}");
/// ```
#[must_use]
pub fn tilt_p95(base: &BudgetSpec, beta_deg: f64) -> Option<f64> {
    let believed = Layout {
        beta1: Angle::from_degrees(beta_deg),
        beta2: Angle::from_degrees(beta_deg),
        ..base.believed
    };
    let spec = BudgetSpec { believed, ..*base };
    budget(&spec)
        .ok()?
        .get(Quantity::Azimuth)
        .stats
        .map(|s| s.p95_abs)
}

/// The largest core length or diameter, mm: a metre, ten times a long fluxgate core. Sizes
/// beyond any core's (1e308 mm) made a housing's sums overflow to infinity.
pub const MAX_CORE_MM: f64 = 1000.0;

/// A core or tilt that cannot be fitted.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum HousingError {
    /// `L ≤ 0`, above [`MAX_CORE_MM`] or not finite.
    #[error(
        "the core length must be a positive number of millimetres up to {MAX_CORE_MM}, got {}",
        shown::number(*.0)
    )]
    Length(f64),
    /// `d ≤ 0`, above [`MAX_CORE_MM`] or not finite.
    #[error(
        "the core diameter must be a positive number of millimetres up to {MAX_CORE_MM}, got {}",
        shown::number(*.0)
    )]
    Diameter(f64),
    /// `d > L`: not a rod-shaped core.
    #[error(
        "the core diameter ({} mm) is larger than its length ({} mm): a fluxgate core is a \
         rod, d ≤ L",
        shown::number(*diameter),
        shown::number(*length)
    )]
    Squat {
        /// L, mm.
        length: f64,
        /// d, mm.
        diameter: f64,
    },
    /// `|β| ≥ 90°` or not finite.
    #[error(
        "the tilt must be a finite angle with |β| < 90 degrees (at 90° the core lies along the \
         housing axis and senses no cross-axis field), got {}",
        shown::number(*.0)
    )]
    Tilt(f64),
}

/// A fluxgate core's size, millimetres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Core {
    length: f64,
    diameter: f64,
}

/// What a core tilted by β needs and costs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HousingFit {
    /// β, degrees, as given.
    pub beta_deg: f64,
    /// The smallest round bore that holds the core, mm.
    pub inner_diameter: f64,
    /// How far the core reaches along the housing axis, mm.
    pub axial_extent: f64,
    /// Noise amplification of eq. (7) into `m_x`: `√(1 + sin²β) / cos β`.
    pub noise_gain: f64,
}

impl Core {
    /// A core of `length` and `diameter` millimetres.
    ///
    /// # Errors
    /// [`HousingError`] for a size that is not a positive number up to [`MAX_CORE_MM`], or
    /// `d > L`.
    pub fn new(length: f64, diameter: f64) -> Result<Self, HousingError> {
        if !(length > 0.0 && length <= MAX_CORE_MM) {
            return Err(HousingError::Length(length));
        }
        if !(diameter > 0.0 && diameter <= MAX_CORE_MM) {
            return Err(HousingError::Diameter(diameter));
        }
        if diameter > length {
            return Err(HousingError::Squat { length, diameter });
        }
        Ok(Self { length, diameter })
    }

    /// L, mm.
    #[must_use]
    pub const fn length(&self) -> f64 {
        self.length
    }

    /// d, mm.
    #[must_use]
    pub const fn diameter(&self) -> f64 {
        self.diameter
    }

    /// The bore, axial extent and noise gain at a tilt of `beta_deg` degrees.
    ///
    /// ```
    /// use fluxgate_review::Core;
    /// let core = Core::new(30.0, 3.0)?;
    /// let flat = core.fit(0.0)?;
    /// assert!((flat.inner_diameter - (30.0_f64.powi(2) + 9.0).sqrt()).abs() < 1e-12);
    /// let tilted = core.fit(45.0)?; // L tan β = 30 > d: the rim's end decides
    /// let half = 0.5_f64.sqrt();
    /// assert!((tilted.inner_diameter - (30.0 + 3.0) * half).abs() < 1e-12);
    /// assert!((tilted.noise_gain - 1.5_f64.sqrt() / half).abs() < 1e-12);
    /// assert!(core.fit(90.0).is_err());
    /// # Ok::<(), fluxgate_review::HousingError>(())
    /// ```
    ///
    /// # Errors
    /// [`HousingError::Tilt`] for `|β| ≥ 90°` or a non-finite β.
    pub fn fit(&self, beta_deg: f64) -> Result<HousingFit, HousingError> {
        if !(beta_deg.is_finite() && beta_deg.abs() < 90.0) {
            return Err(HousingError::Tilt(beta_deg));
        }
        let beta = Angle::from_degrees(beta_deg.abs());
        let (s, c) = (beta.sin(), beta.cos());
        let (l, d) = (self.length, self.diameter);
        let inner_diameter = if l * s <= d * c {
            libm::hypot(l, d)
        } else {
            l * c + d * s
        };
        Ok(HousingFit {
            beta_deg,
            inner_diameter,
            axial_extent: l * s + d * c,
            noise_gain: libm::sqrt(1.0 + s * s) / c,
        })
    }
}
