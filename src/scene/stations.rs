//! The calibration stand's stations in the 3D view: each station's tool axis z_b as a short
//! line from the centre to a sphere around the housing, so a student sees which directions a
//! plan covers (the classic 12 has the tool down, level and up; the 24 three cones) and where
//! the gaps are.

use fluxgate_model::Orientation;

use super::{Line, Scene, tool_axis_in_world};

/// The radius the stations are drawn at, in the view's units (the housing is about 1 long).
pub const STATION_RADIUS: f32 = 1.6;

impl Scene {
    /// Adds a line and a short tick for each station's tool axis.
    pub fn add_stations(&mut self, stations: &[Orientation]) {
        let colour = self.style.palette.construction;
        let marker = [colour[0], colour[1], colour[2], 0.9];
        for o in stations {
            let axis = tool_axis_in_world(o);
            if !axis.is_finite() {
                continue;
            }
            let tip = STATION_RADIUS * axis;
            self.lines.push(Line {
                from: 0.85 * tip,
                to: tip,
                color: marker,
            });
            // A small cross at the tip, across the axis, so it reads as a point.
            let across = axis.any_orthonormal_vector() * 0.06;
            self.lines.push(Line {
                from: tip - across,
                to: tip + across,
                color: marker,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;
    use crate::readout::Readout;
    use fluxgate_review::calibrate::plan;

    #[test]
    fn each_station_adds_its_tool_axis_at_the_radius() {
        let params = Params::default();
        let readout = Readout::compute(&params);
        let mut scene = Scene::build(&params, &readout.readings);
        let before = scene.lines.len();
        let stations = plan::classic_12();
        scene.add_stations(&stations);
        assert_eq!(scene.lines.len(), before + 2 * stations.len());
        // The tool pointing down (θ = 0) puts its tick straight below the centre (z0 is down,
        // the view's world is R0).
        let down = &scene.lines[before];
        let expected = STATION_RADIUS * tool_axis_in_world(&stations[0]);
        assert!((down.to - expected).length() < 1e-6, "{:?}", down.to);
        assert!(expected.z > 1.5, "down is +z0: {expected}");
    }
}
