//! MRP, Gibbs vectors, shortest arcs, Wahba's problem and the mean: properties on random
//! and adversarial inputs (the mpmath comparisons are in accuracy_estimates.rs).

mod common;
use common::strategies::{axis, hard_angle};
use proptest::prelude::*;
use quatkit::{Quaternion, Rotation};
use std::f64::consts::PI;

type R = Rotation<f64>;

fn rotation() -> impl Strategy<Value = R> {
    (axis(), hard_angle()).prop_map(|(a, t)| R::from_axis_angle(a, t).unwrap())
}

fn norm3(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn mrp_round_trip_and_shadow(r in rotation()) {
        let p = r.to_mrp();
        prop_assert!(norm3(p) <= 1.0 + 4.0 * f64::EPSILON);
        // each direction is within a few ulp of the exact map (accuracy_estimates.rs); a
        // round trip near π adds them up to ~1.1e-15
        prop_assert!(R::from_mrp(p).unwrap().angle_to(r) <= 2e-15, "{}", R::from_mrp(p).unwrap().angle_to(r));
        let n2 = p.iter().map(|x| x * x).sum::<f64>();
        if n2 > 1e-200 {
            let shadow = p.map(|x| -x / n2);
            prop_assert!(R::from_mrp(shadow).unwrap().angle_to(r) <= 2e-15);
        }
        // tan(θ/4)
        prop_assert!((norm3(p) - (r.angle() / 4.0).tan()).abs() <= 1e-15 * (1.0 + norm3(p)));
    }

    #[test]
    fn gibbs_round_trip(r in rotation()) {
        match r.to_gibbs() {
            Ok(g) => {
                let back = R::from_gibbs(g).unwrap();
                prop_assert!(back.angle_to(r) <= 2e-15, "{}", back.angle_to(r));
            }
            Err(_) => prop_assert_eq!(r.quaternion().w, 0.0),
        }
    }

    #[test]
    fn shortest_arc_maps_a_to_b(a in axis(), r in rotation(), sa in -5.0f64..5.0, sb in -5.0f64..5.0) {
        let a = a.map(|x| x * 10f64.powf(sa));
        let b = r.apply(a).map(|x| x * 10f64.powf(sb));
        let arc = R::from_two_vectors(a, b).unwrap();
        let (ua, ub) = (a.map(|x| x / norm3(a)), b.map(|x| x / norm3(b)));
        let got = arc.apply(ua);
        let err = norm3([got[0] - ub[0], got[1] - ub[1], got[2] - ub[2]]);
        prop_assert!(err <= 4e-15, "{err}");
        // the smallest such rotation: its angle is the angle between a and b, its axis ⊥ both
        let angle = (ua[1] * ub[2] - ua[2] * ub[1]).hypot((ua[2] * ub[0] - ua[0] * ub[2]).hypot(ua[0] * ub[1] - ua[1] * ub[0]))
            .atan2(ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2]);
        prop_assert!((arc.angle() - angle).abs() <= 1e-8 || r.angle() > PI - 1e-6, "{} vs {angle}", arc.angle());
        let (k, _) = arc.to_axis_angle();
        prop_assert!((k[0] * ua[0] + k[1] * ua[1] + k[2] * ua[2]).abs() <= 1e-8 || arc.angle() < 1e-6);
    }

    #[test]
    fn wahba_recovers_the_rotation(truth in rotation(), b in prop::collection::vec(prop::array::uniform3(-2.0f64..2.0), 3..12), w in prop::collection::vec(0.1f64..3.0, 15)) {
        // three spread-out vectors first keep the problem well-conditioned (the error of any
        // method grows as the vectors approach a line)
        let b: Vec<[f64; 3]> = [[1.0, 0.1, 0.0], [0.0, 1.0, -0.2], [0.3, 0.0, 1.0]].into_iter().chain(b).collect();
        let a: Vec<[f64; 3]> = b.iter().map(|&v| truth.apply(v)).collect();
        let weights = &w[..b.len()];
        match R::align_vectors(&a, &b, Some(weights)) {
            Ok((r, rssd)) => {
                // ε‖K‖/(λ1 − λ2) with random extra vectors and weights: a few e-15, seen up to 8e-15
                prop_assert!(r.angle_to(truth) <= 2e-14, "{}", r.angle_to(truth));
                prop_assert!(rssd <= 5e-14, "{rssd}"); // a = R b is itself rounded: ~1e-15 per vector
            }
            Err(e) => prop_assert!(matches!(e, quatkit::Error::NotUnique { .. }), "{e}"),
        }
    }

    #[test]
    fn mean_ignores_signs_and_is_a_fixed_point(r in rotation(), spread in prop::collection::vec(prop::array::uniform3(-0.1f64..0.1), 1..20), flips in prop::collection::vec(any::<bool>(), 20)) {
        let rs: Vec<R> = spread.iter().map(|&v| r * R::from_rotvec(v).unwrap()).collect();
        let flipped: Vec<R> = rs.iter().zip(&flips).map(|(q, &f)| if f { R::from_quaternion_unchecked(-q.quaternion()) } else { *q }).collect();
        let m = R::mean(&rs, None).unwrap();
        prop_assert!(m.angle_to(R::mean(&flipped, None).unwrap()) <= 1e-15);
        prop_assert!(m.angle_to(r) <= 0.1 * 3f64.sqrt());
        let same = vec![r; spread.len()];
        prop_assert!(R::mean(&same, None).unwrap().angle_to(r) <= 1e-15);
    }
}

#[test]
fn f32_representations() {
    let r = Rotation::<f32>::from_rotvec([0.3, -1.0, 2.0]).unwrap();
    assert!(Rotation::from_mrp(r.to_mrp()).unwrap().angle_to(r) < 1e-6);
    assert!(Rotation::from_gibbs(r.to_gibbs().unwrap()).unwrap().angle_to(r) < 1e-6);
    let e = r.to_euler("ZYX").unwrap();
    assert!(Rotation::from_euler("ZYX", &e.angles).unwrap().angle_to(r) < 1e-6);
    let _ = Quaternion::<f32>::identity();
}
