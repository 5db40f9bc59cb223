//! The tolerance budget: what azimuth (and every other) error is left, over the
//! orientations a survey tool meets, when the sensor is built to a tolerance and its readings
//! are noisy — by Monte Carlo, and to first order from the derivatives.
//!
//! Each trial draws, from one seeded stream and in a fixed order: α and φ uniform in
//! `[0, 360)`, θ with `cos θ` uniform over the θ range; then eight standard normals for the
//! layout keys, three for the accelerometers and three for the fluxgates. The as-built layout
//! is the believed one plus each key's 1σ times its normal; the readings are the built
//! sensor's plus each channel's 1σ times its normal; the method recovers with the believed
//! layout. Every trial draws every number whatever the tolerance, so a run with one term
//! alone sees the same orientations and the same normals as the full run.

use core::f64::consts::PI;

use fluxgate_model::{
    Angle, Body, ChannelKey, Field, Fluxgates, Layout, LayoutError, LayoutKey, Method, Orientation,
    Readings, Recovery, SolveError, Transform, Vector, forward, survey,
};
use glam::DVec3;
use thiserror::Error;

use crate::draws::Draws;
use crate::instrument::{AngleErrors, Outcome, Quantity};
use crate::linear::{AngleGradients, axes_derivative};
use crate::span::MAX_POINTS;
use crate::stats::Stats;
use crate::tolerance::{Term, Tolerance, layout_index};

/// Everything a budget run depends on. Same spec, same numbers, on every target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BudgetSpec {
    /// The layout the instrument's algorithm uses; the as-built layout is drawn around it.
    pub believed: Layout,
    /// The 1σ of each term.
    pub tolerance: Tolerance,
    /// The recovery method.
    pub method: Method,
    /// Number of trials, 1 to [`MAX_POINTS`].
    pub samples: u64,
    /// Seed of the random stream.
    pub seed: u64,
    /// θ range in degrees, `0 ≤ lo ≤ hi ≤ 180`; `cos θ` is uniform over it.
    pub theta_deg: (f64, f64),
    /// The magnetic dip ν, degrees, within ±90.
    pub dip_deg: f64,
}

impl Default for BudgetSpec {
    /// The CLI's defaults: 100 000 trials, seed 1, θ in 5..175°, dip 70°, exact method,
    /// the orthogonal layout, no tolerance.
    fn default() -> Self {
        Self {
            believed: Layout::ORTHOGONAL,
            tolerance: Tolerance::ZERO,
            method: Method::Exact,
            samples: 100_000,
            seed: 1,
            theta_deg: (5.0, 175.0),
            dip_deg: 70.0,
        }
    }
}

/// Why a budget cannot be run.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum BudgetError {
    /// The method cannot use the believed layout.
    #[error("the {method} method cannot be used with this layout: {source}")]
    Layout {
        /// The method.
        method: Method,
        /// Why not.
        source: LayoutError,
    },
    /// No trials, or too many.
    #[error("the number of samples must be 1 to {MAX_POINTS}, got {0}")]
    Samples(u64),
    /// θ range outside `0 ≤ lo ≤ hi ≤ 180`.
    #[error(
        "the θ range must satisfy 0 ≤ A ≤ B ≤ 180 (degrees), got {}:{}",
        crate::shown::number(*lo),
        crate::shown::number(*hi)
    )]
    Theta {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
    /// Dip outside ±90° or not finite.
    #[error(
        "the dip must be a finite angle within ±90 degrees, got {}",
        crate::shown::number(*.0)
    )]
    Dip(f64),
}

/// One Monte Carlo trial: the true orientation and what the instrument got wrong.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trial {
    /// The true orientation.
    pub orientation: Orientation,
    /// The errors, `recovered − true` in degrees.
    pub errors: AngleErrors,
    /// Why some angles are missing, if they are.
    pub error: Option<SolveError>,
    /// The first-order prediction of each squared error at this orientation, degrees²:
    /// `e₀² + Σ_t (∂e/∂t · σ_t)²`, with `e₀` the error at zero deviation and noise (zero for
    /// a method that is exact for the believed layout). `None` where that quantity is
    /// undefined or not differentiable at this orientation (at a singular place — vertical,
    /// pointing up, a magnetic pole — every quantity is left out, since even θ and ν sit at
    /// an extreme there), or when the run does not linearise.
    pub linear_square: [Option<f64>; 5],
}

/// A budget in progress: draws trials one at a time, in order, from the spec's seed.
#[derive(Clone, Debug)]
pub struct Trials {
    spec: BudgetSpec,
    field: Field,
    recovery: Recovery,
    believed_fluxgates_from_body: Transform<Fluxgates, Body>,
    /// `∂K/∂key` per layout key, per radian, at the believed layout.
    axes_derivatives: [[DVec3; 3]; 8],
    cos_theta: (f64, f64),
    draws: Draws,
    /// The channels' deviations come from a stream of their own, so that adding or leaving
    /// out a channel term changes neither the orientations nor the other terms' draws.
    channel_draws: Draws,
    drawn: u64,
    linearise: bool,
}

/// Mixed into the seed for the channels' stream ([`Trials`]): the first 64 bits of π's
/// fraction, an arbitrary constant with no structure.
const CHANNEL_STREAM: u64 = 0x243F_6A88_85A3_08D3;

impl Trials {
    /// Prepares the run of `spec`; `linearise` adds [`Trial::linear_square`] to each trial.
    ///
    /// # Errors
    /// [`BudgetError`] for an unusable spec.
    pub fn new(spec: &BudgetSpec, linearise: bool) -> Result<Self, BudgetError> {
        if spec.samples == 0 || spec.samples > MAX_POINTS {
            return Err(BudgetError::Samples(spec.samples));
        }
        let (lo, hi) = spec.theta_deg;
        if !(lo >= 0.0 && lo <= hi && hi <= 180.0) {
            return Err(BudgetError::Theta { lo, hi });
        }
        if spec.dip_deg.is_nan() || spec.dip_deg.abs() > 90.0 {
            return Err(BudgetError::Dip(spec.dip_deg));
        }
        let recovery =
            Recovery::new(spec.method, &spec.believed).map_err(|source| BudgetError::Layout {
                method: spec.method,
                source,
            })?;
        Ok(Self {
            spec: *spec,
            field: Field::from_dip_degrees(spec.dip_deg),
            recovery,
            believed_fluxgates_from_body: spec.believed.fluxgates_from_body(),
            axes_derivatives: LayoutKey::ALL.map(|key| axes_derivative(&spec.believed, key)),
            cos_theta: (Angle::from_degrees(lo).cos(), Angle::from_degrees(hi).cos()),
            draws: Draws::new(spec.seed),
            channel_draws: Draws::new(spec.seed ^ CHANNEL_STREAM),
            drawn: 0,
            linearise,
        })
    }

    /// The spec being run.
    #[must_use]
    pub const fn spec(&self) -> &BudgetSpec {
        &self.spec
    }

    /// Trials drawn so far.
    #[must_use]
    pub const fn drawn(&self) -> u64 {
        self.drawn
    }

    /// Whether every trial has been drawn.
    #[must_use]
    pub const fn is_done(&self) -> bool {
        self.drawn >= self.spec.samples
    }

    /// The next trial, or `None` after the last.
    pub fn next_trial(&mut self) -> Option<Trial> {
        if self.is_done() {
            return None;
        }
        self.drawn += 1;
        let d = &mut self.draws;
        let alpha = 360.0 * d.uniform();
        let phi = 360.0 * d.uniform();
        let (c_lo, c_hi) = self.cos_theta;
        let cos_theta = c_lo + (c_hi - c_lo) * d.uniform();
        let orientation = Orientation {
            azimuth: Angle::from_degrees(alpha),
            zenith: Angle::from_radians(libm::acos(cos_theta.clamp(-1.0, 1.0))),
            visir: Angle::from_degrees(phi),
        };
        let layout_normals: [f64; 8] = core::array::from_fn(|_| d.normal());
        let g_normals = DVec3::new(d.normal(), d.normal(), d.normal());
        let m_normals = DVec3::new(d.normal(), d.normal(), d.normal());

        let tolerance = &self.spec.tolerance;
        let built_fluxgates_from_body = if tolerance.varies_layout() {
            let mut built = self.spec.believed;
            for (key, z) in LayoutKey::ALL.into_iter().zip(layout_normals) {
                let sigma = tolerance.sigma(Term::Layout(key));
                *built.get_mut(key) = built.get(key) + Angle::from_degrees(sigma * z);
            }
            built.fluxgates_from_body()
        } else {
            self.believed_fluxgates_from_body
        };
        // The channels as built: the believed ones plus their deviations, from their own
        // stream (drawn only when the tolerance has channel terms, so a budget without them
        // gives the same bits as before they existed).
        let mut channels = self.spec.believed.channels;
        if tolerance.varies_channels() {
            for key in ChannelKey::ALL {
                let z = self.channel_draws.normal();
                *channels.get_mut(key) += tolerance.sigma(Term::Channel(key)) * z;
            }
        }
        let exact = forward::simulate_with(
            &orientation,
            &self.field,
            built_fluxgates_from_body,
            &channels,
        );
        let readings = Readings {
            gravity: Vector::new(
                exact.gravity.components() + g_normals * tolerance.sigma(Term::NoiseG),
            ),
            fluxgates: Vector::new(
                exact.fluxgates.components() + m_normals * tolerance.sigma(Term::NoiseM),
            ),
        };
        let result = survey(&readings, &self.recovery);
        let linear_square = if self.linearise {
            self.linear_square(&orientation)
        } else {
            [None; 5]
        };
        let Outcome { errors, error } = Outcome::of(&orientation, &self.field, result);
        Some(Trial {
            orientation,
            errors,
            error,
            linear_square,
        })
    }

    /// The first-order squared error of each quantity at `orientation` (degrees²).
    fn linear_square(&self, orientation: &Orientation) -> [Option<f64>; 5] {
        let nominal = forward::simulate_with(
            orientation,
            &self.field,
            self.believed_fluxgates_from_body,
            &self.spec.believed.channels,
        );
        let result = survey(&nominal, &self.recovery);
        // At a singular place even the angles that stay defined sit at an extreme (θ = 0 or
        // 180° when vertical, ν = ±90° at a pole) where they have no derivative.
        if result.is_err() {
            return [None; 5];
        }
        let bias = AngleErrors::of(orientation, &self.field, &result).to_array();
        let m_true = forward::field_in_body(orientation, &self.field).components();
        let g = self.recovery.gravity_in_body(nominal.gravity).components();
        let m = self.recovery.field_in_body(nominal.fluxgates).components();
        let gradients = AngleGradients::at(g, m);
        let tolerance = &self.spec.tolerance;
        // A change δF of the raw fluxgate readings moves the recovered m by P (δF / s), with s
        // the believed scales; a change δg of the raw accelerometer readings moves g by δg / s_g.
        let believed = &self.spec.believed.channels;
        let recover = self.recovery.body_from_fluxgates().matrix();
        let field_change = |raw: DVec3| recover * (raw / believed.fluxgate_scale);
        let gravity_change = |raw: DVec3| raw / believed.gravity_scale;

        let mut variance = [0.0; 5];
        let mut add = |change: [f64; 5], sigma_deg: f64| {
            for (v, c) in variance.iter_mut().zip(change) {
                *v += (c * sigma_deg) * (c * sigma_deg);
            }
        };
        for key in LayoutKey::ALL {
            let sigma = tolerance.sigma(Term::Layout(key));
            if sigma > 0.0 {
                // Per radian of the key; × σ in degrees gives degrees of the angle.
                let rows = self.axes_derivatives[layout_index(key)];
                let df = DVec3::new(
                    rows[0].dot(m_true),
                    rows[1].dot(m_true),
                    rows[2].dot(m_true),
                );
                // The raw reading changes by s ∘ δ(K m), which undoing the scale takes back
                // to δ(K m): P δ(K m).
                add(gradients.change(DVec3::ZERO, recover * df), sigma);
            }
        }
        let to_degrees = 180.0 / PI;
        let noise_g = tolerance.sigma(Term::NoiseG);
        let noise_m = tolerance.sigma(Term::NoiseM);
        for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
            if noise_g > 0.0 {
                add(
                    gradients.change(gravity_change(axis), DVec3::ZERO),
                    noise_g * to_degrees,
                );
            }
            if noise_m > 0.0 {
                add(
                    gradients.change(DVec3::ZERO, field_change(axis)),
                    noise_m * to_degrees,
                );
            }
        }
        // The channels: a bias moves its raw reading by δb, a scale by δs times the ideal
        // reading (K m for a fluxgate, g for an accelerometer).
        let ideal_f = self.believed_fluxgates_from_body.matrix() * m_true;
        let g_true = forward::gravity_in_body(orientation).components();
        for key in ChannelKey::ALL {
            let sigma = tolerance.sigma(Term::Channel(key));
            if sigma <= 0.0 {
                continue;
            }
            let axis = [DVec3::X, DVec3::Y, DVec3::Z][key.axis()];
            let per_unit = match (key.is_fluxgate(), key.is_scale()) {
                (true, false) => gradients.change(DVec3::ZERO, field_change(axis)),
                (true, true) => {
                    gradients.change(DVec3::ZERO, field_change(axis * ideal_f.dot(axis)))
                }
                (false, false) => gradients.change(gravity_change(axis), DVec3::ZERO),
                (false, true) => {
                    gradients.change(gravity_change(axis * g_true.dot(axis)), DVec3::ZERO)
                }
            };
            add(per_unit, sigma * to_degrees);
        }
        // Belt and braces: a gradient that overflowed gives no figure rather than NaN.
        core::array::from_fn(|i| {
            bias[i]
                .map(|e0| e0 * e0 + variance[i])
                .filter(|square| square.is_finite())
        })
    }
}

impl Iterator for Trials {
    type Item = Trial;
    fn next(&mut self) -> Option<Trial> {
        self.next_trial()
    }
}

/// One quantity's line of the summary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuantitySummary {
    /// Which quantity.
    pub quantity: Quantity,
    /// Trials in which it was defined.
    pub samples: u64,
    /// Monte Carlo statistics of its error; `None` when no trial defined it.
    pub stats: Option<Stats>,
    /// First-order prediction of the rms: `√(mean over the sampled orientations of
    /// e₀² + Σ_t (∂e/∂t · σ_t)²)`. `None` when no orientation defined it.
    pub linear_rms: Option<f64>,
}

/// The result of a budget run.
#[derive(Clone, Debug, PartialEq)]
pub struct BudgetSummary {
    /// Trials run.
    pub trials: u64,
    /// One line per quantity, in [`Quantity::ALL`] order.
    pub quantities: [QuantitySummary; 5],
}

impl BudgetSummary {
    /// The line of `quantity`.
    #[must_use]
    pub const fn get(&self, quantity: Quantity) -> &QuantitySummary {
        &self.quantities[quantity.index()]
    }
}

/// Collects trials into a [`BudgetSummary`]; feed it in chunks (as the app does, a few
/// thousand trials a frame) or all at once.
#[derive(Clone, Debug, Default)]
pub struct Accumulator {
    trials: u64,
    errors: [Vec<f64>; 5],
    linear_sum: [f64; 5],
    linear_count: [u64; 5],
}

impl Accumulator {
    /// Adds one trial.
    pub fn add(&mut self, trial: &Trial) {
        self.trials += 1;
        for (i, e) in trial.errors.to_array().into_iter().enumerate() {
            if let Some(e) = e {
                self.errors[i].push(e);
            }
            if let Some(square) = trial.linear_square[i] {
                self.linear_sum[i] += square;
                self.linear_count[i] += 1;
            }
        }
    }

    /// The errors of `quantity` added so far (degrees, in trial order; only the trials
    /// that defined it), e.g. for a histogram.
    #[must_use]
    pub fn errors(&self, quantity: Quantity) -> &[f64] {
        &self.errors[quantity.index()]
    }

    /// Trials added so far.
    #[must_use]
    pub const fn trials(&self) -> u64 {
        self.trials
    }

    /// The summary of the trials added so far.
    #[must_use]
    pub fn summary(&self) -> BudgetSummary {
        BudgetSummary {
            trials: self.trials,
            quantities: Quantity::ALL.map(|quantity| {
                let i = quantity.index();
                QuantitySummary {
                    quantity,
                    samples: self.errors[i].len() as u64,
                    stats: Stats::of(&self.errors[i]),
                    linear_rms: (self.linear_count[i] > 0)
                        .then(|| libm::sqrt(self.linear_sum[i] / self.linear_count[i] as f64)),
                }
            }),
        }
    }
}

/// Runs the whole budget of `spec`, linearised figures included.
///
/// ```
/// use fluxgate_model::{Angle, Layout, LayoutKey, Method};
/// use fluxgate_review::{BudgetSpec, Quantity, Term, Tolerance, budget};
/// let mut tolerance = Tolerance::ZERO;
/// tolerance.set(Term::Layout(LayoutKey::Dbeta1), 0.01)?;
/// let spec = BudgetSpec {
///     believed: Layout::tilted(Angle::from_degrees(40.0), Angle::from_degrees(-35.0)),
///     tolerance,
///     method: Method::Exact,
///     samples: 20_000,
///     ..BudgetSpec::default()
/// };
/// let summary = budget(&spec)?;
/// let alpha = summary.get(Quantity::Azimuth);
/// let (mc, linear) = (alpha.stats.unwrap().rms, alpha.linear_rms.unwrap());
/// assert!((mc / linear - 1.0).abs() < 0.02, "{mc} vs {linear}");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`BudgetError`] for an unusable spec.
pub fn budget(spec: &BudgetSpec) -> Result<BudgetSummary, BudgetError> {
    let mut accumulator = Accumulator::default();
    for trial in Trials::new(spec, true)? {
        accumulator.add(&trial);
    }
    Ok(accumulator.summary())
}

/// One line of the "which tolerance dominates" table: the budget with `term` alone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contribution {
    /// The term (all others zero).
    pub term: Term,
    /// The summary line of α with this term alone.
    pub azimuth: QuantitySummary,
    /// The summary line of θ with this term alone.
    pub zenith: QuantitySummary,
}

/// The budget of each non-zero term of `spec.tolerance` alone (same seed, so the same
/// orientations), sorted by the Monte Carlo rms of α, largest first.
///
/// # Errors
/// [`BudgetError`] for an unusable spec.
pub fn contributions(spec: &BudgetSpec) -> Result<Vec<Contribution>, BudgetError> {
    Trials::new(spec, false)?;
    let mut rows = Vec::new();
    for term in spec.tolerance.terms() {
        let alone = BudgetSpec {
            tolerance: spec.tolerance.only(term),
            ..*spec
        };
        let summary = budget(&alone)?;
        rows.push(Contribution {
            term,
            azimuth: *summary.get(Quantity::Azimuth),
            zenith: *summary.get(Quantity::Zenith),
        });
    }
    sort_contributions(&mut rows);
    Ok(rows)
}

/// Sorts contributions by the Monte Carlo rms of α, largest first (stable; undefined last):
/// the order of [`contributions`], for callers that run the terms themselves (in chunks).
pub fn sort_contributions(rows: &mut [Contribution]) {
    let rms = |c: &Contribution| c.azimuth.stats.map_or(f64::NEG_INFINITY, |s| s.rms);
    rows.sort_by(|a, b| rms(b).total_cmp(&rms(a)));
}
