//! The first frame's work natively (issue 18, the first frame): how many passes egui runs
//! for it and the app's CPU in them, at 1440×900 — a probe that prints and asserts nothing
//! about time (`cargo test --release -p fluxgate-lab --test first_frame -- --ignored
//! --nocapture`).
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)

use eframe::egui;
use egui_kittest::Harness;
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::clock::now_ms;

/// Prints the first three frames' passes and app CPU, and the wall time of the first step
/// (which includes egui's font set-up and the atlas).
#[test]
#[ignore = "a measurement: prints times"]
fn probe_the_first_frames() {
    for _ in 0..3 {
        let t = now_ms();
        let mut harness = Harness::builder()
            .with_size(egui::vec2(1440.0, 900.0))
            .wgpu()
            .build_eframe(|cc| FluxgateLab::new(cc));
        let built = now_ms() - t;
        let t = now_ms();
        harness.step();
        let first = now_ms() - t;
        harness.step();
        harness.step();
        let frames: Vec<String> = harness
            .state()
            .frame_times()
            .samples()
            .iter()
            .map(|f| {
                format!(
                    "frame {}: {} passes, {:.1} ms (controls {:.1}, readouts {:.1}, view {:.1}, glue {:.1})",
                    f.frame, f.passes, f.total_ms, f.controls_ms, f.readouts_ms, f.view_ms, f.glue_ms
                )
            })
            .collect();
        println!(
            "harness built {built:.1} ms; first step {first:.1} ms wall; {}",
            frames.join("; ")
        );
    }
}
