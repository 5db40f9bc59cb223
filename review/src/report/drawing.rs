//! The drawings of the cores in the housing, in the report's HTML: a side view and an end
//! view per candidate, every candidate to one scale, with a scale bar.

use core::fmt::Write as _;

use super::html::COLOURS;
use super::{CandidateReport, Report};
use crate::shown;
use crate::ticks::round_step;

/// Pixels a millimetre in the drawings of the cores: one scale for every candidate, so that
/// their drawings compare as the housings do (the largest bore or stack is 240 px).
fn drawing_scale(report: &Report) -> f64 {
    let largest = report
        .candidates
        .iter()
        .map(|c| c.bore_mm.max(c.axial_extent_mm))
        .fold(0.0f64, f64::max);
    if largest.is_finite() && largest > 0.0 {
        240.0 / largest
    } else {
        1.0
    }
}

/// The cores in the housing, to one scale for all candidates ([`drawing_scale`]), with a scale
/// bar: the side view (the three cores one after another along the housing axis z_b, drawn
/// left to right; each tilted core in its own plane, F_x with x_b up, F_y with y_b up, so each
/// leans as its sensing axis does: `(cos β1, 0, −sin β1)` and `(0, cos β2, sin β2)`) and the
/// end view (the bore seen along z_b, x_b to the right and y_b up, with each core's shadow on
/// the cross-section).
pub(super) fn cores(h: &mut String, c: &CandidateReport, report: &Report) {
    let (l, d) = (report.spec.core.length(), report.spec.core.diameter());
    let layout = &c.candidate.layout;
    let tilts = [
        (layout.beta1 + layout.dbeta1).degrees(),
        (layout.beta2 + layout.dbeta2).degrees(),
    ];
    let scale = drawing_scale(report);
    let bore = c.bore_mm * scale;
    let extent = c.axial_extent_mm * scale;
    let (pad, gap, caption) = (10.0, 40.0, 30.0);
    let end_x = pad + extent + gap;
    let width = (end_x + bore + pad).max(260.0);
    let height = pad + bore + caption + 40.0;
    let _ = writeln!(
        h,
        "<svg width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.1} {height:.1}\" \
         role=\"img\" aria-label=\"the cores in the housing: side view and end view, to scale\">"
    );
    let _ = writeln!(
        h,
        "<rect x=\"{pad}\" y=\"{pad}\" width=\"{extent:.1}\" height=\"{bore:.1}\" fill=\"#f8f8f8\" \
         stroke=\"#555\"/>"
    );
    let mut at = pad;
    let cy = pad + bore / 2.0;
    // F_x's axis leans back along z_b as it rises along x_b (−sin β1), F_y's forward as it
    // rises along y_b (+sin β2): SVG turns clockwise for a positive angle.
    for (k, (beta, turn)) in tilts.iter().zip([-1.0, 1.0]).enumerate() {
        let fit = report.spec.core.fit(*beta);
        let reach = fit.map_or(l, |f| f.axial_extent) * scale;
        let cx = at + reach / 2.0;
        let _ = writeln!(
            h,
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{}\" \
             transform=\"rotate({:.2} {cx:.1} {cy:.1})\"/>",
            cx - d * scale / 2.0,
            cy - l * scale / 2.0,
            d * scale,
            l * scale,
            COLOURS[k],
            turn * beta,
        );
        at += reach;
    }
    let _ = writeln!(
        h,
        "<rect x=\"{at:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{}\"/>",
        cy - d * scale / 2.0,
        l * scale,
        d * scale,
        COLOURS[2],
    );
    let mid_x = end_x + bore / 2.0;
    end_view(h, (mid_x, cy), bore, (l * scale, d * scale), tilts);
    // The captions, the cores' colours (for both views), and a scale bar of a round length.
    let captions_y = pad + bore + 15.0;
    let _ = writeln!(
        h,
        "<text x=\"{pad}\" y=\"{captions_y:.1}\">side view</text>\
         <text x=\"{mid_x:.1}\" y=\"{captions_y:.1}\" text-anchor=\"middle\">end view</text>"
    );
    let key_y = captions_y + 17.0;
    for (k, name) in ["Fx", "Fy", "Fz"].iter().enumerate() {
        #[allow(clippy::cast_precision_loss)] // three
        let x = pad + 42.0 * k as f64;
        let _ = writeln!(
            h,
            "<rect x=\"{x:.1}\" y=\"{:.1}\" width=\"10\" height=\"10\" fill=\"{}\"/>\
             <text x=\"{:.1}\" y=\"{key_y:.1}\">{name}</text>",
            key_y - 9.0,
            COLOURS[k],
            x + 14.0
        );
    }
    let bar_mm = round_step(c.bore_mm.max(c.axial_extent_mm), 3.0, 0.0);
    let bar = bar_mm * scale;
    let bar_y = key_y + 16.0;
    let _ = writeln!(
        h,
        "<path d=\"M{pad} {:.1}v4h{bar:.1}v-4\" fill=\"none\" stroke=\"#111\"/>\
         <text x=\"{:.1}\" y=\"{:.1}\">{} mm</text></svg>",
        bar_y - 4.0,
        pad + bar + 6.0,
        bar_y + 4.0,
        shown::number(bar_mm)
    );
}

/// The end view: the bore (`bore` px across) centred on `(mid_x, cy)`, seen along z_b with x_b
/// to the right and y_b up, and the shadow of each core (`length` by `width` px) on the
/// cross-section: F_x's along x_b, F_y's along y_b, F_z end-on.
fn end_view(
    h: &mut String,
    (mid_x, cy): (f64, f64),
    bore: f64,
    (length, width): (f64, f64),
    tilts: [f64; 2],
) {
    let _ = writeln!(
        h,
        "<circle cx=\"{mid_x:.1}\" cy=\"{cy:.1}\" r=\"{:.1}\" fill=\"#f8f8f8\" stroke=\"#555\"/>",
        bore / 2.0
    );
    for (k, beta) in tilts.iter().enumerate() {
        let shadow = length * beta.to_radians().cos();
        let (w, hgt) = if k == 0 {
            (shadow, width)
        } else {
            (width, shadow)
        };
        let _ = writeln!(
            h,
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{w:.1}\" height=\"{hgt:.1}\" fill=\"{}\" \
             fill-opacity=\"0.6\"/>",
            mid_x - w / 2.0,
            cy - hgt / 2.0,
            COLOURS[k]
        );
    }
    let _ = writeln!(
        h,
        "<circle cx=\"{mid_x:.1}\" cy=\"{cy:.1}\" r=\"{:.1}\" fill=\"{}\" fill-opacity=\"0.6\"/>",
        width / 2.0,
        COLOURS[2]
    );
}
