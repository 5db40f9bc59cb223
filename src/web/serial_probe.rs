//! `fluxgateLab.serialProbe(command)`: a [`Port`] from [`open_serial`] driven by a script, to
//! see what a board sends before the lab reads it (and for the end-to-end suite's fake
//! `navigator.serial`, web/live-suite.mjs). Commands: `"open:BAUD"` opens the port (the port
//! picker: needs the user's gesture in a real browser) and returns `null` or why not;
//! `"poll:MAX_BYTES"` polls it once and returns `{opened, bytes, closed, reason, dropped}`
//! (`opened`: the port's name when it opened in this poll; `bytes`: a `Uint8Array` of what
//! arrived; `closed`: whether it closed in this poll, `reason` why, `null` when asked to);
//! `"close"` closes it.

use eframe::wasm_bindgen::JsValue;
use js_sys::{Object, Uint8Array};

use super::handle::set;
use crate::live::port::{Port, PortEvent};
use crate::live::serial::open_serial;

/// The probe's port, between calls.
#[derive(Default)]
pub(crate) struct SerialProbe {
    port: Option<Box<dyn Port>>,
}

/// Runs one `serialProbe` command.
pub(super) fn call(probe: &mut SerialProbe, command: &JsValue) -> JsValue {
    let command = command.as_string().unwrap_or_default();
    let (verb, argument) = command.split_once(':').unwrap_or((command.as_str(), ""));
    match verb {
        "open" => {
            if let Some(mut old) = probe.port.take() {
                old.close();
            }
            match argument.trim().parse::<u32>() {
                Ok(baud) => match open_serial(baud) {
                    Ok(port) => {
                        probe.port = Some(port);
                        JsValue::NULL
                    }
                    Err(why) => JsValue::from_str(&why),
                },
                Err(_) => JsValue::from_str("open:BAUD: the baud rate is not a number"),
            }
        }
        "poll" => {
            let max_bytes = argument.trim().parse::<usize>().unwrap_or(1 << 16);
            let Some(port) = probe.port.as_mut() else {
                return JsValue::NULL;
            };
            let (mut opened, mut bytes, mut closed) = (None, Vec::new(), None);
            for event in port.poll(max_bytes) {
                match event {
                    PortEvent::Opened { name } => opened = Some(name),
                    PortEvent::Bytes(chunk) => bytes.extend(chunk),
                    PortEvent::Closed { reason } => closed = Some(reason),
                }
            }
            let o = Object::new();
            set(
                &o,
                "opened",
                &opened.map_or(JsValue::NULL, |n| JsValue::from_str(&n)),
            );
            set(&o, "bytes", &Uint8Array::from(bytes.as_slice()));
            set(&o, "closed", &JsValue::from_bool(closed.is_some()));
            set(
                &o,
                "reason",
                &closed
                    .flatten()
                    .map_or(JsValue::NULL, |r| JsValue::from_str(&r)),
            );
            #[allow(clippy::cast_precision_loss)] // bytes dropped in a test, far under 2^53
            set(
                &o,
                "dropped",
                &JsValue::from_f64(port.dropped_bytes() as f64),
            );
            o.into()
        }
        "close" => {
            if let Some(port) = probe.port.as_mut() {
                port.close();
            }
            JsValue::NULL
        }
        _ => JsValue::from_str("serialProbe: the commands are open:BAUD, poll:MAX_BYTES and close"),
    }
}
