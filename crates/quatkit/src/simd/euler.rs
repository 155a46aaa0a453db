//! The Euler-angle lane kernels of 3-axis sequences: [`FromEuler`] (angles → quaternion) and
//! [`ToEuler`] (the direct method of Bernardes & Viollet, 2022; see
//! [`crate::convert::euler`]). The sequence is the same for a whole batch, so its axes are
//! resolved once and every lane runs the same arms of the scalar method's formula
//! ([`axis_quaternion`], [`times_axis`] are shared with it), with [`super::math`]'s `sin_cos`
//! and `atan2` in place of libm's.
//!
//! Lanes the vector formula does not take go to the scalar method: angles beyond the
//! reduction range of `sin_cos`, and for `to_euler` the lanes where either `hypot` argument
//! pair has a sum of squares outside [`direct_norm_ok`]'s range — that includes every exact
//! gimbal lock (a zero pair), so locks are decided, set and counted by the scalar method only.

use super::math::{atan2, sin_cos};
use super::rotation::{direct_norm_ok, from_product};
use super::run::Kernel1;
use super::{M, V};
use crate::convert::euler::{axis_quaternion, half_pi_lo, tau_parts, times_axis, EulerSequence, SolvedAxes};
use crate::error::Error;
use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::Rotation;
use core::sync::atomic::{AtomicUsize, Ordering};
use pulp::Simd;

type Q<S, T> = [V<S, T>; 4];
type P<S, T> = [V<S, T>; 3];

/// `batch::from_euler` for a 3-axis sequence: the product of the three axis rotations,
/// renormalised as `Rotation::from_product` ([`Rotation::from_euler`]).
pub(crate) struct FromEuler {
    pub seq: EulerSequence,
}

impl<T: Real> Kernel1<T> for FromEuler {
    type A = [T; 3];
    type O = [T; 4];
    /// Three `sin_cos` per element: as heavy as Slerp, which two threads sped up from
    /// 3·10⁴ elements (bench/README.md).
    const PARALLEL_FROM: usize = 16 * 1024;

    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, a: P<S, T>) -> (Q<S, T>, M<S, T>) {
        let axes = self.seq.axes();
        let half = a[0].lit(0.5);
        let (s, c, ok0) = sin_cos(a[0] * half);
        let mut q = axis_quaternion(axes[0], c, s, a[0].lit(0.0));
        let mut ok = ok0;
        for n in 1..3 {
            let (s, c, ok_n) = sin_cos(a[n] * half);
            q = times_axis(q, axes[n], c, s, self.seq.is_intrinsic());
            ok = ok & ok_n;
        }
        let (q, near) = from_product(q);
        (q, ok & near)
    }

    #[inline(always)]
    fn scalar(&self, a: [T; 3]) -> Result<[T; 4], Error> {
        Ok(Rotation::from_euler_seq(self.seq, &a)?.to_array())
    }
}

/// `batch::to_euler` ([`Rotation::to_euler_seq`]); the scalar method counts the gimbal
/// locks in `locks` (every lock lane goes to it).
pub(crate) struct ToEuler<'a> {
    seq: EulerSequence,
    /// `seq`'s axes, resolved once for the batch.
    axes: SolvedAxes,
    locks: &'a AtomicUsize,
}

impl<'a> ToEuler<'a> {
    /// The kernel of a 3-axis `seq`, counting locks in `locks`.
    pub(crate) fn new(seq: EulerSequence, locks: &'a AtomicUsize) -> Self {
        ToEuler { seq, axes: SolvedAxes::of(seq), locks }
    }
}

/// `x` wrapped into `(−π, π]` as the scalar `wrap`, by selects.
#[inline(always)]
fn wrap<S: Simd, T: Real>(x: V<S, T>) -> V<S, T> {
    let (hi, lo) = tau_parts::<T>();
    let (hi, lo) = (V::splat(x.simd(), hi), V::splat(x.simd(), lo));
    let pi = V::splat(x.simd(), T::PI());
    let above = pi.lt(x);
    let below = x.le(-pi);
    above.select((x - hi) - lo, below.select((x + hi) + lo, x))
}

impl<T: Real> Kernel1<T> for ToEuler<'_> {
    type A = [T; 4];
    type O = [T; 3];
    /// Three `atan2` per element (see [`FromEuler::PARALLEL_FROM`]).
    const PARALLEL_FROM: usize = 16 * 1024;

    #[inline(always)]
    fn lanes<S: Simd>(&self, _: S, q: Q<S, T>) -> (P<S, T>, M<S, T>) {
        let SolvedAxes { proper, intrinsic, .. } = self.axes;
        let w = q[0];
        let eps = w.lit(self.axes.eps);
        let [a, b, c, d] = self.axes.direct_arguments(q, eps);
        let (ab2, cd2) = (a * a + b * b, c * c + d * d);
        // a zero pair is a gimbal lock, a tiny one would lose digits to underflow: scalar
        let ok = direct_norm_ok(ab2) & direct_norm_ok(cd2);
        let two = w.lit(2.0);
        let mut beta = two * atan2(cd2.sqrt(), ab2.sqrt());
        let half_sum = atan2(b, a);
        let half_diff = atan2(d, c);
        let first = half_sum - half_diff;
        let mut third = half_sum + half_diff;
        if !proper {
            beta = (beta - V::splat(w.simd(), T::FRAC_PI_2())) - V::splat(w.simd(), half_pi_lo::<T>());
            third = third * eps;
        }
        let (first, third) = (wrap(first), wrap(third));
        let angles = if intrinsic { [third, beta, first] } else { [first, beta, third] };
        (angles, ok)
    }

    #[inline(always)]
    fn scalar(&self, q: [T; 4]) -> Result<[T; 3], Error> {
        let e = Rotation::from_quaternion_unchecked(Quaternion::from_array(q)).to_checked_euler(self.seq);
        if e.gimbal_lock {
            self.locks.fetch_add(1, Ordering::Relaxed);
        }
        Ok(e.angles)
    }
}
