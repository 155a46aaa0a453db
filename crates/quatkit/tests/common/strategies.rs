//! proptest strategies shared by the property tests, generic over the float type `T` (`f32`
//! or `f64`), and the harness that runs one property for both types.
//!
//! Random values are drawn in `f64` and rounded to `T`; the values that stress the formulas
//! (angles near 0 and π, tiny vectors, gimbal lock) are built in `T` from `T`'s own π,
//! epsilon and smallest normal number, so that they are as close to the singularity as `T`
//! can get.

use proptest::prelude::*;
use quatkit::{Quaternion, Real, Rotation};
use std::f64::consts::PI;

/// `k` units of `T`'s epsilon (`2^-23` for `f32`, `2^-52` for `f64`): the unit every bound of
/// the property tests is stated in.
pub fn eps<T: Real>(k: f64) -> T {
    T::lit(k) * T::epsilon()
}

/// log10 of `T`'s smallest positive normal number (-37.9 for `f32`, -307.7 for `f64`).
fn log10_min_positive<T: Real>() -> f64 {
    T::min_positive_value().as_f64().log10()
}

/// log10 of `T`'s epsilon (-6.9 for `f32`, -15.7 for `f64`).
fn log10_eps<T: Real>() -> f64 {
    T::epsilon().as_f64().log10()
}

/// Uniform in `[lo, hi)`, drawn in `f64` and rounded to `T`.
pub fn uniform<T: Real>(lo: f64, hi: f64) -> impl Strategy<Value = T> + Clone {
    (lo..hi).prop_map(T::lit)
}

/// `10^e` for `e` uniform in `[lo, hi)`, rounded to `T`.
pub fn pow10<T: Real>(lo: f64, hi: f64) -> impl Strategy<Value = T> + Clone {
    (lo..hi).prop_map(|e| T::lit(10f64.powf(e)))
}

/// A 3-vector with components uniform in `[lo, hi)`.
pub fn vec3<T: Real>(lo: f64, hi: f64) -> impl Strategy<Value = [T; 3]> {
    prop::array::uniform3(lo..hi).prop_map(|v| v.map(T::lit))
}

/// A quaternion with components uniform in `[-10, 10)` (not unit).
pub fn quaternion<T: Real>() -> impl Strategy<Value = Quaternion<T>> {
    prop::array::uniform4(-10.0f64..10.0).prop_map(|q| Quaternion::from_array(q.map(T::lit)))
}

/// A rotation axis: any non-negligible vector in the unit cube.
pub fn axis<T: Real>() -> impl Strategy<Value = [T; 3]> {
    prop::array::uniform3(-1.0f64..1.0)
        .prop_filter("non-zero axis", |a| a.iter().map(|x| x * x).sum::<f64>() > 1e-6)
        .prop_map(|a| a.map(T::lit))
}

/// Angles that stress the formulas: tiny (down to `T`'s smallest normal number), `π_T − δ`
/// with δ from `T`'s epsilon to 1e-2, exactly `T`'s π, and ordinary ones in `[0, π]`.
pub fn hard_angle<T: Real>() -> impl Strategy<Value = T> {
    prop_oneof![
        pow10::<T>(log10_min_positive::<T>(), -4.0),
        (log10_eps::<T>()..-2.0).prop_map(|e| T::PI() - T::lit(10f64.powf(e))),
        Just(T::PI()),
        uniform::<T>(0.0, PI),
    ]
}

/// A point to rotate: components in `[-10, 10)`, or a vector of the unit cube scaled by a
/// tiny `10^e` (down to 1e8 times `T`'s smallest normal number, so that no intermediate is
/// subnormal).
pub fn vector<T: Real>() -> impl Strategy<Value = [T; 3]> {
    prop_oneof![
        3 => vec3::<T>(-10.0, 10.0),
        1 => (axis::<f64>(), (log10_min_positive::<T>() + 8.0)..-4.0)
            .prop_map(|(d, e)| d.map(|x| T::lit(x * 10f64.powf(e)))),
    ]
}

/// Chosen rotations at and next to the singularities of the formulas, built in `T`:
/// the identity, angles of ε, √ε, π − √ε, π − 4ε, π − ε and exactly π (`w = 0`) about
/// coordinate and oblique axes, rotation vectors of the smallest normal length, and Euler
/// triples at and ε away from gimbal lock (Tait–Bryan `ZYX`, `xyz` with the middle angle at
/// ±π/2; proper `ZXZ`, `yxy` with the middle angle at 0 and π).
pub fn chosen_rotations<T: Real>() -> Vec<Rotation<T>> {
    let e = T::epsilon();
    let pi = T::PI();
    let half_pi = T::FRAC_PI_2();
    let lit = T::lit;
    let axes: [[T; 3]; 5] = [
        [T::one(), T::zero(), T::zero()],
        [T::zero(), T::one(), T::zero()],
        [T::zero(), T::zero(), T::one()],
        [T::one(), T::one(), T::zero()],
        [lit(0.3), lit(-0.5), lit(0.8)],
    ];
    let angles = [e, e.sqrt(), lit(1e-3), half_pi, pi - e.sqrt(), pi - lit(4.0) * e, pi - e, pi];
    let mut out = vec![Rotation::identity()];
    for a in axes {
        for t in angles {
            out.push(Rotation::from_axis_angle(a, t).unwrap());
        }
        // the exact half turn: w = 0 (from_axis_angle(a, π_T) has w = cos(π_T/2) ≠ 0)
        out.push(Rotation::from_quaternion(Quaternion::from_parts(T::zero(), a)).unwrap());
    }
    let tiny = T::min_positive_value();
    for v in [[tiny, T::zero(), T::zero()], [T::zero(), -tiny, tiny], [e * e, e * e, -e * e]] {
        out.push(Rotation::from_rotvec(v).unwrap());
    }
    let (a0, a2) = (lit(0.7), lit(-2.1));
    for d in [T::zero(), e, lit(4.0) * e, e.sqrt()] {
        for seq in ["ZYX", "xyz"] {
            for mid in [half_pi - d, -half_pi + d] {
                out.push(Rotation::from_euler(seq, &[a0, mid, a2]).unwrap());
            }
        }
        for seq in ["ZXZ", "yxy"] {
            for mid in [d, pi - d] {
                out.push(Rotation::from_euler(seq, &[a0, mid, a2]).unwrap());
            }
        }
    }
    out
}

/// A rotation: a random unit quaternion, a random axis with a `hard_angle`, or one of the
/// `chosen_rotations`, with a random sign of the quaternion.
pub fn rotation<T: Real>() -> impl Strategy<Value = Rotation<T>> {
    let r = prop_oneof![
        2 => prop::array::uniform4(-1.0f64..1.0)
            .prop_filter("non-zero", |q| q.iter().map(|x| x * x).sum::<f64>() > 1e-6)
            .prop_map(|q| Rotation::from_quaternion(Quaternion::from_array(q.map(T::lit))).unwrap()),
        2 => (axis::<T>(), hard_angle::<T>()).prop_map(|(a, t)| Rotation::from_axis_angle(a, t).unwrap()),
        1 => prop::sample::select(chosen_rotations::<T>()),
    ];
    (r, any::<bool>()).prop_map(|(r, flip)| if flip { Rotation::from_quaternion_unchecked(-r.quaternion()) } else { r })
}

/// `prop_assert!(err <= bound)` for values of the type `T` in scope, reporting both in units
/// of ε.
#[macro_export]
macro_rules! within {
    ($err:expr, $bound:expr, $what:literal) => {{
        let (err, bound): (T, T) = ($err, $bound);
        let e = T::epsilon();
        proptest::prop_assert!(
            err <= bound,
            concat!($what, ": {:e} = {:.2} eps > {:.2} eps"),
            err.as_f64(),
            (err / e).as_f64(),
            (bound / e).as_f64()
        );
    }};
}

/// Runs each listed property for `f32` and for `f64`: `name(arg in strategy, ...)` becomes the
/// tests `float32::name` and `float64::name`, which call the generic function `name::<T>` of
/// the including file with the drawn arguments. The strategies are written once, in terms of
/// the type alias `T`.
#[macro_export]
macro_rules! for_f32_and_f64 {
    (cases = $cases:expr; $($name:ident($($arg:ident in $strat:expr),+ $(,)?);)+) => {
        mod float32 {
            $crate::for_f32_and_f64!(@one f32, $cases; $($name($($arg in $strat),+);)+);
        }
        mod float64 {
            $crate::for_f32_and_f64!(@one f64, $cases; $($name($($arg in $strat),+);)+);
        }
    };
    (@one $t:ty, $cases:expr; $($name:ident($($arg:ident in $strat:expr),+);)+) => {
        #[allow(unused_imports)]
        use super::*;
        #[allow(dead_code)]
        type T = $t;
        proptest::proptest! {
            #![proptest_config(proptest::prelude::ProptestConfig::with_cases($cases))]
            $(
                #[test]
                fn $name($($arg in $strat),+) {
                    super::$name::<T>($($arg),+)?;
                }
            )+
        }
    };
}
