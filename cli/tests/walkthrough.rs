//! The README's design-review walkthrough (docs/app.md, "A design review in five minutes")
//! run again step by step with `fluxgate`: every number its words give is the run's, to the
//! digits the words show, and every claim (which curves coincide, which term dominates) is
//! the run's. A change to the model, the engine or the preset that moves a number fails here
//! until the words are brought up to date.

mod common;

use common::{code, layout_file, number, run, stderr, table};

/// The walkthrough's section of docs/app.md, its whitespace (line breaks) made single spaces.
fn walkthrough() -> String {
    let page = include_str!("../../docs/app.md");
    let start = page
        .find("## A design review in five minutes")
        .expect("the section");
    let section = &page[start..];
    let end = section
        .find("**As built vs as believed.**")
        .unwrap_or(section.len());
    section[..end]
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// Asserts that the walkthrough says `words`.
fn says(words: &str) {
    let text = walkthrough();
    assert!(
        text.contains(words),
        "the walkthrough does not say “{words}”:\n{text}"
    );
}

/// The lab's preset *Believed = drawing* (`src/presets.rs`): the drawing the instrument
/// believes, and the build the readings come from.
const DRAWING: &str = r#"{"beta1": 35, "beta2": 35}"#;
const BUILT: &str = r#"{"beta1": 35, "beta2": 35, "dbeta1": 0.3, "dbeta2": -0.2,
    "delta_x": 0.15, "delta_y": -0.1, "lambda": 0.08, "epsilon": 0.12}"#;
/// The Budget tab's default: the MWD-grade preset.
const MWD: &str = include_str!("../../review/presets/mwd-grade.json");

fn file(name: &str, contents: &str) -> String {
    layout_file(&format!("walkthrough-{name}"), contents)
        .display()
        .to_string()
}

/// `err_alpha` of `fluxgate sweep` (drawing believed, the preset's build read) at the
/// preset's θ = 60°, φ = 45°, ν = 70°, over `alpha`.
fn alpha_errors(method: &str, alpha: &str) -> Vec<f64> {
    let (drawing, built) = (file("drawing", DRAWING), file("built", BUILT));
    let args = [
        "sweep", "--layout", &drawing, "--built", &built, "--method", method, "--alpha", alpha,
        "--theta", "60", "--phi", "45", "--dip", "70",
    ];
    let output = run(&args, "");
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    table(&output).1.iter().map(|row| number(&row[4])).collect()
}

#[test]
fn steps_1_and_2_the_readout_and_the_sweep() {
    // 1. "The readouts show the exact method's azimuth off by 0.49°".
    let at_30 = alpha_errors("exact", "30")[0];
    says(&format!("the exact method's azimuth off by {at_30:.2}°"));
    // 2. "the nominal and exact curves coincide … the worst case (0.49° here) and the rms over
    // a full turn (0.33°)".
    let (exact, nominal) = (
        alpha_errors("exact", "0:360:1"),
        alpha_errors("nominal", "0:360:1"),
    );
    assert_eq!(exact.len(), 361);
    assert!(
        exact
            .iter()
            .zip(&nominal)
            .all(|(e, n)| (e - n).abs() < 1e-9),
        "they coincide"
    );
    let worst = exact.iter().fold(0.0_f64, |w, e| w.max(e.abs()));
    let rms = (exact.iter().map(|e| e * e).sum::<f64>() / exact.len() as f64).sqrt();
    says(&format!(
        "the nominal and exact curves coincide (both know only β); the legend gives the worst case ({worst:.2}° here) and the rms over a full turn ({rms:.2}°)"
    ));
}

/// `fluxgate budget` on the drawing with `tolerance`, the tab's defaults (exact, 100 000
/// trials, seed 1, θ 5–175°, ν 70°): the rows of `output`.
fn budget(tolerance: &str, output: &str) -> Vec<Vec<String>> {
    let (drawing, tolerance) = (
        file("budget-drawing", DRAWING),
        file("tolerance", tolerance),
    );
    let args = [
        "budget",
        "--layout",
        &drawing,
        "--tolerance",
        &tolerance,
        "--method",
        "exact",
        "--output",
        output,
    ];
    let result = run(&args, "");
    assert_eq!(code(&result), 0, "{}", stderr(&result));
    table(&result).1
}

#[test]
fn step_4_the_budget_and_the_term_that_dominates() {
    // "the azimuth error … (0.47° rms, 0.94° at p95 for this 35° drawing and the exact method)"
    let summary = budget(MWD, "summary");
    let alpha = &summary[0];
    assert_eq!(alpha[0], "alpha");
    let (rms, p95) = (number(&alpha[4]), number(&alpha[6]));
    says(&format!(
        "({rms:.2}° rms, {p95:.2}° at p95 for this 35° drawing and the exact method)"
    ));
    // "which term dominates: b_z, the bias of F_z (0.19° rms alone), then b_x and b_y. The
    // preset has no noise terms".
    let terms = budget(MWD, "contributions");
    let names: Vec<&str> = terms.iter().map(|row| row[0].as_str()).collect();
    assert_eq!(names[..3], ["bias_z", "bias_x", "bias_y"], "{names:?}");
    assert!(!names.iter().any(|n| n.starts_with("noise")), "{names:?}");
    let alone = number(&terms[0][1]);
    says(&format!(
        "dominates: b_z, the bias of F_z ({alone:.2}° rms alone), then b_x and b_y. The preset has no noise terms"
    ));
    // "Set the six layout terms' 1σ (Δβ1 … ε) to 0 … the channels alone still leave 0.36° rms."
    let mut calibrated: serde_json::Value = serde_json::from_str(MWD).expect("the preset");
    for key in [
        "dbeta1", "dbeta2", "delta_x", "delta_y", "lambda", "epsilon",
    ] {
        calibrated[key] = 0.0.into();
    }
    let channels = budget(&calibrated.to_string(), "summary");
    let left = number(&channels[0][4]);
    says(&format!("the channels alone still leave {left:.2}° rms"));
}

/// The ```console blocks of docs/cli.md: each a list of commands (`$ …`, a trailing `\`
/// continuing on the next line) with the lines each prints.
fn console_blocks() -> Vec<Vec<(String, Vec<String>)>> {
    let page = include_str!("../../docs/cli.md");
    let mut blocks = Vec::new();
    for block in page.split("```console\n").skip(1) {
        let body = block.split("```").next().unwrap_or_default();
        let mut commands: Vec<(String, Vec<String>)> = Vec::new();
        let mut continued = false;
        for line in body.lines() {
            if let Some(command) = line.strip_prefix("$ ") {
                commands.push((command.to_owned(), Vec::new()));
            } else if let Some(last) = commands.last_mut().filter(|_| continued) {
                last.0.push('\n');
                last.0.push_str(line);
            } else if let Some(last) = commands.last_mut() {
                last.1.push(line.to_owned());
            }
            continued = line.ends_with('\\');
        }
        blocks.push(commands);
    }
    blocks
}

#[test]
fn the_cli_pages_worked_examples_print_what_they_show() {
    // Run in a directory of their own, one after another (the sweep's files serve the budget),
    // with `fluxgate` on the PATH and the preset where the page names it.
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("cli-md-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("review/presets")).unwrap();
    std::fs::write(dir.join("review/presets/mwd-grade.json"), MWD).unwrap();
    let bin = std::path::Path::new(common::BIN).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut checked = Vec::new();
    for commands in console_blocks() {
        // The solve and calibrate examples read files the page does not write (layout.json,
        // readings.csv, plan.csv): cli.rs and calibrate.rs check those.
        let first = &commands[0].0;
        if ![
            "sweep",
            "budget",
            "housing",
            "field",
            "echo '{\"beta1\": 45",
            "echo '{\"beta1\": 35",
            "fluxgate qc",
        ]
        .iter()
        .any(|c| first.contains(c))
        {
            continue;
        }
        for (command, shown) in commands {
            let output = std::process::Command::new("sh")
                .args(["-c", &command])
                .current_dir(&dir)
                .env("PATH", &path)
                .output()
                .unwrap();
            assert!(output.status.success(), "{command}: {}", stderr(&output));
            let printed = String::from_utf8(output.stdout).unwrap();
            let printed: Vec<&str> = printed.lines().collect();
            assert_eq!(printed, shown, "docs/cli.md: `{command}` prints");
            checked.push(command);
        }
    }
    assert_eq!(checked.len(), 12, "{checked:?}");
}

#[test]
fn the_housing_trade_off_in_words_is_the_runs() {
    // docs/cli.md: "from 30° to 60° the bore shrinks from 23 to 15 mm while the azimuth rms
    // grows from 0.44° to 0.79°; past 60° the error climbs steeply (1.2° at 70°, 1.5° at 75°)"
    let page = include_str!("../../docs/cli.md");
    let page = page.split_whitespace().collect::<Vec<_>>().join(" ");
    let bore = |beta: &str| {
        let output = run(
            &[
                "housing",
                "--length",
                "25",
                "--diameter",
                "3",
                "--beta",
                beta,
            ],
            "",
        );
        number(&table(&output).1[0][1])
    };
    let rms = |beta: u32| {
        let tilted = format!(r#"{{"beta1": {beta}, "beta2": {beta}}}"#);
        let (layout, tolerance) = (file("tilted", &tilted), file("mwd", MWD));
        let args = [
            "budget",
            "--layout",
            &layout,
            "--tolerance",
            &tolerance,
            "--method",
            "exact",
        ];
        number(&table(&run(&args, "")).1[0][4])
    };
    let words = format!(
        "from 30° to 60° the bore shrinks from {:.0} to {:.0} mm while the azimuth rms grows \
         from {:.2}° to {:.2}°; past 60° the error climbs steeply ({:.1}° at 70°, {:.1}° at 75°)",
        bore("30"),
        bore("60"),
        rms(30),
        rms(60),
        rms(70),
        rms(75)
    );
    assert!(page.contains(&words), "docs/cli.md does not say “{words}”");
}
