//! Batch forms of the representations: Euler angles, modified Rodrigues
//! parameters, Gibbs vectors, shortest arcs, and the mean of groups of rotations.
//! Conventions and errors as in the [parent module](super).

use super::kernel::{map1, try_map1, try_map2, try_map_index};
use crate::convert::euler::EulerSequence;
use crate::estimate::mean::MeanAccumulator;
use crate::simd::euler::{FromEuler, ToEuler};
use super::output::Output;
use crate::error::Error;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::Rotation;
use std::sync::atomic::AtomicUsize;

#[inline]
fn rot<T: Real>(q: [T; 4]) -> Rotation<T> {
    Rotation::from_quaternion_unchecked(Quaternion::from_array(q))
}

/// `out[i]` = the rotation of the Euler angles `angles[i·n .. (i+1)·n]` about the `n = seq.len()`
/// axes of `seq` ([`Rotation::from_euler_seq`]); `angles.len()` must be `n · out.len()`.
///
/// # Errors
/// [`Error::LengthMismatch`]; [`Error::AtIndex`] around [`Error::NonFinite`].
pub fn from_euler<T: Real>(seq: EulerSequence, angles: &[T], out: impl Output<[T; 4]>) -> Result<(), Error> {
    let n = seq.len();
    if angles.len() != n * out.len() {
        return Err(Error::LengthMismatch { what: "Euler angles", expected: n * out.len(), found: angles.len() });
    }
    // the angles checked once, by a branch-free pass (the element searched for only on
    // failure, its error the scalar method's), then no `Result` per element
    if !super::all_finite(angles) {
        let e = angles.iter().position(|a| !a.is_finite()).unwrap_or(0) / n.max(1);
        if let Err(err) = Rotation::from_euler_seq(seq, &angles[e * n..(e + 1) * n]) {
            return Err(err.at(e));
        }
    }
    if n == 3 {
        // the lane kernel (the scalar method where the CPU has no SIMD level)
        let (rows, _) = angles.as_chunks::<3>();
        return crate::simd::run::run1(FromEuler { seq }, ("angles", rows), out);
    }
    out.write_each(|i| Rotation::from_checked_euler(seq, &angles[i * n..(i + 1) * n]).to_array())
}

/// `out[i]` = the Euler angles of `q[i]` for the 3-axis `seq` ([`Rotation::to_euler_seq`]).
/// Returns how many elements were at an exact gimbal lock (their third angle set to 0).
///
/// # Errors
/// [`Error::InvalidArgument`] if `seq` has fewer than 3 axes; [`Error::LengthMismatch`].
pub fn to_euler<T: Real>(seq: EulerSequence, q: &[[T; 4]], out: impl Output<[T; 3]>) -> Result<usize, Error> {
    // to_euler_seq fails only for a sequence without 3 axes: check that once, here.
    Rotation::<T>::identity().to_euler_seq(seq)?;
    let locks = AtomicUsize::new(0);
    // every lock goes through the kernel's scalar method, which counts it
    crate::simd::run::run1(ToEuler::new(seq, &locks), ("q", q), out)?;
    Ok(locks.into_inner())
}

/// `out[i]` = the modified Rodrigues parameters of `q[i]`, `|p| ≤ 1` ([`Rotation::to_mrp`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn to_mrp<T: Real>(q: &[[T; 4]], out: impl Output<[T; 3]>) -> Result<(), Error> {
    map1(("q", q), out, |q| rot(q).to_mrp())
}

/// `out[i]` = the rotation of the modified Rodrigues parameters `p[i]` ([`Rotation::from_mrp`]).
///
/// # Errors
/// [`Error::LengthMismatch`]; [`Error::AtIndex`] around [`Error::NonFinite`].
pub fn from_mrp<T: Real>(p: &[[T; 3]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map1(("mrp", p), out, |p| Ok(Rotation::from_mrp(p)?.to_array()))
}

/// `out[i]` = the Gibbs vector of `q[i]` ([`Rotation::to_gibbs`]).
///
/// # Errors
/// [`Error::LengthMismatch`]; [`Error::AtIndex`] around [`Error::InvalidArgument`] for a
/// 180° rotation.
pub fn to_gibbs<T: Real>(q: &[[T; 4]], out: impl Output<[T; 3]>) -> Result<(), Error> {
    try_map1(("q", q), out, |q| rot(q).to_gibbs())
}

/// `out[i]` = the rotation of the Gibbs vector `g[i]` ([`Rotation::from_gibbs`]).
///
/// # Errors
/// [`Error::LengthMismatch`]; [`Error::AtIndex`] around [`Error::NonFinite`].
pub fn from_gibbs<T: Real>(g: &[[T; 3]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map1(("gibbs", g), out, |g| Ok(Rotation::from_gibbs(g)?.to_array()))
}

/// `out[i]` = the shortest arc taking `a[i]` to `b[i]` ([`Rotation::from_two_vectors`]).
///
/// # Errors
/// [`Error::LengthMismatch`]; [`Error::AtIndex`] around [`Error::ZeroVector`] /
/// [`Error::NonFinite`].
pub fn from_two_vectors<T: Real>(a: &[[T; 3]], b: &[[T; 3]], out: impl Output<[T; 4]>) -> Result<(), Error> {
    try_map2(("a", a), ("b", b), out, |a, b| Ok(Rotation::from_two_vectors(a, b)?.to_array()))
}

/// `out[g]` = the chordal mean ([`Rotation::mean`]) of the group `q[g·m .. (g+1)·m]` of
/// `m = q.len() / out.len()` consecutive rotations, with the matching slice of `weights`.
///
/// # Errors
/// [`Error::LengthMismatch`] if the groups do not tile `q` (or `weights`); [`Error::AtIndex`]
/// (the group index) around the errors of [`Rotation::mean`].
pub fn mean<T: Real>(q: &[[T; 4]], weights: Option<&[T]>, out: impl Output<[T; 4]>) -> Result<(), Error> {
    if out.is_empty() || !q.len().is_multiple_of(out.len()) {
        return Err(Error::LengthMismatch { what: "mean: rotations per group", expected: out.len().max(1), found: q.len() });
    }
    if let Some(w) = weights {
        if w.len() != q.len() {
            return Err(Error::LengthMismatch { what: "mean: weights", expected: q.len(), found: w.len() });
        }
    }
    let m = q.len() / out.len();
    try_map_index(out, |g| {
        let mut acc = MeanAccumulator::new();
        acc.add_quaternions(&q[g * m..(g + 1) * m], weights.map(|w| &w[g * m..(g + 1) * m]))?;
        Ok(acc.rotation::<T>()?.to_array())
    })
}
