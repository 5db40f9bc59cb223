//! The 3D view during a walk from R0 to Rb ([`fluxgate_model::WalkFrame`]): G and M fixed in
//! R0, the frame reached drawn as the body would be (with the housing along its z), the
//! frames already passed faded, and an arc showing the angle being turned about its axis.
//! At Rb it is the usual scene, with the passed frames faded over it.

use fluxgate_model::{Intermediate, Readings, Reference, Transform, Turn, WalkFrame};
use glam::Vec3;

use super::{HOUSING_HALF_LENGTH, HOUSING_RADIUS, Line, Scene, SceneStyle, Shape, Solid};
use crate::params::Params;

/// The names of the axes of the frames on the way: R0's, after α, after θ, Rb's.
pub const FRAME_AXES: [[&str; 3]; 4] = [
    ["x0", "y0", "z0"],
    ["x1", "y1", "z1"],
    ["x2", "y2", "z2"],
    ["x_b", "y_b", "z_b"],
];

/// The axes of a frame on the way, in world space (R0): the rows of its map from R0.
fn axes(frame_from_reference: Transform<Intermediate, Reference>) -> [Vec3; 3] {
    let m = frame_from_reference.matrix();
    [0, 1, 2].map(|i| m.row(i).as_vec3())
}

impl Scene {
    /// The scene at `walk` of the orientation in `params`.
    #[must_use]
    pub fn build_walk(
        params: &Params,
        readings: &Readings,
        style: SceneStyle,
        walk: &WalkFrame,
    ) -> Self {
        let orientation = params.orientation();
        let passed = |k: f64| walk.position > k;
        let faded = |scene: &mut Self| {
            for k in [1_u8, 2] {
                if passed(f64::from(k))
                    && let Some(frame) = orientation.walk(f64::from(k))
                {
                    scene.faded_axes(axes(frame.frame_from_reference), FRAME_AXES[usize::from(k)]);
                }
            }
        };
        if walk.position >= 3.0 {
            let mut scene = Self::build_styled(params, readings, style);
            faded(&mut scene);
            return scene;
        }
        let mut scene = Self {
            style,
            ..Self::default()
        };
        scene.reference_axes();
        scene.fields(&params.field());
        faded(&mut scene);
        let [x, y, z] = axes(walk.frame_from_reference);
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // in [0, 3]
        let names = if walk.position.fract() == 0.0 {
            FRAME_AXES[walk.position as usize]
        } else {
            ["x'", "y'", "z'"]
        };
        scene.axes_named(x, y, z, names);
        scene.tool_axis = z;
        if let Some(turn) = walk.turn {
            scene.arc(walk, turn);
        }
        scene.solids.push(Solid {
            shape: Shape::Cylinder,
            from: -HOUSING_HALF_LENGTH * z,
            to: HOUSING_HALF_LENGTH * z,
            radius: HOUSING_RADIUS,
            color: scene.style.palette.housing,
        });
        scene
    }

    /// A passed frame: thin lines in the body colours, dimmed, with its axes' names.
    fn faded_axes(&mut self, axes: [Vec3; 3], names: [&str; 3]) {
        let p = self.style.palette;
        for ((axis, name), colour) in axes
            .into_iter()
            .zip(names)
            .zip([p.x_body, p.y_body, p.z_body])
        {
            let colour = [colour[0], colour[1], colour[2], 0.45];
            self.lines.push(Line {
                from: Vec3::ZERO,
                to: 1.9 * axis,
                color: colour,
            });
            self.label(2.0 * axis, name, colour);
        }
    }

    /// The arc swept by the axis the turn moves most visibly (x for the turns about z, the
    /// tool axis z for θ), from where the turn started to where it is, and the angle so far.
    fn arc(&mut self, walk: &WalkFrame, turn: Turn) {
        const STEPS: u16 = 48;
        let moving = if turn == Turn::Zenith { 2 } else { 0 };
        let radius = if turn == Turn::Zenith { 2.2 } else { 1.5 };
        let start = walk.start_from_reference.matrix();
        let point = |fraction: f64| {
            let angle =
                fluxgate_model::Angle::from_radians(walk.angle_in_flight.radians() * fraction);
            let frame = fluxgate_model::plane_rotation(turn.axis(), angle) * start;
            radius * frame.row(moving).as_vec3()
        };
        let colour = self.style.palette.construction;
        for k in 0..STEPS {
            let (a, b) = (
                f64::from(k) / f64::from(STEPS),
                f64::from(k + 1) / f64::from(STEPS),
            );
            self.lines.push(Line {
                from: point(a),
                to: point(b),
                color: colour,
            });
        }
        // Where it started, dashed, so the arc has two ends to read.
        self.dashed(Vec3::ZERO, point(0.0), colour);
        let symbol = match turn {
            Turn::Azimuth => "α",
            Turn::Zenith => "θ",
            Turn::Visir => "φ",
        };
        let text = format!("{symbol} {:.1}°", walk.angle_in_flight.degrees());
        self.label(point(0.5) * 1.12, &text, self.style.palette.gravity);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::readout::Readout;

    #[test]
    fn the_frame_reached_carries_the_housing_and_the_last_frame_is_rb() {
        let params = Params::default();
        let readout = Readout::compute(&params);
        let orientation = params.orientation();
        let style = SceneStyle::default();
        // Half way through θ: the housing lies along the frame's z, between z1 (= z0, down)
        // and z_b.
        let walk = orientation.walk(1.5).expect("in range");
        let scene = Scene::build_walk(&params, &readout.readings, style, &walk);
        let housing = scene.solids.last().expect("the housing");
        let axis = (housing.to - housing.from).normalize();
        assert!((f64::from(axis.z) - (params.theta / 2.0).to_radians().cos()).abs() < 1e-6);
        assert!(scene.labels.iter().any(|l| l.text.starts_with("θ 30.0")));
        assert!(
            scene.labels.iter().any(|l| l.text == "x1"),
            "after α is passed"
        );
        assert!(
            !scene.labels.iter().any(|l| l.text == "F_x"),
            "no fluxgates on the way"
        );
        // At Rb: the whole scene, with R1 and R2 faded over it.
        let end = orientation.walk(3.0).expect("in range");
        let scene = Scene::build_walk(&params, &readout.readings, style, &end);
        assert!(scene.labels.iter().any(|l| l.text == "F_x"));
        assert!(scene.labels.iter().any(|l| l.text == "z2"));
        assert!(
            scene
                .tool_axis
                .abs_diff_eq(Scene::build(&params, &readout.readings).tool_axis, 1e-6)
        );
        assert!(scene.labels.iter().all(|l| l.at.is_finite()));
    }
}
