//! Accuracy against the mpmath vectors of `testdata/vectors.json` (see testdata/README.md).
//! Each test prints its worst error (`cargo test --test accuracy -- --show-output`).

mod common;
use common::*;
use quatkit::{Quaternion, Real, Rotation};

#[test]
fn matrix_to_quaternion_within_5e16_rad() {
    let mut worst = Worst::new("matrix -> quaternion (Shepperd)", "rad");
    let mut worst_ortho = Worst::new("matrix -> quaternion (orthogonalized, eigen)", "rad");
    for (i, c) in section("matrix_to_quat").iter().enumerate() {
        let m = matrix(&c["m"]);
        let (hi, lo) = (arr::<4>(&c["q"]), arr::<4>(&c["q_lo"]));
        let r = Rotation::from_matrix(m).expect("a rotation matrix");
        worst.see(rotation_error(r.to_array(), hi, lo), || format!("case {i}"));
        assert!(r.norm_error().abs() <= 2.0 * ULP);
        let o = Rotation::from_matrix_orthogonalized(m).unwrap();
        worst_ortho.see(rotation_error(o.to_array(), hi, lo), || format!("case {i}"));
    }
    worst.check(5e-16);
    worst_ortho.check(2e-15);
}

#[test]
fn quaternion_to_matrix() {
    let mut worst = Worst::new("quaternion -> matrix (max entry error)", "abs");
    for (i, c) in section("quat_to_matrix").iter().enumerate() {
        let m = rot(quat(&c["q"])).to_matrix();
        let flat: [f64; 9] = core::array::from_fn(|k| m[k / 3][k % 3]);
        let d = diff(flat, arr::<9>(&c["m"]), arr::<9>(&c["m_lo"]));
        worst.see(d.iter().fold(0.0f64, |a, x| a.max(x.abs())), || format!("case {i}"));
    }
    worst.check(4.0 * ULP);
}

#[test]
fn rotation_vector_exp_and_log_within_2_ulp() {
    let mut exp = Worst::new("rotvec exp: |q - q_ref| (q unit)", "ulp");
    for (i, c) in section("rotvec_exp").iter().enumerate() {
        let v = arr::<3>(&c["v"]);
        let q = Rotation::from_rotvec(v).unwrap().to_array();
        // q is a unit quaternion, so its relative and absolute errors are the same; the
        // vector part alone is also checked relative to itself (it can be 1e-300).
        let (hi, lo) = (arr::<4>(&c["q"]), arr::<4>(&c["q_lo"]));
        exp.see(rel_error(q, hi, lo) / ULP, || format!("case {i}, |v| = {:e}", f64::norm_of(&v)));
    }
    let mut exp_v = Worst::new("rotvec exp: vector part, relative", "ulp");
    for (i, c) in section("rotvec_exp").iter().enumerate() {
        let v = arr::<3>(&c["v"]);
        let q = Rotation::from_rotvec(v).unwrap().to_array();
        let (hi, lo) = (arr::<4>(&c["q"]), arr::<4>(&c["q_lo"]));
        let e = rel_error([q[1], q[2], q[3]], [hi[1], hi[2], hi[3]], [lo[1], lo[2], lo[3]]);
        exp_v.see(e / ULP, || format!("case {i}, |v| = {:e}", f64::norm_of(&v)));
    }
    let mut log = Worst::new("rotvec log: |v - v_ref| / |v_ref|", "ulp");
    for (i, c) in section("rotvec_log").iter().enumerate() {
        let q = quat(&c["q"]);
        let v = rot(q).to_rotvec();
        let (hi, lo) = (arr::<3>(&c["v"]), arr::<3>(&c["v_lo"]));
        log.see(rel_error(v, hi, lo) / ULP, || format!("case {i}, |v| = {:e}", f64::norm_of(&hi)));
    }
    exp.check(2.0);
    exp_v.check(2.0);
    log.check(2.0);
}

#[test]
fn slerp_within_1e15_rad() {
    let mut worst = Worst::new("slerp (midpoint form)", "rad");
    let mut worst_pow = Worst::new("slerp (power form (q1 q0*)^h q0)", "rad");
    let mut norm = Worst::new("slerp: | |q| - 1 |", "ulp");
    for (i, c) in section("slerp").iter().enumerate() {
        let (q0, q1, h) = (rot(quat(&c["q0"])), rot(quat(&c["q1"])), f(&c["h"]));
        let (hi, lo) = (arr::<4>(&c["q"]), arr::<4>(&c["q_lo"]));
        let s = q0.slerp(q1, h);
        worst.see(rotation_error(s.to_array(), hi, lo), || format!("case {i}"));
        norm.see(s.norm_error().abs() / ULP, || format!("case {i}"));
        worst_pow.see(rotation_error(q0.slerp_power(q1, h).to_array(), hi, lo), || format!("case {i}"));
    }
    worst.check(1e-15);
    worst_pow.check(1e-15);
    norm.check(4.0);
}

#[test]
fn geodesic_angle_keeps_relative_accuracy() {
    let tiny = subset("angle_between", "about_1e-8");
    let mut rel = Worst::new("angle between rotations ~1e-8 rad, relative", "rel");
    let mut abs = Worst::new("angle between rotations, all cases", "rad");
    for (i, c) in section("angle_between").iter().enumerate() {
        let (q0, q1) = (rot(quat(&c["q0"])), rot(quat(&c["q1"])));
        let (hi, lo) = (f(&c["angle"]), f(&c["angle_lo"]));
        let got = q0.angle_to(q1);
        let e = ((got - hi) - lo).abs();
        abs.see(e, || format!("case {i}"));
        if tiny.contains(&i) {
            rel.see(e / hi, || format!("case {i}, angle {hi:e}"));
        }
        assert_eq!(got, q1.angle_to(q0), "symmetric");
    }
    rel.check(1e-14);
    abs.check(1e-15);
}

#[test]
fn hamilton_product_norm_exp_ln() {
    let mut prod = Worst::new("Hamilton product, error / (|a||b|)", "ulp");
    for (i, c) in section("hamilton").iter().enumerate() {
        let (a, b) = (quat(&c["a"]), quat(&c["b"]));
        let d = diff((a * b).to_array(), arr::<4>(&c["ab"]), arr::<4>(&c["ab_lo"]));
        let scale = a.norm() * b.norm();
        let e = f64::norm_of(&d);
        prod.see(if scale == 0.0 { e } else { e / scale / ULP }, || format!("case {i}"));
    }
    prod.check(2.0);

    let mut norm = Worst::new("norm, relative", "ulp");
    for (i, c) in section("norm").iter().enumerate() {
        let q = quat(&c["q"]);
        let (hi, lo) = (f(&c["norm"]), f(&c["norm_lo"]));
        let e = ((q.norm() - hi) - lo).abs();
        norm.see(if hi == 0.0 { e } else { e / hi / ULP }, || format!("case {i}: {q:?}"));
    }
    norm.check(1.0);

    // exp's condition number grows with |v| (cos and sin of a rounded |v|), so the error
    // is measured per (1 + |v|): a few ulp of the result for each unit of |v|.
    let mut exp = Worst::new("exp, error / |exp q| / (1 + |v|)", "ulp");
    for (i, c) in section("exp").iter().enumerate() {
        let q = quat(&c["q"]);
        let cond = 1.0 + f64::norm_of(&q.vector());
        let e = rel_error(q.exp().to_array(), arr::<4>(&c["exp"]), arr::<4>(&c["exp_lo"]));
        exp.see(e / cond / ULP, || format!("case {i}, |v| = {}", cond - 1.0));
    }
    exp.check(2.0);

    let mut ln = Worst::new("ln, error / |ln q|", "ulp");
    for (i, c) in section("ln").iter().enumerate() {
        let q = quat(&c["q"]);
        ln.see(rel_error(q.ln().to_array(), arr::<4>(&c["ln"]), arr::<4>(&c["ln_lo"])) / ULP, || format!("case {i}"));
    }
    ln.check(2.0);
}

#[test]
fn axis_angle_and_apply() {
    let mut aa = Worst::new("axis-angle -> quaternion", "rad");
    for (i, c) in section("axis_angle").iter().enumerate() {
        let r = Rotation::from_axis_angle(arr::<3>(&c["axis"]), f(&c["angle"])).unwrap();
        aa.see(rotation_error(r.to_array(), arr::<4>(&c["q"]), arr::<4>(&c["q_lo"])), || format!("case {i}"));
    }
    aa.check(4e-16);

    let mut ap = Worst::new("apply to a vector, error / |p|", "ulp");
    for (i, c) in section("apply").iter().enumerate() {
        let r = rot(quat(&c["q"]));
        let p = arr::<3>(&c["p"]);
        let d = diff(r.apply(p), arr::<3>(&c["p_rot"]), arr::<3>(&c["p_rot_lo"]));
        ap.see(f64::norm_of(&d) / f64::norm_of(&p) / ULP, || format!("case {i}"));
    }
    ap.check(4.0);
}

#[test]
fn quaternion_matrix_quaternion_round_trip_1e5_rotations() {
    use rand::SeedableRng;
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(2);
    let mut worst = Worst::new("q -> R -> q, 1e5 rotations (1/5 near pi)", "rad");
    let mut worst_pi = Worst::new("q -> R -> q, the ones within 1e-2 of pi", "rad");
    for i in 0..100_000 {
        let r = if i % 5 == 0 {
            // angle π − δ, δ log-uniform in [1e-14, 1e-2], random axis
            let axis = Rotation::<f64>::random(&mut rng).to_rotvec();
            let u: f64 = rand::RngExt::random(&mut rng);
            let delta = 10f64.powf(-14.0 + 12.0 * u);
            Rotation::from_axis_angle(axis, std::f64::consts::PI - delta).unwrap()
        } else {
            Rotation::random(&mut rng)
        };
        let back = Rotation::from_matrix(r.to_matrix()).unwrap();
        let e = r.angle_to(back);
        worst.see(e, || format!("sample {i}, angle {}", r.angle()));
        if i % 5 == 0 {
            worst_pi.see(e, || format!("sample {i}, angle {}", r.angle()));
        }
    }
    worst.check(1e-15);
    worst_pi.check(1e-15);
}

#[test]
fn float32_paths_are_float32_accurate() {
    let mut worst = Worst::new("f32 matrix -> quaternion vs f64 reference", "rad");
    for c in section("matrix_to_quat").iter().step_by(7) {
        let m = matrix(&c["m"]).map(|row| row.map(|x| x as f32));
        let Ok(r) = Rotation::<f32>::from_matrix(m) else { panic!("f32 rotation rejected") };
        let q = r.to_array().map(|x| x as f64);
        worst.see(rotation_error(q, arr::<4>(&c["q"]), arr::<4>(&c["q_lo"])), String::new);
    }
    worst.check(8.0 * f32::EPSILON as f64);
    let mut log = Worst::new("f32 rotvec log, relative", "f32 ulp");
    for (i, c) in section("rotvec_exp").iter().enumerate() {
        let v = arr::<3>(&c["v"]);
        let v32 = v.map(|x| x as f32);
        let n32 = f32::norm_of(&v32);
        if !(1e-30..std::f32::consts::PI).contains(&n32) {
            continue; // below the f32 range, or past π once rounded to f32 (then the log is the other way round)
        }
        let back = Rotation::<f32>::from_rotvec(v32).unwrap().to_rotvec().map(|x| x as f64);
        let v32d = v32.map(|x| x as f64);
        log.see(rel_error(back, v32d, [0.0; 3]) / f32::EPSILON as f64, || format!("case {i}: {v32:?} -> {back:?}"));
    }
    log.check(4.0);
    let _ = Quaternion::<f32>::identity();
}
