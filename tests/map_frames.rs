//! The map tab while a slider is dragged (issue 18): dragging φ, the map shown says which state
//! it is of until it has caught up, and ends equal to the final state's map made from scratch.
//! And a probe that drags α and φ with the pointer, as the e2e's analysis suite does in the
//! page, and prints the app's own CPU per moved frame (`cargo test --release -p fluxgate-lab
//! --test map_frames -- --ignored --nocapture --test-threads=1`; the debug profile's model is
//! many times slower than the page's).
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::analysis::{ErrorMap, Pace};
use fluxgate_lab::app::FrameTime;
use fluxgate_lab::{FluxgateLab, Param, Params};
use fluxgate_model::Method;

mod support;

/// The 1° map of `params` made from scratch.
fn refined(params: &Params) -> ErrorMap {
    let mut map = ErrorMap::default();
    let pace = Pace::Free {
        budget_ms: 1e9,
        clock: &fluxgate_lab::clock::now_ms,
    };
    while !map.is_complete() {
        map.update(params, Method::Nominal, pace);
    }
    map
}

/// Dragging φ with the map shown: on every dragged frame the line under the map says which
/// state the map shown is of whenever it is not the current one (and it is not, in the debug
/// profile, on most frames: a map of a new φ takes many frames' slices there); after letting
/// go the map is the final φ's, cell for cell the map made from scratch.
#[test]
fn dragging_phi_says_which_state_the_map_is_of_and_ends_at_the_final_map() {
    let mut harness = support::lab_at(
        "#analysis=map&map_method=nominal&cal_dbeta1=0.5&phi=30",
        egui::vec2(1440.0, 900.0),
    );
    let mut behind = 0;
    drag(&mut harness, (Param::Phi, 0.4), 20, |harness| {
        let app = harness.state();
        let shown = app.panels.map.map.shown_params().expect("a map is shown");
        let said = format!(
            "Catching up with the sliders: the map shown is of an earlier setting (φ {:.1}°",
            shown.phi
        );
        if harness.query_by_label_contains(&said).is_some() {
            behind += 1;
        } else {
            assert!(
                harness
                    .query_by_label_contains("Refining… (4° cells shown)")
                    .is_some(),
                "the map shown is the current state's coarse map, or says which state it is of"
            );
        }
    });
    assert!(behind > 0, "the map was behind the slider on some frame");
    for _ in 0..400 {
        if harness.state().panels.map.map.is_complete() {
            break;
        }
        harness.step();
    }
    let app = harness.state();
    let params = app.state.params;
    assert!(
        (params.phi - 30.0).abs() > 100.0,
        "φ moved (to {}°)",
        params.phi
    );
    let map = &app.panels.map.map;
    assert!(map.is_complete() && map.is_for(&params));
    let afresh = refined(&params);
    assert_eq!(map.cells().0, afresh.cells().0);
    assert_eq!(map.summary(), afresh.summary());
    assert!(
        harness
            .query_by_label_contains("1° cells at the current φ and ν")
            .is_some()
    );
}

/// Where `param`'s slider was drawn.
fn slider(harness: &Harness<'_, FluxgateLab>, param: Param) -> egui::Rect {
    harness
        .state()
        .panels
        .controls
        .slider_rects
        .iter()
        .find(|(p, _)| *p == param)
        .map(|(_, r)| *r)
        .expect("the slider is drawn")
}

/// Drags `param`'s slider from its left end over `reach` of its rail in `steps` frames, the
/// button held throughout, and lets go; one frame per step, `each` called after each frame
/// with the button held.
fn drag(
    harness: &mut Harness<'_, FluxgateLab>,
    (param, reach): (Param, f32),
    steps: u32,
    mut each: impl FnMut(&Harness<'_, FluxgateLab>),
) {
    let rail = slider(harness, param);
    let x0 = rail.left() + 6.0;
    let (x1, y) = (x0 + reach * (rail.width() - 12.0), rail.center().y);
    let at = |i: u32| {
        #[allow(clippy::cast_precision_loss)]
        let t = i as f32 / steps as f32;
        egui::pos2(x0 + t * (x1 - x0), y)
    };
    let press = |pressed: bool, pos| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    };
    harness.event(egui::Event::PointerMoved(at(0)));
    harness.step();
    harness.event(press(true, at(0)));
    harness.step();
    for i in 1..=steps {
        harness.event(egui::Event::PointerMoved(at(i)));
        harness.step();
        each(harness);
    }
    harness.event(press(false, at(steps)));
    harness.step();
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len().saturating_sub(1) / 2)
        .copied()
        .unwrap_or(f64::NAN)
}

/// The frames of the last drag in which a parameter moved; prints the medians of the app's CPU
/// on them and of its parts (`panel`: what the analysis panel shows).
fn print_moved(harness: &Harness<'_, FluxgateLab>, what: &str, panel: &str) -> Vec<FrameTime> {
    let moved: Vec<_> = harness
        .state()
        .frame_times()
        .samples()
        .iter()
        .filter(|f| f.changed)
        .copied()
        .collect();
    assert!(moved.len() > 30, "{} moved frames", moved.len());
    let of = |f: fn(&FrameTime) -> f64| median(moved.iter().map(f).collect());
    println!(
        "{what} dragged: {} moved frames, app CPU median {:.3} ms (controls {:.3}, {panel} \
         {:.3}, view {:.3}, glue {:.3}), passes median {:.0}",
        moved.len(),
        of(|f| f.total_ms),
        of(|f| f.controls_ms),
        of(|f| f.readouts_ms),
        of(|f| f.view_ms),
        of(|f| f.glue_ms),
        of(|f| f64::from(f.passes)),
    );
    moved
}

/// Prints the median of the app's CPU per moved frame, and of its parts, dragging α and then φ
/// with the map tab shown. Asserts only that frames moved.
#[test]
#[ignore = "a measurement: prints times; meaningful in the release profile"]
fn probe_cpu_per_dragged_frame_with_the_map() {
    let mut harness = support::lab_at(
        "#analysis=map&map_method=nominal&cal_dbeta1=0.5&phi=30",
        egui::vec2(1440.0, 900.0),
    );
    harness.run();
    for param in [Param::Alpha, Param::Phi, Param::Alpha, Param::Phi] {
        harness.state_mut().clear_frame_times();
        drag(&mut harness, (param, 1.0), 120, |_| {});
        let moved = print_moved(&harness, &format!("{param:?}"), "analysis panel");
        #[allow(clippy::cast_precision_loss)]
        let mean = |f: fn(&FrameTime) -> f64| moved.iter().map(f).sum::<f64>() / moved.len() as f64;
        println!(
            "  means: total {:.3}, analysis panel {:.3}; frames of 2+ passes: {}",
            mean(|f| f.total_ms),
            mean(|f| f.readouts_ms),
            moved.iter().filter(|f| f.passes > 1).count()
        );
        if std::env::var_os("MAP_FRAMES_EACH").is_some() {
            for f in &moved {
                print!("{:.1}/{:.1} ", f.total_ms, f.readouts_ms);
            }
            println!();
        }
        harness.run();
    }
}

/// Prints what the coarse map of a new φ costs alone, computed whole (as when nothing is held).
#[test]
#[ignore = "a measurement"]
fn probe_coarse_map_alone() {
    use fluxgate_lab::analysis::{ErrorMap, Pace};
    use fluxgate_lab::clock::now_ms;
    let mut map = ErrorMap::default();
    let mut params = fluxgate_lab::Params::default();
    let mut times = Vec::new();
    for i in 0..200 {
        params.phi = 30.0 + f64::from(i) * 0.7;
        let t = now_ms();
        let pace = Pace::Free {
            budget_ms: 0.0,
            clock: &now_ms,
        };
        map.update(&params, fluxgate_model::Method::Nominal, pace);
        times.push(now_ms() - t);
    }
    println!("coarse map of a new φ: median {:.3} ms", median(times));
}

/// Prints the median of the app's CPU per moved frame, and of its parts, dragging α with the
/// Readouts tab shown, as the e2e's budget drag does in the page (`#alpha=30&theta=60`); the
/// address can be changed with `MAP_FRAMES_ADDRESS`. Asserts only that frames moved.
#[test]
#[ignore = "a measurement: prints times; meaningful in the release profile"]
fn probe_cpu_per_dragged_frame_with_the_readouts() {
    let address =
        std::env::var("MAP_FRAMES_ADDRESS").unwrap_or_else(|_| "#alpha=30&theta=60".to_owned());
    let mut harness = support::lab_at(&address, egui::vec2(1440.0, 900.0));
    harness.run();
    let rounds: u32 = std::env::var("MAP_FRAMES_ROUNDS")
        .ok()
        .and_then(|r| r.parse().ok())
        .unwrap_or(4);
    for _ in 0..rounds {
        harness.state_mut().clear_frame_times();
        drag(&mut harness, (Param::Alpha, 0.9), 180, |_| {});
        print_moved(&harness, "α", "readouts");
        harness.run();
    }
}
