//! Criterion benchmarks of the review engine: a 100 000-trial tolerance budget (Monte Carlo
//! with the linearised figure, as `fluxgate budget` runs it), and a 1° (α, θ) error map.
//!
//! `cargo bench -p fluxgate-review --bench budget`

use criterion::{Criterion, criterion_main};
use fluxgate_model::{Angle, Layout, Method};
use fluxgate_review::{BudgetSpec, Grid, Instrument, Span, Tolerance, budget, sweep};

fn tilted() -> Layout {
    Layout::tilted(Angle::from_degrees(40.0), Angle::from_degrees(-35.0))
}

fn budget_100k(c: &mut Criterion) {
    let spec = BudgetSpec {
        believed: tilted(),
        tolerance: Tolerance::mwd_grade(),
        method: Method::Exact,
        ..BudgetSpec::default()
    };
    let mut group = c.benchmark_group("budget");
    group.sample_size(10);
    group.bench_function("100k trials, mwd-grade, exact", |b| {
        b.iter(|| budget(&spec).expect("a valid spec"));
    });
    group.finish();
}

fn map_1deg(c: &mut Criterion) {
    let built = Layout {
        dbeta1: Angle::from_degrees(0.2),
        delta_x: Angle::from_degrees(0.1),
        ..tilted()
    };
    let instrument = Instrument::new(Method::Nominal, &built, &tilted()).expect("usable");
    let span = |s: &str| s.parse::<Span>().expect("a span");
    let grid = Grid::new(
        span("0.5:359.5:1"),
        span("0.5:179.5:1"),
        span("0"),
        span("70"),
    )
    .expect("a small grid");
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    group.bench_function("map 360 x 180 (1 deg cells)", |b| {
        b.iter(|| {
            sweep(&instrument, &grid)
                .filter_map(|(_, o)| o.errors.azimuth)
                .fold(0.0_f64, |w, e| w.max(e.abs()))
        });
    });
    group.finish();
}

/// Criterion's registration; `criterion_group!` defines an undocumented `pub fn`.
#[allow(missing_docs)]
mod registration {
    criterion::criterion_group!(benches, super::budget_100k, super::map_1deg);
}
criterion_main!(registration::benches);
