//! Criterion benchmarks of the review engine: a 100 000-trial tolerance budget (Monte Carlo
//! with the linearised figure, as `fluxgate budget` runs it), a 1° (α, θ) error map and the lab's
//! 4° one, a 24-station stand calibration of the twelve fluxgate terms, and a 200-station field
//! one.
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
    // The lab's coarse map (4° cells), drawn while a slider the map depends on is dragged.
    let coarse =
        Grid::new(span("2:358:4"), span("2:178:4"), span("0"), span("70")).expect("a small grid");
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    for (name, grid) in [
        ("map 360 x 180 (1 deg cells)", &grid),
        ("map 90 x 45 (4 deg cells)", &coarse),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                sweep(&instrument, grid)
                    .filter_map(|(_, o)| o.errors.azimuth)
                    .fold(0.0_f64, |w, e| w.max(e.abs()))
            });
        });
    }
    group.finish();
}

fn stand_fit_24(c: &mut Criterion) {
    use fluxgate_model::{Field, Orientation, Readings, Vector, forward};
    use fluxgate_review::Draws;
    use fluxgate_review::calibrate::{FitKey, StandStation, calibrate_stand};
    let nominal = Layout::tilted(Angle::from_degrees(35.0), Angle::from_degrees(35.0));
    let mut built = nominal;
    for (key, offset) in FitKey::STAND_DEFAULT.into_iter().zip([
        0.8, -0.5, 0.3, -0.4, 0.2, 0.35, 0.004, -0.003, 0.002, 0.006, -0.004, 0.003,
    ]) {
        match key {
            FitKey::Layout(k) => *built.get_mut(k) = built.get(k) + Angle::from_degrees(offset),
            FitKey::Channel(k) => *built.channels.get_mut(k) += offset,
        }
    }
    let mut draws = Draws::new(5);
    let mut noise = || glam::DVec3::new(draws.normal(), draws.normal(), draws.normal()) * 2e-4;
    let mut stations = Vec::new();
    for theta in [30.0, 90.0, 150.0] {
        for k in 0..8 {
            let k = f64::from(k);
            let orientation = Orientation::from_degrees(20.0 + 45.0 * k, theta, 45.0 * k);
            let dip = Angle::from_degrees(60.0);
            let exact = forward::simulate(&orientation, &Field { dip }, &built);
            stations.push(StandStation {
                orientation,
                dip,
                readings: Readings {
                    gravity: Vector::new(exact.gravity.components() + noise()),
                    fluxgates: Vector::new(exact.fluxgates.components() + noise()),
                },
            });
        }
    }
    // The field mode: 200 stations at orientations the fit is not told.
    let field: Vec<Readings> = (0..200_u32)
        .map(|k| {
            let k = f64::from(k);
            let orientation = Orientation::from_degrees(
                (k * 137.5) % 360.0,
                10.0 + (k * 61.8) % 160.0,
                (k * 97.3) % 360.0,
            );
            let exact = forward::simulate(
                &orientation,
                &Field {
                    dip: Angle::from_degrees(60.0),
                },
                &built,
            );
            Readings {
                gravity: Vector::new(exact.gravity.components() + noise()),
                fluxgates: Vector::new(exact.fluxgates.components() + noise()),
            }
        })
        .collect();
    let mut group = c.benchmark_group("calibrate");
    group.bench_function("stand, 24 stations, 12 terms", |b| {
        b.iter(|| calibrate_stand(&nominal, &FitKey::STAND_DEFAULT, &stations).expect("fits"));
    });
    group.sample_size(10);
    group.bench_function("field, 200 stations, 12 terms + 200 azimuths", |b| {
        b.iter(|| {
            fluxgate_review::calibrate::calibrate_field(
                &nominal,
                &FitKey::STAND_DEFAULT,
                &field,
                fluxgate_review::calibrate::DipInput::Known(Angle::from_degrees(60.0)),
            )
            .expect("fits")
        });
    });
    group.finish();
}

/// Criterion's registration; `criterion_group!` defines an undocumented `pub fn`.
#[allow(missing_docs)]
mod registration {
    criterion::criterion_group!(
        benches,
        super::budget_100k,
        super::map_1deg,
        super::stand_fit_24
    );
}
criterion_main!(registration::benches);
