//! Euler angles: every sequence, intrinsic and extrinsic, swept towards gimbal lock.

mod common;
use common::Worst;
use quatkit::Rotation;
use rand::{RngExt, SeedableRng};
use std::f64::consts::{FRAC_PI_2, PI};

const SEQS: [&str; 12] = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"];

fn all_sequences() -> Vec<String> {
    SEQS.iter().flat_map(|s| [s.to_string(), s.to_uppercase()]).collect()
}

fn is_proper(seq: &str) -> bool {
    seq.as_bytes()[0] == seq.as_bytes()[2]
}

#[test]
fn round_trip_keeps_full_accuracy_up_to_the_lock() {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(5);
    let mut worst = Worst::new("Euler q -> angles -> q, all 24 sequences", "rad");
    let mut worst_near = Worst::new("Euler round trip within 1e-7 of the lock", "rad");
    for seq in all_sequences() {
        let locks: &[f64] = if is_proper(&seq) { &[0.0, PI] } else { &[-FRAC_PI_2, FRAC_PI_2] };
        for k in 0..=16 {
            let delta = if k == 0 { 0.3 } else { 10f64.powi(-k) };
            for &lock in locks {
                let mid = if lock > 0.0 { lock - delta } else { lock + delta };
                for _ in 0..20 {
                    let a = [rng.random_range(-PI..PI), mid, rng.random_range(-PI..PI)];
                    let r = Rotation::from_euler(&seq, &a).unwrap();
                    let e = r.to_euler(&seq).unwrap();
                    let back = Rotation::from_euler(&seq, &e.angles).unwrap();
                    let err = r.angle_to(back);
                    worst.see(err, || format!("{seq} {a:?} -> {:?}", e.angles));
                    if delta <= 1e-7 {
                        worst_near.see(err, || format!("{seq} {a:?}"));
                    }
                    let m = e.angles[1];
                    if is_proper(&seq) {
                        assert!((0.0..=PI).contains(&m), "{seq}: middle {m}");
                    } else {
                        assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&m), "{seq}: middle {m}");
                    }
                    assert!(e.angles[0].abs() <= PI && e.angles[2].abs() <= PI);
                }
            }
        }
    }
    worst.check(1e-15);
    worst_near.check(1e-15);
}

#[test]
fn intrinsic_is_extrinsic_reversed() {
    let a = [0.4, -1.0, 2.5];
    for s in SEQS {
        let rev: String = s.chars().rev().collect::<String>().to_uppercase();
        let ext = Rotation::<f64>::from_euler(s, &a).unwrap();
        let int = Rotation::<f64>::from_euler(&rev, &[a[2], a[1], a[0]]).unwrap();
        assert!(ext.angle_to(int) < 1e-15, "{s} vs {rev}");
    }
    // one- and two-axis sequences compose the same way
    let r = Rotation::<f64>::from_euler("z", &[0.5]).unwrap();
    assert!(r.angle_to(Rotation::from_axis_angle([0.0, 0.0, 1.0], 0.5).unwrap()) < 1e-16);
    let xy = Rotation::<f64>::from_euler("xy", &[0.5, 0.25]).unwrap();
    let expect = Rotation::from_axis_angle([0.0, 1.0, 0.0], 0.25).unwrap() * Rotation::from_axis_angle([1.0, 0.0, 0.0], 0.5).unwrap();
    assert!(xy.angle_to(expect) < 1e-16);
}

#[test]
fn matches_the_matrix_of_the_sequence() {
    // zyx extrinsic = R_x(γ)… no: extrinsic "xyz"(α, β, γ) has matrix R_z(γ) R_y(β) R_x(α).
    let (al, be, ga) = (0.3f64, -0.7f64, 1.9f64);
    let rx = [[1.0, 0.0, 0.0], [0.0, al.cos(), -al.sin()], [0.0, al.sin(), al.cos()]];
    let ry = [[be.cos(), 0.0, be.sin()], [0.0, 1.0, 0.0], [-be.sin(), 0.0, be.cos()]];
    let rz = [[ga.cos(), -ga.sin(), 0.0], [ga.sin(), ga.cos(), 0.0], [0.0, 0.0, 1.0]];
    let mul = |a: [[f64; 3]; 3], b: [[f64; 3]; 3]| -> [[f64; 3]; 3] {
        core::array::from_fn(|i| core::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
    };
    let m = mul(rz, mul(ry, rx));
    let r = Rotation::from_euler("xyz", &[al, be, ga]).unwrap().to_matrix();
    for i in 0..3 {
        for j in 0..3 {
            assert!((m[i][j] - r[i][j]).abs() < 1e-15);
        }
    }
}
