//! The whole model per row: forward (`simulate`) then inverse (`survey`), for each recovery
//! method, on a fixed set of 1024 well-spread orientations and dips, with a tilted layout
//! that has every deviation. Reported per row (`Throughput::Elements`); the forward model
//! alone and the inverse alone are measured too, to show where the time goes.
//!
//! `cargo bench -p fluxgate-model --bench pipeline -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_main};
use fluxgate_model::{Angle, Field, Layout, Method, Orientation, Recovery, forward, survey};

/// Rows per iteration.
const ROWS: usize = 1024;

/// The paper's case: both fluxgates tilted, every small deviation present.
fn layout() -> Layout {
    Layout {
        beta1: Angle::from_degrees(40.0),
        beta2: Angle::from_degrees(-35.0),
        dbeta1: Angle::from_degrees(0.5),
        dbeta2: Angle::from_degrees(-0.3),
        delta_x: Angle::from_degrees(0.2),
        delta_y: Angle::from_degrees(-0.4),
        lambda: Angle::from_degrees(0.15),
        epsilon: Angle::from_degrees(-0.25),
        ..Layout::ORTHOGONAL
    }
}

/// `ROWS` orientations and fields from a fixed linear congruential generator: α and φ over
/// the full turn, θ in [1°, 179°], ν in [−85°, 85°] — no vertical tool, no magnetic pole,
/// so every row takes the full path through the solver.
fn cases() -> Vec<(Orientation, Field)> {
    let mut state: u64 = 0x2545_F491_4F6C_DD1D;
    let mut unit = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1_u64 << 53) as f64
    };
    (0..ROWS)
        .map(|_| {
            let orientation =
                Orientation::from_degrees(360.0 * unit(), 1.0 + 178.0 * unit(), 360.0 * unit());
            (orientation, Field::from_dip_degrees(-85.0 + 170.0 * unit()))
        })
        .collect()
}

fn pipeline(c: &mut Criterion) {
    let layout = layout();
    let cases = cases();
    let mut group = c.benchmark_group("pipeline");
    group.throughput(Throughput::Elements(ROWS as u64));

    group.bench_function("simulate only", |b| {
        b.iter(|| {
            for (orientation, field) in &cases {
                black_box(forward::simulate(
                    black_box(orientation),
                    black_box(field),
                    &layout,
                ));
            }
        });
    });

    let readings: Vec<_> = cases
        .iter()
        .map(|(orientation, field)| forward::simulate(orientation, field, &layout))
        .collect();
    for method in Method::ALL {
        let recovery = Recovery::new(method, &layout).expect("the layout suits every method");
        group.bench_with_input(
            BenchmarkId::new("survey only", method.name()),
            &recovery,
            |b, recovery| {
                b.iter(|| {
                    for readings in &readings {
                        black_box(survey(black_box(readings), recovery).ok());
                    }
                });
            },
        );
        group.bench_with_input(
            BenchmarkId::new("simulate+survey", method.name()),
            &recovery,
            |b, recovery| {
                b.iter(|| {
                    for (orientation, field) in &cases {
                        let readings =
                            forward::simulate(black_box(orientation), black_box(field), &layout);
                        // Every row solves: the cases avoid the vertical and the poles.
                        black_box(survey(&readings, recovery).ok());
                    }
                });
            },
        );
    }
    group.finish();
}

/// Criterion's registration; `criterion_group!` defines an undocumented `pub fn`.
#[allow(missing_docs)]
mod registration {
    criterion::criterion_group!(benches, super::pipeline);
}
criterion_main!(registration::benches);
