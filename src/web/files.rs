//! Files in the browser: downloads (a `Blob` behind a temporary link; a PNG drawn on a 2D
//! canvas and downloaded as its data URL) and the file picker
//! (a hidden `<input type=file>`), whose file is read asynchronously into the app's
//! [`Inbox`].

use eframe::wasm_bindgen::{JsCast as _, JsValue, closure::Closure};
use eframe::web_sys;

use crate::files::{Destination, Inbox, IncomingFile};
use crate::i18n::tx;
use crate::notice::Said;

/// The browser's own words (its language, not the lab's).
fn js_message(e: &JsValue) -> String {
    e.as_string()
        .or_else(|| {
            e.dyn_ref::<js_sys::Error>()
                .map(|e| String::from(e.message()))
        })
        .unwrap_or_else(|| format!("{e:?}"))
}

fn js_said(e: &JsValue) -> Said {
    Said::same(js_message(e))
}

/// Downloads `bytes` as a file called `name` of type `mime`.
///
/// # Errors
/// The browser's message when it refuses.
pub fn download(name: &str, mime: &str, bytes: &[u8]) -> Result<(), Said> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| Said::tr(tx("no document")))?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(|e| js_said(&e))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|e| js_said(&e))?;
    click_link(&document, &url, name)?;
    // The download has started from the URL; the object can go once the click is handled.
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(window) = web_sys::window() {
        let _ = window
            .set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000);
    }
    Ok(())
}

fn click_link(document: &web_sys::Document, href: &str, name: &str) -> Result<(), Said> {
    let link: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|e| js_said(&e))?
        .dyn_into()
        .map_err(|_| Said::tr(tx("not a link")))?;
    link.set_href(href);
    link.set_download(name);
    link.click();
    Ok(())
}

/// Downloads `image` as a PNG file called `name`, encoded by the browser (a 2D canvas).
///
/// # Errors
/// The browser's message when it refuses.
pub fn download_png(name: &str, image: &eframe::egui::ColorImage) -> Result<(), Said> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| Said::tr(tx("no document")))?;
    let [w, h] = image.size.map(|n| u32::try_from(n).unwrap_or(u32::MAX));
    let canvas: web_sys::HtmlCanvasElement = document
        .create_element("canvas")
        .map_err(|e| js_said(&e))?
        .dyn_into()
        .map_err(|_| Said::tr(tx("not a canvas")))?;
    canvas.set_width(w);
    canvas.set_height(h);
    let context: web_sys::CanvasRenderingContext2d = canvas
        .get_context("2d")
        .map_err(|e| js_said(&e))?
        .ok_or_else(|| Said::tr(tx("no 2D canvas")))?
        .dyn_into()
        .map_err(|_| Said::tr(tx("not a 2D context")))?;
    let rgba: Vec<u8> = image
        .pixels
        .iter()
        .flat_map(eframe::egui::Color32::to_srgba_unmultiplied)
        .collect();
    let data = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
        eframe::wasm_bindgen::Clamped(&rgba),
        w,
        h,
    )
    .map_err(|e| js_said(&e))?;
    context
        .put_image_data(&data, 0.0, 0.0)
        .map_err(|e| js_said(&e))?;
    let url = canvas.to_data_url().map_err(|e| js_said(&e))?;
    click_link(&document, &url, name)
}

/// Opens the browser's file picker for a layout (JSON) or stations (CSV) file; the chosen file
/// arrives in `inbox` for `target`, and `ctx` is asked to repaint.
///
/// # Errors
/// The browser's message when the picker cannot be made.
pub fn pick(inbox: &Inbox, target: Destination, ctx: &eframe::egui::Context) -> Result<(), Said> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| Said::tr(tx("no document")))?;
    let input: web_sys::HtmlInputElement = document
        .create_element("input")
        .map_err(|e| js_said(&e))?
        .dyn_into()
        .map_err(|_| Said::tr(tx("not an input")))?;
    input.set_type("file");
    input.set_accept(match target {
        Destination::Layout(_) | Destination::Profile | Destination::Limits => {
            ".json,application/json"
        }
        // A survey with tabs or `;` between fields is often a .tsv or a .txt.
        Destination::Survey => ".csv,.tsv,.txt,text/csv,text/tab-separated-values,text/plain",
        Destination::Stations | Destination::Recording => ".csv,text/csv",
    });
    let (inbox, ctx, picked) = (inbox.clone(), ctx.clone(), input.clone());
    let on_change = Closure::once_into_js(move || {
        let Some(file) = picked.files().and_then(|f| f.get(0)) else {
            return;
        };
        wasm_bindgen_futures::spawn_local(async move {
            let bytes = wasm_bindgen_futures::JsFuture::from(file.array_buffer())
                .await
                .map(|buffer| js_sys::Uint8Array::new(&buffer).to_vec())
                .map_err(|e| js_message(&e));
            inbox.push(IncomingFile {
                name: file.name(),
                bytes,
                target: Some(target),
            });
            ctx.request_repaint();
        });
    });
    input
        .add_event_listener_with_callback("change", on_change.unchecked_ref())
        .map_err(|e| js_said(&e))?;
    input.click();
    Ok(())
}
