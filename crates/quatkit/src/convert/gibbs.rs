//! The classical Rodrigues (Gibbs) vector `g = v/s = tan(θ/2) k̂`.
//!
//! The same for `q` and `−q`; infinite at θ = π, where a rotation has no Gibbs vector.
//! Back: `q = [1, g]/√(1 + |g|²)`, with an overflow-safe norm so that `|g|` up to the
//! largest float works.

use crate::error::{check_finite, Error};
use crate::quaternion::Quaternion;
use crate::real::{vec3, Real};
use crate::Rotation;

impl<T: Real> Rotation<T> {
    /// The Gibbs vector `g = v/s`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for a 180° rotation (`s = 0`), which has none.
    ///
    /// ```
    /// use quatkit::{Quaternion, Rotation};
    /// let r = Rotation::from_axis_angle([1.0, 0.0, 0.0], 0.5f64).unwrap();
    /// assert!((r.to_gibbs().unwrap()[0] - 0.25f64.tan()).abs() < 1e-16);
    /// let half_turn = Rotation::from_quaternion_unchecked(Quaternion::new(0.0, 1.0, 0.0, 0.0));
    /// assert!(half_turn.to_gibbs().is_err());
    /// ```
    pub fn to_gibbs(self) -> Result<[T; 3], Error> {
        let q = self.quaternion();
        if q.w == T::zero() {
            return Err(Error::InvalidArgument {
                what: "to_gibbs",
                message: "a 180° rotation has no Gibbs vector (it is tan(θ/2) k̂, infinite at θ = π); \
                          use modified Rodrigues parameters or a rotation vector"
                    .into(),
            });
        }
        Ok(vec3::scale(q.vector(), T::one() / q.w))
    }

    /// The rotation of the Gibbs vector `g`: `q = [1, g]/√(1 + |g|²)`, unit to 2 ulp, for any
    /// finite `g` (`|g|` beyond the largest float too: a rotation by nearly π).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/∞ components.
    pub fn from_gibbs(g: [T; 3]) -> Result<Self, Error> {
        check_finite("from_gibbs", &g)?;
        let q = Quaternion::new(T::one(), g[0], g[1], g[2]);
        let u = q.unit_or_none().expect("the scalar part is 1");
        Ok(Rotation::from_quaternion_unchecked(u))
    }
}
