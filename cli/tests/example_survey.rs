//! The README's example survey (`docs/examples/survey.csv`): `scripts/example-survey.sh`
//! rebuilds it byte for byte with this binary, and `fluxgate qc` says of it what the README
//! says — the calibrated tool fails exactly the collar's stations 18–20; the drawing under the
//! fixed limits fails station 28 too; the drawing held to its own MWD-grade budget fails
//! exactly 18–20 again.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{BIN, code, run, stderr, stdout};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn example(name: &str) -> String {
    repo()
        .join("docs/examples")
        .join(name)
        .to_str()
        .unwrap()
        .to_owned()
}

#[test]
fn the_script_rebuilds_the_committed_survey() {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("example-survey");
    std::fs::create_dir_all(&out).unwrap();
    let status = Command::new("bash")
        .arg(repo().join("scripts/example-survey.sh"))
        .arg(&out)
        .env("FLUXGATE", BIN)
        .status()
        .expect("bash runs the script");
    assert!(status.success());
    let rebuilt = std::fs::read(out.join("survey.csv")).unwrap();
    let committed = std::fs::read(example("survey.csv")).unwrap();
    assert!(
        rebuilt == committed,
        "docs/examples/survey.csv is not what the script makes"
    );
}

/// The stations that do not pass, and why.
fn failing(layout: &str, extra: &[&str]) -> Vec<(String, String)> {
    let survey = std::fs::read_to_string(example("survey.csv")).unwrap();
    failing_in(&survey, layout, extra)
}

/// `fluxgate qc` of `survey` with the example profile and place, and `layout`.
fn qc(survey: &str, layout: &str, extra: &[&str]) -> std::process::Output {
    let profile = example("mwd-profile.json");
    let layout = example(layout);
    let mut args = vec![
        "qc",
        "--layout",
        &layout,
        "--profile",
        &profile,
        "--place",
        "58.4,1.9,0,2026-06-01",
    ];
    args.extend_from_slice(extra);
    run(&args, survey)
}

/// The same of the survey `survey`.
fn failing_in(survey: &str, layout: &str, extra: &[&str]) -> Vec<(String, String)> {
    let out = qc(survey, layout, extra);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let text = stdout(&out);
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header = reader.headers().unwrap().clone();
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 30);
    rows.iter()
        .filter(|r| &r[col("status")] != "pass")
        .map(|r| (r[col("station")].to_owned(), r[col("reason")].to_owned()))
        .collect()
}

fn owned(v: &[(&str, &str)]) -> Vec<(String, String)> {
    v.iter()
        .map(|(a, b)| ((*a).to_owned(), (*b).to_owned()))
        .collect()
}

#[test]
fn qc_says_what_the_readme_says() {
    let collar = [("18", "btotal"), ("19", "btotal dip"), ("20", "btotal dip")];
    assert_eq!(
        failing("mwd-built.json", &[]),
        owned(&collar),
        "the calibrated tool"
    );
    let fixed = failing("mwd-drawing.json", &[]);
    assert!(
        fixed.contains(&("28".to_owned(), "btotal".to_owned())),
        "{fixed:?}"
    );
    assert!(
        owned(&collar)
            .iter()
            .all(|c| fixed.iter().any(|f| f.0 == c.0)),
        "{fixed:?}"
    );
    let budget = repo().join("review/presets/mwd-grade.json");
    assert_eq!(
        failing(
            "mwd-drawing.json",
            &["--limits-from", budget.to_str().unwrap()]
        ),
        owned(&collar),
        "the drawing held to its own budget"
    );
}

/// The same survey as a spreadsheet in a locale with a decimal comma saves it (`;` between
/// fields, `-8,269`), and as tab-separated text: the same stations fail, for the same reasons.
#[test]
fn a_semicolon_or_tab_survey_with_decimal_commas_is_read_alike() {
    let survey = std::fs::read_to_string(example("survey.csv")).unwrap();
    let collar = [("18", "btotal"), ("19", "btotal dip"), ("20", "btotal dip")];
    let semicolons = survey
        .replace(',', ";")
        .replace('.', ",")
        .replace('\n', "\r\n");
    assert!(semicolons.contains(";-8,269071309227519;"));
    let tabs = survey.replace(',', "\t").replace('.', ",");
    for text in [semicolons, tabs] {
        assert_eq!(failing_in(&text, "mwd-built.json", &[]), owned(&collar));
    }
}

/// A reading that is not finite is named by its line and the file's own column (`HX`), not by
/// the model's channel it becomes (`reading Fx is not a finite number`, without a line).
#[test]
fn a_nan_reading_is_named_by_line_and_the_files_column() {
    let survey = std::fs::read_to_string(example("survey.csv")).unwrap();
    let mut lines: Vec<String> = survey.lines().map(str::to_owned).collect();
    let hx = lines[0].split(',').position(|c| c == "HX").unwrap();
    let mut cells: Vec<String> = lines[3].split(',').map(str::to_owned).collect();
    cells[hx] = "NaN".into();
    lines[3] = cells.join(",");
    let text = lines.join("\n") + "\n";
    let failing = stdout(&qc(&text, "mwd-built.json", &[]));
    assert!(
        failing.contains(r#"undefined,"line 4, column HX: ""NaN"" is not a finite number""#),
        "{failing}"
    );
}

/// A file of decimal commas keeps to them: `1.002` among them (a German spreadsheet's 1002)
/// is refused by line and column, not read as one and two thousandths.
#[test]
fn a_decimal_point_among_decimal_commas_is_named() {
    let survey = std::fs::read_to_string(example("survey.csv")).unwrap();
    let semicolons = survey.replace(',', ";").replace('.', ",");
    let gz = "1001,5765102422046";
    assert!(semicolons.contains(gz), "the first station's GZ");
    let text = semicolons.replacen(gz, "1.002", 1);
    let out = qc(&text, "mwd-built.json", &[]);
    assert_eq!(code(&out), 1, "{}", stderr(&out));
    let table = stdout(&out);
    assert!(
        table.contains(
            "line 2, column GZ: \"\"1.002\"\" has a decimal point, and the file's numbers before \
             it a decimal comma (a thousands separator?)"
        ),
        "{table}"
    );
    assert_eq!(table.matches(",undefined,").count(), 1, "{table}");
}
