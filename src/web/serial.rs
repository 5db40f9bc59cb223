//! Web Serial (Chromium browsers, in a secure context): the browser's port picker
//! (`navigator.serial.requestPort()`, which needs the user's gesture: it is called from the
//! click on *Connect a sensor…*), `port.open({baudRate})`, and a reader loop on
//! `port.readable` that pushes each chunk into a bounded buffer the [`Port`]'s poll drains
//! (what does not fit is dropped and counted). A fatal read error or the port's `disconnect`
//! event closes it with the reason; the errors the Web Serial API calls non-fatal (a break,
//! a framing or parity error, a buffer overrun: a baud rate mismatch's noise) are read past,
//! as the specification's reading loop does. `close()` cancels the reader and closes the port.
//!
//! Plain `js_sys::Reflect` calls: web-sys's Serial bindings need `--cfg=web_sys_unstable_apis`.

use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::{Rc, Weak};

use eframe::wasm_bindgen::{JsCast, JsValue, closure::Closure};
use eframe::web_sys;
use js_sys::{Function, Object, Promise, Reflect, Uint8Array};
use wasm_bindgen_futures::JsFuture;

use crate::i18n::tx;
use crate::live::port::{Port, PortEvent};

/// The most bytes waiting for a poll; more are dropped and counted (a second of a board at
/// 2 000 000 baud would not fill it at 60 frames a second).
pub const MAX_BUFFERED_BYTES: usize = 1 << 20;
/// The browser's own buffer for the port (its default, 255 bytes, loses data from a reader
/// that waits for the next frame).
pub const BROWSER_BUFFER_BYTES: u32 = 1 << 16;

/// The Web Serial API's read errors after which the port still reads (a new stream).
const NON_FATAL: [&str; 4] = [
    "BreakError",
    "FramingError",
    "ParityError",
    "BufferOverrunError",
];

const UNPLUGGED: &str = "The board was unplugged, or the device hung up.";

/// What the reader loop and the port share.
#[derive(Default)]
struct Shared {
    /// The port's name, once it streams, until reported.
    opened: Option<String>,
    bytes: VecDeque<u8>,
    dropped: u64,
    /// Why the port closed, until reported (`None` inside: it was asked to).
    #[allow(clippy::option_option)] // outer: whether it closed; inner: as `PortEvent::Closed`
    ended: Option<Option<String>>,
    finished: bool,
    /// `close()` was called: the loop stops and closes the port.
    closing: bool,
    /// The port's `disconnect` event came.
    unplugged: bool,
    /// Read errors read past (non-fatal).
    read_errors: u64,
    /// The stream's current reader, to cancel.
    reader: Option<JsValue>,
    /// The `disconnect` listener, kept alive while the port is open.
    on_disconnect: Option<(JsValue, Closure<dyn FnMut()>)>,
}

impl Shared {
    fn push(&mut self, chunk: &[u8]) {
        let room = MAX_BUFFERED_BYTES.saturating_sub(self.bytes.len());
        let kept = chunk.len().min(room);
        self.bytes.extend(&chunk[..kept]);
        self.dropped += (chunk.len() - kept) as u64;
    }

    /// Cancels the current read (its promise's rejection, when the stream has already
    /// failed, is expected: caught, so the console shows no error).
    fn cancel_reader(&self) {
        if let Some(reader) = &self.reader
            && let Ok(cancelling) = call(reader, "cancel", None)
        {
            let ignore = Closure::once_into_js(|_: JsValue| {});
            let _ = call(&cancelling, "catch", Some(&ignore));
        }
    }
}

/// A port picked in the browser's port picker, read by the browser's stream reader.
pub struct WebSerialPort {
    shared: Rc<RefCell<Shared>>,
}

/// Opens the port picker now (call from the user's click) and then the port at `baud`.
///
/// # Errors
/// A sentence when this browser cannot: not a secure context (http from another host), no
/// Web Serial (Firefox, Safari), or the picker refused at once.
pub fn open(baud: u32) -> Result<WebSerialPort, String> {
    let window = web_sys::window().ok_or_else(|| tx("no window").to_owned())?;
    let secure = Reflect::get(&window, &JsValue::from_str("isSecureContext"))
        .ok()
        .and_then(|v| v.as_bool());
    if secure == Some(false) {
        return Err(tx(
            "Web Serial needs a secure context: this page came over plain http from another \
             computer. Open it over https or from localhost — or use the simulated board or a \
             recording.",
        )
        .to_owned());
    }
    let serial = Reflect::get(&window.navigator(), &JsValue::from_str("serial"))
        .ok()
        .filter(|s| !s.is_undefined() && !s.is_null())
        .ok_or_else(|| {
            tx(
                "This browser has no Web Serial (Firefox and Safari do not offer it): connect \
                 the board in Chrome, Edge or another Chromium browser — or use the simulated \
                 board or a recording.",
            )
            .to_owned()
        })?;
    let picked = call(&serial, "requestPort", Some(&Object::new()))
        .and_then(JsCast::dyn_into::<Promise>)
        .map_err(|e| with_details(tx("The browser refused the port picker."), &e))?;
    let shared = Rc::new(RefCell::new(Shared::default()));
    let running = Rc::clone(&shared);
    wasm_bindgen_futures::spawn_local(async move {
        let port = JsFuture::from(picked).await;
        let why = match port {
            Ok(port) => {
                let why = stream(&port, baud, &running).await;
                let listener = running.borrow_mut().on_disconnect.take();
                if let Some((function, _closure)) = listener {
                    let _ = remove_listener(&port, &function);
                }
                if let Ok(closing) = call(&port, "close", None) {
                    let _ = JsFuture::from(Promise::resolve(&closing)).await;
                }
                why
            }
            Err(e) if js_name(&e) == "NotFoundError" => Some(tx("No port was chosen.").to_owned()),
            Err(e) => Some(with_details(tx("The browser refused the port picker."), &e)),
        };
        let mut s = running.borrow_mut();
        if s.ended.is_none() && !s.finished && !s.closing {
            s.ended = Some(why);
        }
    });
    Ok(WebSerialPort { shared })
}

/// Opens the picked `port` and reads it until it ends (the reason) or is closed (`None`).
async fn stream(port: &JsValue, baud: u32, shared: &Rc<RefCell<Shared>>) -> Option<String> {
    if shared.borrow().closing {
        return None;
    }
    let options = Object::new();
    let _ = Reflect::set(&options, &"baudRate".into(), &f64::from(baud).into());
    let _ = Reflect::set(
        &options,
        &"bufferSize".into(),
        &f64::from(BROWSER_BUFFER_BYTES).into(),
    );
    let opening = call(port, "open", Some(&options)).map(|p| Promise::resolve(&p));
    if let Err(e) = match opening {
        Ok(p) => JsFuture::from(p).await.map(|_| ()),
        Err(e) => Err(e),
    } {
        return Some(with_details(
            tx(
                "The port could not be opened: is another program (an Arduino serial monitor, \
                MotionCal) using it?",
            ),
            &e,
        ));
    }
    listen_for_disconnect(port, shared);
    {
        let mut s = shared.borrow_mut();
        if !s.closing {
            s.opened = Some(port_name(port));
        }
    }
    loop {
        if shared.borrow().closing {
            return None;
        }
        let readable = Reflect::get(port, &"readable".into()).unwrap_or(JsValue::NULL);
        if readable.is_null() || readable.is_undefined() {
            return Some(UNPLUGGED.to_owned());
        }
        let reader = match call(&readable, "getReader", None) {
            Ok(reader) => reader,
            Err(e) => return Some(with_details(tx("The port could not be read."), &e)),
        };
        shared.borrow_mut().reader = Some(reader.clone());
        let outcome = read_all(&reader, shared).await;
        shared.borrow_mut().reader = None;
        let _ = call(&reader, "releaseLock", None);
        let s = shared.borrow();
        if s.closing {
            return None;
        }
        if s.unplugged {
            return Some(UNPLUGGED.to_owned());
        }
        match outcome {
            Ok(()) => return Some(tx("The port stopped sending.").to_owned()),
            Err(e) if NON_FATAL.contains(&js_name(&e).as_str()) => {
                drop(s);
                shared.borrow_mut().read_errors += 1;
            }
            Err(e) if js_name(&e) == "NetworkError" => return Some(UNPLUGGED.to_owned()),
            Err(e) => return Some(with_details(tx("The port could not be read."), &e)),
        }
    }
}

/// Reads `reader` to its end (`Ok`) or its error.
async fn read_all(reader: &JsValue, shared: &Rc<RefCell<Shared>>) -> Result<(), JsValue> {
    loop {
        let result = JsFuture::from(Promise::resolve(&call(reader, "read", None)?)).await?;
        if Reflect::get(&result, &"done".into())?.as_bool() == Some(true) {
            return Ok(());
        }
        let value = Reflect::get(&result, &"value".into())?;
        if let Some(chunk) = value.dyn_ref::<Uint8Array>() {
            let mut s = shared.borrow_mut();
            if s.closing {
                return Ok(());
            }
            s.push(&chunk.to_vec());
        }
    }
}

fn listen_for_disconnect(port: &JsValue, shared: &Rc<RefCell<Shared>>) {
    let weak: Weak<RefCell<Shared>> = Rc::downgrade(shared);
    let closure = Closure::<dyn FnMut()>::new(move || {
        if let Some(shared) = weak.upgrade() {
            let mut s = shared.borrow_mut();
            s.unplugged = true;
            s.cancel_reader();
        }
    });
    let function: JsValue = closure.as_ref().clone();
    let added = Reflect::get(port, &"addEventListener".into())
        .and_then(JsCast::dyn_into::<Function>)
        .and_then(|f| f.call2(port, &"disconnect".into(), &function));
    if added.is_ok() {
        shared.borrow_mut().on_disconnect = Some((function, closure));
    }
}

fn remove_listener(port: &JsValue, function: &JsValue) -> Result<JsValue, JsValue> {
    Reflect::get(port, &"removeEventListener".into())?
        .dyn_into::<Function>()?
        .call2(port, &"disconnect".into(), function)
}

/// `target.method(arg)`.
fn call(target: &JsValue, method: &str, arg: Option<&JsValue>) -> Result<JsValue, JsValue> {
    let function: Function = Reflect::get(target, &JsValue::from_str(method))?.dyn_into()?;
    match arg {
        Some(arg) => function.call1(target, arg),
        None => function.call0(target),
    }
}

/// A `DOMException`'s name (`NotFoundError`, `NetworkError`, …).
fn js_name(e: &JsValue) -> String {
    Reflect::get(e, &"name".into())
        .ok()
        .and_then(|n| n.as_string())
        .unwrap_or_default()
}

/// `sentence (the browser's own words)`: [`crate::live::serial::in_lang`] translates the
/// sentence.
fn with_details(sentence: &str, e: &JsValue) -> String {
    let words = e
        .dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| {
            Reflect::get(e, &"message".into())
                .ok()
                .and_then(|m| m.as_string())
        })
        .or_else(|| e.as_string())
        .filter(|w| !w.is_empty());
    match words {
        Some(words) => format!("{sentence} ({words})"),
        None => sentence.to_owned(),
    }
}

/// The port's name: its USB vendor (where a common one) and ids, from `getInfo()`.
fn port_name(port: &JsValue) -> String {
    let info = call(port, "getInfo", None).unwrap_or(JsValue::UNDEFINED);
    let id = |key: &str| {
        Reflect::get(&info, &key.into())
            .ok()
            .and_then(|v| v.as_f64())
            .filter(|v| (0.0..=65535.0).contains(v))
            .map(|v| {
                #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // 0..=65535
                let id = v as u16;
                id
            })
    };
    let (Some(vendor), product) = (id("usbVendorId"), id("usbProductId")) else {
        return tx("serial port").to_owned();
    };
    let maker = match vendor {
        0x2341 | 0x2A03 => Some("Arduino"),
        0x239A => Some("Adafruit"),
        0x16C0 => Some("Teensy"),
        0x2E8A => Some("Raspberry Pi"),
        0x303A => Some("Espressif"),
        0x10C4 => Some("CP210x"),
        0x1A86 => Some("CH340"),
        0x0403 => Some("FTDI"),
        _ => None,
    };
    let ids = format!("USB {vendor:04x}:{:04x}", product.unwrap_or(0));
    maker.map_or_else(|| ids.clone(), |maker| format!("{maker} ({ids})"))
}

impl Port for WebSerialPort {
    fn poll(&mut self, max_bytes: usize) -> Vec<PortEvent> {
        let mut s = self.shared.borrow_mut();
        let mut events = Vec::new();
        if s.finished {
            return events;
        }
        if let Some(name) = s.opened.take() {
            events.push(PortEvent::Opened { name });
        }
        let n = s.bytes.len().min(max_bytes);
        if n > 0 {
            events.push(PortEvent::Bytes(s.bytes.drain(..n).collect()));
        }
        if s.bytes.is_empty()
            && let Some(reason) = s.ended.take()
        {
            s.finished = true;
            events.push(PortEvent::Closed { reason });
        }
        events
    }

    fn dropped_bytes(&self) -> u64 {
        self.shared.borrow().dropped
    }

    fn close(&mut self) {
        let mut s = self.shared.borrow_mut();
        if s.closing {
            return;
        }
        s.closing = true;
        s.cancel_reader();
        if !s.finished {
            s.bytes.clear();
            s.opened = None;
            s.ended = Some(None);
        }
    }
}

impl Drop for WebSerialPort {
    fn drop(&mut self) {
        self.close();
    }
}
