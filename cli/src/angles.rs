//! The ranges the orientation and dip take, in degrees, wherever the CLI reads them (the
//! rows of `simulate`, the grids of `sweep`).
//!
//! θ is in [0, 180] and ν in [−90, 90]: a value outside is not another way of saying a
//! valid one (θ = 200 is not θ = 160 without turning α and φ too), so it is refused rather
//! than folded. α and φ wrap, so any finite value would do, but a 64-bit float of 1e20° has
//! no digits of a turn left: beyond ±[`MAX_TURN_DEG`] they are refused too.

/// The largest |α| or |φ| taken, degrees (a million degrees still keeps ~1e-10° of a turn):
/// the bound a layout file's angles have too.
pub const MAX_TURN_DEG: f64 = fluxgate_review::layout_file::MAX_ANGLE_DEG;

/// One of the four angles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Angle {
    /// α, the azimuth.
    Alpha,
    /// θ, the zenith angle.
    Theta,
    /// φ, the visir angle.
    Phi,
    /// ν, the dip.
    Dip,
}

impl Angle {
    /// The four, in the CSV's order.
    pub const ALL: [Self; 4] = [Self::Alpha, Self::Theta, Self::Phi, Self::Dip];

    /// Whether `deg` is a value this angle takes.
    #[must_use]
    pub fn takes(self, deg: f64) -> bool {
        match self {
            Self::Alpha | Self::Phi => deg.abs() <= MAX_TURN_DEG,
            Self::Theta => (0.0..=180.0).contains(&deg),
            Self::Dip => (-90.0..=90.0).contains(&deg),
        }
    }

    /// What is wrong with `deg`, if anything: e.g. `200.0 is outside 0 to 180 degrees (θ,
    /// the zenith angle)`.
    ///
    /// # Errors
    /// The message, naming the value.
    pub fn check(self, deg: f64) -> Result<(), String> {
        if self.takes(deg) {
            return Ok(());
        }
        let value = shown(deg);
        Err(match self {
            _ if !deg.is_finite() => format!("{value} is not a finite number of degrees"),
            Self::Alpha | Self::Phi => format!(
                "{value} is beyond ±{MAX_TURN_DEG:e} degrees ({}: angles wrap, but a 64-bit \
                 float this large has no digits of a turn left)",
                self.what()
            ),
            Self::Theta => format!("{value} is outside 0 to 180 degrees ({})", self.what()),
            Self::Dip => format!("{value} is outside -90 to 90 degrees ({})", self.what()),
        })
    }

    const fn what(self) -> &'static str {
        match self {
            Self::Alpha => "α, the azimuth",
            Self::Theta => "θ, the zenith angle",
            Self::Phi => "φ, the visir angle",
            Self::Dip => "ν, the magnetic dip",
        }
    }
}

/// A text for a message: its first 40 characters and `…` when longer (a flag's value can
/// be 128 kB).
#[must_use]
pub fn short(text: &str) -> String {
    fluxgate_review::shown::text(text)
}

/// A number for a message: short whatever its size (`1e300`, not three hundred digits).
#[must_use]
pub fn shown(x: f64) -> String {
    fluxgate_review::shown::number(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_messages() {
        assert!(Angle::Theta.takes(0.0) && Angle::Theta.takes(180.0));
        assert!(!Angle::Theta.takes(-1e-9) && !Angle::Theta.takes(f64::NAN));
        assert!(Angle::Alpha.takes(-1e6) && !Angle::Alpha.takes(1.000_001e6));
        assert!(!Angle::Dip.takes(95.0) && Angle::Dip.takes(-90.0));
        assert_eq!(
            Angle::Theta.check(200.0).unwrap_err(),
            "200 is outside 0 to 180 degrees (θ, the zenith angle)"
        );
        let e = Angle::Phi.check(1e20).unwrap_err();
        assert!(e.starts_with("1e20 is beyond ±1e6 degrees"), "{e}");
        assert_eq!(
            Angle::Dip.check(f64::INFINITY).unwrap_err(),
            "inf is not a finite number of degrees"
        );
        assert_eq!(shown(1e-300), "1e-300");
    }
}
