//! *Export → Review report*: the report as HTML and as JSON, and the files it was made from —
//! each candidate's layout and tolerance file, the requirements file — written so that the
//! `fluxgate report` commands the notice names, run on those files, print the HTML and the
//! JSON byte for byte.

use fluxgate_review::layout_file;
use fluxgate_review::report::json::{Provenance, to_json};
use fluxgate_review::report::{REQUIREMENT_KEYS, Report, Requirements, html::to_html};

use crate::state::UiState;

use super::data::Export;

/// The HTML report's file name.
pub const HTML: &str = "review-report.html";
/// The JSON report's file name.
pub const JSON: &str = "review-report.json";
/// The requirements file's name.
pub const REQUIREMENTS: &str = "review-requirements.json";

/// Candidate `index`'s (from 0) layout file's name.
#[must_use]
pub fn layout_name(index: usize) -> String {
    format!("review-{}-layout.json", index + 1)
}

/// Candidate `index`'s (from 0) tolerance file's name.
#[must_use]
pub fn tolerance_name(index: usize) -> String {
    format!("review-{}-tolerance.json", index + 1)
}

/// A requirements file: each requirement set, in [`REQUIREMENT_KEYS`]' order, as
/// `fluxgate report --requirements` reads it.
#[must_use]
pub fn requirements_json(requirements: &Requirements) -> String {
    let entries: Vec<String> = REQUIREMENT_KEYS
        .iter()
        .filter_map(|&k| requirements.get(k).map(|v| format!("  \"{k}\": {v}")))
        .collect();
    if entries.is_empty() {
        "{}\n".to_owned()
    } else {
        format!("{{\n{}\n}}\n", entries.join(",\n"))
    }
}

/// An argument as the `fluxgate` command line writes it in a report's command: as it is when
/// plain, else in single quotes (the CLI's own rule, so the command embedded is the same).
fn quoted(arg: &str) -> String {
    let plain = !arg.is_empty()
        && arg
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_=.,:/+@%".contains(c));
    if plain {
        arg.to_owned()
    } else {
        format!("'{}'", arg.replace('\'', "'\\''"))
    }
}

/// The input files of `state`'s report (name, text), in the order the command reads them.
#[must_use]
pub fn input_files(state: &UiState) -> Vec<(String, String)> {
    let mut files = Vec::new();
    for (i, c) in state.candidates.pinned.iter().enumerate() {
        files.push((
            layout_name(i),
            layout_file::values_to_json(&c.layout) + "\n",
        ));
        files.push((tolerance_name(i), c.tolerance().to_json() + "\n"));
    }
    files.push((
        REQUIREMENTS.to_owned(),
        requirements_json(&state.candidates.requirements),
    ));
    files
}

/// The command's arguments after `fluxgate` for `report` (the HTML, or the JSON).
#[must_use]
pub fn command_args(report: &Report, json: bool) -> Vec<String> {
    let spec = &report.spec;
    let mut args = vec!["report".to_owned()];
    for (i, c) in spec.candidates.iter().enumerate() {
        args.push("--candidate".into());
        args.push(format!(
            "{}={},{}",
            c.name,
            layout_name(i),
            tolerance_name(i)
        ));
    }
    let (lo, hi) = spec.theta_deg;
    args.extend(
        [
            "--tolerance",
            &tolerance_name(0),
            "--core",
            &format!("{},{}", spec.core.length(), spec.core.diameter()),
            "--requirements",
            REQUIREMENTS,
            "--method",
            spec.method.name(),
            "--theta",
            &format!("{lo}:{hi}"),
            "--dip",
            &spec.dip_deg.to_string(),
            "--samples",
            &spec.samples.to_string(),
            "--seed",
            &spec.seed.to_string(),
        ]
        .map(str::to_owned),
    );
    if json {
        args.extend(["--format".to_owned(), "json".to_owned()]);
    }
    args.extend([
        "--output".to_owned(),
        if json { JSON } else { HTML }.to_owned(),
    ]);
    args
}

/// The command as the report embeds it and the notice names it.
#[must_use]
pub fn command(report: &Report, json: bool) -> String {
    std::iter::once("fluxgate".to_owned())
        .chain(command_args(report, json).iter().map(|a| quoted(a)))
        .collect::<Vec<_>>()
        .join(" ")
}

/// What the report says of how it was made, as `fluxgate report` says it for `command`.
fn provenance(state: &UiState, report: &Report, json: bool) -> Provenance {
    let spec = &report.spec;
    let files = input_files(state);
    // The CLI lists each file once, in the order read: the default tolerance (candidate 1's)
    // first, then each candidate's layout and tolerance, then the requirements.
    let mut ordered: Vec<(String, String)> = Vec::new();
    let mut take = |name: &str| {
        if let Some(f) = files.iter().find(|(n, _)| n == name)
            && !ordered.iter().any(|(n, _)| n == name)
        {
            ordered.push(f.clone());
        }
    };
    take(&tolerance_name(0));
    for i in 0..spec.candidates.len() {
        take(&layout_name(i));
        take(&tolerance_name(i));
    }
    take(REQUIREMENTS);
    let mut commands = vec![command(report, json)];
    for (i, c) in spec.candidates.iter().enumerate() {
        commands.push(format!(
            "fluxgate budget --layout {} --tolerance {} --method {} --samples {} --seed {} --theta {}:{} --dip {}   # {}",
            layout_name(i), tolerance_name(i), spec.method, spec.samples, spec.seed,
            spec.theta_deg.0, spec.theta_deg.1, spec.dip_deg, c.name
        ));
    }
    Provenance {
        files: ordered,
        version: env!("CARGO_PKG_VERSION").to_owned(),
        commands,
    }
}

/// Every file of the review: the HTML, the JSON, then the inputs. The HTML's `command` names
/// the command that prints it, the JSON's its own.
#[must_use]
pub fn review_files(state: &UiState, report: &Report) -> Vec<Export> {
    let mut out = Vec::new();
    for json in [false, true] {
        let p = provenance(state, report, json);
        let text = if json {
            to_json(report, &p)
        } else {
            to_html(report, &p)
        };
        out.push(Export {
            name: if json { JSON } else { HTML }.to_owned(),
            bytes: text.into_bytes(),
            command: command(report, json),
        });
    }
    for (name, text) in input_files(state) {
        out.push(Export {
            name,
            bytes: text.into_bytes(),
            command: String::new(),
        });
    }
    out
}
