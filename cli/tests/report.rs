//! `fluxgate report`: its numbers are `fluxgate budget`'s and `fluxgate housing`'s run
//! separately; the same inputs give the same bytes; the HTML stands alone and prints to PDF in
//! headless Chromium with a page per candidate; bad input named with nothing written.

mod common;

use common::{assert_usage_error, code, layout_file, number, run, stderr, stdout, table};

const TOLERANCE: &str = r#"{"dbeta1": 0.1, "dbeta2": 0.1, "delta_x": 0.1, "bias_x": 0.0014,
    "bias_z": 0.0014, "noise_m": 5e-4, "noise_g": 2e-4}"#;

struct Files {
    ortho: String,
    tilted: String,
    tolerance: String,
    requirements: String,
}

fn files(tag: &str) -> Files {
    let f = |n: &str, t: &str| {
        layout_file(&format!("report-{tag}-{n}"), t)
            .display()
            .to_string()
    };
    Files {
        ortho: f("ortho", "{}"),
        tilted: f("tilted", r#"{"beta1": 35, "beta2": 35}"#),
        tolerance: f("tolerance", TOLERANCE),
        requirements: f("requirements", r#"{"p95_abs_alpha": 2.0, "bore_mm": 18}"#),
    }
}

fn report(f: &Files, format: &str) -> std::process::Output {
    run(
        &[
            "report",
            "--candidate",
            &format!("orthogonal={}", f.ortho),
            "--candidate",
            &format!("tilted 35={}", f.tilted),
            "--tolerance",
            &f.tolerance,
            "--core",
            "20,2",
            "--requirements",
            &f.requirements,
            "--samples",
            "2000",
            "--seed",
            "4",
            "--format",
            format,
        ],
        "",
    )
}

#[test]
fn the_numbers_are_budgets_and_housings_run_separately() {
    let f = files("numbers");
    let out = report(&f, "json");
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    for (i, layout) in [&f.ortho, &f.tilted].into_iter().enumerate() {
        let budget = run(
            &[
                "budget",
                "--layout",
                layout,
                "--tolerance",
                &f.tolerance,
                "--method",
                "exact",
                "--samples",
                "2000",
                "--seed",
                "4",
                "--theta",
                "5:175",
                "--dip",
                "70",
            ],
            "",
        );
        let (header, rows) = table(&budget);
        let candidate = &json["candidates"][i];
        for row in &rows {
            let quantity = &candidate["budget"][&row[0]];
            for (k, column) in header.iter().enumerate().skip(2) {
                // The same f64 (serde_json's reader, without its float_roundtrip feature, may
                // land one ulp off the shortest decimal both writers print).
                let (a, b) = (quantity[column].as_f64().unwrap(), number(&row[k]));
                assert!(
                    (a - b).abs() <= 4.0 * f64::EPSILON * b.abs(),
                    "{} {column}: {a} {b}",
                    row[0]
                );
            }
        }
        let contributions = run(
            &[
                "budget",
                "--layout",
                layout,
                "--tolerance",
                &f.tolerance,
                "--method",
                "exact",
                "--samples",
                "2000",
                "--seed",
                "4",
                "--output",
                "contributions",
            ],
            "",
        );
        let (_, rows) = table(&contributions);
        for (row, c) in rows
            .iter()
            .zip(candidate["contributions"].as_array().unwrap())
        {
            assert_eq!(c["term"], row[0].as_str());
            let (a, b) = (c["rms_alpha"].as_f64().unwrap(), number(&row[1]));
            assert!((a - b).abs() <= 4.0 * f64::EPSILON * b.abs(), "{a} {b}");
        }
    }
    // The tilted candidate's bore: `fluxgate housing` at β = 35°.
    let housing = run(
        &[
            "housing",
            "--length",
            "20",
            "--diameter",
            "2",
            "--beta",
            "35:35:1",
        ],
        "",
    );
    let (header, rows) = table(&housing);
    let bore = header
        .iter()
        .position(|h| h.starts_with("inner_diameter"))
        .unwrap();
    let (a, b) = (
        json["candidates"][1]["bore_mm"].as_f64().unwrap(),
        number(&rows[0][bore]),
    );
    assert!((a - b).abs() <= 4.0 * f64::EPSILON * b, "{a} {b}");
    let verdicts = &json["candidates"][0]["verdicts"];
    assert_eq!(
        verdicts["bore_mm"]["pass"], false,
        "the flat core's 20.1 mm > 18"
    );
    assert_eq!(json["candidates"][1]["verdicts"]["bore_mm"]["pass"], true);
}

#[test]
fn the_same_inputs_give_the_same_bytes_and_the_html_prints() {
    let f = files("bytes");
    let (a, b) = (report(&f, "html"), report(&f, "html"));
    assert_eq!(code(&a), 0, "{}", stderr(&a));
    let html = stdout(&a);
    assert_eq!(html, stdout(&b));
    assert!(!html.contains("http") && !html.contains("src=") && !html.contains("<script"));
    assert!(html.contains("tilted 35") && html.contains("PASS") && html.contains("FAIL"));
    assert!(
        html.contains("fluxgate report --candidate"),
        "the command that made it"
    );
    // Printed to PDF by headless Chromium: a page per candidate at least, after the summary.
    let page = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("report.html");
    let pdf = page.with_extension("pdf");
    std::fs::write(&page, &html).unwrap();
    let _ = std::fs::remove_file(&pdf);
    let status = std::process::Command::new("chromium")
        .args([
            "--headless=new",
            "--no-sandbox",
            "--disable-gpu",
            "--no-pdf-header-footer",
        ])
        .arg(format!("--print-to-pdf={}", pdf.display()))
        .arg(format!("file://{}", page.display()))
        .stderr(std::process::Stdio::null())
        .status()
        .expect("Chromium (./test.sh installs it: scripts/ensure-tools.sh --browser)");
    assert!(status.success());
    let bytes = std::fs::read(&pdf).unwrap();
    let text = String::from_utf8_lossy(&bytes);
    let count = text.matches("/Type /Page").count() - text.matches("/Type /Pages").count();
    assert!(count >= 3, "{count} pages");
}

#[test]
fn bad_input_is_named_and_nothing_written() {
    let f = files("bad");
    let bad_layout = layout_file("report-bad-layout", r#"{"beta": 35}"#)
        .display()
        .to_string();
    let bad_req = layout_file("report-bad-req", r#"{"p95_alpha": 1}"#)
        .display()
        .to_string();
    let out_file = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("report-never.html");
    let _ = std::fs::remove_file(&out_file);
    let o = out_file.display().to_string();
    let base = |extra: &[&str]| {
        let mut a: Vec<String> = [
            "report",
            "--tolerance",
            &f.tolerance,
            "--core",
            "20,2",
            "--samples",
            "100",
            "--output",
            &o,
        ]
        .iter()
        .map(|s| (*s).to_owned())
        .collect();
        a.extend(extra.iter().map(|s| (*s).to_owned()));
        a
    };
    let go = |a: Vec<String>| run(&a.iter().map(String::as_str).collect::<Vec<_>>(), "");
    let c = |n: &str, l: &str| ["--candidate".to_owned(), format!("{n}={l}")];
    let many: Vec<String> = (0..9).flat_map(|i| c(&format!("c{i}"), &f.ortho)).collect();
    for (args, needle) in [
        (
            base(&c("a", &bad_layout).each_ref().map(String::as_str)),
            "unknown key `beta`",
        ),
        (
            base(
                &[c("a", &f.ortho), c("a", &f.tilted)]
                    .concat()
                    .iter()
                    .map(String::as_str)
                    .collect::<Vec<_>>(),
            ),
            "two candidates are named `a`",
        ),
        (
            base(
                &[
                    &c("a", &f.ortho)[..],
                    &["--requirements".to_owned(), bad_req.clone()],
                ]
                .concat()
                .iter()
                .map(String::as_str)
                .collect::<Vec<_>>(),
            ),
            "unknown requirement `p95_alpha`",
        ),
        (
            base(&many.iter().map(String::as_str).collect::<Vec<_>>()),
            "1 to 8 candidates",
        ),
        (base(&[]), "1 to 8 candidates"),
        (
            base(
                &c("a", &f.ortho)
                    .each_ref()
                    .map(String::as_str)
                    .into_iter()
                    .chain(["--core", "2,20"])
                    .collect::<Vec<_>>(),
            ),
            "--core",
        ),
        (
            base(
                &c("a", &f.ortho)
                    .each_ref()
                    .map(String::as_str)
                    .into_iter()
                    .chain(["--format", "pdf"])
                    .collect::<Vec<_>>(),
            ),
            "--format: `pdf` is not html or json",
        ),
    ] {
        assert_usage_error(&go(args), needle);
        assert!(!out_file.exists(), "nothing written for {needle}");
    }
}

/// A core no fluxgate has is named: at 1e308 mm the housing's sums were infinite and the
/// report wrote `<svg width="inf"` and exited 0.
#[test]
fn a_core_no_fluxgate_has_is_named() {
    let f = files("huge-core");
    let out_file =
        std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("report-huge-core.html");
    let _ = std::fs::remove_file(&out_file);
    let o = out_file.display().to_string();
    let candidate = format!("a={}", f.ortho);
    let huge = [
        "report",
        "--tolerance",
        &f.tolerance,
        "--core",
        "1e308,1",
        "--samples",
        "100",
        "--output",
        &o,
        "--candidate",
        &candidate,
    ];
    assert_usage_error(
        &run(&huge, ""),
        "--core: the core length must be a positive number of millimetres up to 1000",
    );
    assert!(!out_file.exists());
}
