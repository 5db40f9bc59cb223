//! The random numbers of a Monte Carlo run: a seeded PCG stream turned into uniforms and
//! normals with integer arithmetic and `libm` only, so that a seed gives the same numbers,
//! bit for bit, natively and on wasm32.
//!
//! Normals come from the Box–Muller transform rather than `rand_distr`'s ziggurat: the
//! ziggurat's tail calls `ln`/`exp` through `num-traits`, which switches to the platform's
//! maths library whenever any crate in the build enables `num-traits/std` (as the native
//! test build does), and the platform's `ln` is not `libm`'s on every last bit.

use core::f64::consts::TAU;

use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// A seeded source of uniforms and standard normals.
#[derive(Clone, Debug)]
pub struct Draws {
    rng: Pcg64Mcg,
    spare: Option<f64>,
}

impl Draws {
    /// The stream for `seed`.
    #[must_use]
    pub fn new(seed: u64) -> Self {
        Self {
            rng: Pcg64Mcg::seed_from_u64(seed),
            spare: None,
        }
    }

    /// Uniform in `[0, 1)`, with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        (self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A standard normal (mean 0, variance 1). Box–Muller: each pair of uniforms gives two.
    pub fn normal(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        // 1 − u is in (0, 1]: ln never sees zero.
        let radius = libm::sqrt(-2.0 * libm::log(1.0 - self.uniform()));
        let turn = TAU * self.uniform();
        self.spare = Some(radius * libm::sin(turn));
        radius * libm::cos(turn)
    }
}
