//! Lane kernels of the rigid-motion batch operations ([`crate::batch::rigid`]): each is the
//! formula of one scalar method (named in its doc) on registers, a transform
//! `[w, x, y, z, t_x, t_y, t_z]` as seven of them, plus that method (with the batch's
//! overflow check) as its scalar reference.
//!
//! The algebraic kernels (products, `apply`, `inverse`) keep the scalar methods' order of
//! operations and no fused multiply-adds, so their lanes are the scalar results bit for bit
//! (the rotation parts by [`super::rotation`]'s `hamilton`, `renormalize_product` and
//! `rotate`). The exponential and logarithm take [`super::math`]'s `sin`/`cos`/`atan2` and
//! the scalar path's series coefficients in fused Horner form: within a few ulp of the
//! scalar results. Lanes the vector formula does not cover — a non-finite result (an
//! overflow, or non-finite input), huge or tiny norms, a translation beyond the bound where
//! [`se3`]'s linear maps rescale, an angle beyond `se3`'s large-angle switch or the range of
//! the vectorised `sin`/`cos` — are recomputed by the scalar reference, so their results and
//! errors are the scalar path's.

use super::angles::{norm, norm_accurate};
use super::lanes::{max_abs, scale, xor_signs};
use super::math::{atan2, horner, sin_cos, sinc_with};
use super::rotation::{cross, hamilton, renormalize_product, rotate};
use super::run::{Kernel1, Kernel2};
use super::{M, V};
use crate::batch::rigid::overflow;
use crate::error::Error;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::rigid::RigidTransform;
use crate::se3;
use crate::so3::{B_SERIES, C_SERIES, SERIES_LIMIT};
use crate::Rotation;
use pulp::Simd;

type Q<S, T> = [V<S, T>; 4];
type P<S, T> = [V<S, T>; 3];
type X<S, T> = [V<S, T>; 7];

#[inline(always)]
fn xf<T: Real>(a: [T; 7]) -> RigidTransform<T> {
    RigidTransform::from_array_unchecked(a)
}

#[inline(always)]
fn rot<T: Real>(q: [T; 4]) -> Rotation<T> {
    Rotation::from_quaternion_unchecked(Quaternion::from_array(q))
}

/// The quaternion and the translation of a transform's registers.
#[inline(always)]
fn split<S: Simd, T: Real>(x: X<S, T>) -> (Q<S, T>, P<S, T>) {
    ([x[0], x[1], x[2], x[3]], [x[4], x[5], x[6]])
}

/// A transform's registers from its quaternion and translation.
#[inline(always)]
fn join<S: Simd, T: Real>(q: Q<S, T>, t: P<S, T>) -> X<S, T> {
    [q[0], q[1], q[2], q[3], t[0], t[1], t[2]]
}

/// `a + b`, componentwise, as `vec3::add`.
#[inline(always)]
fn add3<S: Simd, T: Real>(a: P<S, T>, b: P<S, T>) -> P<S, T> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `q*`, the inverse rotation's quaternion.
#[inline(always)]
fn conj<S: Simd, T: Real>([w, x, y, z]: Q<S, T>) -> Q<S, T> {
    [w, -x, -y, -z]
}

/// Lanes whose every component is finite (one test on the sum: a lane whose finite sum
/// overflows goes to the scalar path, which tests the components).
#[inline(always)]
fn finite<S: Simd, T: Real, const N: usize>(v: [V<S, T>; N]) -> M<S, T> {
    super::lanes::sum(v).is_finite()
}

/// The scalar reference of a checked kernel: `r`, or [`Error::Overflow`] of `what` where `r`
/// is not finite although every input is (as the batch's checked maps report it).
#[inline(always)]
fn checked<T: Real, const N: usize>(r: [T; N], inputs: &[(&str, &[T])], what: &'static str) -> Result<[T; N], Error> {
    if r.iter().all(|c| c.is_finite()) || !inputs.iter().all(|(_, v)| v.iter().all(|c| c.is_finite())) {
        Ok(r)
    } else {
        Err(overflow(what, inputs))
    }
}

/// `batch::rigid::compose`: `(q_a q_b` renormalised, `R_a t_b + t_a)` ([`RigidTransform`]'s `Mul`).
pub(crate) struct Compose;
impl<T: Real> Kernel2<T> for Compose {
    type A = [T; 7];
    type B = [T; 7];
    type O = [T; 7];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, a: X<S, T>, b: X<S, T>) -> (X<S, T>, M<S, T>) {
        let ((qa, ta), (qb, tb)) = (split(a), split(b));
        let t = add3(rotate(qa, tb), ta);
        (join(renormalize_product(hamilton(qa, qb)), t), finite(t))
    }
    #[inline(always)]
    fn scalar(&self, a: [T; 7], b: [T; 7]) -> Result<[T; 7], Error> {
        checked((xf(a) * xf(b)).to_array(), &[("a", &a), ("b", &b)], "compose")
    }
}

/// `batch::rigid::compose_rotation_transform`: `(q_r q` renormalised, `R_r t)` (`Rotation * RigidTransform`).
pub(crate) struct ComposeRotationTransform;
impl<T: Real> Kernel2<T> for ComposeRotationTransform {
    type A = [T; 4];
    type B = [T; 7];
    type O = [T; 7];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, r: Q<S, T>, x: X<S, T>) -> (X<S, T>, M<S, T>) {
        let (q, t) = split(x);
        let t = rotate(r, t);
        (join(renormalize_product(hamilton(r, q)), t), finite(t))
    }
    #[inline(always)]
    fn scalar(&self, r: [T; 4], t: [T; 7]) -> Result<[T; 7], Error> {
        checked((rot(r) * xf(t)).to_array(), &[("r", &r), ("t", &t)], "compose")
    }
}

/// `batch::rigid::compose_transform_rotation`: `(q q_r` renormalised, `t)` (`RigidTransform * Rotation`).
pub(crate) struct ComposeTransformRotation;
impl<T: Real> Kernel2<T> for ComposeTransformRotation {
    type A = [T; 7];
    type B = [T; 4];
    type O = [T; 7];
    #[inline(always)]
    fn lanes<S: Simd>(&self, s: S, x: X<S, T>, r: Q<S, T>) -> (X<S, T>, M<S, T>) {
        let (q, t) = split(x);
        (join(renormalize_product(hamilton(q, r)), t), M::yes(s))
    }
    #[inline(always)]
    fn scalar(&self, t: [T; 7], r: [T; 4]) -> Result<[T; 7], Error> {
        Ok((xf(t) * rot(r)).to_array())
    }
}

/// `batch::rigid::apply`: `R p + t` ([`RigidTransform::apply`]).
pub(crate) struct Apply;
impl<T: Real> Kernel2<T> for Apply {
    type A = [T; 7];
    type B = [T; 3];
    type O = [T; 3];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, x: X<S, T>, p: P<S, T>) -> (P<S, T>, M<S, T>) {
        let (q, t) = split(x);
        let r = add3(rotate(q, p), t);
        (r, finite(r))
    }
    #[inline(always)]
    fn scalar(&self, t: [T; 7], p: [T; 3]) -> Result<[T; 3], Error> {
        checked(xf(t).apply(p), &[("t", &t), ("p", &p)], "apply")
    }
}

/// `batch::rigid::apply_inverse`: `Rᵀ (p − t)` ([`RigidTransform::apply_inverse`]); lanes
/// where `p − t` overflows take the scalar method's halved form.
pub(crate) struct ApplyInverse;
impl<T: Real> Kernel2<T> for ApplyInverse {
    type A = [T; 7];
    type B = [T; 3];
    type O = [T; 3];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, x: X<S, T>, p: P<S, T>) -> (P<S, T>, M<S, T>) {
        let (q, t) = split(x);
        let d = [p[0] - t[0], p[1] - t[1], p[2] - t[2]];
        let r = rotate(conj(q), d);
        (r, finite(d) & finite(r))
    }
    #[inline(always)]
    fn scalar(&self, t: [T; 7], p: [T; 3]) -> Result<[T; 3], Error> {
        checked(xf(t).apply_inverse(p), &[("t", &t), ("p", &p)], "apply_inverse")
    }
}

/// `batch::rigid::inverse`: `(q*, −R* t)` ([`RigidTransform::inverse`]).
pub(crate) struct Inverse;
impl<T: Real> Kernel1<T> for Inverse {
    type A = [T; 7];
    type O = [T; 7];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, x: X<S, T>) -> (X<S, T>, M<S, T>) {
        let (q, t) = split(x);
        let inv = conj(q);
        let r = rotate(inv, t);
        let t = [-r[0], -r[1], -r[2]];
        (join(inv, t), finite(t))
    }
    #[inline(always)]
    fn scalar(&self, t: [T; 7]) -> Result<[T; 7], Error> {
        checked(xf(t).inverse().to_array(), &[("t", &t)], "inverse")
    }
}

/// Lanes whose three components are below [`se3`]'s rescaling bound of its linear maps.
#[inline(always)]
fn linear_ok<S: Simd, T: Real>(v: P<S, T>) -> M<S, T> {
    max_abs(v).lt(V::splat(v[0].simd(), se3::linear_limit::<T>()))
}

/// From this many elements on the exponential-coordinate maps run on rayon's threads
/// (~15 ns an element on one core: a two-thread batch of 8 Ki elements took longer than one
/// thread, of 16 Ki a little less, in Python on this 2-core machine under load); the algebraic
/// kernels keep [`crate::batch::PARALLEL_THRESHOLD`] (two threads were no faster than one up to
/// 64 Ki elements there).
const EXP_LOG_PARALLEL_FROM: usize = 16 * 1024;

/// `c₁ = b(θ) = (θ − sin θ)/θ³` of `so3`: its series below `θ = 2`, else the closed form with
/// `sin θ = 2 sin(θ/2) cos(θ/2)` (no cancellation there).
#[inline(always)]
fn coeff_b<S: Simd, T: Real>(theta: V<S, T>, sin_half: V<S, T>, cos_half: V<S, T>) -> V<S, T> {
    let series = horner(theta * theta, &B_SERIES);
    let sin = theta.lit(2.0) * sin_half * cos_half;
    let closed = (theta - sin) / (theta * theta * theta);
    theta.lt(theta.lit(SERIES_LIMIT)).select(series, closed)
}

/// `batch::rigid::from_exp_coords`: `Exp([ω, v]) = ([cos(θ/2), sinc(θ/2)/2 ω]`, renormalised
/// as `Rotation::from_product`, `v + a ω×v + b ω×(ω×v))` with `a = ½ sinc²(θ/2)`, `b = c₁(θ)`
/// ([`se3::exp`]).
pub(crate) struct FromExpCoords;
impl<T: Real> Kernel1<T> for FromExpCoords {
    const PARALLEL_FROM: usize = EXP_LOG_PARALLEL_FROM;
    type A = [T; 6];
    type O = [T; 7];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, xi: [V<S, T>; 6]) -> (X<S, T>, M<S, T>) {
        let (w, v) = ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]]);
        let (theta, ok_norm) = norm_accurate(w);
        let half = theta * theta.lit(0.5);
        let (sh, ch, ok_trig) = sin_cos(half);
        let sinc = sinc_with(half, sh);
        let k = sinc * half.lit(0.5);
        let q = [ch, w[0] * k, w[1] * k, w[2] * k];
        // Rotation::from_product, as in the rotation-vector kernel
        let n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
        let one = n2.lit(1.0);
        let off = (n2 - one).abs();
        let f = off.le(V::splat(n2.simd(), T::lit(2.0) * T::epsilon())).select(one, (n2.lit(3.0) - n2) * n2.lit(0.5));
        let near = off.le(V::splat(n2.simd(), T::epsilon().sqrt() * T::lit(0.125)));
        let (a, b) = (sinc * sinc * sinc.lit(0.5), coeff_b(theta, sh, ch));
        let wv = cross(w, v);
        let wwv = cross(w, wv);
        let t = [v[0] + a * wv[0] + b * wwv[0], v[1] + a * wv[1] + b * wwv[1], v[2] + a * wv[2] + b * wwv[2]];
        let small = theta.le(theta.lit(se3::LARGE));
        (join(scale(q, f), t), ok_norm & ok_trig & near & small & linear_ok(v) & finite(t))
    }
    #[inline(always)]
    fn scalar(&self, xi: [T; 6]) -> Result<[T; 7], Error> {
        checked(se3::exp(xi)?.to_array(), &[("xi", &xi)], "from_exp_coords")
    }
}

/// `c(θ) = (1 − (θ/2) cot(θ/2))/θ²` of `J_l⁻¹`: its series below `θ = 2`, else the closed
/// form with `cot(θ/2) = w/‖u‖` from the quaternion, as [`se3::log`].
#[inline(always)]
fn coeff_c<S: Simd, T: Real>(theta: V<S, T>, half: V<S, T>, w: V<S, T>, n: V<S, T>) -> V<S, T> {
    let series = horner(theta * theta, &C_SERIES);
    let closed = (theta.lit(1.0) - half * w / n) / (theta * theta);
    theta.lt(theta.lit(SERIES_LIMIT)).select(series, closed)
}

/// `batch::rigid::as_exp_coords`: on the canonical quaternion (`w ≥ 0`, ties broken on
/// `x, y, z`), `ω = 2 atan2(‖u‖, w) u/‖u‖`, `v = t − ½ ω×t + c ω×(ω×t)` ([`se3::log`]).
pub(crate) struct AsExpCoords;
impl<T: Real> Kernel1<T> for AsExpCoords {
    const PARALLEL_FROM: usize = EXP_LOG_PARALLEL_FROM;
    type A = [T; 7];
    type O = [T; 6];
    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, x: X<S, T>) -> ([V<S, T>; 6], M<S, T>) {
        let ([w, ux, uy, uz], p) = split(x);
        let zero = w.lit(0.0);
        // the first non-zero component decides the sign, as Rotation::canonical
        let neg = w.lt(zero) | (w.eq(zero) & (ux.lt(zero) | (ux.eq(zero) & (uy.lt(zero) | (uy.eq(zero) & uz.lt(zero))))));
        let [w, ux, uy, uz] = xor_signs([w, ux, uy, uz], neg.select(w.lit(-0.0), zero));
        let u = [ux, uy, uz];
        let (n, ok_norm) = norm(u);
        let is_zero = n.eq(zero);
        let half = atan2(n, w);
        let theta = half + half;
        let k = is_zero.select(zero, theta / n);
        let om = [u[0] * k, u[1] * k, u[2] * k];
        let c = coeff_c(theta, half, w, n);
        let op = cross(om, p);
        let oop = cross(om, op);
        let h = p[0].lit(0.5);
        let v = [p[0] - h * op[0] + c * oop[0], p[1] - h * op[1] + c * oop[1], p[2] - h * op[2] + c * oop[2]];
        let v = [is_zero.select(p[0], v[0]), is_zero.select(p[1], v[1]), is_zero.select(p[2], v[2])];
        let om = [is_zero.select(zero, om[0]), is_zero.select(zero, om[1]), is_zero.select(zero, om[2])];
        ([om[0], om[1], om[2], v[0], v[1], v[2]], ok_norm & linear_ok(p) & finite(v))
    }
    #[inline(always)]
    fn scalar(&self, t: [T; 7]) -> Result<[T; 6], Error> {
        checked(se3::log(xf(t)), &[("t", &t)], "as_exp_coords")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::batch::Append;
    use crate::simd::{set_level, Level};

    /// The transforms' kernels leave no lane unchecked: a batch with overflowing,
    /// non-finite and huge elements among ordinary ones gives the scalar path's results
    /// and errors (the level is set per process, so this test only reads it).
    #[test]
    fn special_lanes_take_the_scalar_path() {
        let _ = set_level(Level::detected());
        let mut xi: Vec<[f64; 6]> = (0..40).map(|i| [0.1 * i as f64, -0.2, 0.3, 1.0, 2.0, -3.0]).collect();
        xi[7] = [1e6, 0.0, 0.0, 1.0, 0.0, 0.0]; // beyond the large-angle switch
        xi[9] = [0.0; 6];
        xi[11] = [1e-200, 0.0, 0.0, 1e300, 0.0, 0.0]; // tiny norm, a rescaled translation
        let mut out = Vec::new();
        crate::batch::rigid::from_exp_coords(&xi, Append::new(&mut out, xi.len())).unwrap();
        for (i, (x, o)) in xi.iter().zip(&out).enumerate() {
            let want = se3::exp(*x).unwrap();
            if i == 7 || i == 11 {
                assert_eq!(*o, want.to_array(), "{i}: the scalar method's result");
            } else {
                assert!(xf(*o).approx_eq(want, 1e-14, 1e-14), "{i}: {o:?} vs {want:?}");
            }
        }
        xi[20][4] = f64::NAN;
        let e = crate::batch::rigid::from_exp_coords(&xi, &mut out[..]).unwrap_err();
        assert_eq!(e.index(), Some(20), "{e}");
    }
}
