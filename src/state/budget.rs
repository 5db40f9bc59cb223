//! The tolerance budget's inputs, as plain state: each term's 1σ, the method, the trials, the
//! seed, the θ range and the dip — with their address keys (`tol_<term>`, `budget_method`,
//! `budget_samples`, `budget_seed`, `budget_theta=lo:hi`, `budget_dip=field|ν`). Running a
//! budget is [`crate::budget_job`]'s.

use fluxgate_model::Method;
use fluxgate_review::{BudgetSpec, Term, Tolerance};

use crate::lang::tx;
use crate::params::Params;
use crate::value::{named, number_in, whole_in};

use super::setting::{Setting, apart, name_apart, number_apart};

/// The trials a budget may run, as the budget panel allows.
pub const SAMPLES: std::ops::RangeInclusive<u32> = 100..=1_000_000;

/// The largest 1σ the budget panel takes for `term`: the engine's ([`Term::max_sigma`]),
/// 10° for a layout angle, 0.1 of the field for a noise or a bias, 0.1 for a scale.
#[must_use]
pub const fn max_sigma(term: Term) -> f64 {
    term.max_sigma()
}

/// The budget panel's inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BudgetSettings {
    /// 1σ per term, in [`Term::ALL`] order (degrees; fractions for the noises).
    pub sigma: [f64; Term::COUNT],
    /// The method.
    pub method: Method,
    /// Trials.
    pub samples: u32,
    /// Seed.
    pub seed: u64,
    /// θ range, degrees.
    pub theta: [f64; 2],
    /// Whether the dip is the field's ν (else [`BudgetSettings::dip`]).
    pub dip_from_field: bool,
    /// The dip when not the field's, degrees.
    pub dip: f64,
}

impl Default for BudgetSettings {
    fn default() -> Self {
        let preset = Tolerance::mwd_grade();
        Self {
            sigma: Term::ALL.map(|t| preset.sigma(t)),
            method: Method::Exact,
            samples: 100_000,
            seed: 1,
            theta: [5.0, 175.0],
            dip_from_field: true,
            dip: 70.0,
        }
    }
}

impl BudgetSettings {
    /// The address settings: `tol_<term>`, `budget_method`, `budget_samples`, `budget_seed`,
    /// `budget_theta`, `budget_dip`.
    pub const SETTINGS: &[Setting<Self>] = &[
        Setting::Family {
            prefix: "tol_",
            member: "term",
            apply: |b, name, v| {
                let i = Term::ALL.iter().position(|t| t.name() == name)?;
                let expected = match Term::ALL[i] {
                    Term::Layout(_) => tx("a 1σ from 0 to 10 (degrees)"),
                    Term::Channel(key) if key.is_scale() => {
                        tx("a 1σ from 0 to 0.1 (a scale error)")
                    }
                    _ => tx("a 1σ from 0 to 0.1 (a fraction of the field)"),
                };
                let max = max_sigma(Term::ALL[i]);
                Some(number_in(v, &(0.0..=max), expected).map(|x| b.sigma[i] = x))
            },
            write: |b, d| {
                Term::ALL
                    .into_iter()
                    .zip(b.sigma.into_iter().zip(d.sigma))
                    .filter_map(|(t, (x, d))| number_apart(x, d).map(|x| (t.name(), x)))
                    .collect()
            },
        },
        Setting::one(
            "budget_method",
            |b, v| {
                named(
                    v,
                    &Method::ALL,
                    Method::name,
                    tx("exact, paper, nominal or orthogonal"),
                )
                .map(|m| b.method = m)
            },
            |b, d| name_apart(b.method, d.method, Method::name),
        ),
        Setting::one(
            "budget_samples",
            |b, v| {
                whole_in(
                    v,
                    &SAMPLES,
                    tx("a whole number of trials from 100 to 1000000"),
                )
                .map(|n| b.samples = n)
            },
            |b, d| apart(b.samples, d.samples),
        ),
        Setting::one(
            "budget_seed",
            |b, v| {
                whole_in(
                    v,
                    &(0..=u64::MAX),
                    tx("a whole number from 0 to 18446744073709551615"),
                )
                .map(|s| b.seed = s)
            },
            |b, d| apart(b.seed, d.seed),
        ),
        Setting::one(
            "budget_theta",
            |b, v| {
                v.split_once(':')
                    .and_then(|(lo, hi)| {
                        Some((lo.trim().parse::<f64>().ok()?, hi.trim().parse().ok()?))
                    })
                    .filter(|&(lo, hi)| (0.0..=hi).contains(&lo) && hi <= 180.0)
                    .map(|(lo, hi)| b.theta = [lo, hi])
                    .ok_or(tx("lo:hi, inclinations in degrees with 0 ≤ lo ≤ hi ≤ 180"))
            },
            |b, d| {
                let [lo, hi] = b.theta;
                (b.theta.map(f64::to_bits) != d.theta.map(f64::to_bits))
                    .then(|| format!("{lo}:{hi}"))
            },
        ),
        Setting::one(
            "budget_dip",
            |b, v| {
                if v == "field" {
                    b.dip_from_field = true;
                    return Ok(());
                }
                number_in(v, &(-90.0..=90.0), tx("field, or a dip from -90 to 90 (°)")).map(|dip| {
                    b.dip_from_field = false;
                    b.dip = dip;
                })
            },
            // The dip is written whenever it is not the field's, so a link keeps it.
            |b, _| (!b.dip_from_field).then(|| b.dip.to_string()),
        ),
    ];

    /// The method.
    #[must_use]
    pub const fn method(&self) -> Method {
        self.method
    }

    /// The tolerance; a negative or non-finite 1σ (which the inputs do not allow) is zero.
    #[must_use]
    pub fn tolerance(&self) -> Tolerance {
        let mut t = Tolerance::ZERO;
        for (term, sigma) in Term::ALL.into_iter().zip(self.sigma) {
            let _ = t.set(term, sigma);
        }
        t
    }

    /// The engine's spec for these inputs, the believed layout of `params`.
    #[must_use]
    pub fn spec(&self, params: &Params) -> BudgetSpec {
        BudgetSpec {
            believed: params.believed_layout(),
            tolerance: self.tolerance(),
            method: self.method,
            samples: u64::from(self.samples),
            seed: self.seed,
            theta_deg: (self.theta[0], self.theta[1]),
            dip_deg: if self.dip_from_field {
                params.dip
            } else {
                self.dip
            },
        }
    }
}
