//! Angle-axis: `q = [cos(θ/2), sin(θ/2) k̂]` and back with `θ = 2 atan2(‖v‖, s)`, `k̂ = v/‖v‖`.

use crate::error::{check_finite, Error};
use crate::quaternion::Quaternion;
use crate::real::{vec3, Real};
use crate::Rotation;

impl<T: Real> Rotation<T> {
    /// The rotation by `angle` radians about `axis` (right-hand rule), the lecture's
    /// `q = [cos(θ/2), sin(θ/2) k̂]` with `k̂ = axis/‖axis‖`. Any finite angle and any finite
    /// non-zero axis are accepted (`[1.7e308; 3]`, whose norm overflows, or subnormal ones
    /// too); the result is unit to 2 ulp.
    ///
    /// # Errors
    /// [`Error::ZeroAxis`] for a zero axis, [`Error::NonFinite`] for NaN/∞ in `axis` or `angle`.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let r = Rotation::from_axis_angle([0.0, 0.0, 2.0], std::f64::consts::PI).unwrap();
    /// assert_eq!(r.to_array(), [std::f64::consts::FRAC_PI_2.cos(), 0.0, 0.0, 1.0]);
    /// assert!(Rotation::from_axis_angle([0.0; 3], 1.0).is_err());
    /// ```
    pub fn from_axis_angle(axis: [T; 3], angle: T) -> Result<Self, Error> {
        check_finite("from_axis_angle", &[axis[0], axis[1], axis[2], angle])?;
        let Some(k) = vec3::unit(axis) else {
            return Err(Error::ZeroAxis { what: "from_axis_angle" });
        };
        let half = angle * T::lit(0.5);
        let (s, c) = half.sin_cos();
        // k̂ carries up to ~1.5 ulp of norm error; bring q back to within an ulp of unit.
        let q = Quaternion::from_parts(c, vec3::scale(k, s));
        Ok(Rotation::from_nearly_unit(q, q.norm()))
    }

    /// The unit axis `k̂` and angle `θ ∈ [0, π]` of the rotation: `θ = 2 atan2(‖v‖, s)` on the
    /// canonical quaternion (`s ≥ 0`), `k̂ = v/‖v‖`. The identity has no axis; it returns
    /// `([1, 0, 0], 0)`.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let (axis, angle) = Rotation::from_axis_angle([0.0f64, -3.0, 0.0], 0.5).unwrap().to_axis_angle();
    /// assert_eq!(axis, [0.0, -1.0, 0.0]);
    /// assert!((angle - 0.5).abs() < 1e-16);
    /// ```
    pub fn to_axis_angle(self) -> ([T; 3], T) {
        let q = self.canonical().quaternion();
        let v = q.vector();
        let n = vec3::norm(v);
        if n == T::zero() {
            return ([T::one(), T::zero(), T::zero()], T::zero());
        }
        ([v[0] / n, v[1] / n, v[2] / n], T::lit(2.0) * n.atan2(q.w))
    }
}
