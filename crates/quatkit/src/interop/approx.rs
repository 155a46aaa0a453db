//! `approx` feature: [`AbsDiffEq`], [`RelativeEq`] and [`UlpsEq`] for [`Quaternion`],
//! [`Rotation`], [`RigidTransform`] and [`DualQuaternion`], so `assert_relative_eq!`,
//! `assert_abs_diff_eq!` and `assert_ulps_eq!` take them. The epsilon is a `T`, the defaults
//! are those of `T` (`f64::EPSILON`, 4 ulps).
//!
//! * **Quaternions** compare componentwise, `w, x, y, z` each within the tolerance:
//!   algebra, so `q` and `−q` differ (as `==`).
//! * **Rotations respect the double cover**: `r ≈ s` when `r`'s quaternion is componentwise
//!   close to `s`'s **or to its negative**, since `q` and `−q` are the same rotation. (So
//!   these are not `PartialEq` with a tolerance — `==` on `Rotation` compares the stored
//!   quaternions — but the rotation comparison [`Rotation::same_rotation`] with one.) Close
//!   componentwise within `ε` means a rotation angle between them of at most about `4ε`
//!   (the chordal distance `min ‖q ∓ p‖ ≤ 2ε`, and the angle is `4 asin(d/2)`); for a
//!   tolerance stated as an angle, use [`Rotation::approx_eq`].
//! * **Rigid transforms** compare their rotations as above (`q ≡ −q`) and their translations
//!   componentwise; for an angle and a distance, use [`RigidTransform::approx_eq`].
//! * **Dual quaternions compare as rigid motions**: `[q_r, q_d] ≈ [p_r, p_d]` when the eight
//!   components are close to `[p_r, p_d]` or all eight to `[−p_r, −p_d]` (the same motion;
//!   negating one part alone is not): the sign rule of [`DualQuaternion::approx_eq`] and Python's
//!   `DualQuaternion.approx_equal`. Their `==` stays componentwise.
//!
//! ```
//! use approx::{assert_relative_eq, assert_ulps_eq, relative_ne};
//! use quatkit::{Quaternion, Rotation};
//! let r = Rotation::<f64>::from_rotvec([0.3, -0.2, 0.1])?;
//! let minus = Rotation::from_quaternion_unchecked(-r.quaternion());
//! assert_ulps_eq!(r, minus); // the same rotation
//! assert!(relative_ne!(r.quaternion(), minus.quaternion())); // not the same quaternion
//! assert_relative_eq!(r * r.inverse(), Rotation::identity(), epsilon = 1e-15);
//!
//! let t = quatkit::RigidTransform::from_components([1.0, 2.0, 3.0], r)?;
//! assert_relative_eq!(t * t.inverse(), quatkit::RigidTransform::identity(), epsilon = 1e-15);
//! let d = t.as_dual_quat();
//! assert_ulps_eq!(d, -d); // the same motion
//! assert!(relative_ne!(d, quatkit::DualQuaternion::new(d.real, -d.dual)));
//! # Ok::<(), quatkit::Error>(())
//! ```

use crate::real::Real;
use crate::{DualQuaternion, Quaternion, RigidTransform, Rotation};
use ::approx::{AbsDiffEq, RelativeEq, UlpsEq};

/// `true` when `same(a_i, b_i)` holds for all four components.
#[inline]
fn componentwise<T: Real>(a: &Quaternion<T>, b: &Quaternion<T>, same: impl Fn(&T, &T) -> bool) -> bool {
    a.to_array().iter().zip(&b.to_array()).all(|(x, y)| same(x, y))
}

/// `true` when `a` is componentwise close to `b` or to `−b`.
#[inline]
fn either_sign<T: Real>(a: &Rotation<T>, b: &Rotation<T>, same: impl Fn(&T, &T) -> bool) -> bool {
    let (p, q) = (a.quaternion(), b.quaternion());
    componentwise(&p, &q, &same) || componentwise(&p, &-q, &same)
}

/// `true` when the translations are componentwise close and the rotations close up to sign.
#[inline]
fn rotation_up_to_sign_and_translation<T: Real>(a: &RigidTransform<T>, b: &RigidTransform<T>, same: impl Fn(&T, &T) -> bool) -> bool {
    a.translation().iter().zip(&b.translation()).all(|(x, y)| same(x, y)) && either_sign(&a.rotation(), &b.rotation(), &same)
}

/// `true` when all eight components of `a` are close to `b`'s, or all eight to `−b`'s.
#[inline]
fn same_motion<T: Real>(a: &DualQuaternion<T>, b: &DualQuaternion<T>, same: impl Fn(&T, &T) -> bool) -> bool {
    let all = |b: [T; 8]| a.to_array().iter().zip(&b).all(|(x, y)| same(x, y));
    all(b.to_array()) || all((-*b).to_array())
}

/// The three traits for `$ty`, whose components are compared by `$compare`.
macro_rules! approx_traits {
    ($ty:ident, $compare:ident) => {
        impl<T: Real + AbsDiffEq<Epsilon = T>> AbsDiffEq for $ty<T> {
            type Epsilon = T;
            fn default_epsilon() -> T {
                T::default_epsilon()
            }
            fn abs_diff_eq(&self, other: &Self, epsilon: T) -> bool {
                $compare(self, other, |a, b| a.abs_diff_eq(b, epsilon))
            }
        }

        impl<T: Real + RelativeEq<Epsilon = T>> RelativeEq for $ty<T> {
            fn default_max_relative() -> T {
                T::default_max_relative()
            }
            fn relative_eq(&self, other: &Self, epsilon: T, max_relative: T) -> bool {
                $compare(self, other, |a, b| a.relative_eq(b, epsilon, max_relative))
            }
        }

        impl<T: Real + UlpsEq<Epsilon = T>> UlpsEq for $ty<T> {
            fn default_max_ulps() -> u32 {
                T::default_max_ulps()
            }
            fn ulps_eq(&self, other: &Self, epsilon: T, max_ulps: u32) -> bool {
                $compare(self, other, |a, b| a.ulps_eq(b, epsilon, max_ulps))
            }
        }
    };
}

approx_traits!(Quaternion, componentwise);
approx_traits!(Rotation, either_sign);
approx_traits!(RigidTransform, rotation_up_to_sign_and_translation);
approx_traits!(DualQuaternion, same_motion);
