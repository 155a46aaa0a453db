//! `nalgebra` feature: conversions to and from nalgebra's quaternions, rotation matrices and
//! isometries, for `f32` and `f64`.
//!
//! | from | to | how |
//! |---|---|---|
//! | [`Quaternion<T>`] | `nalgebra::Quaternion<T>` | `From`, both ways |
//! | [`Rotation<T>`] | [`UnitQuaternion<T>`](::nalgebra::UnitQuaternion) | `From` |
//! | `UnitQuaternion<T>` | [`Rotation<T>`] | `TryFrom`: [`Rotation::from_quaternion`] (`Unit::new_unchecked` takes anything: normalised; zero or NaN/∞ is an error) |
//! | [`Rotation<T>`] | [`Rotation3<T>`](::nalgebra::Rotation3), [`Matrix3<T>`](::nalgebra::Matrix3) | `From`: [`Rotation::to_matrix`] |
//! | `Rotation3<T>`, `Matrix3<T>` | [`Rotation<T>`] | `TryFrom`: [`Rotation::from_matrix`] (checked) |
//! | [`RigidTransform<T>`] | [`Isometry3<T>`](::nalgebra::Isometry3) | `From`: the rotation's unit quaternion and the translation |
//! | `Isometry3<T>` | [`RigidTransform<T>`] | `TryFrom`: the `UnitQuaternion` as above (normalised; zero or NaN/∞ is an error), the translation through [`RigidTransform::from_components`] (NaN/∞ is an error) |
//! | [`RigidTransform<T>`] | [`Matrix4<T>`](::nalgebra::Matrix4) | `From`: [`RigidTransform::as_matrix`] |
//! | `Matrix4<T>` | [`RigidTransform<T>`] | `TryFrom`: [`RigidTransform::from_matrix`] (a matrix that scales, shears, mirrors or projects is an error) |
//!
//! **Layouts.** nalgebra stores a quaternion's `coords` scalar last, `[i, j, k, w]` (its
//! `Quaternion::new(w, i, j, k)` takes the scalar first), and matrices by column; quatkit
//! stores `[w, x, y, z]` and row-major `m[row][col]`. Components are mapped by name
//! (`w` to `w`, `x` to `i`) and matrix entries by `(row, col)`, so both act the same on every
//! vector (nalgebra's rotations are active too).
//!
//! ```
//! use nalgebra::{Rotation3, UnitQuaternion, Vector3};
//! use quatkit::Rotation;
//! let r = Rotation::from_rotvec([0.3, -1.1, 0.4])?;
//! let (q, m) = (UnitQuaternion::from(r), Rotation3::from(r));
//! let p = Vector3::new(0.5, 2.0, -1.0);
//! let ours = Vector3::from(r.apply([0.5, 2.0, -1.0]));
//! assert!((q * p - ours).norm() < 1e-15 && (m * p - ours).norm() < 1e-15);
//! assert_eq!(Rotation::try_from(q)?, r);
//! # Ok::<(), quatkit::Error>(())
//! ```
//!
//! Rigid transforms: an `Isometry3` is the same pair (rotation, then translation), so the
//! conversion keeps every number; a homogeneous `Matrix4` is checked.
//! ```
//! use nalgebra::{Isometry3, Matrix4, Point3, Vector3};
//! use quatkit::{RigidTransform, Rotation};
//! let t = RigidTransform::from_components([1.0, -2.0, 0.5], Rotation::from_rotvec([0.3, -1.1, 0.4])?)?;
//! let iso = Isometry3::from(t);
//! let p = [0.5, 2.0, -1.0];
//! assert!((iso * Point3::from(p) - Point3::from(t.apply(p))).norm() < 1e-15);
//! assert_eq!(RigidTransform::try_from(iso)?, t);
//! assert!(RigidTransform::try_from(Matrix4::new_scaling(2.0)).is_err());
//! assert_eq!(RigidTransform::try_from(Matrix4::new_translation(&Vector3::new(1.0, 2.0, 3.0)))?.translation(), [1.0, 2.0, 3.0]);
//! # Ok::<(), quatkit::Error>(())
//! ```

use crate::error::Error;
use crate::real::Real;
use crate::{Matrix3, Quaternion, RigidTransform, Rotation};
use ::nalgebra as na;

/// The row-major array of a nalgebra matrix.
fn rows<T: Real + na::Scalar>(m: &na::Matrix3<T>) -> Matrix3<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| m[(i, j)]))
}

impl<T: Real + na::Scalar> From<Quaternion<T>> for na::Quaternion<T> {
    fn from(q: Quaternion<T>) -> Self {
        na::Quaternion::new(q.w, q.x, q.y, q.z)
    }
}

impl<T: Real + na::Scalar> From<na::Quaternion<T>> for Quaternion<T> {
    fn from(q: na::Quaternion<T>) -> Self {
        let c = q.coords; // [i, j, k, w]: its x, y, z, w
        Quaternion::new(c.w, c.x, c.y, c.z)
    }
}

impl<T: Real + na::Scalar> From<Rotation<T>> for na::UnitQuaternion<T> {
    fn from(r: Rotation<T>) -> Self {
        na::Unit::new_unchecked(r.quaternion().into())
    }
}

impl<T: Real + na::Scalar> TryFrom<na::UnitQuaternion<T>> for Rotation<T> {
    type Error = Error;
    /// # Errors
    /// As [`Rotation::from_quaternion`].
    fn try_from(q: na::UnitQuaternion<T>) -> Result<Self, Error> {
        Rotation::from_quaternion(q.into_inner().into())
    }
}

impl<T: Real + na::Scalar> From<Rotation<T>> for na::Matrix3<T> {
    fn from(r: Rotation<T>) -> Self {
        let m = r.to_matrix();
        na::Matrix3::from_fn(|i, j| m[i][j])
    }
}

impl<T: Real + na::Scalar> TryFrom<na::Matrix3<T>> for Rotation<T> {
    type Error = Error;
    /// # Errors
    /// As [`Rotation::from_matrix`].
    fn try_from(m: na::Matrix3<T>) -> Result<Self, Error> {
        Rotation::from_matrix(rows(&m))
    }
}

impl<T: Real + na::Scalar> From<Rotation<T>> for na::Rotation3<T> {
    fn from(r: Rotation<T>) -> Self {
        na::Rotation3::from_matrix_unchecked(r.into())
    }
}

impl<T: Real + na::Scalar> TryFrom<na::Rotation3<T>> for Rotation<T> {
    type Error = Error;
    /// # Errors
    /// As [`Rotation::from_matrix`]: a `Rotation3` made by `from_matrix_unchecked` may be
    /// any matrix.
    fn try_from(m: na::Rotation3<T>) -> Result<Self, Error> {
        Rotation::from_matrix(rows(m.matrix()))
    }
}

impl<T: Real + na::Scalar> From<RigidTransform<T>> for na::Isometry3<T> {
    fn from(t: RigidTransform<T>) -> Self {
        let [x, y, z] = t.translation();
        na::Isometry3 { rotation: t.rotation().into(), translation: na::Translation3::new(x, y, z) }
    }
}

impl<T: Real + na::Scalar> TryFrom<na::Isometry3<T>> for RigidTransform<T> {
    type Error = Error;
    /// # Errors
    /// As [`Rotation::from_quaternion`] for the rotation (an `Isometry3` built with
    /// `Unit::new_unchecked` may hold any quaternion) and [`RigidTransform::from_components`]
    /// for the translation (NaN or ∞).
    fn try_from(iso: na::Isometry3<T>) -> Result<Self, Error> {
        let v = iso.translation.vector;
        RigidTransform::from_components([v.x, v.y, v.z], Rotation::try_from(iso.rotation)?)
    }
}

impl<T: Real + na::Scalar> From<RigidTransform<T>> for na::Matrix4<T> {
    fn from(t: RigidTransform<T>) -> Self {
        let m = t.as_matrix();
        na::Matrix4::from_fn(|i, j| m[i][j])
    }
}

impl<T: Real + na::Scalar> TryFrom<na::Matrix4<T>> for RigidTransform<T> {
    type Error = Error;
    /// # Errors
    /// As [`RigidTransform::from_matrix`]: the upper-left block must be a rotation and the
    /// last row `[0, 0, 0, 1]`.
    fn try_from(m: na::Matrix4<T>) -> Result<Self, Error> {
        RigidTransform::from_matrix(core::array::from_fn(|i| core::array::from_fn(|j| m[(i, j)])))
    }
}
