#!/usr/bin/env bash
# The floor under the lab's bundle: an eframe + wgpu app with nothing in it but the lab's
# fonts and one label, built exactly as the lab is (this workspace's Cargo.lock, its
# `[profile.wasm-release]` and per-crate opt-levels, .cargo/config.toml's SIMD, the same
# eframe features, wasm-bindgen --remove-name-section), and its wasm measured by gzip -9
# beside the lab's `dist/`. What is above the floor is the lab's own code and data.
#
#   scripts/bundle-floor.sh            # builds in a temporary directory (~4 min on 2 cores)
#   KEEP=DIR scripts/bundle-floor.sh   # builds in DIR and keeps it (a second run is quick)
#
# Needs the wasm32 target and wasm-bindgen-cli (scripts/ensure-tools.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

if [ -n "${KEEP:-}" ]; then
  WORK=$KEEP
  mkdir -p "$WORK"
else
  WORK=$(mktemp -d)
  trap 'rm -rf "$WORK"' EXIT
fi
mkdir -p "$WORK/src" "$WORK/.cargo"
cp Cargo.lock "$WORK/"
cp .cargo/config.toml "$WORK/.cargo/"

# The lab's wasm32 eframe line, and its profile without the lab's own crates.
eframe_line=$(sed -n "/^\[target.'cfg(target_arch = \"wasm32\")'.dependencies\]/,/^\[/p" Cargo.toml | grep '^eframe')
profile=$(awk '
  /^\[profile\.wasm-release/ { keep = ($0 !~ /fluxgate/); print_it = keep; if (keep) print; next }
  /^\[/ { print_it = 0 }
  print_it && !/^#/ { print }
' Cargo.toml)
cat > "$WORK/Cargo.toml" <<TOML
[package]
name = "bundle-floor"
version = "0.1.0"
edition = "2024"
publish = false

[lib]
crate-type = ["cdylib"]

[dependencies]
$eframe_line
wasm-bindgen = "0.2"
wasm-bindgen-futures = "0.4"
web-sys = { version = "0.3", features = ["Window", "Document", "HtmlCanvasElement"] }
log = { version = "0.4", features = ["release_max_level_warn"] }

[workspace]

$profile
TOML

cat > "$WORK/src/lib.rs" <<RUST
//! eframe + wgpu (WebGPU and WebGL2), the lab's fonts, one label: the floor.
use std::sync::Arc;

use eframe::egui::{self, FontData, FontDefinitions, FontFamily};
use wasm_bindgen::prelude::*;

struct Floor;

impl eframe::App for Floor {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        ui.label("Fluxgate Lab: α θ φ ν");
    }
}

#[wasm_bindgen(start)]
pub fn start() {
    use wasm_bindgen::JsCast as _;
    let runner = eframe::WebRunner::new();
    wasm_bindgen_futures::spawn_local(async move {
        let Some(canvas) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("canvas"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            return;
        };
        let options = eframe::WebOptions::default();
        let _ = runner
            .start(canvas, options, Box::new(|cc| {
                let mut fonts = FontDefinitions::empty();
                let face = |bytes: &'static [u8]| Arc::new(FontData::from_static(bytes));
                fonts.font_data.insert("Ubuntu-Light".into(), face(include_bytes!("$ROOT/assets/fonts/Ubuntu-Light-subset.ttf")));
                fonts.font_data.insert("Hack".into(), face(include_bytes!("$ROOT/assets/fonts/Hack-Regular-subset.ttf")));
                fonts.font_data.insert("egui-icons".into(), face(include_bytes!("$ROOT/assets/fonts/egui-icons.ttf")));
                fonts.families.insert(FontFamily::Proportional, vec!["Ubuntu-Light".into(), "egui-icons".into(), "Hack".into()]);
                fonts.families.insert(FontFamily::Monospace, vec!["Hack".into(), "Ubuntu-Light".into(), "egui-icons".into()]);
                cc.egui_ctx.set_fonts(fonts);
                Ok(Box::new(Floor))
            }))
            .await;
    });
}
RUST

echo "== building the floor in $WORK (the lab's profile, $eframe_line)"
(cd "$WORK" && CARGO_TARGET_DIR="$WORK/target" cargo build --quiet --profile wasm-release --target wasm32-unknown-unknown)
wasm-bindgen "$WORK/target/wasm32-unknown-unknown/wasm-release/bundle_floor.wasm" --out-dir "$WORK/out" \
  --out-name floor --target web --no-typescript --remove-name-section --remove-producers-section

floor=$(gzip -9 -c "$WORK/out/floor_bg.wasm" | wc -c)
echo "floor: $(wc -c < "$WORK/out/floor_bg.wasm") bytes of wasm, $floor by gzip -9"
if [ -f "$ROOT/dist/fluxgate_lab_bg.wasm" ]; then
  lab=$(gzip -9 -c "$ROOT/dist/fluxgate_lab_bg.wasm" | wc -c)
  echo "lab (dist/): $(wc -c < "$ROOT/dist/fluxgate_lab_bg.wasm") bytes of wasm, $lab by gzip -9"
  echo "the lab's own: $((lab - floor)) bytes by gzip -9 above the floor"
fi
