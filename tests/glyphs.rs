//! The fonts have every character the lab can show. The lab ships subsets of egui's faces
//! (`assets/fonts/`, built by `scripts/subset-fonts.sh`), so a new text with a character
//! outside them would draw a box (natively; egui_kittest panics on it, but only if a test
//! happens to draw that text). These tests read every text instead: each string and char
//! literal of the app, the model and the review engine (Russian table, tour code, messages,
//! equations, tables: comments skipped), and every string of the tour files.
#![cfg(not(target_arch = "wasm32"))] // reads the sources

use std::collections::BTreeMap;
use std::path::Path;

use eframe::egui::{FontDefinitions, FontFamily, FontId, epaint::TextOptions, epaint::text::Fonts};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

mod support;

use support::literal;

/// Every string, raw string and char literal in `source`, comments skipped (tests/language.rs's
/// reader, keeping the raw strings and the chars it skips).
fn texts(source: &str) -> Vec<String> {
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
                    Some((_, '\\')) => {
                        let len = rest[1..].find('\'').map_or(1, |n| n + 2);
                        let quoted = format!("\"{}\"", &rest[..len - 1]);
                        if let Some((text, _)) = literal(&quoted) {
                            found.push(text);
                        }
                        i += 1 + len;
                    }
                    Some((_, c)) if rest[c.len_utf8()..].starts_with('\'') => {
                        found.push(c.to_string());
                        i += 2 + c.len_utf8();
                    }
                    _ => i += 1,
                }
            }
            b'"' if i > 0 && (bytes[i - 1] == b'r' || bytes[i - 1] == b'#') => {
                let hashes = source[..i].chars().rev().take_while(|&c| c == '#').count();
                let end = format!("\"{}", "#".repeat(hashes));
                let body = i + 1;
                let stop = source[body..].find(&end).map_or(bytes.len(), |n| body + n);
                found.push(source[body..stop].to_owned());
                i = (stop + end.len()).min(bytes.len());
            }
            b'"' => match literal(&source[i..]) {
                Some((text, len)) => {
                    found.push(text);
                    i += len;
                }
                None => i += 1,
            },
            _ => i += 1,
        }
    }
    found
}

/// The files under `dir` ending in `ext`, as (path, text).
fn files(dir: &Path, ext: &str) -> Vec<(String, String)> {
    let mut found = Vec::new();
    let mut dirs = vec![dir.to_path_buf()];
    while let Some(d) = dirs.pop() {
        for entry in std::fs::read_dir(&d).expect("readable dir").flatten() {
            let path = entry.path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == ext) {
                let text = std::fs::read_to_string(&path).expect("readable file");
                found.push((path.display().to_string(), text));
            }
        }
    }
    found
}

fn json_strings(value: &serde_json::Value, out: &mut Vec<String>) {
    match value {
        serde_json::Value::String(s) => out.push(s.clone()),
        serde_json::Value::Array(items) => items.iter().for_each(|v| json_strings(v, out)),
        serde_json::Value::Object(map) => {
            for (k, v) in map {
                out.push(k.clone());
                json_strings(v, out);
            }
        }
        _ => {}
    }
}

/// Every text the lab can show, with where it was found.
fn lab_texts() -> Vec<(String, String)> {
    let mut all = Vec::new();
    for tree in ["src", "model/src", "review/src"] {
        for (path, source) in files(&root().join(tree), "rs") {
            all.extend(texts(&source).into_iter().map(|t| (path.clone(), t)));
        }
    }
    for (path, text) in files(&root().join("tour"), "json") {
        let value: serde_json::Value = serde_json::from_str(&text).expect("a tour file is JSON");
        let mut strings = Vec::new();
        json_strings(&value, &mut strings);
        all.extend(strings.into_iter().map(|t| (path.clone(), t)));
    }
    assert!(
        all.len() > 1000,
        "the reader found only {} texts",
        all.len()
    );
    all
}

/// The characters of `texts` that `definitions` cannot draw in `family`, with a file each.
fn missing(
    definitions: FontDefinitions,
    family: &FontFamily,
    texts: &[(String, String)],
) -> BTreeMap<char, String> {
    let mut fonts = Fonts::new(TextOptions::default(), definitions);
    let font = FontId::new(14.0, family.clone());
    let mut gaps = BTreeMap::new();
    for (path, text) in texts {
        for c in text.chars().filter(|c| !c.is_control()) {
            if !gaps.contains_key(&c) && !fonts.has_glyph(&font, c) {
                gaps.insert(c, path.clone());
            }
        }
    }
    gaps
}

fn report(gaps: &BTreeMap<char, String>) -> String {
    gaps.iter()
        .map(|(c, path)| format!("{c:?} U+{:04X} (in {path})", *c as u32))
        .collect::<Vec<_>>()
        .join(", ")
}

#[test]
fn every_text_the_lab_can_show_is_in_its_fonts() {
    let texts = lab_texts();
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        let gaps = missing(fluxgate_lab::fonts::definitions(), &family, &texts);
        assert!(
            gaps.is_empty(),
            "{family:?} lacks {}: add the text's characters with scripts/subset-fonts.sh \
             (or use characters the faces have)",
            report(&gaps)
        );
    }
}

#[test]
fn what_a_person_types_is_in_the_fonts() {
    let typed: String = (' '..='~')
        .chain('\u{A0}'..='\u{FF}')
        .chain('А'..='я')
        .chain(['Ё', 'ё'])
        .chain('Α'..='Ω')
        .chain('α'..='ω')
        .filter(|c| *c != '\u{3A2}') // unassigned (the final sigma has no capital)
        .collect();
    let texts = [("typed".to_owned(), typed)];
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        let gaps = missing(fluxgate_lab::fonts::definitions(), &family, &texts);
        assert!(gaps.is_empty(), "{family:?} lacks {}", report(&gaps));
    }
}

/// The check sees a missing character: Ubuntu Light alone (egui's proportional family
/// without its fallbacks) lacks the `→` the lab shows, the one egui_kittest once panicked on.
#[test]
fn the_check_finds_a_missing_character() {
    let mut ubuntu_only = fluxgate_lab::fonts::definitions();
    ubuntu_only
        .families
        .insert(FontFamily::Proportional, vec!["Ubuntu-Light".to_owned()]);
    let gaps = missing(ubuntu_only, &FontFamily::Proportional, &lab_texts());
    assert!(gaps.contains_key(&'→'), "{}", report(&gaps));
}
