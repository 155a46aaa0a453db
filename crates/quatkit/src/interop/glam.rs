//! `glam` feature: conversions to and from glam's quaternions, 3×3 matrices and affine
//! transforms, `f64` ([`DQuat`], [`DMat3`], [`DAffine3`]) and `f32` ([`Quat`], [`Mat3`],
//! [`Affine3A`]).
//!
//! | from | to | how |
//! |---|---|---|
//! | [`Quaternion`] | `DQuat`/`Quat` | `From`, both ways |
//! | [`Rotation`] | `DQuat`/`Quat` | `From` |
//! | `DQuat`/`Quat` | [`Rotation`] | `TryFrom`: [`Rotation::from_quaternion`] (a glam quaternion need not be unit: normalised; zero or NaN/∞ is an error) |
//! | [`Rotation`] | `DMat3`/`Mat3` | `From`: [`Rotation::to_matrix`] |
//! | `DMat3`/`Mat3` | [`Rotation`] | `TryFrom`: [`Rotation::from_matrix`] (checked) |
//! | [`RigidTransform`] | `DAffine3`/`Affine3A` | `From`: `matrix3` = [`Rotation::to_matrix`], `translation` = `t` |
//! | `DAffine3`/`Affine3A` | [`RigidTransform`] | `TryFrom`: `matrix3` through [`Rotation::from_matrix`] (an affine map that scales, shears or mirrors is [`Error::NotARotation`], never a rigid transform), `translation` through [`RigidTransform::from_components`] (NaN/∞ is [`Error::NonFinite`]) |
//!
//! **Layouts.** glam stores quaternions scalar last (`x, y, z, w`) and matrices by column;
//! quatkit stores `[w, x, y, z]` and row-major `m[row][col]`. Components are mapped by name
//! (`w` to `w`) and matrices transposed in storage, so both act the same on every vector
//! (glam's rotations are active too, `q * v = q v q*`).
//!
//! ```
//! use glam::{DMat3, DQuat, DVec3};
//! use quatkit::Rotation;
//! let r = Rotation::from_rotvec([0.3, -1.1, 0.4])?;
//! let (q, m) = (DQuat::from(r), DMat3::from(r));
//! let p = [0.5, 2.0, -1.0];
//! for v in [q * DVec3::from(p), m * DVec3::from(p)] {
//!     assert!((v - DVec3::from(r.apply(p))).length() < 1e-15);
//! }
//! assert_eq!(Rotation::try_from(q)?, r);
//! assert!(Rotation::try_from(DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0))).is_err()); // a mirror
//! # Ok::<(), quatkit::Error>(())
//! ```
//!
//! A rigid transform and its `DAffine3` move every point alike; an affine map that is not a
//! rigid motion is refused:
//! ```
//! use glam::{DAffine3, DVec3};
//! use quatkit::{Error, RigidTransform, Rotation};
//! let t = RigidTransform::from_components([1.0, -2.0, 0.5], Rotation::from_rotvec([0.3, -1.1, 0.4])?)?;
//! let a = DAffine3::from(t);
//! let p = [0.5, 2.0, -1.0];
//! assert!((a.transform_point3(DVec3::from(p)) - DVec3::from(t.apply(p))).length() < 1e-15);
//! assert!(RigidTransform::try_from(a)?.approx_eq(t, 1e-15, 1e-15));
//! let scaled = DAffine3::from_scale(DVec3::splat(2.0));
//! assert!(matches!(RigidTransform::try_from(scaled), Err(Error::NotARotation { .. })));
//! # Ok::<(), quatkit::Error>(())
//! ```

use crate::error::Error;
use crate::{Quaternion, RigidTransform, Rotation};
use ::glam::{Affine3A, DAffine3, DMat3, DQuat, DVec3, Mat3, Quat, Vec3};

/// The conversions for one scalar type `$t` and its glam quaternion and matrix types.
macro_rules! glam_conversions {
    ($t:ty, $quat:ident, $mat:ident) => {
        impl From<Quaternion<$t>> for $quat {
            fn from(q: Quaternion<$t>) -> Self {
                $quat::from_xyzw(q.x, q.y, q.z, q.w)
            }
        }

        impl From<$quat> for Quaternion<$t> {
            fn from(q: $quat) -> Self {
                Quaternion::new(q.w, q.x, q.y, q.z)
            }
        }

        impl From<Rotation<$t>> for $quat {
            fn from(r: Rotation<$t>) -> Self {
                r.quaternion().into()
            }
        }

        impl TryFrom<$quat> for Rotation<$t> {
            type Error = Error;
            /// # Errors
            /// As [`Rotation::from_quaternion`].
            fn try_from(q: $quat) -> Result<Self, Error> {
                Rotation::from_quaternion(q.into())
            }
        }

        impl From<Rotation<$t>> for $mat {
            /// The rows of [`Rotation::to_matrix`] loaded as glam's columns, then transposed.
            fn from(r: Rotation<$t>) -> Self {
                $mat::from_cols_array_2d(&r.to_matrix()).transpose()
            }
        }

        impl TryFrom<$mat> for Rotation<$t> {
            type Error = Error;
            /// # Errors
            /// As [`Rotation::from_matrix`].
            fn try_from(m: $mat) -> Result<Self, Error> {
                Rotation::from_matrix(m.transpose().to_cols_array_2d())
            }
        }
    };
}

glam_conversions!(f64, DQuat, DMat3);
glam_conversions!(f32, Quat, Mat3);

/// The rigid-transform conversions for one scalar type `$t`: glam's affine type, its 3×3
/// matrix and vector types (the affine type's own fields convert from and into those).
macro_rules! glam_affine_conversions {
    ($t:ty, $affine:ident, $mat:ident, $vec:ident) => {
        impl From<RigidTransform<$t>> for $affine {
            /// `matrix3` is the rotation's matrix ([`Rotation::to_matrix`]), `translation` is `t`.
            fn from(t: RigidTransform<$t>) -> Self {
                $affine::from_mat3_translation($mat::from(t.rotation()), $vec::from(t.translation()))
            }
        }

        impl TryFrom<$affine> for RigidTransform<$t> {
            type Error = Error;
            /// # Errors
            /// [`Error::NotARotation`] when `matrix3` is not a rotation matrix (the map scales,
            /// shears or mirrors), as [`Rotation::from_matrix`] checks it; [`Error::NonFinite`]
            /// for NaN or ∞ anywhere.
            fn try_from(a: $affine) -> Result<Self, Error> {
                let rotation = Rotation::try_from($mat::from(a.matrix3))?;
                RigidTransform::from_components($vec::from(a.translation).to_array(), rotation)
            }
        }
    };
}

glam_affine_conversions!(f64, DAffine3, DMat3, DVec3);
glam_affine_conversions!(f32, Affine3A, Mat3, Vec3);
