//! Uniformly random rotations (the lecture's advantage 5): uniform under the Haar measure
//! of SO(3), from a caller-supplied, seedable RNG.
//!
//! Method: four independent standard normals, normalised. The 4-D standard normal is
//! isotropic, so its direction is uniform on S³, which is the Haar measure on SO(3) pushed
//! through the double cover (Muller 1959; Shoemake 1992 for the rotation view). The rotation
//! angle then has density `(1 − cos θ)/π` on `[0, π]`, i.e. CDF `(θ − sin θ)/π`.

use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::Rotation;
use rand::Rng;

impl<T: Real> Rotation<T> {
    /// One uniformly random rotation.
    ///
    /// ```
    /// use quatkit::Rotation;
    /// use rand::SeedableRng;
    /// let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(7);
    /// let r: Rotation<f64> = Rotation::random(&mut rng);
    /// assert!(r.norm_error().abs() < 1e-15);
    /// ```
    #[inline(always)]
    pub fn random<R: Rng + ?Sized>(rng: &mut R) -> Self {
        loop {
            let q = Quaternion::new(
                T::sample_standard_normal(rng),
                T::sample_standard_normal(rng),
                T::sample_standard_normal(rng),
                T::sample_standard_normal(rng),
            );
            // The chance of a norm below 1e-3 is about 1e-13; rejecting keeps the direction exact.
            let n = q.norm();
            if n > T::lit(1e-3) {
                return Rotation::from_quaternion_unchecked(q / n);
            }
        }
    }
}
