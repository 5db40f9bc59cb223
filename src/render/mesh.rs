//! The unit meshes every solid is drawn from: a closed cylinder and a closed cone of radius 1
//! from z = 0 to z = 1, with outward normals, instanced onto each solid's segment.

use bytemuck::{Pod, Zeroable};

/// Segments around the circumference.
const SEGMENTS: u32 = 28;

/// A mesh vertex: position and normal in the unit mesh's frame.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub(super) struct MeshVertex {
    pub(super) position: [f32; 3],
    pub(super) normal: [f32; 3],
}

fn ring() -> impl Iterator<Item = (f32, f32)> {
    (0..SEGMENTS).map(|i| {
        let a = i as f32 / SEGMENTS as f32 * core::f32::consts::TAU;
        (a.cos(), a.sin())
    })
}

/// Index of vertex `i` as the mesh's 16-bit index (meshes are a few hundred vertices).
fn index(i: usize) -> u16 {
    u16::try_from(i).unwrap_or(u16::MAX)
}

/// Adds a disc at height `z` facing `facing` (±1) to the mesh.
fn disc(vertices: &mut Vec<MeshVertex>, indices: &mut Vec<u16>, z: f32, facing: f32) {
    let centre = vertices.len();
    vertices.push(MeshVertex {
        position: [0.0, 0.0, z],
        normal: [0.0, 0.0, facing],
    });
    for (c, s) in ring() {
        vertices.push(MeshVertex {
            position: [c, s, z],
            normal: [0.0, 0.0, facing],
        });
    }
    let n = SEGMENTS as usize;
    for i in 0..n {
        let (a, b) = (centre + 1 + i, centre + 1 + (i + 1) % n);
        // Counter-clockwise seen from the side the disc faces.
        if facing > 0.0 {
            indices.extend([centre, a, b].map(index));
        } else {
            indices.extend([centre, b, a].map(index));
        }
    }
}

/// A closed cylinder along +z from 0 to 1, radius 1.
pub(super) fn cylinder_mesh() -> (Vec<MeshVertex>, Vec<u16>) {
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    for (c, s) in ring() {
        for z in [0.0, 1.0] {
            vertices.push(MeshVertex {
                position: [c, s, z],
                normal: [c, s, 0.0],
            });
        }
    }
    let n = SEGMENTS as usize;
    for i in 0..n {
        let (a0, a1) = (2 * i, 2 * i + 1);
        let (b0, b1) = (2 * ((i + 1) % n), 2 * ((i + 1) % n) + 1);
        indices.extend([a0, b0, b1, a0, b1, a1].map(index));
    }
    disc(&mut vertices, &mut indices, 0.0, -1.0);
    disc(&mut vertices, &mut indices, 1.0, 1.0);
    (vertices, indices)
}

/// A closed cone, base radius 1 at z = 0, tip at z = 1.
pub(super) fn cone_mesh() -> (Vec<MeshVertex>, Vec<u16>) {
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    let k = core::f32::consts::FRAC_1_SQRT_2; // slant normal of a 45° cone
    for (c, s) in ring() {
        let normal = [c * k, s * k, k];
        vertices.push(MeshVertex {
            position: [c, s, 0.0],
            normal,
        });
        vertices.push(MeshVertex {
            position: [0.0, 0.0, 1.0],
            normal,
        });
    }
    let n = SEGMENTS as usize;
    for i in 0..n {
        let (a, tip, b) = (2 * i, 2 * i + 1, 2 * ((i + 1) % n));
        indices.extend([a, b, tip].map(index));
    }
    disc(&mut vertices, &mut indices, 0.0, -1.0);
    (vertices, indices)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn meshes_index_within_their_vertices() {
        for (v, i) in [cylinder_mesh(), cone_mesh()] {
            assert!(i.iter().all(|&k| usize::from(k) < v.len()));
            assert_eq!(i.len() % 3, 0);
        }
    }
}
