//! The lecture's advantage 5: uniformly distributed random rotations, checked statistically.
//! Seeds are fixed, so these tests are deterministic; the thresholds are the
//! Kolmogorov–Smirnov critical values at α = 0.001 (D < 1.949/√n).

use quatkit::{batch, Rotation};
use rand::SeedableRng;
use std::f64::consts::PI;

/// The KS statistic of `samples` against the CDF `cdf`.
fn ks(mut samples: Vec<f64>, cdf: impl Fn(f64) -> f64) -> f64 {
    samples.sort_by(f64::total_cmp);
    let n = samples.len() as f64;
    samples.iter().enumerate().fold(0.0f64, |d, (i, &x)| {
        let f = cdf(x);
        d.max((f - i as f64 / n).abs()).max(((i + 1) as f64 / n - f).abs())
    })
}

const N: usize = 100_000;

fn critical() -> f64 {
    1.949 / (N as f64).sqrt()
}

/// `N` rotations from `Rotation::random`, and from `batch::random` in `f64` and in `f32`
/// (whose uniforms are drawn differently: 24-bit halves), each tested alike.
fn samples(seed: u64) -> [(&'static str, Vec<Rotation<f64>>); 3] {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
    let single = (0..N).map(|_| Rotation::random(&mut rng)).collect();
    let mut b64 = vec![[0.0f64; 4]; N];
    batch::random(&mut b64, seed + 1000).unwrap();
    let mut b32 = vec![[0.0f32; 4]; N];
    batch::random(&mut b32, seed + 2000).unwrap();
    let r = |q: [f64; 4]| Rotation::from_quaternion(q.into()).unwrap();
    [
        ("Rotation::random", single),
        ("batch::random f64", b64.into_iter().map(r).collect()),
        ("batch::random f32", b32.into_iter().map(|q| r(q.map(f64::from))).collect()),
    ]
}

#[test]
fn angle_follows_the_haar_cdf() {
    for (what, rs) in samples(11) {
        let d = ks(rs.iter().map(|r| r.angle()).collect(), |t| (t - t.sin()) / PI);
        println!("[random] {what}: KS D of the rotation angle vs (θ − sin θ)/π: {d:.2e} (critical {:.2e})", critical());
        assert!(d < critical(), "{what}");
    }
    // …and a non-uniform sampler fails the same test (the test has power):
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(12);
    let naive: Vec<f64> = (0..N)
        .map(|_| {
            let u: [f64; 3] = core::array::from_fn(|_| rand::RngExt::random::<f64>(&mut rng) * 2.0 - 1.0);
            Rotation::from_rotvec([u[0] * PI, u[1] * PI, u[2] * PI]).unwrap().angle()
        })
        .collect();
    assert!(ks(naive, |t| (t - t.sin()) / PI) > 10.0 * critical());
}

#[test]
fn axes_are_uniform_on_the_sphere() {
    // For a uniform direction on S², each coordinate is uniform on [−1, 1] (Archimedes).
    for (what, rs) in samples(21) {
        for c in 0..3 {
            let d = ks(rs.iter().map(|r| r.to_axis_angle().0[c]).collect(), |x| (x + 1.0) / 2.0);
            println!("[random] {what}: KS D of axis component {c} vs U(−1, 1): {d:.2e}");
            assert!(d < critical(), "{what}");
        }
    }
}

#[test]
fn rotated_vectors_are_uniform_and_the_group_is_invariant() {
    // Haar measure: R e_z is uniform on S², and so is (R0 R) e_z for a fixed R0.
    let r0 = Rotation::from_rotvec([0.4, -1.1, 2.0]).unwrap();
    for (what, rs) in samples(31) {
        let z: Vec<f64> = rs.iter().map(|r| r.apply([0.0, 0.0, 1.0])[2]).collect();
        let z0: Vec<f64> = rs.iter().map(|r| (r0 * *r).apply([0.0, 0.0, 1.0])[0]).collect();
        assert!(ks(z, |x| (x + 1.0) / 2.0) < critical(), "{what}");
        assert!(ks(z0, |x| (x + 1.0) / 2.0) < critical(), "{what}");
    }
}

#[test]
fn batch_random_is_reproducible_and_independent_of_threads() {
    let n = batch::PARALLEL_THRESHOLD + 5000; // the parallel path
    let mut a = vec![[0.0f64; 4]; n];
    let mut b = vec![[0.0f64; 4]; n];
    batch::random(&mut a, 99).unwrap();
    batch::random(&mut b, 99).unwrap();
    assert_eq!(a, b);
    let mut small = vec![[0.0f64; 4]; 5000]; // the serial path gives the same prefix
    batch::random(&mut small, 99).unwrap();
    assert_eq!(&a[..5000], &small[..]);
    let mut fresh = Vec::new(); // a new buffer (rayon splits the work its own way) agrees
    batch::random(batch::Append::new(&mut fresh, n), 99).unwrap();
    assert_eq!(a, fresh);
    batch::random(&mut b, 100).unwrap();
    assert_ne!(a, b);
    let d = ks(a.iter().map(|q| Rotation::from_quaternion_unchecked(q.to_owned().into()).angle()).collect(), |t| {
        (t - t.sin()) / PI
    });
    assert!(d < 1.949 / (n as f64).sqrt());
    let mut f = vec![[0.0f32; 4]; 1000];
    batch::random(&mut f, 1).unwrap();
    assert!(f.iter().all(|q| (q.iter().map(|x| x * x).sum::<f32>() - 1.0).abs() < 1e-6));
}
