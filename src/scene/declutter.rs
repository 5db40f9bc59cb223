//! Keeping the 3D view's labels apart: where each label goes on the screen so that no two
//! cover each other (issue 17, items 8 and 10: at a projector's zoom, or in a small window,
//! the labels of nearby vectors — x′, y0 east, y1; M, G, Z, z1 — piled up).
//!
//! A pure function of where the labels' points project and how big their texts are: the
//! view ([`crate::panels::view`]) measures, asks [`place`] and paints where it says.

use eframe::egui::{Pos2, Rect, Vec2, vec2};

/// Room (points) kept between two labels.
pub const GAP: f32 = 2.0;

/// Where a label is tried, as multiples of half its size (plus [`GAP`]) away from its point:
/// centred on it first, then touching it from above, below, the right, the left and the
/// corners, then a step further up and down.
const TRIES: [(f32, f32); 13] = [
    (0.0, 0.0),
    (0.0, -1.0),
    (0.0, 1.0),
    (1.0, 0.0),
    (-1.0, 0.0),
    (1.0, -1.0),
    (-1.0, -1.0),
    (1.0, 1.0),
    (-1.0, 1.0),
    (0.0, -2.0),
    (0.0, 2.0),
    (2.0, 0.0),
    (-2.0, 0.0),
];

/// A label to place: the point it names, on the screen, and the size of its text.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wanted {
    /// Where the labelled point projects.
    pub at: Pos2,
    /// The size of the text (points).
    pub size: Vec2,
}

/// Where each of `wanted` goes, in the same order: inside `bounds` and apart from every other
/// label (by [`GAP`]), or `None` where there is no such place near its point — that label is
/// left out rather than drawn over another. Earlier labels are placed first, so they are the
/// ones kept where labels crowd. A label whose point is outside `bounds` is left out.
#[must_use]
pub fn place(wanted: &[Wanted], bounds: Rect) -> Vec<Option<Rect>> {
    let mut placed: Vec<Rect> = Vec::with_capacity(wanted.len());
    wanted
        .iter()
        .map(|w| {
            if !bounds.contains(w.at) || !w.at.x.is_finite() || !w.at.y.is_finite() {
                return None;
            }
            let step = 0.5 * w.size + vec2(GAP, GAP);
            let found = TRIES.iter().find_map(|&(kx, ky)| {
                let rect = Rect::from_center_size(w.at + vec2(kx * step.x, ky * step.y), w.size);
                let free = bounds.contains_rect(rect) && placed.iter().all(|p| apart(*p, rect));
                free.then_some(rect)
            })?;
            placed.push(found);
            Some(found)
        })
        .collect()
}

/// Whether `a` and `b` are at least [`GAP`] apart (touching is not apart).
#[must_use]
pub fn apart(a: Rect, b: Rect) -> bool {
    a.max.x + GAP <= b.min.x
        || b.max.x + GAP <= a.min.x
        || a.max.y + GAP <= b.min.y
        || b.max.y + GAP <= a.min.y
}

/// Whether any two of `rects` cover each other (overlap in an area, not only touch).
#[must_use]
pub fn any_overlap(rects: &[Rect]) -> bool {
    rects.iter().enumerate().any(|(i, a)| {
        rects[i + 1..].iter().any(|b| {
            let c = a.intersect(*b);
            c.width() > 0.0 && c.height() > 0.0
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use eframe::egui::pos2 as at;

    fn bounds() -> Rect {
        Rect::from_min_size(at(0.0, 0.0), vec2(400.0, 300.0))
    }

    fn label(x: f32, y: f32) -> Wanted {
        Wanted {
            at: at(x, y),
            size: vec2(40.0, 16.0),
        }
    }

    fn placed(wanted: &[Wanted]) -> Vec<Rect> {
        place(wanted, bounds()).into_iter().flatten().collect()
    }

    #[test]
    fn labels_apart_stay_centred_on_their_points() {
        let wanted = [
            label(100.0, 100.0),
            label(200.0, 100.0),
            label(100.0, 200.0),
        ];
        let rects = place(&wanted, bounds());
        for (w, r) in wanted.iter().zip(&rects) {
            assert_eq!(r.map(|r| r.center()), Some(w.at));
        }
    }

    #[test]
    fn labels_on_the_same_point_are_moved_apart_and_each_still_touches_its_point() {
        let wanted = [label(200.0, 150.0); 4];
        let rects = placed(&wanted);
        assert_eq!(rects.len(), 4, "room for all four around the point");
        assert!(!any_overlap(&rects));
        for (i, a) in rects.iter().enumerate() {
            for b in &rects[i + 1..] {
                assert!(apart(*a, *b), "{a:?} and {b:?}");
            }
            // Near it: no further than a label's own size.
            assert!(
                a.distance_to_pos(at(200.0, 150.0)) <= a.width().max(a.height()) + GAP,
                "{a:?} strays from its point"
            );
        }
        // The first keeps its place.
        assert_eq!(rects[0].center(), at(200.0, 150.0));
    }

    #[test]
    fn a_crowd_is_thinned_rather_than_piled_up_and_the_first_are_kept() {
        let wanted = [label(200.0, 150.0); 30];
        let rects = place(&wanted, bounds());
        let kept: Vec<Rect> = rects.iter().flatten().copied().collect();
        assert!(kept.len() < 30, "some are left out");
        assert!(rects[0].is_some() && rects[1].is_some());
        assert!(!any_overlap(&kept));
    }

    #[test]
    fn labels_stay_inside_and_a_point_outside_is_left_out() {
        // Near the left edge (x0 north when the view is narrow): moved in, not cut.
        let wanted = [label(5.0, 100.0), label(-20.0, 100.0), label(399.0, 299.0)];
        let rects = place(&wanted, bounds());
        let left = rects[0].expect("moved inside");
        assert!(bounds().contains_rect(left), "{left:?}");
        assert_eq!(rects[1], None);
        assert!(rects[2].is_none_or(|r| bounds().contains_rect(r)));
    }

    #[test]
    fn nothing_is_placed_at_a_point_that_is_not_a_number() {
        let wanted = [label(f32::NAN, 100.0), label(100.0, f32::INFINITY)];
        assert_eq!(place(&wanted, bounds()), vec![None, None]);
    }

    #[test]
    fn overlap_is_area_not_touching() {
        let a = Rect::from_min_size(at(0.0, 0.0), vec2(10.0, 10.0));
        let touching = Rect::from_min_size(at(10.0, 0.0), vec2(10.0, 10.0));
        let over = Rect::from_min_size(at(9.0, 9.0), vec2(10.0, 10.0));
        assert!(!any_overlap(&[a, touching]));
        assert!(any_overlap(&[a, touching, over]));
        assert!(!apart(a, touching));
    }
}
