//! The review engine's speed in the browser: a probe that prints figures, not a timed test
//! (it asserts nothing about time). Native figures come from criterion
//! (`cargo bench -p fluxgate-review --bench budget`).
//!
//! `wasm-pack test --release --headless --chrome review --test browser_speed -- --include-ignored --nocapture`

#![cfg(target_arch = "wasm32")]

use fluxgate_model::{Angle, Layout, Method};
use fluxgate_review::{BudgetSpec, Grid, Instrument, Span, Tolerance, budget, sweep};
use wasm_bindgen_test::{console_log, wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or_else(js_sys::Date::now, |p| p.now())
}

fn tilted() -> Layout {
    Layout::tilted(Angle::from_degrees(40.0), Angle::from_degrees(-35.0))
}

/// The best of `runs` wall-clock times of `work`, in milliseconds.
fn best_of(runs: usize, mut work: impl FnMut()) -> f64 {
    (0..runs)
        .map(|_| {
            let start = now_ms();
            work();
            now_ms() - start
        })
        .fold(f64::INFINITY, f64::min)
}

#[wasm_bindgen_test]
#[ignore = "a speed probe: run in release, see the module doc"]
fn budget_and_map_speed_in_the_browser() {
    let spec = BudgetSpec {
        believed: tilted(),
        tolerance: Tolerance::mwd_grade(),
        method: Method::Exact,
        ..BudgetSpec::default()
    };
    let mut rms = 0.0;
    let budget_ms = best_of(3, || {
        rms = budget(&spec).unwrap().quantities[0].stats.unwrap().rms;
    });
    let built = Layout {
        dbeta1: Angle::from_degrees(0.2),
        ..tilted()
    };
    let instrument = Instrument::new(Method::Nominal, &built, &tilted()).unwrap();
    let span = |s: &str| s.parse::<Span>().unwrap();
    let grid = Grid::new(
        span("0.5:359.5:1"),
        span("0.5:179.5:1"),
        span("0"),
        span("70"),
    )
    .unwrap();
    let mut worst = 0.0_f64;
    let map_ms = best_of(3, || {
        worst = sweep(&instrument, &grid)
            .filter_map(|(_, o)| o.errors.azimuth)
            .fold(0.0, |w, e| w.max(e.abs()));
    });
    let evaluations_per_s = grid.len() as f64 / (map_ms / 1000.0);
    console_log!(
        "browser speed: budget 100000 trials (mwd-grade, exact, with the linearised figure) \
         {budget_ms:.0} ms (alpha rms {rms:.4}°); map 360x180 cells {map_ms:.1} ms = \
         {evaluations_per_s:.3e} model evaluations/s (worst |err alpha| {worst:.4}°)"
    );
}

#[wasm_bindgen_test]
#[ignore = "a speed probe: run in release, see the module doc"]
fn calibration_speed_in_the_browser() {
    use fluxgate_model::{Field, Orientation, Readings, Vector, forward};
    use fluxgate_review::Draws;
    use fluxgate_review::calibrate::{
        DipInput, FitKey, StandStation, calibrate_field, calibrate_stand, plan,
    };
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
    let mut noisy = |o: &Orientation| {
        let exact = forward::simulate(
            o,
            &Field {
                dip: Angle::from_degrees(60.0),
            },
            &built,
        );
        let mut n = || glam::DVec3::new(draws.normal(), draws.normal(), draws.normal()) * 2e-4;
        Readings {
            gravity: Vector::new(exact.gravity.components() + n()),
            fluxgates: Vector::new(exact.fluxgates.components() + n()),
        }
    };
    let stand: Vec<StandStation> = plan::classic_24()
        .iter()
        .map(|o| StandStation {
            orientation: *o,
            dip: Angle::from_degrees(60.0),
            readings: noisy(o),
        })
        .collect();
    let field: Vec<Readings> = (0..200_u32)
        .map(|k| {
            let k = f64::from(k);
            noisy(&Orientation::from_degrees(
                (k * 137.5) % 360.0,
                10.0 + (k * 61.8) % 160.0,
                (k * 97.3) % 360.0,
            ))
        })
        .collect();
    let stand_ms = best_of(5, || {
        calibrate_stand(&nominal, &FitKey::STAND_DEFAULT, &stand).unwrap();
    });
    let field_ms = best_of(3, || {
        calibrate_field(
            &nominal,
            &FitKey::STAND_DEFAULT,
            &field,
            DipInput::Known(Angle::from_degrees(60.0)),
        )
        .unwrap();
    });
    console_log!(
        "browser speed: stand fit 24 stations x 12 terms {stand_ms:.2} ms; field fit 200 \
         stations (12 terms + 200 azimuths) {field_ms:.0} ms"
    );
}
