//! Lane kernels of the rotation and quaternion batch operations: each is the formula of one
//! scalar method (named in its doc), written on registers, plus that method as its scalar
//! reference. The algebraic kernels keep the scalar method's order of operations and no
//! fused multiply-adds, so their lanes are the scalar results bit for bit (`f64`; `f32`
//! norms, which the scalar path sums in `f64`, are summed in `f32` and agree to an ulp).

use super::run::{Kernel1, Kernel2};
use super::lanes::{divide, scale, sum};
use super::{M, V};
use crate::convert::matrix::Matrix3;
use crate::error::Error;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::Rotation;
use pulp::Simd;

type Q<S, T> = [V<S, T>; 4];
type P<S, T> = [V<S, T>; 3];

#[inline(always)]
fn rot<T: Real>(q: [T; 4]) -> Rotation<T> {
    Rotation::from_quaternion_unchecked(Quaternion::from_array(q))
}

/// The Hamilton product `a b`, in the order of operations of [`Quaternion`]'s `Mul` (no
/// fused multiply-adds), so that the lanes are the scalar product bit for bit.
#[inline(always)]
pub(crate) fn hamilton<S: Simd, T: Real>(a: Q<S, T>, b: Q<S, T>) -> Q<S, T> {
    let [aw, ax, ay, az] = a;
    let [bw, bx, by, bz] = b;
    [
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ]
}

/// `‖q‖² = ((w² + x²) + y²) + z²`, summed as [`Quaternion::dot`] and [`Real::norm_of`] sum it.
#[inline(always)]
pub(crate) fn dot<S: Simd, T: Real>([w, x, y, z]: Q<S, T>) -> V<S, T> {
    w * w + x * x + y * y + z * z
}

/// The renormalisation of `Rotation * Rotation`: `q (3 − ‖q‖²)/2` with `‖q‖²` summed as
/// `(w² + x²) + (y² + z²)`, or `q` as it is when `|‖q‖² − 1| ≤ 2ε` (a select), bit for bit
/// the scalar step.
#[inline(always)]
pub(crate) fn renormalize_product<S: Simd, T: Real>(q: Q<S, T>) -> Q<S, T> {
    let [w, x, y, z] = q;
    let n2 = (w * w + x * x) + (y * y + z * z);
    let one = n2.lit(1.0);
    let step = (n2.lit(3.0) - n2) * n2.lit(0.5);
    let f = (n2 - one).abs().le(V::splat(n2.simd(), T::lit(2.0) * T::epsilon())).select(one, step);
    scale(q, f)
}

/// `Rotation::from_product` lane by lane: `(q (3 − ‖q‖²)/2, near)`, or `q` as it is where
/// `|‖q‖² − 1| ≤ 2ε` (a select), with `‖q‖²` summed as [`dot`]; `near` is false for the lanes
/// further off than `√ε/8`, which need the scalar method's exact normalisation (none, for
/// products of sines and cosines).
#[inline(always)]
pub(crate) fn from_product<S: Simd, T: Real>(q: Q<S, T>) -> (Q<S, T>, M<S, T>) {
    let n2 = dot(q);
    let one = n2.lit(1.0);
    let off = (n2 - one).abs();
    let f = off.le(V::splat(n2.simd(), T::lit(2.0) * T::epsilon())).select(one, (n2.lit(3.0) - n2) * n2.lit(0.5));
    let near = off.le(V::splat(n2.simd(), T::epsilon().sqrt() * T::lit(0.125)));
    (scale(q, f), near)
}

/// Every lane valid.
#[inline(always)]
fn all<S: Simd, T: Real>(s: S) -> M<S, T> {
    M::yes(s)
}

/// The range of `‖q‖²` in which squares are summed directly, as [`Real::norm_of`] does:
/// `(2⁻⁹⁰⁰, 2⁹⁰⁰)` for `f64`, `(2⁻¹⁰⁰, 2¹⁰⁰)` for `f32` (which the scalar path sums in `f64`).
/// Outside it (huge, tiny, zero or non-finite) a lane goes to the scalar method.
#[inline(always)]
pub(crate) fn direct_norm_ok<S: Simd, T: Real>(n2: V<S, T>) -> M<S, T> {
    let e = if T::epsilon() < T::lit(1e-10) { 900 } else { 100 };
    let (low, high) = (T::lit(2.0).powi(-e), T::lit(2.0).powi(e));
    V::splat(n2.simd(), low).lt(n2) & n2.lt(V::splat(n2.simd(), high))
}

/// Lanes whose every component is finite.
#[inline(always)]
fn finite<S: Simd, T: Real, const N: usize>(v: [V<S, T>; N]) -> M<S, T> {
    // one test on the sum, as the scalar check does (∞ and NaN propagate; a finite sum of
    // finite values is the common case); a lane whose sum overflows goes to the scalar path,
    // which tests the components
    sum(v).is_finite()
}

/// `batch::compose`: `(q1 q0)` renormalised ([`Rotation`]'s `Mul`).
pub(crate) struct Compose;
impl<T: Real> Kernel2<T> for Compose {
    type A = [T; 4];
    type B = [T; 4];
    type O = [T; 4];
    #[inline(always)]
    fn lanes<S: Simd>(&self, s: S, a: Q<S, T>, b: Q<S, T>) -> (Q<S, T>, M<S, T>) {
        (renormalize_product(hamilton(a, b)), all(s))
    }
    #[inline(always)]
    fn scalar(&self, a: [T; 4], b: [T; 4]) -> Result<[T; 4], Error> {
        Ok((rot(a) * rot(b)).to_array())
    }
}

/// `batch::normalize`: `q/‖q‖` ([`Quaternion::normalize`]); lanes outside
/// [`direct_norm_ok`] take the scalar method (its scaling, or its error).
pub(crate) struct Normalize;
impl<T: Real> Kernel1<T> for Normalize {
    type A = [T; 4];
    type O = [T; 4];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, q: Q<S, T>) -> (Q<S, T>, M<S, T>) {
        let n2 = dot(q);
        let n = n2.sqrt();
        (divide(q, n), direct_norm_ok(n2))
    }
    #[inline(always)]
    fn scalar(&self, a: [T; 4]) -> Result<[T; 4], Error> {
        Ok(Quaternion::from_array(a).normalize()?.to_array())
    }
}

/// `batch::normalize_scalar_last`: [`Normalize`] of `[w, x, y, z]` read from `[x, y, z, w]`
/// (the reordering is free in registers: no reordered copy of the input).
pub(crate) struct NormalizeScalarLast;
impl<T: Real> Kernel1<T> for NormalizeScalarLast {
    type A = [T; 4];
    type O = [T; 4];
    #[inline(always)]
    fn lanes<S: Simd>(&self, s: S, [x, y, z, w]: Q<S, T>) -> (Q<S, T>, M<S, T>) {
        <Normalize as Kernel1<T>>::lanes(&Normalize, s, [w, x, y, z])
    }
    #[inline(always)]
    fn scalar(&self, [x, y, z, w]: [T; 4]) -> Result<[T; 4], Error> {
        <Normalize as Kernel1<T>>::scalar(&Normalize, [w, x, y, z])
    }
}

/// `batch::renormalize`: `q/‖q‖` without checks ([`Rotation::renormalize`]).
pub(crate) struct Renormalize;
impl<T: Real> Kernel1<T> for Renormalize {
    type A = [T; 4];
    type O = [T; 4];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, q: Q<S, T>) -> (Q<S, T>, M<S, T>) {
        let n2 = dot(q);
        let n = n2.sqrt();
        (divide(q, n), direct_norm_ok(n2))
    }
    #[inline(always)]
    fn scalar(&self, a: [T; 4]) -> Result<[T; 4], Error> {
        Ok(rot(a).renormalize().to_array())
    }
}

/// `batch::to_matrix` ([`Rotation::to_matrix`]).
pub(crate) struct ToMatrix;
impl<T: Real> Kernel1<T> for ToMatrix {
    type A = [T; 4];
    type O = Matrix3<T>;
    #[inline(always)]
    fn lanes<S: Simd>(&self, s: S, q: Q<S, T>) -> ([[V<S, T>; 3]; 3], M<S, T>) {
        let [w, x, y, z] = q;
        let two = w.lit(2.0) / dot(q);
        let (ww, xx, yy, zz) = (w * w, x * x, y * y, z * z);
        let (xy, xz, yz) = (x * y, x * z, y * z);
        let (sx, sy, sz) = (w * x, w * y, w * z);
        // as the scalar method: each diagonal entry as the difference of its two pairs
        let half = two * w.lit(0.5);
        let diagonal = |pair: V<S, T>, rest: V<S, T>| (pair - rest) * half;
        let m = [
            [diagonal(ww + xx, yy + zz), two * (xy - sz), two * (xz + sy)],
            [two * (xy + sz), diagonal(ww + yy, xx + zz), two * (yz - sx)],
            [two * (xz - sy), two * (yz + sx), diagonal(ww + zz, xx + yy)],
        ];
        (m, all(s))
    }
    #[inline(always)]
    fn scalar(&self, a: [T; 4]) -> Result<Matrix3<T>, Error> {
        Ok(rot(a).to_matrix())
    }
}

/// `t16 = (v/8) × p`, `c/16 = s t16 + v × t16`, `p' = (p + c/2) + c/2`: [`Rotation::apply`]'s
/// overflow-safe form, bit for bit (with `v` negated for the inverse rotation).
#[inline(always)]
pub(crate) fn rotate<S: Simd, T: Real>([s, x, y, z]: Q<S, T>, p: P<S, T>) -> P<S, T> {
    let v = [x, y, z];
    let eighth = s.lit(0.125);
    let t16 = cross([x * eighth, y * eighth, z * eighth], p);
    let vt = cross(v, t16);
    let eight = s.lit(8.0);
    let half = [(t16[0] * s + vt[0]) * eight, (t16[1] * s + vt[1]) * eight, (t16[2] * s + vt[2]) * eight];
    [(p[0] + half[0]) + half[0], (p[1] + half[1]) + half[1], (p[2] + half[2]) + half[2]]
}

/// `a × b`, as `vec3::cross`.
#[inline(always)]
pub(crate) fn cross<S: Simd, T: Real>(a: P<S, T>, b: P<S, T>) -> P<S, T> {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// The scalar reference of the rotation kernels: `f(q, p)`, or [`Error::Overflow`] where the
/// result is not finite although `q` and `p` are (as the checked scalar maps report it).
#[inline(always)]
fn checked_apply<T: Real>(q: [T; 4], p: [T; 3], f: impl Fn(Rotation<T>, [T; 3]) -> [T; 3], what: &'static str) -> Result<[T; 3], Error> {
    let r = f(rot(q), p);
    if r.iter().all(|c| c.is_finite()) || !q.iter().chain(&p).all(|c| c.is_finite()) {
        Ok(r)
    } else {
        Err(crate::batch::overflow_of(what, p))
    }
}

/// `batch::apply` ([`Rotation::apply`]); lanes with a non-finite result take the scalar path
/// (an overflow error for finite input).
pub(crate) struct Apply;
impl<T: Real> Kernel2<T> for Apply {
    type A = [T; 4];
    type B = [T; 3];
    type O = [T; 3];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, q: Q<S, T>, p: P<S, T>) -> (P<S, T>, M<S, T>) {
        let r = rotate(q, p);
        (r, finite(r))
    }
    #[inline(always)]
    fn scalar(&self, q: [T; 4], p: [T; 3]) -> Result<[T; 3], Error> {
        checked_apply(q, p, |r, p| r.apply(p), "apply")
    }
}

/// `batch::apply_inverse` ([`Rotation::apply_inverse`]).
pub(crate) struct ApplyInverse;
impl<T: Real> Kernel2<T> for ApplyInverse {
    type A = [T; 4];
    type B = [T; 3];
    type O = [T; 3];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, [w, x, y, z]: Q<S, T>, p: P<S, T>) -> (P<S, T>, M<S, T>) {
        let r = rotate([w, -x, -y, -z], p);
        (r, finite(r))
    }
    #[inline(always)]
    fn scalar(&self, q: [T; 4], p: [T; 3]) -> Result<[T; 3], Error> {
        checked_apply(q, p, |r, p| r.apply_inverse(p), "apply_inverse")
    }
}
