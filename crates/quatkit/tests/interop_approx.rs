//! The `approx` feature: quaternions compare componentwise, rotations up to the sign of the
//! quaternion (`q ≡ −q`), rigid transforms by their rotations (up to sign) and translations,
//! dual quaternions as motions (`q̂ ≡ −q̂`), with approx's tolerances doing what they say.
#![cfg(feature = "approx")]

mod interop_common;

use approx::{abs_diff_eq, assert_relative_eq, assert_ulps_eq, relative_eq, ulps_eq, AbsDiffEq, RelativeEq, UlpsEq};
use interop_common::{rotations, transforms};
use quatkit::{DualQuaternion, Quaternion, Real, RigidTransform, Rotation};

/// `x` moved by `n` ulps.
fn ulps(x: f64, n: i64) -> f64 {
    f64::from_bits((x.to_bits() as i64 + n) as u64)
}

#[test]
fn quaternions_compare_componentwise() {
    let q = Quaternion::new(0.5, -0.25, 2.0, 1e-3);
    let near = Quaternion::new(ulps(0.5, 3), -0.25, 2.0, 1e-3);
    let far = Quaternion::new(ulps(0.5, 5), -0.25, 2.0, 1e-3);
    assert_ulps_eq!(q, near); // default: 4 ulps
    assert!(!ulps_eq!(q, far));
    assert!(ulps_eq!(q, far, max_ulps = 5));
    assert!(!ulps_eq!(q, -q));
    assert!(abs_diff_eq!(q, q + Quaternion::new(0.0, 0.0, 0.0, 1e-9), epsilon = 2e-9));
    assert!(!abs_diff_eq!(q, q + Quaternion::new(0.0, 0.0, 0.0, 1e-9), epsilon = 5e-10));
    // relative: 2e-9 on a component of 2 (1e-9 relative) passes max_relative = 2e-9, fails 5e-10
    let d = q + Quaternion::new(0.0, 0.0, 2e-9, 0.0);
    assert!(relative_eq!(q, d, max_relative = 2e-9));
    assert!(!relative_eq!(q, d, max_relative = 5e-10));
    assert_eq!(Quaternion::<f64>::default_epsilon(), f64::EPSILON);
    assert_eq!(Quaternion::<f32>::default_max_ulps(), 4);
}

#[test]
fn rotations_respect_the_double_cover() {
    fn run<T: Real + RelativeEq<Epsilon = T> + UlpsEq<Epsilon = T>>() {
        let rs = rotations::<T>();
        for (i, &r) in rs.iter().enumerate() {
            let minus = Rotation::from_quaternion_unchecked(-r.quaternion());
            assert!(r.ulps_eq(&minus, T::default_epsilon(), 0), "{r:?}");
            assert!(r.abs_diff_eq(&minus, T::zero()));
            assert!(r.relative_eq(&minus, T::zero(), T::zero()));
            // a different rotation is different, with either sign
            let other = rs[(i + 7) % rs.len()];
            if r.angle_to(other) > T::lit(1e-3) {
                assert!(!r.relative_eq(&other, T::lit(1e-6), T::lit(1e-6)));
                assert!(!minus.relative_eq(&other, T::lit(1e-6), T::lit(1e-6)));
            }
        }
    }
    run::<f64>();
    run::<f32>();
}

#[test]
fn rotation_tolerances_bite() {
    let r = Rotation::from_rotvec([0.3, -0.2, 0.1]).unwrap();
    let turned = Rotation::from_rotvec([0.0, 0.0, 1e-9]).unwrap() * r; // 1e-9 rad away
    let minus = Rotation::from_quaternion_unchecked(-turned.quaternion());
    // componentwise ≤ 5e-10 apart (a 1e-9 rad turn moves the quaternion by 5e-10 in norm)
    assert!(abs_diff_eq!(r, minus, epsilon = 5e-10));
    assert!(!abs_diff_eq!(r, minus, epsilon = 1e-10));
    assert!(!ulps_eq!(r, minus));
    assert_relative_eq!(r * r.inverse(), Rotation::identity(), epsilon = 4.0 * f64::EPSILON);
}

#[test]
fn transforms_compare_rotations_up_to_sign_and_translations() {
    fn run<T: Real + RelativeEq<Epsilon = T> + UlpsEq<Epsilon = T>>() {
        let ts = transforms::<T>();
        for (i, &t) in ts.iter().enumerate() {
            let minus = RigidTransform::from_parts_unchecked(Rotation::from_quaternion_unchecked(-t.rotation().quaternion()), t.translation());
            assert!(t.ulps_eq(&minus, T::default_epsilon(), 0), "{t:?}");
            assert!(t.abs_diff_eq(&minus, T::zero()));
            // a translation moved by more than the tolerance is different, the rotation alike
            let [x, y, z] = t.translation();
            let moved = RigidTransform::from_components([x, y + T::lit(1e-3), z], t.rotation()).unwrap();
            assert!(!t.abs_diff_eq(&moved, T::lit(5e-4)));
            assert!(t.abs_diff_eq(&moved, T::lit(2e-3)));
            let other = ts[(i + 7) % ts.len()];
            if other.rotation().angle_to(t.rotation()) > T::lit(1e-3) {
                let turned = RigidTransform::from_parts_unchecked(other.rotation(), t.translation());
                assert!(!t.relative_eq(&turned, T::lit(1e-6), T::lit(1e-6)));
            }
        }
    }
    run::<f64>();
    run::<f32>();
}

#[test]
fn dual_quaternions_compare_as_motions() {
    fn run<T: Real + RelativeEq<Epsilon = T> + UlpsEq<Epsilon = T>>() {
        for t in transforms::<T>() {
            let d = t.as_dual_quat();
            // the same motion: both parts negated
            assert!(d.ulps_eq(&-d, T::default_epsilon(), 0));
            assert!(d.abs_diff_eq(&-d, T::zero()));
            // one part negated: another motion (unless that part is zero)
            let flipped = DualQuaternion::new(d.real, -d.dual);
            if d.dual.to_array().iter().any(|c| c.abs() > T::lit(1e-3)) {
                assert!(!d.abs_diff_eq(&flipped, T::lit(1e-6)), "{d:?}");
                assert!(!d.relative_eq(&flipped, T::lit(1e-6), T::lit(1e-6)));
                assert!(!d.abs_diff_eq(&DualQuaternion::new(-d.real, d.dual), T::lit(1e-6)));
            }
        }
    }
    run::<f64>();
    run::<f32>();
    // the tolerance bites on one component of eight
    let d = DualQuaternion::from_array([0.5, 0.5, 0.5, 0.5, 0.0, 1.0, -2.0, 0.25]);
    let near = DualQuaternion::from_array([0.5, 0.5, 0.5, 0.5, 0.0, 1.0, -2.0, ulps(0.25, 3)]);
    let far = DualQuaternion::from_array([0.5, 0.5, 0.5, 0.5, 0.0, 1.0, -2.0, ulps(0.25, 5)]);
    assert_ulps_eq!(d, near);
    assert_ulps_eq!(-d, near);
    assert!(!ulps_eq!(d, far) && !ulps_eq!(-d, far));
    // and the approx traits agree with DualQuaternion::approx_eq on which sign is allowed
    assert!(d.approx_eq(-d, 0.0, 0.0) && !d.approx_eq(DualQuaternion::new(d.real, -d.dual), 1e-6, 0.0));
    assert_relative_eq!(d * d.inverse().unwrap(), DualQuaternion::identity(), epsilon = 4.0 * f64::EPSILON);
}
