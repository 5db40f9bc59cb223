//! The browser side: starting the app on the page's canvas, the address bar (`#alpha=..&…`)
//! both ways, and `window.fluxgateLab`, the handle for scripts and teachers.

use eframe::wasm_bindgen::{JsCast as _, JsValue, closure::Closure};
use eframe::web_sys;
use js_sys::{Object, Reflect};

use crate::app::FluxgateLab;

mod budget;
pub(crate) mod files;
mod handle;
mod live_script;
pub(crate) mod serial;
mod serial_probe;

use handle::{
    frame_times, layout_object, number_or_null, set, set_params, slider_rect, state_object,
};

/// The canvas the app draws on (see `index.html`).
const CANVAS_ID: &str = "fluxgate_canvas";
/// The element that says "Loading…" or why the app could not start.
const STATUS_ID: &str = "fluxgate_status";

/// How often the address is rewritten while a slider is dragged, milliseconds.
const HASH_INTERVAL_MS_U64: u64 = 250;
const HASH_INTERVAL_MS: f64 = HASH_INTERVAL_MS_U64 as f64;

/// The app's share of the web glue: the address it last wrote, and frame bookkeeping.
pub struct AppBridge {
    ctx: eframe::egui::Context,
    /// An address that arrived by `hashchange`, to apply at the next frame.
    pending_hash: Option<String>,
    /// The address last written (or read), as [`crate::address::to_query`] writes it.
    synced: Option<Synced>,
    /// When the address was last written, `now_ms()`.
    hash_written_ms: f64,
    frames: u64,
    first_ui_ms: Option<f64>,
    first_frame_ms: Option<f64>,
    /// Canvas pixels per CSS pixel, as measured on the canvas itself.
    pub(crate) canvas_ratio: f64,
    /// `fluxgateLab.serialProbe()`'s port.
    serial_probe: serial_probe::SerialProbe,
}

impl AppBridge {
    pub(crate) fn new(ctx: eframe::egui::Context) -> Self {
        Self {
            ctx,
            pending_hash: None,
            synced: None,
            hash_written_ms: f64::NEG_INFINITY,
            frames: 0,
            first_ui_ms: None,
            first_frame_ms: None,
            canvas_ratio: 1.0,
            serial_probe: serial_probe::SerialProbe::default(),
        }
    }
}

use crate::clock::now_ms;

fn location_hash() -> String {
    web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default()
}

fn show_status(text: Option<&str>) {
    let Some(element) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id(STATUS_ID))
    else {
        return;
    };
    match text {
        Some(text) => {
            element.set_text_content(Some(text));
            let _ = element.set_attribute("class", "error");
            let _ = element.remove_attribute("hidden");
        }
        None => {
            let _ = element.set_attribute("hidden", "");
        }
    }
}

/// Called at the start of every frame: the first reads the address, later ones apply any
/// address that changed, and the second records when the first frame was on screen.
pub(crate) fn before_frame(app: &mut FluxgateLab) {
    measure_canvas(app);
    let bridge = &mut app.web;
    bridge.frames += 1;
    match bridge.frames {
        1 => {
            mark("fluxgate:first-ui");
            bridge.first_ui_ms = Some(now_ms());
            show_status(None);
            let hash = location_hash();
            // The address wins when it holds anything; else the last visit's state.
            match crate::persist::load() {
                Some(stored) if hash.trim_start_matches('#').is_empty() => {
                    app.restore(&stored);
                    write_hash(app);
                }
                _ => {
                    app.apply_query(&hash);
                    app.web.synced = Some(synced_state(app));
                    // What a link opened is what the next visit finds.
                    if app.remember && !hash.trim_start_matches('#').is_empty() {
                        crate::persist::save(&crate::address::to_query(&app.state));
                    }
                }
            }
            // Make sure a second frame follows, to time the first.
            app.web.ctx.request_repaint();
            return;
        }
        2 => {
            mark("fluxgate:first-frame");
            bridge.first_frame_ms = Some(now_ms());
        }
        _ => {}
    }
    if let Some(hash) = bridge.pending_hash.take() {
        app.apply_query(&hash);
        app.web.synced = Some(synced_state(app));
    }
}

/// Keeps egui's points equal to CSS pixels (times the lecture zoom) even where the browser's
/// `devicePixelRatio` disagrees with the canvas's real device-pixel size, as headless
/// Chromium's emulations do (Playwright's `deviceScaleFactor` gives a 1× canvas with a ratio of
/// 2; `--force-device-scale-factor` a 2× canvas with a ratio of 1). eframe sizes the canvas from
/// `devicePixelContentBoxSize` but scales egui by `devicePixelRatio`; where the two agree, as on
/// a real display, nothing changes.
fn measure_canvas(app: &mut FluxgateLab) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let Some(canvas) = window
        .document()
        .and_then(|d| d.get_element_by_id(CANVAS_ID))
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
    else {
        return;
    };
    let css_width = canvas.get_bounding_client_rect().width();
    if css_width < 1.0 {
        return;
    }
    let ratio = f64::from(canvas.width()) / css_width;
    let dpr = window.device_pixel_ratio();
    app.web.canvas_ratio = ratio;
    let correction = ratio / dpr;
    // Rounding of the canvas size makes the two differ by a pixel or so: not a mismatch.
    #[allow(clippy::cast_possible_truncation)] // a ratio of two display scales, near 1
    let correction = if (correction - 1.0).abs() < 0.05 {
        1.0
    } else {
        correction as f32
    };
    app.zoom_correction = correction;
}

/// Called at the end of every frame: writes the parameters into the address when they
/// changed (`replaceState`, so no `hashchange` and no history entry per slider step).
pub(crate) fn after_frame(app: &mut FluxgateLab) {
    if app.web.frames == 1 {
        mark("fluxgate:first-ui-done");
    }
    // `replaceState` can cost several milliseconds while the browser is busy (and browsers
    // throttle it): not while a slider is being dragged (the address follows when it is let
    // go), and otherwise at most every HASH_INTERVAL_MS (once more after the last change).
    // While dragging the address is not even built: the frames that move a slider are the
    // ones the frame budget is about, and it would not be written on them anyway.
    let dragging = app
        .web
        .ctx
        .input(|i| i.pointer.any_down() || i.pointer.is_decidedly_dragging())
        || app.web.ctx.dragged_id().is_some();
    if !dragging && app.web.synced == Some(synced_state(app)) {
        return;
    }
    if dragging || now_ms() - app.web.hash_written_ms < HASH_INTERVAL_MS {
        app.web
            .ctx
            .request_repaint_after(std::time::Duration::from_millis(HASH_INTERVAL_MS_U64));
        return;
    }
    write_hash(app);
}

/// What the address holds: the angles and the settings, as the address writes them (so the
/// page compares exactly what it would write; the camera and the panels are not in it).
pub(super) fn synced_state(app: &FluxgateLab) -> Synced {
    crate::address::to_query(&app.state)
}

/// What the address holds: its text, without the `#`.
type Synced = String;

/// Writes the parameters into the address now.
pub(super) fn write_hash(app: &mut FluxgateLab) {
    app.web.hash_written_ms = now_ms();
    let query = synced_state(app);
    app.web.synced = Some(query.clone());
    if app.remember {
        crate::persist::save(&query);
    }
    let url = format!("#{query}");
    if let Some(history) = web_sys::window().and_then(|w| w.history().ok()) {
        let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(&url));
    }
}

/// A performance mark `name` (the start-up's steps, for the browser's timeline and the e2e).
fn mark(name: &str) {
    if let Some(performance) = web_sys::window().and_then(|w| w.performance()) {
        let _ = performance.mark(name);
    }
}

/// Starts the app on the page's canvas; installs `window.fluxgateLab` once it runs.
pub fn start() {
    mark("fluxgate:start");
    // Warnings and errors to the console; the end-to-end tests fail on console errors.
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
    let runner = eframe::WebRunner::new();
    wasm_bindgen_futures::spawn_local(async move {
        let Some(canvas) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id(CANVAS_ID))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_status(Some(
                "Fluxgate Lab could not start: the page has no canvas.",
            ));
            return;
        };
        let options = web_options().await;
        mark("fluxgate:webgpu-answered");
        let result = runner
            .start(
                canvas,
                options,
                Box::new(|cc| {
                    mark("fluxgate:graphics-ready");
                    let mut app = FluxgateLab::new(cc);
                    mark("fluxgate:app-created");
                    app.remember = true;
                    if let Some(tag) = web_sys::window().and_then(|w| w.navigator().language()) {
                        app.system_lang = crate::i18n::Lang::from_locale(&tag);
                    }
                    Ok(Box::new(app))
                }),
            )
            .await;
        match result {
            Ok(()) => {
                if let Err(e) = install(&runner) {
                    log::error!("window.fluxgateLab could not be installed: {e:?}");
                }
            }
            Err(e) => {
                let why = e
                    .as_string()
                    .or_else(|| {
                        e.dyn_ref::<js_sys::Error>()
                            .map(|e| String::from(e.message()))
                    })
                    .unwrap_or_else(|| format!("{e:?}"));
                show_status(Some(&format!(
                    "Fluxgate Lab could not start in this browser: {why}. It needs WebGPU or \
                     WebGL2 — try a current Chrome, Edge, Firefox or Safari, with hardware \
                     acceleration turned on."
                )));
            }
        }
    });
}

/// The options for eframe: WebGPU where the browser has an adapter, else WebGL2. The loader
/// asks for the adapter early (`window.fluxgateWebGpu`); without its answer, wgpu asks itself.
async fn web_options() -> eframe::WebOptions {
    let mut options = eframe::WebOptions::default();
    let answer = web_sys::window()
        .and_then(|w| Reflect::get(&w, &JsValue::from_str("fluxgateWebGpu")).ok())
        .and_then(|v| v.dyn_into::<js_sys::Promise>().ok());
    let Some(answer) = answer else {
        return options;
    };
    let has_webgpu = wasm_bindgen_futures::JsFuture::from(answer)
        .await
        .ok()
        .and_then(|v| v.as_bool());
    if has_webgpu == Some(false)
        && let eframe::egui_wgpu::WgpuSetup::CreateNew(create_new) =
            &mut options.wgpu_options.wgpu_setup
    {
        create_new.instance_descriptor.backends = eframe::wgpu::Backends::GL;
    }
    options
}

/// Adds a function `name` to `target`, calling `f` with the app (or returning `null` when
/// the app is unavailable, e.g. after a panic).
fn method<F>(runner: &eframe::WebRunner, target: &Object, name: &str, f: F)
where
    F: Fn(&mut FluxgateLab, JsValue) -> JsValue + 'static,
{
    let runner = runner.clone();
    let closure = Closure::<dyn Fn(JsValue) -> JsValue>::new(move |arg: JsValue| {
        runner
            .app_mut::<FluxgateLab>()
            .map_or(JsValue::NULL, |mut app| f(&mut app, arg))
    });
    set(target, name, closure.as_ref());
    closure.forget(); // lives as long as the page
}

fn install(runner: &eframe::WebRunner) -> Result<(), JsValue> {
    let window = web_sys::window().ok_or("no window")?;
    let handle = Object::new();
    method(runner, &handle, "state", |app, _| state_object(app).into());
    method(runner, &handle, "set", |app, values| {
        set_params(app, &values).into()
    });
    method(runner, &handle, "firstFrameMs", |app, _| {
        number_or_null(app.web.first_frame_ms)
    });
    method(runner, &handle, "frameTimes", |app, _| {
        frame_times(app).into()
    });
    method(runner, &handle, "timings", |app, _| {
        let o = Object::new();
        set(&o, "created", &JsValue::from_f64(app.created_ms));
        set(
            &o,
            "rendererSetup",
            &JsValue::from_f64(app.renderer_setup_ms),
        );
        set(&o, "firstUi", &number_or_null(app.web.first_ui_ms));
        set(&o, "firstFrame", &number_or_null(app.web.first_frame_ms));
        o.into()
    });
    method(runner, &handle, "clearFrameTimes", |app, _| {
        app.clear_frame_times();
        JsValue::UNDEFINED
    });
    method(runner, &handle, "sliderRect", |app, key| {
        slider_rect(app, &key.as_string().unwrap_or_default())
    });
    method(runner, &handle, "layout", |app, _| {
        layout_object(app).into()
    });
    method(runner, &handle, "calibrate", |app, _| {
        let lang = app.lang();
        app.panels.calibration.start(&app.state, lang);
        app.web.ctx.request_repaint();
        app.panels
            .calibration
            .problem_said(lang)
            .map_or(JsValue::NULL, |why| JsValue::from_str(&why))
    });
    method(runner, &handle, "budget", |app, spec| {
        budget::promise(app, &spec)
    });
    method(runner, &handle, "export", |app, what| {
        let ctx = app.web.ctx.clone();
        let result = crate::export::Action::parse(&what.as_string().unwrap_or_default())
            .and_then(|action| app.perform(&ctx, action));
        ctx.request_repaint();
        result.map_or_else(|why| JsValue::from_str(&why), |()| JsValue::NULL)
    });
    method(runner, &handle, "reset", |app, _| {
        app.reset_everything();
        app.web.ctx.request_repaint();
        JsValue::UNDEFINED
    });
    method(runner, &handle, "serialProbe", |app, command| {
        serial_probe::call(&mut app.web.serial_probe, &command)
    });
    method(runner, &handle, "backend", |app, _| {
        JsValue::from_str(app.backend())
    });
    {
        let runner = runner.clone();
        let closure = Closure::<dyn Fn() -> bool>::new(move || runner.has_panicked());
        set(&handle, "hasPanicked", closure.as_ref());
        closure.forget();
    }
    {
        let runner = runner.clone();
        let closure = Closure::<dyn Fn() -> JsValue>::new(move || {
            runner
                .panic_summary()
                .map_or(JsValue::NULL, |s| JsValue::from_str(&s.message()))
        });
        set(&handle, "panicMessage", closure.as_ref());
        closure.forget();
    }
    set(&window, "fluxgateLab", &handle);

    // The address bar: a changed hash is applied at the next frame.
    let runner = runner.clone();
    let on_hashchange = Closure::<dyn Fn()>::new(move || {
        if let Some(mut app) = runner.app_mut::<FluxgateLab>() {
            app.web.pending_hash = Some(location_hash());
            app.web.ctx.request_repaint();
        }
    });
    window
        .add_event_listener_with_callback("hashchange", on_hashchange.as_ref().unchecked_ref())?;
    on_hashchange.forget();
    Ok(())
}
