//! The review engine's tests that run both natively (`cargo test`) and in headless Chromium
//! (`wasm-pack test --headless --chrome review`). Each holds an analysis against an
//! independent computation: the model called directly, finite differences, a closed form,
//! brute force.

// Exact comparisons are the point where a value is set or read back unchanged.
#![allow(clippy::float_cmp)]

#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[macro_use]
mod support;

mod budget;
mod determinism;
mod housing;
mod linear;
mod sweep;
mod tolerance;
