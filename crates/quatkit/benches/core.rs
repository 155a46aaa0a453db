//! Core-operation benchmarks: quatkit side by side with glam and nalgebra, all in `f64`.
//!
//! Run with
//!
//! ```text
//! cargo bench -p quatkit --bench core                # everything (~2–3 min)
//! cargo bench -p quatkit --bench core -- slerp       # one group (criterion filter)
//! ```
//!
//! Each criterion group holds one operation, with one benchmark per library, so criterion
//! prints them together:
//!
//! | group              | quatkit                                   | glam                  | nalgebra                                  |
//! |--------------------|-------------------------------------------|-----------------------|-------------------------------------------|
//! | `compose`          | `Rotation * Rotation`                     | `DQuat * DQuat`       | `UnitQuaternion * UnitQuaternion`         |
//! | `rotate_vector`    | `Rotation::apply`                         | `DQuat * DVec3`       | `UnitQuaternion * Vector3`                |
//! | `quat_to_mat3`     | `Rotation::to_matrix`                     | `DMat3::from_quat`    | `UnitQuaternion::to_rotation_matrix`      |
//! | `mat3_to_quat`     | `from_matrix` (checked), `from_matrix_unchecked` | `DQuat::from_mat3` | `UnitQuaternion::from_rotation_matrix` |
//! | `slerp`            | `Rotation::slerp`                         | `DQuat::slerp`        | `UnitQuaternion::slerp`                   |
//! | `normalize`        | `Quaternion::normalize` (checked), `normalize_unchecked` | `DQuat::normalize` | `Quaternion::normalize` |
//! | `batch_compose_100k` | `batch::compose`, plain loop            | plain loop            | plain loop                                |
//! | `batch_rotate_100k`  | `batch::apply`, plain loop              | plain loop            | plain loop                                |
//!
//! Fairness notes:
//! * All three libraries get the same inputs: Haar-random rotations from
//!   [`Rotation::random`] with a seeded `Pcg64Mcg`, converted (exactly, component by
//!   component) to each library's types before timing. Before each group the three results
//!   are checked to agree, so the benchmarks cannot silently compare different conventions.
//! * Single operations use one fixed input passed through `black_box`, so they measure the
//!   latency of one call on warm caches with perfectly predicted branches.
//! * The batch groups use `N = 100_000` elements per iteration, with inputs and outputs
//!   allocated outside the timed closure; throughput is reported per element.
//!   `quatkit::batch::*` switches to rayon above `batch::PARALLEL_THRESHOLD` (32 Ki
//!   elements), so at `N = 100_000` it runs on every core, while the glam/nalgebra loops are
//!   single-threaded; the `quatkit_loop` entry is the single-threaded quatkit equivalent.
//! * Measurement is kept short (2 s per benchmark) so the whole run fits in a few minutes;
//!   on a shared machine differences below ~10 % are noise.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkGroup, Criterion, Throughput};
use glam::{DMat3, DQuat, DVec3};
use nalgebra as na;
use quatkit::{batch, Matrix3, Quaternion, Rotation};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// Elements per batch benchmark.
const N: usize = 100_000;
/// Seed of every random input.
const SEED: u64 = 0x5EED_2024;
/// Agreement required between the libraries' results in the sanity checks.
const TOL: f64 = 1e-12;

type Group<'a> = BenchmarkGroup<'a, criterion::measurement::WallTime>;

// ---------------------------------------------------------------- inputs and conversions

fn rng() -> Pcg64Mcg {
    Pcg64Mcg::seed_from_u64(SEED)
}

fn random_rotations(rng: &mut Pcg64Mcg, n: usize) -> Vec<Rotation<f64>> {
    (0..n).map(|_| Rotation::random(rng)).collect()
}

/// Vectors with random directions and lengths in `[0.5, 2)`, derived from random rotations
/// so that only quatkit's generator is used.
fn random_vectors(rng: &mut Pcg64Mcg, n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|i| {
            let r: Rotation<f64> = Rotation::random(rng);
            let len = 0.5 + 1.5 * (i as f64 / n as f64);
            r.apply([len, 0.0, 0.0])
        })
        .collect()
}

fn to_glam_q(r: Rotation<f64>) -> DQuat {
    let [w, x, y, z] = r.to_array();
    DQuat::from_xyzw(x, y, z, w)
}

fn to_na_q(r: Rotation<f64>) -> na::UnitQuaternion<f64> {
    let [w, x, y, z] = r.to_array();
    na::UnitQuaternion::new_unchecked(na::Quaternion::new(w, x, y, z))
}

fn glam_q_array(q: DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

fn na_q_array(q: &na::Quaternion<f64>) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

fn to_glam_v(p: [f64; 3]) -> DVec3 {
    DVec3::from_array(p)
}

fn to_na_v(p: [f64; 3]) -> na::Vector3<f64> {
    na::Vector3::new(p[0], p[1], p[2])
}

/// quatkit matrices are row-major, glam's are column-major.
fn to_glam_m(m: Matrix3<f64>) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(m[0][0], m[1][0], m[2][0]),
        DVec3::new(m[0][1], m[1][1], m[2][1]),
        DVec3::new(m[0][2], m[1][2], m[2][2]),
    )
}

fn to_na_m(m: Matrix3<f64>) -> na::Rotation3<f64> {
    // `Matrix3::new` takes its arguments row by row.
    na::Rotation3::from_matrix_unchecked(na::Matrix3::new(
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    ))
}

fn glam_m_rows(m: DMat3) -> Matrix3<f64> {
    let c = m.to_cols_array_2d();
    [[c[0][0], c[1][0], c[2][0]], [c[0][1], c[1][1], c[2][1]], [c[0][2], c[1][2], c[2][2]]]
}

fn na_m_rows(m: &na::Matrix3<f64>) -> Matrix3<f64> {
    [[m[(0, 0)], m[(0, 1)], m[(0, 2)]], [m[(1, 0)], m[(1, 1)], m[(1, 2)]], [m[(2, 0)], m[(2, 1)], m[(2, 2)]]]
}

// ---------------------------------------------------------------- sanity checks

fn max_diff<const K: usize>(a: &[f64; K], b: &[f64; K]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// Quaternions agree as rotations (`q` and `−q` are the same rotation).
fn assert_same_rotation(what: &str, a: [f64; 4], b: [f64; 4]) {
    let neg_b = b.map(|c| -c);
    let d = max_diff(&a, &b).min(max_diff(&a, &neg_b));
    assert!(d < TOL, "{what}: {a:?} vs {b:?} (difference {d:e})");
}

fn assert_close<const K: usize>(what: &str, a: [f64; K], b: [f64; K]) {
    let d = max_diff(&a, &b);
    assert!(d < TOL, "{what}: {a:?} vs {b:?} (difference {d:e})");
}

fn assert_close_m(what: &str, a: Matrix3<f64>, b: Matrix3<f64>) {
    for i in 0..3 {
        assert_close(what, a[i], b[i]);
    }
}

// ---------------------------------------------------------------- single operations

fn compose(c: &mut Criterion) {
    let rs = random_rotations(&mut rng(), 2);
    let (a, b) = (rs[0], rs[1]);
    let (ga, gb) = (to_glam_q(a), to_glam_q(b));
    let (na_a, na_b) = (to_na_q(a), to_na_q(b));

    let want = (a * b).to_array();
    assert_close("compose/glam", want, glam_q_array(ga * gb));
    assert_close("compose/nalgebra", want, na_q_array(&(na_a * na_b)));

    let mut g = c.benchmark_group("compose");
    g.bench_function("quatkit", |bch| bch.iter(|| black_box(a) * black_box(b)));
    g.bench_function("glam", |bch| bch.iter(|| black_box(ga) * black_box(gb)));
    g.bench_function("nalgebra", |bch| bch.iter(|| black_box(na_a) * black_box(na_b)));
    g.finish();
    const K: usize = 256;
    let rs = random_rotations(&mut rng(), 2 * K);
    let qk: Vec<(Rotation<f64>, Rotation<f64>)> = (0..K).map(|i| (rs[2*i], rs[2*i+1])).collect();
    let gk: Vec<(DQuat, DQuat)> = qk.iter().map(|&(a, b)| (to_glam_q(a), to_glam_q(b))).collect();
    let nk: Vec<_> = qk.iter().map(|&(a, b)| (to_na_q(a), to_na_q(b))).collect();
    let mut oq = vec![Rotation::identity(); K];
    let mut og = vec![DQuat::IDENTITY; K];
    let mut on = vec![na::UnitQuaternion::identity(); K];
    let mut g = c.benchmark_group("compose_pool");
    g.throughput(Throughput::Elements(K as u64));
    g.bench_function("quatkit", |bch| bch.iter(|| for (o, &(a, b)) in black_box(&mut oq).iter_mut().zip(black_box(&qk)) { *o = a * b; }));
    g.bench_function("glam", |bch| bch.iter(|| for (o, &(a, b)) in black_box(&mut og).iter_mut().zip(black_box(&gk)) { *o = a * b; }));
    g.bench_function("nalgebra", |bch| bch.iter(|| for (o, &(a, b)) in black_box(&mut on).iter_mut().zip(black_box(&nk)) { *o = a * b; }));
    g.finish();
}

fn rotate_vector(c: &mut Criterion) {
    let mut rng = rng();
    let r = random_rotations(&mut rng, 1)[0];
    let p = random_vectors(&mut rng, 1)[0];
    let (gq, gp) = (to_glam_q(r), to_glam_v(p));
    let (nq, np) = (to_na_q(r), to_na_v(p));

    let want = r.apply(p);
    assert_close("rotate/glam", want, (gq * gp).to_array());
    let got = nq * np;
    assert_close("rotate/nalgebra", want, [got.x, got.y, got.z]);

    let mut g = c.benchmark_group("rotate_vector");
    g.bench_function("quatkit", |bch| bch.iter(|| black_box(r).apply(black_box(p))));
    g.bench_function("glam", |bch| bch.iter(|| black_box(gq) * black_box(gp)));
    g.bench_function("nalgebra", |bch| bch.iter(|| black_box(nq) * black_box(np)));
    g.finish();
}

fn quat_to_mat3(c: &mut Criterion) {
    let r = random_rotations(&mut rng(), 1)[0];
    let (gq, nq) = (to_glam_q(r), to_na_q(r));

    let want = r.to_matrix();
    assert_close_m("to_matrix/glam", want, glam_m_rows(DMat3::from_quat(gq)));
    assert_close_m("to_matrix/nalgebra", want, na_m_rows(nq.to_rotation_matrix().matrix()));

    let mut g = c.benchmark_group("quat_to_mat3");
    g.bench_function("quatkit", |bch| bch.iter(|| black_box(r).to_matrix()));
    g.bench_function("glam", |bch| bch.iter(|| DMat3::from_quat(black_box(gq))));
    g.bench_function("nalgebra", |bch| bch.iter(|| black_box(nq).to_rotation_matrix()));
    g.finish();
}

fn mat3_to_quat(c: &mut Criterion) {
    let r = random_rotations(&mut rng(), 1)[0];
    let m = r.to_matrix();
    let (gm, nm) = (to_glam_m(m), to_na_m(m));

    let want = r.to_array();
    assert_same_rotation("from_matrix/quatkit", want, Rotation::from_matrix(m).unwrap().to_array());
    assert_same_rotation("from_matrix_unchecked/quatkit", want, Rotation::from_matrix_unchecked(m).to_array());
    assert_same_rotation("from_matrix/glam", want, glam_q_array(DQuat::from_mat3(&gm)));
    assert_same_rotation(
        "from_matrix/nalgebra",
        want,
        na_q_array(&na::UnitQuaternion::from_rotation_matrix(&nm)),
    );

    let mut g = c.benchmark_group("mat3_to_quat");
    // The checked conversion (det > 0, ‖mᵀm − I‖ ≤ tol, finiteness) is quatkit's default;
    // glam and nalgebra do no check, so the unchecked one is the like-for-like comparison.
    g.bench_function("quatkit_checked", |bch| bch.iter(|| Rotation::from_matrix(black_box(m))));
    g.bench_function("quatkit_unchecked", |bch| bch.iter(|| Rotation::from_matrix_unchecked(black_box(m))));
    g.bench_function("glam", |bch| bch.iter(|| DQuat::from_mat3(black_box(&gm))));
    g.bench_function("nalgebra", |bch| bch.iter(|| na::UnitQuaternion::from_rotation_matrix(black_box(&nm))));
    g.finish();
}

fn slerp(c: &mut Criterion) {
    const H: f64 = 0.3;
    const ANGLE: f64 = 2.0;
    let mut rng = rng();
    let r0 = random_rotations(&mut rng, 1)[0];
    let axis = random_vectors(&mut rng, 1)[0];
    let r1 = Rotation::from_axis_angle(axis, ANGLE).unwrap() * r0;
    assert!((r0.angle_to(r1) - ANGLE).abs() < 1e-12);
    let (g0, g1) = (to_glam_q(r0), to_glam_q(r1));
    let (n0, n1) = (to_na_q(r0), to_na_q(r1));

    let want = r0.slerp(r1, H).to_array();
    assert_same_rotation("slerp/glam", want, glam_q_array(g0.slerp(g1, H)));
    assert_same_rotation("slerp/nalgebra", want, na_q_array(&n0.slerp(&n1, H)));

    let mut g = c.benchmark_group("slerp");
    g.bench_function("quatkit", |bch| bch.iter(|| black_box(r0).slerp(black_box(r1), black_box(H))));
    g.bench_function("glam", |bch| bch.iter(|| black_box(g0).slerp(black_box(g1), black_box(H))));
    g.bench_function("nalgebra", |bch| bch.iter(|| black_box(n0).slerp(black_box(&n1), black_box(H))));
    g.finish();
}

fn normalize(c: &mut Criterion) {
    // A non-unit quaternion: a random rotation scaled by 1.7.
    let q = Quaternion::from_array(random_rotations(&mut rng(), 1)[0].to_array().map(|c| 1.7 * c));
    let gq = DQuat::from_xyzw(q.x, q.y, q.z, q.w);
    let nq = na::Quaternion::new(q.w, q.x, q.y, q.z);

    let want = q.normalize().unwrap().to_array();
    assert_close("normalize_unchecked/quatkit", want, q.normalize_unchecked().to_array());
    assert_close("normalize/glam", want, glam_q_array(gq.normalize()));
    assert_close("normalize/nalgebra", want, na_q_array(&nq.normalize()));

    let mut g = c.benchmark_group("normalize");
    // `Quaternion::normalize` checks for NaN/∞ and zero and returns a `Result`; glam and
    // nalgebra check nothing, like `normalize_unchecked`.
    g.bench_function("quatkit_checked", |bch| bch.iter(|| black_box(q).normalize()));
    g.bench_function("quatkit_unchecked", |bch| bch.iter(|| black_box(q).normalize_unchecked()));
    g.bench_function("glam", |bch| bch.iter(|| black_box(gq).normalize()));
    g.bench_function("nalgebra", |bch| bch.iter(|| black_box(nq).normalize()));
    g.finish();
}

// ---------------------------------------------------------------- batches

/// Times `body` over `N` elements; `body` gets nothing and must read its inputs through
/// `black_box` and write its outputs to memory prepared by the caller.
fn bench_batch(g: &mut Group<'_>, id: &str, mut body: impl FnMut()) {
    g.bench_function(id, |bch| bch.iter(&mut body));
}

fn batch_compose(c: &mut Criterion) {
    let mut rng = rng();
    let q1: Vec<[f64; 4]> = random_rotations(&mut rng, N).into_iter().map(Rotation::to_array).collect();
    let q0: Vec<[f64; 4]> = random_rotations(&mut rng, N).into_iter().map(Rotation::to_array).collect();
    let r1: Vec<Rotation<f64>> = q1.iter().map(|&q| Rotation::from_quaternion_unchecked(q.into())).collect();
    let r0: Vec<Rotation<f64>> = q0.iter().map(|&q| Rotation::from_quaternion_unchecked(q.into())).collect();
    let g1: Vec<DQuat> = r1.iter().copied().map(to_glam_q).collect();
    let g0: Vec<DQuat> = r0.iter().copied().map(to_glam_q).collect();
    let n1: Vec<na::UnitQuaternion<f64>> = r1.iter().copied().map(to_na_q).collect();
    let n0: Vec<na::UnitQuaternion<f64>> = r0.iter().copied().map(to_na_q).collect();

    let mut out_q = vec![[0.0; 4]; N];
    let mut out_r = vec![Rotation::identity(); N];
    let mut out_g = vec![DQuat::IDENTITY; N];
    let mut out_n = vec![na::UnitQuaternion::identity(); N];

    // Sanity: every method gives the same products.
    batch::compose(&q1, &q0, &mut out_q).unwrap();
    for i in (0..N).step_by(997) {
        assert_close("batch compose/loop", out_q[i], (r1[i] * r0[i]).to_array());
        assert_close("batch compose/glam", out_q[i], glam_q_array(g1[i] * g0[i]));
        assert_close("batch compose/nalgebra", out_q[i], na_q_array(&(n1[i] * n0[i])));
    }

    let mut g = c.benchmark_group("batch_compose_100k");
    g.throughput(Throughput::Elements(N as u64));
    bench_batch(&mut g, "quatkit_batch", || {
        batch::compose(black_box(&q1), black_box(&q0), black_box(&mut out_q)).unwrap();
    });
    bench_batch(&mut g, "quatkit_loop", || {
        for ((o, &a), &b) in black_box(&mut out_r).iter_mut().zip(black_box(&r1)).zip(black_box(&r0)) {
            *o = a * b;
        }
    });
    bench_batch(&mut g, "glam", || {
        for ((o, &a), &b) in black_box(&mut out_g).iter_mut().zip(black_box(&g1)).zip(black_box(&g0)) {
            *o = a * b;
        }
    });
    bench_batch(&mut g, "nalgebra", || {
        for ((o, &a), &b) in black_box(&mut out_n).iter_mut().zip(black_box(&n1)).zip(black_box(&n0)) {
            *o = a * b;
        }
    });
    g.finish();
    black_box((&out_q, &out_r, &out_g, &out_n));
}

fn batch_rotate(c: &mut Criterion) {
    let mut rng = rng();
    let q: Vec<[f64; 4]> = random_rotations(&mut rng, N).into_iter().map(Rotation::to_array).collect();
    let p: Vec<[f64; 3]> = random_vectors(&mut rng, N);
    let r: Vec<Rotation<f64>> = q.iter().map(|&q| Rotation::from_quaternion_unchecked(q.into())).collect();
    let gq: Vec<DQuat> = r.iter().copied().map(to_glam_q).collect();
    let gp: Vec<DVec3> = p.iter().copied().map(to_glam_v).collect();
    let nq: Vec<na::UnitQuaternion<f64>> = r.iter().copied().map(to_na_q).collect();
    let np: Vec<na::Vector3<f64>> = p.iter().copied().map(to_na_v).collect();

    let mut out_p = vec![[0.0; 3]; N];
    let mut out_l = vec![[0.0; 3]; N];
    let mut out_g = vec![DVec3::ZERO; N];
    let mut out_n = vec![na::Vector3::zeros(); N];

    batch::apply(&q, &p, &mut out_p).unwrap();
    for i in (0..N).step_by(997) {
        assert_close("batch apply/loop", out_p[i], r[i].apply(p[i]));
        assert_close("batch apply/glam", out_p[i], (gq[i] * gp[i]).to_array());
        let v = nq[i] * np[i];
        assert_close("batch apply/nalgebra", out_p[i], [v.x, v.y, v.z]);
    }

    let mut g = c.benchmark_group("batch_rotate_100k");
    g.throughput(Throughput::Elements(N as u64));
    bench_batch(&mut g, "quatkit_batch", || {
        batch::apply(black_box(&q), black_box(&p), black_box(&mut out_p)).unwrap();
    });
    bench_batch(&mut g, "quatkit_loop", || {
        for ((o, &a), &b) in black_box(&mut out_l).iter_mut().zip(black_box(&r)).zip(black_box(&p)) {
            *o = a.apply(b);
        }
    });
    bench_batch(&mut g, "glam", || {
        for ((o, &a), &b) in black_box(&mut out_g).iter_mut().zip(black_box(&gq)).zip(black_box(&gp)) {
            *o = a * b;
        }
    });
    bench_batch(&mut g, "nalgebra", || {
        for ((o, &a), &b) in black_box(&mut out_n).iter_mut().zip(black_box(&nq)).zip(black_box(&np)) {
            *o = a * b;
        }
    });
    g.finish();
    black_box((&out_p, &out_l, &out_g, &out_n));
}

// ---------------------------------------------------------------- harness

fn config() -> Criterion {
    Criterion::default()
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500))
        .sample_size(30)
}

criterion_group! {
    name = single;
    config = config();
    targets = compose, rotate_vector, quat_to_mat3, mat3_to_quat, slerp, normalize
}

criterion_group! {
    name = batches;
    config = config();
    targets = batch_compose, batch_rotate
}

criterion_main!(single, batches);
