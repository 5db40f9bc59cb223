//! # fluxgate-lab
//!
//! The visualizer of a three-component fluxgate azimuth sensor with tilted fluxgates: an
//! eframe app (native and in the browser) with a 3D view drawn by wgpu, a slider for every
//! angle and live readouts — every number from [`fluxgate_model`].
//!
//! ## Layers
//! - [`state`]: the plain state below everything (the angles' [`params`] and every panel's
//!   settings), each part declaring its own address keys; [`address`]: the whole state's
//!   address (angles and settings), chaining the parts, for links, reloads and scripts;
//!   [`value`]: how a setting's text is read; [`lang`]: which language (the texts: [`i18n`]).
//! - [`readout`]: every number shown, computed by the model from the parameters.
//! - [`scene`]: *what* the 3D view shows (solids, lines, labels in R0), from the model.
//! - [`render`]: *how* it is drawn (wgpu pipelines in egui_wgpu's callback resources).
//! - [`camera`]: the orbit camera (plain state).
//! - [`panels`]: one module per panel (angles, readouts, 3D view, toolbar, help), each a
//!   `ui` function over the app's plain state.
//! - [`arrangement`]: where each panel goes for the window's size; [`appearance`]: theme and
//!   lecture mode; [`format`]: how numbers are shown; [`fonts`]: the fonts (subsets of
//!   egui's own faces).
//! - [`app`]: the eframe app tying them together; `web` (wasm32 only): the page glue and
//!   `window.fluxgateLab`.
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
pub mod messages;
pub mod panels;
pub mod param_table;
pub mod params;
pub mod persist;
pub mod presets;
pub mod readout;
pub mod render;
pub mod scene;
pub mod state;
pub mod tour;
pub mod value;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use app::{FluxgateLab, UiState};
pub use params::{Param, Params};
