//! The Russian table: each entry is `(English, Russian)`, English exactly as the code writes
//! it. Grouped by where the text is shown; the terms are the paper's (Milovzorov & Yasoveev,
//! Avtometriya 2018): азимут α, зенитный угол θ, визирный угол φ, магнитное наклонение ν,
//! феррозонд, акселерометр, корпус, отклонения.

mod analysis;
mod calibration;
mod common;
mod compare;
mod headroom;
mod live;
mod live_record;
mod live_serial;
mod messages;
mod panels;
mod survey;
mod survey_setup;
mod teaching;

/// Text that is the same in both languages (symbols, names, formats).
pub const SAME_IN_BOTH: &[&str] = &[
    "Fluxgate Lab",
    "WebGL2",
    "WebGPU",
    "CSV",
    "PNG",
    "JSON",
    "= φ = {}°",
    "D {}°",
    "ν {}°",
    "= 180° − φ",
    "welleng sensor_to_survey: atan2(g_y, g_x)",
    "1×",
    "10×",
    "motioncal",
    "uni",
    "csv",
    // The Compare tab's figures (the report's own labels).
    "p95 |Δα|",
    "p95 |Δθ|",
    "p95 |Δα| (°)",
    "p95 |Δθ| (°)",
    // The Survey tab's plots' short axis labels (src/i18n/ru/survey_setup.rs).
    "Δν (°)",
    "Δg (mg)",
];

/// Short forms, where room is scarce ([`crate::i18n::Lang::tr_short`]): the row names of the
/// readouts' error table, which at the body size in lecture mode on a 1280-pixel projector
/// must fit the analysis panel (their full names are in the rows' hover text). Each is
/// shorter than its entry in the table.
pub const SHORT: &[(&str, &str)] = &[
    ("orthogonal", "ортог."),
    ("nominal", "номин."),
    ("paper", "ф. 10"),
    ("true", "истин."),
    ("  error", "  погр."),
];

/// Every entry of the table.
pub fn entries() -> impl Iterator<Item = (&'static str, &'static str)> {
    [
        common::ENTRIES,
        calibration::ENTRIES,
        panels::ENTRIES,
        analysis::ENTRIES,
        teaching::ENTRIES,
        messages::ENTRIES,
        live::ENTRIES,
        live_record::ENTRIES,
        live_serial::ENTRIES,
        survey::ENTRIES,
        survey_setup::ENTRIES,
        compare::ENTRIES,
        headroom::ENTRIES,
    ]
    .into_iter()
    .flatten()
    .copied()
}
