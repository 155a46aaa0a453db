//! The lecture's advantage 4: finite-precision renormalization of compound rotations.

use quatkit::Rotation;

#[test]
fn renormalization_stops_the_drift_of_a_million_compositions() {
    let step = Rotation::<f64>::from_rotvec([1e-3, 2e-3, -0.5e-3]).unwrap();
    let (mut plain, mut fast, mut exact) = (Rotation::identity(), Rotation::identity(), Rotation::identity());
    let mut composed = Rotation::identity();
    let (mut worst_plain, mut worst_fast, mut worst_exact, mut worst_composed) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..1_000_000 {
        // the bare Hamilton product, as the lecture multiplies quaternions
        plain = Rotation::from_quaternion_unchecked(step.quaternion() * plain.quaternion());
        fast = Rotation::from_quaternion_unchecked(step.quaternion() * fast.quaternion()).renormalize_fast();
        exact = Rotation::from_quaternion_unchecked(step.quaternion() * exact.quaternion()).renormalize();
        // Rotation * Rotation renormalises by itself (the first-order step)
        composed = step * composed;
        worst_plain = worst_plain.max(plain.norm_error().abs());
        worst_fast = worst_fast.max(fast.norm_error().abs());
        worst_exact = worst_exact.max(exact.norm_error().abs());
        worst_composed = worst_composed.max(composed.norm_error().abs());
    }
    println!(
        "[drift] | |q| - 1 | over 1e6 compositions: none {worst_plain:.2e}, q(3 - |q|^2)/2 {worst_fast:.2e}, q/|q| {worst_exact:.2e}, Rotation * Rotation {worst_composed:.2e}"
    );
    assert!(worst_plain > 1e-13, "without renormalization the norm drifts");
    assert!(worst_fast <= 4.0 * f64::EPSILON, "the first-order step holds |q| at rounding level");
    assert!(worst_exact <= 2.0 * f64::EPSILON);
    assert!(worst_composed <= 2.0 * f64::EPSILON, "composition keeps rotations unit");
    // The three still describe (nearly) the same rotation: drift is in the norm.
    assert!(plain.renormalize().angle_to(exact) < 1e-9);
    assert!(composed.angle_to(exact) < 1e-9);
}
