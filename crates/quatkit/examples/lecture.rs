//! The lecture "Introduction to quaternions", slide by slide, computed with quatkit.
//!
//! Run: `cargo run -p quatkit --example lecture`

use quatkit::{metric, Quaternion, Rotation};
use rand::SeedableRng;
use std::f64::consts::{FRAC_PI_2, PI};

type Q = Quaternion<f64>;
type R = Rotation<f64>;

fn slide(title: &str) {
    println!("\n== {title}");
}

fn main() -> Result<(), quatkit::Error> {
    let (i, j, k) = (Q::i(), Q::j(), Q::k());
    slide("Definition: q = [s, v] = s + ix + jy + kz");
    println!("i² = {}   j² = {}   k² = {}", i * i, j * j, k * k);
    println!("ij = {}   ji = {}   (ij = k: {}, ji = -k: {})", i * j, j * i, i * j == k, j * i == -k);

    let q = Q::new(0.5, -1.0, 2.0, 0.25);
    let p = Q::new(-1.5, 0.75, 3.0, -2.0);
    slide("Addition and the Hamilton product qq' = [ss' − v·v', v × v' + s v' + s' v]");
    println!("q = {q}\np = {p}\nq + p = {}   (= p + q: {})", q + p, q + p == p + q);
    println!("q p = {}\np q = {}   (not commutative)", q * p, p * q);

    slide("Conjugate, norm, inverse");
    println!("q q* = {}   ‖q‖² = {}", q * q.conj(), q.norm_squared());
    println!("q q⁻¹ = {}", q * q.inverse()?);
    println!("‖(1e200, 1e200, 0, 0)‖ = {:e}   ‖(1e-200, 0, 0, 0)‖ = {:e}   (no overflow, no underflow)",
        Q::new(1e200, 1e200, 0.0, 0.0).norm(), Q::new(1e-200, 0.0, 0.0, 0.0).norm());

    slide("Rotation: q = [cos θ/2, sin θ/2 k̂], p' = q p q*");
    let r = R::from_axis_angle([1.0, 1.0, 1.0], 2.0 * PI / 3.0)?;
    let v = [1.0, 0.0, 0.0];
    let sandwich = r.apply_sandwich(v);
    println!("120° about (1,1,1): q = {}", r.quaternion());
    println!("q [0, x̂] q* = {sandwich}   (scalar part {:.1e}: it is 0)", sandwich.w);
    println!("(s² − v·v)p + 2s(v×p) + 2(v·p)v = {:?}", r.apply_expanded(v));
    println!("R(q) p                          = {:?}", {
        let m = r.to_matrix();
        [m[0][0], m[1][0], m[2][0]]
    });

    slide("Composite rotations: (q1 q0) p (q1 q0)* = q1 (q0 p q0*) q1*, and (q1 q0)* = q0* q1*");
    let q0 = R::from_axis_angle([1.0, 0.0, 0.0], FRAC_PI_2)?;
    let q1 = R::from_axis_angle([0.0, 0.0, 1.0], FRAC_PI_2)?;
    println!("y rotated by q0 then q1: {:?} = {:?}", (q1 * q0).apply([0.0, 1.0, 0.0]), q1.apply(q0.apply([0.0, 1.0, 0.0])));
    let (a, b) = (q1.quaternion(), q0.quaternion());
    println!("(q1 q0)* − q0* q1* = {}", (a * b).conj() - b.conj() * a.conj());

    slide("Quaternion → angle-axis: θ = 2 atan2(‖v‖, s)");
    let tiny = R::from_axis_angle([0.0, 0.0, 1.0], 1e-10)?;
    println!("θ = 1e-10: atan2 gives {:e}; 2 acos(s) would give {:e}", tiny.angle(), 2.0 * tiny.quaternion().w.acos());

    slide("Rotation matrix → quaternion. \"Now what?\" Shepperd: normalise the row of 4qqᵀ headed by the largest of s², x², y², z²");
    let half_turn = [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    println!("180° about y: {}   (s = 0, so the s² row would divide by zero)", R::from_matrix(half_turn)?.quaternion());
    let mirror = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    println!("a mirror: {}", R::from_matrix(mirror).unwrap_err());

    slide("Advantage 3: the distance d(q, p) = min(‖q − p‖, ‖q + p‖)");
    println!("d(q, −q) = {}   d(q0, q1) = {:.6} = 2 sin(θ/4) with θ = {:.6}",
        metric::lecture_distance(a, -a), q0.chordal_distance(q1), q0.angle_to(q1));

    slide("Advantage 4: renormalization of 10⁶ compositions");
    let step = R::from_rotvec([1e-3, 2e-3, -5e-4])?;
    let (mut plain, mut fixed) = (R::identity(), R::identity());
    for _ in 0..1_000_000 {
        plain = step * plain;
        fixed = (step * fixed).renormalize_fast();
    }
    println!("| |q| − 1 |: none {:.2e}, with q(3 − |q|²)/2 {:.2e}", plain.norm_error().abs(), fixed.norm_error().abs());

    slide("Advantage 5: uniform random rotations (angle CDF (θ − sin θ)/π)");
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(1);
    let mut angles: Vec<f64> = (0..100_000).map(|_| R::random(&mut rng).angle()).collect();
    angles.sort_by(f64::total_cmp);
    let n = angles.len() as f64;
    let d = angles.iter().enumerate().fold(0.0f64, |d, (i, &t)| d.max(((t - t.sin()) / PI - i as f64 / n).abs()));
    println!("Kolmogorov–Smirnov distance over 1e5 samples: {d:.2e} (critical 6.2e-3 at α = 0.001)");

    slide("Trajectories: Lerp has non-constant velocity, Slerp constant");
    let (s0, s1) = (R::identity(), R::from_axis_angle([0.0, 1.0, 0.0], 2.5)?);
    println!("   h   Lerp speed  Slerp speed  (rad per unit h)");
    for h in [0.1, 0.3, 0.5, 0.7, 0.9] {
        let dh = 1e-6;
        let lerp = s0.lerp(s1, h - dh)?.angle_to(s0.lerp(s1, h + dh)?) / (2.0 * dh);
        let slerp = s0.slerp(s1, h - dh).angle_to(s0.slerp(s1, h + dh)) / (2.0 * dh);
        println!("  {h:.1}   {lerp:9.5}   {slerp:9.5}");
    }
    Ok(())
}
