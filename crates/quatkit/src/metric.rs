//! Distances between rotations (the lecture's advantage 3).
//!
//! * chordal: `d(q, p) = min(‖q − p‖, ‖q + p‖) = 2 sin(θ/4)`, at most `√2` — the lecture's
//!   `min[E(q, p), E(q, −p)]`;
//! * angle: the geodesic angle `θ ∈ [0, π]` of the rotation `p q*` that takes `q` to `p`,
//!   computed as `θ = 4 atan2(‖q − p‖, ‖q + p‖)` (with `p` on `q`'s side of the sphere).
//!   The differences `q − p` are exact for nearby quaternions (Sterbenz), so the angle keeps
//!   full relative accuracy even at `1e-8` rad, where `2 acos(|q·p|)` keeps none.

use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::Rotation;

/// The lecture's `d(q, p) = min[E(q, p), E(q, −p)]` for any two quaternions, where
/// `E(q, p) = ‖q − p‖`.
///
/// ```
/// use quatkit::{metric, Quaternion};
/// let q = Quaternion::new(1.0, 0.0, 0.0, 0.0);
/// assert_eq!(metric::lecture_distance(q, -q), 0.0);
/// ```
pub fn lecture_distance<T: Real>(q: Quaternion<T>, p: Quaternion<T>) -> T {
    (q - p).norm().min((q + p).norm())
}

impl<T: Real> Rotation<T> {
    /// The chordal distance `min(‖q − p‖, ‖q + p‖) = 2 sin(θ/4)` in `[0, √2]`.
    #[inline]
    pub fn chordal_distance(self, other: Self) -> T {
        let (q, p) = aligned(self, other);
        (q - p).norm()
    }

    /// The geodesic angle `θ ∈ [0, π]` between two rotations: the rotation angle of
    /// `other * self.inverse()`, computed without cancellation.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// let a = Rotation::from_rotvec([0.3f64, -0.2, 0.9]).unwrap();
    /// let b = a * Rotation::from_rotvec([1e-8, 0.0, 0.0]).unwrap();
    /// assert!((a.angle_to(b) / 1e-8 - 1.0).abs() < 1e-7);
    /// ```
    #[inline]
    pub fn angle_to(self, other: Self) -> T {
        let (q, p) = aligned(self, other);
        T::lit(4.0) * (q - p).norm().atan2((q + p).norm())
    }
}

/// The two quaternions, the second negated if needed so that `q·p ≥ 0`.
#[inline]
pub(crate) fn aligned<T: Real>(a: Rotation<T>, b: Rotation<T>) -> (Quaternion<T>, Quaternion<T>) {
    let (q, p) = (a.quaternion(), b.quaternion());
    if q.dot(p) < T::zero() {
        (q, -p)
    } else {
        (q, p)
    }
}
