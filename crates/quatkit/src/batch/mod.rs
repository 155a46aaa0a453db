//! Batch kernels over slices: the hot paths behind the Python package, usable from Rust.
//!
//! Quaternions are `[T; 4]` (`[w, x, y, z]`), vectors `[T; 3]`, matrices
//! [`Matrix3<T>`](crate::convert::matrix::Matrix3) (row-major). Outputs are any [`Output`]:
//! a buffer to overwrite (`&mut [O]`, `&mut Vec<O>`, `&mut [O; N]`) or an [`Append`] to a
//! new `Vec`. Every input slice has length 1 (broadcast) or the output's length; anything
//! else is [`Error::LengthMismatch`]. Above [`PARALLEL_THRESHOLD`] elements (a lower threshold
//! for the costlier kernels, such as [`slerp`]) the work is shared by rayon's threads.
//!
//! The hot kernels (compose, normalize, renormalize, apply, apply_inverse, to_matrix, angle,
//! angle_between, chordal_distance, to_rotvec, from_rotvec, slerp, from_matrix) run several elements per
//! instruction where the CPU allows it ([`crate::simd`]); their results are those of the
//! scalar methods (bit for bit for the algebraic ones in `f64`, within the documented ulps for
//! those built on `sin`/`cos`/`atan2`), with the same errors at the same index.
//!
//! Functions that take rotations assume unit quaternions, as [`Rotation`] stores them
//! (use [`normalize`] to check and normalise raw input). Fallible functions report the
//! first failing element as [`Error::AtIndex`]; the output is then partly written.
//!
//! ```
//! use quatkit::batch;
//! let q1 = [[0.0, 0.0, 0.0, 1.0]];             // 180° about z, broadcast
//! let q0 = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]];
//! let mut out = [[0.0; 4]; 2];
//! batch::compose(&q1, &q0, &mut out).unwrap();
//! // or into a new Vec, without zero-filling it first:
//! let mut fresh = Vec::new();
//! batch::compose(&q1, &q0, batch::Append::new(&mut fresh, 2)).unwrap();
//! assert_eq!(fresh, out);
//! assert_eq!(out[1], [0.0, 0.0, 1.0, 0.0]);     // k i = j
//! ```

pub mod algebra;
mod checked;
pub mod groups;
pub mod kernel;
mod output;
mod slots;
mod representations;
pub mod rigid;
pub mod shape;

pub use checked::{all_finite, all_finite_non_negative};
pub use output::{in_runs, run_length, Append, Output, Slots, Uninit, BLOCK, CHUNK, PARALLEL_THRESHOLD};
pub(crate) use output::try_fill_from;
pub use representations::{from_euler, from_gibbs, from_mrp, from_two_vectors, mean, to_euler, to_gibbs, to_mrp};
use kernel::{map1, map3, try_map1, try_map2};
use crate::simd::{angles, interp as lerp, matrix, rotation as lanes};
use crate::simd::run::{run1, run2, run3};

use crate::convert::matrix::Matrix3;
use crate::error::Error;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::Rotation;
use rand::SeedableRng;

#[inline]
fn rot<T: Real>(q: [T; 4]) -> Rotation<T> {
    Rotation::from_quaternion_unchecked(Quaternion::from_array(q))
}

/// `out[i] = q1[i] q0[i]`, the composition of rotations (`q0` first, then `q1`): the
/// Hamilton product renormalised as `Rotation * Rotation` ([`Rotation`]'s `Mul`), so every
/// result is unit to 2 ulp, `| ‖q‖ − 1 | ≤ 2ε`, for unit inputs (as a `Rotation` stores
/// them; use [`normalize`] first for raw data). For the plain product of quaternions, use
/// [`algebra::mul`].
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn compose<T: Real>(q1: &[[T; 4]], q0: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    run2(lanes::Compose, ("q1", q1), ("q0", q0), out)
}

/// `out[i] = q[i] p[i] q[i]*`, vectors rotated by unit quaternions ([`Rotation::apply`]);
/// any finite vector, `[1.7e308; 3]` included.
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`] for the first finite input whose rotated
/// vector has a component beyond the largest float; [`Error::LengthMismatch`].
pub fn apply<T: Real>(q: &[[T; 4]], p: &[[T; 3]], out: impl Output<[T; 3]>) -> Result<(), Error> {
    run2(lanes::Apply, ("rotations", q), ("vectors", p), out)
}

/// `out[i] = q[i]* p[i] q[i]`, vectors rotated by the inverse rotations.
///
/// # Errors
/// As [`apply`].
pub fn apply_inverse<T: Real>(q: &[[T; 4]], p: &[[T; 3]], out: impl Output<[T; 3]>) -> Result<(), Error> {
    run2(lanes::ApplyInverse, ("rotations", q), ("vectors", p), out)
}

/// [`Error::Overflow`] for rotating the vector `p`.
pub(crate) fn overflow_of<T: Real>(what: &'static str, p: [T; 3]) -> Error {
    Error::Overflow { what, value: format!("the vector {} (a rotated component is beyond the largest float)", crate::error::nums(&p)) }
}

/// `out[i] = q[i]*`, the inverse of unit quaternions.
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn inverse<T: Real>(q: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    // a sign flip is memory-bound: the scalar loop (auto-vectorised) is as fast as lanes
    map1(("q", q), out, |q| Quaternion::from_array(q).conj().to_array())
}

/// `out[i] = q[i]/‖q[i]‖`.
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::ZeroQuaternion`] or [`Error::NonFinite`] for the
/// first bad element; [`Error::LengthMismatch`].
pub fn normalize<T: Real>(q: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    run1(lanes::Normalize, ("q", q), out)
}

/// `out[i] = q[i]/‖q[i]‖` as [`normalize`], for quaternions given scalar last (`[x, y, z, w]`,
/// scipy's order) and written scalar first (`[w, x, y, z]`): the reordering costs nothing.
///
/// ```
/// let mut out = [[0.0; 4]];
/// quatkit::batch::normalize_scalar_last(&[[0.0, 0.0, 2.0, 2.0]], &mut out)?; // x, y, z, w
/// let h = 0.5f64.sqrt();
/// assert!(out[0].iter().zip([h, 0.0, 0.0, h]).all(|(a, b)| (a - b).abs() < 1e-15)); // w, x, y, z
/// # Ok::<(), quatkit::Error>(())
/// ```
///
/// # Errors
/// As [`normalize`].
pub fn normalize_scalar_last<T: Real>(q: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    run1(lanes::NormalizeScalarLast, ("q", q), out)
}

/// `out[i]` = the canonical form of `q[i]` (`w ≥ 0`, see [`Rotation::canonical`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn canonical<T: Real>(q: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map1(("q", q), out, |q| rot(q).canonical().to_array())
}

/// `out[i] = q[i]/‖q[i]‖` without checks ([`Rotation::renormalize`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn renormalize<T: Real>(q: &[[T; 4]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    run1(lanes::Renormalize, ("q", q), out)
}

/// `out[i] = R(q[i])` ([`Rotation::to_matrix`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn to_matrix<T: Real>(q: &[[T; 4]], out: impl Output<Matrix3<T>>) -> Result<(), Error> {
    run1(lanes::ToMatrix, ("q", q), out)
}

/// `out[i]` = the quaternion of the rotation matrix `m[i]`, checked as
/// [`Rotation::from_matrix`].
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::NotARotation`] / [`Error::NonFinite`];
/// [`Error::LengthMismatch`].
pub fn from_matrix<T: Real>(m: &[Matrix3<T>], out: impl Output<[T; 4]>) -> Result<(), Error> {
    run1(matrix::FromMatrix, ("matrices", m), out)
}

/// `out[i]` = the nearest rotation to `m[i]` ([`Rotation::from_matrix_orthogonalized`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::NonFinite`] / [`Error::NotUnique`];
/// [`Error::LengthMismatch`].
pub fn from_matrix_orthogonalized<T: Real>(m: &[Matrix3<T>], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map1(("matrices", m), out, |m| Ok(Rotation::from_matrix_orthogonalized(m)?.to_array()))
}

/// `out[i] = Exp(v[i])` ([`Rotation::from_rotvec`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::NonFinite`]; [`Error::LengthMismatch`].
pub fn from_rotvec<T: Real>(v: &[[T; 3]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    run1(angles::FromRotvec, ("rotvecs", v), out)
}

/// `out[i] = Log(q[i])`, rotation vectors with norm ≤ π ([`Rotation::to_rotvec`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn to_rotvec<T: Real>(q: &[[T; 4]], out: impl Output<[T; 3]>) -> Result<(), Error> {
    run1(angles::ToRotvec, ("q", q), out)
}

/// `out[i]` = the rotation by `angle[i]` about `axis[i]` ([`Rotation::from_axis_angle`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::ZeroAxis`] / [`Error::NonFinite`];
/// [`Error::LengthMismatch`].
pub fn from_axis_angle<T: Real>(axis: &[[T; 3]], angle: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map2(("axes", axis), ("angles", angle), out, |k, a| Ok(Rotation::from_axis_angle(k, a)?.to_array()))
}

/// `axes[i], angles[i]` = the unit axis and the angle in `[0, π]` of `q[i]`
/// ([`Rotation::to_axis_angle`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn to_axis_angle<T: Real>(q: &[[T; 4]], axes: impl Output<[T; 3]>, angles: impl Output<T>) -> Result<(), Error> {
    map1(("q", q), axes, |q| rot(q).to_axis_angle().0)?;
    run1(angles::Angle, ("q", q), angles) // the same angle, without the axis
}

/// `out[i]` = the rotation angle of `q[i]` in `[0, π]` ([`Rotation::angle`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn angle<T: Real>(q: &[[T; 4]], out: impl Output<T>) -> Result<(), Error> {
    run1(angles::Angle, ("q", q), out)
}

/// `out[i]` = the geodesic angle between `q0[i]` and `q1[i]` ([`Rotation::angle_to`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn angle_between<T: Real>(q0: &[[T; 4]], q1: &[[T; 4]], out: impl Output<T>) -> Result<(), Error> {
    run2(angles::AngleBetween, ("q0", q0), ("q1", q1), out)
}

/// `out[i]` = the chordal distance between `q0[i]` and `q1[i]` ([`Rotation::chordal_distance`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn chordal_distance<T: Real>(q0: &[[T; 4]], q1: &[[T; 4]], out: impl Output<T>) -> Result<(), Error> {
    run2(angles::Chordal, ("q0", q0), ("q1", q1), out)
}

/// `out[i] = Slerp(q0[i], q1[i], h[i])` on the shortest path ([`Rotation::slerp`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn slerp<T: Real>(q0: &[[T; 4]], q1: &[[T; 4]], h: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
    run3(lerp::Slerp, ("q0", q0), ("q1", q1), ("h", h), out)
}

/// `out[i] = Nlerp(q0[i], q1[i], h[i])` on the shortest path ([`Rotation::nlerp`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn nlerp<T: Real>(q0: &[[T; 4]], q1: &[[T; 4]], h: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
    map3(("q0", q0), ("q1", q1), ("h", h), out, |a, b, h| rot(a).nlerp(rot(b), h).to_array())
}

/// Fills `out` with uniformly random rotations, reproducibly from `seed`: element `i` is
/// draw `i mod 4096` of stream `i / 4096` of a PCG-64 generator seeded by `(seed, stream)`,
/// so the result does not depend on the number of threads or on how the work is split (a
/// run of work that starts inside a stream replays its first draws). Shoemake's method in
/// SIMD lanes (`src/random.rs`: three uniforms per rotation, [`Real::uniforms3`]), not
/// [`Rotation::random`]'s normals; bit for bit the same on one instruction set, within a few
/// ulp of the scalar level's (libm's sines) on another.
///
/// # Errors
/// [`Error::OutOfMemory`] if `out` is an [`Append`] whose buffer cannot be allocated.
pub fn random<T: Real>(out: impl Output<[T; 4]>, seed: u64) -> Result<(), Error> {
    // The uniforms are drawn in order; Shoemake's map runs in lanes on every block (short
    // ones too, padded), so that the values do not depend on how the batch is cut; the
    // scalar level runs the scalar map.
    const CHUNK: usize = 256;
    let isa = crate::simd::Isa::current();
    random_streams(out, seed, |rng, block| {
        for chunk in block.chunks_mut(CHUNK) {
            let mut u = [[T::zero(); 3]; CHUNK];
            let u = &mut u[..chunk.len()];
            u.iter_mut().for_each(|x| *x = T::uniforms3(rng));
            match isa {
                // every lane of Shoemake's kernel is valid: no error to report
                Some(isa) => crate::simd::run::lanes1(isa, &crate::simd::random::Shoemake, u, chunk).unwrap_or(()),
                None => chunk.iter_mut().zip(u.iter()).for_each(|(o, &x)| *o = Rotation::<T>::from_uniforms(x).to_array()),
            }
        }
    })
}

/// Fills `out` with draws, element `i` being draw `i mod 4096` of stream `i / 4096` of a
/// PCG-64 generator seeded by `(seed, stream)` (see [`random`]). `draws(rng, out)` writes
/// `out.len()` consecutive draws (the loop lives in the caller's function, so that the
/// generator stays in registers across the draws); a run of work that starts inside a stream
/// replays its first draws into a scratch block.
pub(crate) fn random_streams<O: Send + Copy + Default>(
    out: impl Output<O>,
    seed: u64,
    draws: impl Fn(&mut rand_pcg::Pcg64Mcg, &mut [O]) + Sync + Send,
) -> Result<(), Error> {
    const STREAM: usize = 4096;
    type Pcg = rand_pcg::Pcg64Mcg;
    let stream = |s: usize| Pcg::seed_from_u64(seed ^ (s as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    // state: the generator and the index of the element it draws next (none yet: usize::MAX)
    out.write_blocks_with_from(
        output::PARALLEL_THRESHOLD,
        || (stream(0), usize::MAX),
        |(rng, next), start, block| {
            // the block in pieces that each lie inside one stream
            let mut done = 0;
            while done < block.len() {
                let i = start + done;
                let len = (STREAM - i % STREAM).min(block.len() - done);
                if i != *next || i % STREAM == 0 {
                    *rng = stream(i / STREAM);
                    let mut scratch = [O::default(); output::BLOCK];
                    let mut skip = i % STREAM;
                    while skip > 0 {
                        let k = skip.min(output::BLOCK);
                        draws(rng, &mut scratch[..k]);
                        skip -= k;
                    }
                }
                draws(rng, &mut block[done..done + len]);
                done += len;
                *next = start + done;
            }
        },
    )
}
