//! The report as one self-contained HTML file: inline CSS and SVG, no script, no reference to
//! anything outside the file, print styles for A4 with a page per candidate.

use core::fmt::Write as _;

use super::json::Provenance;
use super::{CandidateReport, REQUIREMENT_KEYS, Report, THETA_BAND};
use crate::instrument::Quantity;
use crate::shown;
use crate::ticks::{tick_label, ticks_from_zero};

const STYLE: &str = "
body{font-family:system-ui,sans-serif;color:#111;margin:2em;max-width:60em}
h1{font-size:1.6em}h2{font-size:1.25em;margin-top:1.6em}h3{font-size:1.05em}
table{border-collapse:collapse;margin:.6em 0}
th,td{border:1px solid #999;padding:.2em .5em;text-align:right}
th:first-child,td:first-child{text-align:left}
th{background:#eee}
.best{font-weight:bold;background:#e3f2e3}
.pass{color:#0a5d0a;font-weight:bold}.fail{color:#a00000;font-weight:bold}
pre{background:#f4f4f4;padding:.6em;white-space:pre-wrap;font-size:.85em}
svg{display:block;margin:.6em 0}
svg text{font-family:system-ui,sans-serif;font-size:11px}
@page{size:A4;margin:15mm}
@media print{body{margin:0}section.candidate{break-before:page}}
";

/// Text for HTML: `&`, `<`, `>` and `"` escaped.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A number for a person: four significant digits, `—` when undefined.
/// The smallest angle error the report writes as a number, degrees: below it an error is the
/// rounding of double-precision angles (the spacing of doubles near 180° is 2.8e-14°), not
/// one a term causes.
const ROUNDING_DEG: f64 = 1e-12;

/// An angle error in degrees, as [`num`] writes it, but a magnitude below [`ROUNDING_DEG`]
/// as `< 1e-12` (a term that cannot move θ shows its rounding, 4.8e-15°, otherwise).
fn error_deg(x: Option<f64>) -> String {
    match x {
        Some(v) if v != 0.0 && v.abs() < ROUNDING_DEG => "&lt; 1e-12".into(),
        _ => num(x),
    }
}

fn num(x: Option<f64>) -> String {
    match x {
        Some(v) if v.is_finite() => {
            let a = v.abs();
            if a != 0.0 && !(1e-3..1e5).contains(&a) {
                format!("{v:.3e}")
            } else {
                let digits = if a >= 100.0 {
                    1
                } else if a >= 1.0 {
                    3
                } else {
                    4
                };
                format!("{v:.digits$}")
            }
        }
        _ => "—".into(),
    }
}

/// The comparison table's rows: label, requirement key (to take the value by), unit.
const ROWS: [(&str, &str, &str); 6] = [
    ("p95 |Δα|", "p95_abs_alpha", "°"),
    ("p95 |Δθ|", "p95_abs_theta", "°"),
    ("rms Δα", "rms_alpha", "°"),
    ("max |Δα|", "max_abs_alpha", "°"),
    ("bore", "bore_mm", "mm"),
    ("noise gain", "noise_gain", ""),
];

/// The report as HTML.
#[must_use]
pub fn to_html(report: &Report, provenance: &Provenance) -> String {
    let mut h = String::new();
    let s = &report.spec;
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>Fluxgate sensor design review</title><style>{STYLE}</style></head><body>\n\
         <h1>Fluxgate sensor design review</h1>\n<p>{} candidates; the {} method; θ {}–{}°, \
         dip {}°; {} Monte Carlo trials per budget, seed {}; cores {} mm long, {} mm in \
         diameter. Made by fluxgate {}.</p>\n",
        report.candidates.len(),
        esc(&s.method.to_string()),
        shown::number(s.theta_deg.0),
        shown::number(s.theta_deg.1),
        shown::number(s.dip_deg),
        s.samples,
        s.seed,
        shown::number(s.core.length()),
        shown::number(s.core.diameter()),
        esc(&provenance.version)
    );
    comparison(&mut h, report);
    verdicts(&mut h, report);
    h.push_str("<h2>p95 |Δα| against θ</h2>\n");
    theta_chart(&mut h, report);
    for c in &report.candidates {
        candidate(&mut h, c, report);
    }
    h.push_str("<section><h2>How to reproduce it</h2>\n<p>Every number above comes from:</p>\n");
    for command in &provenance.commands {
        let _ = writeln!(h, "<pre>{}</pre>", esc(command));
    }
    h.push_str("<p>with these input files, verbatim:</p>\n");
    for (name, text) in &provenance.files {
        let _ = writeln!(h, "<h3>{}</h3>\n<pre>{}</pre>", esc(name), esc(text));
    }
    h.push_str("</section>\n</body></html>\n");
    h
}

fn comparison(h: &mut String, report: &Report) {
    h.push_str("<h2>Side by side</h2>\n<table><tr><th></th>");
    for c in &report.candidates {
        let _ = write!(h, "<th>{}</th>", esc(&c.candidate.name));
    }
    h.push_str("</tr>\n");
    let mut rows: Vec<(String, Vec<Option<f64>>)> = ROWS
        .iter()
        .map(|(label, key, unit)| {
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(", {unit}")
            };
            (
                format!("{label}{unit}"),
                report.candidates.iter().map(|c| c.value(key)).collect(),
            )
        })
        .collect();
    rows.push((
        "axial extent, mm".into(),
        report
            .candidates
            .iter()
            .map(|c| Some(c.axial_extent_mm))
            .collect(),
    ));
    rows.push((
        "condition of K".into(),
        report
            .candidates
            .iter()
            .map(|c| Some(c.condition))
            .collect(),
    ));
    for (label, values) in rows {
        let best = values
            .iter()
            .flatten()
            .fold(f64::INFINITY, |m, v| m.min(*v));
        let _ = write!(h, "<tr><td>{}</td>", esc(&label));
        for v in values {
            let is_best = report.candidates.len() > 1 && v == Some(best);
            let class = if is_best { " class=\"best\"" } else { "" };
            let mark = if is_best { " *" } else { "" };
            let _ = write!(h, "<td{class}>{}{mark}</td>", num(v));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n<p>* the best (smallest) of each row.</p>\n");
}

fn verdicts(h: &mut String, report: &Report) {
    let keys: Vec<&str> = REQUIREMENT_KEYS
        .iter()
        .copied()
        .filter(|k| report.spec.requirements.get(k).is_some())
        .collect();
    if keys.is_empty() {
        h.push_str("<h2>Requirements</h2>\n<p>None given.</p>\n");
        return;
    }
    h.push_str("<h2>Requirements</h2>\n<table><tr><th>requirement</th><th>at most</th>");
    for c in &report.candidates {
        let _ = write!(h, "<th>{}</th>", esc(&c.candidate.name));
    }
    h.push_str("</tr>\n");
    for key in keys {
        let limit = report.spec.requirements.get(key);
        let _ = write!(h, "<tr><td>{key}</td><td>{}</td>", num(limit));
        for c in &report.candidates {
            let Some(v) = c.verdicts.iter().find(|v| v.key == key) else {
                continue;
            };
            let (class, word) = if v.pass {
                ("pass", "PASS")
            } else {
                ("fail", "FAIL")
            };
            let _ = write!(
                h,
                "<td><span class=\"{class}\">{word}</span> {}</td>",
                num(v.value)
            );
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");
}

/// Stroke colours for up to eight candidates (distinct in lightness too).
pub(super) const COLOURS: [&str; 8] = [
    "#1b5e9f", "#c0392b", "#2e7d32", "#7b1fa2", "#ef6c00", "#00838f", "#5d4037", "#455a64",
];

/// About how wide a character of the charts' 11 px text is, for room beside the plot.
const CHAR_PX: f64 = 6.6;

/// p95 |Δα| against θ, one line per candidate: the y axis from 0 to a round tick at or above
/// the largest value ([`ticks_from_zero`]), its title above it, where no tick label can run
/// into it; the candidates' names to the right, as wide as the longest.
fn theta_chart(h: &mut String, report: &Report) {
    let (plot_w, ht, top_pad, bottom) = (510.0, 270.0, 22.0, 30.0);
    let (lo, hi) = report.spec.theta_deg;
    let largest = report
        .candidates
        .iter()
        .flat_map(|c| c.by_theta.iter().filter_map(|b| b.p95_abs_alpha))
        .fold(0.0f64, f64::max);
    let (step, ticks) = ticks_from_zero(largest, 5.0);
    let top = ticks.last().copied().unwrap_or(1.0);
    let labels: Vec<String> = ticks.iter().map(|&v| tick_label(v, step)).collect();
    let widest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(1);
    #[allow(clippy::cast_precision_loss)] // a few characters
    let left = 10.0 + CHAR_PX * widest as f64;
    let longest = report
        .candidates
        .iter()
        .map(|c| c.candidate.name.chars().count())
        .max()
        .unwrap_or(0);
    #[allow(clippy::cast_precision_loss)] // a name's characters
    let legend = 16.0 + CHAR_PX * longest as f64;
    let right = left + plot_w;
    let full = (right + legend).ceil();
    let x = |t: f64| left + (t - lo) / (hi - lo).max(1e-9) * plot_w;
    let y = |v: f64| ht - bottom - v / top * (ht - bottom - top_pad);
    let _ = writeln!(
        h,
        "<svg width=\"{full}\" height=\"{ht}\" viewBox=\"0 0 {full} {ht}\" role=\"img\" \
         aria-label=\"p95 of the azimuth error against the zenith angle\">"
    );
    for (&v, label) in ticks.iter().zip(&labels) {
        let _ = writeln!(
            h,
            "<line x1=\"{left}\" x2=\"{right}\" y1=\"{y:.1}\" y2=\"{y:.1}\" stroke=\"#e4e4e4\"/>\
             <text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{label}</text>",
            left - 4.0,
            y(v) + 4.0,
            y = y(v),
        );
    }
    // The frame after the grid lines, so that the lines at 0 and the top do not cover it.
    let _ = writeln!(
        h,
        "<rect x=\"{left}\" y=\"{top_pad}\" width=\"{plot_w}\" height=\"{}\" fill=\"none\" \
         stroke=\"#999\"/>",
        ht - bottom - top_pad
    );
    let mut t = (lo / 30.0).ceil() * 30.0;
    while t <= hi + 1e-9 {
        let _ = writeln!(
            h,
            "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">{t}°</text>",
            x(t),
            ht - bottom + 14.0
        );
        t += 30.0;
    }
    let _ = writeln!(
        h,
        "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">θ (bands of {THETA_BAND}°)</text>\
         <text x=\"{left}\" y=\"{}\">p95 |Δα|, °</text>",
        left + plot_w / 2.0,
        ht - 2.0,
        top_pad - 7.0
    );
    for (i, c) in report.candidates.iter().enumerate() {
        let points: Vec<String> = c
            .by_theta
            .iter()
            .filter_map(|b| {
                let v = b.p95_abs_alpha?;
                Some(format!(
                    "{:.1},{:.1}",
                    x(0.5 * (b.theta_lo + b.theta_hi)),
                    y(v)
                ))
            })
            .collect();
        let colour = COLOURS[i % COLOURS.len()];
        let _ = writeln!(
            h,
            "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"2\" points=\"{}\"/>\
             <text x=\"{}\" y=\"{}\" fill=\"{colour}\">{}</text>",
            points.join(" "),
            right + 8.0,
            top_pad + 14.0 * (i + 1) as f64,
            esc(&c.candidate.name)
        );
    }
    h.push_str("</svg>\n");
}

fn candidate(h: &mut String, c: &CandidateReport, report: &Report) {
    let _ = writeln!(
        h,
        "<section class=\"candidate\"><h2>{}</h2>",
        esc(&c.candidate.name)
    );
    h.push_str(
        "<h3>Budget</h3>\n<table><tr><th>quantity</th><th>trials</th><th>mean</th><th>std</th>\
         <th>rms</th><th>p95 |e|</th><th>max |e|</th><th>linear rms</th></tr>\n",
    );
    for q in Quantity::ALL {
        let line = c.budget.get(q);
        let s = line.stats;
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            q.name(),
            line.samples,
            error_deg(s.map(|s| s.mean)),
            error_deg(s.map(|s| s.std)),
            error_deg(s.map(|s| s.rms)),
            error_deg(s.map(|s| s.p95_abs)),
            error_deg(s.map(|s| s.max_abs)),
            error_deg(line.linear_rms)
        );
    }
    h.push_str(
        "</table>\n<p>Degrees; errors are recovered − true. &lt; 1e-12: a magnitude below \
         10<sup>−12</sup>°, the rounding of double-precision angles, not an error the build \
         causes.</p>\n",
    );
    h.push_str(
        "<h3>The largest contributions (each term alone)</h3>\n<table><tr><th>term</th>\
         <th>rms Δα</th><th>p95 |Δα|</th><th>rms Δθ</th><th>p95 |Δθ|</th></tr>\n",
    );
    for t in &c.contributions {
        let (a, z) = (t.azimuth.stats, t.zenith.stats);
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            t.term.name(),
            error_deg(a.map(|s| s.rms)),
            error_deg(a.map(|s| s.p95_abs)),
            error_deg(z.map(|s| s.rms)),
            error_deg(z.map(|s| s.p95_abs))
        );
    }
    h.push_str("</table>\n<p>Degrees, as above: a term that cannot move θ shows &lt; 1e-12.</p>\n");
    let _ = writeln!(
        h,
        "<h3>Housing</h3>\n<p>Bore {} mm, the cores stacked over {} mm; noise gain {}, \
         condition of K {}. Side view: the housing axis z<sub>b</sub> to the right, each tilted \
         core in its own plane (F<sub>x</sub> with x<sub>b</sub> up, F<sub>y</sub> with \
         y<sub>b</sub> up); end view: along z<sub>b</sub>, x<sub>b</sub> to the right, \
         y<sub>b</sub> up. One scale for every candidate.</p>",
        num(Some(c.bore_mm)),
        num(Some(c.axial_extent_mm)),
        num(Some(c.noise_gain)),
        num(Some(c.condition))
    );
    super::drawing::cores(h, c, report);
    h.push_str("</section>\n");
}
