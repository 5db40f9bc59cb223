//! What the UI tests share: the lab opened at an address, and a file dropped onto the window as
//! a window system hands it over.
// Each test crate compiles this module and uses a part of it.
#![allow(dead_code)]

pub mod painted;
pub mod survey;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use eframe::egui;
use egui_kittest::Harness;
use fluxgate_lab::FluxgateLab;

/// A file as a window system hands it over when dropped.
#[derive(Debug)]
pub struct Dropped {
    /// Where it was.
    pub path: PathBuf,
    /// Its contents.
    pub bytes: Vec<u8>,
}

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.path
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        Ok(self.bytes.clone())
    }
}

/// The lab at `address` (its problems become notices), `size` points, after three frames.
pub fn lab_at(address: &str, size: egui::Vec2) -> Harness<'static, FluxgateLab> {
    let address = address.to_owned();
    let mut harness = Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = FluxgateLab::new(cc);
            app.apply_query(&address);
            app
        });
    harness.run_steps(3);
    harness
}

/// Drops a text file called `name` onto the lab and runs three frames.
pub fn drop_file(harness: &mut Harness<'_, FluxgateLab>, name: &str, text: &str) {
    harness.input_mut().dropped_files.push(Arc::new(Dropped {
        path: PathBuf::from("/tmp").join(name),
        bytes: text.as_bytes().to_vec(),
    }));
    harness.run_steps(3);
}

/// The value of the Rust string literal starting at `text[0] == '"'` (escapes and line
/// continuations resolved), and the bytes it spans: how the language and glyph tests read
/// every text the lab can show from its source.
pub fn literal(text: &str) -> Option<(String, usize)> {
    let mut out = String::new();
    let mut chars = text.char_indices().skip(1).peekable();
    while let Some((i, c)) = chars.next() {
        match c {
            '"' => return Some((out, i + 1)),
            '\\' => match chars.next()?.1 {
                'n' => out.push('\n'),
                't' => out.push('\t'),
                '0' => out.push('\0'),
                '\\' => out.push('\\'),
                '"' => out.push('"'),
                '\'' => out.push('\''),
                '\n' => {
                    while chars.peek().is_some_and(|(_, c)| c.is_whitespace()) {
                        chars.next();
                    }
                }
                'u' => {
                    let mut hex = String::new();
                    for (_, c) in chars.by_ref() {
                        match c {
                            '{' => {}
                            '}' => break,
                            _ => hex.push(c),
                        }
                    }
                    out.push(char::from_u32(u32::from_str_radix(&hex, 16).ok()?)?);
                }
                other => {
                    out.push('\\');
                    out.push(other);
                }
            },
            _ => out.push(c),
        }
    }
    None
}

/// The `fluxgate` binary of this workspace, built first if it is not there (the tests that
/// run it compare the lab's exports with what the CLI prints).
pub fn fluxgate() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    let binary = target
        .join("debug")
        .join(format!("fluxgate{}", std::env::consts::EXE_SUFFIX));
    if !binary.exists() {
        let status = std::process::Command::new(env!("CARGO"))
            .args(["build", "-p", "fluxgate-cli", "--bin", "fluxgate"])
            .current_dir(root)
            .status()
            .expect("cargo runs");
        assert!(status.success(), "building fluxgate failed");
    }
    binary
}
