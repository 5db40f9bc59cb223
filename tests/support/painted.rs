//! What egui painted, read back from the harness's last frame: each text with its colour, size,
//! clip and the colour behind it, and each line. The readability tests judge these, not the
//! code that asked for them.

use eframe::egui::{self, Color32, Pos2, Rect, Shape};
use egui_kittest::Harness;

/// A text as painted.
#[derive(Clone, Debug)]
pub struct Painted {
    /// What it says.
    pub text: String,
    /// Where it is on screen (its glyphs' bounds).
    pub rect: Rect,
    /// What the painter may show of it.
    pub clip: Rect,
    /// Its colour (premultiplied, alpha and opacity applied) and font size (points), one per
    /// section of its layout.
    pub sections: Vec<(Color32, f32)>,
    /// The colour behind its centre: the panel's fill with every filled rectangle painted
    /// before it under that point blended on.
    pub background: Color32,
    /// Its rotation (radians; a plot's y-axis label is −π/2).
    pub angle: f32,
    /// Where it is anchored (the top left of the unrotated text).
    pub pos: Pos2,
}

/// A straight line as painted: its end points, width and colour.
#[derive(Clone, Copy, Debug)]
pub struct Segment {
    /// Its two ends.
    pub points: [Pos2; 2],
    /// Its width, points.
    pub width: f32,
    /// Its colour.
    pub color: Color32,
}

fn flatten(shape: &Shape, clip: Rect, out: &mut Vec<(Rect, Shape)>) {
    if let Shape::Vec(shapes) = shape {
        for s in shapes {
            flatten(s, clip, out);
        }
    } else {
        out.push((clip, shape.clone()));
    }
}

fn painted<H>(harness: &Harness<'_, H>) -> Vec<(Rect, Shape)> {
    let mut out = Vec::new();
    for clipped in &harness.output().shapes {
        flatten(&clipped.shape, clipped.clip_rect, &mut out);
    }
    out
}

/// `top` painted over `bottom` (egui's colours are premultiplied; blended as egui blends).
#[must_use]
pub fn over(top: Color32, bottom: Color32) -> Color32 {
    let keep = 1.0 - f32::from(top.a()) / 255.0;
    let mix = |t: u8, b: u8| {
        let v = f32::from(t) + f32::from(b) * keep;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let v = v.round().clamp(0.0, 255.0) as u8;
        v
    };
    Color32::from_rgba_premultiplied(
        mix(top.r(), bottom.r()),
        mix(top.g(), bottom.g()),
        mix(top.b(), bottom.b()),
        mix(top.a(), bottom.a()),
    )
}

/// Every text of the last frame, in paint order.
#[must_use]
pub fn texts<H>(harness: &Harness<'_, H>) -> Vec<Painted> {
    let panel = harness.ctx.global_style().visuals.panel_fill;
    let shapes = painted(harness);
    let mut out = Vec::new();
    for (i, (clip, shape)) in shapes.iter().enumerate() {
        let Shape::Text(t) = shape else {
            continue;
        };
        let rect = t.visual_bounding_rect();
        let centre = rect.center();
        let mut background = panel;
        for (under_clip, under) in &shapes[..i] {
            if let Shape::Rect(r) = under
                && r.rect.contains(centre)
                && under_clip.contains(centre)
                && r.fill != Color32::TRANSPARENT
            {
                background = over(r.fill, background);
            }
        }
        let sections = t
            .galley
            .job
            .sections
            .iter()
            .map(|s| {
                let color =
                    t.override_text_color
                        .unwrap_or(if s.format.color == Color32::PLACEHOLDER {
                            t.fallback_color
                        } else {
                            s.format.color
                        });
                (
                    color.gamma_multiply(t.opacity_factor),
                    s.format.font_id.size,
                )
            })
            .collect();
        out.push(Painted {
            text: t.galley.text().to_owned(),
            rect,
            clip: *clip,
            sections,
            background,
            angle: t.angle,
            pos: t.pos,
        });
    }
    out
}

/// Every straight line of the last frame (segments and two-point paths).
#[must_use]
pub fn segments<H>(harness: &Harness<'_, H>) -> Vec<Segment> {
    painted(harness)
        .into_iter()
        .filter_map(|(_, shape)| match shape {
            Shape::LineSegment { points, stroke } => Some(Segment {
                points,
                width: stroke.width,
                color: stroke.color,
            }),
            Shape::Path(p) if p.points.len() == 2 => Some(Segment {
                points: [p.points[0], p.points[1]],
                width: p.stroke.width,
                color: match p.stroke.color {
                    egui::epaint::ColorMode::Solid(c) => c,
                    egui::epaint::ColorMode::UV(_) => Color32::TRANSPARENT,
                },
            }),
            _ => None,
        })
        .collect()
}

/// sRGB (0–255) to linear light.
fn linear(c: u8) -> f64 {
    let c = f64::from(c) / 255.0;
    if c <= 0.040_45 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// A colour's linear RGB (an opaque colour; premultiplied ones are first painted on their
/// background with [`over`]).
#[must_use]
pub fn linear_rgb(c: Color32) -> [f64; 3] {
    [linear(c.r()), linear(c.g()), linear(c.b())]
}

/// WCAG 2 relative luminance of linear RGB.
#[must_use]
pub fn luminance(rgb: [f64; 3]) -> f64 {
    0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]
}

/// WCAG 2 contrast ratio of two luminances (1 to 21).
#[must_use]
pub fn contrast_of(a: f64, b: f64) -> f64 {
    let (hi, lo) = if a > b { (a, b) } else { (b, a) };
    (hi + 0.05) / (lo + 0.05)
}

/// WCAG 2 contrast of `fg` painted on the opaque `bg`.
#[must_use]
pub fn contrast(fg: Color32, bg: Color32) -> f64 {
    contrast_of(
        luminance(linear_rgb(over(fg, bg))),
        luminance(linear_rgb(bg)),
    )
}

/// Whether `text` is a number as the lab shows one ("+0.123°", "1.2e-4", "35", "−0.5").
#[must_use]
pub fn is_number(text: &str) -> bool {
    let t = text.trim().trim_end_matches('°').replace('−', "-");
    !t.is_empty() && t.parse::<f64>().is_ok()
}
