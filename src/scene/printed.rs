//! The paper's printed eq. 3 in the 3D view: the field vector that the printed `m_y` implies
//! (with `− sin φ sin α` where the matrices give `+ cos φ sin α`), drawn as a ghost beside the
//! true M, so a student sees how far the misprint moves it.

use fluxgate_model::{Body, Vector, forward, printed};
use glam::Vec3;

use super::{FIELD_SCALE, Line, Scene};
use crate::i18n::tx;
use crate::params::Params;

impl Scene {
    /// Adds the ghost of M as the printed eq. 3 gives it, and its label.
    pub fn add_printed_field(&mut self, params: &Params) {
        let (orientation, field) = (params.orientation(), params.field());
        let m = forward::field_in_body(&orientation, &field).components();
        let printed_y = printed::field_y_in_body_as_printed(&orientation, &field);
        let printed_m = Vector::<Body>::from_xyz(m.x, printed_y, m.z);
        let reference_from_body = orientation.body_from_reference().transpose_as_inverse();
        let tip: Vec3 = FIELD_SCALE * (reference_from_body * printed_m).components().as_vec3();
        if !tip.is_finite() {
            return;
        }
        let colour = self.style.palette.magnetic;
        let ghost = [colour[0], colour[1], colour[2], 0.55];
        self.lines.push(Line {
            from: Vec3::ZERO,
            to: tip,
            color: ghost,
        });
        self.label(tip * 1.08, tx("M as printed"), ghost);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::readout::Readout;

    #[test]
    fn the_ghost_leaves_m_where_the_misprint_does_not_matter() {
        // sin α = 0: the printed and the corrected m_y agree, and the ghost lies on M.
        let params = Params {
            alpha: 0.0,
            ..Params::default()
        };
        let readout = Readout::compute(&params);
        let mut scene = Scene::build(&params, &readout.readings);
        let before = scene.lines.len();
        scene.add_printed_field(&params);
        let ghost = scene.lines[before];
        let m = FIELD_SCALE
            * params
                .field()
                .magnetic_in_reference()
                .components()
                .as_vec3();
        assert!(ghost.to.abs_diff_eq(m, 1e-5), "{:?} vs {m:?}", ghost.to);
        // At α = 30° it does not.
        let params = Params::default();
        let mut scene = Scene::build(&params, &readout.readings);
        let before = scene.lines.len();
        scene.add_printed_field(&params);
        let m = FIELD_SCALE
            * params
                .field()
                .magnetic_in_reference()
                .components()
                .as_vec3();
        assert!((scene.lines[before].to - m).length() > 0.05);
        assert!(scene.labels.iter().any(|l| l.text == "M as printed"));
    }
}
