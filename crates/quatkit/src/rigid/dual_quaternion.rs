//! [`DualQuaternion<T>`]: `q̂ = q_r + ε q_d`, quaternions with dual-number coefficients.
//!
//! A unit dual quaternion (`‖q_r‖ = 1`, `q_r·q_d = 0`) is a rigid motion: `q_r` is its rotation
//! and `q_d = ½ t q_r` carries its translation, `t = 2 q_d q_r*` (Clifford 1873; Study 1891;
//! for graphics, Kavan, Collins, Žára and O'Sullivan, "Geometric skinning with approximate
//! dual quaternion blending", *ACM Transactions on Graphics* 27(4), article 105, 2008).
//! The product of dual quaternions is the composition of the motions, in the order of
//! [`RigidTransform`]'s `*`.
//!
//! Three conjugates exist, each named for what it conjugates:
//!
//! | method | result | use |
//! |---|---|---|
//! | [`quaternion_conjugate`](DualQuaternion::quaternion_conjugate) | `q_r* + ε q_d*` | the inverse of a unit dual quaternion; `(âb̂)* = b̂* â*` |
//! | [`dual_conjugate`](DualQuaternion::dual_conjugate) | `q_r − ε q_d` | the dual-number conjugate of each coefficient |
//! | [`combined_conjugate`](DualQuaternion::combined_conjugate) | `q_r* − ε q_d*` | both at once: a point `1 + ε p` moves as `q̂ (1 + ε p) q̂^‡` |

use super::dual_number::DualNumber;
use super::transform::RigidTransform;
use crate::error::{check_finite, check_finite_element, nums, Error};
use crate::quaternion::Quaternion;
use crate::real::{ldexp, Real};
use crate::Rotation;
use core::ops::{Add, Mul, Neg, Sub};

/// A dual quaternion `q_r + ε q_d` (`ε² = 0`), stored as `[q_r, q_d]`, each scalar first.
///
/// Plain algebra: no unit-norm invariant (a rigid motion is a unit one, see
/// [`RigidTransform::as_dual_quat`]); equality is componentwise, so `q̂ ≠ −q̂` although both
/// are the same motion.
///
/// ```
/// use quatkit::{rigid::DualQuaternion, RigidTransform, Rotation};
/// let a = RigidTransform::from_components([1.0, 0.0, 0.0], Rotation::from_rotvec([0.0, 0.0, 0.5])?)?;
/// let b = RigidTransform::from_components([0.0, 2.0, 0.0], Rotation::from_rotvec([0.3, 0.0, 0.0])?)?;
/// // the product of dual quaternions is the composition
/// let ab = (a.as_dual_quat() * b.as_dual_quat()).to_rigid_transform()?;
/// assert!(ab.approx_eq(a * b, 1e-15, 1e-15));
/// # Ok::<(), quatkit::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct DualQuaternion<T> {
    /// The real part `q_r` (the rotation of a unit dual quaternion).
    pub real: Quaternion<T>,
    /// The dual part `q_d` (`½ t q_r` for a rigid motion).
    pub dual: Quaternion<T>,
}

impl<T: Real> DualQuaternion<T> {
    /// `real + ε dual`.
    #[inline]
    pub const fn new(real: Quaternion<T>, dual: Quaternion<T>) -> Self {
        DualQuaternion { real, dual }
    }

    /// From `[q_r, q_d]` (8 numbers, each quaternion scalar first).
    #[inline]
    pub fn from_array(a: [T; 8]) -> Self {
        DualQuaternion { real: Quaternion::new(a[0], a[1], a[2], a[3]), dual: Quaternion::new(a[4], a[5], a[6], a[7]) }
    }

    /// `[q_r, q_d]`.
    #[inline]
    pub fn to_array(self) -> [T; 8] {
        let (r, d) = (self.real.to_array(), self.dual.to_array());
        [r[0], r[1], r[2], r[3], d[0], d[1], d[2], d[3]]
    }

    /// The identity `1 + ε 0`.
    #[inline]
    pub fn identity() -> Self {
        DualQuaternion { real: Quaternion::identity(), dual: Quaternion::zero() }
    }

    /// `0 + ε 0`.
    #[inline]
    pub fn zero() -> Self {
        DualQuaternion { real: Quaternion::zero(), dual: Quaternion::zero() }
    }

    /// `true` when all eight components are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.real.is_finite() && self.dual.is_finite()
    }

    /// The unit dual quaternion of a rigid motion, `[q_r, ½ t q_r]`
    /// ([`RigidTransform::as_dual_quat`]).
    #[inline]
    pub fn from_rigid_transform(t: RigidTransform<T>) -> Self {
        t.as_dual_quat()
    }

    /// The rigid motion of this dual quaternion ([`RigidTransform::from_dual_quat`]: normalised
    /// first, so any `q̂` with a non-zero real part works).
    ///
    /// # Errors
    /// As [`RigidTransform::from_dual_quat`].
    #[inline]
    pub fn to_rigid_transform(self) -> Result<RigidTransform<T>, Error> {
        RigidTransform::from_dual_quat(self)
    }

    /// The quaternion conjugate `q_r* + ε q_d*`; for a unit dual quaternion, its inverse.
    ///
    /// ```
    /// use quatkit::{rigid::DualQuaternion, RigidTransform, Rotation};
    /// let dq = RigidTransform::from_components([1.0f64, 2.0, 3.0], Rotation::from_rotvec([0.3, 0.2, 0.1])?)?.as_dual_quat();
    /// let one = dq * dq.quaternion_conjugate();
    /// assert!((0..8).all(|i| (one.to_array()[i] - DualQuaternion::<f64>::identity().to_array()[i]).abs() < 1e-15));
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    #[inline]
    pub fn quaternion_conjugate(self) -> Self {
        DualQuaternion { real: self.real.conj(), dual: self.dual.conj() }
    }

    /// The dual conjugate `q_r − ε q_d` (each dual-number coefficient conjugated).
    #[inline]
    pub fn dual_conjugate(self) -> Self {
        DualQuaternion { real: self.real, dual: -self.dual }
    }

    /// Both conjugates at once, `q_r* − ε q_d*`: a point `p` (as `1 + ε p`) moves to
    /// `q̂ (1 + ε p) q̂‡ = 1 + ε (R p + t)` under a unit `q̂`.
    ///
    /// ```
    /// use quatkit::{rigid::DualQuaternion, Quaternion, RigidTransform, Rotation};
    /// let t = RigidTransform::from_components([1.0f64, 2.0, 3.0], Rotation::from_rotvec([0.3, 0.2, 0.1])?)?;
    /// let dq = t.as_dual_quat();
    /// let p = [0.5, -1.0, 2.0];
    /// let moved = dq * DualQuaternion::new(Quaternion::identity(), Quaternion::from_vector(p)) * dq.combined_conjugate();
    /// let want = t.apply(p);
    /// assert!((0..3).all(|i| (moved.dual.vector()[i] - want[i]).abs() < 1e-15));
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    #[inline]
    pub fn combined_conjugate(self) -> Self {
        DualQuaternion { real: self.real.conj(), dual: -self.dual.conj() }
    }

    /// The dual-number norm `‖q̂‖ = √(q̂ q̂*) = ‖q_r‖ + ε (q_r·q_d)/‖q_r‖` (`1 + ε 0` for a
    /// rigid motion); `0 + ε 0` when `q_r = 0`. Overflow-safe in `q_r`.
    ///
    /// ```
    /// use quatkit::{rigid::{DualNumber, DualQuaternion}, Quaternion};
    /// let dq = DualQuaternion::new(Quaternion::new(2.0, 0.0, 0.0, 0.0), Quaternion::new(1.0, 0.0, 0.0, 0.0));
    /// assert_eq!(dq.norm(), DualNumber::new(2.0, 1.0));
    /// ```
    pub fn norm(self) -> DualNumber<T> {
        let n = self.real.norm();
        if n == T::zero() {
            return DualNumber::new(T::zero(), T::zero());
        }
        match self.real.unit_or_none() {
            Some(u) => DualNumber::new(n, u.dot(self.dual)),
            None => DualNumber::new(n, T::nan()),
        }
    }

    /// `q̂ / ‖q̂‖`, the unit dual quaternion `(u, (q_d − u (u·q_d))/‖q_r‖)`, `u = q_r/‖q_r‖`:
    /// `‖u‖ = 1` and `u·q_d' = 0` (to rounding), a rigid motion.
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::ZeroQuaternion`] when `q_r = 0`; [`Error::Overflow`]
    /// when the dual part of the result is beyond the largest float (a tiny `q_r`).
    ///
    /// ```
    /// use quatkit::{rigid::{DualNumber, DualQuaternion}, Quaternion};
    /// let dq = DualQuaternion::new(Quaternion::new(2.0, 0.0, 0.0, 0.0), Quaternion::new(1.0, 2.0, 0.0, 0.0));
    /// let u = dq.normalize()?;
    /// assert_eq!(u.norm(), DualNumber::new(1.0, 0.0));
    /// assert_eq!(u.dual, Quaternion::new(0.0, 1.0, 0.0, 0.0));
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn normalize(self) -> Result<Self, Error> {
        check_finite("DualQuaternion::normalize", &self.to_array())?;
        let n = self.real.norm();
        let Some(u) = self.real.unit_or_none() else {
            return Err(Error::ZeroQuaternion { what: "DualQuaternion::normalize (the real part)" });
        };
        let m = u.dot(self.dual);
        let dual = if n.is_finite() { (self.dual - u * m) / n } else { scaled_div(self.dual - u * m, self.real) };
        if !dual.is_finite() {
            return Err(Error::Overflow { what: "DualQuaternion::normalize", value: nums(&self.to_array()) });
        }
        Ok(DualQuaternion { real: u, dual })
    }

    /// The inverse `q̂⁻¹ = q_r⁻¹ − ε q_r⁻¹ q_d q_r⁻¹`, so that `q̂ q̂⁻¹ = q̂⁻¹ q̂ = 1`.
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::ZeroQuaternion`] when `q_r = 0` (a pure dual
    /// quaternion has no inverse); [`Error::Overflow`] when the inverse is beyond the largest
    /// float.
    ///
    /// ```
    /// use quatkit::{rigid::DualQuaternion, Quaternion};
    /// let dq = DualQuaternion::new(Quaternion::new(1.0f64, 2.0, 0.0, -1.0), Quaternion::new(0.5, 0.0, 3.0, 1.0));
    /// let one = dq * dq.inverse()?;
    /// assert!((0..8).all(|i| (one.to_array()[i] - DualQuaternion::<f64>::identity().to_array()[i]).abs() < 1e-15));
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn inverse(self) -> Result<Self, Error> {
        check_finite("DualQuaternion::inverse", &self.to_array())?;
        let ri = self.real.inverse().map_err(|_| Error::ZeroQuaternion { what: "DualQuaternion::inverse (the real part)" })?;
        let inv = DualQuaternion { real: ri, dual: -(ri * self.dual * ri) };
        if !inv.is_finite() {
            return Err(Error::Overflow { what: "DualQuaternion::inverse", value: nums(&self.to_array()) });
        }
        Ok(inv)
    }

    /// Dual-quaternion linear blending (DLB; Kavan, Collins, Žára and O'Sullivan, "Skinning
    /// with dual quaternions", *Proc. ACM SIGGRAPH Symposium on Interactive 3D Graphics and
    /// Games (I3D)*, 2007, pp. 39–46, and "Geometric skinning with approximate dual quaternion
    /// blending", *ACM Transactions on Graphics* 27(4), article 105, 2008):
    /// `b̂ = Σ wᵢ sᵢ q̂ᵢ`, normalised, `b̂/‖b̂‖`. The signs `sᵢ = ±1` put every `q̂ᵢ` on the
    /// hemisphere of the first (`q_r,₀·q_r,ᵢ ≥ 0`), so that `q̂` and `−q̂` blend alike and the
    /// blend takes the short way. The inputs should be unit (rigid motions); the result is a
    /// unit dual quaternion. Only the ratios of the weights matter (they are scaled by an exact
    /// power of two, so `[1e308, 1e308]` works); `None` weighs all alike.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for no dual quaternions, a negative weight or all-zero
    /// weights; [`Error::LengthMismatch`] for weights of another length; [`Error::NonFinite`]
    /// naming the first non-finite input; [`Error::ZeroQuaternion`] when the blended real part
    /// vanishes (two opposite rotations with equal weights); [`Error::Overflow`].
    ///
    /// ```
    /// use quatkit::{rigid::DualQuaternion, RigidTransform, Rotation};
    /// let a = RigidTransform::from_components([0.0, 0.0, 0.0], Rotation::<f64>::identity())?.as_dual_quat();
    /// let b = RigidTransform::from_components([2.0, 0.0, 0.0], Rotation::from_rotvec([0.0, 0.0, 1.0])?)?.as_dual_quat();
    /// // -b is the same motion as b: the hemisphere alignment blends it alike
    /// let minus_b = DualQuaternion::new(-b.real, -b.dual);
    /// let m1 = DualQuaternion::blend(&[a, b], Some(&[3.0, 1.0]))?.to_rigid_transform()?;
    /// let m2 = DualQuaternion::blend(&[a, minus_b], Some(&[3.0, 1.0]))?.to_rigid_transform()?;
    /// assert!(m1.approx_eq(m2, 1e-15, 1e-15));
    /// assert!(m1.rotation().angle() > 0.2 && m1.rotation().angle() < 0.3);
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn blend(dqs: &[Self], weights: Option<&[T]>) -> Result<Self, Error> {
        const WHAT: &str = "DualQuaternion::blend";
        if dqs.is_empty() {
            return Err(Error::InvalidArgument { what: WHAT, message: "the blend of no dual quaternions is undefined".into() });
        }
        let e = crate::estimate::check_weights(WHAT, "DualQuaternion::blend: weights", weights, dqs.len())?;
        let first = dqs[0].real;
        let mut sum = DualQuaternion::zero();
        for (i, dq) in dqs.iter().enumerate() {
            check_finite_element(WHAT, "dqs", i, &dq.to_array())?;
            let w = weights.map_or(T::one(), |w| ldexp(w[i], -e));
            let w = if first.dot(dq.real) < T::zero() { -w } else { w };
            sum = sum + *dq * w;
        }
        if !sum.is_finite() {
            return Err(Error::Overflow { what: WHAT, value: "the weighted sum of the dual quaternions".into() });
        }
        sum.normalize().map_err(|err| match err {
            Error::ZeroQuaternion { .. } => Error::ZeroQuaternion { what: "DualQuaternion::blend (the weighted sum of the real parts)" },
            other => other,
        })
    }
}

/// `q/‖r‖` for an `r` whose norm overflows: both scaled by the same exact power of two first.
#[cold]
fn scaled_div<T: Real>(q: Quaternion<T>, r: Quaternion<T>) -> Quaternion<T> {
    let e = crate::real::max_exponent(&r.to_array()).unwrap_or(0);
    let s = |x: Quaternion<T>| Quaternion::from_array(x.to_array().map(|c| ldexp(c, -e)));
    s(q) / s(r).norm()
}

impl<T: Real> RigidTransform<T> {
    /// The unit dual quaternion `[q_r, q_d]` with `q_d = ½ t q_r` (the rotation's quaternion
    /// as stored, so `q̂` and the transform have the same sign). Overflow-safe: `t/2` is formed
    /// first.
    ///
    /// ```
    /// use quatkit::{RigidTransform, Quaternion};
    /// let dq = RigidTransform::from_translation([2.0, 4.0, 6.0])?.as_dual_quat();
    /// assert_eq!(dq.dual, Quaternion::new(0.0, 1.0, 2.0, 3.0));
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    #[inline]
    pub fn as_dual_quat(self) -> DualQuaternion<T> {
        let q = self.rotation().quaternion();
        let h = self.translation().map(|x| x * T::lit(0.5));
        DualQuaternion { real: q, dual: Quaternion::from_vector(h) * q }
    }

    /// The rigid motion of a dual quaternion: `R` from `q_r/‖q_r‖` ([`Rotation::from_quaternion`])
    /// and `t = 2 vec(q_d q_r*)/‖q_r‖²` — the scalar part of `q_d q_r*`, `−q_r·q_d`, which is 0
    /// for a unit dual quaternion, is dropped (so the dual part is first made orthogonal to
    /// `q_r`, as [`DualQuaternion::normalize`] does). A unit `q̂` gives back `t` exactly to
    /// rounding.
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::ZeroQuaternion`] when `q_r = 0`; [`Error::Overflow`] when
    /// the translation is beyond the largest float (a tiny `q_r`).
    ///
    /// ```
    /// use quatkit::{rigid::DualQuaternion, Quaternion, RigidTransform};
    /// let dq = DualQuaternion::new(Quaternion::new(2.0, 0.0, 0.0, 0.0), Quaternion::new(0.0, 2.0, 4.0, 6.0));
    /// assert_eq!(RigidTransform::from_dual_quat(dq)?.translation(), [2.0, 4.0, 6.0]);
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn from_dual_quat(dq: DualQuaternion<T>) -> Result<Self, Error> {
        const WHAT: &str = "from_dual_quat";
        check_finite(WHAT, &dq.to_array())?;
        let rotation = Rotation::from_quaternion(dq.real).map_err(|_| Error::ZeroQuaternion { what: "from_dual_quat (the real part)" })?;
        let n = dq.real.norm();
        let d = if n.is_finite() { dq.dual / n } else { scaled_div(dq.dual, dq.real) };
        let t = (d * rotation.quaternion().conj()).vector().map(|x| x * T::lit(2.0));
        if !t.iter().all(|x| x.is_finite()) {
            return Err(Error::Overflow { what: WHAT, value: nums(&dq.to_array()) });
        }
        Ok(RigidTransform::from_parts_unchecked(rotation, t))
    }
}

impl<T: Real> From<RigidTransform<T>> for DualQuaternion<T> {
    fn from(t: RigidTransform<T>) -> Self {
        t.as_dual_quat()
    }
}

impl<T: Real> TryFrom<DualQuaternion<T>> for RigidTransform<T> {
    type Error = Error;
    fn try_from(dq: DualQuaternion<T>) -> Result<Self, Error> {
        RigidTransform::from_dual_quat(dq)
    }
}

/// `â + b̂`, componentwise.
impl<T: Real> Add for DualQuaternion<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        DualQuaternion { real: self.real + o.real, dual: self.dual + o.dual }
    }
}

/// `â − b̂`, componentwise.
impl<T: Real> Sub for DualQuaternion<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        DualQuaternion { real: self.real - o.real, dual: self.dual - o.dual }
    }
}

/// `−q̂` (the same rigid motion).
impl<T: Real> Neg for DualQuaternion<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        DualQuaternion { real: -self.real, dual: -self.dual }
    }
}

/// The dual-quaternion product `â b̂ = a_r b_r + ε (a_r b_d + a_d b_r)` (Hamilton products):
/// the composition "`b̂` first, then `â`" of rigid motions.
impl<T: Real> Mul for DualQuaternion<T> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        DualQuaternion { real: self.real * o.real, dual: self.real * o.dual + self.dual * o.real }
    }
}

/// `q̂ s` for a real `s`: every component scaled.
impl<T: Real> Mul<T> for DualQuaternion<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        DualQuaternion { real: self.real * s, dual: self.dual * s }
    }
}

/// `q̂ (a + ε b) = a q̂ + ε b q_r`: scaling by a dual number.
impl<T: Real> Mul<DualNumber<T>> for DualQuaternion<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: DualNumber<T>) -> Self {
        DualQuaternion { real: self.real * s.real, dual: self.dual * s.real + self.real * s.dual }
    }
}

impl<T: Real> DualQuaternion<T> {
    /// `true` when `self` equals `other` **as a rigid motion** to within the tolerances:
    /// every component `aᵢ` of `[q_r, q_d]` is within `atol + rtol |bᵢ|` of `other`'s `bᵢ`
    /// (NumPy's `isclose` rule), or every one is within that of `−bᵢ` — `q̂` and `−q̂` (both
    /// parts negated together) are the same motion, as `q` and `−q` are the same rotation.
    /// Negating one part alone is a different motion and is not equal. NaN is never equal.
    ///
    /// The componentwise test with `atol = ε` on unit dual quaternions bounds the rotation
    /// angle between the motions by about `4ε` (the chordal distance is at most `2ε`) and the
    /// translations' difference by about `2ε (2 + ‖t‖)` (`t = 2 q_d q_r*`); for tolerances stated as an angle and a distance, compare the
    /// transforms ([`RigidTransform::approx_eq`]).
    ///
    /// ```
    /// use quatkit::{rigid::DualQuaternion, RigidTransform, Rotation};
    /// let t = RigidTransform::from_components([1.0, -2.0, 0.5], Rotation::from_rotvec([0.3, -1.1, 0.4])?)?;
    /// let d = t.as_dual_quat();
    /// assert!(d.approx_eq(-d, 0.0, 0.0)); // the same motion
    /// assert!(!d.approx_eq(DualQuaternion::new(d.real, -d.dual), 1e-8, 0.0)); // not the same
    /// assert!(d.approx_eq(d * DualQuaternion::from_array([1.0, 1e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]), 1e-11, 0.0));
    /// let nan = DualQuaternion::from_array([f64::NAN; 8]);
    /// assert!(!nan.approx_eq(nan, 1.0, 1.0));
    /// # Ok::<(), quatkit::Error>(())
    /// ```
    pub fn approx_eq(self, other: Self, atol: T, rtol: T) -> bool {
        let (a, b) = (self.to_array(), other.to_array());
        let within = |sign: T| (0..8).all(|i| (a[i] - sign * b[i]).abs() <= atol + rtol * b[i].abs());
        within(T::one()) || within(-T::one())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    type X = RigidTransform<f64>;

    #[test]
    fn round_trip_and_zero_real_part() {
        let t = X::from_components([1e300, -2.0, 3.5], Rotation::from_rotvec([0.4, -0.1, 2.0]).unwrap()).unwrap();
        let back = X::from_dual_quat(t.as_dual_quat()).unwrap();
        assert!(back.approx_eq(t, 0.0, 4.0 * f64::EPSILON * 1e300));
        let zero = DualQuaternion::new(Quaternion::zero(), Quaternion::new(0.0, 1.0, 0.0, 0.0));
        assert!(matches!(X::from_dual_quat(zero), Err(Error::ZeroQuaternion { .. })));
        assert!(zero.inverse().is_err() && zero.normalize().is_err());
        let tiny = DualQuaternion::new(Quaternion::new(1e-300, 0.0, 0.0, 0.0), Quaternion::new(0.0, 1e10, 0.0, 0.0));
        assert!(matches!(X::from_dual_quat(tiny), Err(Error::Overflow { .. })));
        let huge = DualQuaternion::new(Quaternion::new(1.7e308, 1.7e308, 0.0, 0.0), Quaternion::new(0.0, 1.7e308, 0.0, 0.0));
        let h = X::from_dual_quat(huge).unwrap();
        assert!((h.translation()[0] - 1.0).abs() < 1e-15, "{h:?}");
    }

    #[test]
    fn blend_is_the_endpoint_for_one_weight_and_fails_on_opposites() {
        let a = X::from_components([1.0, 2.0, 3.0], Rotation::from_rotvec([0.0, 0.5, 0.0]).unwrap()).unwrap();
        let b = X::from_components([-1.0, 0.0, 3.0], Rotation::from_rotvec([0.0, 0.0, 1.5]).unwrap()).unwrap();
        let only_b = DualQuaternion::blend(&[a.as_dual_quat(), b.as_dual_quat()], Some(&[0.0, 2.0])).unwrap();
        assert!(only_b.to_rigid_transform().unwrap().approx_eq(b, 1e-15, 1e-15));
        let r = Rotation::from_quaternion(Quaternion::new(0.0, 1.0, 0.0, 0.0)).unwrap();
        let opposite = [X::identity().as_dual_quat(), X::from_rotation(r).as_dual_quat()];
        // orthogonal real parts: the sign choice keeps them, the sum is 1 + i (a valid blend)
        assert!(DualQuaternion::blend(&opposite, None).is_ok());
        assert!(DualQuaternion::<f64>::blend(&[], None).is_err());
        assert!(DualQuaternion::blend(&[a.as_dual_quat()], Some(&[-1.0])).is_err());
    }
}
