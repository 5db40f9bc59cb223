//! The report as data: the numbers the HTML shows, for a script or a CI gate. The shape is
//! `docs/report.schema.json`'s.

use serde_json::{Map, Value, json};

use super::{CandidateReport, Report};
use crate::budget::{Contribution, QuantitySummary};

/// What the report says of how it was made: the input files verbatim (name, text), the
/// `fluxgate` version and the commands that regenerate it.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Provenance {
    /// Each input file: its name as given and its text.
    pub files: Vec<(String, String)>,
    /// The program's version.
    pub version: String,
    /// The commands that regenerate every number.
    pub commands: Vec<String>,
}

fn number(x: Option<f64>) -> Value {
    x.filter(|v| v.is_finite()).map_or(Value::Null, Value::from)
}

fn summary(q: &QuantitySummary) -> Value {
    let s = q.stats;
    json!({
        "samples": q.samples,
        "mean": number(s.map(|s| s.mean)),
        "std": number(s.map(|s| s.std)),
        "rms": number(s.map(|s| s.rms)),
        "p50_abs": number(s.map(|s| s.p50_abs)),
        "p95_abs": number(s.map(|s| s.p95_abs)),
        "p99_abs": number(s.map(|s| s.p99_abs)),
        "max_abs": number(s.map(|s| s.max_abs)),
        "linear_rms": number(q.linear_rms),
    })
}

fn contribution(c: &Contribution) -> Value {
    let (a, t) = (c.azimuth, c.zenith);
    json!({
        "term": c.term.name(),
        "rms_alpha": number(a.stats.map(|s| s.rms)),
        "p95_abs_alpha": number(a.stats.map(|s| s.p95_abs)),
        "rms_theta": number(t.stats.map(|s| s.rms)),
        "p95_abs_theta": number(t.stats.map(|s| s.p95_abs)),
        "linear_rms_alpha": number(a.linear_rms),
        "linear_rms_theta": number(t.linear_rms),
    })
}

/// One candidate's object.
#[must_use]
pub fn candidate(c: &CandidateReport) -> Value {
    let budget: Map<String, Value> = c
        .budget
        .quantities
        .iter()
        .map(|q| (q.quantity.name().to_owned(), summary(q)))
        .collect();
    let verdicts: Map<String, Value> = c
        .verdicts
        .iter()
        .map(|v| {
            (
                v.key.to_owned(),
                json!({"limit": v.limit, "value": number(v.value), "pass": v.pass}),
            )
        })
        .collect();
    let layout: Value = serde_json::from_str(&crate::layout_file::to_json(&c.candidate.layout))
        .unwrap_or(Value::Null);
    json!({
        "name": c.candidate.name,
        "layout": layout,
        "budget": budget,
        "contributions": c.contributions.iter().map(contribution).collect::<Vec<_>>(),
        "by_theta": c.by_theta.iter().map(|b| json!({
            "theta_lo": b.theta_lo,
            "theta_hi": b.theta_hi,
            "samples": b.samples,
            "p95_abs_alpha": number(b.p95_abs_alpha),
            "p95_abs_theta": number(b.p95_abs_theta),
        })).collect::<Vec<_>>(),
        "bore_mm": c.bore_mm,
        "axial_extent_mm": c.axial_extent_mm,
        "noise_gain": number(Some(c.noise_gain)),
        "condition": number(Some(c.condition)),
        "verdicts": verdicts,
    })
}

/// The report as a JSON document (keys sorted, two-space indents, a final newline): the same
/// inputs give the same bytes.
#[must_use]
pub fn to_json(report: &Report, provenance: &Provenance) -> String {
    let s = &report.spec;
    let files: Map<String, Value> = provenance
        .files
        .iter()
        .map(|(name, text)| (name.clone(), Value::from(text.as_str())))
        .collect();
    let requirements: Map<String, Value> = super::REQUIREMENT_KEYS
        .iter()
        .filter_map(|&k| Some((k.to_owned(), Value::from(s.requirements.get(k)?))))
        .collect();
    let value = json!({
        "inputs": {
            "method": s.method.to_string(),
            "theta": [s.theta_deg.0, s.theta_deg.1],
            "dip": s.dip_deg,
            "samples": s.samples,
            "seed": s.seed,
            "core": {"length_mm": s.core.length(), "diameter_mm": s.core.diameter()},
            "requirements": requirements,
            "files": files,
        },
        "version": provenance.version,
        "candidates": report.candidates.iter().map(candidate).collect::<Vec<_>>(),
        "commands": provenance.commands,
    });
    serde_json::to_string_pretty(&value).unwrap_or_default() + "\n"
}
