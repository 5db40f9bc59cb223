//! Vectors that carry their frame, and linear maps typed at both ends.
//!
//! A [`Vector<F>`] holds components in frame `F`; a [`Transform<To, From>`] maps components
//! in `From` to components in `To`. Composition only type-checks when the frames chain, so
//! `body_from_reference * m_in_reference` compiles and `body_from_reference * m_in_body`
//! does not:
//!
//! ```compile_fail
//! use fluxgate_model::{Field, Orientation};
//! let orientation = Orientation::default();
//! let m_in_body = fluxgate_model::forward::field_in_body(&orientation, &Field::default());
//! // A Transform<Body, Reference> cannot take a Vector<Body>:
//! let _ = orientation.body_from_reference() * m_in_body;
//! ```

use core::fmt;
use core::marker::PhantomData;
use core::ops::{Add, Mul, Sub};

use glam::{DMat3, DVec3};

/// A coordinate frame (or, for [`Fluxgates`], a space of readings) as a zero-sized marker.
pub trait Frame: Copy + fmt::Debug + 'static {
    /// The frame's name as the paper writes it.
    const NAME: &'static str;
}

/// R0, the reference frame: x0 horizontal to magnetic north, y0 horizontal east, z0 down
/// along gravity (right-handed).
#[derive(Clone, Copy, Debug)]
pub struct Reference;

/// Rb, the body (housing) frame: z_b along the tool's long axis; x_b, y_b across it.
/// The accelerometer triad is aligned with it.
#[derive(Clone, Copy, Debug)]
pub struct Body;

/// The fluxgates' readings: component *i* is the projection of the field on fluxgate *i*'s
/// sensitivity axis (F_x, F_y, F_z). Not an orthogonal frame when the fluxgates are tilted.
#[derive(Clone, Copy, Debug)]
pub struct Fluxgates;

impl Frame for Reference {
    const NAME: &'static str = "R0";
}
impl Frame for Body {
    const NAME: &'static str = "Rb";
}
impl Frame for Fluxgates {
    const NAME: &'static str = "F";
}

/// Three components in frame `F`.
#[derive(Clone, Copy)]
pub struct Vector<F: Frame> {
    components: DVec3,
    frame: PhantomData<F>,
}

/// A linear map from components in `From` to components in `To` (column-vector convention:
/// `v_in_to = to_from_from * v_in_from`).
#[derive(Clone, Copy)]
pub struct Transform<To: Frame, From: Frame> {
    matrix: DMat3,
    frames: PhantomData<(To, From)>,
}

impl<F: Frame> Vector<F> {
    /// A vector with components `components` in frame `F`.
    #[must_use]
    pub const fn new(components: DVec3) -> Self {
        Self {
            components,
            frame: PhantomData,
        }
    }

    /// A vector from its three components in frame `F`.
    #[must_use]
    pub const fn from_xyz(x: f64, y: f64, z: f64) -> Self {
        Self::new(DVec3::new(x, y, z))
    }

    /// The components in frame `F`.
    #[must_use]
    pub const fn components(&self) -> DVec3 {
        self.components
    }

    /// Dot product with another vector of the same frame.
    #[must_use]
    pub fn dot(&self, other: Self) -> f64 {
        self.components.dot(other.components)
    }

    /// Euclidean length of the components.
    #[must_use]
    pub fn length(&self) -> f64 {
        self.components.length()
    }

    /// Whether every component is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.components.is_finite()
    }
}

impl<To: Frame, From: Frame> Transform<To, From> {
    /// The map whose matrix (acting on column vectors) is `matrix`.
    #[must_use]
    pub const fn from_matrix(matrix: DMat3) -> Self {
        Self {
            matrix,
            frames: PhantomData,
        }
    }

    /// The map from its matrix written row by row, as the paper writes matrices.
    #[must_use]
    pub fn from_rows(rows: [[f64; 3]; 3]) -> Self {
        Self::from_matrix(DMat3::from_cols_array_2d(&rows).transpose())
    }

    /// The matrix (acting on column vectors).
    #[must_use]
    pub const fn matrix(&self) -> DMat3 {
        self.matrix
    }

    /// Row `i` of the matrix (0, 1 or 2).
    ///
    /// # Panics
    /// If `i > 2`.
    #[must_use]
    pub fn row(&self, i: usize) -> DVec3 {
        self.matrix.row(i)
    }

    /// The inverse map, when the matrix is invertible. Callers check conditioning first.
    #[must_use]
    pub fn inverse(&self) -> Transform<From, To> {
        Transform::from_matrix(self.matrix.inverse())
    }

    /// The transpose, typed as the inverse map: correct only for rotations.
    #[must_use]
    pub fn transpose_as_inverse(&self) -> Transform<From, To> {
        Transform::from_matrix(self.matrix.transpose())
    }
}

impl<To: Frame, From: Frame> Mul<Vector<From>> for Transform<To, From> {
    type Output = Vector<To>;
    fn mul(self, v: Vector<From>) -> Vector<To> {
        Vector::new(self.matrix * v.components)
    }
}

impl<To: Frame, Via: Frame, From: Frame> Mul<Transform<Via, From>> for Transform<To, Via> {
    type Output = Transform<To, From>;
    fn mul(self, rhs: Transform<Via, From>) -> Transform<To, From> {
        Transform::from_matrix(self.matrix * rhs.matrix)
    }
}

impl<F: Frame> Add for Vector<F> {
    type Output = Self;
    fn add(self, rhs: Self) -> Self {
        Self::new(self.components + rhs.components)
    }
}

impl<F: Frame> Sub for Vector<F> {
    type Output = Self;
    fn sub(self, rhs: Self) -> Self {
        Self::new(self.components - rhs.components)
    }
}

impl<F: Frame> Mul<Vector<F>> for f64 {
    type Output = Vector<F>;
    fn mul(self, v: Vector<F>) -> Vector<F> {
        Vector::new(self * v.components)
    }
}

// Manual impls: derives would print the marker and compare it, which adds nothing.
impl<F: Frame> PartialEq for Vector<F> {
    fn eq(&self, other: &Self) -> bool {
        self.components == other.components
    }
}
impl<F: Frame> fmt::Debug for Vector<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?} in {}", self.components, F::NAME)
    }
}
impl<To: Frame, From: Frame> PartialEq for Transform<To, From> {
    fn eq(&self, other: &Self) -> bool {
        self.matrix == other.matrix
    }
}
impl<To: Frame, From: Frame> fmt::Debug for Transform<To, From> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}_from_{} {:?}", To::NAME, From::NAME, self.matrix)
    }
}
