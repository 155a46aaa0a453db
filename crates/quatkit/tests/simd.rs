//! The SIMD batch kernels against the scalar methods, at every instruction set this CPU
//! has (`quatkit::simd::set_level`): the same results within the scalar method's accuracy
//! bounds, unit rotations to 2 ulp, the same errors at the same index, the mpmath vectors
//! within the `[accuracy]` bounds of `tests/accuracy.rs`, for f64 and f32, for every length
//! (remainders, blocks, the rayon split) and for broadcast inputs.

mod common;
use common::*;
use quatkit::simd::{self, Level};
use quatkit::{batch, Error, Quaternion, Real, RigidTransform, Rotation};
use rand::{RngExt, SeedableRng};
use std::sync::Mutex;

/// The level is global: the tests of this binary take turns.
static TURN: Mutex<()> = Mutex::new(());

/// The SIMD levels this CPU supports (the scalar one is the reference, not in the list).
fn simd_levels() -> Vec<Level> {
    [Level::Avx2, Level::Avx512, Level::Neon].into_iter().filter(|l| l.is_supported()).collect()
}

/// `f()` at the scalar level and at every SIMD level: `(scalar, [(level, simd)])`.
fn at_each_level<R>(f: impl Fn() -> R) -> (R, Vec<(Level, R)>) {
    let _turn = TURN.lock().unwrap_or_else(|e| e.into_inner());
    let detected = Level::detected();
    simd::set_level(Level::Scalar).unwrap();
    let reference = f();
    let others = simd_levels()
        .into_iter()
        .map(|l| {
            simd::set_level(l).unwrap();
            (l, f())
        })
        .collect();
    simd::set_level(detected).unwrap();
    (reference, others)
}

/// `0` for `f64`, `ulps` for `f32`: kernels bit for bit the scalar method in `f64`, whose `f32`
/// form sums norms in `f32` where the scalar one sums in `f64`.
fn f32_only<T: Real>(ulps: f64) -> f64 {
    if T::epsilon() < T::lit(1e-10) { 0.0 } else { ulps }
}

/// Lengths that exercise empty, partial lane groups, full blocks and the rayon split.
/// (Below `SIMD_FROM` = 16 elements every level runs the scalar method.)
const LENGTHS: [usize; 11] = [0, 1, 9, 16, 17, 23, 31, 33, 63, 65, 40_000];

fn random_quats<T: Real>(n: usize, seed: u64) -> Vec<[T; 4]> {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
    (0..n).map(|_| Rotation::<T>::random(&mut rng).to_array()).collect()
}

fn random_vecs<T: Real>(n: usize, seed: u64, scale: f64) -> Vec<[T; 3]> {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
    (0..n).map(|_| core::array::from_fn(|_| T::lit(scale * (rng.random::<f64>() * 2.0 - 1.0)))).collect()
}

/// `| ‖q‖ − 1 |` in ulps of `T`.
fn unit_error<T: Real>(q: [T; 4]) -> f64 {
    ((Quaternion::from_array(q).norm() - T::one()).abs() / T::epsilon()).as_f64()
}

/// The largest componentwise difference, in ulps of `T` relative to `scale`.
fn ulps<T: Real, const N: usize>(a: [T; N], b: [T; N], scale: T) -> f64 {
    a.iter().zip(&b).map(|(x, y)| ((*x - *y).abs() / (scale * T::epsilon())).as_f64()).fold(0.0, f64::max)
}

/// Runs `kernel` into a fresh Vec of `n` elements (the Append path) and into a buffer.
/// The kernel's result through each kind of output — a new `Vec` ([`batch::Append`]), an
/// initialised buffer (`&mut [O]`) and uninitialised capacity ([`batch::Uninit`]) — checked
/// to agree (values and errors) and returned.
fn outputs_agree<O: Copy + Default + Send + PartialEq + std::fmt::Debug>(
    n: usize,
    kernel: impl Fn(batch::Append<'_, O>) -> Result<(), Error>,
    kernel_slice: impl Fn(&mut [O]) -> Result<(), Error>,
    kernel_uninit: impl Fn(batch::Uninit<'_, O>) -> Result<(), Error>,
) -> Result<Vec<O>, Error> {
    let mut fresh = Vec::new();
    let r = kernel(batch::Append::new(&mut fresh, n));
    let mut buf = vec![O::default(); n];
    let r2 = kernel_slice(&mut buf);
    assert_eq!(r, r2, "Append and slice outputs report the same");
    let mut spare: Vec<O> = Vec::with_capacity(n);
    let mut filled = false;
    let r3 = kernel_uninit(batch::Uninit::new(&mut spare.spare_capacity_mut()[..n], &mut filled));
    assert_eq!(r, r3, "Append and Uninit outputs report the same");
    r?;
    assert!(filled, "an Uninit output that returned Ok wrote every slot");
    // SAFETY: `filled`: the Uninit output wrote all `n` slots of the capacity
    unsafe { spare.set_len(n) };
    assert_eq!(fresh, buf, "Append and slice outputs agree");
    assert_eq!(fresh, spare, "Append and Uninit outputs agree");
    Ok(fresh)
}

/// [`outputs_agree`] of one kernel expression `|o| kernel(…, o)`, written once.
macro_rules! every_output {
    ($n:expr, |$o:ident| $kernel:expr) => {
        outputs_agree($n, |$o| $kernel, |$o| $kernel, |$o| $kernel)
    };
}

fn check_quats<T: Real>(what: &str, got: &[[T; 4]], want: &[[T; 4]], bound_ulps: f64, unit: bool) {
    assert_eq!(got.len(), want.len());
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        let d = ulps(*g, *w, T::one());
        assert!(d <= bound_ulps, "{what}: element {i}: {g:?} vs scalar {w:?} ({d} ulp > {bound_ulps})");
        if unit {
            assert!(unit_error(*g) <= 2.0, "{what}: element {i} not unit: {g:?} ({} ulp)", unit_error(*g));
        }
    }
}

fn compose_case<T: Real>() {
    for n in LENGTHS {
        let (a, b) = (random_quats::<T>(n, 1), random_quats::<T>(n, 2));
        let run = || every_output!(n, |o| batch::compose(&a, &b, o)).unwrap();
        let (reference, others) = at_each_level(run);
        for (l, got) in others {
            check_quats::<T>(&format!("compose {l:?} n={n}"), &got, &reference, 0.0, true);
        }
        // broadcasting either side
        if n > 0 {
            let one = [a[0]];
            let (r1, o1) = at_each_level(|| every_output!(n, |o| batch::compose(&one, &b, o)).unwrap());
            let (r2, o2) = at_each_level(|| every_output!(n, |o| batch::compose(&b, &one, o)).unwrap());
            for (l, got) in o1 {
                check_quats::<T>(&format!("compose broadcast left {l:?}"), &got, &r1, 0.0, true);
            }
            for (l, got) in o2 {
                check_quats::<T>(&format!("compose broadcast right {l:?}"), &got, &r2, 0.0, true);
            }
        }
    }
    // length errors are the same
    let (a, b) = (random_quats::<T>(3, 1), random_quats::<T>(2, 2));
    let (r, others) = at_each_level(|| batch::compose(&a, &b, &mut vec![[T::zero(); 4]; 3]));
    assert!(matches!(r, Err(Error::LengthMismatch { .. })));
    for (_, e) in others {
        assert_eq!(e, r);
    }
}

#[test]
fn compose_agrees_with_the_scalar_product() {
    compose_case::<f64>();
    compose_case::<f32>();
}

#[test]
fn chains_of_compositions_stay_unit() {
    // a = a b a fifty times: each product's rounding would double without renormalisation
    let (_, others) = at_each_level(|| {
        let mut a = vec![Rotation::<f64>::from_rotvec([0.3, -1.2, 2.0]).unwrap().to_array(); 19];
        let b = vec![Rotation::<f64>::from_rotvec([1.0, 0.5, -0.7]).unwrap().to_array(); 19];
        for _ in 0..51 {
            let mut ab = vec![[0.0; 4]; 19];
            batch::compose(&a, &b, &mut ab).unwrap();
            batch::compose(&ab.clone(), &a.clone(), &mut a).unwrap();
        }
        a
    });
    for (l, a) in others {
        for q in a {
            assert!(unit_error(q) <= 2.0, "{l:?}: {q:?}");
        }
    }
}

fn unary_quat_case<T: Real>(
    what: &str,
    bound: f64,
    unit: bool,
    k: impl Fn(&[[T; 4]], batch::Append<'_, [T; 4]>) -> Result<(), Error>,
    ks: impl Fn(&[[T; 4]], &mut [[T; 4]]) -> Result<(), Error>,
    ku: impl Fn(&[[T; 4]], batch::Uninit<'_, [T; 4]>) -> Result<(), Error>,
) {
    for n in LENGTHS {
        let a = random_quats::<T>(n, 3);
        let (reference, others) = at_each_level(|| outputs_agree(n, |o| k(&a, o), |o| ks(&a, o), |o| ku(&a, o)).unwrap());
        for (l, got) in others {
            check_quats::<T>(&format!("{what} {l:?} n={n}"), &got, &reference, bound, unit);
        }
    }
}

#[test]
fn inverse_renormalize_agree() {
    unary_quat_case::<f64>("inverse", 0.0, true, |a, o| batch::inverse(a, o), |a, o| batch::inverse(a, o), |a, o| batch::inverse(a, o));
    unary_quat_case::<f32>("inverse", 0.0, true, |a, o| batch::inverse(a, o), |a, o| batch::inverse(a, o), |a, o| batch::inverse(a, o));
    unary_quat_case::<f64>("renormalize", 0.0, true, |a, o| batch::renormalize(a, o), |a, o| batch::renormalize(a, o), |a, o| batch::renormalize(a, o));
    unary_quat_case::<f32>("renormalize", 2.0, true, |a, o| batch::renormalize(a, o), |a, o| batch::renormalize(a, o), |a, o| batch::renormalize(a, o));
}

/// Raw quaternions with the hard cases mixed in: huge, tiny, subnormal, zero, NaN, ∞.
fn raw_quats<T: Real>(n: usize, specials: &[[T; 4]]) -> Vec<[T; 4]> {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(11);
    let mut q: Vec<[T; 4]> = (0..n).map(|_| core::array::from_fn(|_| T::lit(rng.random::<f64>() * 4.0 - 2.0))).collect();
    for (k, s) in specials.iter().enumerate() {
        if n > 0 {
            q[(k * 7 + 3) % n] = *s;
        }
    }
    q
}

fn normalize_case<T: Real>() {
    let f32_only = f32_only::<T>;
    let big = T::max_value();
    let tiny = T::min_positive_value();
    let sub = tiny * T::epsilon();
    let finite_specials = [[big; 4], [big, T::zero(), T::zero(), T::zero()], [tiny; 4], [sub; 4], [sub, T::zero(), sub, T::zero()], [T::lit(1e-20); 4]];
    for n in LENGTHS {
        let q = raw_quats::<T>(n, &finite_specials);
        let (reference, others) = at_each_level(|| every_output!(n, |o| batch::normalize(&q, o)).unwrap());
        for (l, got) in others {
            check_quats::<T>(&format!("normalize {l:?} n={n}"), &got, &reference, f32_only(1.0), true);
        }
    }
    // errors: the first bad element, the scalar method's error
    for bad in [[T::zero(); 4], [T::nan(), T::one(), T::zero(), T::zero()], [T::infinity(); 4]] {
        for n in [1, 20, 40_000] {
            let mut q = raw_quats::<T>(n, &[]);
            q[n / 2] = bad;
            if n > 2 {
                q[n - 1] = [T::zero(); 4];
            }
            let (r, others) = at_each_level(|| every_output!(n, |o| batch::normalize(&q, o)));
            let e = r.unwrap_err();
            assert_eq!(e.index(), Some(n / 2));
            for (l, got) in others {
                assert_eq!(got.unwrap_err(), e, "{l:?}");
            }
        }
    }
}

/// `normalize_scalar_last` is `normalize` of the reordered input, bit for bit, at every level
/// and length (lanes and remainders), extreme lanes and errors included.
fn normalize_scalar_last_case<T: Real>() {
    let big = T::max_value();
    let specials = [[big; 4], [T::min_positive_value(); 4], [T::zero(), T::zero(), T::zero(), T::lit(3.0)]];
    let last = |q: &[[T; 4]]| q.iter().map(|&[w, x, y, z]| [x, y, z, w]).collect::<Vec<_>>();
    for n in LENGTHS {
        let q = raw_quats::<T>(n, &specials);
        let xyzw = last(&q);
        for (l, (got, want)) in all_levels(|| {
            let got = every_output!(n, |o| batch::normalize_scalar_last(&xyzw, o)).unwrap();
            (got, every_output!(n, |o| batch::normalize(&q, o)).unwrap())
        }) {
            assert_eq!(got, want, "{l:?} n={n}");
        }
    }
    let mut q = raw_quats::<T>(40_000, &[]);
    q[123] = [T::nan(), T::one(), T::zero(), T::zero()];
    let xyzw = last(&q);
    for (l, got) in all_levels(|| every_output!(q.len(), |o| batch::normalize_scalar_last(&xyzw, o))) {
        assert_eq!(got.unwrap_err().index(), Some(123), "{l:?}");
    }
}

#[test]
fn normalize_scalar_last_is_normalize_of_the_reordered_input() {
    normalize_scalar_last_case::<f64>();
    normalize_scalar_last_case::<f32>();
}

#[test]
fn normalize_agrees_and_falls_back_for_extreme_lanes() {
    normalize_case::<f64>();
    normalize_case::<f32>();
}

fn apply_case<T: Real>() {
    for n in LENGTHS {
        let q = random_quats::<T>(n, 4);
        for scale in [1.0, 1e-30, 1e30] {
            let p = random_vecs::<T>(n, 5, scale);
            for inverse in [false, true] {
                let (reference, others) = at_each_level(|| {
                    every_output!(n, |o| if inverse { batch::apply_inverse(&q, &p, o) } else { batch::apply(&q, &p, o) }).unwrap()
                });
                for (l, got) in others {
                    for i in 0..n {
                        let s = T::norm_of(&p[i]);
                        let d = ulps(got[i], reference[i], s);
                        assert!(d == 0.0, "apply {l:?} inverse={inverse} n={n} scale {scale}: element {i}: {:?} vs {:?} ({d} ulp of |p|)", got[i], reference[i]);
                    }
                }
            }
        }
    }
    // the largest vectors: finite results where they exist, the same overflow error where not
    let big = T::max_value();
    let q = random_quats::<T>(19, 6);
    let mut p = random_vecs::<T>(19, 7, 1.0);
    p[2] = [big; 3];
    let (r, others) = at_each_level(|| every_output!(19, |o| batch::apply(&q, &p, o)));
    for (l, got) in others {
        assert_eq!(got.is_ok(), r.is_ok(), "{l:?}");
        match (&got, &r) {
            (Ok(g), Ok(w)) => assert!(g.iter().flatten().all(|c| c.is_finite()) && g.len() == w.len()),
            (Err(g), Err(w)) => assert_eq!(g, w),
            _ => unreachable!(),
        }
    }
    let q = [Rotation::<T>::from_rotvec([T::lit(0.7), T::zero(), T::zero()]).unwrap().to_array()];
    let mut p = random_vecs::<T>(17, 8, 1.0);
    p[11] = [big, big, T::zero()]; // rotated about x, (big, big·cos, big·sin): finite; about z it would not be
    let q2 = [Rotation::<T>::from_rotvec([T::zero(), T::zero(), T::lit(0.7)]).unwrap().to_array()];
    for q in [q, q2] {
        let (r, others) = at_each_level(|| every_output!(17, |o| batch::apply(&q, &p, o)));
        for (l, got) in others {
            assert_eq!(got.as_ref().err(), r.as_ref().err(), "{l:?}");
        }
    }
}

#[test]
fn apply_agrees_and_reports_the_same_overflow() {
    apply_case::<f64>();
    apply_case::<f32>();
}

fn to_matrix_case<T: Real>() {
    for n in LENGTHS {
        let q = random_quats::<T>(n, 9);
        let (reference, others) = at_each_level(|| every_output!(n, |o| batch::to_matrix(&q, o)).unwrap());
        for (l, got) in others {
            for i in 0..n {
                let (g, w) = (got[i].as_flattened(), reference[i].as_flattened());
                let d = g.iter().zip(w).map(|(a, b)| ((*a - *b).abs() / T::epsilon()).as_f64()).fold(0.0, f64::max);
                assert!(d == 0.0, "to_matrix {l:?} n={n} element {i}: {d} ulp");
            }
        }
    }
}

#[test]
fn to_matrix_agrees() {
    to_matrix_case::<f64>();
    to_matrix_case::<f32>();
}

#[test]
fn quaternion_to_matrix_vectors_within_4_ulp_at_every_level() {
    let cases = section("quat_to_matrix");
    let q: Vec<[f64; 4]> = cases.iter().map(|c| rot(quat(&c["q"])).to_array()).collect();
    let (reference, others) = at_each_level(|| {
        let mut m = vec![[[0.0; 3]; 3]; q.len()];
        batch::to_matrix(&q, &mut m).unwrap();
        m
    });
    for (l, m) in others.into_iter().chain([(Level::Scalar, reference)]) {
        let mut worst = Worst::new("quaternion -> matrix, batch (max entry error)", "abs");
        for (i, c) in cases.iter().enumerate() {
            let flat: [f64; 9] = core::array::from_fn(|k| m[i][k / 3][k % 3]);
            let d = diff(flat, arr::<9>(&c["m"]), arr::<9>(&c["m_lo"]));
            worst.see(d.iter().fold(0.0f64, |a, x| a.max(x.abs())), || format!("{l:?} case {i}"));
        }
        worst.check(4.0 * ULP);
    }
}

/// The batch kernel `k` over the section's inputs at every level (scalar included).
fn all_levels<R: Clone>(f: impl Fn() -> R) -> Vec<(Level, R)> {
    let (reference, others) = at_each_level(f);
    others.into_iter().chain([(Level::Scalar, reference)]).collect()
}

#[test]
fn rotation_vector_exp_and_log_vectors_within_2_ulp_at_every_level() {
    let exp_cases = section("rotvec_exp");
    let v: Vec<[f64; 3]> = exp_cases.iter().map(|c| arr::<3>(&c["v"])).collect();
    for (l, q) in all_levels(|| {
        let mut q = vec![[0.0; 4]; v.len()];
        batch::from_rotvec(&v, &mut q).unwrap();
        q
    }) {
        let mut exp = Worst::new("rotvec exp, batch: |q - q_ref|", "ulp");
        let mut exp_v = Worst::new("rotvec exp, batch: vector part, relative", "ulp");
        for (i, c) in exp_cases.iter().enumerate() {
            let (hi, lo) = (arr::<4>(&c["q"]), arr::<4>(&c["q_lo"]));
            exp.see(rel_error(q[i], hi, lo) / ULP, || format!("{l:?} case {i}"));
            let e = rel_error([q[i][1], q[i][2], q[i][3]], [hi[1], hi[2], hi[3]], [lo[1], lo[2], lo[3]]);
            exp_v.see(e / ULP, || format!("{l:?} case {i}"));
            assert!(unit_error(q[i]) <= 2.0, "{l:?} case {i} not unit");
        }
        exp.check(2.0);
        exp_v.check(2.0);
    }
    let log_cases = section("rotvec_log");
    let q: Vec<[f64; 4]> = log_cases.iter().map(|c| rot(quat(&c["q"])).to_array()).collect();
    for (l, v) in all_levels(|| {
        let mut v = vec![[0.0; 3]; q.len()];
        batch::to_rotvec(&q, &mut v).unwrap();
        v
    }) {
        let mut log = Worst::new("rotvec log, batch: |v - v_ref| / |v_ref|", "ulp");
        for (i, c) in log_cases.iter().enumerate() {
            let (hi, lo) = (arr::<3>(&c["v"]), arr::<3>(&c["v_lo"]));
            log.see(rel_error(v[i], hi, lo) / ULP, || format!("{l:?} case {i}"));
        }
        log.check(2.0);
    }
}

#[test]
fn angle_vectors_within_bounds_at_every_level() {
    let cases = section("angle_between");
    let tiny = subset("angle_between", "about_1e-8");
    let q0: Vec<[f64; 4]> = cases.iter().map(|c| rot(quat(&c["q0"])).to_array()).collect();
    let q1: Vec<[f64; 4]> = cases.iter().map(|c| rot(quat(&c["q1"])).to_array()).collect();
    for (l, got) in all_levels(|| {
        let mut a = vec![0.0; q0.len()];
        batch::angle_between(&q0, &q1, &mut a).unwrap();
        a
    }) {
        let mut rel = Worst::new("angle between ~1e-8 rad, batch, relative", "rel");
        let mut abs = Worst::new("angle between rotations, batch", "rad");
        for (i, c) in cases.iter().enumerate() {
            let (hi, lo) = (f(&c["angle"]), f(&c["angle_lo"]));
            let e = ((got[i] - hi) - lo).abs();
            abs.see(e, || format!("{l:?} case {i}"));
            if tiny.contains(&i) {
                rel.see(e / hi, || format!("{l:?} case {i}"));
            }
        }
        rel.check(1e-14);
        abs.check(1e-15);
    }
}

fn angles_case<T: Real>() {
    for n in LENGTHS {
        let (a, b) = (random_quats::<T>(n, 21), random_quats::<T>(n, 22));
        let mut near = a.clone();
        for (k, q) in near.iter_mut().enumerate() {
            if k % 3 == 0 {
                *q = a[k]; // equal: zero distance
            } else {
                q[1] = q[1] + T::lit(1e-7) * q[0];
                *q = Quaternion::from_array(*q).normalize().unwrap().to_array();
            }
        }
        let run = || {
            let mut out = [vec![T::zero(); n], vec![T::zero(); n], vec![T::zero(); n], vec![T::zero(); n]];
            batch::angle(&a, &mut out[0]).unwrap();
            batch::angle_between(&a, &b, &mut out[1]).unwrap();
            batch::angle_between(&a, &near, &mut out[2]).unwrap();
            batch::chordal_distance(&a, &near, &mut out[3]).unwrap();
            out
        };
        let (reference, others) = at_each_level(run);
        for (l, got) in others {
            for (k, what) in ["angle", "angle_between", "angle_between (near)", "chordal (near)"].iter().enumerate() {
                for i in 0..n {
                    let (g, w) = (got[k][i], reference[k][i]);
                    // radians: 4 ε absolute, or 4 ulp relative for small angles
                    let tol = T::lit(4.0) * T::epsilon() * w.abs().max(T::epsilon());
                    assert!((g - w).abs() <= tol.max(T::lit(4.0) * T::epsilon() * T::epsilon()), "{what} {l:?} n={n} element {i}: {g:?} vs {w:?}");
                }
            }
        }
    }
}

#[test]
fn angles_agree_with_the_scalar_methods() {
    angles_case::<f64>();
    angles_case::<f32>();
}

/// How far a kernel built on the vectorised `sin`/`cos`/`atan2` may be from the scalar
/// method (both are a few ulp from the truth; the mpmath tests bound the truth itself).
fn trig_ulps<T: Real>() -> f64 {
    if T::epsilon() < T::lit(1e-10) { 3.0 } else { 6.0 }
}

fn rotvec_case<T: Real>() {
    for n in LENGTHS {
        for scale in [1.0, 1e-3, 10.0, 1e-30] {
            let v = random_vecs::<T>(n, 23, scale);
            let (reference, others) = at_each_level(|| every_output!(n, |o| batch::from_rotvec(&v, o)).unwrap());
            for (l, got) in others {
                for i in 0..n {
                    // the map's own condition: an ulp of θ moves q by θ/2 ulp
                    let bound = trig_ulps::<T>() * (T::norm_of(&v[i]) * T::lit(0.5)).max(T::one()).as_f64();
                    check_quats::<T>(&format!("from_rotvec {l:?} n={n} scale {scale} element {i}"), &got[i..=i], &reference[i..=i], bound, true);
                }
            }
            let q = random_quats::<T>(n, 24);
            let (reference, others) = at_each_level(|| every_output!(n, |o| batch::to_rotvec(&q, o)).unwrap());
            for (l, got) in others {
                for i in 0..n {
                    let d = ulps(got[i], reference[i], T::norm_of(&reference[i]).max(T::min_positive_value()));
                    assert!(d <= trig_ulps::<T>(), "to_rotvec {l:?} n={n} element {i}: {:?} vs {:?}", got[i], reference[i]);
                }
            }
        }
    }
    // the lanes the vector formula cannot take: zero, huge, tiny, beyond the reduction, NaN
    let big = T::max_value();
    let specials = [[T::zero(); 3], [big, T::zero(), T::zero()], [big; 3], [T::min_positive_value(); 3], [T::lit(1e7), T::one(), T::zero()], [T::lit(3e4), T::zero(), T::zero()]];
    let mut v = random_vecs::<T>(19, 25, 2.0);
    for (k, s) in specials.iter().enumerate() {
        v[k * 3] = *s;
    }
    let (reference, others) = at_each_level(|| every_output!(19, |o| batch::from_rotvec(&v, o)).unwrap());
    for (l, got) in others {
        check_quats::<T>(&format!("from_rotvec specials {l:?}"), &got, &reference, trig_ulps::<T>(), true);
    }
    v[7] = [T::nan(), T::zero(), T::zero()];
    let (r, others) = at_each_level(|| every_output!(19, |o| batch::from_rotvec(&v, o)));
    assert_eq!(r.as_ref().unwrap_err().index(), Some(7));
    for (l, got) in others {
        assert_eq!(got.unwrap_err(), *r.as_ref().unwrap_err(), "{l:?}");
    }
}

#[test]
fn rotation_vectors_agree_with_the_scalar_methods() {
    rotvec_case::<f64>();
    rotvec_case::<f32>();
}

#[test]
fn slerp_vectors_within_1e15_rad_at_every_level() {
    let cases = section("slerp");
    let q0: Vec<[f64; 4]> = cases.iter().map(|c| rot(quat(&c["q0"])).to_array()).collect();
    let q1: Vec<[f64; 4]> = cases.iter().map(|c| rot(quat(&c["q1"])).to_array()).collect();
    let h: Vec<f64> = cases.iter().map(|c| f(&c["h"])).collect();
    for (l, s) in all_levels(|| {
        let mut s = vec![[0.0; 4]; h.len()];
        batch::slerp(&q0, &q1, &h, &mut s).unwrap();
        s
    }) {
        let mut worst = Worst::new("slerp, batch", "rad");
        let mut norm = Worst::new("slerp, batch: | |q| - 1 |", "ulp");
        for (i, c) in cases.iter().enumerate() {
            let (hi, lo) = (arr::<4>(&c["q"]), arr::<4>(&c["q_lo"]));
            worst.see(rotation_error(s[i], hi, lo), || format!("{l:?} case {i}"));
            norm.see(unit_error(s[i]), || format!("{l:?} case {i}"));
        }
        worst.check(1e-15);
        norm.check(2.0);
    }
}

fn slerp_case<T: Real>() {
    for n in LENGTHS {
        let (a, mut b) = (random_quats::<T>(n, 31), random_quats::<T>(n, 32));
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(33);
        let specials = [0.0, 1.0, 0.5, -4.5, 5.5, -4.0, 5.0, 1e-9, 1.0 - 1e-9];
        let h: Vec<T> = (0..n).map(|i| T::lit(if i % 4 == 0 { specials[i / 4 % specials.len()] } else { rng.random::<f64>() * 1.6 - 0.3 })).collect();
        for i in 0..n {
            match i % 5 {
                0 => b[i] = a[i],                   // equal
                1 => b[i] = a[i].map(|c| -c),       // the same rotation, other sign
                2 => b[i][0] = b[i][0] + T::lit(1e-9), // not quite unit, nearly
                _ => {}
            }
        }
        let (reference, others) = at_each_level(|| every_output!(n, |o| batch::slerp(&a, &b, &h, o)).unwrap());
        for (l, got) in others {
            for i in 0..n {
                // radians between the two results, scaled by how far h reaches; plus what the two
                // paths' arctangents of Ω/2 ≤ π/4 may differ by (2.5 ulp in the lanes, 0.5 in
                // libm: 3 ulp = 1.5 ε, so 3ε in Ω), which the midpoint form m cos φ + t sin φ moves
                // by |h − ½| in φ = (h − ½)Ω, twice that in the rotation angle
                let e = Rotation::from_quaternion_unchecked(Quaternion::from_array(got[i])).angle_to(Rotation::from_quaternion_unchecked(Quaternion::from_array(reference[i])));
                let eps = T::epsilon();
                let bound = T::lit(trig_ulps::<T>()) * eps * (T::one() + T::lit(2.0) * h[i].abs()) + T::lit(6.0) * eps * (h[i] - T::lit(0.5)).abs();
                assert!(e <= bound, "slerp {l:?} n={n} element {i} h={:?}: {:?} vs {:?} ({e:?} rad)", h[i], got[i], reference[i]);
                // (h = 1 returns the caller's q1 as given, unit or not)
                assert!(i % 5 == 2 || unit_error(got[i]) <= 2.0, "slerp {l:?} element {i} not unit");
            }
        }
    }
}

#[test]
fn slerp_agrees_with_the_scalar_method() {
    slerp_case::<f64>();
    slerp_case::<f32>();
}

fn random_case<T: Real>() {
    for n in LENGTHS {
        let (reference, others) = at_each_level(|| every_output!(n, |o| batch::random(o, 5)).unwrap());
        assert!(reference.iter().all(|q| unit_error(*q) <= 2.0), "random, scalar level, n={n}: not unit");
        for (l, got) in others {
            // the vector sin/cos against libm's: a few ulp, unit to 2 ulp
            check_quats::<T>(&format!("random {l:?} n={n}"), &got, &reference, trig_ulps::<T>(), true);
        }
    }
}

#[test]
fn random_agrees_with_the_scalar_method() {
    random_case::<f64>();
    random_case::<f32>();
}

// ---------------------------------------------------------------- rigid motions

fn random_transforms<T: Real>(n: usize, seed: u64, translation_scale: f64) -> Vec<[T; 7]> {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
    (0..n).map(|_| RigidTransform::<T>::random(&mut rng, T::lit(translation_scale)).to_array()).collect()
}

/// The rotation part of a transform is unit to 2 ulp.
fn assert_unit_rotation<T: Real>(what: &str, x: &[T; 7]) {
    let q = [x[0], x[1], x[2], x[3]];
    assert!(unit_error(q) <= 2.0, "{what}: rotation not unit: {x:?} ({} ulp)", unit_error(q));
}

/// `kernel(a, b)` at each level, for `a` and `b` whole, and either one broadcast: every SIMD
/// result equal to the scalar one (bit for bit), and its rotation unit where `unit`.
fn algebraic_agrees<A: Copy + Sync, B: Copy + Sync, O: Copy + Default + Send + PartialEq + std::fmt::Debug>(
    what: &str,
    a: &[A],
    b: &[B],
    kernel: impl Fn(&[A], &[B], &mut [O]) -> Result<(), Error>,
    kernel_append: impl Fn(&[A], &[B], batch::Append<'_, O>) -> Result<(), Error>,
    kernel_uninit: impl Fn(&[A], &[B], batch::Uninit<'_, O>) -> Result<(), Error>,
    unit: impl Fn(&str, &O),
) {
    let n = a.len().max(b.len());
    let mut cases: Vec<(&[A], &[B])> = vec![(a, b)];
    if n > 0 {
        cases.push((&a[..1], b));
        cases.push((a, &b[..1]));
    }
    for (k, (x, y)) in cases.into_iter().enumerate() {
        let (reference, others) = at_each_level(|| outputs_agree(n, |o| kernel_append(x, y, o), |o| kernel(x, y, o), |o| kernel_uninit(x, y, o)));
        for (l, got) in others {
            assert_eq!(got, reference, "{what} {l:?} n={n} case {k}");
            for g in got.iter().flatten() {
                unit(what, g);
            }
        }
    }
}

/// [`algebraic_agrees`] of one kernel path, through every kind of output.
macro_rules! algebra {
    ($what:expr, $a:expr, $b:expr, $k:path, $unit:expr) => {
        algebraic_agrees($what, $a, $b, |x, y, o| $k(x, y, o), |x, y, o| $k(x, y, o), |x, y, o| $k(x, y, o), $unit)
    };
}

fn rigid_algebra_case<T: Real>() {
    for n in LENGTHS {
        for scale in [1.0, 1e-30, 1e30] {
            let (a, b) = (random_transforms::<T>(n, 31, scale), random_transforms::<T>(n, 32, scale));
            let (q, p) = (random_quats::<T>(n, 33), random_vecs::<T>(n, 34, scale));
            let u = |w: &str, x: &[T; 7]| assert_unit_rotation(w, x);
            let none = |_: &str, _: &[T; 3]| {};
            algebra!("rigid compose", &a, &b, batch::rigid::compose, u);
            algebra!("rotation * transform", &q, &b, batch::rigid::compose_rotation_transform, u);
            algebra!("transform * rotation", &a, &q, batch::rigid::compose_transform_rotation, u);
            algebra!("rigid apply", &a, &p, batch::rigid::apply, none);
            algebra!("rigid apply_inverse", &a, &p, batch::rigid::apply_inverse, none);
            let (reference, others) = at_each_level(|| every_output!(n, |o| batch::rigid::inverse(&a, o)));
            for (l, got) in others {
                assert_eq!(got, reference, "rigid inverse {l:?} n={n}");
            }
        }
    }
}

#[test]
fn rigid_products_apply_and_inverse_are_the_scalar_methods_bit_for_bit() {
    rigid_algebra_case::<f64>();
    rigid_algebra_case::<f32>();
}

/// Overflowing and non-finite elements among ordinary ones: the same results where finite
/// and the same error at the same index at every level.
fn rigid_overflow_case<T: Real>() {
    let big = T::max_value();
    let n = 37;
    let mut a = random_transforms::<T>(n, 41, 1.0);
    let b = random_transforms::<T>(n, 42, 1.0);
    let mut p = random_vecs::<T>(n, 43, 1.0);
    type Outcome<T> = Result<Vec<[T; 7]>, Error>;
    let same = |what: &str, r: &Outcome<T>, others: Vec<(Level, Outcome<T>)>| {
        for (l, got) in others {
            assert_eq!(&got, r, "{what} {l:?}");
        }
    };
    // a translation at the largest float: its product with a half-turn-free rotation overflows
    a[21][4] = big;
    a[21][5] = big;
    a[30][6] = T::infinity(); // non-finite input: no error, a non-finite result
    let (r, others) = at_each_level(|| every_output!(n, |o| batch::rigid::compose(&b, &a, o)));
    assert_eq!(r.as_ref().unwrap_err().index(), Some(21), "{r:?}");
    same("compose overflow", &r, others);
    let (r, others) = at_each_level(|| every_output!(n, |o| batch::rigid::inverse(&a, o)));
    same("inverse overflow", &r, others);
    p[5] = [-big, -big, T::zero()];
    a[5] = [T::one(), T::zero(), T::zero(), T::zero(), big, big, T::zero()]; // p − t overflows: the halved form
    for inverse in [false, true] {
        let (r, others) = at_each_level(|| every_output!(n, |o| if inverse { batch::rigid::apply_inverse(&a, &p, o) } else { batch::rigid::apply(&a, &p, o) }));
        for (l, got) in others {
            assert_eq!(got, r, "apply inverse={inverse} {l:?}");
        }
    }
}

#[test]
fn rigid_overflows_are_the_scalar_errors() {
    rigid_overflow_case::<f64>();
    rigid_overflow_case::<f32>();
}

/// Exponential coordinates with angles from 0 to beyond 2π and translations of every scale,
/// plus the lanes the vector formula does not take.
fn exp_coords_inputs<T: Real>(n: usize, seed: u64) -> Vec<[T; 6]> {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
    (0..n)
        .map(|i| {
            let angle_scale = [1e-9, 0.1, 1.0, 3.0, 7.0][i % 5];
            let t_scale = [1.0, 1e-20, 1e20][i % 3];
            core::array::from_fn(|k| T::lit((rng.random::<f64>() * 2.0 - 1.0) * if k < 3 { angle_scale } else { t_scale }))
        })
        .collect()
}

/// `(ulps of the rotation, ulps of the translation relative to `scale`)` between two transforms.
fn transform_ulps<T: Real>(a: [T; 7], b: [T; 7], scale: T) -> (f64, f64) {
    let (qa, qb) = ([a[0], a[1], a[2], a[3]], [b[0], b[1], b[2], b[3]]);
    let (ta, tb) = ([a[4], a[5], a[6]], [b[4], b[5], b[6]]);
    (ulps(qa, qb, T::one()), ulps(ta, tb, scale.max(T::min_positive_value())))
}

fn exp_log_case<T: Real>() {
    let big = T::max_value();
    let mut worst = [0.0f64; 4];
    for n in LENGTHS {
        let mut xi = exp_coords_inputs::<T>(n, 51 + n as u64);
        if n > 40 {
            let specials = [[T::zero(); 6], [T::lit(1e6), T::zero(), T::zero(), T::one(), T::zero(), T::zero()], [T::min_positive_value(), T::zero(), T::zero(), big, T::zero(), T::zero()], [T::one(), T::zero(), T::zero(), big * T::lit(0.25), big * T::lit(0.25), T::zero()]];
            for (k, s) in specials.iter().enumerate() {
                xi[k * 7 + 3] = *s;
            }
        }
        let (reference, others) = at_each_level(|| every_output!(n, |o| batch::rigid::from_exp_coords(&xi, o)).unwrap());
        for (l, got) in &others {
            for i in 0..n {
                let theta = T::norm_of(&xi[i][..3]).as_f64();
                // an ulp of θ moves q by θ/2 ulp and J v by about θ ulp of |v| (near θ = 2π,
                // |J v| is much smaller than |v|: the error is measured against |v|)
                let (dq, dt) = transform_ulps(got[i], reference[i], T::norm_of(&xi[i][3..]));
                let (bq, bt) = (trig_ulps::<T>() * (theta * 0.5).max(1.0), 2.0 * trig_ulps::<T>() * theta.max(1.0));
                assert!(dq <= bq && dt <= bt, "from_exp_coords {l:?} n={n} element {i}: {:?} vs {:?} ({dq} ulp, {dt} ulp)", got[i], reference[i]);
                assert_unit_rotation("from_exp_coords", &got[i]);
                worst[0] = worst[0].max(dq / (theta * 0.5).max(1.0));
                worst[1] = worst[1].max(dt / theta.max(1.0));
            }
        }
        let t = reference;
        let (reference, others) = at_each_level(|| every_output!(n, |o| batch::rigid::as_exp_coords(&t, o)).unwrap());
        for (l, got) in &others {
            for i in 0..n {
                let (g, w) = (got[i], reference[i]);
                let (gw, ww) = ([g[0], g[1], g[2]], [w[0], w[1], w[2]]);
                let (gv, wv) = ([g[3], g[4], g[5]], [w[3], w[4], w[5]]);
                let dw = ulps(gw, ww, T::norm_of(&ww).max(T::min_positive_value()));
                let theta = T::norm_of(&ww).as_f64();
                let dv = ulps(gv, wv, T::norm_of(&wv).max(T::min_positive_value()));
                // near θ = π, J⁻¹'s coefficient amplifies the angle's error by about 1/(π − θ)
                let bv = 4.0 * trig_ulps::<T>() * (1.0 + theta / (std::f64::consts::PI - theta).max(1e-3));
                assert!(dw <= trig_ulps::<T>() && dv <= bv, "as_exp_coords {l:?} n={n} element {i}: {g:?} vs {w:?} ({dw} ulp, {dv} ulp)");
                worst[2] = worst[2].max(dw);
                worst[3] = worst[3].max(dv / (1.0 + theta / (std::f64::consts::PI - theta).max(1e-3)));
            }
        }
    }
    println!(
        "[accuracy] simd rigid {}: exp q {:.2} ulp/max(1, θ/2), t {:.2} ulp/max(1, θ); log ω {:.2} ulp, v {:.2} ulp/(1 + θ/(π − θ))",
        core::any::type_name::<T>(),
        worst[0],
        worst[1],
        worst[2],
        worst[3]
    );
    // a NaN: the same error at the same index at every level
    let mut xi = exp_coords_inputs::<T>(29, 5);
    xi[19][4] = T::nan();
    let (r, others) = at_each_level(|| every_output!(29, |o| batch::rigid::from_exp_coords(&xi, o)));
    assert_eq!(r.as_ref().unwrap_err().index(), Some(19));
    for (l, got) in others {
        assert_eq!(got.unwrap_err(), *r.as_ref().unwrap_err(), "{l:?}");
    }
}

#[test]
fn exp_coords_agree_with_the_scalar_maps() {
    exp_log_case::<f64>();
    exp_log_case::<f32>();
}

#[test]
fn se3_vectors_within_the_accuracy_bounds_at_every_level() {
    // the bounds of tests/accuracy_se3.rs, through the batch kernels at each level
    let exp = section("se3_exp");
    let xi: Vec<[f64; 6]> = exp.iter().map(|c| arr::<6>(&c["xi"])).collect();
    let log = section("se3_log");
    let ts: Vec<[f64; 7]> = log
        .iter()
        .map(|c| RigidTransform::from_components(arr::<3>(&c["t"]), rot(quat(&c["q"]))).unwrap().to_array())
        .collect();
    for (l, (exps, logs)) in all_levels(|| {
        let mut e = vec![[0.0; 7]; xi.len()];
        batch::rigid::from_exp_coords(&xi, &mut e).unwrap();
        let mut g = vec![[0.0; 6]; ts.len()];
        batch::rigid::as_exp_coords(&ts, &mut g).unwrap();
        (e, g)
    }) {
        let mut rot_err = Worst::new("simd se3 exp: rotation", "rad");
        let mut t_err = Worst::new("simd se3 exp: translation, relative", "rel");
        let mut unit = Worst::new("simd se3 exp: | |q| - 1 |", "ulp");
        for (i, (c, x)) in exp.iter().zip(&exps).enumerate() {
            let at = || format!("{l:?} case {i}");
            rot_err.see(rotation_error([x[0], x[1], x[2], x[3]], arr::<4>(&c["q"]), arr::<4>(&c["q_lo"])), at);
            t_err.see(rel_error([x[4], x[5], x[6]], arr::<3>(&c["t"]), arr::<3>(&c["t_lo"])), at);
            unit.see((Quaternion::from_array([x[0], x[1], x[2], x[3]]).norm() - 1.0).abs() / ULP, at);
        }
        let mut w_err = Worst::new("simd se3 log: omega, relative", "rel");
        let mut v_err = Worst::new("simd se3 log: v, relative", "rel");
        for (i, (c, g)) in log.iter().zip(&logs).enumerate() {
            let at = || format!("{l:?} case {i}");
            let (hi, lo) = (arr::<6>(&c["xi"]), arr::<6>(&c["xi_lo"]));
            w_err.see(rel_error([g[0], g[1], g[2]], [hi[0], hi[1], hi[2]], [lo[0], lo[1], lo[2]]), at);
            v_err.see(rel_error([g[3], g[4], g[5]], [hi[3], hi[4], hi[5]], [lo[3], lo[4], lo[5]]), at);
        }
        rot_err.check(1e-15);
        t_err.check(1e-15);
        unit.check(2.0);
        w_err.check(1e-15);
        v_err.check(1e-15);
    }
}

// ---------------------------------------------------------------- matrix → quaternion

type Mat<T> = [[T; 3]; 3];

fn random_matrices<T: Real>(n: usize, seed: u64) -> Vec<Mat<T>> {
    random_quats::<T>(n, seed).into_iter().map(|q| Rotation::from_quaternion_unchecked(Quaternion::from_array(q)).to_matrix()).collect()
}

fn lit_matrix<T: Real>(m: [[f64; 3]; 3]) -> Mat<T> {
    m.map(|row| row.map(T::lit))
}

/// The matrix of the rotation vector `v` (in `f64`, rounded to `T`).
fn rotvec_matrix<T: Real>(v: [f64; 3]) -> Mat<T> {
    lit_matrix(Rotation::<f64>::from_rotvec(v).unwrap().to_matrix())
}

/// `R diag(1 + δ, 1, 1)`: `‖mᵀm − I‖_F ≈ 2δ + δ²`.
fn stretched<T: Real>(r: Mat<T>, delta: T) -> Mat<T> {
    r.map(|row| [row[0] * (T::one() + delta), row[1], row[2]])
}

/// The hard matrices of matrix → quaternion: each of Shepperd's four cases (trace or
/// `m₀₀`, `m₁₁`, `m₂₂` largest), ties between them, half turns (`w = 0`, the canonical sign's
/// tie-break), near-identity, just inside and outside the orthogonality tolerance (and a
/// sweep across it), reflections, NaN and ∞.
fn hard_matrices<T: Real>() -> Vec<Mat<T>> {
    let mut ms: Vec<Mat<T>> = vec![
        rotvec_matrix([0.3, -0.2, 0.1]),     // trace largest
        rotvec_matrix([2.9, 0.3, -0.2]),     // m00
        rotvec_matrix([0.1, -3.0, 0.4]),     // m11
        rotvec_matrix([-0.2, 0.1, 3.1]),     // m22
        rotvec_matrix([1e-9, 2e-9, -3e-9]),  // near identity
        rotvec_matrix([0.0, 0.0, 1e-300]),   // the identity to rounding
        lit_matrix([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
        lit_matrix([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]),  // 180° about x
        lit_matrix([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]),  // about y
        lit_matrix([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]),  // about z
        lit_matrix([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]),   // about (1, 1, 0): m00 = m11 tie
        lit_matrix([[-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]]), // about (0, 1, −1): sign tie-break
        lit_matrix([[0.0, 0.0, -1.0], [0.0, -1.0, 0.0], [-1.0, 0.0, 0.0]]), // about (1, 0, −1)
        lit_matrix([[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]),   // about (0, 1, 1)
        // half turns whose chosen row starts 0, negative (about (0.6, −0.8, 0): case m11), and
        // 0, 0, negative (about (0, −0.6, 0.8): case m22): the tie-break flips them
        lit_matrix([[-0.28, -0.96, 0.0], [-0.96, 0.28, 0.0], [0.0, 0.0, -1.0]]),
        lit_matrix([[-1.0, 0.0, 0.0], [0.0, -0.28, -0.96], [0.0, -0.96, 0.28]]),
        lit_matrix([[-1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0], [2.0 / 3.0, -1.0 / 3.0, 2.0 / 3.0], [2.0 / 3.0, 2.0 / 3.0, -1.0 / 3.0]]), // 180° about (1, 1, 1): a three-way tie
        rotvec_matrix([0.0, 0.0, std::f64::consts::PI * (1.0 - 1e-12)]),
        rotvec_matrix([std::f64::consts::PI / 2.0, 0.0, 0.0]),
        // reflections
        lit_matrix([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]),
        lit_matrix([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]),
        rotvec_matrix::<T>([0.4, 1.0, -2.0]).map(|row| row.map(|x| -x)),
        // not finite, not orthogonal at all
        lit_matrix([[f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
        lit_matrix([[1.0, 0.0, 0.0], [0.0, 1.0, f64::INFINITY], [0.0, 0.0, 1.0]]),
        lit_matrix([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, f64::NEG_INFINITY, 1.0]]),
        lit_matrix([[0.0; 3]; 3]),
        lit_matrix([[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]]),
        lit_matrix([[1e300, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
    ];
    let tol = T::ORTHOGONALITY_TOLERANCE;
    let r = rotvec_matrix::<T>([0.7, -1.1, 0.4]);
    let eye = lit_matrix::<T>([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    for base in [eye, r] {
        // just inside and just outside (‖mᵀm − I‖ ≈ 2δ)
        for f in [0.4, 0.49, 0.51, 0.6] {
            ms.push(stretched(base, T::lit(f) * tol));
        }
        // a sweep across the tolerance: 1 + δ over consecutive floats around √(1 + tol)
        let edge = (T::one() + tol).sqrt() - T::one();
        for k in -40..=40 {
            ms.push(stretched(base, edge + T::lit(f64::from(k)) * T::epsilon()));
        }
    }
    ms
}

/// Agreement of the lanes with the scalar method, in ulps: `f64` bit for bit, `f32` (norm
/// summed in `f32`, not `f64`) within 2.
fn from_matrix_bound<T: Real>() -> f64 {
    f32_only::<T>(2.0)
}

fn from_matrix_case<T: Real>() -> f64 {
    let mut worst = 0.0f64;
    let bound = from_matrix_bound::<T>();
    for n in LENGTHS {
        let m = random_matrices::<T>(n, 21);
        let (reference, others) = at_each_level(|| every_output!(n, |o| batch::from_matrix(&m, o)).unwrap());
        for i in 0..n {
            assert_eq!(reference[i], Rotation::from_matrix(m[i]).unwrap().to_array(), "the scalar level is the scalar method");
        }
        for (l, got) in others {
            check_quats::<T>(&format!("from_matrix {l:?} n={n}"), &got, &reference, bound, true);
            for (g, w) in got.iter().zip(&reference) {
                worst = worst.max(ulps(*g, *w, T::one()));
            }
        }
    }
    // each hard matrix alone among random rotations, at several lane positions: the same
    // result or the same error as the scalar method
    let hard = hard_matrices::<T>();
    for (h, special) in hard.iter().enumerate() {
        for pos in [0, 5, 16, 32] {
            let mut m = random_matrices::<T>(33, 22 + h as u64);
            m[pos] = *special;
            let (reference, others) = at_each_level(|| every_output!(m.len(), |o| batch::from_matrix(&m, o)));
            match &reference {
                Ok(q) => assert_eq!(q[pos], Rotation::from_matrix(*special).unwrap().to_array()),
                Err(e) => {
                    assert_eq!(e.index(), Some(pos), "hard matrix {h}: {e}");
                    assert_eq!(*e, Rotation::from_matrix(*special).unwrap_err().at(pos));
                }
            }
            for (l, got) in others {
                match (&got, &reference) {
                    (Ok(g), Ok(w)) => {
                        check_quats::<T>(&format!("from_matrix {l:?} hard matrix {h} at {pos}"), g, w, bound, true);
                        worst = worst.max(ulps(g[pos], w[pos], T::one()));
                    }
                    _ => assert_eq!(got, reference, "from_matrix {l:?} hard matrix {h} ({special:?}) at {pos}"),
                }
            }
        }
    }
    // the first failing index is reported, as by the scalar path (a NaN after a reflection)
    let mut m = random_matrices::<T>(40, 23);
    m[29] = hard[22];
    m[7] = hard[19];
    let (reference, others) = at_each_level(|| every_output!(m.len(), |o| batch::from_matrix(&m, o)));
    assert!(matches!(&reference, Err(Error::AtIndex { index: 7, source }) if matches!(**source, Error::NotARotation { .. })), "{reference:?}");
    for (l, got) in others {
        assert_eq!(got, reference, "{l:?}");
    }
    worst
}

#[test]
fn from_matrix_agrees_with_the_scalar_method_and_its_errors() {
    let w64 = from_matrix_case::<f64>();
    let w32 = from_matrix_case::<f32>();
    eprintln!("from_matrix lanes vs scalar: f64 {w64} ulp, f32 {w32} ulp");
    assert_eq!(w64, 0.0);
}

#[test]
fn from_matrix_lanes_decide_the_tolerance_as_the_scalar_check() {
    // the sweep across the tolerance in hard_matrices holds both outcomes
    fn outcomes<T: Real>() -> (usize, usize) {
        let ms = hard_matrices::<T>();
        let ok = ms.iter().filter(|m| Rotation::from_matrix(**m).is_ok()).count();
        (ok, ms.len() - ok)
    }
    for (ok, bad) in [outcomes::<f64>(), outcomes::<f32>()] {
        assert!(ok > 40 && bad > 40, "{ok} accepted, {bad} rejected");
    }
}

#[test]
fn matrix_to_quaternion_vectors_within_5e16_rad_at_every_level() {
    let cases = section("matrix_to_quat");
    let m: Vec<[[f64; 3]; 3]> = cases.iter().map(|c| matrix(&c["m"])).collect();
    let m32: Vec<[[f32; 3]; 3]> = m.iter().map(|m| m.map(|row| row.map(|x| x as f32))).collect();
    for (l, (q, q32)) in all_levels(|| {
        let mut q = vec![[0.0; 4]; m.len()];
        batch::from_matrix(&m, &mut q).unwrap();
        let mut q32 = vec![[0.0f32; 4]; m.len()];
        batch::from_matrix(&m32, &mut q32).unwrap();
        (q, q32)
    }) {
        let mut worst = Worst::new("matrix -> quaternion, batch", "rad");
        let mut worst32 = Worst::new("f32 matrix -> quaternion, batch, vs f64 reference", "rad");
        for (i, c) in cases.iter().enumerate() {
            let (hi, lo) = (arr::<4>(&c["q"]), arr::<4>(&c["q_lo"]));
            worst.see(rotation_error(q[i], hi, lo), || format!("{l:?} case {i}"));
            assert!(unit_error(q[i]) <= 2.0, "{l:?} case {i} not unit");
            worst32.see(rotation_error(q32[i].map(f64::from), hi, lo), || format!("{l:?} case {i}"));
        }
        worst.check(5e-16);
        worst32.check(8.0 * f32::EPSILON as f64);
    }
}

// ---------------------------------------------------------------- Euler angles

const EULER_SEQS: [&str; 12] = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"];

fn euler_sequences() -> Vec<quatkit::convert::euler::EulerSequence> {
    EULER_SEQS.iter().flat_map(|s| [s.to_string(), s.to_uppercase()]).map(|s| s.parse().unwrap()).collect()
}

/// Flat angle triples: outer angles in `(−π, π)`, the middle one anywhere in `(−π, π)`, and
/// every 7th element with an angle the vectorised `sin_cos` does not reduce (scalar lanes).
fn euler_angles<T: Real>(n: usize, seed: u64) -> Vec<T> {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
    let far = if T::epsilon() < T::lit(1e-10) { 3e6 } else { 1e4 };
    (0..n)
        .flat_map(|i| {
            let mut a: [f64; 3] = core::array::from_fn(|_| rng.random_range(-3.1..3.1));
            if i % 7 == 3 {
                a[i % 3] = far;
            }
            a.map(T::lit)
        })
        .collect()
}

fn euler_case<T: Real>() {
    let (mut worst_from, mut worst_to) = (0.0f64, 0.0f64);
    for seq in euler_sequences() {
        for n in [0usize, 9, 17, 33, 65, 20_000] {
            let angles = euler_angles::<T>(n, 31);
            let (reference, others) = at_each_level(|| every_output!(n, |o| batch::from_euler(seq, &angles, o)).unwrap());
            for (l, got) in others {
                // a product of three rotations whose sines and cosines each differ by up to
                // 1.5 + 1 ulp from libm's (measured: 1.5 ulp f64, 2 ulp f32)
                check_quats::<T>(&format!("from_euler {seq} {l:?} n={n}"), &got, &reference, 3.0, true);
                worst_from = got.iter().zip(&reference).map(|(g, w)| ulps(*g, *w, T::one())).fold(worst_from, f64::max);
            }
            let q = random_quats::<T>(n, 32);
            let (reference, others) = at_each_level(|| {
                let mut out = vec![[T::zero(); 3]; n];
                let locks = batch::to_euler(seq, &q, &mut out[..]).unwrap();
                (out, locks)
            });
            for (l, (got, locks)) in others {
                assert_eq!(locks, reference.1, "{seq} {l:?}");
                for (i, (g, w)) in got.iter().zip(&reference.0).enumerate() {
                    // radians, in ulps of 1: sums of two atan2 of up to π each (2 ulp of π
                    // for the lanes, 1 for libm), then wrapped (measured: 8, f64 and f32)
                    let d = ulps(*g, *w, T::one());
                    worst_to = worst_to.max(d);
                    assert!(d <= 10.0, "to_euler {seq} {l:?} n={n} element {i}: {g:?} vs {w:?} ({d} ulp of 1)");
                }
            }
        }
        // exact locks among ordinary elements: decided, set and counted by the scalar method
        let mut q = random_quats::<T>(40, 33);
        let axes = seq.axes().to_vec();
        let proper = axes[0] == axes[2];
        for k in (0..40).step_by(5) {
            q[k] = if proper {
                Rotation::<T>::from_euler_seq(seq, &[T::lit(0.5), T::zero(), T::lit(0.25)]).unwrap().to_array()
            } else {
                let mut l = [T::lit(0.5).sqrt(), T::zero(), T::zero(), T::zero()];
                l[usize::from(axes[1]) + 1] = T::lit(0.5).sqrt();
                l
            };
        }
        let (reference, others) = at_each_level(|| {
            let mut out = vec![[T::zero(); 3]; 40];
            let locks = batch::to_euler(seq, &q, &mut out[..]).unwrap();
            (out, locks)
        });
        assert_eq!(reference.1, 8, "{seq}: the scalar method sees the 8 locks");
        for (l, (got, locks)) in others {
            assert_eq!(locks, 8, "{seq} {l:?}");
            for k in (0..40).step_by(5) {
                assert_eq!(got[k], reference.0[k], "{seq} {l:?} lock element {k}");
                assert_eq!(got[k][2], T::zero());
            }
        }
    }
    // non-finite angles: the error and index of the scalar path at every level
    let mut angles = euler_angles::<T>(50, 34);
    angles[3 * 29 + 1] = T::nan();
    let seq = "ZYX".parse().unwrap();
    let (r, others) = at_each_level(|| every_output!(50, |o| batch::from_euler(seq, &angles, o)));
    assert_eq!(r.as_ref().unwrap_err().index(), Some(29));
    for (l, got) in others {
        assert_eq!(got.unwrap_err(), *r.as_ref().unwrap_err(), "{l:?}");
    }
    println!("Euler lanes vs scalar, {}: from_euler {worst_from} ulp, to_euler {worst_to} ulp of 1 rad", core::any::type_name::<T>());
}

#[test]
fn euler_angles_agree_with_the_scalar_methods() {
    euler_case::<f64>();
    euler_case::<f32>();
}

/// tests/euler.rs's sweep towards gimbal lock, through the batch kernels at every level.
#[test]
fn euler_round_trip_within_1e15_rad_at_every_level() {
    use std::f64::consts::{FRAC_PI_2, PI};
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(35);
    // for each sequence, angle triples approaching its locks from 0.3 down to 1e-16
    let sweeps: Vec<_> = euler_sequences()
        .into_iter()
        .map(|seq| {
            let axes = seq.axes().to_vec();
            let locks: &[f64] = if axes[0] == axes[2] { &[0.0, PI] } else { &[-FRAC_PI_2, FRAC_PI_2] };
            let mut angles = Vec::new();
            for k in 0..=16 {
                let delta = if k == 0 { 0.3 } else { 10f64.powi(-k) };
                for &lock in locks {
                    let mid = if lock > 0.0 { lock - delta } else { lock + delta };
                    for _ in 0..20 {
                        angles.extend([rng.random_range(-PI..PI), mid, rng.random_range(-PI..PI)]);
                    }
                }
            }
            (seq, angles)
        })
        .collect();
    let round_trips = || {
        sweeps
            .iter()
            .map(|(seq, angles)| {
                let n = angles.len() / 3;
                let mut q = vec![[0.0; 4]; n];
                batch::from_euler(*seq, angles, &mut q[..]).unwrap();
                let mut e = vec![[0.0; 3]; n];
                batch::to_euler(*seq, &q, &mut e[..]).unwrap();
                let mut back = vec![[0.0; 4]; n];
                batch::from_euler(*seq, e.as_flattened(), &mut back[..]).unwrap();
                (0..n).map(|i| rot(Quaternion::from_array(q[i])).angle_to(rot(Quaternion::from_array(back[i])))).collect::<Vec<f64>>()
            })
            .collect::<Vec<_>>()
    };
    for (l, errors) in all_levels(round_trips) {
        let mut worst = Worst::new("Euler round trip to the lock, batch", "rad");
        for ((seq, angles), err) in sweeps.iter().zip(&errors) {
            for (i, e) in err.iter().enumerate() {
                worst.see(*e, || format!("{seq} {l:?} element {i} {:?}", &angles[3 * i..3 * i + 3]));
            }
        }
        worst.check(1e-15);
    }
}

// ---------------------------------------------------------------- the mean's sums

/// The compensated sums of `M = Σ w q qᵀ` summed in lanes and chunks (`add_quaternions`) are
/// those of the row loop (`add`), at every level: the split does not show in `M`. float32
/// batches are summed in float64 by both.
fn mean_sums_case<T: Real>() {
    use quatkit::estimate::mean::MeanAccumulator;
    for n in [64usize, 100, 16_389, 70_001] {
        let q = random_quats::<T>(n, 41);
        let w: Vec<T> = (0..n).map(|i| T::lit(0.5 + (i % 5) as f64 * 1e3)).collect();
        for weights in [None, Some(&w[..])] {
            // the same quaternions, bit for bit (not renormalised)
            let rs: Vec<Rotation<T>> = q.iter().map(|&x| Rotation::from_quaternion_unchecked(Quaternion::from_array(x))).collect();
            let mut rows = MeanAccumulator::new();
            rows.add(&rs, weights).unwrap();
            for (l, m) in all_levels(|| {
                let mut a = MeanAccumulator::new();
                a.add_quaternions(&q, weights).unwrap();
                (a.matrix(), a.count())
            }) {
                assert_eq!(m, (rows.matrix(), rows.count()), "{l:?} n={n} weighted {}", weights.is_some());
            }
            let mut mean = [[T::zero(); 4]];
            batch::mean(&q, weights, &mut mean[..]).unwrap();
            assert_eq!(mean[0], Rotation::mean(&rs, weights).unwrap().to_array(), "n={n}");
        }
    }
    // a non-finite quaternion: the row loop's error, naming the element, at every level
    let mut q = random_quats::<T>(300, 42);
    q[217][2] = T::nan();
    for (l, r) in all_levels(|| MeanAccumulator::new().add_quaternions(&q, None)) {
        let e = r.unwrap_err().to_string();
        assert!(e.contains("217"), "{l:?}: {e}");
    }
}

#[test]
fn mean_sums_in_lanes_are_the_row_sums() {
    mean_sums_case::<f64>();
    mean_sums_case::<f32>();
}
