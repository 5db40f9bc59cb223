//! `fluxgateLab.budget({tolerance, method, samples, seed, theta, dip, layout})`: a Promise of
//! the tolerance budget's summary, keyed by quantity — the numbers `fluxgate budget` prints
//! for the same inputs, bit for bit (the same engine, the same trials). It is computed at
//! once (about 0.2 s for 100 000 trials); the Budget panel runs its own in chunks.

use eframe::wasm_bindgen::JsValue;
use fluxgate_model::Method;
use fluxgate_review::{BudgetSpec, Tolerance, budget, layout_file};
use js_sys::{JSON, Object, Promise, Reflect};

use super::handle::{number_or_null, set};
use crate::app::FluxgateLab;

/// The Promise for `spec` (a JS object); rejected, with a message, for a bad spec.
pub(super) fn promise(app: &FluxgateLab, spec: &JsValue) -> JsValue {
    let value: JsValue = match run(app, spec) {
        Ok(summary) => summary.into(),
        Err(message) => {
            return Promise::reject(&JsValue::from_str(&format!("budget(): {message}"))).into();
        }
    };
    Promise::resolve(&value).into()
}

fn field(spec: &JsValue, key: &str) -> Option<JsValue> {
    Reflect::get(spec, &JsValue::from_str(key))
        .ok()
        .filter(|v| !v.is_undefined() && !v.is_null())
}

fn json(value: &JsValue) -> Result<String, String> {
    JSON::stringify(value)
        .ok()
        .and_then(|s| s.as_string())
        .ok_or_else(|| "a value that cannot be written as JSON".to_owned())
}

fn number(spec: &JsValue, key: &str, default: f64) -> Result<f64, String> {
    field(spec, key).map_or(Ok(default), |v| {
        v.as_f64()
            .ok_or_else(|| format!("`{key}` must be a number"))
    })
}

/// A whole number in `[lo, hi]`, from a JS number.
fn whole(spec: &JsValue, key: &str, default: f64, hi: f64) -> Result<u64, String> {
    let v = number(spec, key, default)?;
    if v.fract() != 0.0 || !(0.0..=hi).contains(&v) {
        return Err(format!(
            "`{key}` must be a whole number from 0 to {hi}, got {v}"
        ));
    }
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // checked above
    Ok(v as u64)
}

fn run(app: &FluxgateLab, spec: &JsValue) -> Result<Object, String> {
    if !spec.is_object() {
        return Err("expects an object {tolerance, method, samples, seed, theta, dip}".into());
    }
    let tolerance = match field(spec, "tolerance") {
        Some(t) => Tolerance::from_json(&json(&t)?).map_err(|e| format!("tolerance: {e}"))?,
        None => Tolerance::ZERO,
    };
    let method = match field(spec, "method") {
        Some(m) => {
            let name = m.as_string().ok_or("`method` must be a string")?;
            name.parse::<Method>()
                .map_err(|e| format!("`{name}`: {e}"))?
        }
        None => Method::Exact,
    };
    let believed = match field(spec, "layout") {
        Some(l) => layout_file::parse(&json(&l)?).map_err(|e| format!("layout: {e}"))?,
        None => app.state.params.believed_layout(),
    };
    let theta = match field(spec, "theta") {
        Some(t) => {
            let pair: Vec<f64> = js_sys::Array::from(&t)
                .iter()
                .filter_map(|v| v.as_f64())
                .collect();
            match pair[..] {
                [lo, hi] => (lo, hi),
                _ => return Err("`theta` must be [lo, hi] in degrees".into()),
            }
        }
        None => (5.0, 175.0),
    };
    #[allow(clippy::cast_precision_loss)] // 2^53: every larger seed is not a JS integer
    let spec = BudgetSpec {
        believed,
        tolerance,
        method,
        samples: whole(
            spec,
            "samples",
            100_000.0,
            fluxgate_review::MAX_POINTS as f64,
        )?,
        seed: whole(spec, "seed", 1.0, 9_007_199_254_740_991.0)?,
        theta_deg: theta,
        dip_deg: number(spec, "dip", 70.0)?,
    };
    let summary = budget(&spec).map_err(|e| e.to_string())?;
    let out = Object::new();
    for line in summary.quantities {
        let o = Object::new();
        #[allow(clippy::cast_precision_loss)] // at most 10 million
        set(&o, "samples", &JsValue::from_f64(line.samples as f64));
        let s = line.stats;
        for (key, value) in [
            ("mean", s.map(|s| s.mean)),
            ("std", s.map(|s| s.std)),
            ("rms", s.map(|s| s.rms)),
            ("p50_abs", s.map(|s| s.p50_abs)),
            ("p95_abs", s.map(|s| s.p95_abs)),
            ("p99_abs", s.map(|s| s.p99_abs)),
            ("max_abs", s.map(|s| s.max_abs)),
            ("linear_rms", line.linear_rms),
        ] {
            set(&o, key, &number_or_null(value));
        }
        set(&out, line.quantity.name(), &o);
    }
    Ok(out)
}
