//! The lane kernel of [`crate::batch::random`]: Shoemake's map from three uniforms to a
//! unit quaternion ([`Rotation::from_uniforms`], `src/random.rs`), with the vector
//! `sin_cos` of [`super::math`]. Every lane is valid (`2πu < 2π` is inside the reduction's
//! range).

use super::math::sin_cos;
use super::rotation::from_product;
use super::run::Kernel1;
use super::{M, V};
use crate::error::Error;
use crate::real::Real;
use crate::Rotation;
use pulp::Simd;

/// Uniforms `[u1, u2, u3]` → the rotation's quaternion.
pub(crate) struct Shoemake;
impl<T: Real> Kernel1<T> for Shoemake {
    type A = [T; 3];
    type O = [T; 4];

    #[inline(always)]
    fn lanes<S: Simd>(&self, s: S, u: [V<S, T>; 3]) -> ([V<S, T>; 4], M<S, T>) {
        let one = u[0].lit(1.0);
        let (r1, r2) = ((one - u[0]).sqrt(), u[0].sqrt());
        let tau = u[0].lit(core::f64::consts::TAU);
        let (s1, c1, _) = sin_cos(tau * u[1]);
        let (s2, c2, _) = sin_cos(tau * u[2]);
        let (q, _) = from_product([r1 * c1, r1 * s1, r2 * c2, r2 * s2]);
        (q, M::yes(s))
    }

    #[inline(always)]
    fn scalar(&self, u: [T; 3]) -> Result<[T; 4], Error> {
        Ok(Rotation::from_uniforms(u).to_array())
    }
}
