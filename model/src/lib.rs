//! # fluxgate-model
//!
//! The mathematical model of a three-component fluxgate azimuth sensor (the heart of a
//! borehole inclinometer), after Milovzorov & Yasoveev, *Mathematical modelling of a
//! small-size three-component fluxgate azimuth sensor*, Avtometriya 54(5), 2018 — including
//! fluxgates tilted on purpose (β1, β2) and their small build deviations — forward and
//! inverse, exact and as printed.
//!
//! ## Conventions (stated once, proven below)
//! - **Frames.** R0 ([`Reference`]): x0 horizontal to magnetic north, y0 east, z0 down.
//!   Rb ([`Body`]): z_b along the tool. [`Fluxgates`]: the three readings, each a
//!   projection on one fluxgate's sensitivity axis.
//! - **Vectors** are columns; a map is named `to_from_from` and applied on the left:
//!   `m_in_body = body_from_reference * m_in_reference`. The types enforce it.
//! - **Rotations** are the paper's passive plane rotations `A(axis, a)`
//!   ([`plane_rotation`]): `A(z, a)` is `DMat3::from_rotation_z(a)` transposed.
//!   `body_from_reference = A(z, φ) A(y, θ) A(z, α)`.
//! - **Angles** are [`Angle`]s, radians inside; degrees only at the edges.
//! - **Fields** have unit magnitude: `G = (0, 0, 1)`, `M = (cos ν, 0, sin ν)` in R0. The
//!   inverse is scale-free: readings may be in any consistent units.
//!
//! ```
//! use fluxgate_model::{forward, plane_rotation, Angle, Axis, Field, Orientation};
//! use glam::DMat3;
//! let orientation = Orientation::from_degrees(30.0, 60.0, 45.0);
//! // body_from_reference is the product of the three passive plane rotations …
//! let (a, t, f) = (orientation.azimuth, orientation.zenith, orientation.visir);
//! let product =
//!     plane_rotation(Axis::Z, f) * plane_rotation(Axis::Y, t) * plane_rotation(Axis::Z, a);
//! assert_eq!(orientation.body_from_reference().matrix(), product);
//! // … each the transpose of glam's active rotation …
//! assert!(plane_rotation(Axis::Y, t).abs_diff_eq(DMat3::from_rotation_y(t.radians()).transpose(), 1e-15));
//! // … so a tool lying horizontal (θ = 90°) pointing north (α = 0) with no roll (φ = 0)
//! // has gravity along −x_b, and a field with ν = 0 along +z_b.
//! let level = Orientation::from_degrees(0.0, 90.0, 0.0);
//! let g = forward::gravity_in_body(&level).components();
//! let m = forward::field_in_body(&level, &Field::from_dip_degrees(0.0)).components();
//! assert!(g.abs_diff_eq(glam::DVec3::new(-1.0, 0.0, 0.0), 1e-15));
//! assert!(m.abs_diff_eq(glam::DVec3::new(0.0, 0.0, 1.0), 1e-15));
//! ```
//!
//! ## The pipeline
//! Forward: [`forward::simulate`] gives the six [`Readings`]. Inverse: a [`Recovery`]
//! (one of four [`Method`]s) turns `F` into `m`, then [`solve`] gives the [`Angles`]
//! (or a [`SolveError`] saying which are undefined and why). [`survey`] does both.
//!
//! ```
//! use fluxgate_model::{forward, survey, Angle, Field, Layout, Method, Orientation, Recovery};
//! let truth = Orientation::from_degrees(123.0, 37.0, 250.0);
//! let field = Field::from_dip_degrees(70.0);
//! let layout = Layout { dbeta1: Angle::from_degrees(1.5), ..Layout::tilted(Angle::from_degrees(40.0), Angle::from_degrees(-35.0)) };
//! let readings = forward::simulate(&truth, &field, &layout);
//! let exact = Recovery::new(Method::Exact, &layout)?;
//! let angles = survey(&readings, &exact)?;
//! assert!(angles.azimuth.difference(truth.azimuth).radians().abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![cfg_attr(not(feature = "std"), no_std)]

mod angle;
mod channels;
pub mod forward;
mod frame;
mod layout;
mod math;
mod method;
mod orientation;
pub mod printed;
mod recovery;
mod rotation;
mod solve;
mod walk;

pub use angle::Angle;
pub use channels::{BIAS_RANGE, ChannelKey, Channels, MIN_SCALE, SCALE_RANGE, UnknownChannelKey};
pub use forward::{Reading, Readings};
pub use frame::{Body, Fluxgates, Frame, Reference, Transform, Vector};
pub use layout::{
    Coefficients, Fluxgate, Layout, LayoutError, LayoutKey, MAX_CONDITION, MIN_PIVOT,
    PARALLEL_AXES_SIN, UnknownLayoutKey,
};
pub use method::{Method, UnknownMethod};
pub use orientation::{Field, Orientation};
pub use recovery::Recovery;
pub use rotation::{Axis, plane_rotation};
pub use solve::{
    Angles, MIN_HORIZONTAL_FIELD, PartialAngles, SolveError, VERTICAL_SIN_ZENITH, eq5_sums, solve,
    survey,
};
pub use walk::{Intermediate, Turn, WalkFrame};
