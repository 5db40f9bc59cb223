//! Scalar functions used by the model, always from `libm`.
//!
//! Using `libm` on every target (rather than `std`'s platform maths) keeps the crate `no_std`
//! and makes results bit-identical natively, in the browser and on a microcontroller.

/// Sine of `x` radians.
#[inline]
pub(crate) fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// Cosine of `x` radians.
#[inline]
pub(crate) fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// Four-quadrant arctangent of `y / x`, in (−π, π].
#[inline]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// `√(x² + y²)` without overflow or underflow in the squares.
#[inline]
pub(crate) fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// Absolute value.
#[inline]
pub(crate) fn abs(x: f64) -> f64 {
    libm::fabs(x)
}

/// Square root.
#[inline]
pub(crate) fn sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}

/// `x` wrapped into `[0, period)`; never returns `period` itself (rounding near zero from
/// below would otherwise give exactly `period`), nor `-0.0` (it prints as "-0").
#[inline]
pub(crate) fn wrap(x: f64, period: f64) -> f64 {
    // `fmod` is exact, and so are these shortcuts for the common cases (`fmod` was 2–3 % of the
    // CLI's `solve`): `fmod(x, p) = x` when `|x| < p`, and `x − p` when
    // `p ≤ x < 2p` (Sterbenz: no rounding). `wrap_matches_fmod` below holds them to `fmod`.
    let mut r = if abs(x) < period {
        x
    } else if x >= period && x < 2.0 * period {
        x - period
    } else {
        libm::fmod(x, period)
    };
    if r < 0.0 {
        r += period;
    }
    // `+ 0.0` turns −0.0 into +0.0 and leaves every other value alone.
    if r >= period { 0.0 } else { r + 0.0 }
}

#[cfg(test)]
mod tests {
    use core::f64::consts::TAU;

    use super::wrap;

    /// `wrap` as it was before its shortcuts: `fmod` for every `x`.
    fn wrap_by_fmod(x: f64, period: f64) -> f64 {
        let mut r = libm::fmod(x, period);
        if r < 0.0 {
            r += period;
        }
        if r >= period { 0.0 } else { r + 0.0 }
    }

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    #[test]
    fn wrap_matches_fmod_at_the_edges() {
        for period in [360.0, TAU] {
            let below = |x: f64| f64::from_bits(x.to_bits() - 1);
            let edges = [
                0.0,
                -0.0,
                f64::MIN_POSITIVE,
                -f64::MIN_POSITIVE,
                5e-324,
                -5e-324,
                -1e-20,
                below(period),
                period,
                -period,
                -below(period),
                below(2.0 * period),
                2.0 * period,
                -2.0 * period,
                3.5 * period,
                -3.5 * period,
                1e300,
                -1e300,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NAN,
            ];
            for x in edges {
                let (got, want) = (wrap(x, period), wrap_by_fmod(x, period));
                assert!(
                    same(got, want),
                    "wrap({x:e}, {period}) = {got:e}, fmod gives {want:e}"
                );
            }
        }
    }

    // Native only: proptest does not run on wasm32 (the edges above run there too).
    #[cfg(not(target_arch = "wasm32"))]
    proptest::proptest! {
        /// Bit for bit the same as `fmod` wherever the shortcuts apply and beyond them.
        #[test]
        fn wrap_matches_fmod(x in -1500.0..1500.0_f64, bits in proptest::prelude::any::<u64>()) {
            for period in [360.0, TAU] {
                for x in [x, x / 100.0, f64::from_bits(bits)] {
                    let (got, want) = (wrap(x, period), wrap_by_fmod(x, period));
                    proptest::prop_assert!(same(got, want), "wrap({x:e}, {period}) = {got:e}, fmod gives {want:e}");
                }
            }
        }
    }
}
