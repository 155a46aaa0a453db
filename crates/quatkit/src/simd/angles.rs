//! Lane kernels that need elementary functions: the rotation angle, the angle and chordal
//! distance between rotations, and the exponential and logarithm maps of rotation vectors.
//! Each follows its scalar method's formula (named in its doc) with [`super::math`]'s `sin`,
//! `cos` and `atan2`; norms are summed directly where [`direct_norm_ok`] allows it (or are
//! exactly 0), and the other lanes take the scalar method.

use super::math::{atan2, sin_cos, sinc_with, two_sum};
use super::rotation::{direct_norm_ok, from_product};
use super::run::{Kernel1, Kernel2};
use super::lanes::{max_abs, minus, plus, sum_squares, xor_signs};
use super::{M, V};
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

/// `(‖v‖, valid)`: the norm of `v` summed directly, valid where that sum is safe or `v = 0`.
#[inline(always)]
pub(crate) fn norm<S: Simd, T: Real, const N: usize>(v: [V<S, T>; N]) -> (V<S, T>, M<S, T>) {
    let n2 = sum_squares(v);
    (n2.sqrt(), direct_norm_ok(n2) | max_abs(v).eq(n2.lit(0.0)))
}

/// `‖φ‖` to about half an ulp (the scalar `f32` path sums in `f64`; the angle's error is
/// multiplied by `θ` in the exponential map): squares and sums carried as `hi + lo` with fused
/// multiply-adds and Knuth's TwoSum, and the square root corrected by one Newton step on the
/// residual. Valid where [`norm`] is.
#[inline(always)]
pub(crate) fn norm_accurate<S: Simd, T: Real>(v: P<S, T>) -> (V<S, T>, M<S, T>) {
    let p = [v[0] * v[0], v[1] * v[1], v[2] * v[2]];
    let e = [v[0].mul_add(v[0], -p[0]), v[1].mul_add(v[1], -p[1]), v[2].mul_add(v[2], -p[2])];
    let (s, c1) = two_sum(p[0], p[1]);
    let (s, c2) = two_sum(s, p[2]);
    let lo = c1 + c2 + (e[0] + e[1] + e[2]);
    let root = s.sqrt();
    let residual = (-root).mul_add(root, s) + lo;
    let zero = s.lit(0.0);
    let theta = s.eq(zero).select(zero, root + residual / (root + root));
    let (_, ok) = norm(v);
    (theta, ok)
}

/// `batch::angle`: `θ = 2 atan2(‖v‖, |s|)` ([`Rotation::angle`]).
pub(crate) struct Angle;
impl<T: Real> Kernel1<T> for Angle {
    type A = [T; 4];
    type O = T;
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, [w, x, y, z]: Q<S, T>) -> (V<S, T>, M<S, T>) {
        let (n, ok) = norm([x, y, z]);
        (w.lit(2.0) * atan2(n, w.abs()), ok)
    }
    #[inline(always)]
    fn scalar(&self, q: [T; 4]) -> Result<T, Error> {
        Ok(rot(q).angle())
    }
}

/// `(q, p)` with `p` on `q`'s side of the sphere (`q·p ≥ 0`), as `metric::aligned`.
#[inline(always)]
fn aligned<S: Simd, T: Real>(q: Q<S, T>, p: Q<S, T>) -> (Q<S, T>, Q<S, T>) {
    let d = q[0] * p[0] + q[1] * p[1] + q[2] * p[2] + q[3] * p[3];
    let flip = d.lt(d.lit(0.0));
    let zero = d.lit(0.0);
    let sign = flip.select(d.lit(-0.0), zero);
    (q, xor_signs(p, sign))
}

/// `batch::angle_between`: `4 atan2(‖q − p‖, ‖q + p‖)` ([`Rotation::angle_to`]).
pub(crate) struct AngleBetween;
impl<T: Real> Kernel2<T> for AngleBetween {
    type A = [T; 4];
    type B = [T; 4];
    type O = T;
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, a: Q<S, T>, b: Q<S, T>) -> (V<S, T>, M<S, T>) {
        let (q, p) = aligned(a, b);
        let (d, ok_d) = norm(minus(q, p));
        let (s, ok_s) = norm(plus(q, p));
        (d.lit(4.0) * atan2(d, s), ok_d & ok_s)
    }
    #[inline(always)]
    fn scalar(&self, a: [T; 4], b: [T; 4]) -> Result<T, Error> {
        Ok(rot(a).angle_to(rot(b)))
    }
}

/// `batch::chordal_distance`: `‖q − p‖` ([`Rotation::chordal_distance`]).
pub(crate) struct Chordal;
impl<T: Real> Kernel2<T> for Chordal {
    type A = [T; 4];
    type B = [T; 4];
    type O = T;
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, a: Q<S, T>, b: Q<S, T>) -> (V<S, T>, M<S, T>) {
        let (q, p) = aligned(a, b);
        norm(minus(q, p))
    }
    #[inline(always)]
    fn scalar(&self, a: [T; 4], b: [T; 4]) -> Result<T, Error> {
        Ok(rot(a).chordal_distance(rot(b)))
    }
}

/// `batch::to_rotvec`: the canonical `q` (`w ≥ 0`, ties broken on `x, y, z`), then
/// `2 atan2(‖v‖, w) v/‖v‖` ([`Rotation::to_rotvec`]).
pub(crate) struct ToRotvec;
impl<T: Real> Kernel1<T> for ToRotvec {
    type A = [T; 4];
    type O = [T; 3];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, [w, x, y, z]: Q<S, T>) -> (P<S, T>, M<S, T>) {
        let zero = w.lit(0.0);
        // the first non-zero component decides the sign
        let neg = w.lt(zero) | (w.eq(zero) & (x.lt(zero) | (x.eq(zero) & (y.lt(zero) | (y.eq(zero) & z.lt(zero))))));
        let sign = neg.select(w.lit(-0.0), zero);
        let [w, x, y, z] = xor_signs([w, x, y, z], sign);
        let (n, ok) = norm([x, y, z]);
        let is_zero = n.eq(zero);
        let k = is_zero.select(zero, w.lit(2.0) * atan2(n, w) / n);
        ([x * k, y * k, z * k], ok)
    }
    #[inline(always)]
    fn scalar(&self, q: [T; 4]) -> Result<[T; 3], Error> {
        Ok(rot(q).to_rotvec())
    }
}

/// `batch::from_rotvec`: `[cos(θ/2), sinc(θ/2)/2 φ]`, renormalised as `Rotation::from_product`
/// ([`Rotation::from_rotvec`]). Lanes with a huge, tiny or non-finite `φ`, or a `θ/2` beyond
/// the reduction of `sin_cos`, take the scalar method.
pub(crate) struct FromRotvec;
impl<T: Real> Kernel1<T> for FromRotvec {
    type A = [T; 3];
    type O = [T; 4];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, phi: P<S, T>) -> (Q<S, T>, M<S, T>) {
        let (theta, ok_norm) = norm_accurate(phi);
        let half = theta * theta.lit(0.5);
        let (s, c, ok_trig) = sin_cos(half);
        let k = sinc_with(half, s) * half.lit(0.5);
        let (q, near) = from_product([c, phi[0] * k, phi[1] * k, phi[2] * k]);
        (q, ok_norm & ok_trig & near)
    }
    #[inline(always)]
    fn scalar(&self, v: [T; 3]) -> Result<[T; 4], Error> {
        Ok(Rotation::from_rotvec(v)?.to_array())
    }
}
