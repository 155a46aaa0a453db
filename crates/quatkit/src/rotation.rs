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
    /// so unit data round-trips exactly. Any finite non-zero `q` works: `[1e308; 4]` (whose
    /// norm overflows) and `[5e-324; 4]` both give `[0.5; 4]` (scaled by an exact power of two
    /// first). The result is unit to 2 ulp, `| ‖q‖ − 1 | ≤ 2ε`, as every `Rotation` quatkit
    /// returns.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroQuaternion`], as [`Quaternion::normalize`].
    ///
    /// ```
    /// use quatkit::{Quaternion, Rotation};
    /// let r = Rotation::from_quaternion(Quaternion::new(2.0, 0.0, 0.0, 0.0)).unwrap();
    /// assert_eq!(r, Rotation::identity());
    /// let huge = Rotation::from_quaternion(Quaternion::new(1e308, 1e308, 1e308, 1e308)).unwrap();
    /// assert_eq!(huge.to_array(), [0.5; 4]);
    /// ```
    pub fn from_quaternion(q: Quaternion<T>) -> Result<Self, Error> {
        check_finite("rotation from quaternion", &q.to_array())?;
        let n = q.norm();
        if (n - T::one()).abs() <= T::epsilon() {
            return Ok(Rotation { q });
        }
        match q.unit_or_none() {
            Some(u) => Ok(Rotation { q: u }),
            None => Err(Error::ZeroQuaternion { what: "rotation from quaternion" }),
        }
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

    /// The rotation of a quaternion that is unit up to the rounding of the formula that made
    /// it (a product of unit quaternions, a sum of weighted ones, sines and cosines…),
    /// brought back to unit norm as `Rotation * Rotation` does, but with a fallback for a `q`
    /// far from unit (the constructors' path; the product's own is branch-free): one step of
    /// [`renormalize_fast`](Self::renormalize_fast):
    /// `q (3 − ‖q‖²)/2`, no square root or division, unit to 2 ulp after it. A `q` already
    /// within that (`|‖q‖² − 1| ≤ 2ε`) is kept bit for bit (the step would only add the
    /// rounding of four products). Off unit by more than `√ε/8`, the first-order step would not
    /// be enough: such a `q` (only from a caller's non-unit input) is normalised exactly,
    /// overflow-safe, first. A zero or non-finite `q` is kept as it is.
    #[inline]
    pub(crate) fn from_product(q: Quaternion<T>) -> Self {
        let n2 = q.dot(q);
        let off = (n2 - T::one()).abs();
        if off <= T::epsilon().sqrt() * T::lit(0.125) {
            // a select, not a branch: × 1 is exact
            let f = if off <= T::lit(2.0) * T::epsilon() { T::one() } else { (T::lit(3.0) - n2) * T::lit(0.5) };
            Rotation { q: q * f }
        } else {
            Self::from_far_from_unit(q)
        }
    }

    #[cold]
    #[inline(never)]
    fn from_far_from_unit(q: Quaternion<T>) -> Self {
        match q.is_finite().then(|| q.unit_or_none()).flatten() {
            Some(u) => Rotation { q: u }.renormalize_fast(),
            None => Rotation { q },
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
    /// `t = 2 v × p`, `p' = p + (s t + v × t)` (18 multiplications, no branch).
    ///
    /// Equal, up to rounding, to [`apply_sandwich`](Self::apply_sandwich),
    /// [`apply_expanded`](Self::apply_expanded) and the matrix of [`Rotation::to_matrix`].
    ///
    /// Any finite `p` works, `[1.7e308; 3]` included: the correction `c = s t + v × t` is
    /// formed as `c/16` from `t/16 = (v/8) × p` (exactly), scaled to `c/2`, and added in two
    /// halves, `(p + c/2) + c/2`, where
    /// `p + c/2 = (p + p')/2` lies between the input and the result: no intermediate
    /// overflows, and the identity returns `p` bit for bit. Only a component whose true value is
    /// beyond the largest float is `±∞` (never NaN); [`crate::batch::apply`] reports that as
    /// [`Error::Overflow`].
    #[inline]
    pub fn apply(self, p: [T; 3]) -> [T; 3] {
        let v = self.q.vector();
        // the scaling by 1/8 rides on the quaternion (exact, and off the path from p); the
        // one by 8 comes after the sum, whose terms may be up to 8 times larger than it
        let t16 = vec3::cross(vec3::scale(v, T::lit(0.125)), p); // t/16 = (v/8) × p
        let w = vec3::add(vec3::scale(t16, self.q.w), vec3::cross(v, t16)); // c/16
        let half = vec3::scale(w, T::lit(8.0)); // c/2
        vec3::add(vec3::add(p, half), half)
    }

    /// `(p + s t) + v × t` with `t = 2 v × p` as it stands, with no protection against
    /// overflow: for vectors known to be far below the largest float (the Gauss–Newton steps
    /// of [`Rotation::align_vectors`], on vectors it has scaled), where it keeps the rounding
    /// those steps were tuned with.
    #[inline]
    pub(crate) fn apply_unscaled(self, p: [T; 3]) -> [T; 3] {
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
///
/// The product is brought back to unit norm by one first-order step, `q (3 − ‖q‖²)/2`
/// ([`Rotation::renormalize_fast`]: no square root, no division, no branch), so the result
/// is unit to 2 ulp, `| ‖q‖ − 1 | ≤ 2ε`, however long a chain of compositions: the rounding
/// of one product is never carried into the next (`a = a * b * a` fifty times would
/// otherwise double the error each time, to `| ‖q‖ − 1 | = 0.97`). A product already within
/// `|‖q‖² − 1| ≤ 2ε` is kept bit for bit. The step assumes unit factors, as every `Rotation`
/// is (to within `√ε`); factors made with [`Rotation::from_quaternion_unchecked`] from a
/// quaternion far from unit give a product that is not unit either.
///
/// ```
/// use quatkit::Rotation;
/// let mut a = Rotation::<f64>::from_rotvec([0.3, -1.2, 2.0])?;
/// let b = Rotation::from_rotvec([1.0, 0.5, -0.7])?;
/// for _ in 0..51 {
///     a = a * b * a;
/// }
/// assert!(a.norm_error().abs() <= 2.0 * f64::EPSILON);
/// # Ok::<(), quatkit::Error>(())
/// ```
impl<T: Real> Mul for Rotation<T> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        let q = self.q * o.q;
        // ‖q‖² as a tree (w² + x²) + (y² + z²): one addition less on the critical path; the
        // factor is a select, not a branch (× 1 is exact), so loops over products vectorise
        let n2 = (q.w * q.w + q.x * q.x) + (q.y * q.y + q.z * q.z);
        let f = if (n2 - T::one()).abs() <= T::lit(2.0) * T::epsilon() { T::one() } else { (T::lit(3.0) - n2) * T::lit(0.5) };
        Rotation { q: q * f }
    }
}

/// `r *= o` is `r = r * o` (renormalised as [`Mul`]).
impl<T: Real> MulAssign for Rotation<T> {
    #[inline]
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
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
