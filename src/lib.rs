//! # fluxgate-lab
//!
//! The visualizer of a three-component fluxgate azimuth sensor with tilted fluxgates: an
//! eframe app (native and in the browser) with a 3D view drawn by wgpu, a slider for every
//! angle and live readouts — every number from [`fluxgate_model`].
//!
//! ## The house, from the ground up
//! Imports point down; the only circle is the app shell and the page glue (`app` ↔ `web`).
//! - **Plain state and leaves.** [`state`]: `UiState` and every panel's settings (what a
//!   link carries), each part declaring its own address keys; [`params`] and
//!   [`param_table`]: the input angles and their sliders; [`value`]: one parser for numbers
//!   and switches; [`clock`]: the time and the frame's work budget; [`notice`]: notices and
//!   two-reader messages; [`lang`]: which language, [`i18n`]: the texts in it;
//!   [`camera`], [`arrangement`] (where each panel goes for the window's size),
//!   [`appearance`], [`format`](mod@format), [`fonts`], [`frame_times`], [`persist`].
//! - **What is computed**, by the model and the review engine: [`readout`] (every number
//!   shown), [`analysis`] (sweeps, the map), [`budget_job`], [`review_job`] (the design
//!   review's candidates and report), [`calibration_run`], [`survey`] (a survey file read
//!   and checked a slice a frame), [`live`] (a live sensor's ports and the pipeline from its
//!   bytes to readings), [`scene`] (*what* the 3D view shows, in R0), [`render`] (*how*:
//!   wgpu pipelines in
//!   egui_wgpu's callback resources), [`tour`], [`presets`].
//! - **Words and files.** [`messages`]: every error said in the user's language, where it
//!   is shown; [`address`]: the whole state's address, chaining the state's parts;
//!   [`files`]: files into the lab;
//!   [`figures`] and [`export`]: every file and picture out of it.
//! - **Panels.** [`lab_ctx`]: what a panel is given (the language, the readout, the work
//!   budget, an outbox for what only the shell can do); [`panels`]: one module per panel,
//!   each owning its own state.
//! - **The shell.** [`app`]: the eframe app that places the panels and routes files,
//!   exports and scripts' calls to them; `web` (wasm32 only): the page glue and
//!   `window.fluxgateLab`.
//!
//! Files over ~500 lines are one cohesive thing each: `render.rs` (one wgpu pipeline and
//! its resources), `param_table.rs` (the table of every slider).
//!
//! ## Conventions
//! World space of the 3D view is R0 (x0 north, y0 east, z0 down); angles are degrees in the
//! UI and the address, radians inside the model.

pub mod address;
pub mod analysis;
pub mod app;
pub mod appearance;
pub mod arrangement;
pub mod budget_job;
pub mod calibration_run;
pub mod camera;
pub mod clock;
pub mod export;
pub mod figures;
pub mod files;
pub mod fonts;
pub mod format;
pub mod frame_times;
pub mod i18n;
pub mod lab_ctx;
pub mod lang;
pub mod live;
pub mod messages;
pub mod notice;
pub mod panels;
pub mod param_table;
pub mod params;
pub mod persist;
pub mod presets;
pub mod readout;
pub mod render;
pub mod review_job;
pub mod scene;
pub mod state;
pub mod survey;
pub mod tour;
pub mod value;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use app::{FluxgateLab, UiState};
pub use params::{Param, Params};
