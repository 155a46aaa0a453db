//! Property-based tests (proptest) on random and adversarial inputs: angles near 0 and π,
//! nearly equal and nearly opposite rotations.

mod common;
use common::strategies::{axis, hard_angle};
use proptest::prelude::*;
use quatkit::{Quaternion, Rotation};
use std::f64::consts::PI;

type R = Rotation<f64>;

fn rotation() -> impl Strategy<Value = R> {
    prop_oneof![
        prop::array::uniform4(-1.0f64..1.0)
            .prop_filter("non-zero", |q| q.iter().map(|x| x * x).sum::<f64>() > 1e-6)
            .prop_map(|q| R::from_quaternion(Quaternion::from_array(q)).unwrap()),
        (axis(), hard_angle()).prop_map(|(a, t)| R::from_axis_angle(a, t).unwrap()),
    ]
}

fn vector() -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-10.0f64..10.0)
}

fn quaternion() -> impl Strategy<Value = Quaternion<f64>> {
    prop::array::uniform4(-10.0f64..10.0).prop_map(Quaternion::from_array)
}

fn norm3(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn dist3(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm3([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn apply_preserves_length_and_all_forms_agree(r in rotation(), p in vector()) {
        // The two-cross-product form rounds to a few ulp of |p| (≤ 2 ulp on the mpmath
        // vectors; adversarial search near π finds ~6 ulp): 2e-15 is ~9 ulp.
        let a = r.apply(p);
        let scale = 2e-15 * (1.0 + norm3(p));
        prop_assert!((norm3(a) - norm3(p)).abs() <= scale);
        prop_assert!(dist3(a, r.apply_sandwich(p).vector()) <= scale);
        prop_assert!(dist3(a, r.apply_expanded(p)) <= scale);
        let m = r.to_matrix();
        let mp: [f64; 3] = core::array::from_fn(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2]);
        prop_assert!(dist3(a, mp) <= 2.0 * scale);
        prop_assert!(dist3(r.apply_inverse(a), p) <= 4.0 * scale);
    }

    #[test]
    fn composition_is_rotation_after_rotation(r1 in rotation(), r0 in rotation(), p in vector()) {
        let scale = 2e-15 * (1.0 + norm3(p));
        prop_assert!(dist3((r1 * r0).apply(p), r1.apply(r0.apply(p))) <= scale);
        prop_assert!((r0 * r0.inverse()).angle() <= 1e-15);
    }

    #[test]
    fn matrix_round_trip(r in rotation()) {
        // tests/accuracy.rs holds the 1e-15 target over 1e5 rotations (worst seen 9e-16);
        // proptest's wider search finds up to ~1.05e-15 (R's entries round to ~2.6 ulp).
        let back = R::from_matrix(r.to_matrix()).unwrap();
        prop_assert!(r.angle_to(back) <= 1.5e-15, "error {}", r.angle_to(back));
        prop_assert!(back.quaternion().w >= 0.0);
    }

    #[test]
    fn orthogonalize_recovers_a_perturbed_rotation(r in rotation(), noise in prop::array::uniform9(-1e-3f64..1e-3)) {
        let mut m = r.to_matrix();
        for i in 0..3 { for j in 0..3 { m[i][j] += noise[3 * i + j]; } }
        let o = R::from_matrix_orthogonalized(m).unwrap();
        prop_assert!(o.angle_to(r) < 1e-2);
        let o2 = R::from_matrix_orthogonalized(o.to_matrix()).unwrap();
        prop_assert!(o2.angle_to(o) < 1e-14);
    }

    #[test]
    fn rotvec_round_trip(r in rotation()) {
        let v = r.to_rotvec();
        prop_assert!(norm3(v) <= PI * (1.0 + 4.0 * f64::EPSILON));
        // Exp and Log are each within ~1 ulp of the exact maps (tests/accuracy.rs); near π an
        // ulp of |v| (4.4e-16) moves the rotation by as much, so the round trip gets twice that.
        let back = R::from_rotvec(v).unwrap();
        prop_assert!(back.angle_to(r) <= 2e-15, "error {}", back.angle_to(r));
        prop_assert!((norm3(v) - r.angle()).abs() <= 1e-15 * (1.0 + r.angle()));
    }

    #[test]
    fn angle_between_nearly_equal_and_nearly_opposite(r in rotation(), a in axis(), e in -12.0f64..-1.0, flip in any::<bool>()) {
        let small = 10f64.powf(e);
        let s = R::from_axis_angle(a, small).unwrap();
        let near = r * s;
        let near = if flip { R::from_quaternion_unchecked(-near.quaternion()) } else { near };
        prop_assert!((r.angle_to(near) - small).abs() <= 2e-15, "{} vs {}", r.angle_to(near), small);
        prop_assert_eq!(r.angle_to(near), near.angle_to(r));
        let opposite = r * R::from_axis_angle(a, PI - small).unwrap();
        prop_assert!((r.angle_to(opposite) - (PI - small)).abs() <= 4e-15);
    }

    #[test]
    fn slerp_is_unit_constant_speed_and_shortest(r0 in rotation(), a in axis(), t in hard_angle(), h in 0.0f64..1.0, flip in any::<bool>()) {
        let r1 = r0 * R::from_axis_angle(a, t).unwrap();
        let r1 = if flip { R::from_quaternion_unchecked(-r1.quaternion()) } else { r1 };
        let total = r0.angle_to(r1);
        let s = r0.slerp(r1, h);
        prop_assert!(s.norm_error().abs() <= 4.0 * f64::EPSILON);
        prop_assert!((r0.angle_to(s) - h * total).abs() <= 2e-15, "{} vs {}", r0.angle_to(s), h * total);
        prop_assert!((s.angle_to(r1) - (1.0 - h) * total).abs() <= 2e-15);
        prop_assert_eq!(r0.slerp(r1, 0.0), r0);
        prop_assert!(r0.slerp(r1, 1.0).angle_to(r1) <= 1e-15);
        prop_assert!(s.angle_to(r0.slerp_power(r1, h)) <= 2e-15);
        let n = r0.nlerp(r1, h);
        prop_assert!(n.norm_error().abs() <= 4.0 * f64::EPSILON);
        prop_assert!(r0.angle_to(n) <= total + 1e-15);
    }

    #[test]
    fn canonical_form_is_unique(r in rotation()) {
        let c = r.canonical();
        let m = R::from_quaternion_unchecked(-r.quaternion()).canonical();
        prop_assert_eq!(c, m);
        prop_assert!(c.same_rotation(r));
        prop_assert!(c.quaternion().w >= 0.0);
    }

    #[test]
    fn quaternion_algebra(a in quaternion(), b in quaternion(), c in quaternion()) {
        let tol = 1e-14 * (1.0 + a.norm() * b.norm() * c.norm());
        prop_assert!(((a * b) * c - a * (b * c)).norm() <= tol);
        prop_assert!(((a + b) * c - (a * c + b * c)).norm() <= tol);
        prop_assert!(((a * b).norm() - a.norm() * b.norm()).abs() <= 1e-14 * (1.0 + a.norm() * b.norm()));
        prop_assert!(((a * b).conj() - b.conj() * a.conj()).norm() <= tol);
        if a.norm() > 1e-3 {
            let inv = a.inverse().unwrap();
            prop_assert!((a * inv - Quaternion::identity()).norm() <= 1e-14);
            prop_assert!((a.ln().exp() - a).norm() <= 1e-14 * (1.0 + a.norm()));
        }
    }
}
