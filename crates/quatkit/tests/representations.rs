//! Euler angles, MRP, Gibbs vectors, shortest arcs, Wahba's problem and the mean: properties
//! on random and adversarial inputs (the mpmath comparisons are in accuracy_estimates.rs).
//! Every property is one generic function run for `f32` and for `f64` (`float32::…`,
//! `float64::…`), and every bound is in units of the type's epsilon ε (`eps::<T>(k)` = k ε).

mod common;
use common::strategies::{axis, eps, rotation, uniform, vec3};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use quatkit::{Real, Rotation};
use std::f64::consts::PI;

type Outcome = Result<(), TestCaseError>;

fn norm3<T: Real>(v: [T; 3]) -> T {
    T::norm_of(&v)
}

/// The 24 Euler sequences: extrinsic (lower case) and intrinsic (upper case), Tait–Bryan and
/// proper.
const SEQUENCES: [&str; 24] = [
    "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz", "XYZ", "XZY", "YXZ", "YZX", "ZXY",
    "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
];

fn mrp_round_trip_and_shadow<T: Real>(r: Rotation<T>) -> Outcome {
    let p = r.to_mrp();
    // |p| = tan(θ/4) ≤ 1, to the rounding of p: 4 ε.
    within!(norm3(p), T::one() + eps::<T>(4.0), "|p| <= 1");
    // each direction is within a few ε of the exact map (accuracy_estimates.rs); a round trip
    // near π adds them up to ~5 ε: bound 9 ε.
    within!(Rotation::from_mrp(p).unwrap().angle_to(r), eps::<T>(9.0), "MRP round trip");
    // The shadow set −p/|p|² is the same rotation (while |p|² is a normal number).
    let n2 = p.iter().fold(T::zero(), |s, &x| s + x * x);
    if n2 > T::min_positive_value() {
        let shadow = p.map(|x| -x / n2);
        within!(Rotation::from_mrp(shadow).unwrap().angle_to(r), eps::<T>(9.0), "shadow");
    }
    // |p| = tan(θ/4), to a few roundings of each side: 4.5 ε (1 + |p|).
    within!((norm3(p) - (r.angle() / T::lit(4.0)).tan()).abs(), eps::<T>(4.5) * (T::one() + norm3(p)), "tan(theta/4)");
    Ok(())
}

fn gibbs_round_trip<T: Real>(r: Rotation<T>) -> Outcome {
    match r.to_gibbs() {
        Ok(g) => {
            // g = v/w is exact to a rounding even when w is tiny and |g| huge; back to the
            // rotation to the same ~5 ε as the MRP round trip: 9 ε.
            let back = Rotation::from_gibbs(g).unwrap();
            within!(back.angle_to(r), eps::<T>(9.0), "Gibbs round trip");
        }
        Err(_) => prop_assert_eq!(r.quaternion().w, T::zero()),
    }
    Ok(())
}

fn euler_round_trip_at_and_near_gimbal_lock<T: Real>(seq: &'static str, a0: T, a2: T, k: usize, side: bool, r: Rotation<T>) -> Outcome {
    // The middle angle at a lock ∓ δ, δ ∈ {0, ε, 4ε, √ε, 1e-3, 0.3} (approached from inside the
    // canonical range), and a random rotation. quaternion -> angles -> quaternion is exact to
    // rounding at every distance from the lock (tests/euler.rs: ≤ 4.5 ε for f64; seen up to
    // 6.4 ε for f32, whose sin, cos and atan2 round to ~1 ε each): bound 12 ε.
    let proper = seq.as_bytes()[0].eq_ignore_ascii_case(&seq.as_bytes()[2]);
    let delta = [T::zero(), T::epsilon(), eps::<T>(4.0), T::epsilon().sqrt(), T::lit(1e-3), T::lit(0.3)][k];
    let mid = match (proper, side) {
        (true, false) => delta,
        (true, true) => T::PI() - delta,
        (false, false) => T::FRAC_PI_2() - delta,
        (false, true) => -T::FRAC_PI_2() + delta,
    };
    for r in [Rotation::from_euler(seq, &[a0, mid, a2]).unwrap(), r] {
        let e = r.to_euler(seq).unwrap();
        let back = Rotation::from_euler(seq, &e.angles).unwrap();
        within!(back.angle_to(r), eps::<T>(12.0), "Euler round trip");
        let m = e.angles[1];
        if proper {
            prop_assert!(m >= T::zero() && m <= T::PI(), "{seq}: middle angle {m:?}");
        } else {
            prop_assert!(m.abs() <= T::FRAC_PI_2(), "{seq}: middle angle {m:?}");
        }
        // The outer angles are documented in (−π, π]. One ulp of slack: the core's `wrap`
        // (src/convert/euler.rs) maps exactly −π_f64 to π_f64 + 1 ulp (3.1415926535897936), e.g.
        // for "yxz" of q = [7.450580658156167e-9, 1, 0, 0], whose third angle comes out so.
        let outer = T::PI() * (T::one() + T::epsilon());
        prop_assert!(e.angles[0].abs() <= outer && e.angles[2].abs() <= outer, "{seq}: {:?}", e.angles);
    }
    Ok(())
}

fn shortest_arc_maps_a_to_b<T: Real>(a: [T; 3], r: Rotation<T>, sa: T, sb: T) -> Outcome {
    let a = a.map(|x| x * T::lit(10.0).powf(sa));
    let b = r.apply(a).map(|x| x * T::lit(10.0).powf(sb));
    let arc = Rotation::from_two_vectors(a, b).unwrap();
    let (ua, ub) = (a.map(|x| x / norm3(a)), b.map(|x| x / norm3(b)));
    let got = arc.apply(ua);
    // R â = b̂ to the rounding of the arc (~2 ε), of apply (~2 ε) and of the normalised
    // inputs (~1 ε each): 18 ε.
    within!(norm3([got[0] - ub[0], got[1] - ub[1], got[2] - ub[2]]), eps::<T>(18.0), "R a = b");
    // The smallest such rotation: its angle is the angle between a and b, computed here from
    // the rounded â, b̂ with atan2(|â × b̂|, â·b̂) (accurate at every angle; seen ≤ 4 ε): 16 ε.
    let cross = [ua[1] * ub[2] - ua[2] * ub[1], ua[2] * ub[0] - ua[0] * ub[2], ua[0] * ub[1] - ua[1] * ub[0]];
    let angle = norm3(cross).atan2(ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2]);
    within!((arc.angle() - angle).abs(), eps::<T>(16.0), "angle = angle(a, b)");
    // Its axis is perpendicular to a: from_two_vectors takes it from a × b of the exact inputs
    // (a compensated cross product, each component to ~1 ε), so k·â is the rounding of k and
    // of â, also for nearly (anti)parallel a and b (seen ≤ 1.3 ε): 8 ε. (No axis at angle 0.)
    if arc.angle() > T::zero() {
        let (k, _) = arc.to_axis_angle();
        within!((k[0] * ua[0] + k[1] * ua[1] + k[2] * ua[2]).abs(), eps::<T>(8.0), "axis ⊥ a");
    }
    Ok(())
}

fn wahba_recovers_the_rotation<T: Real>(truth: Rotation<T>, b: Vec<[T; 3]>, w: Vec<T>) -> Outcome {
    // three spread-out vectors first keep the problem well-conditioned (the error of any
    // method grows as the vectors approach a line)
    let lit = T::lit;
    let spread = [[lit(1.0), lit(0.1), lit(0.0)], [lit(0.0), lit(1.0), lit(-0.2)], [lit(0.3), lit(0.0), lit(1.0)]];
    let b: Vec<[T; 3]> = spread.into_iter().chain(b).collect();
    let a: Vec<[T; 3]> = b.iter().map(|&v| truth.apply(v)).collect();
    let weights = &w[..b.len()];
    match Rotation::align_vectors(&a, &b, Some(weights)) {
        Ok((r, rssd)) => {
            // The q-method alone is off by ε‖K‖/(λ1 − λ2); the Gauss–Newton polish on the
            // residuals brings it to rounding level (seen ≤ 5 ε with random extra vectors and
            // weights): 16 ε.
            within!(r.angle_to(truth), eps::<T>(16.0), "rotation");
            // a = R b is itself rounded: ~2 ε |b| per vector, |b| ≤ 3.5, weights ≤ 3, up to
            // 14 vectors: bound 225 ε.
            within!(rssd, eps::<T>(225.0), "rssd");
        }
        Err(e) => prop_assert!(matches!(e, quatkit::Error::NotUnique { .. }), "{e}"),
    }
    Ok(())
}

fn mean_ignores_signs_and_is_a_fixed_point<T: Real>(r: Rotation<T>, spread: Vec<[T; 3]>, flips: Vec<bool>) -> Outcome {
    let rs: Vec<Rotation<T>> = spread.iter().map(|&v| r * Rotation::from_rotvec(v).unwrap()).collect();
    let flipped: Vec<Rotation<T>> =
        rs.iter().zip(&flips).map(|(q, &f)| if f { Rotation::from_quaternion_unchecked(-q.quaternion()) } else { *q }).collect();
    // The sign of an input does not enter M = Σ q qᵀ at all: the same result to rounding, 4.5 ε.
    let m = Rotation::mean(&rs, None).unwrap();
    within!(m.angle_to(Rotation::mean(&flipped, None).unwrap()), eps::<T>(4.5), "sign invariance");
    // The inputs are within 0.1 √3 of r (plus the rounding of the spread to T), and so is
    // their mean.
    within!(m.angle_to(r), T::lit(0.1 * 3f64.sqrt()) + eps::<T>(8.0), "near the inputs");
    // The mean of copies of r is r, to the rounding of M = N r rᵀ and of its eigenvector
    // (seen ≤ 4.1 ε): 8 ε.
    let same = vec![r; spread.len()];
    within!(Rotation::mean(&same, None).unwrap().angle_to(r), eps::<T>(8.0), "fixed point");
    Ok(())
}

for_f32_and_f64! {
    cases = 512;
    mrp_round_trip_and_shadow(r in rotation::<T>());
    gibbs_round_trip(r in rotation::<T>());
    euler_round_trip_at_and_near_gimbal_lock(
        seq in prop::sample::select(&SEQUENCES[..]),
        a0 in uniform::<T>(-PI, PI),
        a2 in uniform::<T>(-PI, PI),
        k in 0usize..6,
        side in any::<bool>(),
        r in rotation::<T>(),
    );
    shortest_arc_maps_a_to_b(a in axis::<T>(), r in rotation::<T>(), sa in uniform::<T>(-5.0, 5.0), sb in uniform::<T>(-5.0, 5.0));
    wahba_recovers_the_rotation(
        truth in rotation::<T>(),
        b in prop::collection::vec(vec3::<T>(-2.0, 2.0), 3..12),
        w in prop::collection::vec(uniform::<T>(0.1, 3.0), 15),
    );
    mean_ignores_signs_and_is_a_fixed_point(
        r in rotation::<T>(),
        spread in prop::collection::vec(vec3::<T>(-0.1, 0.1), 1..20),
        flips in prop::collection::vec(any::<bool>(), 20),
    );
}

/// The batch form is the scalar method, element by element, for every one of the 24 sequences;
/// a non-finite angle is the scalar method's error at the lowest such element.
#[test]
fn batch_euler_is_the_scalar_method() {
    use quatkit::batch;
    use quatkit::convert::euler::EulerSequence;
    let angles: Vec<f64> = (0..3 * 40).map(|k| (k as f64 * 0.737).sin() * 4.0).collect();
    for name in SEQUENCES {
        let seq = EulerSequence::parse(name).unwrap();
        let mut out = vec![[0.0; 4]; 40];
        batch::from_euler(seq, &angles, &mut out[..]).unwrap();
        for (i, q) in out.iter().enumerate() {
            // the lane kernel's sines and cosines are within 1.5 ulp of libm's (tests/simd.rs
            // compares the levels); at the scalar level the results are the same bits
            let want = Rotation::from_euler_seq(seq, &angles[3 * i..3 * i + 3]).unwrap().to_array();
            assert!((0..4).all(|k| (q[k] - want[k]).abs() <= 3.0 * f64::EPSILON), "{name} element {i}: {q:?} vs {want:?}");
        }
        let mut bad = angles.clone();
        bad[3 * 7 + 1] = f64::NAN;
        bad[3 * 9] = f64::INFINITY;
        let err = batch::from_euler(seq, &bad, &mut out[..]).unwrap_err();
        assert_eq!(err.index(), Some(7));
        assert_eq!(err, Rotation::from_euler_seq(seq, &bad[21..24]).unwrap_err().at(7));
    }
}
