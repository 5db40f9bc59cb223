//! [`OrbitCamera`]: plain state of the 3D view's camera, orbiting the sensor's centre.
//!
//! World space is R0 (x0 north, y0 east, z0 down), so "up" on screen is −z0.

use glam::{Mat4, Vec3};

const MAX_PITCH: f32 = 89.5_f32.to_radians();
const MIN_DISTANCE: f32 = 2.0;
const MAX_DISTANCE: f32 = 30.0;
const FOV_Y: f32 = 35.0_f32.to_radians();
/// The narrowest view (width over height) the scene is framed for at [`FOV_Y`]: the 3D view
/// of a 1440 × 900 window. A narrower one (1280 × 800: 0.66; lecture mode: 0.63) widens its
/// vertical field of view to keep this one's horizontal field, so that the reference axes
/// and their labels stay inside (x0 north ran past the left edge, its label dropped).
const MIN_FRAMED_ASPECT: f32 = 0.73;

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

/// The vertical field of view for a view of `aspect`: [`FOV_Y`], widened below
/// [`MIN_FRAMED_ASPECT`] so that the horizontal field is never narrower than there.
fn fov_y(aspect: f32) -> f32 {
    if aspect >= MIN_FRAMED_ASPECT {
        FOV_Y
    } else {
        2.0 * ((FOV_Y / 2.0).tan() * MIN_FRAMED_ASPECT / aspect).atan()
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
        let aspect = aspect.max(1e-3);
        // wgpu's clip space is DirectX's: z in [0, 1], y up.
        let projection =
            glam::camera::rh::proj::directx::perspective(fov_y(aspect), aspect, 0.1, 100.0);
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

#[cfg(test)]
mod tests {
    use super::{FOV_Y, MIN_FRAMED_ASPECT, OrbitCamera, fov_y};
    use glam::Vec3;

    /// A point's x in normalised device coordinates, seen by the default camera.
    fn ndc_x(aspect: f32, at: Vec3) -> f32 {
        let clip = OrbitCamera::default().clip_from_world(aspect) * at.extend(1.0);
        clip.x / clip.w
    }

    /// Narrower views keep the horizontal field of the widest framed one: a point at the
    /// edge there is inside in every narrower view (the x0 axis' end left a 1280-wide view),
    /// and wider views are as they were.
    #[test]
    #[allow(clippy::float_cmp)] // FOV_Y returned as it is
    fn a_narrow_view_keeps_the_framed_horizontal_field() {
        assert_eq!(fov_y(MIN_FRAMED_ASPECT), FOV_Y);
        assert_eq!(fov_y(1.5), FOV_Y);
        let north_end = Vec3::new(4.0, 0.0, 0.0);
        let framed = ndc_x(MIN_FRAMED_ASPECT, north_end);
        for aspect in [0.66, 0.63, 0.5, 0.3] {
            let x = ndc_x(aspect, north_end);
            assert!((x - framed).abs() < 1e-5, "{aspect}: {x} against {framed}");
            // The horizontal half-angle is the framed view's.
            let half = (fov_y(aspect) / 2.0).tan() * aspect;
            assert!((half - (FOV_Y / 2.0).tan() * MIN_FRAMED_ASPECT).abs() < 1e-6);
        }
    }
}
