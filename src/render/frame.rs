//! A frame of the 3D view as the GPU takes it: every solid and line of the [`Scene`] as an
//! instance of the unit cylinder or cone (model and normal matrices, colour), grouped by mesh —
//! plain data, built on the CPU and tested without a GPU.

use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Mat4, Vec3};

use crate::scene::{Rgba, Scene, Shape};

/// Radius of a scene's thin lines, world units (about a pixel in the default view).
const LINE_RADIUS: f32 = 0.0065;

/// One solid as the GPU sees it: its model matrix, normal matrix and colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Instance {
    pub(super) world_from_model: [[f32; 4]; 4],
    pub(super) normal_matrix: [[f32; 3]; 3],
    pub(super) color: [f32; 4],
}

/// A frame of the 3D view as plain data: the camera and every instance, grouped by mesh.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GpuFrame {
    pub(super) clip_from_world: Mat4,
    pub(super) eye: Vec3,
    pub(super) cylinders: Vec<Instance>,
    pub(super) cones: Vec<Instance>,
    pub(super) translucent_cylinders: Vec<Instance>,
    pub(super) background: Rgba,
}

impl GpuFrame {
    /// The GPU's view of `scene` seen through `clip_from_world` from `eye`.
    #[must_use]
    pub fn new(scene: &Scene, clip_from_world: Mat4, eye: Vec3) -> Self {
        let mut frame = Self {
            clip_from_world,
            eye,
            background: scene.style.palette.background,
            ..Self::default()
        };
        for solid in &scene.solids {
            let Some(instance) = instance(solid.from, solid.to, solid.radius, solid.color) else {
                continue;
            };
            let list = match (solid.shape, solid.color[3] < 1.0) {
                (Shape::Cylinder, false) => &mut frame.cylinders,
                (Shape::Cylinder, true) => &mut frame.translucent_cylinders,
                // Cones are always opaque in our scenes; a translucent one is drawn opaque.
                (Shape::Cone, _) => &mut frame.cones,
            };
            list.push(instance);
        }
        // Thin lines as thin opaque cylinders: WebGPU and WebGL2 only draw 1-pixel lines,
        // and one pipeline fewer starts faster.
        for line in &scene.lines {
            let [r, g, b, _] = line.color;
            if let Some(instance) = instance(line.from, line.to, LINE_RADIUS, [r, g, b, 1.0]) {
                frame.cylinders.push(instance);
            }
        }
        frame
    }
}

/// The transform taking the unit mesh (along +z from 0 to 1, radius 1) to the segment
/// `from → to` of radius `radius`; `None` for a degenerate segment.
fn instance(from: Vec3, to: Vec3, radius: f32, color: [f32; 4]) -> Option<Instance> {
    let axis = to - from;
    let dir = axis.try_normalize()?;
    if !(radius > 0.0 && from.is_finite() && to.is_finite()) {
        return None;
    }
    let (u, v) = dir.any_orthonormal_pair();
    let basis = Mat3::from_cols(u * radius, v * radius, axis);
    let normal = basis.inverse().transpose();
    if !normal.is_finite() {
        return None;
    }
    let world_from_model = Mat4::from_cols(
        basis.x_axis.extend(0.0),
        basis.y_axis.extend(0.0),
        basis.z_axis.extend(0.0),
        from.extend(1.0),
    );
    Some(Instance {
        world_from_model: world_from_model.to_cols_array_2d(),
        normal_matrix: normal.to_cols_array_2d(),
        color,
    })
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // values must come back exactly, not approximately
mod tests {
    use super::*;

    #[test]
    fn instance_maps_the_unit_mesh_onto_the_segment() {
        let from = Vec3::new(1.0, 2.0, 3.0);
        let to = Vec3::new(1.0, 2.0, 5.0);
        let i = instance(from, to, 0.5, [1.0; 4]).expect("non-degenerate");
        let m = Mat4::from_cols_array_2d(&i.world_from_model);
        assert!(m.transform_point3(Vec3::ZERO).abs_diff_eq(from, 1e-6));
        assert!(m.transform_point3(Vec3::Z).abs_diff_eq(to, 1e-6));
        let rim = m.transform_point3(Vec3::X);
        assert!(((rim - from).length() - 0.5).abs() < 1e-6);
        assert!(instance(from, from, 0.5, [1.0; 4]).is_none());
    }
}
