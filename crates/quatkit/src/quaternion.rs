//! [`Quaternion<T>`]: the algebra of the lecture — `[s, v]` form, addition, the Hamilton
//! product, conjugate, norm, inverse — plus `exp`, `ln` and `powf`.
//!
//! Storage and notation are scalar first: `q = [w, x, y, z] = [s, v] = w + xi + yj + zk`,
//! with `i² = j² = k² = ijk = −1`, `ij = k`, `ji = −k`.

use crate::error::{check_finite, Error};
use crate::real::{ldexp, scaled_to_unit_exponent, vec3, Real};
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

    /// `q / ‖q‖`, for any finite non-zero `q`: when `‖q‖` overflows (`[1e308; 4]`) or is so
    /// small that the quotient would lose digits (`[5e-324; 4]`), `q` is first scaled by an
    /// exact power of two, so both give `[0.5; 4]`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if a component is NaN or infinite, [`Error::ZeroQuaternion`]
    /// if `q = 0`.
    ///
    /// ```
    /// use quatkit::Quaternion;
    /// let u = Quaternion::new(0.0, 3.0, 0.0, 4.0).normalize().unwrap();
    /// assert_eq!(u, Quaternion::new(0.0, 0.6, 0.0, 0.8));
    /// assert_eq!(Quaternion::new(1e308, 1e308, 1e308, 1e308).normalize().unwrap(), Quaternion::new(0.5, 0.5, 0.5, 0.5));
    /// assert!(Quaternion::<f64>::zero().normalize().is_err());
    /// ```
    #[inline]
    pub fn normalize(self) -> Result<Self, Error> {
        // hot path, small enough to inline into batch loops: a finite, not tiny norm means
        // finite components (NaN or ∞ makes the norm NaN or ∞)
        let n = self.norm();
        if n.is_finite() && n >= T::min_positive_value() / T::epsilon() {
            return Ok(self / n);
        }
        self.normalize_slow()
    }

    /// [`normalize`](Self::normalize) off its hot path: non-finite input, zero, or a norm
    /// that overflows or is tiny.
    #[cold]
    #[inline(never)]
    fn normalize_slow(self) -> Result<Self, Error> {
        check_finite("normalize", &self.to_array())?;
        self.unit_or_none().ok_or(Error::ZeroQuaternion { what: "normalize" })
    }

    /// `q/‖q‖` for a finite `q`, overflow- and underflow-safe; `None` for `q = 0`.
    #[inline]
    pub(crate) fn unit_or_none(self) -> Option<Self> {
        let n = self.norm();
        if n.is_finite() && n >= T::min_positive_value() / T::epsilon() {
            return Some(self / n);
        }
        let (q, _) = scaled_to_unit_exponent(self.to_array())?;
        let q = Quaternion::from_array(q);
        Some(q / q.norm())
    }

    /// `q / ‖q‖` with no checks: the fast path for callers who know `q` is finite and
    /// non-zero. A zero quaternion gives NaN components.
    #[inline]
    pub fn normalize_unchecked(self) -> Self {
        self / self.norm()
    }

    /// The inverse `q⁻¹ = q* / ‖q‖²`, so that `q q⁻¹ = q⁻¹ q = 1`. Computed as
    /// `(q*/‖q‖)/‖q‖`, and for a `q` whose norm overflows (`[1e308; 4]`) on `q` scaled by an
    /// exact power of two, so it is right wherever `q⁻¹` is representable; where its true
    /// value is beyond the largest float (`q = [5e-324, 0, 0, 0]`) the components are
    /// infinite ([`crate::batch::algebra::inverse`] reports that as [`Error::Overflow`]).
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
        if n.is_finite() {
            return Ok(self.conj() / n / n);
        }
        // ‖q‖ overflows: q⁻¹ = (q 2^-e)⁻¹ 2^-e
        let (q, e) = scaled_to_unit_exponent(self.to_array()).ok_or(Error::ZeroQuaternion { what: "inverse" })?;
        let q = Quaternion::from_array(q);
        let m = q.norm();
        Ok(Quaternion::from_array((q.conj() / m / m).to_array().map(|c| ldexp(c, -e))))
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
    /// For every finite `q` the result has no NaN. Where `e^s` alone overflows but the
    /// components do not (`s` up to about `2 ln(max)`), they are computed as
    /// `(c e^{s/2}) e^{s/2}`; a `‖v‖` beyond the largest float is handled by the
    /// double-angle formulas. Where a component's true value is beyond the largest float,
    /// it is `±∞` (a zero coefficient stays 0): [`crate::batch::algebra::exp`] reports that
    /// as [`Error::Overflow`].
    ///
    /// ```
    /// use quatkit::Quaternion;
    /// let e2 = Quaternion::from_real(2.0f64).exp();
    /// assert_eq!(e2, Quaternion::from_real(2f64.exp()));
    /// let big = Quaternion::new(1000.0f64, 0.0, 0.0, 0.0).exp();
    /// assert_eq!(big, Quaternion::new(f64::INFINITY, 0.0, 0.0, 0.0)); // no NaN in the zeros
    /// ```
    pub fn exp(self) -> Self {
        exp_parts(self.w, self.vector(), 0)
    }

    /// The principal logarithm `ln q = [ln‖q‖, atan2(‖v‖, s) v/‖v‖]`, the inverse of
    /// [`exp`](Self::exp) for vector parts of norm below π. Finite for every finite non-zero
    /// `q`: where `‖q‖` overflows (`[1.7e308; 4]`: `ln‖q‖ = 710.4`) it is taken on `q` scaled
    /// by an exact power of two, `ln‖q‖ = ln‖q 2^-e‖ + e ln 2`.
    ///
    /// Real quaternions: `ln(s) = [ln s, 0]` for `s > 0`; for `s < 0` the direction of
    /// the vector part is undefined and quatkit returns `[ln|s|, (π, 0, 0)]`; `ln 0 = [−∞, 0]`
    /// ([`crate::batch::algebra::ln`] reports the zero as [`Error::ZeroQuaternion`]).
    ///
    /// ```
    /// use quatkit::Quaternion;
    /// assert_eq!(Quaternion::from_real(2.0f64).ln(), Quaternion::from_real(2f64.ln()));
    /// let huge = Quaternion::new(1.7e308f64, 1.7e308, 1.7e308, 1.7e308).ln();
    /// assert!((huge.w - (3.4f64.ln() + 308.0 * 10f64.ln())).abs() < 1e-12);
    /// ```
    pub fn ln(self) -> Self {
        let n = self.norm();
        if !n.is_finite() {
            // ‖q‖ overflows: ln‖q‖ = ln‖q 2^-e‖ + e ln 2, and the angle does not depend on the scale
            if let Some((q, e)) = scaled_to_unit_exponent(self.to_array()) {
                let l = Quaternion::from_array(q).ln();
                return Quaternion::from_parts(l.w + T::from(e).unwrap_or(T::zero()) * T::LN_2(), l.vector());
            }
        }
        let v = self.vector();
        let nv = vec3::norm(v);
        let w = n.ln();
        if nv == T::zero() {
            let x = if self.w < T::zero() { T::PI() } else { T::zero() };
            return Quaternion::new(w, x, T::zero(), T::zero());
        }
        let angle = nv.atan2(self.w);
        let factor = angle / nv;
        if factor.is_finite() {
            return Quaternion::from_parts(w, vec3::scale(v, factor));
        }
        // ‖v‖ subnormal: angle/‖v‖ overflows, so take the direction first (exact scaling)
        match vec3::unit(v) {
            Some(u) => Quaternion::from_parts(w, vec3::scale(u, angle)),
            None => Quaternion::new(w, T::zero(), T::zero(), T::zero()),
        }
    }

    /// The real power `q^t = exp(t ln q)` (principal branch, as [`ln`](Self::ln)).
    /// `0^t` is `0` for `t > 0`, `1` for `t = 0` and `∞` for `t < 0` (which
    /// [`crate::batch::algebra::powf`] reports as [`Error::ZeroQuaternion`], as the inverse of
    /// zero). No NaN for finite `q` and `t`: where `t ln q` overflows, the magnitude
    /// `‖q‖^t` is `0` or `∞` and the angle is reduced by the double-angle formulas; components
    /// whose true value is beyond the largest float are `±∞` (an [`Error::Overflow`] in the
    /// batch form).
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
        let l = self.ln();
        let m = l * t;
        if m.is_finite() || !(l.is_finite() && t.is_finite()) {
            return m.exp();
        }
        // t ln q overflows. The magnitude: e^{t ln‖q‖}, 0 or ∞ if that product overflows.
        let w = l.w * t;
        if w == T::neg_infinity() {
            return Self::zero();
        }
        // The angle t·θ: halve t until the vector part is finite, then double the angle back.
        let mut k = 0u32;
        let mut th = t;
        let mut v = vec3::scale(l.vector(), th);
        while !v.iter().all(|x| x.is_finite()) {
            th = th * T::lit(0.5);
            k += 1;
            v = vec3::scale(l.vector(), th);
        }
        exp_parts(w, v, k)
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

/// `exp([w, v·2^k])` with no NaN for finite input (see [`Quaternion::exp`]): the angle
/// `a = ‖v‖ 2^k` enters through `cos a`, `sin a` (double-angle formulas for `k > 0`, or
/// when `‖v‖` itself overflows), the magnitude `e^w` as `e^{w/2}·e^{w/2}` when `e^w`
/// overflows; zero coefficients stay exactly 0.
fn exp_parts<T: Real>(w: T, v: [T; 3], mut k: u32) -> Quaternion<T> {
    let ew = w.exp();
    let mut a = vec3::norm(v);
    if k == 0 && a.is_finite() && ew.is_finite() {
        return Quaternion::from_parts(ew * a.cos(), vec3::scale(v, ew * a.sinc()));
    }
    // cos a and sin a · v̂, with a = ‖v‖ 2^k
    let dir = vec3::unit(v).unwrap_or([T::zero(); 3]); // overflow- and underflow-safe
    if !a.is_finite() {
        a = vec3::norm(vec3::scale(v, T::lit(0.5)));
        k += 1;
    }
    let (mut s, mut c) = a.sin_cos();
    for _ in 0..k {
        (s, c) = (T::lit(2.0) * s * c, (c - s) * (c + s));
    }
    let coefficients = [c, dir[0] * s, dir[1] * s, dir[2] * s];
    let scale = |x: T| -> T {
        if x == T::zero() {
            x
        } else if ew.is_finite() {
            x * ew
        } else {
            let h = (w * T::lit(0.5)).exp();
            x * h * h
        }
    };
    Quaternion::from_array(coefficients.map(scale))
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
