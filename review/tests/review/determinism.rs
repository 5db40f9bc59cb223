//! Same inputs and seed, same bits: twice in one run, and natively against wasm32 (both
//! targets run this file and must reproduce the same fingerprint, taken natively).

use fluxgate_model::Method;
use fluxgate_review::{BudgetSpec, Tolerance, Trials, budget, contributions};

use crate::support::drawing;

fn spec(seed: u64) -> BudgetSpec {
    BudgetSpec {
        believed: drawing(),
        tolerance: Tolerance::mwd_grade(),
        method: Method::Exact,
        samples: 3_000,
        seed,
        ..BudgetSpec::default()
    }
}

/// FNV-1a over the bits of every number a budget reports, and of every trial's errors.
fn fingerprint(spec: &BudgetSpec) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |x: f64| {
        for byte in x.to_bits().to_le_bytes() {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0100_0000_01b3);
        }
    };
    let summary = budget(spec).unwrap();
    for line in summary.quantities {
        eat(line.samples as f64);
        let s = line.stats.unwrap();
        for x in [
            s.mean, s.std, s.rms, s.p50_abs, s.p95_abs, s.p99_abs, s.max_abs,
        ] {
            eat(x);
        }
        eat(line.linear_rms.unwrap());
    }
    for trial in Trials::new(spec, false).unwrap() {
        eat(trial.orientation.azimuth.radians());
        eat(trial.orientation.zenith.radians());
        eat(trial.orientation.visir.radians());
        for e in trial.errors.to_array() {
            eat(e.unwrap_or(f64::NAN));
        }
    }
    for row in contributions(&BudgetSpec {
        samples: 500,
        ..*spec
    })
    .unwrap()
    {
        eat(row.azimuth.stats.unwrap().rms);
        eat(row.zenith.linear_rms.unwrap());
    }
    hash
}

/// Taken natively (x86_64 Linux); wasm32 in headless Chromium must give the same.
const FINGERPRINT_SEED_42: u64 = 0x18e3_362a_812f_4ecb;

review_test! {
    fn the_same_seed_gives_the_same_bits_on_every_target() {
        let first = fingerprint(&spec(42));
        assert_eq!(first, fingerprint(&spec(42)), "twice in one run");
        assert_ne!(first, fingerprint(&spec(43)), "another seed, other numbers");
        assert_eq!(first, FINGERPRINT_SEED_42, "fingerprint {first:#018x}");
    }
}
