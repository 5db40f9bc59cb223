//! The report against the analyses run separately, the verdicts at their limits, the same
//! bytes twice, nothing outside the HTML, the JSON against its schema, bad specs named.

use fluxgate_model::Method;

use super::json::{Provenance, to_json};
use super::{Candidate, ReportError, ReportSpec, Requirements, html::to_html, report};
use crate::budget::{BudgetSpec, budget, contributions};
use crate::housing::Core;
use crate::layout_file;
use crate::tolerance::Tolerance;

fn candidate(name: &str, layout: &str) -> Candidate {
    Candidate {
        name: name.into(),
        layout: layout_file::parse(layout).unwrap(),
        tolerance: Tolerance::mwd_grade(),
    }
}

fn spec(requirements: Requirements) -> ReportSpec {
    ReportSpec {
        candidates: vec![
            candidate("orthogonal", "{}"),
            candidate("tilted 35", r#"{"beta1": 35, "beta2": 35}"#),
            candidate("tilted 45", r#"{"beta1": 45, "beta2": -45}"#),
        ],
        core: Core::new(20.0, 2.0).unwrap(),
        requirements,
        method: Method::Exact,
        theta_deg: (0.0, 90.0),
        dip_deg: 70.0,
        samples: 250,
        seed: 9,
    }
}

#[test]
fn the_numbers_are_the_analyses_run_separately() {
    let s = spec(Requirements::default());
    let r = report(&s).unwrap();
    for (c, given) in r.candidates.iter().zip(&s.candidates) {
        let b = BudgetSpec {
            believed: given.layout,
            tolerance: given.tolerance,
            method: s.method,
            samples: s.samples,
            seed: s.seed,
            theta_deg: s.theta_deg,
            dip_deg: s.dip_deg,
        };
        assert_eq!(c.budget, budget(&b).unwrap(), "{}", given.name);
        let mut top = contributions(&b).unwrap();
        top.truncate(10);
        assert_eq!(c.contributions, top);
        // The bore: the largest of the tilted cores' and the axial core's diameter.
        let l = &given.layout;
        let fits =
            [l.beta1 + l.dbeta1, l.beta2 + l.dbeta2].map(|b| s.core.fit(b.degrees()).unwrap());
        let bore = fits.iter().map(|f| f.inner_diameter).fold(2.0, f64::max);
        assert!((c.bore_mm - bore).abs() < 1e-12);
        assert!(
            (c.axial_extent_mm - (20.0 + fits[0].axial_extent + fits[1].axial_extent)).abs()
                < 1e-12
        );
        // The bands hold every trial once.
        let total: usize = c.by_theta.iter().map(|b| b.samples).sum();
        assert_eq!(total as u64, s.samples);
        assert_eq!(c.by_theta.len(), 18);
    }
    let ortho = &r.candidates[0];
    assert!(
        (ortho.bore_mm - (400.0f64 + 4.0).sqrt()).abs() < 1e-12,
        "a flat core's diagonal"
    );
    assert!((ortho.noise_gain - 1.0).abs() < 1e-12 && (ortho.condition - 1.0).abs() < 1e-9);
    assert!(
        r.candidates[2].bore_mm < r.candidates[1].bore_mm,
        "more tilt, a smaller bore"
    );
    assert!(
        r.candidates[2].noise_gain > r.candidates[1].noise_gain,
        "and more noise"
    );
}

#[test]
fn each_verdict_at_just_under_and_just_over_its_limit() {
    let base = report(&spec(Requirements::default())).unwrap();
    let c = &base.candidates[1];
    for key in super::REQUIREMENT_KEYS {
        let value = c.value(key).unwrap();
        for (limit, pass) in [
            (value, true),
            (value * (1.0 - 1e-12), false),
            (value * (1.0 + 1e-12), true),
        ] {
            let mut req = Requirements::default();
            *req.slot(key).unwrap() = Some(limit);
            let r = report(&spec(req)).unwrap();
            let v = r.candidates[1].verdicts[0];
            assert_eq!((v.key, v.pass), (key, pass), "{key} at {limit} for {value}");
            assert_eq!(r.candidates[1].verdicts.len(), 1);
        }
    }
}

fn provenance() -> Provenance {
    Provenance {
        files: vec![("tolerance.json".into(), "{\"noise_m\": 1e-3}".into())],
        version: "0.0.0-test".into(),
        commands: vec!["fluxgate report --candidate a=a.json <escaped & \"quoted\">".into()],
    }
}

#[test]
fn the_same_inputs_give_the_same_bytes_and_the_html_stands_alone() {
    let req = Requirements {
        p95_abs_alpha: Some(50.0),
        bore_mm: Some(15.0),
        ..Requirements::default()
    };
    let (a, b) = (report(&spec(req)).unwrap(), report(&spec(req)).unwrap());
    let p = provenance();
    assert_eq!(to_json(&a, &p), to_json(&b, &p));
    let html = to_html(&a, &p);
    assert_eq!(html, to_html(&b, &p));
    for outside in ["http", "//", "url(", "src=", "href=", "<script", "@import"] {
        assert!(!html.contains(outside), "{outside} in the HTML");
    }
    assert!(
        html.contains("&lt;escaped &amp; &quot;quoted&quot;&gt;"),
        "escaped"
    );
    assert_eq!(html.matches("<section class=\"candidate\">").count(), 3);
    assert_eq!(
        html.matches("<svg").count(),
        1 + 3,
        "a chart and a drawing of the cores per candidate"
    );
    assert!(html.contains("PASS") && html.contains("FAIL"));
    assert!(!html.contains("NaN") && !html.contains("inf"));
    // A term that cannot move θ leaves it its rounding (4.8e-15°): written as such.
    for rounding in ["e-13", "e-14", "e-15", "e-16", "e-17"] {
        assert!(!html.contains(rounding), "{rounding} in the HTML");
    }
    assert!(html.contains("<td>&lt; 1e-12</td>"), "a rounding is named");
}

/// A small validator of the schema's subset (`type`, `required`, `properties`, `items`,
/// `additionalProperties` as a schema).
fn validate(schema: &serde_json::Value, value: &serde_json::Value, at: &str) {
    use serde_json::Value;
    if let Some(types) = schema.get("type") {
        let types: Vec<&str> = match types {
            Value::String(t) => vec![t.as_str()],
            Value::Array(ts) => ts.iter().filter_map(Value::as_str).collect(),
            _ => vec![],
        };
        let kind = match value {
            Value::Null => "null",
            Value::Bool(_) => "boolean",
            Value::Number(n) if n.is_u64() || n.is_i64() => "integer",
            Value::Number(_) => "number",
            Value::String(_) => "string",
            Value::Array(_) => "array",
            Value::Object(_) => "object",
        };
        let ok = types.contains(&kind) || (kind == "integer" && types.contains(&"number"));
        assert!(ok, "{at}: {kind}, the schema says {types:?}");
    }
    if let (Some(required), Some(object)) = (schema.get("required"), value.as_object()) {
        for key in required.as_array().unwrap() {
            assert!(
                object.contains_key(key.as_str().unwrap()),
                "{at}: no `{key}`"
            );
        }
    }
    if let Some(object) = value.as_object() {
        for (k, v) in object {
            let sub = schema
                .get("properties")
                .and_then(|p| p.get(k))
                .or_else(|| schema.get("additionalProperties").filter(|a| a.is_object()));
            if let Some(sub) = sub {
                validate(sub, v, &format!("{at}.{k}"));
            }
        }
    }
    if let (Some(items), Some(array)) = (schema.get("items"), value.as_array()) {
        for (i, v) in array.iter().enumerate() {
            validate(items, v, &format!("{at}[{i}]"));
        }
    }
}

#[test]
fn the_json_follows_its_schema() {
    let schema: serde_json::Value =
        serde_json::from_str(include_str!("../../../docs/report.schema.json")).unwrap();
    let req = Requirements {
        p95_abs_alpha: Some(0.5),
        noise_gain: Some(1.3),
        ..Requirements::default()
    };
    let json: serde_json::Value =
        serde_json::from_str(&to_json(&report(&spec(req)).unwrap(), &provenance())).unwrap();
    validate(&schema, &json, "report");
    assert_eq!(
        json["candidates"][1]["verdicts"]["noise_gain"]["limit"],
        1.3
    );
    // And it can fail: a document without `candidates` does not pass.
    let mut broken = json.clone();
    broken.as_object_mut().unwrap().remove("candidates");
    assert!(std::panic::catch_unwind(|| validate(&schema, &broken, "report")).is_err());
}

#[test]
fn bad_specs_are_named() {
    let mut s = spec(Requirements::default());
    s.candidates.clear();
    assert_eq!(report(&s).unwrap_err(), ReportError::Count(0));
    let mut s = spec(Requirements::default());
    s.candidates = (0..9).map(|i| candidate(&format!("c{i}"), "{}")).collect();
    assert_eq!(report(&s).unwrap_err(), ReportError::Count(9));
    let mut s = spec(Requirements::default());
    s.candidates[2].name = "orthogonal".into();
    assert_eq!(
        report(&s).unwrap_err().to_string(),
        "two candidates are named `orthogonal`: each needs a name of its own"
    );
}

#[test]
fn a_report_made_a_slice_at_a_time_is_the_report_made_whole() {
    let requirements = Requirements {
        p95_abs_alpha: Some(0.5),
        bore_mm: Some(30.0),
        ..Requirements::default()
    };
    let s = spec(requirements);
    let whole = report(&s).unwrap();
    for (c, made) in s.candidates.iter().zip(&whole.candidates) {
        let mut run = super::CandidateRun::start(&s, c).unwrap();
        assert!(run.report(&requirements).is_none(), "not before its end");
        assert_eq!(
            run.known().bore_mm.to_bits(),
            made.bore_mm.to_bits(),
            "known from the start"
        );
        let mut steps = 0;
        while !run.is_done() {
            assert!(run.trials_drawn() < run.trials_in_all());
            assert!(run.step(37) > 0, "each step draws trials until the end");
            steps += 1;
        }
        assert_eq!(run.trials_drawn(), run.trials_in_all());
        assert!(steps > 10, "{steps}");
        assert_eq!(run.report(&requirements).as_ref(), Some(made), "{}", c.name);
    }
}

/// The `<svg …>…</svg>` elements of `html` whose `aria-label` starts with `label`.
fn svgs<'a>(html: &'a str, label: &str) -> Vec<&'a str> {
    html.match_indices("<svg")
        .map(|(at, _)| &html[at..at + html[at..].find("</svg>").unwrap()])
        .filter(|svg| svg.contains(&format!("aria-label=\"{label}")))
        .collect()
}

/// The number in `element`'s attribute `name`.
fn attribute(element: &str, name: &str) -> f64 {
    let key = format!(" {name}=\"");
    let from = element.find(&key).unwrap() + key.len();
    element[from..from + element[from..].find('"').unwrap()]
        .parse()
        .unwrap()
}

#[test]
fn the_chart_is_ticked_at_round_values_with_its_title_clear_of_them() {
    let r = report(&spec(Requirements::default())).unwrap();
    let html = to_html(&r, &provenance());
    let chart = svgs(&html, "p95 of the azimuth")[0];
    let labels: Vec<&str> = chart
        .split("text-anchor=\"end\">")
        .skip(1)
        .map(|t| &t[..t.find('<').unwrap()])
        .collect();
    let values: Vec<f64> = labels.iter().map(|l| l.parse().unwrap()).collect();
    let step = values[1] - values[0];
    let mantissa = step / 10f64.powf(step.log10().floor());
    assert!(
        [1.0, 2.0, 5.0, 10.0]
            .iter()
            .any(|m| (mantissa - m).abs() < 1e-9),
        "a round step, not {step}: {labels:?}"
    );
    for (k, v) in values.iter().enumerate() {
        #[allow(clippy::cast_precision_loss)] // a handful of ticks
        let expected = k as f64 * step;
        assert!((v - expected).abs() < 1e-9 * step, "{labels:?}");
    }
    let decimals = |l: &str| l.find('.').map_or(0, |dot| l.len() - dot - 1);
    assert!(
        labels.iter().all(|l| decimals(l) == decimals(labels[1])),
        "{labels:?}"
    );
    let largest = r
        .candidates
        .iter()
        .flat_map(|c| c.by_theta.iter().filter_map(|b| b.p95_abs_alpha))
        .fold(0.0, f64::max);
    let last = values[values.len() - 1];
    assert!(
        last >= largest && last - step < largest,
        "{largest}: {labels:?}"
    );
    // The axis' title is level, above the frame, where no tick label reaches.
    assert!(!chart.contains("rotate("), "{chart}");
    let frame = &chart[chart.find("<rect").unwrap()..];
    let title = &chart[..chart.find(">p95 |Δα|, °<").unwrap()];
    let title = &title[title.rfind("<text").unwrap()..];
    assert!(attribute(title, "y") < attribute(frame, "y"), "{title}");
}

#[test]
fn the_cores_are_drawn_to_one_scale_each_leaning_as_its_axis_does() {
    let r = report(&spec(Requirements::default())).unwrap();
    let html = to_html(&r, &provenance());
    let drawings = svgs(&html, "the cores in the housing");
    assert_eq!(drawings.len(), r.candidates.len());
    let mut px_per_mm = Vec::new();
    for (drawing, c) in drawings.iter().zip(&r.candidates) {
        let name = &c.candidate.name;
        // The housing's outline is the first rectangle: the stack's length by the bore.
        let housing = &drawing[drawing.find("<rect").unwrap()..];
        let scale = attribute(housing, "height") / c.bore_mm;
        assert!(
            (attribute(housing, "width") / scale - c.axial_extent_mm).abs() < 0.05,
            "{name}"
        );
        px_per_mm.push(scale);
        // F_x's axis (cos β1, 0, −sin β1) leans back along z_b as it rises, F_y's
        // (0, cos β2, sin β2) forward: turned by −β1 and +β2 (SVG turns clockwise).
        let turns: Vec<f64> = drawing
            .split("rotate(")
            .skip(1)
            .map(|t| t[..t.find(' ').unwrap()].parse().unwrap())
            .collect();
        let l = &c.candidate.layout;
        let expected = [
            -(l.beta1 + l.dbeta1).degrees(),
            (l.beta2 + l.dbeta2).degrees(),
        ];
        assert_eq!(turns.len(), 2, "{name}");
        for (turn, want) in turns.iter().zip(expected) {
            assert!(
                (turn - want).abs() < 0.006,
                "{name}: {turns:?} against {expected:?}"
            );
        }
        assert!(drawing.contains(" mm</text>"), "{name}: a scale bar");
    }
    for s in &px_per_mm {
        assert!((s / px_per_mm[0] - 1.0).abs() < 2e-3, "{px_per_mm:?}");
    }
}
