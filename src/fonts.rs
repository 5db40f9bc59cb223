//! The lab's fonts: egui's own faces (Ubuntu Light, Hack, egui's icon subset), cut down to the
//! characters the lab can show and a person can type (`scripts/subset-fonts.sh`, see
//! `assets/fonts/README.md`), instead of eframe's `default_fonts` with the whole faces.
//! `tests/glyphs.rs` fails when a text of the lab has a character these lack.

use std::sync::Arc;

use eframe::egui::{FontData, FontDefinitions, FontFamily, FontTweak};

/// Ubuntu Light, the proportional face (a subset, renamed as its licence asks).
pub const UBUNTU_LIGHT: &[u8] = include_bytes!("../assets/fonts/Ubuntu-Light-subset.ttf");
/// Hack, the monospace face (a subset).
pub const HACK: &[u8] = include_bytes!("../assets/fonts/Hack-Regular-subset.ttf");
/// egui's five icons (`egui::special_emojis`), as egui ships them.
pub const EGUI_ICONS: &[u8] = include_bytes!("../assets/fonts/egui-icons.ttf");

/// The fonts, under the names and in the roles egui's defaults give them (same tweaks), plus
/// Hack as the proportional family's last fallback: it has the arrows and primes (`→`, `′`,
/// `⁻`) Ubuntu Light lacks, which egui's defaults would draw as tofu (or, in the browser,
/// through the page's canvas).
#[must_use]
pub fn definitions() -> FontDefinitions {
    let mut fonts = FontDefinitions::empty();
    fonts
        .font_data
        .insert("Hack".to_owned(), Arc::new(FontData::from_static(HACK)));
    fonts.font_data.insert(
        "Ubuntu-Light".to_owned(),
        Arc::new(FontData::from_static(UBUNTU_LIGHT)),
    );
    fonts.font_data.insert(
        "egui-icons".to_owned(),
        Arc::new(FontData::from_static(EGUI_ICONS).tweak(FontTweak {
            scale: 0.90,
            ..Default::default()
        })),
    );
    let names = |list: &[&str]| list.iter().map(|n| (*n).to_owned()).collect::<Vec<_>>();
    fonts.families.insert(
        FontFamily::Monospace,
        names(&["Hack", "Ubuntu-Light", "egui-icons"]),
    );
    fonts.families.insert(
        FontFamily::Proportional,
        names(&["Ubuntu-Light", "egui-icons", "Hack"]),
    );
    fonts
}
