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
    let mut r = libm::fmod(x, period);
    if r < 0.0 {
        r += period;
    }
    // `+ 0.0` turns −0.0 into +0.0 and leaves every other value alone.
    if r >= period { 0.0 } else { r + 0.0 }
}
