//! [`OrbitCamera`]: plain state of the 3D view's camera, orbiting the sensor's centre.
//!
//! World space is R0 (x0 north, y0 east, z0 down), so "up" on screen is −z0.

use glam::{Mat4, Vec3};

const MAX_PITCH: f32 = 89.5_f32.to_radians();
const MIN_DISTANCE: f32 = 2.0;
const MAX_DISTANCE: f32 = 30.0;
const FOV_Y: f32 = 35.0_f32.to_radians();

/// Where the camera looks from: a direction (yaw about the vertical, pitch above the
/// horizontal) and a distance from the origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// Direction of the eye from the origin, about the vertical, from north towards east.
    pub yaw: f32,
    /// Elevation of the eye above the horizontal.
    pub pitch: f32,
    /// Distance of the eye from the origin, world units.
    pub distance: f32,
}

impl Default for OrbitCamera {
    /// From the north-west, a little above: the three reference axes all visible, and the
    /// default tool (heading north-east, down) seen from its side.
    fn default() -> Self {
        Self {
            yaw: 300.0_f32.to_radians(),
            pitch: 25.0_f32.to_radians(),
            distance: 12.5,
        }
    }
}

impl OrbitCamera {
    /// The eye's position in world space.
    #[must_use]
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.distance * Vec3::new(cp * cy, cp * sy, -sp)
    }

    /// `clip_from_world` for a view of the given aspect ratio (width / height).
    #[must_use]
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        let view = glam::camera::rh::view::look_at_mat4(self.eye(), Vec3::ZERO, Vec3::NEG_Z);
        // wgpu's clip space is DirectX's: z in [0, 1], y up.
        let projection =
            glam::camera::rh::proj::directx::perspective(FOV_Y, aspect.max(1e-3), 0.1, 100.0);
        projection * view
    }

    /// Turns the camera by a drag of `dx`, `dy` points.
    pub fn drag(&mut self, dx: f32, dy: f32) {
        self.yaw -= dx * 0.008;
        self.pitch = (self.pitch + dy * 0.008).clamp(-MAX_PITCH, MAX_PITCH);
    }

    /// Zooms by `factor` (> 1 moves closer).
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance / factor).clamp(MIN_DISTANCE, MAX_DISTANCE);
        }
    }

    /// Looks from the direction `from` (world space; need not be unit).
    pub fn look_from(&mut self, from: Vec3) {
        let Some(d) = from.try_normalize() else {
            return;
        };
        self.pitch = (-d.z).clamp(-1.0, 1.0).asin().clamp(-MAX_PITCH, MAX_PITCH);
        if d.x.hypot(d.y) > 1e-4 {
            self.yaw = d.y.atan2(d.x);
        }
    }

    /// Looks along the tool axis `z_b` (from behind the tool's top end).
    pub fn view_along(&mut self, tool_axis: Vec3) {
        self.look_from(-tool_axis);
    }

    /// Looks at the tool from the side: horizontally, square to its vertical plane.
    pub fn view_side(&mut self, tool_axis: Vec3) {
        let across = tool_axis.cross(Vec3::Z);
        let from = if across.length() > 1e-3 {
            across
        } else {
            Vec3::Y // vertical tool: any side will do; east
        };
        self.look_from(Vec3::new(from.x, from.y, 0.0));
    }

    /// Looks straight down from above.
    pub fn view_above(&mut self) {
        self.pitch = MAX_PITCH;
    }
}
