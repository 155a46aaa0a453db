//! Rotation vectors `φ = θ k̂`: the exponential and logarithm maps between so(3) ≅ ℝ³ and SO(3).
//!
//! `Exp(φ) = [cos(θ/2), sin(θ/2) φ/θ]` with `sin(θ/2)/θ = sinc(θ/2)/2` from [`Real::sinc`],
//! and `Log(q) = 2 atan2(‖v‖, s) v/‖v‖` on the canonical quaternion (`s ≥ 0`), so that
//! `‖Log q‖ ≤ π`. Both keep full relative accuracy from `θ = 1e-300` to `π`: the norm is
//! underflow-safe, no `θ²` is formed, and no `acos` is taken.

use crate::error::{check_finite, Error};
use crate::quaternion::Quaternion;
use crate::real::{vec3, Real};
use crate::Rotation;

impl<T: Real> Rotation<T> {
    /// The rotation by `‖φ‖` radians about `φ/‖φ‖` (the exponential map `Exp(φ)`), unit to
    /// 2 ulp. Any finite `φ` works, also one whose norm overflows (`[1.7e308; 3]`: the angle
    /// is then taken as `2 ‖φ/2‖`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if `φ` has NaN/∞.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let r = Rotation::from_rotvec([1e-300, 0.0, 0.0]).unwrap();
    /// assert_eq!(r.to_array(), [1.0, 5e-301, 0.0, 0.0]);
    /// assert_eq!(r.to_rotvec(), [1e-300, 0.0, 0.0]);
    /// ```
    #[inline]
    pub fn from_rotvec(phi: [T; 3]) -> Result<Self, Error> {
        check_finite("from_rotvec", &phi)?;
        Ok(Self::from_rotvec_unchecked(phi))
    }

    /// [`from_rotvec`](Self::from_rotvec) without the finiteness check (a NaN or ∞ in `φ`
    /// gives NaN components).
    #[inline]
    pub fn from_rotvec_unchecked(phi: [T; 3]) -> Self {
        let theta = vec3::norm(phi);
        if !theta.is_finite() {
            return Self::from_huge_rotvec(phi);
        }
        let half = theta * T::lit(0.5);
        let k = half.sinc() * T::lit(0.5);
        Rotation::from_product(Quaternion::from_parts(half.cos(), vec3::scale(phi, k)))
    }

    /// `Exp(φ)` for a finite `φ` whose norm overflows: `θ/2 = ‖φ/2‖`, direction `φ/‖φ‖`.
    #[cold]
    fn from_huge_rotvec(phi: [T; 3]) -> Self {
        let half_phi = vec3::scale(phi, T::lit(0.5));
        let half = vec3::norm(half_phi);
        match vec3::unit(half_phi) {
            Some(k) if half.is_finite() => {
                let (s, c) = half.sin_cos();
                Rotation::from_product(Quaternion::from_parts(c, vec3::scale(k, s)))
            }
            _ => Rotation::from_quaternion_unchecked(Quaternion::new(T::nan(), T::nan(), T::nan(), T::nan())),
        }
    }

    /// The rotation vector `θ k̂` with `θ ∈ [0, π]` (the logarithm map `Log(q)`); at exactly
    /// `θ = π` the direction follows [`Rotation::canonical`].
    #[inline]
    pub fn to_rotvec(self) -> [T; 3] {
        log_unit(self.canonical().quaternion())
    }
}

/// `2 atan2(‖v‖, s) v/‖v‖` for a unit quaternion as it is (no canonical sign): the rotation
/// vector of angle in `[0, π]` for `s ≥ 0`, in `(π, 2π]` for `s < 0`.
#[inline]
pub(crate) fn log_unit<T: Real>(q: Quaternion<T>) -> [T; 3] {
    let v = q.vector();
    let n = vec3::norm(v);
    if n == T::zero() {
        return [T::zero(); 3];
    }
    vec3::scale(v, T::lit(2.0) * n.atan2(q.w) / n)
}
