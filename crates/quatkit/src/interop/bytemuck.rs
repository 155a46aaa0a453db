//! `bytemuck` feature: zero-copy casts between quatkit's types and plain floats.
//!
//! * [`Quaternion<T>`] is `#[repr(C)]`, four `T`s and nothing else, and any four floats are
//!   a quaternion: it is [`Pod`] and [`Zeroable`], so `&[Quaternion<f64>]`, `&[[f64; 4]]` and
//!   `&[f64]` cast into each other both ways ([`bytemuck::cast_slice`],
//!   [`cast_slice_mut`](::bytemuck::cast_slice_mut)).
//! * [`DualQuaternion<T>`] is `#[repr(C)]`, two `Quaternion<T>`s (`[q_r, q_d]`, eight `T`s),
//!   and has no invariant (plain algebra): [`Pod`] and [`Zeroable`] as well, so a
//!   `&[[f64; 8]]` of `[q_r, q_d]` records is a `&[DualQuaternion<f64>]` without a copy.
//! * [`Rotation<T>`] is `#[repr(transparent)]` over a `Quaternion<T>` but has an invariant —
//!   it is unit — so it is **never** `Pod`, `Zeroable` or `AnyBitPattern` (all-zero bytes, or
//!   four arbitrary floats, are not a rotation). It is [`NoUninit`] only: a `&[Rotation<T>]`
//!   casts one way, to `&[[T; 4]]`, `&[Quaternion<T>]` or `&[T]`, to be read. The way back
//!   goes through a constructor: [`Rotation::from_quaternion`] (checked) or
//!   [`Rotation::from_quaternion_unchecked`] (for data known to be unit).
//! * [`RigidTransform<T>`] is `#[repr(C)]`, a `Rotation<T>` then `[T; 3]` (seven `T`s: the
//!   `[w, x, y, z, t_x, t_y, t_z]` of [`RigidTransform::to_array`]). Its rotation is unit, so
//!   it is [`NoUninit`] only, as `Rotation`: `&[RigidTransform<T>]` casts to `&[[T; 7]]` or
//!   `&[T]`; the way back is [`RigidTransform::from_array`] (checked) or
//!   [`RigidTransform::from_array_unchecked`].
//!
//! ```
//! use quatkit::{Quaternion, Rotation};
//! let rotations = [Rotation::<f64>::identity(), Rotation::from_rotvec([0.0, 0.0, 1.0])?];
//! let raw: &[[f64; 4]] = bytemuck::cast_slice(&rotations);
//! assert_eq!(raw[1], rotations[1].to_array());
//!
//! let mut flat = [0.0f64; 8];
//! let qs: &mut [Quaternion<f64>] = bytemuck::cast_slice_mut(&mut flat);
//! qs[1] = Quaternion::k();
//! assert_eq!(flat[7], 1.0); // scalar first: [w, x, y, z]
//!
//! let poses = [quatkit::RigidTransform::from_translation([1.0, 2.0, 3.0])?];
//! let records: &[[f64; 7]] = bytemuck::cast_slice(&poses);
//! assert_eq!(records[0], [1.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0]);
//! let dqs: &[quatkit::DualQuaternion<f64>] = bytemuck::cast_slice(&flat);
//! assert_eq!(dqs[0].dual, Quaternion::k());
//! # Ok::<(), quatkit::Error>(())
//! ```
//!
//! Floats cannot be cast into rotations:
//! ```compile_fail,E0277
//! let raw = [[1.0f64, 0.0, 0.0, 0.0]];
//! let r: &[quatkit::Rotation<f64>] = bytemuck::cast_slice(&raw);
//! ```
//! and a rotation has no zero value:
//! ```compile_fail,E0277
//! let r: quatkit::Rotation<f64> = bytemuck::Zeroable::zeroed();
//! ```
//! nor can floats be cast into rigid transforms:
//! ```compile_fail,E0277
//! let raw = [[1.0f64, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]];
//! let t: &[quatkit::RigidTransform<f64>] = bytemuck::cast_slice(&raw);
//! ```

// The one module of the crate with `unsafe`: the marker-trait impls bytemuck requires.
#![allow(unsafe_code)]

use crate::{DualQuaternion, Quaternion, RigidTransform, Rotation};
use ::bytemuck::{NoUninit, Pod, Zeroable};

// SAFETY: `Quaternion<T>` is `#[repr(C)]` with exactly four fields, all of type `T`. A
// `T: Pod` has a size that is a multiple of its alignment (as every Rust type), so the fields
// sit back to back with no padding, and the struct is `Copy + 'static` when `T` is. All-zero
// bytes are four zero `T`s (valid for a `Pod` `T`): the zero quaternion, a valid value (the
// type has no invariant).
unsafe impl<T: Pod> Zeroable for Quaternion<T> {}
// SAFETY: as above, and every bit pattern of four `T: Pod` is a valid `Quaternion<T>`.
unsafe impl<T: Pod> Pod for Quaternion<T> {}

// SAFETY: `Rotation<T>` is `#[repr(transparent)]` over its one field, a `Quaternion<T>`,
// which has no padding (above) and is `Copy + 'static`: its bytes are always initialised, so
// reading a rotation as bytes (or as floats) is sound. Nothing here lets bytes become a
// `Rotation` (no `Pod`, `Zeroable`, `AnyBitPattern` or `CheckedBitPattern`).
unsafe impl<T: Pod> NoUninit for Rotation<T> {}

// SAFETY: `DualQuaternion<T>` is `#[repr(C)]` with exactly two fields, both
// `Quaternion<T>` (no padding, above; same size and alignment), so it is eight `T`s back to
// back with no padding, `Copy + 'static` when `T` is. Any eight `T: Pod` (all zero included)
// are a valid value: the type has no invariant.
unsafe impl<T: Pod> Zeroable for DualQuaternion<T> {}
// SAFETY: as above.
unsafe impl<T: Pod> Pod for DualQuaternion<T> {}

// SAFETY: `RigidTransform<T>` is `#[repr(C)]` with two fields, a `Rotation<T>` (four `T`s,
// no padding, above) and a `[T; 3]`; both have the alignment of `T` and sizes that are
// multiples of it, so there is no padding between or after them and every byte is
// initialised. Reading is all this allows: no `Pod`/`Zeroable`/`AnyBitPattern`, since the
// rotation must be unit.
unsafe impl<T: Pod> NoUninit for RigidTransform<T> {}
