//! Modified Rodrigues parameters `p = v/(1 + s) = tan(θ/4) k̂` (Schaub & Junkins,
//! *Analytical Mechanics of Space Systems*, §3.8).
//!
//! `q` and `−q` give the two "shadow" sets `p` and `−p/|p|²`; quatkit returns the one with
//! `|p| ≤ 1` (from the canonical `s ≥ 0`), so `|p| = 1` exactly at θ = π.
//! Back: `q = [1 − |p|², 2p] / (1 + |p|²)`, normalised by its computed norm (which keeps the
//! vector part's direction to one rounding), on the shadow set only where `|p|²` would overflow.

use crate::error::{check_finite, Error};
use crate::quaternion::Quaternion;
use crate::real::{vec3, Real};
use crate::Rotation;

impl<T: Real> Rotation<T> {
    /// The modified Rodrigues parameters with `|p| ≤ 1`: `p = v/(1 + s)` of the canonical
    /// quaternion (no division by a small number: `1 + s ≥ 1`).
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let r = Rotation::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::PI).unwrap();
    /// assert!((r.to_mrp()[2] - 1.0).abs() < 1e-15); // tan(π/4) = 1
    /// ```
    pub fn to_mrp(self) -> [T; 3] {
        let q = self.canonical().quaternion();
        vec3::scale(q.vector(), T::one() / (T::one() + q.w))
    }

    /// The rotation of the modified Rodrigues parameters `p` (any length: `p` and its shadow
    /// `−p/|p|²` give the same rotation).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/∞ components.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let p = [0.1, -0.2, 0.3];
    /// let r = Rotation::from_mrp(p).unwrap();
    /// let n2 = 0.14f64;
    /// let shadow = Rotation::from_mrp([-0.1 / n2, 0.2 / n2, -0.3 / n2]).unwrap();
    /// assert!(r.angle_to(shadow) < 1e-15);
    /// ```
    pub fn from_mrp(p: [T; 3]) -> Result<Self, Error> {
        check_finite("from_mrp", &p)?;
        let n = vec3::norm(p);
        // Beyond √(max)/4, |p|² would overflow: use the shadow set −p/|p|², the same rotation.
        let p = if n > T::max_value().sqrt() * T::lit(0.25) { vec3::scale(p, -T::one() / n / n) } else { p };
        // [1 − |p|², 2p] has norm 1 + |p|²; dividing by its computed norm instead keeps the
        // vector part's direction exact to one rounding.
        let q = Quaternion::from_parts(T::one() - vec3::dot(p, p), vec3::scale(p, T::lit(2.0)));
        Ok(Rotation::from_quaternion_unchecked(q.normalize_unchecked()))
    }
}
