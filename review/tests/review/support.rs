//! Shared helpers: the dual-target test macro and a seeded generator of cases.

use fluxgate_model::{Angle, Layout, Orientation};

/// Declares a test that runs natively under `cargo test` and in the browser under
/// `wasm-bindgen-test`.
macro_rules! review_test {
    ($(#[$meta:meta])* fn $name:ident() $body:block) => {
        $(#[$meta])*
        #[cfg_attr(not(target_arch = "wasm32"), test)]
        #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
        fn $name() $body
    };
}

/// SplitMix64, for reproducible random cases independent of the engine's own generator.
pub struct Cases(u64);

impl Cases {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }

    pub fn degrees(&mut self, lo: f64, hi: f64) -> Angle {
        Angle::from_degrees(self.uniform(lo, hi))
    }

    /// α, φ anywhere, θ in [2°, 178°].
    pub fn orientation(&mut self) -> Orientation {
        Orientation {
            azimuth: self.degrees(0.0, 360.0),
            zenith: self.degrees(2.0, 178.0),
            visir: self.degrees(0.0, 360.0),
        }
    }

    /// β up to ±60°, deviations up to ±3°.
    pub fn layout(&mut self) -> Layout {
        Layout {
            beta1: self.degrees(-60.0, 60.0),
            beta2: self.degrees(-60.0, 60.0),
            dbeta1: self.degrees(-3.0, 3.0),
            dbeta2: self.degrees(-3.0, 3.0),
            delta_x: self.degrees(-3.0, 3.0),
            delta_y: self.degrees(-3.0, 3.0),
            lambda: self.degrees(-3.0, 3.0),
            epsilon: self.degrees(-3.0, 3.0),
            ..Layout::ORTHOGONAL
        }
    }
}

/// A tilted layout as drawn, the one most tests review.
pub fn drawing() -> Layout {
    Layout::tilted(Angle::from_degrees(40.0), Angle::from_degrees(-35.0))
}
