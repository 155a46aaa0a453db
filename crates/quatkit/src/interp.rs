//! Interpolation between two rotations (the lecture's trajectories): Lerp, Nlerp, Slerp.
//!
//! * [`Rotation::lerp`] — the lecture's `Lerp(q0, q1, h) = f/‖f‖`, `f = q0(1 − h) + q1 h`,
//!   taken literally: it follows the quaternions given, so it may take the long way round,
//!   and its angular speed is not constant.
//! * [`Rotation::nlerp`] — the same on the shortest path (`q1` flipped when `q0·q1 < 0`).
//! * [`Rotation::slerp`] — constant angular speed on the shortest path:
//!   `Slerp(q0, q1, h) = (q1 q0*)^h q0`, equal to the sin-weights form
//!   `[sin((1−h)Ω) q0 + sin(hΩ) q1] / sin Ω` and evaluated in the midpoint form
//!   `m cos φ + t sin φ`: `m = (q0 + q1)/|q0 + q1|` and `t = (q1 − q0)/|q1 − q0|` are the
//!   arc's midpoint and its unit tangent there, `Ω/2 = atan2(|q1 − q0|, |q1 + q0|)` and
//!   `φ = (h − ½)Ω`. One angle, no `sin Ω` to divide by, so it is exact to rounding at every
//!   separation (no switch to Lerp for nearly equal inputs), and on the shortest path
//!   `Ω ≤ π/2`, so nearly opposite rotations are well-conditioned too. Its error is first order
//!   in that of `Ω` (`|h − ½|` times it), which the sine weights cancel near the ends: against
//!   mpmath 3.6e-16 rad where they gave 3.1e-16, for a third of the sines.

use crate::error::{Error, Num};
use crate::quaternion::Quaternion;
use crate::convert::rotvec::log_unit;
use crate::metric::aligned;
use crate::real::Real;
use crate::Rotation;

impl<T: Real> Rotation<T> {
    /// The lecture's Lerp: `f(q0, q1, h)/‖f‖` with `f = q0(1 − h) + q1 h`, exactly as the
    /// stored quaternions are (no shortest-path flip). For nearly opposite quaternions
    /// (`q1 ≈ −q0`, the same rotation) `f` nearly vanishes around `h = 1/2` and the result
    /// swings through a long detour: that is the lecture's Lerp, use `nlerp`/`slerp` instead.
    ///
    /// Any finite `h` works (far outside `[0, 1]` too: the blend is normalised overflow-safely),
    /// and the result is unit to 2 ulp.
    ///
    /// # Errors
    /// [`Error::ZeroQuaternion`] where `f = 0`: `q1 = −q0` at `h = 1/2`. Use
    /// [`nlerp`](Self::nlerp) or [`slerp`](Self::slerp), which take the shortest path.
    /// [`Error::NonFinite`] where `f` is not finite (a non-finite `h`).
    pub fn lerp(self, other: Self, h: T) -> Result<Self, Error> {
        let f = blend(self.quaternion(), other.quaternion(), h);
        if !f.is_finite() {
            return Err(Error::NonFinite { what: "lerp", value: format!("h = {}", Num(h)) });
        }
        match f.unit_or_none() {
            Some(u) => Ok(Rotation::from_quaternion_unchecked(u)),
            None => Err(Error::ZeroQuaternion { what: "lerp (q1 = -q0 at h = 1/2)" }),
        }
    }

    /// Normalised linear interpolation on the shortest path, unit to 2 ulp. Never fails for a
    /// finite `h`: after the flip, `‖f‖ ≥ 1/√2` for `h ∈ [0, 1]`, and outside it `f` is zero
    /// only where `q0 = q1` (then the result is `q0`).
    pub fn nlerp(self, other: Self, h: T) -> Self {
        let (q0, q1) = aligned(self, other);
        let f = blend(q0, q1, h);
        match f.is_finite().then(|| f.unit_or_none()).flatten() {
            Some(u) => Rotation::from_quaternion_unchecked(u),
            None if f.is_finite() => Rotation::from_quaternion_unchecked(q0),
            None => Rotation::from_quaternion_unchecked(f),
        }
    }

    /// Spherical linear interpolation on the shortest path, `h ∈ [0, 1]` (other `h`
    /// extrapolate along the same great circle). `slerp(r0, r1, 0) = r0` and
    /// `slerp(r0, r1, 1) = ±r1` exactly; the result is unit to 2 ulp for every finite `h`,
    /// `slerp(identity, r, 1e300)` included. Evaluated in the midpoint form (the module's
    /// docs): one sine and cosine of `(h − ½)Ω`; far outside `[−4, 5]` the tangent form
    /// `q0 cos(hΩ) + u sin(hΩ)` takes over, its unit tangent `u` formed without cancellation.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let a = Rotation::<f64>::identity();
    /// let b = Rotation::from_axis_angle([0.0, 0.0, 1.0], 2.0).unwrap();
    /// let mid = a.slerp(b, 0.25);
    /// assert!((mid.angle() - 0.5).abs() < 1e-15);
    /// assert!(a.slerp(b, 1e300).norm_error().abs() <= 2.0 * f64::EPSILON);
    /// ```
    pub fn slerp(self, other: Self, h: T) -> Self {
        let (q0, q1) = aligned(self, other);
        if h == T::zero() {
            return Rotation::from_quaternion_unchecked(q0);
        }
        if h == T::one() {
            return Rotation::from_quaternion_unchecked(q1);
        }
        // Ω: the angle between q0 and q1 as 4-vectors, half the rotation angle between them.
        let d = q1 - q0;
        let a = q0 + q1;
        let (dn, an) = (d.norm(), a.norm());
        let omega = T::lit(2.0) * dn.atan2(an);
        if omega == T::zero() {
            return Rotation::from_quaternion_unchecked(q0);
        }
        if h < T::lit(-4.0) || h > T::lit(5.0) {
            return Rotation::from_product(far_slerp(q0, d, omega, h));
        }
        // The midpoint form: with m = (q0 + q1)/a and t = (q1 − q0)/d (a = |q0 + q1|,
        // d = |q1 − q0|, orthogonal unit vectors for unit q0, q1), q0 = m cos(Ω/2) − t sin(Ω/2)
        // and q1 = m cos(Ω/2) + t sin(Ω/2), so the point hΩ along the arc from q0 is
        // m cos φ + t sin φ, φ = (h − ½)Ω: the sin-weights form's value from one angle (one
        // sincos where the two weights took three sines). Each term keeps its relative accuracy,
        // so the result is a few ulp from the arc at every separation, and exactly the
        // normalised midpoint at h = ½.
        let phi = (h - T::lit(0.5)) * omega;
        let (s, c) = phi.sin_cos();
        Rotation::from_product(a * (c / an) + d * (s / dn))
    }

    /// Slerp in the lecture's power form, `(q1 q0*)^h q0`, evaluated through the rotation
    /// vector of `q1 q0*`: `Exp(h Log(q1 q0*)) q0` (shortest path). Equal to
    /// [`slerp`](Self::slerp) up to rounding; kept to show and test the identity.
    pub fn slerp_power(self, other: Self, h: T) -> Self {
        let (q0, q1) = aligned(self, other);
        // q1 q0* has scalar part q0·q1 ≥ 0: its logarithm is the short way (a half turn
        // exactly keeps the direction it is given, as the midpoint form does).
        let delta = log_unit(q1 * q0.conj());
        let step = Rotation::from_rotvec_unchecked([delta[0] * h, delta[1] * h, delta[2] * h]);
        step * Rotation::from_quaternion_unchecked(q0)
    }
}

/// `q0 (1 − h) + q1 h`, overflow-safe for huge `|h|`: then `q0 + (q1 − q0) h` scaled by 2^-k.
#[inline]
fn blend<T: Real>(q0: Quaternion<T>, q1: Quaternion<T>, h: T) -> Quaternion<T> {
    let f = q0.lerp(q1, h);
    if f.is_finite() || !h.is_finite() {
        return f;
    }
    // |h| near the largest float: (1 − h) or the sum overflows; the direction of the blend is
    // that of (q0 + (q1 − q0) h)/|h| = q0/|h| + (q1 − q0) sign(h)
    let d = q1 - q0;
    d * h.signum() + q0 / h.abs()
}

/// Slerp for `h` far outside `[0, 1]`: `q0 cos(hΩ) + u sin(hΩ)` with the unit tangent
/// `u = (q1 − q0 cos Ω)/sin Ω = (d + 2 sin²(Ω/2) q0)/sin Ω` (`d = q1 − q0`, `0 < Ω ≤ π/2`), one
/// angle `hΩ` for both weights (the sine-weights form takes two, which stop cancelling
/// exactly when `h` is large). `hΩ` is halved, then doubled back, if it overflows.
#[cold]
fn far_slerp<T: Real>(q0: Quaternion<T>, d: Quaternion<T>, omega: T, h: T) -> Quaternion<T> {
    let s_half = (omega * T::lit(0.5)).sin();
    let u = (d + q0 * (T::lit(2.0) * s_half * s_half)) / omega.sin();
    let x = h * omega;
    let (s, c) = if x.is_finite() {
        x.sin_cos()
    } else {
        let (s, c) = (h * T::lit(0.5) * omega).sin_cos();
        (T::lit(2.0) * s * c, (c - s) * (c + s))
    };
    let r = q0 * c + u * s;
    if r.is_finite() {
        r.unit_or_none().unwrap_or(q0)
    } else {
        r // an infinite h
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Quaternion;
    type R = Rotation<f64>;

    #[test]
    fn slerp_is_the_lecture_power_form() {
        let a = R::from_rotvec([0.1, 0.5, -0.3]).unwrap();
        let b = R::from_rotvec([-1.0, 2.0, 0.7]).unwrap();
        for h in [0.0, 0.1, 0.5, 0.77, 1.0] {
            let s = a.slerp(b, h);
            let lit = (b.quaternion() * a.quaternion().conj()).powf(h) * a.quaternion();
            let lit = R::from_quaternion(lit).unwrap();
            assert!(s.angle_to(lit) < 1e-15, "h = {h}");
            assert!(s.angle_to(a.slerp_power(b, h)) < 1e-15);
        }
        assert_eq!(a.slerp(b, 0.0), a);
    }

    #[test]
    fn lerp_without_flip_can_fail_and_nlerp_cannot() {
        let a = R::from_rotvec([0.3, 0.0, 0.0]).unwrap();
        let minus_a = R::from_quaternion_unchecked(-a.quaternion());
        assert!(matches!(a.lerp(minus_a, 0.5), Err(Error::ZeroQuaternion { .. })));
        assert!(a.nlerp(minus_a, 0.5).angle_to(a) < 1e-15);
        assert!(a.slerp(minus_a, 0.5).angle_to(a) == 0.0);
        let q = Quaternion::new(1.0, 0.0, 0.0, 0.0);
        assert_eq!(q.lerp(-q, 0.5), Quaternion::zero());
    }
}
