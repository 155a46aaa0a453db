//! The Slerp lane kernel: [`Rotation::slerp`]'s midpoint form `m cos φ + t sin φ` with its
//! cases as masks — `h = 0`, `h = 1` and `Ω = 0` select an end exactly — and the far
//! parameters (`h < −4` or `h > 5`, the scalar method's own far form) and the lanes whose
//! norms are not summed directly go to the scalar method.

use super::math::{atan2, sin_cos};
use super::rotation::{direct_norm_ok, from_product};
use super::run::Kernel3;
use super::lanes::{max_abs, minus, plus, scale, sum_squares, xor_signs};
use super::{M, V};
use crate::error::Error;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::Rotation;
use pulp::Simd;

type Q<S, T> = [V<S, T>; 4];

/// `batch::slerp` ([`Rotation::slerp`]).
pub(crate) struct Slerp;
impl<T: Real> Kernel3<T> for Slerp {
    type A = [T; 4];
    type B = [T; 4];
    type C = T;
    type O = [T; 4];
    /// Slerp costs ~20–30 ns an element in lanes; two threads paid off from 3·10⁴ elements
    /// in the scaling run of bench/README.md, the cheaper kernels only from ~10⁵.
    const PARALLEL_FROM: usize = 16 * 1024;

    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, q0: Q<S, T>, b: Q<S, T>, h: V<S, T>) -> (Q<S, T>, M<S, T>) {
        let zero = h.lit(0.0);
        let one = h.lit(1.0);
        // the short way: q1 on q0's side
        let dot = q0[0] * b[0] + q0[1] * b[1] + q0[2] * b[2] + q0[3] * b[3];
        let sign = dot.lt(zero).select(h.lit(-0.0), zero);
        let q1 = xor_signs(b, sign);
        let d = minus(q1, q0);
        let a = plus(q0, q1);
        let (d2, a2) = (sum_squares(d), sum_squares(a));
        let d_zero = max_abs(d).eq(zero);
        let norms_ok = (direct_norm_ok(d2) | d_zero) & direct_norm_ok(a2);
        let (dn, an) = (d2.sqrt(), a2.sqrt());
        let omega = h.lit(2.0) * atan2(dn, an);
        // The midpoint form, as the scalar method: r = m cos φ + t sin φ, φ = (h − ½)Ω, in the
        // frame of m = (q0 + q1)/a and t = (q1 − q0)/d (one sine and cosine where the two sine
        // weights took three; see `Rotation::slerp`).
        let (sp, cp, ok_h) = sin_cos((h - h.lit(0.5)) * omega);
        let (q, near) = from_product(plus(scale(a, cp / an), scale(d, sp / dn)));
        // the exact ends
        let at0 = h.eq(zero) | omega.eq(zero);
        let at1 = h.eq(one);
        let mut out = q;
        for (o, (a, b)) in out.iter_mut().zip(q0.into_iter().zip(q1)) {
            *o = at0.select(a, at1.select(b, *o));
        }
        let in_range = h.lit(-4.0).le(h) & h.le(h.lit(5.0));
        let ok = norms_ok & ((ok_h & near & in_range) | at0 | at1);
        (out, ok)
    }

    #[inline(always)]
    fn scalar(&self, a: [T; 4], b: [T; 4], h: T) -> Result<[T; 4], Error> {
        let r = |q| Rotation::from_quaternion_unchecked(Quaternion::from_array(q));
        Ok(r(a).slerp(r(b), h).to_array())
    }
}
