//! What the interop tests share: the rotations and rigid transforms every conversion is
//! checked on.
#![allow(dead_code)]

#[path = "../common/strategies.rs"]
mod strategies;

use quatkit::{Real, RigidTransform, Rotation};
use rand::SeedableRng;

/// The hard cases of the property tests (half turns, angles near 0 and π, gimbal lock,
/// subnormal rotation vectors), 200 Haar-random rotations, and all of them with the other
/// sign of the quaternion.
pub fn rotations<T: Real>() -> Vec<Rotation<T>> {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(11);
    let mut out = strategies::chosen_rotations::<T>();
    out.extend((0..200).map(|_| Rotation::<T>::random(&mut rng)));
    let minus: Vec<Rotation<T>> = out.iter().map(|r| Rotation::from_quaternion_unchecked(-r.quaternion())).collect();
    out.extend(minus);
    out
}

/// Test vectors: the axes, an oblique one, and a large one.
pub fn vectors<T: Real>() -> Vec<[T; 3]> {
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.3, -2.0, 1.25], [-1e3, 4e2, 7.5e2]]
        .iter()
        .map(|v| v.map(T::lit))
        .collect()
}

/// The largest componentwise difference of two 3-vectors, relative to the largest
/// component of `b` (or 1).
pub fn vec_error<T: Real>(a: [T; 3], b: [T; 3]) -> f64 {
    let scale = b.iter().fold(1.0f64, |m, x| m.max(x.as_f64().abs()));
    (0..3).map(|i| (a[i].as_f64() - b[i].as_f64()).abs()).fold(0.0, f64::max) / scale
}

/// The largest componentwise difference of two images of the point `p` under a transform
/// with translation `t`, relative to the largest component of `p` and `t` (or 1): the size
/// of the terms `R p` and `t` that are summed, which may cancel in the result.
pub fn point_error<T: Real>(a: [T; 3], b: [T; 3], p: [T; 3], t: [T; 3]) -> f64 {
    let scale = p.iter().chain(&t).fold(1.0f64, |m, x| m.max(x.as_f64().abs()));
    (0..3).map(|i| (a[i].as_f64() - b[i].as_f64()).abs()).fold(0.0, f64::max) / scale
}

/// Rigid transforms: every rotation of [`rotations`] (both signs of the quaternion) paired
/// with a translation from a list that cycles through zero, small, unit-sized, large and
/// mixed-sign ones.
pub fn transforms<T: Real>() -> Vec<RigidTransform<T>> {
    let translations: [[f64; 3]; 5] = [[0.0, 0.0, 0.0], [1e-9, -2e-9, 3e-9], [1.0, -2.0, 0.5], [-1e3, 4e2, 7.5e2], [0.0, 3.0, -1e-3]];
    rotations::<T>()
        .into_iter()
        .enumerate()
        .map(|(i, r)| RigidTransform::from_components(translations[i % translations.len()].map(T::lit), r).unwrap())
        .collect()
}
