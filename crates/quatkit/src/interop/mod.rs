//! Interoperation with the Rust ecosystem, one optional Cargo feature (and one file) each.
//!
//! | feature (module) | what it adds |
//! |---|---|
//! | [`serde`] | `Serialize`/`Deserialize` for [`Quaternion`](crate::Quaternion), [`Rotation`](crate::Rotation) (validated: never a non-unit rotation), Euler angles and sequences, Davenport axes, [`RigidTransform`](crate::RigidTransform) (its rotation validated), [`DualQuaternion`](crate::DualQuaternion) and [`TransformSlerp`](crate::rigid::TransformSlerp) (as its keyframes), the trajectory types ([`Slerp`](crate::trajectory::Slerp), [`Squad`](crate::trajectory::Squad), [`RotationSpline`](crate::trajectory::RotationSpline), [`Boundary`](crate::trajectory::Boundary), [`Motion`](crate::trajectory::Motion), [`Frame`](crate::trajectory::Frame), [`Order`](crate::trajectory::Order)); `Serialize` for [`Error`](crate::Error) |
//! | [`mint`] | `From`/`Into` `mint::Quaternion`, `TryFrom` and `From` for `mint::ColumnMatrix3`/`RowMatrix3`, `Rotation * mint::Vector3` |
//! | [`bytemuck`] | `Pod`/`Zeroable` for `Quaternion<T>` and `DualQuaternion<T>` (`#[repr(C)]`, no invariant); `NoUninit` only for `Rotation<T>` (`#[repr(transparent)]`) and `RigidTransform<T>` (`#[repr(C)]`, a unit rotation inside), which cast one way |
//! | [`approx`] | `AbsDiffEq`/`RelativeEq`/`UlpsEq` for `Quaternion` (componentwise), `Rotation` (`q ≡ −q`), `RigidTransform` (rotation up to sign, translation componentwise) and `DualQuaternion` (as motions: `q̂ ≡ −q̂`) |
//! | [`glam`] | `DQuat`/`Quat`, `DMat3`/`Mat3` and, for rigid transforms, `DAffine3`/`Affine3A` conversions |
//! | [`nalgebra`] | `Quaternion`, `UnitQuaternion`, `Rotation3` and `Matrix3` conversions; `Isometry3` and `Matrix4` for rigid transforms |
//!
//! ## One rule for every conversion
//! * **Out of quatkit** (`Rotation` or `Quaternion` → another crate's type) is `From`: it
//!   cannot fail.
//! * **Into a `Quaternion`** (plain algebra, no invariant) is `From` as well.
//! * **Into a `Rotation`** is `TryFrom`, through the checked constructors: a quaternion is
//!   normalised by [`Rotation::from_quaternion`](crate::Rotation::from_quaternion) (an error
//!   for zero or NaN/∞), a matrix is checked by
//!   [`Rotation::from_matrix`](crate::Rotation::from_matrix) (an error for one that is not a
//!   rotation). Other crates' quaternion and matrix types carry no unit or orthogonality
//!   guarantee that quatkit could rely on (glam's `DQuat` is any four numbers; nalgebra's
//!   `Unit::new_unchecked` takes whatever it is given), so a `Rotation` never comes out of a
//!   conversion non-unit.
//! * **Into a `RigidTransform`** is `TryFrom` too: the rotation part as above, the
//!   translation checked finite ([`RigidTransform::from_components`](crate::RigidTransform::from_components)).
//!   An affine map or homogeneous matrix that scales, shears, mirrors or projects is an
//!   error ([`Error::NotARotation`](crate::Error::NotARotation), or
//!   [`Error::InvalidArgument`](crate::Error::InvalidArgument) for a last row other than
//!   `[0, 0, 0, 1]`), never a rigid transform. Out of a `RigidTransform` is `From`.
//!
//! **Scalar order.** quatkit stores `[w, x, y, z]` (scalar first); glam and nalgebra store
//! `[x, y, z, w]` (scalar last), mint names the fields (`s`, `v`). The conversions map the
//! components by name, never by position: a `Rotation` and its converted form rotate every
//! vector the same way and have the same matrix (tested in `tests/interop_*.rs`).

#[cfg(feature = "approx")]
pub mod approx;
#[cfg(feature = "bytemuck")]
pub mod bytemuck;
#[cfg(feature = "glam")]
pub mod glam;
#[cfg(feature = "mint")]
pub mod mint;
#[cfg(feature = "nalgebra")]
pub mod nalgebra;
#[cfg(feature = "serde")]
pub mod serde;
