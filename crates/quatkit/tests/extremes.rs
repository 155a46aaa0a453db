//! Extreme input: every rotation stays unit (to 2 ulp of its type), norms never overflow or
//! underflow, finite input never gives NaN (a true overflow is an `Error::Overflow`), valid
//! extreme input is accepted, and error messages print numbers short.
//!
//! Each operation has one test per scalar type: `<operation>::f64` and `<operation>::f32`
//! (the `both!` macro), where the operation is generic.

use quatkit::batch::{self, algebra};
use quatkit::convert::davenport::DavenportAxes;
use quatkit::trajectory::{
    angular_velocity, integrate_angular_velocity, integrate_angular_velocity_fn, Frame, Interpolator, Order, RotationSpline, Slerp,
    Squad,
};
use quatkit::{so3, Error, Quaternion, Real, Rotation};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

// ---------------------------------------------------------------------------------------
// helpers

/// One test per scalar type: `mod $name { fn f64(); fn f32() }`, each running `$body::<T>()`.
macro_rules! both {
    ($name:ident, $body:ident) => {
        mod $name {
            #[test]
            fn f64() {
                super::$body::<f64>();
            }
            #[test]
            fn f32() {
                super::$body::<f32>();
            }
        }
    };
}

/// `a + b` and its rounding error (Knuth's TwoSum).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `| ‖q‖ − 1 |` in units of `ε` of `T`, with `‖q‖²` summed exactly enough (double-double for
/// `f64`, where the squares' rounding errors come from fused multiply-adds) that the measure
/// itself adds no rounding: the true distance of the stored quaternion from the unit sphere.
fn ulps<T: Real>(q: [T; 4]) -> f64 {
    let (mut s, mut c) = (0.0f64, 0.0f64);
    for x in q.map(|x| x.as_f64()) {
        let p = x * x;
        let e = x.mul_add(x, -p);
        let (t, err) = two_sum(s, p);
        s = t;
        c += err + e;
    }
    let n = (s + c).sqrt();
    (((s - 1.0) + c) / (n + 1.0)).abs() / T::epsilon().as_f64()
}

/// Asserts `r` is unit to 2 ulp, by the exact measure and by quatkit's own `norm_error`.
#[track_caller]
fn assert_unit<T: Real>(r: Rotation<T>, what: &str) {
    let q = r.to_array();
    assert!(q.iter().all(|c| c.is_finite()), "{what}: not finite: {q:?}");
    let e = ulps(q);
    assert!(e <= 2.0, "{what}: | |q| - 1 | = {e:.3} ulp: {q:?}");
    let own = r.norm_error().abs() / T::epsilon();
    assert!(own <= T::lit(2.0), "{what}: norm_error() = {own:?} ulp: {q:?}");
}

/// Asserts every quaternion of `qs` is unit to 2 ulp; returns the worst, in ulp.
#[track_caller]
fn assert_all_unit<T: Real>(qs: &[[T; 4]], what: &str) -> f64 {
    let mut worst = 0.0f64;
    for (i, &q) in qs.iter().enumerate() {
        assert_unit(rot(q), &format!("{what}[{i}]"));
        worst = worst.max(ulps(q));
    }
    worst
}

fn rot<T: Real>(q: [T; 4]) -> Rotation<T> {
    Rotation::from_quaternion_unchecked(Quaternion::from_array(q))
}

fn rng(seed: u64) -> Pcg64Mcg {
    Pcg64Mcg::seed_from_u64(seed)
}

fn uniform<T: Real>(rng: &mut Pcg64Mcg, lo: f64, hi: f64) -> T {
    T::lit(lo + (hi - lo) * rand::RngExt::random::<f64>(rng))
}

fn vector<T: Real>(rng: &mut Pcg64Mcg, scale: f64) -> [T; 3] {
    core::array::from_fn(|_| uniform(rng, -scale, scale))
}

fn randoms<T: Real>(seed: u64, n: usize) -> Vec<Rotation<T>> {
    let mut g = rng(seed);
    (0..n).map(|_| Rotation::random(&mut g)).collect()
}

fn arrays<T: Real>(rs: &[Rotation<T>]) -> Vec<[T; 4]> {
    rs.iter().map(|r| r.to_array()).collect()
}

fn finite<T: Real>(xs: &[T]) -> bool {
    xs.iter().all(|x| x.is_finite())
}

/// No digit run longer than 25 in an error message (`1e308`, not 309 digits).
#[track_caller]
fn assert_short(msg: &str) {
    let mut run = 0;
    for c in msg.chars() {
        run = if c.is_ascii_digit() { run + 1 } else { 0 };
        assert!(run <= 25, "a long number in {msg:?}");
    }
}

// ---------------------------------------------------------------------------------------
// 1. rotations stay unit

fn compose<T: Real>() {
    // the regression: 51 rounds of a = a b a (the error doubled each round: 0.97 in f64)
    let mut a = Rotation::<T>::from_rotvec([0.3, -1.2, 2.0].map(T::lit)).unwrap();
    let b = Rotation::<T>::from_rotvec([1.0, 0.5, -0.7].map(T::lit)).unwrap();
    for round in 0..51 {
        a = a * b * a;
        assert_unit(a, &format!("a = a*b*a, round {round}"));
    }
    let p = a.apply([T::one(), T::zero(), T::zero()]);
    assert!((T::norm_of(&p) - T::one()).abs() <= T::lit(4.0) * T::epsilon());
    assert!((a.inverse() * a).angle() <= T::lit(8.0) * T::epsilon());
    let mut c = a;
    c *= b;
    assert_eq!(c, a * b);

    // 10⁶ compositions, a chain of random steps
    let steps = randoms::<T>(1, 1000);
    let mut q = Rotation::identity();
    let mut worst = 0.0f64;
    for i in 0..1_000_000 {
        q = steps[i % 1000] * q;
        let e = ulps(q.to_array());
        worst = worst.max(e);
        assert!(e <= 2.0, "composition {i}: {e} ulp");
    }
    assert!(q.norm_error().abs() <= T::lit(2.0) * T::epsilon());
    println!("[extremes] {}: | |q| - 1 | over 1e6 compositions: worst {worst:.3} ulp", core::any::type_name::<T>());

    // the batch kernel composes rotations (renormalised), as Rotation * Rotation does
    let (r1, r0) = (randoms::<T>(2, 100_000), randoms::<T>(3, 100_000));
    let mut out = Vec::new();
    batch::compose(&arrays(&r1), &arrays(&r0), batch::Append::new(&mut out, r1.len())).unwrap();
    for i in 0..r1.len() {
        assert_eq!(out[i], (r1[i] * r0[i]).to_array(), "batch::compose[{i}]");
    }
    let worst = assert_all_unit(&out, "batch::compose");
    println!("[extremes] {}: batch::compose worst {worst:.3} ulp", core::any::type_name::<T>());
    // inputs off unit by up to √ε/8 (a caller's own data): unit after one step
    let off = Rotation::from_quaternion_unchecked(Quaternion::new(T::one() + T::epsilon().sqrt() * T::lit(0.1), T::zero(), T::zero(), T::zero()));
    assert_unit(off * off, "a product of nearly unit factors");
    let mut one = [[T::zero(); 4]];
    batch::compose(&[off.to_array()], &[off.to_array()], &mut one).unwrap();
    assert_unit(rot(one[0]), "batch::compose of nearly unit factors");
}
both!(composition, compose);

fn interpolation<T: Real>() {
    let n = 4000;
    let (a, b) = (randoms::<T>(4, n), randoms::<T>(5, n));
    let mut g = rng(6);
    let h: Vec<T> = (0..n).map(|_| uniform(&mut g, -0.5, 1.5)).collect();
    let (qa, qb) = (arrays(&a), arrays(&b));
    let mut out = vec![[T::zero(); 4]; n];
    batch::slerp(&qa, &qb, &h, &mut out).unwrap();
    assert_all_unit(&out, "batch::slerp");
    batch::nlerp(&qa, &qb, &h, &mut out).unwrap();
    assert_all_unit(&out, "batch::nlerp");
    algebra::lerp(&qa, &qb, &h, &mut out).unwrap();
    assert_all_unit(&out, "algebra::lerp");
    for i in 0..n {
        assert_unit(a[i].slerp(b[i], h[i]), "slerp");
        assert_unit(a[i].slerp_power(b[i], h[i]), "slerp_power");
        assert_unit(a[i].nlerp(b[i], h[i]), "nlerp");
        assert_unit(a[i].lerp(b[i], h[i]).unwrap(), "lerp");
    }
    // the ends are the keys, exactly
    assert_eq!(a[0].slerp(b[0], T::zero()), a[0]);
    // nearly equal and nearly opposite rotations
    let tiny = Rotation::from_rotvec([T::lit(1e-30), T::zero(), T::zero()]).unwrap();
    let far = Rotation::from_rotvec([T::PI() - T::lit(1e-6), T::zero(), T::zero()]).unwrap();
    for other in [tiny, far, Rotation::from_quaternion_unchecked(-tiny.quaternion())] {
        for hh in [-3.0, -0.25, 0.3, 0.5, 1.7, 4.9] {
            assert_unit(Rotation::identity().slerp(other, T::lit(hh)), "slerp of close keys");
            assert_unit(Rotation::identity().nlerp(other, T::lit(hh)), "nlerp of close keys");
        }
    }
}
both!(slerp_nlerp_lerp_are_unit, interpolation);

fn slerp_far_out<T: Real>() {
    // extrapolation far beyond the ends: unit, no NaN (was: two sines of 1e300 rad, cancelling)
    let r = Rotation::<T>::from_rotvec([0.1, -0.2, 0.3].map(T::lit)).unwrap();
    let id = Rotation::<T>::identity();
    let huge = if T::epsilon() < T::lit(1e-10) { 1e300 } else { 3e38 };
    for h in [huge, -huge, T::max_value().as_f64(), -T::max_value().as_f64(), 1e30, -1e20, 12345.678, 5.5, -4.5] {
        let h = T::lit(h);
        for (x, y) in [(id, r), (r, id), (r, r.inverse()), (id, Rotation::from_rotvec([T::lit(1e-20), T::zero(), T::zero()]).unwrap())] {
            assert_unit(x.slerp(y, h), &format!("slerp({x:?}, {y:?}, {h:?})"));
            assert_unit(x.nlerp(y, h), &format!("nlerp(.., {h:?})"));
            assert_unit(x.lerp(y, h).unwrap(), &format!("lerp(.., {h:?})"));
            assert_unit(x.slerp_power(y, h), &format!("slerp_power(.., {h:?})"));
        }
        assert_eq!(id.slerp(id, h), id);
    }
    // far out, the rotation still turns about the keys' axis
    let s = id.slerp(r, T::lit(1e6));
    let v = s.quaternion().vector();
    let k = r.quaternion().vector();
    let cross = [v[1] * k[2] - v[2] * k[1], v[2] * k[0] - v[0] * k[2], v[0] * k[1] - v[1] * k[0]];
    assert!(T::norm_of(&cross) <= T::lit(1e-9).max(T::lit(1e6) * T::epsilon()), "{cross:?}");
    let mut out = [[T::zero(); 4]];
    batch::slerp(&[id.to_array()], &[r.to_array()], &[T::lit(huge)], &mut out).unwrap();
    assert_all_unit(&out, "batch::slerp far out");
}
both!(slerp_far_beyond_the_ends, slerp_far_out);

fn mean_unit<T: Real>() {
    let rs = randoms::<T>(7, 3000);
    let mut out = vec![[T::zero(); 4]; 30];
    batch::mean(&arrays(&rs), None, &mut out).unwrap();
    assert_all_unit(&out, "batch::mean");
    let near: Vec<Rotation<T>> = rs[..50].iter().map(|r| Rotation::from_rotvec(r.to_rotvec().map(|x| x * T::lit(0.01))).unwrap()).collect();
    let w: Vec<T> = (0..50).map(|i| T::lit(0.5 + i as f64)).collect();
    assert_unit(Rotation::mean(&near, Some(&w)).unwrap(), "weighted mean");
}
both!(mean_is_unit, mean_unit);

fn keyframes_unit<T: Real>() {
    let keys = randoms::<T>(8, 40);
    let times: Vec<T> = (0..40).map(|i| T::lit(i as f64 / 39.0)).collect();
    let mut g = rng(9);
    let mut tt: Vec<T> = (0..3000).map(|_| uniform(&mut g, 0.0, 1.0)).collect();
    tt.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let interps: Vec<(&str, Box<dyn Interpolator<T>>)> = vec![
        ("Slerp", Box::new(Slerp::new(&times, &keys).unwrap())),
        ("Squad", Box::new(Squad::new(&times, &keys).unwrap())),
        ("RotationSpline", Box::new(RotationSpline::natural(&times, &keys).unwrap())),
    ];
    for (name, interp) in &interps {
        let mut out = vec![[T::zero(); 4]; tt.len()];
        interp.rotations_into(&tt, &mut out).unwrap();
        let worst = assert_all_unit(&out, name);
        println!("[extremes] {}: {name} rotations worst {worst:.3} ulp", core::any::type_name::<T>());
    }
}
both!(keyframe_interpolators_are_unit, keyframes_unit);

fn integration_unit<T: Real>() {
    let times: Vec<T> = (0..2000).map(|i| T::lit(i as f64 * 0.01)).collect();
    let mut g = rng(10);
    let omega: Vec<[T; 3]> = (0..times.len()).map(|_| vector(&mut g, 5.0)).collect();
    let initial = randoms::<T>(11, 1)[0];
    let mut out = vec![[T::zero(); 4]; times.len()];
    for frame in [Frame::World, Frame::Body] {
        integrate_angular_velocity(&omega, &times, initial, frame, &mut out).unwrap();
        assert_all_unit(&out, "integrate_angular_velocity");
        let w = |t: T| [T::one(), T::lit(2.0), T::lit(3.0)].map(|c| c * (T::lit(5.0) * t).sin());
        integrate_angular_velocity_fn(w, &times, initial, frame, Some(T::lit(0.003)), &mut out).unwrap();
        assert_all_unit(&out, "integrate_angular_velocity_fn");
    }
}
both!(integration_is_unit, integration_unit);

fn constructors_unit<T: Real>() {
    let n = 3000;
    let mut g = rng(12);
    let v: Vec<[T; 3]> = (0..n).map(|_| vector(&mut g, 1.0)).collect();
    let q: Vec<[T; 4]> = (0..n).map(|_| core::array::from_fn(|_| uniform(&mut g, -1.0, 1.0))).collect();
    let t: Vec<T> = (0..n).map(|_| uniform(&mut g, -0.5, 1.5)).collect();
    let rs = randoms::<T>(13, n);
    let axes = DavenportAxes::new(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].map(|a| a.map(T::lit)), false).unwrap();
    let mut worst = 0.0f64;
    let mut see = |r: Rotation<T>, what: &str| {
        assert_unit(r, what);
        worst = worst.max(ulps(r.to_array()));
    };
    for i in 0..n {
        let three = v[i].map(|x| x * T::lit(3.0));
        see(Rotation::from_quaternion(Quaternion::from_array(q[i])).unwrap(), "from_quaternion");
        see(Rotation::from_rotvec(three).unwrap(), "from_rotvec");
        see(Rotation::from_axis_angle(v[i], T::lit(7.0) * t[i]).unwrap(), "from_axis_angle");
        see(Rotation::from_euler("xyz", &three).unwrap(), "from_euler xyz");
        see(Rotation::from_euler("ZXZ", &three).unwrap(), "from_euler ZXZ");
        see(Rotation::from_euler("y", &three[..1]).unwrap(), "from_euler y");
        see(Rotation::from_davenport(&axes, &three).unwrap(), "from_davenport");
        see(Rotation::from_mrp(v[i]).unwrap(), "from_mrp");
        see(Rotation::from_gibbs(v[i]).unwrap(), "from_gibbs");
        see(Rotation::from_two_vectors(v[i], v[n - 1 - i]).unwrap(), "from_two_vectors");
        let m = rs[i].to_matrix();
        see(Rotation::from_matrix(m).unwrap(), "from_matrix");
        let noisy = core::array::from_fn(|r| core::array::from_fn(|c| m[r][c] + T::lit(1e-3) * v[i][r] * v[i][c]));
        see(Rotation::from_matrix_orthogonalized(noisy).unwrap(), "from_matrix_orthogonalized");
        see(rs[i].renormalize(), "renormalize");
    }
    for k in 0..100 {
        let (a, b) = (&v[10 * k..10 * k + 10], &v[1000 + 10 * k..1010 + 10 * k]);
        see(Rotation::align_vectors(a, b, None).unwrap().0, "align_vectors");
    }
    let mut out = vec![[T::zero(); 4]; n];
    batch::random(&mut out, 7).unwrap();
    assert_all_unit(&out, "batch::random");
    batch::from_rotvec(&v, &mut out).unwrap();
    assert_all_unit(&out, "batch::from_rotvec");
    batch::normalize(&q, &mut out).unwrap();
    assert_all_unit(&out, "batch::normalize");
    println!("[extremes] {}: from_* constructors worst {worst:.3} ulp", core::any::type_name::<T>());
}
both!(constructors_are_unit, constructors_unit);

// ---------------------------------------------------------------------------------------
// 2. overflow-safe normalisation

fn normalisation<T: Real>() {
    let big = T::max_value() * T::lit(0.6); // 1.08e308, 2.0e38: the norm overflows
    let half = [T::lit(0.5); 4];
    for x in [big, T::max_value(), T::lit(if T::epsilon() < T::lit(1e-10) { 1e308 } else { 3e38 })] {
        let q = Quaternion::new(x, x, x, x);
        assert_eq!(q.normalize().unwrap().to_array(), half, "{x:?}");
        assert_eq!(Rotation::from_quaternion(q).unwrap().to_array(), half);
        assert_eq!(Rotation::from_quaternion(-q).unwrap().to_array(), half.map(|c| -c));
        let mut out = [[T::zero(); 4]];
        batch::normalize(&[q.to_array()], &mut out).unwrap();
        assert_eq!(out[0], half);
    }
    let tiny = T::min_positive_value() * T::epsilon(); // the smallest subnormal
    assert_eq!(Quaternion::new(tiny, T::zero(), T::zero(), T::zero()).normalize().unwrap(), Quaternion::identity());
    assert_eq!(Rotation::from_quaternion(Quaternion::new(tiny, T::zero(), T::zero(), T::zero())).unwrap(), Rotation::identity());
    assert_eq!(Quaternion::new(tiny, tiny, tiny, tiny).normalize().unwrap().to_array(), half);
    let s = T::lit(0.5).sqrt();
    let u = Quaternion::new(T::zero(), tiny, T::zero(), -tiny).normalize().unwrap().to_array();
    assert!((u[1] - s).abs() <= T::epsilon() && (u[3] + s).abs() <= T::epsilon(), "{u:?}");
    // a mixture: one huge component, one ordinary, one subnormal
    let m = Quaternion::new(big, T::one(), tiny, -big).normalize().unwrap();
    assert!((m.w - s).abs() <= T::epsilon() && (m.z + s).abs() <= T::epsilon() && m.x > T::zero(), "{m:?}");
    assert_unit(Rotation::from_quaternion(Quaternion::new(big, T::one(), tiny, -big)).unwrap(), "mixed");
    // zero and non-finite are still errors
    assert!(matches!(Quaternion::<T>::zero().normalize(), Err(Error::ZeroQuaternion { .. })));
    assert!(matches!(Rotation::from_quaternion(Quaternion::new(T::infinity(), T::zero(), T::zero(), T::zero())), Err(Error::NonFinite { .. })));
    // huge inverse: (q/‖q‖)/‖q‖ with ‖q‖ = ∞ gave 0
    let inv = Quaternion::new(big, big, big, big).inverse().unwrap();
    let want = 0.25 / big.as_f64(); // subnormal in f32: compare with its spacing too
    let tol = 4.0 * T::epsilon().as_f64() * want + 2.0 * tiny.as_f64();
    assert!((inv.w.as_f64() - want).abs() <= tol && (inv.x.as_f64() + want).abs() <= tol, "{inv:?} vs {want:?}");
}
both!(normalisation_is_overflow_safe, normalisation);

// ---------------------------------------------------------------------------------------
// 3. no NaN from finite input

fn jacobians<T: Real>() {
    let big = T::lit(if T::epsilon() < T::lit(1e-10) { 1e200 } else { 1e30 });
    let huge = T::max_value() * T::lit(0.9);
    let cases = [
        [big, T::zero(), T::zero()],
        [big, -big, big],
        [huge, huge, -huge], // θ itself overflows
        [T::zero(), T::lit(70000.0), T::zero()],
        [T::lit(1e6), T::lit(2e6), T::lit(-3e6)],
    ];
    type Jacobian<T> = fn([T; 3]) -> [[T; 3]; 3];
    let fs: [(&str, Jacobian<T>); 4] = [
        ("left_jacobian", so3::left_jacobian),
        ("right_jacobian", so3::right_jacobian),
        ("left_jacobian_inv", so3::left_jacobian_inv),
        ("right_jacobian_inv", so3::right_jacobian_inv),
    ];
    for phi in cases {
        for (name, f) in fs {
            let j = f(phi);
            assert!(j.iter().flatten().all(|x| x.is_finite()), "{name}({phi:?}) = {j:?}");
        }
        let (jl, jr) = (so3::left_jacobian(phi), so3::right_jacobian(phi));
        // J_r = J_lᵀ, and the axis is a fixed direction of both
        for i in 0..3 {
            for k in 0..3 {
                assert!((jl[i][k] - jr[k][i]).abs() <= T::lit(4.0) * T::epsilon(), "{phi:?}");
            }
        }
        let d = so3::left_jacobian_derivative(phi, [T::one(), T::lit(-2.0), T::lit(0.5)]);
        assert!(d.iter().flatten().all(|x| x.is_finite()), "left_jacobian_derivative({phi:?}) = {d:?}");
        let mut out = [[[T::zero(); 3]; 3]; 1];
        so3::batch::left_jacobian_inv(&[phi], &mut out).unwrap();
        so3::batch::left_jacobian(&[phi], &mut out).unwrap();
    }
    // around the switch to the unit-axis form (θ = 65536): J_l is continuous, and J_l J_l⁻¹ = I
    let at = |theta: f64| [T::lit(theta * 0.6), T::zero(), T::lit(theta * -0.8)];
    let (below, above) = (so3::left_jacobian(at(65535.99)), so3::left_jacobian(at(65536.01)));
    for theta in [65535.99, 65536.01, 1e5, 1e12] {
        let (j, inv) = (so3::left_jacobian(at(theta)), so3::left_jacobian_inv(at(theta)));
        let size = inv.iter().flatten().fold(T::one(), |m, x| m.max(x.abs()));
        let id = so3::mat_mul(j, inv);
        for i in 0..3 {
            for k in 0..3 {
                let want = if i == k { T::one() } else { T::zero() };
                assert!((id[i][k] - want).abs() <= T::lit(64.0) * T::epsilon() * size, "J_l J_l^-1 at {theta}: {id:?}");
                assert!((below[i][k] - above[i][k]).abs() <= T::lit(1e-4), "J_l across the switch");
            }
        }
    }
    // J_l [1e200, 0, 0]: I + aΦ + bΦ² with aθ, bθ² as θ → ∞: about the axis 1, across it ~0
    let j = so3::left_jacobian([big, T::zero(), T::zero()]);
    assert_eq!(j[0][0], T::one());
    assert!(j[1][1].abs() <= T::lit(1e-6) && j[2][1].abs() <= T::lit(1e-6), "{j:?}");
}
both!(jacobians_of_huge_rotation_vectors, jacobians);

fn exp_ln_powf<T: Real>() {
    let x = T::max_value() * T::lit(0.946); // 1.7e308, 3.2e38
    let q = Quaternion::new(x, x, x, x);
    // ln is finite and right: ln‖q‖ = ln(2x), the angle π/3 about (1, 1, 1)/√3
    let l = q.ln();
    let ln_norm = (x.as_f64() * 0.5).ln() + 4f64.ln(); // ln(2x) computed without overflow
    assert!(((l.w.as_f64() - ln_norm) / ln_norm).abs() <= 2.0 * T::epsilon().as_f64(), "{l:?} vs {ln_norm}");
    let vec = std::f64::consts::PI / 3.0 / 3f64.sqrt();
    for c in l.vector() {
        assert!((c.as_f64() - vec).abs() <= 4.0 * T::epsilon().as_f64() * vec, "{l:?}");
    }
    let mut out = [[T::zero(); 4]];
    algebra::ln(&[q.to_array()], &mut out).unwrap();
    assert_eq!(out[0], l.to_array());
    // exp overflows: inf in the scalar method (no NaN), an error in the batch kernel
    let e = q.exp();
    assert!(e.to_array().iter().all(|c| !c.is_nan()), "{e:?}");
    let err = algebra::exp(&[[T::one(); 4], q.to_array()], &mut [[T::zero(); 4]; 2]).unwrap_err();
    assert_eq!(err.index(), Some(1));
    assert!(matches!(&err, Error::AtIndex { source, .. } if matches!(**source, Error::Overflow { .. })), "{err}");
    assert!(err.to_string().contains("exp"), "{err}");
    assert_short(&err.to_string());
    // a tiny vector part under a huge magnitude: e^s sin(a) v̂ finite, no ∞·0
    let s_big = T::max_value().ln() + T::lit(0.5);
    let tiny_v = Quaternion::new(s_big, T::min_positive_value() * T::lit(4.0), T::zero(), T::zero()).exp();
    assert!(tiny_v.to_array().iter().all(|c| !c.is_nan()) && tiny_v.x.is_finite() && tiny_v.y == T::zero(), "{tiny_v:?}");
    let big_real = Quaternion::new(T::lit(1000.0), T::zero(), T::zero(), T::zero()).exp();
    assert_eq!(big_real.to_array(), [T::infinity(), T::zero(), T::zero(), T::zero()]);
    // exp where e^s overflows but the components do not: e^{ln max + 0.1} (cos 0.8, sin 0.8)
    let s = T::max_value().ln() + T::lit(0.1);
    let r = Quaternion::new(s, T::lit(0.8), T::zero(), T::zero()).exp();
    assert!(r.is_finite(), "{r:?}");
    let e_half = (s.as_f64() * 0.5).exp();
    for (got, want) in [(r.w, e_half * 0.8f64.cos() * e_half), (r.x, e_half * 0.8f64.sin() * e_half)] {
        assert!(((got.as_f64() - want) / want).abs() <= 8.0 * T::epsilon().as_f64(), "{r:?} vs {want}");
    }
    algebra::exp(&[r.to_array().map(|_| T::zero())], &mut out).unwrap();
    algebra::exp(&[[s, T::lit(0.8), T::zero(), T::zero()]], &mut out).unwrap();
    assert_eq!(out[0], r.to_array());
    // powf: q^1 = q (through e^{ln q}, whose magnitude 2x overflows alone); q^0.5 =
    // √(2x) [cos π/6, sin π/6 (1, 1, 1)/√3]. exp(t ln‖q‖) has condition number |ln‖q‖| (710).
    let tol = 8.0 * ln_norm * T::epsilon().as_f64();
    let p1 = q.powf(T::one());
    for c in p1.to_array() {
        assert!(((c.as_f64() - x.as_f64()) / x.as_f64()).abs() <= tol, "{p1:?}");
    }
    let root = q.powf(T::lit(0.5));
    let m = 2f64.sqrt() * x.as_f64().sqrt();
    let want = [m * (std::f64::consts::PI / 6.0).cos(), m * 0.5 / 3f64.sqrt(), m * 0.5 / 3f64.sqrt(), m * 0.5 / 3f64.sqrt()];
    for (c, w) in root.to_array().iter().zip(want) {
        assert!(((c.as_f64() - w) / w).abs() <= tol, "{root:?} vs {want:?}");
    }
    assert!(q.powf(T::lit(2.0)).to_array().iter().all(|c| !c.is_nan()));
    // huge exponents: the angle t·θ overflows; magnitude 0 or ∞, never NaN
    let unit = Quaternion::new(T::lit(0.6), T::lit(0.8), T::zero(), T::zero());
    for t in [T::max_value(), -T::max_value(), T::lit(1e30)] {
        let p = unit.powf(t);
        assert!(p.to_array().iter().all(|c| !c.is_nan()), "{t:?}: {p:?}");
        let p = q.powf(t);
        assert!(p.to_array().iter().all(|c| !c.is_nan()), "{t:?}: {p:?}");
    }
    assert_eq!(Quaternion::new(T::lit(2.0), T::zero(), T::zero(), T::zero()).powf(-T::max_value()), Quaternion::zero());
    let err = algebra::powf(&[q.to_array()], &[T::lit(2.0)], &mut out).unwrap_err();
    assert!(err.to_string().contains("overflow"), "{err}");
    algebra::powf(&[q.to_array()], &[T::one()], &mut out).unwrap();
    // zero: ln 0 and 0^-1 are errors (as 1/0), 0^0 = 1 and 0^2 = 0 are not
    let zero = [[T::zero(); 4]];
    let err = algebra::ln(&zero, &mut out).unwrap_err();
    assert!(matches!(&err, Error::AtIndex { source, .. } if matches!(**source, Error::ZeroQuaternion { .. })), "{err}");
    for t in [-T::one(), T::lit(-0.5)] {
        let err = algebra::powf(&zero, &[t], &mut out).unwrap_err();
        assert!(err.to_string().contains("zero"), "{err}");
    }
    algebra::powf(&zero, &[T::zero(), T::lit(2.0)], &mut [[T::zero(); 4]; 2]).unwrap();
    assert_eq!(Quaternion::<T>::zero().ln().w, T::neg_infinity()); // the scalar method, documented
    // the other kernels: overflow is an error, never inf
    let h = [[x, T::zero(), T::zero(), T::zero()]];
    assert!(algebra::add(&h, &h, &mut out).is_err());
    assert!(algebra::mul(&h, &[[T::lit(2.0), T::zero(), T::zero(), T::zero()]], &mut out).is_err());
    let sub = [[T::min_positive_value() * T::epsilon(), T::zero(), T::zero(), T::zero()]];
    assert!(matches!(algebra::inverse(&sub, &mut out), Err(Error::AtIndex { .. })));
    assert!(algebra::norm(&[q.to_array()], &mut [T::zero()]).is_err());
    algebra::inverse(&[q.to_array()], &mut out).unwrap(); // 1/‖q‖² is representable
    algebra::div(&[q.to_array()], &[q.to_array()], &mut out).unwrap();
    assert!((out[0][0] - T::one()).abs() <= T::lit(8.0) * T::epsilon(), "{:?}", out[0]);
    // non-finite input passes through as before (no error)
    algebra::add(&[[T::nan(); 4]], &h, &mut out).unwrap();
}
both!(exp_ln_powf_of_huge_quaternions, exp_ln_powf);

fn apply_huge<T: Real>() {
    let x = T::max_value() * T::lit(0.946);
    let v = [x; 3];
    // the identity: bit for bit
    assert_eq!(Rotation::<T>::identity().apply(v), v);
    assert_eq!(Rotation::<T>::identity().apply_inverse(v), v);
    let mut out = vec![[T::zero(); 3]; 5];
    batch::apply(&[Rotation::<T>::identity().to_array()], &[v], &mut out).unwrap();
    assert!(out.iter().all(|o| *o == v));
    // others: the rotated vector, or (batch) an error where a component overflows. Few
    // random rotations keep every component of R v below the largest float (v is 1.64 times
    // it long: 0.57 % of directions), so the turns about v's own axis [1, 1, 1], which keep it
    // in place, make sure both outcomes are seen
    let mut rs = randoms::<T>(14, 300);
    let diagonal = [T::one(); 3];
    rs.extend((0..20).map(|k| Rotation::from_axis_angle(diagonal, T::lit(0.3 * k as f64 - 3.0)).unwrap()));
    let mut errors = 0;
    for r in &rs {
        let p = r.apply(v);
        assert!(p.iter().all(|c| !c.is_nan()), "{r:?}: {p:?}");
        let unit = r.apply([T::one(); 3]);
        let mut one = [[T::zero(); 3]];
        match batch::apply(&[r.to_array()], &[v], &mut one) {
            Ok(()) => {
                assert!(finite(&one[0]));
                for k in 0..3 {
                    assert!((one[0][k] / x - unit[k]).abs() <= T::lit(8.0) * T::epsilon(), "{r:?}: {:?} vs {unit:?}", one[0]);
                }
            }
            Err(e) => {
                errors += 1;
                assert!(matches!(&e, Error::AtIndex { source, .. } if matches!(**source, Error::Overflow { .. })), "{e}");
                assert!(unit.iter().any(|c| c.abs() * x > T::max_value() * T::lit(0.999)), "{r:?}: {unit:?}");
                assert_short(&e.to_string());
            }
        }
        let back = r.apply_inverse(r.apply([x * T::lit(0.5), -x * T::lit(0.25), T::one()]));
        assert!(((back[0] - x * T::lit(0.5)) / x).abs() <= T::lit(8.0) * T::epsilon(), "{back:?}");
    }
    assert!(errors > 0 && errors < rs.len(), "{errors}");
    // a quarter turn about z: [x, x, x] → [−x, x, x], exactly representable
    let quarter = Rotation::<T>::from_axis_angle([T::zero(), T::zero(), T::one()], T::FRAC_PI_2()).unwrap();
    let p = quarter.apply(v);
    assert!(((p[0] + x) / x).abs() <= T::lit(4.0) * T::epsilon() && ((p[1] - x) / x).abs() <= T::lit(4.0) * T::epsilon(), "{p:?}");
}
both!(apply_to_huge_vectors, apply_huge);

fn extreme_times<T: Real>() {
    let keys = randoms::<T>(15, 3);
    let max = T::max_value();
    let f64_like = T::epsilon() < T::lit(1e-10);
    let tiny = T::min_positive_value() * T::epsilon();
    let cases: Vec<Vec<T>> = vec![
        vec![T::zero(), max * T::lit(0.55), max * T::lit(0.95)],
        vec![-max * T::lit(0.95), T::zero(), max * T::lit(0.95)],
        vec![T::zero(), tiny, tiny + tiny],
        vec![T::one(), T::one() + T::epsilon(), T::one() + T::lit(2.0) * T::epsilon()],
        vec![T::zero(), T::lit(if f64_like { 1e-300 } else { 1e-40 }), T::one()],
    ];
    for (c, times) in cases.iter().enumerate() {
        let mut interps: Vec<(&str, Box<dyn Interpolator<T>>)> = vec![("Slerp", Box::new(Slerp::new(times, &keys).unwrap()))];
        // steps 1e-300 next to 1 (1e-40 next to 1 in f32): the knot equations (6Δ/h²), or
        // Squad's tangents (Δ/h), can be beyond the float range: a clear error at construction
        let uneven = |e: Error| assert!(c == 4 && matches!(e, Error::Overflow { .. }), "{times:?}: {e}");
        match Squad::new(times, &keys) {
            Ok(s) => interps.push(("Squad", Box::new(s))),
            Err(e) => uneven(e),
        }
        match RotationSpline::natural(times, &keys) {
            Ok(s) => interps.push(("RotationSpline", Box::new(s))),
            Err(e) => uneven(e),
        }
        let between: Vec<T> = times.windows(2).map(|w| w[0] * T::lit(0.5) + w[1] * T::lit(0.5)).collect();
        for (name, interp) in &interps {
            for (i, &t) in times.iter().enumerate() {
                let r = interp.rotation(t).unwrap();
                assert_eq!(r.angle_to(keys[i]), T::zero(), "{name} {times:?}: key {i}");
            }
            for &t in &between {
                let r = interp.rotation(t).unwrap();
                assert_unit(r, &format!("{name} {times:?} at {t:?}"));
            }
            for &t in times.iter().chain(&between) {
                for order in [Order::AngularVelocity, Order::AngularAcceleration] {
                    match interp.motion(t, order) {
                        Ok(m) => assert!(finite(&m.angular_velocity) && finite(&m.angular_acceleration), "{name} {times:?} at {t:?}: {m:?}"),
                        Err(e) => {
                            assert!(matches!(e, Error::Overflow { .. }), "{name} {times:?} at {t:?}: {e}");
                            assert_short(&e.to_string());
                        }
                    }
                }
            }
            // batch evaluation: finite or an error, never NaN
            let mut w = vec![[T::zero(); 3]; between.len()];
            if interp.derivatives_into(&between, Order::AngularVelocity, &mut w).is_ok() {
                assert!(w.iter().all(|w| finite(w)));
            }
        }
    }
    // keys at ±(almost max): the midpoint is the Slerp half-way point, the rate Δ/span (tiny)
    let span = [-max * T::lit(0.95), max * T::lit(0.95)];
    let two = &keys[..2];
    let want = two[0].slerp(two[1], T::lit(0.5));
    for interp in [Box::new(Slerp::new(&span, two).unwrap()) as Box<dyn Interpolator<T>>, Box::new(RotationSpline::natural(&span, two).unwrap())] {
        let mid = interp.rotation(T::zero()).unwrap();
        assert!(mid.angle_to(want) <= T::lit(4.0) * T::epsilon(), "{:?}", mid.angle_to(want));
        let w = interp.angular_velocity(T::zero()).unwrap();
        let delta = (two[1] * two[0].inverse()).to_rotvec();
        for k in 0..3 {
            let expected = delta[k].as_f64() / (0.95 * max.as_f64()) / 2.0;
            let tol = if f64_like { 1e-12 * expected.abs() + 1e-322 } else { 1e-5 * expected.abs() + 1e-44 };
            assert!((w[k].as_f64() - expected).abs() <= tol, "{w:?} vs {delta:?}/span");
        }
    }
    // subnormal steps: the rates overflow, an Overflow error (not inf)
    let s = Slerp::new(&[T::zero(), tiny], two).unwrap();
    let err = s.angular_velocity(T::zero()).unwrap_err();
    assert!(matches!(err, Error::Overflow { .. }), "{err}");
    assert!(s.rotation(tiny).unwrap() == two[1] || s.rotation(tiny).unwrap().same_rotation(two[1]));
    // sampled angular velocity with the same times: right or an error, never NaN
    let rs = randoms::<T>(16, 3);
    for times in &cases {
        let mut w = [[T::zero(); 3]; 3];
        match angular_velocity(times, &rs, Frame::World, &mut w) {
            Ok(()) => assert!(w.iter().all(|w| finite(w)), "{times:?}: {w:?}"),
            Err(e) => assert!(matches!(&e, Error::AtIndex { source, .. } if matches!(**source, Error::Overflow { .. })), "{e}"),
        }
    }
    let mut w = [[T::zero(); 3]; 2];
    angular_velocity(&span, two, Frame::World, &mut w).unwrap();
    assert!(w[0].iter().all(|c| c.abs() < T::lit(1e-300).max(T::min_positive_value() * T::lit(100.0))));
}
both!(interpolators_with_extreme_times, extreme_times);

fn integration_extreme<T: Real>() {
    let max = T::max_value();
    let tiny = T::min_positive_value() * T::epsilon();
    let w = [T::lit(0.5), T::lit(-0.25), T::one()];
    let initial = Rotation::<T>::identity();
    // subnormal steps: the identity to rounding
    let times = [T::zero(), tiny, tiny + tiny];
    let mut out = [[T::zero(); 4]; 3];
    integrate_angular_velocity(&[w; 3], &times, initial, Frame::World, &mut out).unwrap();
    assert_all_unit(&out, "subnormal steps");
    assert!(out.iter().all(|q| rot(*q).angle() <= T::lit(1e-30)));
    integrate_angular_velocity_fn(|_| w, &times, initial, Frame::Body, None, &mut out).unwrap();
    assert_all_unit(&out, "subnormal steps, fn");
    assert!(out.iter().all(|q| rot(*q).angle() <= T::lit(1e-30)));
    // huge finite steps: a rotation of a huge (meaningless but finite) angle, unit
    let times = [T::zero(), max * T::lit(0.55), max * T::lit(0.95)];
    integrate_angular_velocity(&[w; 3], &times, initial, Frame::World, &mut out).unwrap();
    assert_all_unit(&out, "huge steps");
    integrate_angular_velocity_fn(|_| w, &times, initial, Frame::World, None, &mut out).unwrap();
    assert_all_unit(&out, "huge steps, fn");
    // a step that overflows: a clear error, with short numbers
    let span = [-max * T::lit(0.95), max * T::lit(0.95)];
    let mut two = [[T::zero(); 4]; 2];
    for err in [
        integrate_angular_velocity(&[w; 2], &span, initial, Frame::World, &mut two).unwrap_err(),
        integrate_angular_velocity_fn(|_| w, &span, initial, Frame::World, Some(max * T::lit(0.5)), &mut two).unwrap_err(),
    ] {
        assert!(matches!(err, Error::Overflow { .. }), "{err}");
        assert!(err.to_string().contains("times[1]"), "{err}");
        assert_short(&err.to_string());
    }
    // max_step messages
    for m in [-max, tiny] {
        let err = integrate_angular_velocity_fn(|_| w, &[T::zero(), T::one()], initial, Frame::World, Some(m), &mut two).unwrap_err();
        assert_short(&err.to_string());
    }
}
both!(integration_with_extreme_times, integration_extreme);

// ---------------------------------------------------------------------------------------
// 4. valid extreme input is accepted

fn orthogonalize_extreme<T: Real>() {
    let big = T::max_value() * T::lit(0.6);
    let z = T::zero();
    for d in [[big, T::one(), T::one()], [big, big, big], [T::lit(1e-30), T::lit(1e-30), T::lit(2e-30)]] {
        let m = [[d[0], z, z], [z, d[1], z], [z, z, d[2]]];
        let r = Rotation::from_matrix_orthogonalized(m).unwrap();
        assert_eq!(r, Rotation::identity(), "{d:?}");
    }
    let tiny = T::min_positive_value() * T::epsilon();
    let m = [[tiny, z, z], [z, tiny, z], [z, z, tiny]];
    assert_eq!(Rotation::from_matrix_orthogonalized(m).unwrap(), Rotation::identity());
    // a scaled rotation, huge: its rotation
    let r = Rotation::<T>::from_rotvec([0.3, -1.0, 2.0].map(T::lit)).unwrap();
    let m = r.to_matrix().map(|row| row.map(|c| c * big));
    assert!(Rotation::from_matrix_orthogonalized(m).unwrap().angle_to(r) <= T::lit(8.0) * T::epsilon());
    // the checked form still says "not a rotation", with short numbers
    let err = Rotation::from_matrix([[big, z, z], [z, T::one(), z], [z, z, T::one()]]).unwrap_err();
    assert!(matches!(err, Error::NotARotation { .. }), "{err}");
    assert_short(&err.to_string());
}
both!(orthogonalize_hugely_scaled_matrices, orthogonalize_extreme);

fn mean_weights<T: Real>() {
    let rs = randoms::<T>(17, 2);
    let plain = Rotation::mean(&rs, None).unwrap();
    let huge = T::max_value() * T::lit(0.6);
    let tiny = T::min_positive_value() * T::epsilon();
    for w in [[huge, huge], [tiny, tiny], [T::max_value(), T::max_value()]] {
        let m = Rotation::mean(&rs, Some(&w)).unwrap();
        assert_unit(m, "mean with extreme weights");
        assert!(m.angle_to(plain) <= T::lit(4.0) * T::epsilon(), "{w:?}: {:?}", m.angle_to(plain));
    }
    let mut out = [[T::zero(); 4]];
    batch::mean(&arrays(&rs), Some(&[huge, huge]), &mut out).unwrap();
    assert!(rot(out[0]).angle_to(plain) <= T::lit(4.0) * T::epsilon());
    // bad weights name the index
    let three = randoms::<T>(18, 3);
    for (w, index, kind) in [
        ([T::lit(0.5), -T::one(), T::lit(0.5)], "weights[1] = -1", "negative"),
        ([T::lit(0.5), T::nan(), T::lit(0.5)], "weights[1] = NaN", "nan"),
        ([T::lit(0.5), T::one(), T::infinity()], "weights[2] = inf", "inf"),
    ] {
        let msg = Rotation::mean(&three, Some(&w)).unwrap_err().to_string();
        assert!(msg.contains(index), "{kind}: {msg}");
        assert!(msg.contains("weights"), "{msg}");
    }
    let msg = Rotation::mean(&three, Some(&[T::zero(); 3])).unwrap_err().to_string();
    assert!(msg.contains("zero"), "{msg}");
    let msg = Rotation::mean(&three, Some(&[T::one(), -huge, T::one()])).unwrap_err().to_string();
    assert_short(&msg);
}
both!(mean_with_extreme_weights, mean_weights);

fn align_extreme<T: Real>() {
    let truth = Rotation::<T>::from_rotvec([0.2, -1.0, 2.5].map(T::lit)).unwrap();
    let b: Vec<[T; 3]> = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.3, 0.2, -1.0], [-0.5, 0.1, 0.4]].iter().map(|v| v.map(T::lit)).collect();
    let a: Vec<[T; 3]> = b.iter().map(|&v| truth.apply(v)).collect();
    let (plain, _) = Rotation::align_vectors(&a, &b, None).unwrap();
    let huge = T::max_value() * T::lit(0.6);
    let tiny = T::min_positive_value() * T::epsilon();
    let tol = T::lit(8.0) * T::epsilon();
    // huge and subnormal weights
    for w in [[huge; 4], [tiny; 4], [huge, huge, T::one(), T::zero()]] {
        let (r, rssd) = Rotation::align_vectors(&a, &b, Some(&w)).unwrap();
        assert_unit(r, "align_vectors, extreme weights");
        assert!(r.angle_to(truth) <= tol, "{w:?}: {:?}", r.angle_to(truth));
        assert!(rssd.is_finite());
    }
    // huge and tiny vectors (a and b scaled differently)
    let big_scale = T::lit(if T::epsilon() < T::lit(1e-10) { 1e300 } else { 1e36 });
    let small_scale = T::lit(if T::epsilon() < T::lit(1e-10) { 1e-300 } else { 1e-36 });
    for (sa, sb) in [(big_scale, big_scale), (big_scale, T::one()), (small_scale, big_scale), (small_scale, small_scale)] {
        let aa: Vec<[T; 3]> = a.iter().map(|v| v.map(|c| c * sa)).collect();
        let bb: Vec<[T; 3]> = b.iter().map(|v| v.map(|c| c * sb)).collect();
        let (r, rssd) = Rotation::align_vectors(&aa, &bb, None).unwrap();
        assert!(r.angle_to(truth) <= tol, "{sa:?} {sb:?}: {:?}", r.angle_to(truth));
        assert!(r.angle_to(plain) <= tol);
        assert!(rssd.is_finite(), "{sa:?} {sb:?}");
        // with huge weights as well, the rssd (the rounding of R times |a| √w) can be beyond
        // the largest float: then an Overflow error naming it, never inf
        match Rotation::align_vectors(&aa, &bb, Some(&[huge; 4])) {
            Ok((r, rssd)) => assert!(r.angle_to(truth) <= tol && rssd.is_finite()),
            Err(e) => {
                assert!(matches!(e, Error::Overflow { .. }) && e.to_string().contains("rssd"), "{e}");
                assert!(sa == big_scale || sb == big_scale, "{sa:?} {sb:?}: {e}");
                assert_short(&e.to_string());
            }
        }
    }
    // errors name the element
    let e3: Vec<[T; 3]> = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].iter().map(|v| v.map(T::lit)).collect();
    let msg = Rotation::align_vectors(&e3, &e3, Some(&[T::lit(0.5), T::lit(-2.0), T::lit(0.5)])).unwrap_err().to_string();
    assert!(msg.contains("weights[1] = -2"), "{msg}");
    let mut bad = e3.clone();
    bad[2][1] = T::nan();
    let msg = Rotation::align_vectors(&e3, &bad, None).unwrap_err().to_string();
    assert!(msg.contains("b[2]"), "{msg}");
    bad[2][1] = T::infinity();
    let msg = Rotation::align_vectors(&bad, &e3, None).unwrap_err().to_string();
    assert!(msg.contains("a[2]"), "{msg}");
    assert_short(&msg);
}
both!(align_vectors_with_extreme_data, align_extreme);

// ---------------------------------------------------------------------------------------
// 5. error messages print numbers short

#[test]
fn error_messages_print_numbers_short() {
    let keys = [Rotation::<f64>::identity(); 2];
    let msgs = [
        Slerp::new(&[1e308, 0.0], &keys).unwrap_err().to_string(),
        Slerp::new(&[0.0, 1.0], &keys).unwrap().rotation(1e308).unwrap_err().to_string(),
        Slerp::new(&[0.0, 1.0], &keys).unwrap().rotation(-1e300).unwrap_err().to_string(),
        Slerp::new(&[0.0, 1.0], &keys).unwrap().motion_on_segment(0, 5e-324 + 2.0, Order::Rotation).unwrap_err().to_string(),
        angular_velocity(&[1e308, 0.0, 1.0], &[Rotation::identity(); 3], Frame::World, &mut [[0.0; 3]; 3]).unwrap_err().to_string(),
        integrate_angular_velocity(&[[1.0; 3]; 2], &[1e308, 0.0], Rotation::identity(), Frame::World, &mut [[0.0; 4]; 2])
            .unwrap_err()
            .to_string(),
        Rotation::from_quaternion(Quaternion::new(1e308, f64::INFINITY, 0.0, 0.0)).unwrap_err().to_string(),
        Rotation::from_matrix([[1e308, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).unwrap_err().to_string(),
        algebra::div_real(&[[1.0; 4]], &[f64::INFINITY], &mut [[0.0; 4]]).unwrap_err().to_string(),
        algebra::exp(&[[1.7e308; 4]], &mut [[0.0; 4]]).unwrap_err().to_string(),
        Rotation::mean(&[Rotation::identity(); 2], Some(&[1.0, -1e308])).unwrap_err().to_string(),
        RotationSpline::new(&[-1e308, 1e308], &keys, quatkit::trajectory::Boundary::AngularAcceleration([1e308, 0.0, 0.0]), quatkit::trajectory::Boundary::Natural)
            .map(|_| ())
            .unwrap_err()
            .to_string(),
    ];
    for msg in &msgs {
        assert_short(msg);
        assert!(msg.len() < 400, "{msg}");
    }
    assert!(msgs[0].contains("times[0] = 1e308"), "{}", msgs[0]);
    assert!(msgs[1].contains("time 1e308 is outside the keyframe range [0, 1]"), "{}", msgs[1]);
    assert!(msgs[2].contains("-1e300"), "{}", msgs[2]);
    assert!(msgs[6].contains("1e308"), "{}", msgs[6]);
}

/// `ln` of a quaternion whose vector part is subnormal: the direction is taken before the
/// angle is applied (`angle / ‖v‖` overflows), so the answer is finite: `[ln‖q‖, (π/2) v̂]`.
#[test]
fn ln_of_a_subnormal_vector_part_is_finite() {
    let q = quatkit::Quaternion::new(0.0, 5e-324, 0.0, 0.0f64).ln();
    assert_eq!(q.to_array(), [(5e-324f64).ln(), std::f64::consts::FRAC_PI_2, 0.0, 0.0]);
    let q = quatkit::Quaternion::new(0.0, 1e-45, 1e-45, 0.0f32).ln();
    assert!(q.to_array().iter().all(|c| c.is_finite()), "{q:?}");
    assert!((q.x - std::f32::consts::FRAC_PI_2 * std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6, "{q:?}");
}
