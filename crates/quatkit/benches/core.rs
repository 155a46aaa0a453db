//! Core-operation benchmarks: quatkit side by side with glam and nalgebra, all in `f64`.
//!
//! Run with
//!
//! ```text
//! cargo bench -p quatkit --bench core                # everything (~2–3 min)
//! cargo bench -p quatkit --bench core -- slerp       # one group (criterion filter)
//! cargo bench -p quatkit --bench core -- rigid       # the rigid-motion groups
//! ```
//!
//! Each criterion group holds one operation, with one benchmark per library, so criterion
//! prints them together. Every single operation has two groups: `<op>` times one call on a
//! fixed input, `<op>_x256` times a loop over 256 distinct inputs (L1-resident, throughput
//! per element):
//!
//! | group              | quatkit                                   | glam                  | nalgebra                                  |
//! |--------------------|-------------------------------------------|-----------------------|-------------------------------------------|
//! | `compose`          | `Rotation * Rotation`                     | `DQuat * DQuat`       | `UnitQuaternion * UnitQuaternion`         |
//! | `rotate_vector`    | `Rotation::apply`                         | `DQuat * DVec3`       | `UnitQuaternion * Vector3`                |
//! | `quat_to_mat3`     | `Rotation::to_matrix`                     | `DMat3::from_quat`    | `UnitQuaternion::to_rotation_matrix`      |
//! | `mat3_to_quat`     | `from_matrix` (checked), `from_matrix_unchecked` | `DQuat::from_mat3` | `UnitQuaternion::from_rotation_matrix` |
//! | `slerp`            | `Rotation::slerp`                         | `DQuat::slerp`        | `UnitQuaternion::slerp`                   |
//! | `normalize`        | `Quaternion::normalize` (checked), `normalize_unchecked` | `DQuat::normalize` | `Quaternion::normalize` |
//! | `batch_compose_x256`, `_100k` | `batch::compose` (all cores; one thread; scalar level), plain loop; `memory_floor` | plain loop | plain loop |
//! | `batch_rotate_x256`, `_100k`  | `batch::apply` (same three), plain loop; `memory_floor` | plain loop | plain loop              |
//! | `batch_mat3_to_quat_x256`, `_100k` | `batch::from_matrix` (same three; no `_1thread` at x256), checked and unchecked loops | plain loop | plain loop |
//! | `rigid_compose`    | `RigidTransform * RigidTransform`         | `DAffine3 * DAffine3` | `Isometry3 * Isometry3`                   |
//! | `rigid_apply`      | `RigidTransform::apply`                   | `DAffine3::transform_point3` | `Isometry3::transform_point`       |
//! | `rigid_inverse`    | `RigidTransform::inverse`                 | `DAffine3::inverse`   | `Isometry3::inverse`                      |
//! | `rigid_to_mat4`    | `RigidTransform::as_matrix`               | `DMat4::from(DAffine3)` | `Isometry3::to_homogeneous`             |
//! | `rigid_exp`, `rigid_log` | `se3::exp`, `se3::log`              | —                     | —                                         |
//! | `batch_rigid_compose_100k`, `batch_rigid_apply_100k` | `batch::rigid::{compose, apply}` (all cores; one thread; scalar level), plain loop | plain loop | plain loop |
//! | `batch_rigid_inverse_100k`, `batch_rigid_exp_100k`, `batch_rigid_log_100k` | `batch::rigid::{inverse, from_exp_coords, as_exp_coords}` (the same three), plain loop | — | — |
//!
//! glam's `DAffine3` stores a 3×3 matrix and a translation (its `inverse` is a general 3×3
//! inverse, its product a 3×3 matrix product), nalgebra's `Isometry3` a unit quaternion and a
//! translation, as quatkit's `RigidTransform` does.
//!
//! Fairness notes:
//! * All three libraries get the same inputs: Haar-random rotations from
//!   [`Rotation::random`] with a seeded `Pcg64Mcg`, converted (exactly, component by
//!   component) to each library's types before timing. Before each group the three results
//!   are checked to agree, so the benchmarks cannot silently compare different conventions.
//! * `<op>` passes one fixed input through `black_box` and returns the result to criterion:
//!   a few-nanosecond call, so it is sensitive to how the compiler moves the value through
//!   `black_box` (stack spills, store forwarding) — differences of a few ns between libraries
//!   there can be harness artefacts. `<op>_x256` runs the call over 256 distinct inputs
//!   into a pre-allocated output, the better measure of the operation's cost; with varied
//!   inputs, branchy code (Shepperd's method, slerp's flip) also meets real branch prediction.
//! * The batch groups use `N = 100_000` elements per iteration, with inputs and outputs
//!   allocated outside the timed closure; throughput is reported per element.
//!   `quatkit::batch::*` switches to rayon above `batch::PARALLEL_THRESHOLD` (32 Ki
//!   elements), so at `N = 100_000` it runs on every core, while the glam/nalgebra loops are
//!   single-threaded; the `quatkit_loop` entry is the single-threaded quatkit equivalent,
//!   `quatkit_batch_1thread` the batch kernel in a one-thread rayon pool (SIMD per core), and
//!   `quatkit_batch_scalar` the kernel forced to the scalar level (`simd::set_level`). The
//!   `batch_*_x256` groups (256 elements, L1-resident, below the rayon threshold) run on the
//!   calling thread: `quatkit_batch` is the per-core figure there (no `_1thread` entry), and
//!   `memory_floor` (componentwise `a + b` over the same records) is the memory-traffic bound
//!   that no kernel of these records can beat at `N = 100_000` (beyond L2).
//! * Measurement is kept short (2 s per benchmark) so the whole run fits in a few minutes;
//!   on a shared machine differences below ~10 % are noise.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkGroup, Criterion, Throughput};
use glam::{DAffine3, DMat3, DMat4, DQuat, DVec3};
use nalgebra as na;
use quatkit::{batch, se3, simd, Matrix3, Quaternion, RigidTransform, Rotation};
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

/// Distinct inputs per iteration in the `*_x256` groups (a few KiB: stays in L1).
const K: usize = 256;

/// Benchmarks one call of `f` on a fixed input, passed through `black_box`.
fn bench_one<I: Copy, O>(g: &mut Group<'_>, id: &str, input: I, f: impl Fn(I) -> O) {
    g.bench_function(id, |bch| bch.iter(|| f(black_box(input))));
}

/// Benchmarks `out[i] = f(inputs[i])` over a pool of `K` distinct inputs.
fn bench_pool<I: Copy, O>(g: &mut Group<'_>, id: &str, inputs: &[I], f: impl Fn(I) -> O) {
    let mut out: Vec<O> = inputs.iter().map(|&x| f(x)).collect();
    g.bench_function(id, |bch| {
        bch.iter(|| {
            for (o, &x) in black_box(&mut out).iter_mut().zip(black_box(inputs)) {
                *o = f(x);
            }
        })
    });
    black_box(&out);
}

/// The groups `$name` (first input only, [`bench_one`]) and `$name_x256` (all `K` inputs,
/// [`bench_pool`]) of one operation, from `id: inputs => f` entries: one per library (or
/// variant), each with that library's copy of the same inputs and the function to time.
macro_rules! op_groups {
    ($c:expr, $name:literal, $( $id:literal : $inputs:expr => $f:expr ),+ $(,)?) => {{
        let mut g = $c.benchmark_group($name);
        $( bench_one(&mut g, $id, $inputs[0], $f); )+
        g.finish();
        let mut g = $c.benchmark_group(concat!($name, "_x256"));
        g.throughput(Throughput::Elements(K as u64));
        $( bench_pool(&mut g, $id, &$inputs, $f); )+
        g.finish();
    }};
}

fn compose(c: &mut Criterion) {
    let mut rng = rng();
    let q: Vec<(Rotation<f64>, Rotation<f64>)> =
        (0..K).map(|_| (Rotation::random(&mut rng), Rotation::random(&mut rng))).collect();
    let gq: Vec<(DQuat, DQuat)> = q.iter().map(|&(a, b)| (to_glam_q(a), to_glam_q(b))).collect();
    let nq: Vec<_> = q.iter().map(|&(a, b)| (to_na_q(a), to_na_q(b))).collect();
    for i in 0..K {
        let want = (q[i].0 * q[i].1).to_array();
        assert_close("compose/glam", want, glam_q_array(gq[i].0 * gq[i].1));
        assert_close("compose/nalgebra", want, na_q_array(&(nq[i].0 * nq[i].1)));
    }
    op_groups!(c, "compose",
        "quatkit": q => |(a, b): (Rotation<f64>, Rotation<f64>)| a * b,
        "glam": gq => |(a, b): (DQuat, DQuat)| a * b,
        "nalgebra": nq => |(a, b): (na::UnitQuaternion<f64>, na::UnitQuaternion<f64>)| a * b,
    );
}

fn rotate_vector(c: &mut Criterion) {
    let mut rng = rng();
    let rs = random_rotations(&mut rng, K);
    let ps = random_vectors(&mut rng, K);
    let q: Vec<(Rotation<f64>, [f64; 3])> = rs.iter().copied().zip(ps.iter().copied()).collect();
    let gq: Vec<(DQuat, DVec3)> = q.iter().map(|&(r, p)| (to_glam_q(r), to_glam_v(p))).collect();
    let nq: Vec<_> = q.iter().map(|&(r, p)| (to_na_q(r), to_na_v(p))).collect();
    for i in 0..K {
        let want = q[i].0.apply(q[i].1);
        assert_close("rotate/glam", want, (gq[i].0 * gq[i].1).to_array());
        let v = nq[i].0 * nq[i].1;
        assert_close("rotate/nalgebra", want, [v.x, v.y, v.z]);
    }
    op_groups!(c, "rotate_vector",
        "quatkit": q => |(r, p): (Rotation<f64>, [f64; 3])| r.apply(p),
        "glam": gq => |(r, p): (DQuat, DVec3)| r * p,
        "nalgebra": nq => |(r, p): (na::UnitQuaternion<f64>, na::Vector3<f64>)| r * p,
    );
}

fn quat_to_mat3(c: &mut Criterion) {
    let q = random_rotations(&mut rng(), K);
    let gq: Vec<DQuat> = q.iter().copied().map(to_glam_q).collect();
    let nq: Vec<_> = q.iter().copied().map(to_na_q).collect();
    for i in 0..K {
        let want = q[i].to_matrix();
        assert_close_m("to_matrix/glam", want, glam_m_rows(DMat3::from_quat(gq[i])));
        assert_close_m("to_matrix/nalgebra", want, na_m_rows(nq[i].to_rotation_matrix().matrix()));
    }
    op_groups!(c, "quat_to_mat3",
        "quatkit": q => |r: Rotation<f64>| r.to_matrix(),
        "glam": gq => DMat3::from_quat,
        "nalgebra": nq => |r: na::UnitQuaternion<f64>| r.to_rotation_matrix(),
    );
}

fn mat3_to_quat(c: &mut Criterion) {
    let rs = random_rotations(&mut rng(), K);
    let m: Vec<Matrix3<f64>> = rs.iter().map(|r| r.to_matrix()).collect();
    let gm: Vec<DMat3> = m.iter().copied().map(to_glam_m).collect();
    let nm: Vec<na::Rotation3<f64>> = m.iter().copied().map(to_na_m).collect();
    for i in 0..K {
        let want = rs[i].to_array();
        assert_same_rotation("from_matrix/quatkit", want, Rotation::from_matrix(m[i]).unwrap().to_array());
        assert_same_rotation("from_matrix_unchecked/quatkit", want, Rotation::from_matrix_unchecked(m[i]).to_array());
        assert_same_rotation("from_matrix/glam", want, glam_q_array(DQuat::from_mat3(&gm[i])));
        assert_same_rotation(
            "from_matrix/nalgebra",
            want,
            na_q_array(&na::UnitQuaternion::from_rotation_matrix(&nm[i])),
        );
    }
    // The checked conversion (finite, det > 0, ‖mᵀm − I‖_F ≤ tol) is quatkit's default;
    // glam and nalgebra check nothing, so `quatkit_unchecked` is the like-for-like one.
    op_groups!(c, "mat3_to_quat",
        "quatkit_checked": m => |m: Matrix3<f64>| Rotation::from_matrix(m).unwrap(),
        "quatkit_unchecked": m => Rotation::from_matrix_unchecked,
        "glam": gm => |m: DMat3| DQuat::from_mat3(&m),
        "nalgebra": nm => |m: na::Rotation3<f64>| na::UnitQuaternion::from_rotation_matrix(&m),
    );
}

fn slerp(c: &mut Criterion) {
    const H: f64 = 0.3;
    const ANGLE: f64 = 2.0;
    let mut rng = rng();
    let q: Vec<(Rotation<f64>, Rotation<f64>)> = (0..K)
        .map(|_| {
            let r0: Rotation<f64> = Rotation::random(&mut rng);
            let axis = random_vectors(&mut rng, 1)[0];
            (r0, Rotation::from_axis_angle(axis, ANGLE).unwrap() * r0)
        })
        .collect();
    let gq: Vec<(DQuat, DQuat)> = q.iter().map(|&(a, b)| (to_glam_q(a), to_glam_q(b))).collect();
    let nq: Vec<_> = q.iter().map(|&(a, b)| (to_na_q(a), to_na_q(b))).collect();
    for i in 0..K {
        let (r0, r1) = q[i];
        assert!((r0.angle_to(r1) - ANGLE).abs() < 1e-12);
        let want = r0.slerp(r1, H).to_array();
        assert_same_rotation("slerp/glam", want, glam_q_array(gq[i].0.slerp(gq[i].1, H)));
        assert_same_rotation("slerp/nalgebra", want, na_q_array(&nq[i].0.slerp(&nq[i].1, H)));
    }
    // `h` goes through black_box too, so that no library gets it constant-folded.
    op_groups!(c, "slerp",
        "quatkit": q => |(a, b): (Rotation<f64>, Rotation<f64>)| a.slerp(b, black_box(H)),
        "glam": gq => |(a, b): (DQuat, DQuat)| a.slerp(b, black_box(H)),
        "nalgebra": nq => |(a, b): (na::UnitQuaternion<f64>, na::UnitQuaternion<f64>)| a.slerp(&b, black_box(H)),
    );
}

fn normalize(c: &mut Criterion) {
    // Non-unit quaternions: random rotations scaled by factors in [0.5, 2).
    let q: Vec<Quaternion<f64>> = random_rotations(&mut rng(), K)
        .into_iter()
        .enumerate()
        .map(|(i, r)| r.quaternion() * (0.5 + 1.5 * i as f64 / K as f64))
        .collect();
    let gq: Vec<DQuat> = q.iter().map(|q| DQuat::from_xyzw(q.x, q.y, q.z, q.w)).collect();
    let nq: Vec<na::Quaternion<f64>> = q.iter().map(|q| na::Quaternion::new(q.w, q.x, q.y, q.z)).collect();
    for i in 0..K {
        let want = q[i].normalize().unwrap().to_array();
        assert_close("normalize_unchecked/quatkit", want, q[i].normalize_unchecked().to_array());
        assert_close("normalize/glam", want, glam_q_array(gq[i].normalize()));
        assert_close("normalize/nalgebra", want, na_q_array(&nq[i].normalize()));
    }
    // `Quaternion::normalize` checks for NaN/∞ and zero and returns a `Result`; glam and
    // nalgebra check nothing, like `normalize_unchecked`.
    op_groups!(c, "normalize",
        "quatkit_checked": q => |q: Quaternion<f64>| q.normalize().unwrap(),
        "quatkit_unchecked": q => Quaternion::normalize_unchecked,
        "glam": gq => DQuat::normalize,
        "nalgebra": nq => |q: na::Quaternion<f64>| q.normalize(),
    );
}

// ---------------------------------------------------------------- batches

/// Times `body` over `N` elements; `body` gets nothing and must read its inputs through
/// `black_box` and write its outputs to memory prepared by the caller.
fn bench_batch(g: &mut Group<'_>, id: &str, mut body: impl FnMut()) {
    g.bench_function(id, |bch| bch.iter(&mut body));
}

/// The batch kernel over `n` elements three ways: on every core, in a one-thread pool, and
/// at the scalar level. Below `batch::PARALLEL_THRESHOLD` the kernel runs on the calling
/// thread anyway, and entering a pool (a wake-up of its thread, several µs) would swamp a
/// call of a few hundred ns: there `quatkit_batch` is the one-thread figure and the scalar
/// level runs without the pool too.
fn bench_batch_kernel(g: &mut Group<'_>, n: usize, mut kernel: impl FnMut() + Send) {
    bench_batch(g, "quatkit_batch", &mut kernel);
    let detected = simd::level();
    if n < batch::PARALLEL_THRESHOLD {
        simd::set_level(simd::Level::Scalar).expect("the scalar level");
        bench_batch(g, "quatkit_batch_scalar", &mut kernel);
    } else {
        let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a one-thread pool");
        bench_batch(g, "quatkit_batch_1thread", || one.install(&mut kernel));
        simd::set_level(simd::Level::Scalar).expect("the scalar level");
        bench_batch(g, "quatkit_batch_scalar", || one.install(&mut kernel));
    }
    simd::set_level(detected).expect("the detected level");
}

/// The memory traffic of a batch of `out[i] = f(a[i], b[i])` with no arithmetic to speak of:
/// `out[i] = a[i] + b[i]` componentwise (the same bytes read and written as the kernel's), a
/// floor no kernel of these records can go below once they no longer fit in cache.
fn bench_memory_floor<const A: usize, const B: usize, const O: usize>(g: &mut Group<'_>, a: &[[f64; A]], b: &[[f64; B]], out: &mut [[f64; O]]) {
    bench_batch(g, "memory_floor", || {
        for ((o, x), y) in black_box(&mut *out).iter_mut().zip(black_box(a)).zip(black_box(b)) {
            for (c, v) in o.iter_mut().enumerate() {
                *v = x[c] + y[c];
            }
        }
    });
}

/// `batch::compose` over `n` pairs beside plain loops: `batch_compose_x256` (L1-resident, one
/// thread, the kernels' own speed) and `batch_compose_100k` (beyond L2: memory-bound).
fn batch_compose_n(c: &mut Criterion, name: &str, n: usize) {
    let mut rng = rng();
    let q1: Vec<[f64; 4]> = random_rotations(&mut rng, n).into_iter().map(Rotation::to_array).collect();
    let q0: Vec<[f64; 4]> = random_rotations(&mut rng, n).into_iter().map(Rotation::to_array).collect();
    let r1: Vec<Rotation<f64>> = q1.iter().map(|&q| Rotation::from_quaternion_unchecked(q.into())).collect();
    let r0: Vec<Rotation<f64>> = q0.iter().map(|&q| Rotation::from_quaternion_unchecked(q.into())).collect();
    let g1: Vec<DQuat> = r1.iter().copied().map(to_glam_q).collect();
    let g0: Vec<DQuat> = r0.iter().copied().map(to_glam_q).collect();
    let n1: Vec<na::UnitQuaternion<f64>> = r1.iter().copied().map(to_na_q).collect();
    let n0: Vec<na::UnitQuaternion<f64>> = r0.iter().copied().map(to_na_q).collect();

    let mut out_q = vec![[0.0; 4]; n];
    let mut out_r = vec![Rotation::identity(); n];
    let mut out_g = vec![DQuat::IDENTITY; n];
    let mut out_n = vec![na::UnitQuaternion::identity(); n];

    // Sanity: every method gives the same products.
    batch::compose(&q1, &q0, &mut out_q).unwrap();
    for i in (0..n).step_by(97) {
        assert_close("batch compose/loop", out_q[i], (r1[i] * r0[i]).to_array());
        assert_close("batch compose/glam", out_q[i], glam_q_array(g1[i] * g0[i]));
        assert_close("batch compose/nalgebra", out_q[i], na_q_array(&(n1[i] * n0[i])));
    }

    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(n as u64));
    bench_batch_kernel(&mut g, n, || {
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
    bench_memory_floor(&mut g, &q1, &q0, &mut out_q);
    g.finish();
    black_box((&out_q, &out_r, &out_g, &out_n));
}

fn batch_compose(c: &mut Criterion) {
    batch_compose_n(c, "batch_compose_x256", K);
    batch_compose_n(c, "batch_compose_100k", N);
}

/// `batch::apply` over `n` pairs beside plain loops: `batch_rotate_x256` and
/// `batch_rotate_100k`, as [`batch_compose_n`].
fn batch_rotate_n(c: &mut Criterion, name: &str, n: usize) {
    let mut rng = rng();
    let q: Vec<[f64; 4]> = random_rotations(&mut rng, n).into_iter().map(Rotation::to_array).collect();
    let p: Vec<[f64; 3]> = random_vectors(&mut rng, n);
    let r: Vec<Rotation<f64>> = q.iter().map(|&q| Rotation::from_quaternion_unchecked(q.into())).collect();
    let gq: Vec<DQuat> = r.iter().copied().map(to_glam_q).collect();
    let gp: Vec<DVec3> = p.iter().copied().map(to_glam_v).collect();
    let nq: Vec<na::UnitQuaternion<f64>> = r.iter().copied().map(to_na_q).collect();
    let np: Vec<na::Vector3<f64>> = p.iter().copied().map(to_na_v).collect();

    let mut out_p = vec![[0.0; 3]; n];
    let mut out_l = vec![[0.0; 3]; n];
    let mut out_g = vec![DVec3::ZERO; n];
    let mut out_n = vec![na::Vector3::zeros(); n];

    batch::apply(&q, &p, &mut out_p).unwrap();
    for i in (0..n).step_by(97) {
        assert_close("batch apply/loop", out_p[i], r[i].apply(p[i]));
        assert_close("batch apply/glam", out_p[i], (gq[i] * gp[i]).to_array());
        let v = nq[i] * np[i];
        assert_close("batch apply/nalgebra", out_p[i], [v.x, v.y, v.z]);
    }

    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(n as u64));
    bench_batch_kernel(&mut g, n, || {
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
    bench_memory_floor(&mut g, &q, &p, &mut out_p);
    g.finish();
    black_box((&out_p, &out_l, &out_g, &out_n));
}

fn batch_rotate(c: &mut Criterion) {
    batch_rotate_n(c, "batch_rotate_x256", K);
    batch_rotate_n(c, "batch_rotate_100k", N);
}

/// `batch::from_matrix` (checked) over `n` matrices, beside plain loops of quatkit's checked
/// and unchecked methods, glam and nalgebra: `batch_mat3_to_quat_x256` (L1-resident, below
/// every rayon threshold) and `batch_mat3_to_quat_100k`.
fn batch_mat3_to_quat_n(c: &mut Criterion, name: &str, n: usize) {
    let rs = random_rotations(&mut rng(), n);
    let m: Vec<Matrix3<f64>> = rs.iter().map(|r| r.to_matrix()).collect();
    let gm: Vec<DMat3> = m.iter().copied().map(to_glam_m).collect();
    let nm: Vec<na::Rotation3<f64>> = m.iter().copied().map(to_na_m).collect();

    let mut out_q = vec![[0.0; 4]; n];
    let mut out_r = vec![Rotation::identity(); n];
    let mut out_g = vec![DQuat::IDENTITY; n];
    let mut out_n = vec![na::UnitQuaternion::identity(); n];

    batch::from_matrix(&m, &mut out_q).unwrap();
    for i in (0..n).step_by(97) {
        assert_same_rotation("batch from_matrix", rs[i].to_array(), out_q[i]);
        assert_same_rotation("batch from_matrix/glam", out_q[i], glam_q_array(DQuat::from_mat3(&gm[i])));
    }

    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(n as u64));
    bench_batch_kernel(&mut g, n, || {
        batch::from_matrix(black_box(&m), black_box(&mut out_q)).unwrap();
    });
    bench_batch(&mut g, "quatkit_loop_checked", || {
        for (o, &a) in black_box(&mut out_r).iter_mut().zip(black_box(&m)) {
            *o = Rotation::from_matrix(a).unwrap();
        }
    });
    bench_batch(&mut g, "quatkit_loop_unchecked", || {
        for (o, &a) in black_box(&mut out_r).iter_mut().zip(black_box(&m)) {
            *o = Rotation::from_matrix_unchecked(a);
        }
    });
    bench_batch(&mut g, "glam", || {
        for (o, a) in black_box(&mut out_g).iter_mut().zip(black_box(&gm)) {
            *o = DQuat::from_mat3(a);
        }
    });
    bench_batch(&mut g, "nalgebra", || {
        for (o, a) in black_box(&mut out_n).iter_mut().zip(black_box(&nm)) {
            *o = na::UnitQuaternion::from_rotation_matrix(a);
        }
    });
    g.finish();
    black_box((&out_q, &out_r, &out_g, &out_n));
}

fn batch_mat3_to_quat(c: &mut Criterion) {
    batch_mat3_to_quat_n(c, "batch_mat3_to_quat_x256", K);
    batch_mat3_to_quat_n(c, "batch_mat3_to_quat_100k", N);
}

// ---------------------------------------------------------------- rigid motions

fn random_transforms(rng: &mut Pcg64Mcg, n: usize) -> Vec<RigidTransform<f64>> {
    (0..n).map(|_| RigidTransform::random(rng, 2.0)).collect()
}

fn to_glam_t(t: RigidTransform<f64>) -> DAffine3 {
    DAffine3::from_rotation_translation(to_glam_q(t.rotation()), to_glam_v(t.translation()))
}

fn to_na_t(t: RigidTransform<f64>) -> na::Isometry3<f64> {
    let [x, y, z] = t.translation();
    na::Isometry3::from_parts(na::Translation3::new(x, y, z), to_na_q(t.rotation()))
}

fn glam_t_array(a: DAffine3) -> [f64; 7] {
    let (_, q, t) = a.to_scale_rotation_translation();
    [q.w, q.x, q.y, q.z, t.x, t.y, t.z]
}

fn na_t_array(a: &na::Isometry3<f64>) -> [f64; 7] {
    let q = a.rotation.quaternion();
    let t = a.translation.vector;
    [q.w, q.i, q.j, q.k, t.x, t.y, t.z]
}

/// Transforms agree: the same rotation (either sign) and translation.
fn assert_same_transform(what: &str, a: [f64; 7], b: [f64; 7]) {
    assert_same_rotation(what, [a[0], a[1], a[2], a[3]], [b[0], b[1], b[2], b[3]]);
    assert_close(what, [a[4], a[5], a[6]], [b[4], b[5], b[6]]);
}

fn rigid_compose(c: &mut Criterion) {
    let mut rng = rng();
    let q: Vec<(RigidTransform<f64>, RigidTransform<f64>)> = random_transforms(&mut rng, K).into_iter().zip(random_transforms(&mut rng, K)).collect();
    let gq: Vec<(DAffine3, DAffine3)> = q.iter().map(|&(a, b)| (to_glam_t(a), to_glam_t(b))).collect();
    let nq: Vec<_> = q.iter().map(|&(a, b)| (to_na_t(a), to_na_t(b))).collect();
    for i in 0..K {
        let want = (q[i].0 * q[i].1).to_array();
        assert_same_transform("rigid compose/glam", want, glam_t_array(gq[i].0 * gq[i].1));
        assert_same_transform("rigid compose/nalgebra", want, na_t_array(&(nq[i].0 * nq[i].1)));
    }
    op_groups!(c, "rigid_compose",
        "quatkit": q => |(a, b): (RigidTransform<f64>, RigidTransform<f64>)| a * b,
        "glam": gq => |(a, b): (DAffine3, DAffine3)| a * b,
        "nalgebra": nq => |(a, b): (na::Isometry3<f64>, na::Isometry3<f64>)| a * b,
    );
}

fn rigid_apply(c: &mut Criterion) {
    let mut rng = rng();
    let ts = random_transforms(&mut rng, K);
    let ps = random_vectors(&mut rng, K);
    let q: Vec<(RigidTransform<f64>, [f64; 3])> = ts.iter().copied().zip(ps.iter().copied()).collect();
    let gq: Vec<(DAffine3, DVec3)> = q.iter().map(|&(t, p)| (to_glam_t(t), to_glam_v(p))).collect();
    let nq: Vec<_> = q.iter().map(|&(t, p)| (to_na_t(t), na::Point3::new(p[0], p[1], p[2]))).collect();
    for i in 0..K {
        let want = q[i].0.apply(q[i].1);
        assert_close("rigid apply/glam", want, gq[i].0.transform_point3(gq[i].1).to_array());
        let v = nq[i].0.transform_point(&nq[i].1);
        assert_close("rigid apply/nalgebra", want, [v.x, v.y, v.z]);
    }
    op_groups!(c, "rigid_apply",
        "quatkit": q => |(t, p): (RigidTransform<f64>, [f64; 3])| t.apply(p),
        "glam": gq => |(t, p): (DAffine3, DVec3)| t.transform_point3(p),
        "nalgebra": nq => |(t, p): (na::Isometry3<f64>, na::Point3<f64>)| t.transform_point(&p),
    );
}

fn rigid_inverse(c: &mut Criterion) {
    let q = random_transforms(&mut rng(), K);
    let gq: Vec<DAffine3> = q.iter().copied().map(to_glam_t).collect();
    let nq: Vec<_> = q.iter().copied().map(to_na_t).collect();
    for i in 0..K {
        let want = q[i].inverse().to_array();
        assert_same_transform("rigid inverse/glam", want, glam_t_array(gq[i].inverse()));
        assert_same_transform("rigid inverse/nalgebra", want, na_t_array(&nq[i].inverse()));
    }
    op_groups!(c, "rigid_inverse",
        "quatkit": q => RigidTransform::inverse,
        "glam": gq => |a: DAffine3| a.inverse(),
        "nalgebra": nq => |a: na::Isometry3<f64>| a.inverse(),
    );
}

fn rigid_to_mat4(c: &mut Criterion) {
    let q = random_transforms(&mut rng(), K);
    let gq: Vec<DAffine3> = q.iter().copied().map(to_glam_t).collect();
    let nq: Vec<_> = q.iter().copied().map(to_na_t).collect();
    for i in 0..K {
        let want = q[i].as_matrix();
        let g = DMat4::from(gq[i]).transpose().to_cols_array_2d(); // rows
        let n = nq[i].to_homogeneous();
        for r in 0..4 {
            assert_close("to_mat4/glam", want[r], g[r]);
            assert_close("to_mat4/nalgebra", want[r], [n[(r, 0)], n[(r, 1)], n[(r, 2)], n[(r, 3)]]);
        }
    }
    op_groups!(c, "rigid_to_mat4",
        "quatkit": q => RigidTransform::as_matrix,
        "glam": gq => DMat4::from,
        "nalgebra": nq => |a: na::Isometry3<f64>| a.to_homogeneous(),
    );
}

fn rigid_exp_log(c: &mut Criterion) {
    let q = random_transforms(&mut rng(), K);
    let xi: Vec<[f64; 6]> = q.iter().map(|t| t.as_exp_coords()).collect();
    for i in 0..K {
        assert!(se3::exp(xi[i]).unwrap().approx_eq(q[i], 1e-12, 1e-12));
    }
    op_groups!(c, "rigid_exp", "quatkit": xi => |x: [f64; 6]| se3::exp(x).unwrap());
    op_groups!(c, "rigid_log", "quatkit": q => se3::log);
}

fn batch_rigid(c: &mut Criterion) {
    let mut rng = rng();
    let a = random_transforms(&mut rng, N);
    let b = random_transforms(&mut rng, N);
    let p: Vec<[f64; 3]> = random_vectors(&mut rng, N);
    let (fa, fb): (Vec<[f64; 7]>, Vec<[f64; 7]>) = (a.iter().map(|t| t.to_array()).collect(), b.iter().map(|t| t.to_array()).collect());
    let (ga, gb): (Vec<DAffine3>, Vec<DAffine3>) = (a.iter().copied().map(to_glam_t).collect(), b.iter().copied().map(to_glam_t).collect());
    let (na_a, na_b): (Vec<na::Isometry3<f64>>, Vec<na::Isometry3<f64>>) = (a.iter().copied().map(to_na_t).collect(), b.iter().copied().map(to_na_t).collect());
    let gp: Vec<DVec3> = p.iter().copied().map(to_glam_v).collect();
    let np: Vec<na::Point3<f64>> = p.iter().map(|p| na::Point3::new(p[0], p[1], p[2])).collect();

    let mut out_f = vec![[0.0; 7]; N];
    let mut out_t = vec![RigidTransform::identity(); N];
    let mut out_g = vec![DAffine3::IDENTITY; N];
    let mut out_n = vec![na::Isometry3::identity(); N];
    batch::rigid::compose(&fa, &fb, &mut out_f).unwrap();
    for i in (0..N).step_by(997) {
        assert_same_transform("batch rigid compose/glam", out_f[i], glam_t_array(ga[i] * gb[i]));
        assert_same_transform("batch rigid compose/nalgebra", out_f[i], na_t_array(&(na_a[i] * na_b[i])));
    }
    let mut g = c.benchmark_group("batch_rigid_compose_100k");
    g.throughput(Throughput::Elements(N as u64));
    bench_batch_kernel(&mut g, N, || batch::rigid::compose(black_box(&fa), black_box(&fb), black_box(&mut out_f)).unwrap());
    bench_batch(&mut g, "quatkit_loop", || {
        for ((o, &x), &y) in black_box(&mut out_t).iter_mut().zip(black_box(&a)).zip(black_box(&b)) {
            *o = x * y;
        }
    });
    bench_batch(&mut g, "glam", || {
        for ((o, &x), &y) in black_box(&mut out_g).iter_mut().zip(black_box(&ga)).zip(black_box(&gb)) {
            *o = x * y;
        }
    });
    bench_batch(&mut g, "nalgebra", || {
        for ((o, &x), &y) in black_box(&mut out_n).iter_mut().zip(black_box(&na_a)).zip(black_box(&na_b)) {
            *o = x * y;
        }
    });
    g.finish();

    let mut out_p = vec![[0.0; 3]; N];
    let mut out_l = vec![[0.0; 3]; N];
    let mut out_gp = vec![DVec3::ZERO; N];
    let mut out_np = vec![na::Point3::origin(); N];
    batch::rigid::apply(&fa, &p, &mut out_p).unwrap();
    for i in (0..N).step_by(997) {
        assert_close("batch rigid apply/glam", out_p[i], ga[i].transform_point3(gp[i]).to_array());
    }
    let mut g = c.benchmark_group("batch_rigid_apply_100k");
    g.throughput(Throughput::Elements(N as u64));
    bench_batch_kernel(&mut g, N, || batch::rigid::apply(black_box(&fa), black_box(&p), black_box(&mut out_p)).unwrap());
    bench_batch(&mut g, "quatkit_loop", || {
        for ((o, &x), &y) in black_box(&mut out_l).iter_mut().zip(black_box(&a)).zip(black_box(&p)) {
            *o = x.apply(y);
        }
    });
    bench_batch(&mut g, "glam", || {
        for ((o, &x), &y) in black_box(&mut out_gp).iter_mut().zip(black_box(&ga)).zip(black_box(&gp)) {
            *o = x.transform_point3(y);
        }
    });
    bench_batch(&mut g, "nalgebra", || {
        for ((o, x), y) in black_box(&mut out_np).iter_mut().zip(black_box(&na_a)).zip(black_box(&np)) {
            *o = x.transform_point(y);
        }
    });
    g.finish();

    let mut g = c.benchmark_group("batch_rigid_inverse_100k");
    g.throughput(Throughput::Elements(N as u64));
    bench_batch_kernel(&mut g, N, || batch::rigid::inverse(black_box(&fa), black_box(&mut out_f)).unwrap());
    bench_batch(&mut g, "quatkit_loop", || {
        for (o, &x) in black_box(&mut out_t).iter_mut().zip(black_box(&a)) {
            *o = x.inverse();
        }
    });
    g.finish();

    let xi: Vec<[f64; 6]> = a.iter().map(|t| t.as_exp_coords()).collect();
    let mut out_xi = vec![[0.0; 6]; N];
    let mut g = c.benchmark_group("batch_rigid_exp_100k");
    g.throughput(Throughput::Elements(N as u64));
    bench_batch_kernel(&mut g, N, || batch::rigid::from_exp_coords(black_box(&xi), black_box(&mut out_f)).unwrap());
    bench_batch(&mut g, "quatkit_loop", || {
        for (o, &x) in black_box(&mut out_t).iter_mut().zip(black_box(&xi)) {
            *o = se3::exp(x).unwrap();
        }
    });
    g.finish();
    let mut g = c.benchmark_group("batch_rigid_log_100k");
    g.throughput(Throughput::Elements(N as u64));
    bench_batch_kernel(&mut g, N, || batch::rigid::as_exp_coords(black_box(&fa), black_box(&mut out_xi)).unwrap());
    bench_batch(&mut g, "quatkit_loop", || {
        for (o, &x) in black_box(&mut out_xi).iter_mut().zip(black_box(&a)) {
            *o = se3::log(x);
        }
    });
    g.finish();
    black_box((&out_f, &out_t, &out_g, &out_n, &out_p, &out_l, &out_gp, &out_np, &out_xi));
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
    targets = batch_compose, batch_rotate, batch_mat3_to_quat
}

criterion_group! {
    name = rigid;
    config = config();
    targets = rigid_compose, rigid_apply, rigid_inverse, rigid_to_mat4, rigid_exp_log, batch_rigid
}

criterion_main!(single, batches, rigid);
