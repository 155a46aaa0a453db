//! [`Quaternion<T>`]: the algebra of the lecture — `[s, v]` form, addition, the Hamilton
//! product, conjugate, norm, inverse — plus `exp`, `ln` and `powf`.
//!
//! Storage and notation are scalar first: `q = [w, x, y, z] = [s, v] = w + xi + yj + zk`,
//! with `i² = j² = k² = ijk = −1`, `ij = k`, `ji = −k`.

use crate::error::{check_finite, Error};
use crate::real::{vec3, Real};
use core::fmt;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A quaternion `w + xi + yj + zk`, stored scalar first.
///
/// Plain algebra: no unit-norm invariant (see [`crate::Rotation`] for that), and
/// equality is componentwise (so `q != -q`).
///
/// ```
/// use quatkit::Quaternion;
/// let (i, j, k) = (Quaternion::<f64>::i(), Quaternion::j(), Quaternion::k());
/// assert_eq!(i * j, k);
/// assert_eq!(j * i, -k);
/// assert_eq!(i * i, Quaternion::from_real(-1.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Quaternion<T> {
    /// Scalar part `s`.
    pub w: T,
    /// Coefficient of `i`.
    pub x: T,
    /// Coefficient of `j`.
    pub y: T,
    /// Coefficient of `k`.
    pub z: T,
}

impl<T: Real> Quaternion<T> {
    /// `w + xi + yj + zk`.
    #[inline]
    pub const fn new(w: T, x: T, y: T, z: T) -> Self {
        Quaternion { w, x, y, z }
    }

    /// The lecture's `[s, v]`.
    #[inline]
    pub fn from_parts(s: T, v: [T; 3]) -> Self {
        Quaternion::new(s, v[0], v[1], v[2])
    }

    /// From `[w, x, y, z]`.
    #[inline]
    pub fn from_array(a: [T; 4]) -> Self {
        Quaternion::new(a[0], a[1], a[2], a[3])
    }

    /// `[w, x, y, z]`.
    #[inline]
    pub fn to_array(self) -> [T; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// The real quaternion `[s, 0]`.
    #[inline]
    pub fn from_real(s: T) -> Self {
        Quaternion::new(s, T::zero(), T::zero(), T::zero())
    }

    /// The pure quaternion `[0, v]` (how the lecture embeds a point `p`).
    #[inline]
    pub fn from_vector(v: [T; 3]) -> Self {
        Quaternion::from_parts(T::zero(), v)
    }

    /// `0`.
    #[inline]
    pub fn zero() -> Self {
        Quaternion::from_real(T::zero())
    }

    /// `1 = [1, 0]`, the multiplicative identity.
    #[inline]
    pub fn identity() -> Self {
        Quaternion::from_real(T::one())
    }

    /// The unit `i = [0, (1, 0, 0)]`.
    #[inline]
    pub fn i() -> Self {
        Quaternion::new(T::zero(), T::one(), T::zero(), T::zero())
    }

    /// The unit `j = [0, (0, 1, 0)]`.
    #[inline]
    pub fn j() -> Self {
        Quaternion::new(T::zero(), T::zero(), T::one(), T::zero())
    }

    /// The unit `k = [0, (0, 0, 1)]`.
    #[inline]
    pub fn k() -> Self {
        Quaternion::new(T::zero(), T::zero(), T::zero(), T::one())
    }

    /// The scalar part `s = w`.
    #[inline]
    pub fn scalar(self) -> T {
        self.w
    }

    /// The vector part `v = (x, y, z)`.
    #[inline]
    pub fn vector(self) -> [T; 3] {
        [self.x, self.y, self.z]
    }

    /// `true` when all four components are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.w.is_finite() && self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The Euclidean inner product `s s' + v·v'` of the components.
    #[inline]
    pub fn dot(self, o: Self) -> T {
        self.w * o.w + self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// The conjugate `q* = [s, −v]`; `(q1 q0)* = q0* q1*`.
    #[inline]
    pub fn conj(self) -> Self {
        Quaternion::new(self.w, -self.x, -self.y, -self.z)
    }

    /// The norm `‖q‖ = sqrt(q q*) = sqrt(s² + x² + y² + z²)`, computed without overflow or
    /// underflow: `‖(1e200, 1e200, 0, 0)‖ = √2·1e200`, `‖(1e-200, 0, 0, 0)‖ = 1e-200`.
    ///
    /// ```
    /// use quatkit::Quaternion;
    /// assert_eq!(Quaternion::new(1e-200, 0.0, 0.0, 0.0).norm(), 1e-200);
    /// assert!((Quaternion::new(1e200, 1e200, 0.0, 0.0).norm() / 1e200 - 2f64.sqrt()).abs() < 1e-15);
    /// ```
    #[inline]
    pub fn norm(self) -> T {
        T::norm_of(&self.to_array())
    }

    /// `‖q‖² = q q*`. Summed directly when that is exact to rounding; when the direct sum
    /// would underflow or overflow it is `norm()²`, so it is `inf` only when `‖q‖²`
    /// really exceeds the largest float and `0` only when it is below the smallest.
    #[inline]
    pub fn norm_squared(self) -> T {
        let s = self.dot(self);
        if s.is_finite() && s >= T::min_positive_value() {
            s
        } else {
            let n = self.norm();
            n * n
        }
    }

    /// `q / ‖q‖`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if a component is NaN or infinite, [`Error::ZeroQuaternion`]
    /// if `q = 0`.
    ///
    /// ```
    /// use quatkit::Quaternion;
    /// let u = Quaternion::new(0.0, 3.0, 0.0, 4.0).normalize().unwrap();
    /// assert_eq!(u, Quaternion::new(0.0, 0.6, 0.0, 0.8));
    /// assert!(Quaternion::<f64>::zero().normalize().is_err());
    /// ```
    pub fn normalize(self) -> Result<Self, Error> {
        check_finite("normalize", &self.to_array())?;
        let n = self.norm();
        if n == T::zero() {
            return Err(Error::ZeroQuaternion { what: "normalize" });
        }
        Ok(self / n)
    }

    /// `q / ‖q‖` with no checks: the fast path for callers who know `q` is finite and
    /// non-zero. A zero quaternion gives NaN components.
    #[inline]
    pub fn normalize_unchecked(self) -> Self {
        self / self.norm()
    }

    /// The inverse `q⁻¹ = q* / ‖q‖²`, so that `q q⁻¹ = q⁻¹ q = 1`. Computed as
    /// `(q*/‖q‖)/‖q‖`, which stays finite for `‖q‖` up to the largest float.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite component, [`Error::ZeroQuaternion`] for `q = 0`.
    ///
    /// ```
    /// use quatkit::Quaternion;
    /// let q = Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// let one = q * q.inverse().unwrap();
    /// assert!((one - Quaternion::identity()).norm() < 1e-15);
    /// ```
    pub fn inverse(self) -> Result<Self, Error> {
        check_finite("inverse", &self.to_array())?;
        let n = self.norm();
        if n == T::zero() {
            return Err(Error::ZeroQuaternion { what: "inverse" });
        }
        Ok(self.conj() / n / n)
    }

    /// `q⁻¹` with no checks; the inverse of zero has infinite or NaN components.
    #[inline]
    pub fn inverse_unchecked(self) -> Self {
        let n = self.norm();
        self.conj() / n / n
    }

    /// The exponential `exp([s, v]) = e^s [cos‖v‖, sin‖v‖ v/‖v‖]`, with `sin‖v‖/‖v‖`
    /// from [`Real::sinc`] so that tiny and zero vector parts are exact: `exp(2) = e²`.
    ///
    /// ```
    /// use quatkit::Quaternion;
    /// let e2 = Quaternion::from_real(2.0f64).exp();
    /// assert_eq!(e2, Quaternion::from_real(2f64.exp()));
    /// ```
    pub fn exp(self) -> Self {
        let v = self.vector();
        let a = vec3::norm(v);
        let ew = self.w.exp();
        Quaternion::from_parts(ew * a.cos(), vec3::scale(v, ew * a.sinc()))
    }

    /// The principal logarithm `ln q = [ln‖q‖, atan2(‖v‖, s) v/‖v‖]`, the inverse of
    /// [`exp`](Self::exp) for vector parts of norm below π.
    ///
    /// Real quaternions: `ln(s) = [ln s, 0]` for `s > 0`; for `s < 0` the direction of
    /// the vector part is undefined and quatkit returns `[ln|s|, (π, 0, 0)]`; `ln 0 = [−∞, 0]`.
    ///
    /// ```
    /// use quatkit::Quaternion;
    /// assert_eq!(Quaternion::from_real(2.0f64).ln(), Quaternion::from_real(2f64.ln()));
    /// ```
    pub fn ln(self) -> Self {
        let v = self.vector();
        let nv = vec3::norm(v);
        let w = self.norm().ln();
        if nv == T::zero() {
            let x = if self.w < T::zero() { T::PI() } else { T::zero() };
            return Quaternion::new(w, x, T::zero(), T::zero());
        }
        Quaternion::from_parts(w, vec3::scale(v, nv.atan2(self.w) / nv))
    }

    /// The real power `q^t = exp(t ln q)` (principal branch, as [`ln`](Self::ln)).
    /// `0^t` is `0` for `t > 0`, `1` for `t = 0` and `∞` for `t < 0`.
    ///
    /// ```
    /// use quatkit::Quaternion;
    /// let q = Quaternion::new(0.0, 0.0, 0.0, 1.0f64); // k, a half turn about z
    /// let r = q.powf(0.5);
    /// assert!((r * r - q).norm() < 1e-15);
    /// ```
    pub fn powf(self, t: T) -> Self {
        if self == Self::zero() {
            let s = if t > T::zero() {
                T::zero()
            } else if t == T::zero() {
                T::one()
            } else {
                T::infinity()
            };
            return Quaternion::from_real(s);
        }
        (self.ln() * t).exp()
    }

    /// The lecture's linear blend `f(q0, q1, h) = q0 (1 − h) + q1 h`, not normalised
    /// (see [`crate::Rotation::lerp`] for the normalised Lerp of rotations).
    #[inline]
    pub fn lerp(self, q1: Self, h: T) -> Self {
        self * (T::one() - h) + q1 * h
    }

    /// The lecture's distance `E(q, p) = ‖q − p‖`, the Euclidean distance of the components.
    #[inline]
    pub fn euclidean_distance(self, p: Self) -> T {
        (self - p).norm()
    }
}

/// The Hamilton product, the lecture's formula
/// `q q' = [s s' − v·v', v × v' + s v' + s' v]`.
impl<T: Real> Mul for Quaternion<T> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Quaternion::new(
            self.w * o.w - self.x * o.x - self.y * o.y - self.z * o.z,
            self.w * o.x + self.x * o.w + self.y * o.z - self.z * o.y,
            self.w * o.y - self.x * o.z + self.y * o.w + self.z * o.x,
            self.w * o.z + self.x * o.y - self.y * o.x + self.z * o.w,
        )
    }
}

/// Right division `a / b = a b⁻¹` (unchecked: dividing by zero gives non-finite
/// components; use [`Quaternion::inverse`] for a checked inverse).
impl<T: Real> Div for Quaternion<T> {
    type Output = Self;
    #[inline]
    #[allow(clippy::suspicious_arithmetic_impl)] // division is multiplication by the inverse
    fn div(self, o: Self) -> Self {
        self * o.inverse_unchecked()
    }
}

impl<T: Real> Add for Quaternion<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Quaternion::new(self.w + o.w, self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<T: Real> Sub for Quaternion<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Quaternion::new(self.w - o.w, self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<T: Real> Neg for Quaternion<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Quaternion::new(-self.w, -self.x, -self.y, -self.z)
    }
}

impl<T: Real> Mul<T> for Quaternion<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Quaternion::new(self.w * s, self.x * s, self.y * s, self.z * s)
    }
}

impl<T: Real> Div<T> for Quaternion<T> {
    type Output = Self;
    #[inline]
    fn div(self, s: T) -> Self {
        Quaternion::new(self.w / s, self.x / s, self.y / s, self.z / s)
    }
}

impl<T: Real> AddAssign for Quaternion<T> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl<T: Real> SubAssign for Quaternion<T> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl<T: Real> MulAssign for Quaternion<T> {
    #[inline]
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
    }
}

impl<T: Real> From<[T; 4]> for Quaternion<T> {
    fn from(a: [T; 4]) -> Self {
        Quaternion::from_array(a)
    }
}

impl<T: Real> From<Quaternion<T>> for [T; 4] {
    fn from(q: Quaternion<T>) -> Self {
        q.to_array()
    }
}

/// Prints `w + xi + yj + zk`, e.g. `1 + 2i - 3j + 0k`.
impl<T: Real> fmt::Display for Quaternion<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.w, f)?;
        for (c, unit) in [(self.x, 'i'), (self.y, 'j'), (self.z, 'k')] {
            let sign = if c.is_sign_negative() { " - " } else { " + " };
            f.write_str(sign)?;
            fmt::Display::fmt(&c.abs(), f)?;
            write!(f, "{unit}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    type Q = Quaternion<f64>;

    #[test]
    fn units_multiply_as_hamilton_said() {
        let (one, i, j, k) = (Q::identity(), Q::i(), Q::j(), Q::k());
        assert_eq!(i * i, -one);
        assert_eq!(j * j, -one);
        assert_eq!(k * k, -one);
        assert_eq!(i * j * k, -one);
        assert_eq!(i * j, k);
        assert_eq!(j * i, -k);
        assert_eq!(j * k, i);
        assert_eq!(k * j, -i);
        assert_eq!(k * i, j);
        assert_eq!(i * k, -j);
    }

    #[test]
    fn product_matches_the_s_v_formula() {
        let q = Q::new(0.5, -1.0, 2.0, 0.25);
        let p = Q::new(-1.5, 0.75, 3.0, -2.0);
        let (s, v, s2, v2) = (q.w, q.vector(), p.w, p.vector());
        let vec = vec3::add(vec3::add(vec3::cross(v, v2), vec3::scale(v2, s)), vec3::scale(v, s2));
        let expected = Q::from_parts(s * s2 - vec3::dot(v, v2), vec);
        assert_eq!(q * p, expected);
    }

    #[test]
    fn norm_squared_and_inverse_at_extremes() {
        let big = Q::new(1e200, 1e200, 0.0, 0.0);
        assert!(big.norm_squared().is_infinite());
        let inv = big.inverse().unwrap();
        assert!((inv.w - 5e-201).abs() < 1e-215 && (inv.x + 5e-201).abs() < 1e-215, "{inv:?}");
        let tiny = Q::new(1e-200, 0.0, 0.0, 0.0);
        assert_eq!(tiny.norm_squared(), 0.0); // 1e-400 is not representable
        assert_eq!(Q::new(1e-160, 0.0, 0.0, 0.0).norm_squared(), 1e-160 * 1e-160);
        assert_eq!(tiny.inverse().unwrap().w, 1e200);
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(matches!(Q::zero().normalize(), Err(Error::ZeroQuaternion { .. })));
        assert!(matches!(Q::zero().inverse(), Err(Error::ZeroQuaternion { .. })));
        assert!(matches!(Q::new(f64::NAN, 0.0, 0.0, 0.0).normalize(), Err(Error::NonFinite { .. })));
        assert!(matches!(Q::new(f64::INFINITY, 0.0, 0.0, 0.0).inverse(), Err(Error::NonFinite { .. })));
        let msg = Q::zero().normalize().unwrap_err().to_string();
        assert!(msg.contains("zero"), "{msg}");
    }

    #[test]
    fn exp_and_ln_of_real_quaternions() {
        assert_eq!(Q::from_real(2.0).exp(), Q::from_real(2f64.exp()));
        assert_eq!(Q::from_real(2.0).ln(), Q::from_real(2f64.ln()));
        assert_eq!(Q::from_real(-2.0).ln(), Q::new(2f64.ln(), core::f64::consts::PI, 0.0, 0.0));
        assert_eq!(Q::zero().ln().w, f64::NEG_INFINITY);
        // and exp undoes it
        let back = Q::from_real(-2.0).ln().exp();
        assert!((back - Q::from_real(-2.0)).norm() < 1e-15);
    }

    #[test]
    fn exp_ln_round_trip_general() {
        let q = Q::new(0.3, -1.2, 0.4, 2.0);
        let r = q.ln().exp();
        assert!((r - q).norm() < 1e-15 * q.norm(), "{r:?}");
        let tiny = Q::new(2.0, 1e-300, 0.0, 0.0);
        let l = tiny.ln();
        assert_eq!(l.w, 2f64.ln());
        assert!((l.x - 0.5e-300).abs() < 1e-315);
    }

    #[test]
    fn powers() {
        let q = Q::new(1.0, 2.0, -1.0, 0.5);
        let cube = q * q * q;
        assert!((q.powf(3.0) - cube).norm() < 1e-13 * cube.norm());
        assert_eq!(Q::zero().powf(2.0), Q::zero());
        assert_eq!(Q::zero().powf(0.0), Q::identity());
        let inv = q.powf(-1.0);
        assert!((inv - q.inverse().unwrap()).norm() < 1e-15);
    }

    #[test]
    fn display() {
        assert_eq!(Q::new(1.0, 2.0, -3.0, 0.0).to_string(), "1 + 2i - 3j + 0k");
    }
}
