//! Property-based tests (proptest) on random and adversarial inputs: angles near 0 and π,
//! nearly equal and nearly opposite rotations, tiny vectors, gimbal lock. Every property is
//! one generic function run for `f32` and for `f64` (`float32::…`, `float64::…`), and every
//! bound is in units of the type's epsilon ε (`eps::<T>(k)` = k ε).

mod common;
use common::strategies::{axis, eps, hard_angle, quaternion, rotation, uniform, vector};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use quatkit::{Quaternion, Real, Rotation};

type Outcome = Result<(), TestCaseError>;

fn norm3<T: Real>(v: [T; 3]) -> T {
    T::norm_of(&v)
}

fn dist3<T: Real>(a: [T; 3], b: [T; 3]) -> T {
    norm3([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

fn apply_preserves_length_and_all_forms_agree<T: Real>(r: Rotation<T>, p: [T; 3]) -> Outcome {
    // Every form is linear in p, so its rounding error is relative to |p|: the two-cross-product
    // form rounds to ≤ 2 ε of |p| on the mpmath vectors (f64); adversarial search near π finds
    // ~6 ε. Bound 10 ε |p|; the matrix product (9 more roundings) gets 2×, and apply_inverse
    // after apply (two rotations) 4×.
    let a = r.apply(p);
    let scale = eps::<T>(10.0) * norm3(p);
    within!((norm3(a) - norm3(p)).abs(), scale, "length");
    within!(dist3(a, r.apply_sandwich(p).vector()), scale, "sandwich");
    within!(dist3(a, r.apply_expanded(p)), scale, "expanded");
    let m = r.to_matrix();
    let mp: [T; 3] = core::array::from_fn(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2]);
    within!(dist3(a, mp), scale + scale, "matrix");
    within!(dist3(r.apply_inverse(a), p), scale * T::lit(4.0), "inverse");
    Ok(())
}

fn composition_is_rotation_after_rotation<T: Real>(r1: Rotation<T>, r0: Rotation<T>, p: [T; 3]) -> Outcome {
    // The product rounds r1 r0 to ~2 ε, and three applies round to ≤ ~6 ε of |p| each (see
    // above; seen ≤ 8.1 ε in all): 16 ε |p|.
    within!(dist3((r1 * r0).apply(p), r1.apply(r0.apply(p))), eps::<T>(16.0) * norm3(p), "composition");
    // r r* = 1 up to the rounding of the product (4 terms): its angle is ≤ 2 |v| ≤ 4.5 ε.
    within!((r0 * r0.inverse()).angle(), eps::<T>(4.5), "r r^-1");
    Ok(())
}

fn matrix_round_trip<T: Real>(r: Rotation<T>) -> Outcome {
    // tests/accuracy.rs holds 1e-15 rad = 4.5 ε over 1e5 rotations (f64, worst seen 4.0 ε);
    // the entries of R round to ~2.6 ε and proptest's wider search finds ~4.7 ε: bound 7 ε.
    let back = Rotation::from_matrix(r.to_matrix()).unwrap();
    within!(r.angle_to(back), eps::<T>(7.0), "q -> R -> q");
    prop_assert!(back.quaternion().w >= T::zero());
    Ok(())
}

fn orthogonalize_recovers_a_perturbed_rotation<T: Real>(r: Rotation<T>, noise: [T; 9]) -> Outcome {
    // Entry noise of 1e-3 moves the nearest rotation by about that much: 1e-2 is generous.
    // Orthogonalizing an orthogonal matrix again changes it only by rounding: 45 ε.
    let mut m = r.to_matrix();
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = m[i][j] + noise[3 * i + j];
        }
    }
    let o = Rotation::from_matrix_orthogonalized(m).unwrap();
    prop_assert!(o.angle_to(r) < T::lit(1e-2));
    let o2 = Rotation::from_matrix_orthogonalized(o.to_matrix()).unwrap();
    within!(o2.angle_to(o), eps::<T>(45.0), "orthogonalize twice");
    Ok(())
}

fn rotvec_round_trip<T: Real>(r: Rotation<T>) -> Outcome {
    let v = r.to_rotvec();
    within!(norm3(v), T::PI() * (T::one() + eps::<T>(4.0)), "|v| <= pi");
    // Exp and Log are each within ~1 ε of the exact maps (tests/accuracy.rs); near π an ulp of
    // |v| (2 ε π) moves the rotation by as much, so the round trip gets twice that: 9 ε.
    let back = Rotation::from_rotvec(v).unwrap();
    within!(back.angle_to(r), eps::<T>(9.0), "log -> exp");
    // |v| is the rotation angle, to a few roundings of it.
    within!((norm3(v) - r.angle()).abs(), eps::<T>(4.5) * (T::one() + r.angle()), "|v| = angle");
    Ok(())
}

fn angle_between_nearly_equal_and_nearly_opposite<T: Real>(r: Rotation<T>, a: [T; 3], e: T, flip: bool) -> Outcome {
    // r and r s (s by 10^e about a) are 10^e apart; r s is rounded to ~2 ε, which moves it by
    // up to ~4 ε: bound 9 ε absolute (angle_to itself keeps relative accuracy, as the mpmath
    // vectors check). Near π the angle comes from the scalar part: 18 ε.
    let small = T::lit(10.0).powf(e);
    let s = Rotation::from_axis_angle(a, small).unwrap();
    let near = r * s;
    let near = if flip { Rotation::from_quaternion_unchecked(-near.quaternion()) } else { near };
    within!((r.angle_to(near) - small).abs(), eps::<T>(9.0), "nearly equal");
    prop_assert_eq!(r.angle_to(near), near.angle_to(r));
    let opposite = r * Rotation::from_axis_angle(a, T::PI() - small).unwrap();
    within!((r.angle_to(opposite) - (T::PI() - small)).abs(), eps::<T>(18.0), "nearly opposite");
    Ok(())
}

fn slerp_is_unit_constant_speed_and_shortest<T: Real>(r0: Rotation<T>, a: [T; 3], t: T, h: T, flip: bool) -> Outcome {
    let r1 = r0 * Rotation::from_axis_angle(a, t).unwrap();
    let r1 = if flip { Rotation::from_quaternion_unchecked(-r1.quaternion()) } else { r1 };
    let total = r0.angle_to(r1);
    let s = r0.slerp(r1, h);
    // |s| is 1 to the rounding of a normalised 4-vector: 4 ε.
    within!(s.norm_error().abs(), eps::<T>(4.0), "|slerp| = 1");
    // Constant speed: the angles to both ends are h and 1 − h of the total, each to the
    // rounding of s, of r1 and of the products (~4 ε each): 9 ε.
    within!((r0.angle_to(s) - h * total).abs(), eps::<T>(9.0), "angle(r0, s) = h total");
    within!((s.angle_to(r1) - (T::one() - h) * total).abs(), eps::<T>(9.0), "angle(s, r1) = (1-h) total");
    prop_assert_eq!(r0.slerp(r1, T::zero()), r0);
    within!(r0.slerp(r1, T::one()).angle_to(r1), eps::<T>(4.5), "slerp(1) = r1");
    // The two forms round differently, ≤ ~4.5 ε each from the exact slerp (the mpmath
    // vectors, f64), so they differ by up to ~9 ε (seen 6.9 ε): 12 ε.
    within!(s.angle_to(r0.slerp_power(r1, h)), eps::<T>(12.0), "midpoint = power form");
    let n = r0.nlerp(r1, h);
    within!(n.norm_error().abs(), eps::<T>(4.0), "|nlerp| = 1");
    within!(r0.angle_to(n), total + eps::<T>(4.5), "nlerp stays on the short arc");
    Ok(())
}

fn canonical_form_is_unique<T: Real>(r: Rotation<T>) -> Outcome {
    let c = r.canonical();
    let m = Rotation::from_quaternion_unchecked(-r.quaternion()).canonical();
    prop_assert_eq!(c, m);
    prop_assert!(c.same_rotation(r));
    prop_assert!(c.quaternion().w >= T::zero());
    Ok(())
}

fn quaternion_algebra<T: Real>(a: Quaternion<T>, b: Quaternion<T>, c: Quaternion<T>) -> Outcome {
    // Each product rounds every component to ~2 ε of |a||b|; two products and a sum or a
    // difference add a few of those: 45 ε of |a||b||c| (plus 45 ε absolute for tiny inputs).
    let tol = eps::<T>(45.0) * (T::one() + a.norm() * b.norm() * c.norm());
    within!(((a * b) * c - a * (b * c)).norm(), tol, "associativity");
    within!(((a + b) * c - (a * c + b * c)).norm(), tol, "distributivity");
    within!(((a * b).norm() - a.norm() * b.norm()).abs(), eps::<T>(45.0) * (T::one() + a.norm() * b.norm()), "|ab| = |a||b|");
    within!(((a * b).conj() - b.conj() * a.conj()).norm(), tol, "(ab)* = b* a*");
    if a.norm() > T::lit(1e-3) {
        let inv = a.inverse().unwrap();
        within!((a * inv - Quaternion::identity()).norm(), eps::<T>(45.0), "a a^-1 = 1");
        within!((a.ln().exp() - a).norm(), eps::<T>(45.0) * (T::one() + a.norm()), "exp(ln a) = a");
    }
    Ok(())
}

for_f32_and_f64! {
    cases = 512;
    apply_preserves_length_and_all_forms_agree(r in rotation::<T>(), p in vector::<T>());
    composition_is_rotation_after_rotation(r1 in rotation::<T>(), r0 in rotation::<T>(), p in vector::<T>());
    matrix_round_trip(r in rotation::<T>());
    orthogonalize_recovers_a_perturbed_rotation(r in rotation::<T>(), noise in prop::array::uniform9(uniform::<T>(-1e-3, 1e-3)));
    rotvec_round_trip(r in rotation::<T>());
    angle_between_nearly_equal_and_nearly_opposite(r in rotation::<T>(), a in axis::<T>(), e in uniform::<T>(-12.0, -1.0), flip in any::<bool>());
    slerp_is_unit_constant_speed_and_shortest(r0 in rotation::<T>(), a in axis::<T>(), t in hard_angle::<T>(), h in uniform::<T>(0.0, 1.0), flip in any::<bool>());
    canonical_form_is_unique(r in rotation::<T>());
    quaternion_algebra(a in quaternion::<T>(), b in quaternion::<T>(), c in quaternion::<T>());
}
