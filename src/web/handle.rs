//! The objects `window.fluxgateLab` hands to scripts: `state()`, `set()`, `layout()`,
//! `frameTimes()`, `sliderRect()` — plain JS objects built from the app's state.

use eframe::wasm_bindgen::JsValue;
use fluxgate_model::Method;
use js_sys::{Array, Object, Reflect};

use crate::app::FluxgateLab;
use crate::params::{Param, ParamError};
use crate::readout::{Reported, Shown as _};
use crate::state::live::LiveSource;

pub(super) fn set(target: &Object, key: &str, value: &JsValue) {
    let _ = Reflect::set(target, &JsValue::from_str(key), value);
}

pub(super) fn number_or_null(v: Option<f64>) -> JsValue {
    v.filter(|v| v.is_finite())
        .map_or(JsValue::NULL, JsValue::from_f64)
}

/// `fluxgateLab.state()`: parameters, readings, and every method's recovered angles.
pub(super) fn state_object(app: &mut FluxgateLab) -> Object {
    let out = Object::new();
    set_inputs(app, &out);
    set(
        &out,
        "believedSameAsBuilt",
        &JsValue::from_bool(app.state.params.believed.is_none()),
    );
    // The map's summary once it is at full resolution for the current state; null while it
    // is refining, or when the map is not shown.
    let map = app
        .panels
        .map
        .map
        .summary()
        .filter(|s| {
            s.method == app.state.analysis.map_method()
                && app.state.analysis.shown == crate::analysis::Analysis::Map
                && app.panels.map.map.is_for(&app.state.params)
        })
        .map_or(JsValue::NULL, |s| {
            let o = Object::new();
            set(&o, "method", &JsValue::from_str(s.method.name()));
            set(&o, "worst_abs_alpha", &number_or_null(s.worst_abs_alpha));
            set(&o, "rms_alpha", &number_or_null(s.rms_alpha));
            #[allow(clippy::cast_precision_loss)] // 64 800 cells at most
            set(
                &o,
                "undefined_cells",
                &JsValue::from_f64(s.undefined_cells as f64),
            );
            o.into()
        });
    set(&out, "map", &map);
    set(&out, "calibration", &calibration_object(app));
    set(&out, "live", &super::live_script::live_object(app));
    set(&out, "measured", &measured_object(app));
    set(&out, "survey", &survey_object(app));
    set(&out, "candidates", &candidates_array(app));

    let readout = app.readout().clone();
    let readings = Object::new();
    let [gx, gy, gz, fx, fy, fz] = readout.readings.to_array();
    for (k, v) in [
        ("gx", gx),
        ("gy", gy),
        ("gz", gz),
        ("Fx", fx),
        ("Fy", fy),
        ("Fz", fz),
    ] {
        set(&readings, k, &JsValue::from_f64(v));
    }
    set(&out, "readings", &readings);

    let solutions = Object::new();
    for method in Method::ALL {
        let Some(s) = readout.solution(method) else {
            continue;
        };
        let o = Object::new();
        let errors = Object::new();
        for which in Reported::ALL {
            set(&o, which.key(), &number_or_null(s.degrees(which)));
            set(
                &errors,
                which.key(),
                &number_or_null(readout.error_degrees(s, which)),
            );
        }
        set(
            &o,
            "error",
            &s.problem
                .as_deref()
                .map_or(JsValue::NULL, JsValue::from_str),
        );
        set(&o, "error_deg", &errors);
        set(&solutions, method.name(), &o);
    }
    set(&out, "solutions", &solutions);

    let notices = Array::new();
    let lang = app.lang();
    for n in app.notices().iter() {
        for e in &n.lines {
            let (source, line) = (n.source.english(), e.in_lang(lang));
            notices.push(&JsValue::from_str(&format!("{source}: {line}")));
        }
    }
    set(&out, "messages", &notices);
    set(&out, "backend", &JsValue::from_str(app.backend()));
    out
}

/// `fluxgateLab.set({...})`: applies every good key exactly; returns the problems.
pub(super) fn set_params(app: &mut FluxgateLab, values: &JsValue) -> Array {
    let mut errors = Vec::new();
    let entries = Object::entries(&Object::from(values.clone()));
    for entry in entries.iter() {
        let pair = Array::from(&entry);
        let key = pair.get(0).as_string().unwrap_or_default();
        let value = pair.get(1);
        if key == "survey_station" {
            if let Err(e) = select_station(app, &value) {
                errors.push(e);
            }
            continue;
        }
        if key == "live_record" {
            if let Err(e) = super::live_script::live_record(app, &value) {
                errors.push(e);
            }
            continue;
        }
        let Some(param) = Param::from_key(&key) else {
            // A setting (`analysis`, `tol_beta1`, `budget_theta`, …): as in the address.
            let text = value
                .as_string()
                .or_else(|| value.as_f64().map(|x| x.to_string()))
                .or_else(|| {
                    value
                        .as_bool()
                        .map(|b| if b { "1" } else { "0" }.to_owned())
                })
                .unwrap_or_else(|| format!("{value:?}"));
            match crate::address::apply_pair(&mut app.state, &key, &text) {
                Err(e) => errors.push(e),
                // `live` named again after an unplug: connect again, as *Reconnect* does.
                Ok(()) if key == "live" && app.state.live.source != LiveSource::Off => {
                    app.panels.live.reopen_if_closed();
                }
                // `live: 'off'` stops a replay too, as the Off button does (a replay is no
                // source of the address's, so the state alone would not end it).
                Ok(()) if key == "live" => app.panels.live.stop(&mut app.state),
                Ok(()) => {}
            }
            continue;
        };
        let number = value
            .as_f64()
            .or_else(|| value.as_string().and_then(|s| s.trim().parse().ok()));
        let result = match number {
            Some(v) => app.state.params.set(param, v),
            None => Err(ParamError::NotANumber {
                param,
                value: value.as_string().unwrap_or_else(|| format!("{value:?}")),
            }),
        };
        if let Err(e) = result {
            errors.push(e);
        }
    }
    let out = errors
        .iter()
        .map(|e| JsValue::from_str(&e.to_string()))
        .collect::<Array>();
    // The returned problems stay English (scripts read them); the notice is in the UI's
    // language.
    app.set_notice("set() call", &errors);
    // A script's change is a deliberate one: the address follows at once.
    if app.web.synced.is_some() && app.web.synced != Some(super::synced_state(app)) {
        super::write_hash(app);
    }
    app.web.ctx.request_repaint();
    out
}

/// `fluxgateLab.frameTimes()`: one object per recent frame, milliseconds.
pub(super) fn frame_times(app: &FluxgateLab) -> Array {
    app.frame_times()
        .samples()
        .iter()
        .map(|t| {
            let o = Object::new();
            set(&o, "frame", &JsValue::from_f64(t.frame as f64));
            set(&o, "passes", &JsValue::from_f64(f64::from(t.passes)));
            set(&o, "total", &JsValue::from_f64(t.total_ms));
            set(&o, "controls", &JsValue::from_f64(t.controls_ms));
            set(&o, "readouts", &JsValue::from_f64(t.readouts_ms));
            set(&o, "view", &JsValue::from_f64(t.view_ms));
            set(&o, "glue", &JsValue::from_f64(t.glue_ms));
            set(&o, "changed", &JsValue::from_bool(t.changed));
            set(&o, "eframePrevious", &number_or_null(t.eframe_previous_ms));
            JsValue::from(o)
        })
        .collect()
}

pub(super) fn slider_rect(app: &FluxgateLab, key: &str) -> JsValue {
    let Some((_, rect)) = app
        .panels
        .controls
        .slider_rects
        .iter()
        .find(|(p, _)| p.key() == key)
    else {
        return JsValue::NULL;
    };
    rect_object(*rect * css_per_point(app))
}

/// `{arrangement, window, toolbar, controls, readouts, view, sliders, controlsContent,
/// pixelsPerPoint, zoom, canvasRatio, viewTargetPx, theme, lecture, helpOpen}`: where the last
/// frame put everything, in CSS pixels; `controls`/`readouts` are `null` when hidden;
/// `controlsContent` is `{width, visibleWidth}` of the angles panel's content (wider than
/// visible: something is clipped); `viewTargetPx` is the 3D view's render target in device
/// pixels.
pub(super) fn layout_object(app: &FluxgateLab) -> Object {
    let l = &app.layout;
    // The zoom the user chose (lecture mode), without the page glue's pixel-ratio correction.
    let zoom = app.web.ctx.zoom_factor() / app.zoom_correction;
    // CSS pixels per point: egui's pixels per point over the canvas's pixels per CSS pixel.
    let css_per_point = css_per_point(app);
    let css = |r: eframe::egui::Rect| rect_object(r * css_per_point);
    let o = Object::new();
    set(&o, "arrangement", &JsValue::from_str(l.arrangement.name()));
    set(&o, "window", &css(l.window));
    set(&o, "toolbar", &css(l.toolbar));
    set(&o, "controls", &l.controls.map_or(JsValue::NULL, css));
    set(&o, "readouts", &l.readouts.map_or(JsValue::NULL, css));
    set(&o, "view", &css(l.view));
    let sliders = Object::new();
    for (param, rect) in &app.panels.controls.slider_rects {
        set(&sliders, param.key(), &css(*rect));
    }
    set(&o, "sliders", &sliders);
    if let Some(c) = l.controls_content {
        let content = Object::new();
        set(
            &content,
            "width",
            &JsValue::from_f64(f64::from(c.content * css_per_point)),
        );
        set(
            &content,
            "visibleWidth",
            &JsValue::from_f64(f64::from(c.visible * css_per_point)),
        );
        set(&o, "controlsContent", &content);
    } else {
        set(&o, "controlsContent", &JsValue::NULL);
    }
    set(
        &o,
        "pixelsPerPoint",
        &JsValue::from_f64(f64::from(app.web.ctx.pixels_per_point())),
    );
    set(&o, "zoom", &JsValue::from_f64(f64::from(zoom)));
    set(&o, "canvasRatio", &JsValue::from_f64(app.web.canvas_ratio));
    // eframe maps a pointer's client position to points by dividing by egui's zoom, which
    // assumes the browser's devicePixelRatio is the canvas's: where they disagree (headless
    // emulations) pointer events must be scaled by this to land where things are drawn.
    set(
        &o,
        "inputScale",
        &JsValue::from_f64(f64::from(app.web.ctx.zoom_factor() / css_per_point)),
    );
    let target = Object::new();
    set(
        &target,
        "width",
        &JsValue::from_f64(f64::from(app.panels.view.target_px[0])),
    );
    set(
        &target,
        "height",
        &JsValue::from_f64(f64::from(app.panels.view.target_px[1])),
    );
    set(&o, "viewTargetPx", &target);
    let theme = app.state.appearance.theme(&app.web.ctx);
    set(&o, "theme", &JsValue::from_str(theme.name()));
    set(
        &o,
        "lecture",
        &JsValue::from_bool(app.state.appearance.lecture),
    );
    set(&o, "helpOpen", &JsValue::from_bool(app.panels.help_open));
    o
}

pub(super) fn rect_object(rect: eframe::egui::Rect) -> JsValue {
    let o = Object::new();
    for (k, v) in [
        ("x", rect.left()),
        ("y", rect.top()),
        ("width", rect.width()),
        ("height", rect.height()),
    ] {
        set(&o, k, &JsValue::from_f64(f64::from(v)));
    }
    o.into()
}

/// CSS pixels per egui point: egui's pixels per point over the canvas's pixels per CSS pixel.
fn css_per_point(app: &FluxgateLab) -> f32 {
    #[allow(clippy::cast_possible_truncation)] // a display scale
    let css = (f64::from(app.web.ctx.pixels_per_point()) / app.web.canvas_ratio) as f32;
    css
}

/// `state().measured`: where the readings shown come from (`{source, station, truth}`);
/// `null` while simulated.
fn measured_object(app: &FluxgateLab) -> JsValue {
    // Readings from data shown in place of the simulated ones: where from; null: simulated.
    app.state.measured.map_or(JsValue::NULL, |m| {
        let o = Object::new();
        let (source, station) = match m.source {
            crate::state::measured::MeasuredSource::Survey { station } => ("survey", Some(station)),
            crate::state::measured::MeasuredSource::Live => ("live", None),
        };
        set(&o, "source", &JsValue::from_str(source));
        #[allow(clippy::cast_precision_loss)] // a station's index
        set(
            &o,
            "station",
            &station.map_or(JsValue::NULL, |s| JsValue::from_f64(s as f64)),
        );
        set(&o, "truth", &JsValue::from_bool(m.truth.is_some()));
        o.into()
    })
}

/// `state().survey`: the Survey tab's survey — `{file, rows, pass, fail, undefined,
/// selected, done}` (`selected` the 0-based row, or null) — `null` with none open.
#[allow(clippy::cast_precision_loss)] // counts of rows
fn survey_object(app: &FluxgateLab) -> JsValue {
    let survey = &app.panels.survey;
    let Some(read) = survey.survey() else {
        return JsValue::NULL;
    };
    let o = Object::new();
    set(&o, "file", &JsValue::from_str(&read.name));
    set(&o, "rows", &JsValue::from_f64(read.rows.len() as f64));
    let c = read.counts;
    set(&o, "pass", &JsValue::from_f64(c.pass as f64));
    set(&o, "fail", &JsValue::from_f64(c.fail as f64));
    set(&o, "undefined", &JsValue::from_f64(c.undefined as f64));
    set(
        &o,
        "selected",
        &survey
            .selected
            .map_or(JsValue::NULL, |s| JsValue::from_f64(s as f64)),
    );
    set(&o, "done", &JsValue::from_bool(read.done()));
    o.into()
}

/// `set({survey_station: N})`: selects the survey's row N (0-based), as a click on it does.
fn select_station(app: &mut FluxgateLab, value: &JsValue) -> Result<(), ParamError> {
    let text = value
        .as_f64()
        .map(|x| x.to_string())
        .or_else(|| value.as_string())
        .unwrap_or_else(|| format!("{value:?}"));
    let bad = || ParamError::BadSetting {
        key: "survey_station".to_owned(),
        value: text.clone(),
        expected: crate::i18n::tx("a row of the open survey, from 0"),
    };
    let n = text.trim().parse::<usize>().map_err(|_| bad())?;
    app.panels
        .survey
        .select(&mut app.state, n)
        .map_err(|_| bad())
}

/// `state().candidates`: each pinned candidate's `{name, layout, verdicts}` — its layout's
/// values by key, and once every candidate's budget has run each requirement's
/// `{limit, value, pass}` (null before).
fn candidates_array(app: &mut FluxgateLab) -> Array {
    use fluxgate_model::{ChannelKey, LayoutKey};
    app.panels.compare.job.sync(&app.state);
    let report = match app.panels.compare.job.report(&app.state) {
        crate::review_job::ReportState::Ready(report) => Some(report),
        _ => None,
    };
    let out = Array::new();
    for (i, c) in app.state.candidates.pinned.iter().enumerate() {
        let o = Object::new();
        set(&o, "name", &JsValue::from_str(&c.name));
        let layout = Object::new();
        for key in LayoutKey::ALL {
            set(&layout, key.name(), &JsValue::from_f64(c.layout.get(key)));
        }
        for key in ChannelKey::ALL {
            set(
                &layout,
                key.name(),
                &JsValue::from_f64(c.layout.channel(key)),
            );
        }
        set(&o, "layout", &layout);
        let verdicts =
            report
                .as_ref()
                .and_then(|r| r.candidates.get(i))
                .map_or(JsValue::NULL, |r| {
                    let v = Object::new();
                    for verdict in &r.verdicts {
                        let one = Object::new();
                        set(&one, "limit", &JsValue::from_f64(verdict.limit));
                        set(&one, "value", &number_or_null(verdict.value));
                        set(&one, "pass", &JsValue::from_bool(verdict.pass));
                        set(&v, verdict.key, &one);
                    }
                    v.into()
                });
        set(&o, "verdicts", &verdicts);
        out.push(&o);
    }
    out
}

/// `state().calibration`: the calibration tab's fit, `null` before the first.
fn calibration_object(app: &FluxgateLab) -> JsValue {
    let Some(run) = &app.panels.calibration.run else {
        return JsValue::NULL;
    };
    let o = Object::new();
    set(&o, "mode", &JsValue::from_str(run.mode().name()));
    #[allow(clippy::cast_precision_loss)] // a few hundred stations
    let stations = run.stations.orientations().len() as f64;
    set(&o, "stations", &JsValue::from_f64(stations));
    set(&o, "running", &JsValue::from_bool(run.result.is_none()));
    let (iterations, rms, error) = match (&run.result, run.progress()) {
        (_, Some((i, rms))) => (i, rms, None),
        (Some(Ok(fit)), _) => (fit.iterations, fit.residual_rms, None),
        (Some(Err(why)), _) => (0, f64::NAN, Some(why.clone())),
        (None, None) => (0, f64::NAN, None),
    };
    #[allow(clippy::cast_precision_loss)] // at most 200
    set(&o, "iterations", &JsValue::from_f64(iterations as f64));
    set(&o, "residualRms", &number_or_null(Some(rms)));
    set(
        &o,
        "error",
        &error.map_or(JsValue::NULL, |e| JsValue::from_str(&e)),
    );
    let parameters = Object::new();
    if let Some(Ok(fit)) = &run.result {
        for p in &fit.parameters {
            let entry = Object::new();
            set(&entry, "estimate", &JsValue::from_f64(p.estimate));
            set(&entry, "sigma", &JsValue::from_f64(p.sigma));
            set(&parameters, p.key.name(), &entry);
        }
    }
    set(&o, "parameters", &parameters);
    o.into()
}

/// `state()`'s inputs: `params` (the twelve angles), `walk`, `lang`, `believed` (the eight
/// believed angles),
/// `channels` and `believedChannels`.
fn set_inputs(app: &FluxgateLab, out: &Object) {
    let params = Object::new();
    for p in Param::ALL {
        set(
            &params,
            p.key(),
            &JsValue::from_f64(app.state.params.get(p)),
        );
    }
    set(out, "params", &params);
    set(out, "walk", &number_or_null(app.state.walk));
    set(out, "lang", &JsValue::from_str(app.lang().name()));
    let believed = Object::new();
    for p in Param::BELIEVED {
        let Param::Believed(key) = p else { continue };
        set(
            &believed,
            key.name(),
            &JsValue::from_f64(app.state.params.get(p)),
        );
    }
    set(out, "believed", &believed);
    // The channel terms (biases, scales), as built and as believed, by their layout-file keys.
    for (name, params) in [
        ("channels", Param::CHANNELS),
        ("believedChannels", Param::BELIEVED_CHANNELS),
    ] {
        let channels = Object::new();
        for (key, p) in fluxgate_model::ChannelKey::ALL.into_iter().zip(params) {
            set(
                &channels,
                key.name(),
                &JsValue::from_f64(app.state.params.get(p)),
            );
        }
        set(out, name, &channels);
    }
}
