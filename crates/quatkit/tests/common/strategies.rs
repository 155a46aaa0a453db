//! proptest strategies shared by the property tests.

use proptest::prelude::*;
use std::f64::consts::PI;

/// A rotation axis: any non-negligible vector in the unit cube.
pub fn axis() -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-1.0f64..1.0).prop_filter("non-zero axis", |a| a.iter().map(|x| x * x).sum::<f64>() > 1e-6)
}

/// Angles that stress the formulas: tiny, near π, exactly π, and ordinary.
pub fn hard_angle() -> impl Strategy<Value = f64> {
    prop_oneof![
        (-300.0f64..-4.0).prop_map(|e| 10f64.powf(e)),
        (-15.0f64..-2.0).prop_map(|e| PI - 10f64.powf(e)),
        Just(PI),
        0.0f64..PI,
    ]
}
