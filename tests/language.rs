//! English and Russian. The tests that can fail where a translation is missing:
//! - every English text the code hands to `tr`, `fill` or `tx` has a Russian entry, and every
//!   entry's English is still written somewhere in the code (no stale entries);
//! - the lab in Russian, tab by tab: no English left on screen, and nothing asked for that
//!   the table lacks; the switch in the toolbar changes every label;
//! - the Cyrillic renders (snapshots of the lab in both languages).
#![cfg(not(target_arch = "wasm32"))] // reads the sources and renders natively

use std::collections::{BTreeSet, HashSet};
use std::path::Path;

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::analysis::Analysis;
use fluxgate_lab::i18n::{self, Lang};

mod support;

use support::literal;

/// Every plain string literal in `source` (comments skipped; char literals and lifetimes
/// told apart).
fn literals(source: &str) -> Vec<(usize, String)> {
    let bytes = source.as_bytes();
    let mut found = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                i = source[i..].find('\n').map_or(bytes.len(), |n| i + n);
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                i = source[i..].find("*/").map_or(bytes.len(), |n| i + n + 2);
            }
            b'\'' => {
                // A char literal ('x', '\n', '"'), or a lifetime ('a).
                let rest = &source[i + 1..];
                let mut it = rest.char_indices();
                match it.next() {
                    Some((_, '\\')) => i += 1 + rest[1..].find('\'').map_or(1, |n| n + 2),
                    Some((_, c)) if rest[c.len_utf8()..].starts_with('\'') => {
                        i += 2 + c.len_utf8();
                    }
                    _ => i += 1,
                }
            }
            b'"' if i > 0 && (bytes[i - 1] == b'r' || bytes[i - 1] == b'#') => {
                // A raw string: skip it.
                let hashes = source[..i].chars().rev().take_while(|&c| c == '#').count();
                let end = format!("\"{}", "#".repeat(hashes));
                i = source[i + 1..]
                    .find(&end)
                    .map_or(bytes.len(), |n| i + 1 + n + end.len());
            }
            b'"' => match literal(&source[i..]) {
                Some((text, len)) => {
                    found.push((i, text));
                    i += len;
                }
                None => i += 1,
            },
            _ => i += 1,
        }
    }
    found
}

/// The Rust files under `dir`, as (path, text).
fn sources(dir: &Path) -> Vec<(String, String)> {
    let mut files = Vec::new();
    let mut dirs = vec![dir.to_path_buf()];
    while let Some(d) = dirs.pop() {
        for entry in std::fs::read_dir(&d)
            .expect("readable source dir")
            .flatten()
        {
            let path = entry.path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let text = std::fs::read_to_string(&path).expect("readable source");
                files.push((path.display().to_string(), text));
            }
        }
    }
    files
}

/// English handed straight to the translation: the literal first argument of `.tr(`,
/// `.fill(` and `tx(` calls.
fn asked_for(source: &str) -> Vec<String> {
    let found = literals(source);
    let mut asked = Vec::new();
    for (start, text) in found {
        let before = source[..start].trim_end();
        let call = [".tr(", ".fill("].iter().any(|c| before.ends_with(c))
            || (before.ends_with("tx(")
                && !before[..before.len() - 3]
                    .chars()
                    .next_back()
                    .is_some_and(|c| c.is_alphanumeric() || c == '_'));
        if call {
            asked.push(text);
        }
    }
    asked
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn the_literal_reader_reads_what_rust_reads() {
    let source = "let a = lang.tr(\"one \\\n    two\"); // \"not this\"\nlet c = '\"'; \
                  let b = tx(\"x\\u{2019}s\"); ctx(\"no\"); let l: &'static str = \"{}\";";
    assert_eq!(asked_for(source), vec!["one two", "x’s"]);
    assert_eq!(
        literals(source)
            .into_iter()
            .map(|(_, t)| t)
            .collect::<Vec<_>>(),
        vec!["one two", "x’s", "no", "{}"]
    );
}

#[test]
fn every_english_text_asked_for_has_russian_and_no_entry_is_stale() {
    let table: HashSet<&str> = i18n::ru::entries().map(|(en, _)| en).collect();
    let mut missing = BTreeSet::new();
    let mut written = HashSet::new();
    for dir in ["src", "model/src", "review/src"] {
        for (path, text) in sources(&root().join(dir)) {
            if path.contains("i18n") {
                continue;
            }
            for english in asked_for(&text) {
                if !table.contains(english.as_str()) {
                    missing.insert(format!("{path}: {english:?}"));
                }
            }
            written.extend(literals(&text).into_iter().map(|(_, t)| t));
        }
    }
    assert!(
        missing.is_empty(),
        "English with no Russian entry:\n{}",
        missing.into_iter().collect::<Vec<_>>().join("\n")
    );
    let stale: Vec<_> = table.iter().filter(|en| !written.contains(**en)).collect();
    assert!(
        stale.is_empty(),
        "entries whose English the code no longer writes: {stale:#?}"
    );
}

fn harness(address: &str) -> Harness<'static, FluxgateLab> {
    support::lab_at(address, egui::vec2(1440.0, 900.0))
}

/// Every label, value and description on screen.
fn visible_texts(harness: &Harness<'_, FluxgateLab>) -> BTreeSet<String> {
    let mut texts = BTreeSet::new();
    let mut stack = vec![harness.root()];
    while let Some(node) = stack.pop() {
        let n = node.accesskit_node();
        stack.extend(node.children());
        if n.role() == Role::TextRun {
            continue; // one row of a wrapped label: the label itself has the whole text
        }
        for text in [n.label(), n.value(), n.description()]
            .into_iter()
            .flatten()
        {
            if !text.trim().is_empty() {
                texts.insert(text.clone());
            }
        }
    }
    texts
}

/// Latin words that are not English: function names in formulas, file formats, names.
const NOT_ENGLISH: &[&str] = &[
    "cos",
    "sin",
    "diag",
    "atan",
    "arctg",
    "tg",
    "sqrt",
    "WMM",
    "CSV",
    "PNG",
    "JSON",
    "WebGL",
    "WebGPU",
    "Vulkan",
    "OpenGL",
    "Metal",
    "DirectX",
    "Fluxgate",
    "Lab",
    "English",
    "MWD",
    "fluxgate",
    "toolface_mag",
    "alpha",
    "theta",
    "phi",
    "dip",
    "beta",
    "cal",
    "none",
    "off",
    "Tab",
    "Esc",
    "Shift",
    "ISCWSA",
    "README",
    "docs",
    "model",
    "cli",
    "md",
    "welleng",
    // The live tab's QC names and line formats (issue 20).
    "gtotal",
    "btotal",
    "motioncal",
    "uni",
    "csv",
    // The World Geodetic System (WGS 84) and the built-in tool profile's name.
    "WGS",
    "normalised",
];

/// Labels egui gives its own widgets (for screen readers; never drawn): a panel's and a
/// window's resize handles, a window's collapse and close buttons.
const EGUI_OWN: &[&str] = &["Resize panel", "Close window", "Hide", "Show"];

/// Whether egui, not the lab, wrote `text`.
fn egui_own(text: &str) -> bool {
    EGUI_OWN.contains(&text) || text.starts_with("Resize window ")
}

/// The English words in `text`: words of three or more Latin letters that are not symbols,
/// formula names or formats. A word with `_` or a digit in it is an identifier (`m_x`,
/// `tol_beta1`, `WMM2025`), not English.
fn english_words(text: &str) -> Vec<String> {
    // Code spans (`fluxgate sweep --built`), file names (layout-built.json) and addresses
    // (#analysis=map&beta1=45) are not prose.
    let prose: String = text
        .split('`')
        .step_by(2)
        .flat_map(str::split_whitespace)
        .filter(|w| {
            ![".json", ".csv", ".png", "="]
                .iter()
                .any(|ext| w.contains(ext))
        })
        .collect::<Vec<_>>()
        .join(" ");
    prose
        .split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| !w.contains('_') && !w.chars().any(|c| c.is_ascii_digit()))
        .filter(|w| w.len() >= 3 && w.chars().all(|c| c.is_ascii_alphabetic()))
        .filter(|w| !NOT_ENGLISH.contains(w))
        .map(str::to_owned)
        .collect()
}

fn english_left(harness: &Harness<'_, FluxgateLab>) -> Vec<String> {
    visible_texts(harness)
        .into_iter()
        .filter(|t| !english_words(t).is_empty() && !egui_own(t))
        .collect()
}

/// The collapsed sections, opened by a click on their (Russian) headers.
const SECTIONS: [&str; 6] = [
    "Channel biases and scales",
    "Believed biases and scales",
    "The equations, with today's numbers",
    "Toolface: the driller's conventions",
    "Place on Earth (WMM2025)",
    "Misprints in the paper (the app uses the corrections)",
];

/// The lab in Russian at `address`, on every tab, with every section and the help open.
fn english_left_at(address: &str) -> BTreeSet<String> {
    let mut harness = harness(&format!("lang=ru&{address}"));
    assert_eq!(harness.state().lang(), Lang::Ru);
    for section in SECTIONS {
        if let Some(header) = harness.query_by_label(Lang::Ru.tr(section)) {
            header.click();
            harness.run_steps(2);
        }
    }
    let mut left = BTreeSet::new();
    for tab in Analysis::ALL {
        harness.state_mut().state.analysis.shown = tab;
        harness.run_steps(4);
        if tab == Analysis::Calibration {
            // The fit's results too, not only the controls.
            harness
                .get_by_role_and_label(Role::Button, Lang::Ru.tr("Fit"))
                .click();
            harness.run_steps(6);
        }
        for text in english_left(&harness) {
            left.insert(format!("{address} {}: {text:?}", tab.name()));
        }
    }
    for menu in ["File", "Presets"] {
        harness.get_by_label(Lang::Ru.tr(menu)).click();
        harness.run_steps(3);
        for text in english_left(&harness) {
            left.insert(format!("{address} menu {menu}: {text:?}"));
        }
        harness.key_press(egui::Key::Escape);
        harness.run_steps(2);
    }
    harness.state_mut().panels.help_open = true;
    harness.run_steps(3);
    for text in english_left(&harness) {
        left.insert(format!("{address} help: {text:?}"));
    }
    left
}

#[test]
fn in_russian_every_tab_has_no_english_left() {
    let mut left = BTreeSet::new();
    for address in [
        "",
        "theta=1&printed=1&eq_method=paper",
        "theta=179.5",
        "dip=86",
        "beta1=90&dbeta1=0&delta_x=0&lambda=0&epsilon=0",
        "tour=3&walk=1.5",
        "lat=70.26&lon=-148.6&dip_from_place=1",
        // Channel terms as built and believed (the sections open, the equations' channel
        // steps), and the calibration tab's field mode fitting the dip.
        "bias_x=0.01&gscale_z=1.002&cal_beta1=35&cal_scale_y=1.001&calib_mode=field\
         &calib_stations=30&calib_fit_dip=1&calib_fit=all",
    ] {
        left.extend(english_left_at(address));
    }
    assert!(
        left.is_empty(),
        "English on screen in Russian:\n{}",
        left.into_iter().collect::<Vec<_>>().join("\n")
    );
    let missing = i18n::missing();
    assert!(
        missing.is_empty(),
        "asked for with no Russian: {missing:#?}"
    );
}

#[test]
fn the_switch_changes_every_label_and_the_address_keeps_it() {
    let mut harness = harness("");
    assert_eq!(harness.state().lang(), Lang::En);
    let english = visible_texts(&harness);
    assert!(english.contains("Angles"), "{english:?}");
    harness
        .get_by_role_and_label(Role::Button, Lang::Ru.endonym())
        .click();
    harness.run_steps(3);
    assert_eq!(harness.state().lang(), Lang::Ru);
    assert!(fluxgate_lab::address::to_query(&harness.state().state).contains("lang=ru"));
    let russian = visible_texts(&harness);
    let unchanged: Vec<_> = english
        .intersection(&russian)
        .filter(|t| !english_words(t).is_empty() && !egui_own(t))
        .collect();
    assert!(unchanged.is_empty(), "the same in both: {unchanged:#?}");
    assert!(russian.contains("Углы"));
    harness
        .get_by_role_and_label(Role::Button, Lang::En.endonym())
        .click();
    harness.run_steps(3);
    assert_eq!(
        visible_texts(&harness),
        english,
        "back to English, every label"
    );
}

#[test]
fn a_bad_language_is_named_and_changes_nothing() {
    let harness = harness("lang=fr&alpha=12");
    let app = harness.state();
    assert_eq!(app.lang(), Lang::En);
    assert!(
        (app.state.params.alpha - 12.0).abs() < 1e-12,
        "the rest applied"
    );
    let line = app.notices()[0].lines_in(Lang::En)[0].clone();
    assert!(
        line.contains("`lang`") && line.contains("en or ru"),
        "{line}"
    );
}

#[test]
fn the_cyrillic_renders() {
    let mut harness = harness("lang=ru&analysis=readouts");
    harness.run_steps(2);
    harness.snapshot("language_ru");
    harness.state_mut().state.appearance.lang = Some(Lang::En);
    harness.run_steps(3);
    harness.snapshot("language_en");
}

#[test]
fn a_notice_is_said_in_the_language_it_is_shown_in() {
    // Raised in English (a bad language in the address), then the user switches to Russian:
    // the notice on screen is in Russian now, not in the words of the moment it was raised.
    let mut harness = harness("lang=fr&alpha=12");
    assert!(harness.query_by_label_contains("en or ru").is_some());
    harness.state_mut().state.appearance.lang = Some(Lang::Ru);
    harness.run_steps(3);
    assert!(
        harness.query_by_label_contains("en или ru").is_some(),
        "the notice in Russian"
    );
    assert!(harness.query_by_label_contains("en or ru").is_none());
}
