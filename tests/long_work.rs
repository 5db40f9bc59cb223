//! Long work on a slow display (issue 17, item 10): background jobs take most of the frame
//! while the user is not interacting and a small part while they are; the budget says what it
//! is running and, once the rate is known, the time left; the sweep's legend stays off the
//! plot at 800×600 and 1440×900.
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)
#![allow(clippy::float_cmp)] // every panel of a pass gets the same budget, exactly

use std::cell::Cell;

use eframe::egui::{self, accesskit::Role};
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::budget_job::{BudgetJob, Running};
use fluxgate_lab::clock::{IDLE_MAX_MS, IDLE_MIN_MS, frame_work_budget_ms};
use fluxgate_review::{BudgetSpec, Term, Tolerance};

mod support;
use support::lab_at;

/// One pass of `ctx` with `events` at egui time `time` (s): the work budget its panels get.
fn budget_of_pass(ctx: &egui::Context, time: f64, events: Vec<egui::Event>) -> f64 {
    let input = egui::RawInput {
        time: Some(time),
        events,
        ..Default::default()
    };
    let mut budget = f64::NAN;
    let mut output = ctx.run_ui(input, |ui| {
        budget = frame_work_budget_ms(ui);
        // Every panel of one pass is given the same.
        assert_eq!(frame_work_budget_ms(ui), budget);
    });
    output.textures_delta.clear();
    budget
}

#[test]
fn the_frame_gives_background_work_more_once_the_user_stops() {
    let ctx = egui::Context::default();
    let moved = || vec![egui::Event::PointerMoved(egui::pos2(100.0, 100.0))];
    let mut t = 0.0;
    for _ in 0..4 {
        let budget = budget_of_pass(&ctx, t, moved());
        assert!((8.0..=40.0).contains(&budget), "interacting: {budget} ms");
        t += 0.1;
    }
    // Still within half a second of the last move: still the small budget.
    assert!(budget_of_pass(&ctx, t + 0.2, vec![]) <= 40.0);
    // Past it, with nothing moving: most of the frame.
    for i in 0..4 {
        let budget = budget_of_pass(&ctx, t + 0.6 + 0.1 * f64::from(i), vec![]);
        assert!(
            (IDLE_MIN_MS..=IDLE_MAX_MS).contains(&budget),
            "not interacting: {budget} ms"
        );
    }
    // A key pressed: back to the small budget at once.
    let key = egui::Event::Key {
        key: egui::Key::A,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    };
    assert!(budget_of_pass(&ctx, t + 1.1, vec![key]) <= 40.0);
    // A button held down (a drag) keeps it small however long it lasts.
    let press = egui::Event::PointerButton {
        pos: egui::pos2(100.0, 100.0),
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    };
    let _ = budget_of_pass(&ctx, t + 1.2, vec![moved().remove(0), press]);
    for i in 0..6 {
        let budget = budget_of_pass(&ctx, t + 1.3 + 0.25 * f64::from(i), vec![]);
        assert!(budget <= 40.0, "held: {budget} ms");
    }
}

/// A spec of `terms` terms, `samples` trials each.
fn spec(terms: &[Term], samples: u64) -> BudgetSpec {
    let mut tolerance = Tolerance::ZERO;
    for &t in terms {
        tolerance.set(t, 1e-3).unwrap();
    }
    BudgetSpec {
        tolerance,
        samples,
        ..BudgetSpec::default()
    }
}

#[test]
fn the_job_says_its_stage_and_the_time_left_once_its_rate_is_known() {
    let terms = [Term::NoiseG, Term::NoiseM];
    let mut job = BudgetJob::start(spec(&terms, 20_000)).unwrap();
    assert_eq!(
        job.running(),
        Running::Whole {
            drawn: 0,
            samples: 20_000
        }
    );
    // A clock that moves 1 ms each time it is read: 500 trials (one batch) a millisecond.
    let now = Cell::new(0.0);
    let clock = || {
        now.set(now.get() + 1.0);
        now.get()
    };
    job.advance(10.0, &clock);
    assert!(matches!(job.running(), Running::Whole { drawn, .. } if drawn > 0 && drawn < 20_000));
    assert_eq!(job.remaining_ms(now.get()), None, "too early to say");
    let mut seen_alone = Vec::new();
    let mut estimates = Vec::new();
    while !job.is_done() {
        job.advance(10.0, &clock);
        if let Running::Alone { index, of, .. } = job.running() {
            assert_eq!(of, 2);
            seen_alone.push(index);
        }
        if let Some(ms) = job.remaining_ms(now.get()) {
            assert!(ms.is_finite() && ms >= 0.0);
            estimates.push((now.get(), ms));
        }
    }
    assert!(seen_alone.contains(&1) && seen_alone.contains(&2));
    assert_eq!(job.running(), Running::Done);
    assert_eq!(job.remaining_ms(now.get()), None, "done: nothing left");
    // 60 000 trials at ~400 a millisecond of this clock: too short a run to be estimated.
    assert!(estimates.is_empty(), "{estimates:?}");

    // A long one (3 × 400 000 trials, about 3 s on this clock): estimated after 1.5 s, close
    // to the time it then took.
    let mut job = BudgetJob::start(spec(&terms, 400_000)).unwrap();
    let start = now.get();
    while !job.is_done() {
        job.advance(10.0, &clock);
        if let Some(ms) = job.remaining_ms(now.get()) {
            assert!(ms.is_finite() && ms >= 0.0);
            estimates.push((now.get(), ms));
        }
    }
    let end = now.get();
    let &(first, _) = estimates.first().expect("estimated");
    assert!(
        (1500.0..1600.0).contains(&(first - start)),
        "first estimate {} ms in",
        first - start
    );
    for (t, ms) in estimates {
        let truth = end - t;
        assert!(
            (ms - truth).abs() < 0.05 * (end - start),
            "at {t}: {ms} ms left, truly {truth}"
        );
    }
}

#[test]
fn the_budget_tab_names_the_stage_and_its_counts() {
    let mut harness = lab_at("analysis=budget", egui::vec2(1440.0, 900.0));
    harness.state_mut().state.budget.samples = 100_000;
    harness.get_by_role_and_label(Role::Button, "Run").click();
    harness.step();
    let terms = harness
        .state()
        .panels
        .budget
        .job
        .as_ref()
        .expect("started")
        .spec()
        .tolerance
        .terms()
        .count();
    let mut whole = None;
    let mut alone = Vec::new();
    for _ in 0..2000 {
        let Some(job) = harness.state().panels.budget.job.as_ref() else {
            break;
        };
        if job.is_done() {
            break;
        }
        let labels = std::cell::RefCell::new(Vec::new());
        let _ = harness
            .query_all_by(|n| {
                labels.borrow_mut().extend(n.label().or_else(|| n.value()));
                false
            })
            .count();
        let labels = labels.into_inner();
        for text in labels {
            assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
            if text.starts_with("trials: ") {
                assert!(
                    text.ends_with(" of 100 000") || text.contains(" of 100 000 · about "),
                    "{text}"
                );
                whole.get_or_insert(text.clone());
            } else if let Some(rest) = text.strip_prefix("each term alone: ") {
                assert!(rest.contains(&format!(" of {terms} (")), "{text}");
                alone.push(text);
            }
        }
        harness.step();
    }
    assert!(whole.is_some(), "the whole run said its trials");
    assert!(!alone.is_empty(), "the terms alone said which of how many");
}

/// The sweep's legend and its plot's data area at `size`: apart.
fn legend_is_off_the_plot(size: egui::Vec2) {
    let harness = lab_at("analysis=sweep", size);
    let frame = harness.state().panels.sweep.plot_frame.expect("drawn");
    for method in ["exact", "paper", "nominal"] {
        let label = format!("{method}: worst");
        let rect = harness.get_by_label_contains(&label).rect();
        assert!(
            !rect.intersects(frame),
            "{size:?}: the legend's {method} ({rect:?}) is over the plot ({frame:?})"
        );
    }
    assert!(
        frame.height() >= 140.0,
        "{size:?}: the plot keeps its height: {frame:?}"
    );
}

#[test]
fn the_sweep_legend_is_off_the_plot_at_800_by_600() {
    legend_is_off_the_plot(egui::vec2(800.0, 600.0));
}

#[test]
fn the_sweep_legend_is_off_the_plot_at_1440_by_900() {
    legend_is_off_the_plot(egui::vec2(1440.0, 900.0));
}

/// The frames a 100 000-trial MWD-grade budget (the whole run and each of its terms alone)
/// needs on a display that takes `draw_ms` to draw a frame besides the work, and the time it
/// would take there (the work measured, the drawing counted): with the budget of a user
/// interacting and of one who is not. A probe: it prints its figures and asserts nothing about
/// time (`cargo test -p fluxgate-lab --test long_work -- --ignored --nocapture`).
#[test]
#[ignore = "a measurement: prints frames and times, slow in the debug profile"]
fn probe_frames_a_budget_needs() {
    use fluxgate_lab::clock::{now_ms, work_budget_ms};
    let spec = BudgetSpec {
        tolerance: Tolerance::mwd_grade(),
        samples: 100_000,
        ..BudgetSpec::default()
    };
    let stages = 1 + spec.tolerance.terms().count();
    println!("{stages} stages of {} trials", spec.samples);
    for draw_ms in [1e3 / 60.0, 200.0] {
        for interacting in [true, false] {
            let mut job = BudgetJob::start(spec).unwrap();
            let (mut frames, mut work_ms, mut budget, mut frame_ms) = (0_u32, 0.0, 0.0, draw_ms);
            while !job.is_done() {
                budget = work_budget_ms(frame_ms, budget, interacting);
                let t = now_ms();
                job.advance(budget, &now_ms);
                let spent = now_ms() - t;
                work_ms += spent;
                frame_ms = draw_ms + spent;
                frames += 1;
            }
            #[allow(clippy::cast_precision_loss)]
            let per_trial_us = work_ms * 1e3 / (stages as f64 * 1e5);
            println!(
                "draw {draw_ms:.0} ms/frame, {}: {frames} frames, work {:.1} s \
                 ({per_trial_us:.2} µs/trial), on that display {:.1} s",
                if interacting {
                    "interacting"
                } else {
                    "not interacting"
                },
                work_ms / 1e3,
                (work_ms + draw_ms * f64::from(frames)) / 1e3
            );
        }
    }
}
