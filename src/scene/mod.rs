//! [`Scene`]: what the 3D view shows, built from the model — solids, lines and labels in
//! world coordinates — with no knowledge of how it is drawn.
//!
//! World space is R0, the reference frame: x0 north, y0 east, z0 down (right-handed). One
//! world unit is the length of the unit field vectors drawn at [`FIELD_SCALE`].

use fluxgate_model::{Body, Field, Fluxgate, Layout, Orientation, Readings, Reference, Vector};
use glam::{DVec3, Vec3};

use crate::i18n::{Lang, tx};
use crate::params::Params;

pub mod declutter;
pub mod printed;
pub mod stations;
pub mod walk;

/// Drawn length of the unit vectors G and M.
pub const FIELD_SCALE: f32 = 1.6;
/// Radius of the housing.
pub const HOUSING_RADIUS: f32 = 0.75;
/// Half the length of the housing.
pub const HOUSING_HALF_LENGTH: f32 = 2.0;

/// An sRGB colour with straight alpha, components in `[0, 1]`.
pub type Rgba = [f32; 4];

/// The colours of the scene, named once, for each theme ([`Palette::DARK`],
/// [`Palette::LIGHT`]). The vectors G, M, F_x, F_y, F_z take Okabe–Ito hues, chosen to stay
/// apart for the common colour-vision deficiencies: a test simulates deuteranopia and
/// protanopia (Machado et al. 2009) and requires every pair to differ by ΔE ≥ 15 (CIELAB),
/// and each from the background. Every vector is labelled too.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    /// Body axis x_b.
    pub x_body: Rgba,
    /// Body axis y_b.
    pub y_body: Rgba,
    /// Body axis z_b.
    pub z_body: Rgba,
    /// Reference x0, a dimmer version of the body colour.
    pub x_ref: Rgba,
    /// Reference y0.
    pub y_ref: Rgba,
    /// Reference z0.
    pub z_ref: Rgba,
    /// Gravity.
    pub gravity: Rgba,
    /// The geomagnetic field.
    pub magnetic: Rgba,
    /// Its horizontal and vertical parts.
    pub magnetic_part: Rgba,
    /// The fluxgate cores, F_x, F_y, F_z.
    pub fluxgate: [Rgba; 3],
    /// Ghost lines: the nominal axes.
    pub ghost: Rgba,
    /// Dashed construction lines.
    pub construction: Rgba,
    /// The horizontal plane's ring.
    pub horizon: Rgba,
    /// The housing.
    pub housing: Rgba,
    /// Background of the view.
    pub background: Rgba,
    /// The shadow behind label text.
    pub label_shadow: Rgba,
}

impl Palette {
    /// For the dark theme.
    pub const DARK: Self = Self {
        x_body: [0.95, 0.33, 0.30, 1.0],
        y_body: [0.40, 0.85, 0.35, 1.0],
        z_body: [0.35, 0.55, 1.0, 1.0],
        x_ref: [0.62, 0.36, 0.34, 1.0],
        y_ref: [0.38, 0.58, 0.36, 1.0],
        z_ref: [0.36, 0.45, 0.66, 1.0],
        gravity: [0.93, 0.93, 0.93, 1.0],
        // Okabe–Ito reddish purple; vermillion, sky blue, yellow.
        magnetic: [0.800, 0.475, 0.655, 1.0],
        magnetic_part: [0.66, 0.50, 0.60, 1.0],
        fluxgate: [
            [0.835, 0.369, 0.000, 1.0],
            [0.337, 0.706, 0.914, 1.0],
            [0.941, 0.894, 0.259, 1.0],
        ],
        ghost: [0.75, 0.75, 0.80, 0.9],
        construction: [0.60, 0.60, 0.65, 0.9],
        horizon: [0.35, 0.38, 0.45, 1.0],
        housing: [0.55, 0.65, 0.80, 0.16],
        background: [0.075, 0.085, 0.105, 1.0],
        label_shadow: [0.0, 0.0, 0.0, 1.0],
    };

    /// For the light theme: the same hues, darker, on a pale background.
    pub const LIGHT: Self = Self {
        x_body: [0.80, 0.16, 0.12, 1.0],
        y_body: [0.10, 0.52, 0.12, 1.0],
        z_body: [0.10, 0.30, 0.85, 1.0],
        x_ref: [0.66, 0.42, 0.40, 1.0],
        y_ref: [0.40, 0.58, 0.40, 1.0],
        z_ref: [0.40, 0.47, 0.68, 1.0],
        gravity: [0.12, 0.12, 0.15, 1.0],
        // Tol's purple; Okabe–Ito vermillion, blue, bluish green.
        magnetic: [0.667, 0.200, 0.467, 1.0],
        magnetic_part: [0.62, 0.42, 0.55, 1.0],
        fluxgate: [
            [0.835, 0.369, 0.000, 1.0],
            [0.000, 0.447, 0.698, 1.0],
            [0.000, 0.620, 0.451, 1.0],
        ],
        ghost: [0.35, 0.35, 0.42, 0.9],
        construction: [0.45, 0.45, 0.52, 0.9],
        horizon: [0.68, 0.71, 0.78, 1.0],
        housing: [0.30, 0.42, 0.62, 0.18],
        background: [0.955, 0.96, 0.97, 1.0],
        label_shadow: [1.0, 1.0, 1.0, 1.0],
    };
}

/// How the scene is drawn: its colours and how thick its vectors are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneStyle {
    /// The colours.
    pub palette: Palette,
    /// Radius factor for every vector and core (1 normally; more in lecture mode).
    pub thickness: f32,
}

impl Default for SceneStyle {
    fn default() -> Self {
        Self {
            palette: Palette::DARK,
            thickness: 1.0,
        }
    }
}

/// A shaded solid: a cylinder or a cone between two points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solid {
    /// Cylinder or cone.
    pub shape: Shape,
    /// Centre of the base.
    pub from: Vec3,
    /// Centre of the top (or the cone's tip).
    pub to: Vec3,
    /// Radius.
    pub radius: f32,
    /// Colour; alpha below 1 makes it translucent.
    pub color: Rgba,
}

/// The meshes a [`Solid`] can be.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// A closed cylinder.
    Cylinder,
    /// A closed cone, tip at `to`.
    Cone,
}

/// A thin line (one pixel wide), for ghosts and construction lines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// One end.
    pub from: Vec3,
    /// The other end.
    pub to: Vec3,
    /// Colour.
    pub color: Rgba,
}

/// A text label anchored at a point of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// The anchor.
    pub at: Vec3,
    /// The text, in English (words in it are marked with [`tx`]; symbols are the same in
    /// every language): paint [`Label::text_in`].
    pub text: String,
    /// Colour.
    pub color: Rgba,
}

impl Label {
    /// The text to paint in `lang`: the words translated, the symbols as they are.
    #[must_use]
    pub fn text_in(&self, lang: Lang) -> &str {
        lang.tr_str(&self.text)
    }
}

/// Everything the 3D view draws.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Shaded solids.
    pub solids: Vec<Solid>,
    /// Thin lines.
    pub lines: Vec<Line>,
    /// Labels.
    pub labels: Vec<Label>,
    /// The tool axis z_b in world space, for the camera's presets.
    pub tool_axis: Vec3,
    /// How it is drawn: colours (the background among them) and thickness.
    pub style: SceneStyle,
}

impl Scene {
    /// The scene for `params`: the housing, the two triads, the three fluxgates (true and
    /// nominal axes), G, M with its parts H and Z, and M's projection on every fluxgate.
    #[must_use]
    pub fn build(params: &Params, readings: &Readings) -> Self {
        Self::build_styled(params, readings, SceneStyle::default())
    }

    /// [`Scene::build`] in the colours and thickness of `style`.
    #[must_use]
    pub fn build_styled(params: &Params, readings: &Readings, style: SceneStyle) -> Self {
        let orientation = params.orientation();
        let field = params.field();
        let layout = params.layout();
        let mut scene = Self {
            style,
            ..Self::default()
        };
        let reference_from_body = orientation.body_from_reference().transpose_as_inverse();
        let to_world = |v: Vector<Body>| world(reference_from_body * v);
        let [x_b, y_b, z_b] = [
            to_world(Vector::from_xyz(1.0, 0.0, 0.0)),
            to_world(Vector::from_xyz(0.0, 1.0, 0.0)),
            to_world(Vector::from_xyz(0.0, 0.0, 1.0)),
        ];
        scene.tool_axis = z_b;

        scene.reference_axes();
        scene.body_axes(x_b, y_b, z_b);
        scene.fluxgates(&orientation, &layout, readings, &field);
        scene.fields(&field);

        // The housing last: it is the only translucent solid.
        scene.solids.push(Solid {
            shape: Shape::Cylinder,
            from: -HOUSING_HALF_LENGTH * z_b,
            to: HOUSING_HALF_LENGTH * z_b,
            radius: HOUSING_RADIUS,
            color: scene.style.palette.housing,
        });
        scene
    }

    fn arrow(&mut self, from: Vec3, to: Vec3, radius: f32, color: Rgba) {
        let radius = radius * self.style.thickness;
        let d = to - from;
        let length = d.length();
        if length < 1e-4 {
            return;
        }
        let head = (radius * 5.0).min(length * 0.5);
        let neck = to - d / length * head;
        self.solids.push(Solid {
            shape: Shape::Cylinder,
            from,
            to: neck,
            radius,
            color,
        });
        self.solids.push(Solid {
            shape: Shape::Cone,
            from: neck,
            to,
            radius: radius * 2.4,
            color,
        });
    }

    pub(crate) fn label(&mut self, at: Vec3, text: &str, color: Rgba) {
        self.labels.push(Label {
            at,
            text: text.to_owned(),
            color,
        });
    }

    pub(crate) fn dashed(&mut self, from: Vec3, to: Vec3, color: Rgba) {
        const DASH: f32 = 0.08;
        let length = (to - from).length();
        let dashes = (length / (2.0 * DASH)).ceil().max(1.0);
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = dashes as usize; // finite, small and positive by construction
        for i in 0..n {
            let a = i as f32 / dashes;
            let b = ((i as f32 + 0.5) / dashes).min(1.0);
            self.lines.push(Line {
                from: from.lerp(to, a),
                to: from.lerp(to, b),
                color,
            });
        }
    }

    pub(crate) fn reference_axes(&mut self) {
        const RING: usize = 72;
        let axes = [
            (Vec3::X, tx("x0 north"), self.style.palette.x_ref),
            (Vec3::Y, tx("y0 east"), self.style.palette.y_ref),
            (Vec3::Z, tx("z0 down"), self.style.palette.z_ref),
        ];
        for (axis, name, color) in axes {
            self.arrow(Vec3::ZERO, 2.6 * axis, 0.012, color);
            self.label(2.75 * axis, name, color);
        }
        // The horizontal plane, as a ring through the ends of x0 and y0.
        let point = |i: usize| {
            let a = i as f32 / RING as f32 * core::f32::consts::TAU;
            2.6 * Vec3::new(a.cos(), a.sin(), 0.0)
        };
        for i in 0..RING {
            self.lines.push(Line {
                from: point(i),
                to: point(i + 1),
                color: self.style.palette.horizon,
            });
        }
    }

    fn body_axes(&mut self, x_b: Vec3, y_b: Vec3, z_b: Vec3) {
        self.axes_named(x_b, y_b, z_b, ["x_b", "y_b", "z_b"]);
    }

    /// A frame's axes as the body's are drawn (arrows in the body colours), named `names`.
    pub(crate) fn axes_named(&mut self, x: Vec3, y: Vec3, z: Vec3, names: [&str; 3]) {
        let axes = [
            (x, 1.3, names[0], self.style.palette.x_body),
            (y, 1.3, names[1], self.style.palette.y_body),
            (
                z,
                HOUSING_HALF_LENGTH + 0.5,
                names[2],
                self.style.palette.z_body,
            ),
        ];
        for (axis, length, name, color) in axes {
            self.arrow(Vec3::ZERO, length * axis, 0.02, color);
            self.label((length + 0.15) * axis, name, color);
        }
    }

    fn fluxgates(
        &mut self,
        orientation: &Orientation,
        layout: &Layout,
        readings: &Readings,
        field: &Field,
    ) {
        const CORE_HALF_LENGTH: f32 = 0.6;
        let reference_from_body = orientation.body_from_reference().transpose_as_inverse();
        let m_tip = FIELD_SCALE * world(field.magnetic_in_reference());
        let f = readings.fluxgates.components();
        let projections = [f.x, f.y, f.z];
        let names = ["F_x", "F_y", "F_z"];
        let degenerate = degenerate_axes(layout);
        for (i, which) in Fluxgate::ALL.into_iter().enumerate() {
            let axis = world(reference_from_body * layout.axis_in_body(which));
            let nominal = world(reference_from_body * layout.drawn_axis_in_body(which));
            let color = self.style.palette.fluxgate[i];
            // The core, centred in the housing along its true sensitivity axis; in red and
            // thicker when it is one of the axes that make the layout degenerate.
            let (core_color, radius) = if degenerate[i] {
                (DEGENERATE, 0.085)
            } else {
                (dim(color, 0.7), 0.055)
            };
            self.solids.push(Solid {
                shape: Shape::Cylinder,
                from: -CORE_HALF_LENGTH * axis,
                to: CORE_HALF_LENGTH * axis,
                radius: radius * self.style.thickness,
                color: core_color,
            });
            // Its nominal axis as a ghost line, across the housing.
            self.lines.push(Line {
                from: -1.25 * nominal,
                to: 1.25 * nominal,
                color: self.style.palette.ghost,
            });
            self.label((CORE_HALF_LENGTH + 0.12) * axis, names[i], color);
            // M's projection on the axis: the reading, as an arrow along the axis, and the
            // dropped perpendicular from M's tip.
            #[allow(clippy::cast_possible_truncation)] // readings are of order 1
            let foot = FIELD_SCALE * projections[i] as f32 * axis;
            self.arrow(Vec3::ZERO, foot, 0.03, color);
            self.dashed(m_tip, foot, self.style.palette.construction);
        }
    }

    pub(crate) fn fields(&mut self, field: &Field) {
        let g = FIELD_SCALE * world(Field::gravity_in_reference());
        self.arrow(Vec3::ZERO, g, 0.028, self.style.palette.gravity);
        self.label(
            g * 1.08 + Vec3::new(0.0, 0.12, 0.0),
            "G",
            self.style.palette.gravity,
        );

        let m = FIELD_SCALE * world(field.magnetic_in_reference());
        let h = FIELD_SCALE * world(field.horizontal_in_reference());
        let z = FIELD_SCALE * world(field.vertical_in_reference());
        self.arrow(Vec3::ZERO, m, 0.035, self.style.palette.magnetic);
        self.label(m * 1.1, "M", self.style.palette.magnetic);
        self.arrow(Vec3::ZERO, h, 0.018, self.style.palette.magnetic_part);
        self.arrow(Vec3::ZERO, z, 0.018, self.style.palette.magnetic_part);
        if h.length() > 0.05 {
            self.label(h * 1.12, "H", self.style.palette.magnetic_part);
        }
        if z.length() > 0.05 {
            self.label(
                z * 1.12 + Vec3::new(0.0, -0.12, 0.0),
                "Z",
                self.style.palette.magnetic_part,
            );
        }
        self.dashed(h, m, self.style.palette.construction);
        self.dashed(z, m, self.style.palette.construction);
    }
}

/// The tool axis z_b in world space for `orientation` (what [`Scene::tool_axis`] holds),
/// without building the scene.
#[must_use]
pub fn tool_axis_in_world(orientation: &Orientation) -> Vec3 {
    let reference_from_body = orientation.body_from_reference().transpose_as_inverse();
    world(reference_from_body * Vector::<Body>::from_xyz(0.0, 0.0, 1.0))
}

/// A model vector in R0 as a world-space point.
fn world(v: Vector<Reference>) -> Vec3 {
    let c: DVec3 = v.components();
    c.as_vec3()
}

/// The colour of the cores whose axes make the layout degenerate.
pub const DEGENERATE: Rgba = [0.95, 0.10, 0.10, 1.0];

/// Which fluxgates make `layout` degenerate (no recovery at all): the two parallel ones, or
/// all three when they lie in one plane; none when `K` inverts.
#[must_use]
pub fn degenerate_axes(layout: &Layout) -> [bool; 3] {
    use fluxgate_model::{LayoutError, Method, Recovery};
    match Recovery::new(Method::Exact, layout) {
        Err(LayoutError::ParallelAxes { first, second, .. }) => {
            core::array::from_fn(|i| [first, second].contains(&Fluxgate::ALL[i]))
        }
        Err(LayoutError::CoplanarAxes { .. }) => [true; 3],
        _ => [false; 3],
    }
}

fn dim(c: Rgba, k: f32) -> Rgba {
    [c[0] * k, c[1] * k, c[2] * k, c[3]]
}

#[cfg(test)]
mod tests;
