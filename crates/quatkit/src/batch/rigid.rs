//! Batch kernels for rigid motions: the slice forms of [`RigidTransform`],
//! [`DualQuaternion`] and [`crate::se3`].
//!
//! Layouts: a transform is `[w, x, y, z, t_x, t_y, t_z]` ([`RigidTransform::to_array`]; the
//! quaternion unit, as a `RigidTransform` stores it — use [`from_components`] or
//! [`normalize`] to check raw data), a dual quaternion `[q_r, q_d]` (8 numbers), exponential
//! coordinates `[ω, v]`, 4×4 and 6×6 matrices row-major. Broadcasting, threads and errors as
//! in the [parent module](super): every input has length 1 or the output's; the first failing
//! element is reported as [`Error::AtIndex`]; a finite input whose result is beyond the
//! largest float is [`Error::Overflow`], never a silent `±∞`.
//!
//! The products, `apply`, `apply_inverse`, `inverse` and the exponential-coordinate maps run
//! several elements per instruction ([`crate::simd`], the lane kernels of `simd/rigid.rs`),
//! with the scalar methods as their reference and fallback.
//!
//! ```
//! use quatkit::batch::{self, rigid};
//! let a = [[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]];                         // translate x, broadcast
//! let b = [[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0]];
//! let mut ab = Vec::new();
//! rigid::compose(&a, &b, batch::Append::new(&mut ab, 2))?;
//! assert_eq!(ab[1], [1.0, 0.0, 0.0, 0.0, 1.0, 2.0, 0.0]);
//! let mut p = [[0.0; 3]; 2];
//! rigid::apply(&ab, &[[1.0, 0.0, 0.0]], &mut p)?;
//! assert_eq!(p[0], [0.0, 0.0, 0.0]); // a half turn about z takes x to −x, then +x
//! # Ok::<(), quatkit::Error>(())
//! ```

use super::checked::{map2_finite, AllFinite};
use super::kernel::{map1, try_map1, try_map2, try_map3, try_map_index};
use super::output::Output;
use crate::error::{check_finite, nums, Error};
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::rigid::{DualQuaternion, RigidTransform};
use crate::se3::{self, Matrix4, Matrix6, Side};
use crate::simd::rigid as lanes;
use crate::simd::run::{run1, run2};
use crate::Rotation;

#[inline]
fn x<T: Real>(a: [T; 7]) -> RigidTransform<T> {
    RigidTransform::from_array_unchecked(a)
}

/// [`Error::Overflow`] of `what` for the inputs printed.
#[cold]
pub(crate) fn overflow<T: Real>(what: &'static str, inputs: &[(&str, &[T])]) -> Error {
    let parts: Vec<String> = inputs.iter().map(|(name, v)| format!("{name} = {}", nums(v))).collect();
    Error::Overflow { what, value: parts.join(", ") }
}

/// `Ok(r)` when `r` is finite, else [`Error::Overflow`] naming the inputs.
#[inline]
fn finite<T: Real, R: AllFinite>(what: &'static str, r: R, inputs: &[(&str, &[T])]) -> Result<R, Error> {
    if r.all_finite() {
        Ok(r)
    } else {
        Err(overflow(what, inputs))
    }
}

/// `Ok(m)` when every entry of the matrix is finite, else [`Error::Overflow`].
#[inline]
fn finite_matrix<T: Real, const N: usize>(what: &'static str, m: [[T; N]; N], inputs: &[(&str, &[T])]) -> Result<[[T; N]; N], Error> {
    if m.iter().all(|row| row.all_finite()) {
        Ok(m)
    } else {
        Err(overflow(what, inputs))
    }
}

/// `out[i] = a[i] b[i]`, the composition "`b` first, then `a`" (rotations renormalised, unit
/// to 2 ulp).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`] where a translation is beyond the largest
/// float; [`Error::LengthMismatch`].
pub fn compose<T: Real>(a: &[[T; 7]], b: &[[T; 7]], out: impl Output<[T; 7]>) -> Result<(), Error> {
    run2(lanes::Compose, ("a", a), ("b", b), out)
}

/// `out[i] = r[i] t[i]`: the transform first, then the rotation `r` (`[w, x, y, z]`, unit).
///
/// # Errors
/// As [`compose`].
pub fn compose_rotation_transform<T: Real>(r: &[[T; 4]], t: &[[T; 7]], out: impl Output<[T; 7]>) -> Result<(), Error> {
    run2(lanes::ComposeRotationTransform, ("rotations", r), ("transforms", t), out)
}

/// `out[i] = t[i] r[i]`: the rotation `r` first, then the transform.
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn compose_transform_rotation<T: Real>(t: &[[T; 7]], r: &[[T; 4]], out: impl Output<[T; 7]>) -> Result<(), Error> {
    run2(lanes::ComposeTransformRotation, ("transforms", t), ("rotations", r), out)
}

/// `out[i] = R[i] p[i] + t[i]` ([`RigidTransform::apply`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`] for the first finite input whose result has a
/// component beyond the largest float; [`Error::LengthMismatch`].
pub fn apply<T: Real>(t: &[[T; 7]], p: &[[T; 3]], out: impl Output<[T; 3]>) -> Result<(), Error> {
    run2(lanes::Apply, ("transforms", t), ("points", p), out)
}

/// `out[i] = R[i]ᵀ (p[i] − t[i])` ([`RigidTransform::apply_inverse`]).
///
/// # Errors
/// As [`apply`].
pub fn apply_inverse<T: Real>(t: &[[T; 7]], p: &[[T; 3]], out: impl Output<[T; 3]>) -> Result<(), Error> {
    run2(lanes::ApplyInverse, ("transforms", t), ("points", p), out)
}

/// `out[i] = t[i]⁻¹ = (Rᵀ, −Rᵀ t)`.
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`] (a translation within an ulp of the largest
/// float whose rotated components round beyond it); [`Error::LengthMismatch`].
pub fn inverse<T: Real>(t: &[[T; 7]], out: impl Output<[T; 7]>) -> Result<(), Error> {
    run1(lanes::Inverse, ("transforms", t), out)
}

/// `out[i]` = the transform of `translation[i]` and the rotation `rotation[i]`
/// (`[w, x, y, z]`, normalised as [`Rotation::from_quaternion`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::NonFinite`] / [`Error::ZeroQuaternion`];
/// [`Error::LengthMismatch`].
pub fn from_components<T: Real>(translation: &[[T; 3]], rotation: &[[T; 4]], out: impl Output<[T; 7]>) -> Result<(), Error> {
    try_map2(("translations", translation), ("rotations", rotation), out, |t, q| {
        Ok(RigidTransform::from_components(t, Rotation::from_quaternion(Quaternion::from_array(q))?)?.to_array())
    })
}

/// `out[i]` = `t[i]` with its quaternion normalised and everything checked
/// ([`RigidTransform::from_array`]): raw `[w, x, y, z, t_x, t_y, t_z]` data to transforms.
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::NonFinite`] / [`Error::ZeroQuaternion`];
/// [`Error::LengthMismatch`].
pub fn normalize<T: Real>(t: &[[T; 7]], out: impl Output<[T; 7]>) -> Result<(), Error> {
    try_map1(("transforms", t), out, |t| Ok(RigidTransform::from_array(t)?.to_array()))
}

/// `out[i]` = the 4×4 matrix `[[R, t], [0, 1]]` ([`RigidTransform::as_matrix`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn as_matrix<T: Real>(t: &[[T; 7]], out: impl Output<Matrix4<T>>) -> Result<(), Error> {
    map1(("transforms", t), out, |t| x(t).as_matrix())
}

/// `out[i]` = the transform of the 4×4 matrix `m[i]`: checked ([`RigidTransform::from_matrix`])
/// or, with `orthogonalize`, with its rotation block projected onto the nearest rotation
/// ([`RigidTransform::from_matrix_orthogonalized`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::NonFinite`], [`Error::NotARotation`],
/// [`Error::NotUnique`] or [`Error::InvalidArgument`] (the last row); [`Error::LengthMismatch`].
pub fn from_matrix<T: Real>(m: &[Matrix4<T>], orthogonalize: bool, out: impl Output<[T; 7]>) -> Result<(), Error> {
    if orthogonalize {
        try_map1(("matrices", m), out, |m| Ok(RigidTransform::from_matrix_orthogonalized(m)?.to_array()))
    } else {
        try_map1(("matrices", m), out, |m| Ok(RigidTransform::from_matrix(m)?.to_array()))
    }
}

/// `out[i] = Exp(xi[i])` ([`se3::exp`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::NonFinite`], or [`Error::Overflow`] where the
/// translation is beyond the largest float; [`Error::LengthMismatch`].
pub fn from_exp_coords<T: Real>(xi: &[[T; 6]], out: impl Output<[T; 7]>) -> Result<(), Error> {
    run1(lanes::FromExpCoords, ("exponential coordinates", xi), out)
}

/// `out[i] = Log(t[i]) = [ω, v]`, the shortest screw ([`se3::log`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`] (`v` beyond the largest float, for
/// translations near it); [`Error::LengthMismatch`].
pub fn as_exp_coords<T: Real>(t: &[[T; 7]], out: impl Output<[T; 6]>) -> Result<(), Error> {
    run1(lanes::AsExpCoords, ("transforms", t), out)
}

/// `out[i]` = the unit dual quaternion `[q_r, ½ t q_r]` of `t[i]` ([`RigidTransform::as_dual_quat`]).
///
/// # Errors
/// [`Error::LengthMismatch`].
pub fn as_dual_quat<T: Real>(t: &[[T; 7]], out: impl Output<[T; 8]>) -> Result<(), Error> {
    map1(("transforms", t), out, |t| x(t).as_dual_quat().to_array())
}

/// `out[i]` = the transform of the dual quaternion `dq[i]` (normalised first,
/// [`RigidTransform::from_dual_quat`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::NonFinite`], [`Error::ZeroQuaternion`] or
/// [`Error::Overflow`]; [`Error::LengthMismatch`].
pub fn from_dual_quat<T: Real>(dq: &[[T; 8]], out: impl Output<[T; 7]>) -> Result<(), Error> {
    try_map1(("dual quaternions", dq), out, |d| Ok(RigidTransform::from_dual_quat(DualQuaternion::from_array(d))?.to_array()))
}

/// `out[i] = ScLERP(t0[i], t1[i], h[i]) = t0 (t0⁻¹ t1)^h` ([`sclerp`](fn@crate::rigid::sclerp)).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::NonFinite`] for a NaN/∞ `h`, or [`Error::Overflow`];
/// [`Error::LengthMismatch`].
pub fn sclerp<T: Real>(t0: &[[T; 7]], t1: &[[T; 7]], h: &[T], out: impl Output<[T; 7]>) -> Result<(), Error> {
    try_map3(("t0", t0), ("t1", t1), ("h", h), out, |a, b, h| {
        check_finite("sclerp: h", &[h])?;
        finite("sclerp", crate::rigid::sclerp(x(a), x(b), h).to_array(), &[("t0", &a), ("t1", &b), ("h", &[h])])
    })
}

/// `out[i] = t[i]^h[i]`, the screw power ([`RigidTransform::powf`]).
///
/// # Errors
/// As [`sclerp`].
pub fn powf<T: Real>(t: &[[T; 7]], h: &[T], out: impl Output<[T; 7]>) -> Result<(), Error> {
    try_map2(("transforms", t), ("h", h), out, |a, h| {
        check_finite("powf: h", &[h])?;
        finite("powf", x(a).powf(h).to_array(), &[("t", &a), ("h", &[h])])
    })
}

/// `out[g]` = the mean ([`RigidTransform::mean`]) of the group `t[g·m .. (g+1)·m]` of
/// `m = t.len() / out.len()` consecutive transforms, with the matching slice of `weights`.
///
/// # Errors
/// [`Error::LengthMismatch`] if the groups do not tile `t` (or `weights`); [`Error::AtIndex`]
/// (the group index) around the errors of [`RigidTransform::mean`].
pub fn mean<T: Real>(t: &[[T; 7]], weights: Option<&[T]>, out: impl Output<[T; 7]>) -> Result<(), Error> {
    let m = group_size("RigidTransform mean", t.len(), weights, out.len())?;
    try_map_index(out, |g| {
        let xs: Vec<RigidTransform<T>> = t[g * m..(g + 1) * m].iter().map(|&a| x(a)).collect();
        Ok(RigidTransform::mean(&xs, weights.map(|w| &w[g * m..(g + 1) * m]))?.to_array())
    })
}

/// `out[g]` = the dual-quaternion linear blend ([`DualQuaternion::blend`]) of the group
/// `dq[g·m .. (g+1)·m]`, `m = dq.len() / out.len()`, with the matching slice of `weights`
/// (for skinning: one group of bone dual quaternions and weights per vertex).
///
/// # Errors
/// As [`mean`], with the errors of [`DualQuaternion::blend`].
///
/// ```
/// use quatkit::batch::rigid;
/// let bones = [[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]];
/// let mut out = [[0.0; 8]; 1];
/// rigid::blend(&bones, Some(&[1.0, 1.0]), &mut out)?;
/// assert_eq!(out[0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0]); // half of the translation x = 2
/// # Ok::<(), quatkit::Error>(())
/// ```
pub fn blend<T: Real>(dq: &[[T; 8]], weights: Option<&[T]>, out: impl Output<[T; 8]>) -> Result<(), Error> {
    let m = group_size("DualQuaternion blend", dq.len(), weights, out.len())?;
    try_map_index(out, |g| {
        let ds: Vec<DualQuaternion<T>> = dq[g * m..(g + 1) * m].iter().map(|&a| DualQuaternion::from_array(a)).collect();
        Ok(DualQuaternion::blend(&ds, weights.map(|w| &w[g * m..(g + 1) * m]))?.to_array())
    })
}

/// The size of the groups `n` elements make for `groups` outputs, with the weights' length checked.
fn group_size<T>(what: &'static str, n: usize, weights: Option<&[T]>, groups: usize) -> Result<usize, Error> {
    if groups == 0 || !n.is_multiple_of(groups) {
        return Err(Error::LengthMismatch { what, expected: groups.max(1), found: n });
    }
    if let Some(w) = weights {
        if w.len() != n {
            return Err(Error::LengthMismatch { what: "weights (one per element)", expected: n, found: w.len() });
        }
    }
    Ok(n / groups)
}

/// Fills `out` with random transforms ([`RigidTransform::random`]), reproducibly from `seed`
/// and independent of the threads, as [`super::random`] (the same streams of PCG-64).
///
/// # Errors
/// [`Error::OutOfMemory`] if `out` is an [`super::Append`] whose buffer cannot be allocated.
pub fn random<T: Real>(out: impl Output<[T; 7]>, seed: u64, translation_scale: T) -> Result<(), Error> {
    super::random_streams(out, seed, |rng, block| block.iter_mut().for_each(|o| *o = RigidTransform::<T>::random(rng, translation_scale).to_array()))
}

/// The SE(3) matrix functions of one 6-vector, over slices.
macro_rules! tangent_matrix_kernels {
    ($($(#[$doc:meta])* $name:ident => $f:path;)+) => {$(
        $(#[$doc])*
        ///
        /// # Errors
        /// [`Error::AtIndex`] around [`Error::NonFinite`] for a NaN/∞ vector, or
        /// [`Error::Overflow`] for one whose matrix has an entry beyond the largest float (or
        /// NaN: an inverse at `‖ω‖ = 2πk`, where the Jacobian is singular);
        /// [`Error::LengthMismatch`].
        pub fn $name<T: Real>(xi: &[[T; 6]], out: impl Output<Matrix6<T>>) -> Result<(), Error> {
            try_map1(("tangent vectors", xi), out, |v| {
                check_finite(stringify!($name), &v)?;
                finite_matrix(stringify!($name), $f(v), &[("xi", &v)])
            })
        }
    )+};
}

tangent_matrix_kernels! {
    /// `out[i] = J_l(xi[i])` ([`se3::left_jacobian`]).
    left_jacobian => se3::left_jacobian;
    /// `out[i] = J_r(xi[i])` ([`se3::right_jacobian`]).
    right_jacobian => se3::right_jacobian;
    /// `out[i] = J_l⁻¹(xi[i])` ([`se3::left_jacobian_inv`]).
    left_jacobian_inv => se3::left_jacobian_inv;
    /// `out[i] = J_r⁻¹(xi[i])` ([`se3::right_jacobian_inv`]).
    right_jacobian_inv => se3::right_jacobian_inv;
    /// `out[i] = ad(xi[i])`, the small adjoint ([`se3::ad`]).
    ad => se3::ad;
}

/// `out[i] = Ad(t[i])`, the 6×6 adjoint ([`se3::adjoint`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`] (translations near the largest float);
/// [`Error::LengthMismatch`].
pub fn adjoint<T: Real>(t: &[[T; 7]], out: impl Output<Matrix6<T>>) -> Result<(), Error> {
    try_map1(("transforms", t), out, |a| finite_matrix("adjoint", se3::adjoint(x(a)), &[("t", &a)]))
}

/// `out[i] = t[i] ⊕ xi[i]` on `side` ([`se3::plus`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::NonFinite`] or [`Error::Overflow`]; [`Error::LengthMismatch`].
pub fn plus<T: Real>(t: &[[T; 7]], xi: &[[T; 6]], side: Side, out: impl Output<[T; 7]>) -> Result<(), Error> {
    try_map2(("transforms", t), ("tangent vectors", xi), out, |a, v| finite("plus", se3::plus(x(a), v, side)?.to_array(), &[("t", &a), ("xi", &v)]))
}

/// `out[i] = t1[i] ⊖ t0[i]` on `side` ([`se3::minus`]).
///
/// # Errors
/// [`Error::AtIndex`] around [`Error::Overflow`]; [`Error::LengthMismatch`].
pub fn minus<T: Real>(t1: &[[T; 7]], t0: &[[T; 7]], side: Side, out: impl Output<[T; 6]>) -> Result<(), Error> {
    map2_finite(("t1", t1), ("t0", t0), out, |a, b| se3::minus(x(a), x(b), side), |a, b| overflow("minus", &[("t1", &a), ("t0", &b)]))
}

/// The Jacobians of `t[i] ⊕ xi[i]` ([`se3::plus_with_jacobians`]): `j_t[i] = ∂/∂t`,
/// `j_xi[i] = ∂/∂ξ` (either output may be empty, `&mut []`, to skip it; otherwise both have
/// the batch length `n`, and so does `t`/`xi` or 1).
///
/// # Errors
/// As [`plus`].
pub fn plus_jacobians<T: Real>(t: &[[T; 7]], xi: &[[T; 6]], side: Side, j_t: impl Output<Matrix6<T>>, j_xi: impl Output<Matrix6<T>>) -> Result<(), Error> {
    let f = |a: [T; 7], v: [T; 6]| se3::plus_with_jacobians(x(a), v, side);
    if !j_t.is_empty() {
        try_map2(("transforms", t), ("tangent vectors", xi), j_t, |a, v| finite_matrix("plus", f(a, v)?.1, &[("t", &a), ("xi", &v)]))?;
    }
    if !j_xi.is_empty() {
        try_map2(("transforms", t), ("tangent vectors", xi), j_xi, |a, v| finite_matrix("plus", f(a, v)?.2, &[("t", &a), ("xi", &v)]))?;
    }
    Ok(())
}

/// The Jacobians of `t1[i] ⊖ t0[i]` ([`se3::minus_with_jacobians`]): `j_t1[i] = ∂/∂t1`,
/// `j_t0[i] = ∂/∂t0` (either output may be empty to skip it).
///
/// # Errors
/// As [`minus`].
pub fn minus_jacobians<T: Real>(t1: &[[T; 7]], t0: &[[T; 7]], side: Side, j_t1: impl Output<Matrix6<T>>, j_t0: impl Output<Matrix6<T>>) -> Result<(), Error> {
    let f = |a: [T; 7], b: [T; 7]| se3::minus_with_jacobians(x(a), x(b), side);
    if !j_t1.is_empty() {
        try_map2(("t1", t1), ("t0", t0), j_t1, |a, b| finite_matrix("minus", f(a, b).1, &[("t1", &a), ("t0", &b)]))?;
    }
    if !j_t0.is_empty() {
        try_map2(("t1", t1), ("t0", t0), j_t0, |a, b| finite_matrix("minus", f(a, b).2, &[("t1", &a), ("t0", &b)]))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::output::{Append, PARALLEL_THRESHOLD};
    use super::*;

    #[test]
    fn kernels_are_the_scalar_methods() {
        use rand::SeedableRng;
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(3);
        let n = PARALLEL_THRESHOLD + 17;
        let a: Vec<[f64; 7]> = (0..n).map(|_| RigidTransform::random(&mut rng, 2.0).to_array()).collect();
        let b: Vec<[f64; 7]> = (0..n).map(|_| RigidTransform::random(&mut rng, 2.0).to_array()).collect();
        let mut ab = Vec::new();
        compose(&a, &b, Append::new(&mut ab, n)).unwrap();
        let mut xi = Vec::new();
        as_exp_coords(&ab, Append::new(&mut xi, n)).unwrap();
        let mut back = Vec::new();
        from_exp_coords(&xi, Append::new(&mut back, n)).unwrap();
        for i in [0, 1, n / 2, n - 1] {
            assert_eq!(ab[i], (x(a[i]) * x(b[i])).to_array());
            assert!(x(back[i]).approx_eq(x(ab[i]), 1e-14, 1e-13), "{i}");
        }
        let mut dq = Vec::new();
        as_dual_quat(&a, Append::new(&mut dq, n)).unwrap();
        let mut again = vec![[0.0; 7]; n];
        from_dual_quat(&dq, &mut again).unwrap();
        assert!(x(again[5]).approx_eq(x(a[5]), 1e-15, 1e-15));
    }

    #[test]
    fn overflow_and_bad_input_are_errors() {
        let big = [[1.0, 0.0, 0.0, 0.0, 1.7e308, 0.0, 0.0]];
        let mut out = [[0.0; 7]; 1];
        let e = compose(&big, &big, &mut out).unwrap_err();
        assert!(matches!(e, Error::AtIndex { index: 0, .. }) && e.to_string().contains("overflows"), "{e}");
        let e = from_exp_coords(&[[0.0, 0.0, 0.0, f64::NAN, 0.0, 0.0]], &mut out).unwrap_err();
        assert!(e.to_string().contains("non-finite"), "{e}");
        let shear = [[1.0, 0.5, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
        assert!(from_matrix(&[shear], false, &mut out).is_err());
        from_matrix(&[shear], true, &mut out).unwrap();
        let mut j = [[[0.0; 6]; 6]; 1];
        let e = left_jacobian_inv(&[[0.0, 0.0, 2.0 * std::f64::consts::PI, 1.0, 0.0, 0.0]], &mut j);
        assert!(e.is_err() || j[0].iter().flatten().all(|v| v.is_finite()));
    }
}
