//! The lecture's claims, slide by slide, as tests ("Introduction to quaternions").

use quatkit::{metric, Quaternion, Rotation};
use std::f64::consts::PI;

type Q = Quaternion<f64>;
type R = Rotation<f64>;

const TOL: f64 = 1e-15;

fn close(a: Q, b: Q, tol: f64) -> bool {
    (a - b).norm() <= tol * (1.0 + a.norm().max(b.norm()))
}

fn close3(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    (0..3).all(|i| (a[i] - b[i]).abs() <= tol * (1.0 + a[i].abs().max(b[i].abs())))
}

fn samples() -> Vec<Q> {
    vec![
        Q::new(0.5, -1.0, 2.0, 0.25),
        Q::new(-1.5, 0.75, 3.0, -2.0),
        Q::new(1e-3, 2.0, -0.3, 0.0),
        Q::new(3.0, 0.0, 0.0, 0.0),
        Q::new(0.0, 0.6, 0.0, -0.8),
    ]
}

#[test]
fn slide_definition_units() {
    // i² = j² = k² = −1, ij = k, ji = −k
    let (one, i, j, k) = (Q::identity(), Q::i(), Q::j(), Q::k());
    assert_eq!(i * i, -one);
    assert_eq!(j * j, -one);
    assert_eq!(k * k, -one);
    assert_eq!(i * j, k);
    assert_eq!(j * i, -k);
    // the table of the derivation: ik = −j, jk = i, ki = j, kj = −i
    assert_eq!(i * k, -j);
    assert_eq!(j * k, i);
    assert_eq!(k * i, j);
    assert_eq!(k * j, -i);
}

#[test]
fn slide_addition_is_associative_and_commutative() {
    let s = samples();
    for a in &s {
        for b in &s {
            assert_eq!(*a + *b, *b + *a);
            for c in &s {
                assert!(close((*a + *b) + *c, *a + (*b + *c), TOL));
            }
        }
    }
}

#[test]
fn slide_multiplication_is_the_s_v_formula_and_not_commutative() {
    let (q, p) = (samples()[0], samples()[1]);
    assert_ne!(q * p, p * q);
    // qq' − q'q = 2 [0, v × v']
    let d = q * p - p * q;
    let v = q.vector();
    let w = p.vector();
    let cross = [v[1] * w[2] - v[2] * w[1], v[2] * w[0] - v[0] * w[2], v[0] * w[1] - v[1] * w[0]];
    assert!(close(d, Q::from_parts(0.0, cross) * 2.0, TOL));
}

#[test]
fn slide_conjugate_norm_inverse() {
    for q in samples() {
        // q q* = [s² + v·v, 0] = ‖q‖²
        assert!(close(q * q.conj(), Q::from_real(q.norm_squared()), TOL));
        // ‖q‖ = sqrt(s² + x² + y² + z²)
        let direct = (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z).sqrt();
        assert!((q.norm() - direct).abs() <= 2e-16 * direct);
        // q q⁻¹ = q⁻¹ q = 1
        let inv = q.inverse().unwrap();
        assert!(close(q * inv, Q::identity(), TOL));
        assert!(close(inv * q, Q::identity(), TOL));
    }
}

#[test]
fn slide_conjugate_of_a_product() {
    let s = samples();
    for q1 in &s {
        for q0 in &s {
            // (q1 q0)* = q0* q1*
            assert!(close((*q1 * *q0).conj(), q0.conj() * q1.conj(), TOL));
        }
    }
}

fn rotations() -> Vec<R> {
    let mut v: Vec<R> = samples().into_iter().map(|q| R::from_quaternion(q).unwrap()).collect();
    v.push(R::from_axis_angle([1.0, 1.0, 1.0], PI).unwrap());
    v.push(R::from_axis_angle([0.0, 0.0, 1.0], 1e-9).unwrap());
    v
}

#[test]
fn slide_rotation_sandwich_has_zero_scalar_part_and_equals_rodrigues_and_matrix() {
    let p = [0.3, -1.7, 2.2];
    for r in rotations() {
        let sandwich = r.apply_sandwich(p);
        assert!(sandwich.w.abs() <= 1e-15, "scalar part of q p q* is 0");
        let expanded = r.apply_expanded(p);
        let fast = r.apply(p);
        // Rodrigues: p' = cos θ p + sin θ k̂ × p + (1 − cos θ)(k̂·p) k̂
        let (k, th) = r.to_axis_angle();
        let kxp = [k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0]];
        let kp = k[0] * p[0] + k[1] * p[1] + k[2] * p[2];
        let rod: [f64; 3] = core::array::from_fn(|i| th.cos() * p[i] + th.sin() * kxp[i] + (1.0 - th.cos()) * kp * k[i]);
        // the lecture's R_k(θ) matrix
        let (c, s, v) = (th.cos(), th.sin(), 1.0 - th.cos());
        let rk = [
            [k[0] * k[0] * v + c, k[0] * k[1] * v - k[2] * s, k[0] * k[2] * v + k[1] * s],
            [k[0] * k[1] * v + k[2] * s, k[1] * k[1] * v + c, k[1] * k[2] * v - k[0] * s],
            [k[0] * k[2] * v - k[1] * s, k[1] * k[2] * v + k[0] * s, k[2] * k[2] * v + c],
        ];
        let m = r.to_matrix();
        let by = |m: [[f64; 3]; 3]| -> [f64; 3] { core::array::from_fn(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2]) };
        for other in [sandwich.vector(), expanded, rod, by(rk), by(m)] {
            assert!(close3(fast, other, 4e-15), "{fast:?} vs {other:?}");
        }
        for i in 0..3 {
            for j in 0..3 {
                assert!((rk[i][j] - m[i][j]).abs() < 4e-16, "R_k(θ) = R(q)");
            }
        }
    }
}

#[test]
fn slide_composite_rotations() {
    let p = [1.0, 2.0, 3.0];
    let rs = rotations();
    for q1 in &rs {
        for q0 in &rs {
            // q1 (q0 p q0*) q1* = (q1 q0) p (q1 q0)*
            let twice = q1.apply(q0.apply(p));
            let once = (*q1 * *q0).apply(p);
            assert!(close3(twice, once, 4e-15));
            // R(q1 q0) = R(q1) R(q0)
            let (a, b, c) = (q1.to_matrix(), q0.to_matrix(), (*q1 * *q0).to_matrix());
            for i in 0..3 {
                for j in 0..3 {
                    let ab: f64 = (0..3).map(|k| a[i][k] * b[k][j]).sum();
                    assert!((ab - c[i][j]).abs() < 1e-15);
                }
            }
        }
    }
}

#[test]
fn slide_quaternion_to_angle_axis_uses_atan2() {
    for th in [1e-300, 1e-12, 1e-6, 0.5, 2.0, PI - 1e-9, PI] {
        let r = R::from_axis_angle([0.0, 3.0, 4.0], th).unwrap();
        let (k, got) = r.to_axis_angle();
        assert!((got - th).abs() <= 4e-16 * th.max(1e-300) + 1e-300, "θ = {th}: {got}");
        assert!(close3(k, [0.0, 0.6, 0.8], 2e-16));
    }
    // 2 acos(s) would lose half the digits here; atan2 does not.
    let tiny = R::from_axis_angle([1.0, 0.0, 0.0], 1e-10).unwrap();
    assert!((tiny.angle() / 1e-10 - 1.0).abs() < 1e-15);
    assert!((2.0 * tiny.quaternion().w.acos() / 1e-10 - 1.0).abs() > 1e-3, "acos really is worse");
}

#[test]
fn slide_matrix_to_quaternion_now_what() {
    // The ten products s², x², …, yz of the lecture, and the answer: the largest square
    // picks the row of 4 q qᵀ to normalise (Shepperd). It works at 180° where s = 0.
    for r in rotations() {
        let m = r.to_matrix();
        let back = R::from_matrix(m).unwrap();
        assert!(back.angle_to(r) < 1e-15);
        let q = r.quaternion();
        let s2 = 0.25 * (1.0 + m[0][0] + m[1][1] + m[2][2]);
        assert!((s2 - q.w * q.w).abs() < 1e-15);
        let sx = 0.25 * (m[2][1] - m[1][2]);
        assert!((sx - q.w * q.x).abs() < 1e-15);
        let yz = 0.25 * (m[1][2] + m[2][1]);
        assert!((yz - q.y * q.z).abs() < 1e-15);
    }
}

#[test]
fn slide_advantages_distance_metric() {
    // d(q, p) = min[E(q, p), E(q, −p)]: q and −q are at distance 0, and d is a metric.
    let rs = rotations();
    for a in &rs {
        let minus = R::from_quaternion_unchecked(-a.quaternion());
        assert_eq!(a.chordal_distance(minus), 0.0);
        assert_eq!(a.angle_to(minus), 0.0);
        for b in &rs {
            let d = metric::lecture_distance(a.quaternion(), b.quaternion());
            assert!((d - a.chordal_distance(*b)).abs() < 1e-16);
            assert!(d <= 2f64.sqrt() + 1e-16);
            // chordal = 2 sin(θ/4)
            assert!((d - 2.0 * (a.angle_to(*b) / 4.0).sin()).abs() < 1e-15);
            for c in &rs {
                assert!(a.angle_to(*c) <= a.angle_to(*b) + b.angle_to(*c) + 1e-15, "triangle inequality");
            }
        }
    }
}

#[test]
fn slide_slerp_power_form_with_inverse_or_conjugate() {
    // (q1 q0⁻¹)^h q0 = (q1 q0*)^h q0 for unit quaternions ("why?": q⁻¹ = q*/‖q‖² = q*).
    let (a, b) = (rotations()[0], rotations()[1]);
    let (q0, q1) = (a.quaternion(), b.quaternion());
    assert!(close(q0.inverse().unwrap(), q0.conj(), TOL));
    for h in [0.0, 0.3, 0.5, 1.0] {
        let with_inv = (q1 * q0.inverse().unwrap()).powf(h) * q0;
        let with_conj = (q1 * q0.conj()).powf(h) * q0;
        assert!(close(with_inv, with_conj, 4e-15));
    }
}

/// Angular speed (rad per unit h) of a path at `h`, by a central difference.
fn speed(path: impl Fn(f64) -> R, h: f64) -> f64 {
    let dh = 1e-5;
    path(h - dh).angle_to(path(h + dh)) / (2.0 * dh)
}

#[test]
fn slide_lerp_has_nonconstant_velocity_slerp_constant() {
    let a = R::identity();
    let b = R::from_axis_angle([0.0, 1.0, 0.0], 2.5).unwrap();
    let lerp_speeds: Vec<f64> = (1..10).map(|i| speed(|h| a.lerp(b, h).unwrap(), i as f64 / 10.0)).collect();
    let slerp_speeds: Vec<f64> = (1..10).map(|i| speed(|h| a.slerp(b, h), i as f64 / 10.0)).collect();
    let spread = |v: &[f64]| v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min);
    println!("lerp speeds  {lerp_speeds:.4?}\nslerp speeds {slerp_speeds:.4?}");
    assert!(spread(&lerp_speeds) > 0.5, "Lerp speeds up in the middle");
    assert!(spread(&slerp_speeds) < 1e-8, "Slerp runs at a constant rate");
    assert!((slerp_speeds[0] - 2.5).abs() < 1e-8, "at the rate θ per unit h");
}
