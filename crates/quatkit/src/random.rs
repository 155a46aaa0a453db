//! Uniformly random rotations (the lecture's advantage 5): uniform under the Haar measure
//! of SO(3), from a caller-supplied, seedable RNG. Two exact methods, each where it is the
//! faster one:
//!
//! * [`Rotation::random`], one at a time: four independent standard normals, normalised. The
//!   4-D standard normal is isotropic, so its direction is uniform on S³, which is the Haar
//!   measure on SO(3) pushed through the double cover (M. E. Muller, "A note on a method for
//!   generating points uniformly on n-dimensional spheres", *Comm. ACM* 2(4), 1959, pp. 19–20).
//!   The ziggurat normals need no transcendental function.
//! * [`crate::batch::random`], in SIMD lanes: Shoemake's map (K. Shoemake, "Uniform random
//!   rotations", in D. Kirk (ed.), *Graphics Gems III*, Academic Press, 1992, pp. 124–132)
//!   from three independent uniforms `u1, u2, u3` on `[0, 1)`,
//!   `q = (√(1 − u1) cos 2πu2, √(1 − u1) sin 2πu2, √u1 cos 2πu3, √u1 sin 2πu3)`:
//!   `|q|² = (1 − u1) + u1`, the two pairs uniform on circles whose squared radii split the
//!   unit uniformly, as for a uniform point of S³. No rejection and no branch: three draws
//!   and two vector sines and cosines per rotation.
//!
//! Either way the rotation angle has density `(1 − cos θ)/π` on `[0, π]`, i.e. CDF
//! `(θ − sin θ)/π` (tests/random.rs checks it, the axes and the rotated vectors by
//! Kolmogorov–Smirnov, for both methods).

use crate::quaternion::Quaternion;
use crate::real::Real;
use crate::Rotation;
use rand::Rng;

impl<T: Real> Rotation<T> {
    /// One uniformly random rotation (four normals, normalised: see the module).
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

    /// Shoemake's map from three uniforms on `[0, 1)` to a rotation (see the module),
    /// renormalised to 2 ulp: the scalar form of [`crate::batch::random`]'s lanes.
    #[inline]
    pub(crate) fn from_uniforms(u: [T; 3]) -> Self {
        let (r1, r2) = ((T::one() - u[0]).sqrt(), u[0].sqrt());
        let tau = T::lit(core::f64::consts::TAU);
        let (s1, c1) = (tau * u[1]).sin_cos();
        let (s2, c2) = (tau * u[2]).sin_cos();
        Rotation::from_product(Quaternion::new(r1 * c1, r1 * s1, r2 * c2, r2 * s2))
    }
}
