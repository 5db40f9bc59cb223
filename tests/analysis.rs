//! The analysis panel under egui_kittest: the sweep's curves and the (α, θ) map, each held
//! against the review engine called directly over the same grid, with snapshots.
#![allow(clippy::float_cmp)] // the panel's numbers must be the engine's, bit for bit

use eframe::egui::{self, accesskit::Role};
use egui_kittest::kittest::Queryable as _;
use egui_kittest::{Harness, SnapshotOptions};
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::analysis::Analysis;
use fluxgate_model::{LayoutKey, Method};
use fluxgate_review::{Grid, Instrument, Span, sweep};

fn new_harness() -> Harness<'static, FluxgateLab> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1440.0, 900.0))
        .wgpu()
        .build_eframe(|cc| FluxgateLab::new(cc));
    harness.run();
    harness
}

fn span(text: &str) -> Span {
    text.parse().unwrap()
}

#[test]
fn the_sweep_shows_every_method_and_knows_the_exact_one_is_exact() {
    let mut harness = new_harness();
    harness.get_by_role_and_label(Role::Button, "Sweep").click();
    harness.run();
    assert_eq!(harness.state().state.analysis.shown, Analysis::Sweep);
    let (_, curves) = harness.state().panels.sweep.last.clone().expect("computed");
    assert_eq!(curves.len(), 4);
    let exact = curves.iter().find(|c| c.method == Method::Exact).unwrap();
    assert!(
        exact.worst.unwrap() < 1e-9,
        "built = believed: {:?}",
        exact.worst
    );
    let nominal = curves.iter().find(|c| c.method == Method::Nominal).unwrap();
    assert!(nominal.worst.unwrap() > 0.1);
    // 361 points along α, none undefined at θ = 60°.
    assert_eq!(nominal.runs.iter().map(Vec::len).sum::<usize>(), 361);
    assert!(harness.query_by_label_contains("nominal: worst").is_some());
    harness.snapshot_options(
        "sweep",
        &SnapshotOptions::new()
            .threshold(2.0)
            .max_failed_pixels(2000),
    );
}

#[test]
fn the_sweep_follows_the_believed_layout_and_the_axis() {
    let mut harness = new_harness();
    harness.get_by_role_and_label(Role::Button, "Sweep").click();
    harness.run();
    harness.state_mut().apply_query("#cal_dbeta1=0");
    harness
        .get_by_role_and_label(Role::Button, "true θ (°)")
        .click();
    harness.run();
    let (key, curves) = harness.state().panels.sweep.last.clone().expect("computed");
    assert_eq!(key.0.believed.unwrap().get(LayoutKey::Dbeta1), 0.0);
    let exact = curves.iter().find(|c| c.method == Method::Exact).unwrap();
    assert!(
        exact.worst.unwrap() > 0.01,
        "believing Δβ1 = 0 costs accuracy"
    );
    // Along θ the tool passes vertical (θ = 0 and 180): α is undefined there, a gap.
    let points: usize = exact.runs.iter().map(Vec::len).sum();
    assert_eq!(points, 179, "181 points less the two vertical ones");
}

#[test]
fn the_map_refines_to_the_engines_grid_and_numbers() {
    let mut harness = new_harness();
    harness.get_by_role_and_label(Role::Button, "Map").click();
    harness.run_steps(20);
    let summary = harness
        .state()
        .panels
        .map
        .map
        .summary()
        .expect("refined within 20 frames");
    assert_eq!(summary.method, Method::Nominal);
    // The same grid, straight from the review engine.
    let params = harness.state().state.params;
    let instrument =
        Instrument::new(Method::Nominal, &params.layout(), &params.believed_layout()).unwrap();
    let grid = Grid::new(
        span("0.5:359.5:1"),
        span("0.5:179.5:1"),
        Span::single(params.phi).unwrap(),
        Span::single(params.dip).unwrap(),
    )
    .unwrap();
    let errors: Vec<Option<f64>> = sweep(&instrument, &grid)
        .map(|(_, o)| o.errors.azimuth)
        .collect();
    let defined: Vec<f64> = errors.iter().flatten().copied().collect();
    let worst = defined.iter().map(|e| e.abs()).fold(0.0, f64::max);
    assert_eq!(summary.worst_abs_alpha, Some(worst));
    assert_eq!(summary.undefined_cells, errors.len() - defined.len());
    let rms = (defined.iter().map(|e| e * e).sum::<f64>() / defined.len() as f64).sqrt();
    assert!((summary.rms_alpha.unwrap() - rms).abs() <= 1e-12 * rms);
    assert!(
        harness
            .query_by_label_contains("1° cells at the current φ and ν")
            .is_some()
    );
    harness.snapshot_options(
        "map",
        &SnapshotOptions::new()
            .threshold(2.0)
            .max_failed_pixels(2000),
    );
    // A change starts over from the coarse map.
    harness.state_mut().apply_query("#phi=100");
    harness.step();
    assert!(harness.state().panels.map.map.summary().is_none());
}

#[test]
fn the_address_opens_a_panel_and_names_bad_values() {
    let mut harness = new_harness();
    harness
        .state_mut()
        .apply_query("#analysis=map&map_method=exact&map_log=1&sweep_axis=phi&sweep_quantity=dip");
    harness.run_steps(20);
    let settings = harness.state().state.analysis;
    assert_eq!(settings.shown, Analysis::Map);
    assert_eq!(settings.map_method(), Method::Exact);
    assert!(settings.map_log);
    assert_eq!(settings.quantity(), fluxgate_review::Quantity::Dip);
    let query = harness.state().settings_query();
    for pair in [
        "analysis=map",
        "map_method=exact",
        "map_log=1",
        "sweep_axis=phi",
        "sweep_quantity=dip",
    ] {
        assert!(query.contains(pair), "{query} lacks {pair}");
    }
    harness
        .state_mut()
        .apply_query("#analysis=plots&map_method=best&alpha=12");
    harness.run_steps(20);
    assert_eq!(
        harness.state().state.params.alpha,
        12.0,
        "the rest is applied"
    );
    assert!(
        harness
            .query_by_label_contains(
                "`analysis`: `plots` is not readouts, rotations, sweep, map, budget, housing, calibration, survey, live or compare"
            )
            .is_some()
    );
    assert!(
        harness
            .query_by_label_contains("`map_method`: `best` is not exact")
            .is_some()
    );
    assert_eq!(
        harness.state().state.analysis.shown,
        Analysis::Map,
        "state intact"
    );
}

#[test]
fn the_budget_runs_in_the_background_and_gives_the_engines_numbers() {
    let mut harness = new_harness();
    harness
        .get_by_role_and_label(Role::Button, "Budget")
        .click();
    harness.run();
    harness.state_mut().state.budget.samples = 20_000;
    harness.get_by_role_and_label(Role::Button, "Run").click();
    harness.step();
    let job = harness.state().panels.budget.job.as_ref().expect("started");
    assert!(!job.is_done() || job.progress() >= 1.0);
    let spec = *job.spec();
    for _ in 0..400 {
        if harness
            .state()
            .panels
            .budget
            .job
            .as_ref()
            .is_some_and(fluxgate_lab::budget_job::BudgetJob::is_done)
        {
            break;
        }
        harness.step();
    }
    let job = harness.state().panels.budget.job.as_ref().unwrap();
    assert!(
        job.is_done(),
        "a 20 000-trial budget with 9 terms finishes in 400 frames"
    );
    // Bit for bit the engine's figures (what `fluxgate budget` prints).
    assert_eq!(
        job.summary(),
        Some(&fluxgate_review::budget(&spec).unwrap())
    );
    assert_eq!(
        job.contributions(),
        fluxgate_review::contributions(&spec).unwrap().as_slice()
    );
    assert_eq!(spec.method, Method::Exact);
    assert_eq!(
        spec.believed,
        harness.state().state.params.believed_layout()
    );
    harness.run_steps(2);
    assert!(
        harness
            .query_by_label_contains("Summary of 20000 trials")
            .is_some()
    );
    assert!(
        harness
            .query_by_label_contains("Which term dominates")
            .is_some()
    );
    harness.snapshot_options(
        "budget",
        &SnapshotOptions::new()
            .threshold(2.0)
            .max_failed_pixels(2000),
    );
}

#[test]
fn the_housing_tab_shows_the_trade_off_and_refuses_a_squat_core() {
    let mut harness = new_harness();
    harness.state_mut().apply_query("#analysis=housing");
    harness.run_steps(40);
    let points = harness.state().panels.housing.tilt_errors.points.clone();
    assert_eq!(points.len(), 17, "every tilt's budget ran");
    // To 80°, as far as the bore's curve and the x axis go (it stopped at 75°).
    assert_eq!(points[16][0], 80.0);
    assert!(
        points[16][1] > 2.0 * points[0][1],
        "80° costs more than 0°: {points:?}"
    );
    let core = fluxgate_review::Core::new(25.0, 3.0).unwrap();
    let bore = core.fit(35.0).unwrap().inner_diameter;
    let text = format!("bore {bore:.2} mm");
    assert!(
        harness.query_by_label_contains(&text).is_some(),
        "the cross-section names {text}"
    );
    harness.snapshot_options(
        "housing",
        &SnapshotOptions::new()
            .threshold(2.0)
            .max_failed_pixels(2000),
    );
    harness.state_mut().state.housing.diameter = 40.0;
    harness.run_steps(2);
    assert!(
        harness
            .query_by_label_contains("is larger than its length")
            .is_some()
    );
}

#[test]
fn the_sweep_is_scaled_to_the_curves_shown_and_keeps_the_choice() {
    let mut harness = new_harness();
    harness.state_mut().apply_query(
        "#beta1=35&beta2=35&dbeta1=1&dbeta2=-0.5&delta_x=0.5&cal_beta1=35&cal_beta2=35&analysis=sweep",
    );
    harness.run_steps(3);
    let range = |h: &Harness<'_, FluxgateLab>| h.state().panels.sweep.y_range.expect("drawn");
    // The orthogonal method (tens of degrees wrong on this layout) is not drawn by default:
    // the others' errors (a few degrees) fill the plot.
    let [lo, hi] = range(&harness);
    assert!(
        hi - lo < 12.0,
        "scaled to exact, paper, nominal: {lo}..{hi}"
    );
    harness.get_by_label("orthogonal").click();
    harness.run_steps(3);
    let [lo, hi] = range(&harness);
    assert!(
        hi - lo > 40.0,
        "the orthogonal curve sets the scale: {lo}..{hi}"
    );
    assert!(
        harness
            .state()
            .settings_query()
            .contains("sweep_methods=orthogonal,nominal,paper,exact")
    );
    // The choice is kept when the axis changes (egui_plot's legend forgets it).
    harness
        .get_by_role_and_label(Role::Button, "true θ (°)")
        .click();
    harness.run_steps(3);
    assert!(
        harness
            .state()
            .state
            .analysis
            .sweep_shows(Method::Orthogonal)
    );
    // The last curve cannot be taken away.
    harness
        .state_mut()
        .apply_query("#sweep_methods=exact&sweep_axis=alpha");
    harness.run_steps(2);
    harness.get_by_label("exact").click();
    harness.run_steps(2);
    assert!(harness.state().state.analysis.sweep_shows(Method::Exact));
    // A bad list is named and changes nothing.
    harness.state_mut().apply_query("#sweep_methods=best");
    harness.run_steps(2);
    assert!(
        harness.state().notices()[0].lines_in(fluxgate_lab::i18n::Lang::En)[0]
            .contains("one or more of exact, paper, nominal, orthogonal")
    );
}

#[test]
fn the_budgets_typed_values_are_clamped_or_refused_and_said() {
    let mut harness = new_harness();
    harness.state_mut().apply_query("#analysis=budget");
    harness.run();
    let type_into = |harness: &mut egui_kittest::Harness<'_, fluxgate_lab::FluxgateLab>,
                     label: &str,
                     text: &str| {
        harness
            .get_by_role_and_label(Role::SpinButton, label)
            .click();
        harness.run_steps(2);
        harness
            .input_mut()
            .events
            .push(egui::Event::Text(text.to_owned()));
        harness.run_steps(1);
        harness.key_press(egui::Key::Enter);
        harness.run_steps(2);
    };
    type_into(&mut harness, "θ from", "-20");
    harness.get_by_label_contains("-20° is outside the range: set to 0°");
    type_into(&mut harness, "seed", "abc");
    let budget = &harness.state().state.budget;
    assert_eq!(budget.theta[0], 0.0, "θ = −20 was 0 silently; now said");
    assert_eq!(budget.seed, 1, "text changes nothing");
    // One note at a time: the seed's took the place of θ's.
    harness.get_by_label_contains("“abc” is not a number: nothing changed");
    assert!(
        harness
            .query_by_label_contains("-20° is outside the range")
            .is_none()
    );
}
