//! Shared helpers: a seeded generator for sweeps (proptest does not run on wasm32, so the
//! same properties are swept here with a fixed seed), and the dual-target test macro.

use fluxgate_model::{Angle, Field, Layout, Orientation};

/// Declares a test that runs natively under `cargo test` and in the browser under
/// `wasm-bindgen-test`.
macro_rules! model_test {
    ($(#[$meta:meta])* fn $name:ident() $body:block) => {
        $(#[$meta])*
        #[cfg_attr(not(target_arch = "wasm32"), test)]
        #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
        fn $name() $body
    };
}

/// How many random cases each sweep draws.
pub const CASES: usize = 2000;

/// SplitMix64: a tiny, well-studied generator; enough for reproducible sweeps without a
/// dependency that would have to build for wasm32.
pub struct Sweep(u64);

impl Sweep {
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
        #[allow(clippy::cast_precision_loss)] // 53 random bits, exactly representable
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }

    /// One of `items`, uniformly.
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        let len = u64::try_from(items.len()).expect("a short list");
        items[usize::try_from(self.next_u64() % len).expect("an index below len")]
    }

    fn degrees(&mut self, lo: f64, hi: f64) -> Angle {
        Angle::from_degrees(self.uniform(lo, hi))
    }

    /// α in [0, 360), θ in [1°, 179°], φ in [0, 360): the round-trip domain.
    pub fn orientation(&mut self) -> Orientation {
        Orientation {
            azimuth: self.degrees(0.0, 360.0),
            zenith: self.degrees(1.0, 179.0),
            visir: self.degrees(0.0, 360.0),
        }
    }

    /// ν in ±85°.
    pub fn field(&mut self) -> Field {
        Field {
            dip: self.degrees(-85.0, 85.0),
        }
    }

    /// β up to ±60°, deviations up to ±5°.
    pub fn layout(&mut self) -> Layout {
        Layout {
            dbeta1: self.degrees(-5.0, 5.0),
            dbeta2: self.degrees(-5.0, 5.0),
            delta_x: self.degrees(-5.0, 5.0),
            delta_y: self.degrees(-5.0, 5.0),
            lambda: self.degrees(-5.0, 5.0),
            epsilon: self.degrees(-5.0, 5.0),
            ..self.tilted_layout()
        }
    }

    /// β up to ±60°, no deviations.
    pub fn tilted_layout(&mut self) -> Layout {
        Layout::tilted(self.degrees(-60.0, 60.0), self.degrees(-60.0, 60.0))
    }
}

/// `|a − b|` as a wrapped angle, in radians.
pub fn angle_error(a: Angle, b: Angle) -> f64 {
    a.difference(b).radians().abs()
}

/// The model's accuracy promise for recovered angles.
pub const ANGLE_TOLERANCE_RAD: f64 = 1e-9;
