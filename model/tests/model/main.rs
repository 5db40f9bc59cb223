//! The model's tests that run both natively (`cargo test`) and in headless Chromium
//! (`wasm-pack test --headless --chrome model`). Each compares two independent derivations
//! or checks a round trip; none compares against golden numbers alone.

#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[macro_use]
mod support;

mod channels;
mod forward;
mod inverse;
mod singular;
