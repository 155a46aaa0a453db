//! [`Rotation<T>`]: a unit quaternion used as a rotation of 3-space.
//!
//! Active convention: a rotation moves vectors, `p' = q p q*`. Composition reads like
//! the lecture: `q1 * q0` is "`q0` first, then `q1`", because
//! `q1 (q0 p q0*) q1* = (q1 q0) p (q1 q0)*`.
//!
//! Conversions live in [`crate::convert`], distances in [`crate::metric`],
//! interpolation in [`crate::interp`] and random sampling in [`crate::random`].

use crate::error::{check_finite, Error};
use crate::quaternion::Quaternion;
use crate::real::{vec3, Real};
use core::ops::{Mul, MulAssign};

/// A rotation of 3-space, stored as a unit quaternion `q = [cos θ/2, sin θ/2 k̂]`.
///
/// `q` and `−q` are the same rotation (the double cover): [`PartialEq`] compares the stored
/// quaternions exactly, [`Rotation::same_rotation`] and [`Rotation::approx_eq`] compare
/// rotations.
///
/// ```
/// use quatkit::Rotation;
/// use std::f64::consts::FRAC_PI_2;
/// let quarter_z = Rotation::from_axis_angle([0.0, 0.0, 1.0], FRAC_PI_2).unwrap();
/// let p = quarter_z.apply([1.0, 0.0, 0.0]);
/// assert!(p[0].abs() < 1e-15 && (p[1] - 1.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct Rotation<T> {
    q: Quaternion<T>,
}

impl<T: Real> Default for Rotation<T> {
    fn default() -> Self {
        Rotation::identity()
    }
}

impl<T: Real> Rotation<T> {
    /// The identity rotation `[1, 0]`.
    #[inline]
    pub fn identity() -> Self {
        Rotation { q: Quaternion::identity() }
    }

    /// The rotation of the unit quaternion `q/‖q‖`. A `q` whose norm is already 1 to within
    /// one ulp is kept bit for bit (dividing it by its rounded norm would only add rounding),
    /// so unit data round-trips exactly.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroQuaternion`], as [`Quaternion::normalize`].
    ///
    /// ```
    /// use quatkit::{Quaternion, Rotation};
    /// let r = Rotation::from_quaternion(Quaternion::new(2.0, 0.0, 0.0, 0.0)).unwrap();
    /// assert_eq!(r, Rotation::identity());
    /// ```
    pub fn from_quaternion(q: Quaternion<T>) -> Result<Self, Error> {
        check_finite("rotation from quaternion", &q.to_array())?;
        let n = q.norm();
        if n == T::zero() {
            return Err(Error::ZeroQuaternion { what: "rotation from quaternion" });
        }
        Ok(Self::from_nearly_unit(q, n))
    }

    /// `q` itself when its norm `n` is 1 to within one ulp, else `q / n`.
    #[inline]
    pub(crate) fn from_nearly_unit(q: Quaternion<T>, n: T) -> Self {
        if (n - T::one()).abs() <= T::epsilon() {
            Rotation { q }
        } else {
            Rotation { q: q / n }
        }
    }

    /// Wraps `q` as it is. The caller promises `‖q‖ = 1` (to rounding); other methods
    /// assume it and give meaningless results otherwise.
    #[inline]
    pub fn from_quaternion_unchecked(q: Quaternion<T>) -> Self {
        Rotation { q }
    }

    /// The unit quaternion.
    #[inline]
    pub fn quaternion(self) -> Quaternion<T> {
        self.q
    }

    /// The unit quaternion as `[w, x, y, z]`.
    #[inline]
    pub fn to_array(self) -> [T; 4] {
        self.q.to_array()
    }

    /// Rotates `p` by the two-cross-product form of `q p q*`:
    /// `t = 2 v × p`, `p' = p + s t + v × t` (15 multiplications).
    ///
    /// Equal, up to rounding, to [`apply_sandwich`](Self::apply_sandwich),
    /// [`apply_expanded`](Self::apply_expanded) and the matrix of [`Rotation::to_matrix`].
    #[inline]
    pub fn apply(self, p: [T; 3]) -> [T; 3] {
        let v = self.q.vector();
        let t = vec3::scale(vec3::cross(v, p), T::lit(2.0));
        vec3::add(vec3::add(p, vec3::scale(t, self.q.w)), vec3::cross(v, t))
    }

    /// Rotates `p` literally as the lecture first writes it: `p' = q [0, p] q*`,
    /// two Hamilton products. Returns the whole quaternion `p'` so that its scalar part
    /// (zero, up to rounding) can be checked.
    #[inline]
    pub fn apply_sandwich(self, p: [T; 3]) -> Quaternion<T> {
        self.q * Quaternion::from_vector(p) * self.q.conj()
    }

    /// Rotates `p` by the lecture's expanded form
    /// `p' = (s² − v·v) p + 2s (v × p) + 2 (v·p) v`.
    #[inline]
    pub fn apply_expanded(self, p: [T; 3]) -> [T; 3] {
        let (s, v) = (self.q.w, self.q.vector());
        let two = T::lit(2.0);
        let a = vec3::scale(p, s * s - vec3::dot(v, v));
        let b = vec3::scale(vec3::cross(v, p), two * s);
        let c = vec3::scale(v, two * vec3::dot(v, p));
        vec3::add(vec3::add(a, b), c)
    }

    /// Rotates `p` by the inverse rotation, `q* p q`.
    #[inline]
    pub fn apply_inverse(self, p: [T; 3]) -> [T; 3] {
        self.inverse().apply(p)
    }

    /// The inverse rotation, `q* = [s, −v]` (a unit quaternion's inverse is its conjugate).
    #[inline]
    pub fn inverse(self) -> Self {
        Rotation { q: self.q.conj() }
    }

    /// The rotation angle `θ = 2 atan2(‖v‖, |s|)` in `[0, π]` (the sign of `q` does not matter).
    ///
    /// `atan2` keeps full relative accuracy at every angle, where `2 acos(s)` loses half the
    /// digits near 0 and `2 asin(‖v‖)` near π.
    #[inline]
    pub fn angle(self) -> T {
        T::lit(2.0) * vec3::norm(self.q.vector()).atan2(self.q.w.abs())
    }

    /// The same rotation with `w ≥ 0`; when `w = 0` the first non-zero of `x, y, z` is made
    /// positive. `q` and `−q` have the same canonical form.
    pub fn canonical(self) -> Self {
        let a = self.q.to_array();
        let first = a.iter().copied().find(|c| *c != T::zero()).unwrap_or(T::one());
        if first < T::zero() {
            Rotation { q: -self.q }
        } else {
            self
        }
    }

    /// `true` when `self` and `other` are exactly the same rotation: `q = p` or `q = −p`.
    #[inline]
    pub fn same_rotation(self, other: Self) -> bool {
        self.q == other.q || self.q == -other.q
    }

    /// `true` when the angle of the rotation taking `self` to `other` is at most `tol`
    /// radians (see [`Rotation::angle_to`]).
    #[inline]
    pub fn approx_eq(self, other: Self, tol: T) -> bool {
        self.angle_to(other) <= tol
    }

    /// Exact renormalization `q / ‖q‖`, for a quaternion that has drifted from unit norm
    /// over many compositions. Infallible: a `Rotation` is never zero.
    #[inline]
    pub fn renormalize(self) -> Self {
        Rotation { q: self.q.normalize_unchecked() }
    }

    /// The first-order renormalization step `q (3 − ‖q‖²)/2`: one Newton step towards
    /// `‖q‖ = 1` with no square root or division. If `‖q‖² = 1 + ε`, the result has
    /// `‖q‖² = 1 − 3ε²/4 + O(ε³)`, so one step per composition keeps the drift at rounding level.
    #[inline]
    pub fn renormalize_fast(self) -> Self {
        let n2 = self.q.dot(self.q);
        Rotation { q: self.q * ((T::lit(3.0) - n2) * T::lit(0.5)) }
    }

    /// `‖q‖ − 1`: how far the stored quaternion has drifted from unit norm.
    #[inline]
    pub fn norm_error(self) -> T {
        self.q.norm() - T::one()
    }
}

/// Composition: `r1 * r0` is the rotation "`r0` first, then `r1`", the Hamilton product
/// `q1 q0`, so that `R(q1 q0) = R(q1) R(q0)`.
impl<T: Real> Mul for Rotation<T> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Rotation { q: self.q * o.q }
    }
}

impl<T: Real> MulAssign for Rotation<T> {
    #[inline]
    fn mul_assign(&mut self, o: Self) {
        self.q = self.q * o.q;
    }
}

/// `r * p` rotates the vector `p` (same as [`Rotation::apply`]).
impl<T: Real> Mul<[T; 3]> for Rotation<T> {
    type Output = [T; 3];
    #[inline]
    fn mul(self, p: [T; 3]) -> [T; 3] {
        self.apply(p)
    }
}

impl<T: Real> From<Rotation<T>> for Quaternion<T> {
    fn from(r: Rotation<T>) -> Self {
        r.q
    }
}

impl<T: Real> TryFrom<Quaternion<T>> for Rotation<T> {
    type Error = Error;
    fn try_from(q: Quaternion<T>) -> Result<Self, Error> {
        Rotation::from_quaternion(q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    type R = Rotation<f64>;

    #[test]
    fn three_ways_to_apply_agree() {
        let r = R::from_quaternion(Quaternion::new(0.3, -0.5, 0.7, 0.1)).unwrap();
        let p = [0.25, -2.0, 1.5];
        let a = r.apply(p);
        let b = r.apply_sandwich(p);
        let c = r.apply_expanded(p);
        assert!(b.w.abs() < 1e-15, "scalar part of q p q* is {}", b.w);
        for i in 0..3 {
            assert!((a[i] - b.vector()[i]).abs() < 1e-15);
            assert!((a[i] - c[i]).abs() < 1e-15);
        }
    }

    #[test]
    fn canonical_form() {
        let r = R::from_quaternion_unchecked(Quaternion::new(-0.6, 0.0, 0.8, 0.0));
        assert_eq!(r.canonical().to_array(), [0.6, -0.0, -0.8, -0.0]);
        let half = R::from_quaternion_unchecked(Quaternion::new(0.0, 0.0, -1.0, 0.0));
        assert_eq!(half.canonical().to_array(), [-0.0, -0.0, 1.0, -0.0]);
        assert!(r.same_rotation(R::from_quaternion_unchecked(-r.quaternion())));
    }

    #[test]
    fn fast_renormalization_is_second_order() {
        let eps = 1e-6;
        let r = R::from_quaternion_unchecked(Quaternion::new(1.0 + eps, 0.0, 0.0, 0.0));
        let e = r.renormalize_fast().norm_error().abs();
        assert!(e < 1e-11, "{e}"); // ~ (3/8) eps^2 relative, far below eps
        assert!(r.renormalize().norm_error().abs() < 2e-16);
    }
}
