//! The Live tab's part of the script handle: `state().live` and `set({live_record})`.

use eframe::wasm_bindgen::JsValue;
use js_sys::Object;

use super::handle::{number_or_null, set};
use crate::app::FluxgateLab;
use crate::params::ParamError;

/// `set({live_record: 1|0})`: starts the Live tab's recording, or stops it without saving
/// (`export('csv:recording')` saves and stops it), as its buttons do.
pub(super) fn live_record(app: &mut FluxgateLab, value: &JsValue) -> Result<(), ParamError> {
    let text = value
        .as_f64()
        .map(|x| x.to_string())
        .or_else(|| value.as_bool().map(|b| u8::from(b).to_string()))
        .or_else(|| value.as_string())
        .unwrap_or_else(|| format!("{value:?}"));
    let bad = |expected: &'static str| ParamError::BadSetting {
        key: "live_record".to_owned(),
        value: text.clone(),
        expected,
    };
    let on = match text.trim() {
        "1" => true,
        "0" => false,
        _ => {
            return Err(bad(crate::i18n::tx(
                "1 to record, 0 to stop without saving",
            )));
        }
    };
    app.panels.live.set_recording(on).map_err(bad)
}

/// `state().live`: the live stream's source, whether its port is open, the format, the baud
/// rate, the counters, the stations captured and whether it records; null when no source is
/// on.
#[allow(clippy::cast_precision_loss)] // counts far below 2^52
pub(super) fn live_object(app: &FluxgateLab) -> JsValue {
    let Some(s) = app.panels.live.session.as_ref() else {
        return JsValue::NULL;
    };
    let o = Object::new();
    let c = s.pipeline.counters();
    set(&o, "source", &JsValue::from_str(s.source.name()));
    set(&o, "connected", &JsValue::from_bool(s.connected));
    set(
        &o,
        "format",
        &s.format()
            .map_or(JsValue::NULL, |f| JsValue::from_str(f.name())),
    );
    set(
        &o,
        "baud",
        &JsValue::from_f64(f64::from(app.state.live.baud)),
    );
    set(&o, "lines", &JsValue::from_f64(c.lines as f64));
    set(&o, "parsed", &JsValue::from_f64(c.parsed as f64));
    set(&o, "malformed", &JsValue::from_f64(c.malformed as f64));
    set(&o, "dropped", &JsValue::from_f64(c.dropped as f64));
    set(&o, "rate_hz", &number_or_null(Some(c.rate_hz)));
    set(&o, "stations", &JsValue::from_f64(s.stations.len() as f64));
    set(&o, "recording", &JsValue::from_bool(s.recording.is_some()));
    o.into()
}
