//! Shared helpers for the integration tests: the mpmath vectors of `testdata/` and the
//! error measures the accuracy targets are stated in.
#![allow(dead_code)]

pub mod strategies;

use quatkit::{Quaternion, Real, Rotation};
use serde_json::Value;
use std::sync::OnceLock;

/// `testdata/vectors.json`, parsed once per test binary.
pub fn vectors() -> &'static Value {
    static V: OnceLock<Value> = OnceLock::new();
    V.get_or_init(|| {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../testdata/vectors.json");
        let text = std::fs::read_to_string(path).expect("testdata/vectors.json is committed");
        serde_json::from_str(&text).expect("vectors.json is valid JSON")
    })
}

/// The cases of one section.
pub fn section(name: &str) -> &'static [Value] {
    vectors()[name].as_array().unwrap_or_else(|| panic!("no section {name}"))
}

/// The `[start, stop)` range of a labelled subset of a section.
pub fn subset(section: &str, label: &str) -> std::ops::Range<usize> {
    let subsets = vectors()["meta"]["subsets"][section].as_array().expect("subsets");
    let s = subsets.iter().find(|s| s[0] == label).unwrap_or_else(|| panic!("no subset {label}"));
    s[1].as_u64().unwrap() as usize..s[2].as_u64().unwrap() as usize
}

pub fn f(v: &Value) -> f64 {
    v.as_f64().expect("a number")
}

pub fn arr<const N: usize>(v: &Value) -> [f64; N] {
    let a = v.as_array().expect("an array");
    assert_eq!(a.len(), N);
    core::array::from_fn(|i| f(&a[i]))
}

pub fn quat(v: &Value) -> Quaternion<f64> {
    Quaternion::from_array(arr::<4>(v))
}

pub fn matrix(v: &Value) -> [[f64; 3]; 3] {
    let m = arr::<9>(v);
    [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]]
}

/// `(computed − hi) − lo` componentwise: the error against the reference `hi + lo`.
pub fn diff<const N: usize>(computed: [f64; N], hi: [f64; N], lo: [f64; N]) -> [f64; N] {
    core::array::from_fn(|i| (computed[i] - hi[i]) - lo[i])
}

pub const ULP: f64 = f64::EPSILON; // 2^-52, one ulp of 1

/// The rotation angle (radians) between the rotation of a computed quaternion and the
/// reference `hi + lo` (unit): twice the part of the difference tangent to the sphere.
/// The radial part (a norm error, not a rotation error) is checked separately.
pub fn rotation_error(computed: [f64; 4], hi: [f64; 4], lo: [f64; 4]) -> f64 {
    let dot: f64 = (0..4).map(|i| computed[i] * hi[i]).sum();
    let c = if dot < 0.0 { computed.map(|x| -x) } else { computed };
    let d = diff(c, hi, lo);
    let radial: f64 = (0..4).map(|i| d[i] * hi[i]).sum();
    let tangent: [f64; 4] = core::array::from_fn(|i| d[i] - radial * hi[i]);
    2.0 * f64::norm_of(&tangent)
}

/// Relative error `‖(x − hi) − lo‖ / ‖hi‖`, underflow-safe.
pub fn rel_error<const N: usize>(computed: [f64; N], hi: [f64; N], lo: [f64; N]) -> f64 {
    let n = f64::norm_of(&hi);
    let e = f64::norm_of(&diff(computed, hi, lo));
    if n == 0.0 { e } else { e / n }
}

/// Tracks the worst case of an error measure and prints it.
pub struct Worst {
    pub name: &'static str,
    pub unit: &'static str,
    pub value: f64,
    pub at: String,
    pub count: usize,
}

impl Worst {
    pub fn new(name: &'static str, unit: &'static str) -> Self {
        Worst { name, unit, value: 0.0, at: String::new(), count: 0 }
    }
    pub fn see(&mut self, e: f64, at: impl FnOnce() -> String) {
        assert!(!e.is_nan(), "{}: NaN error at {}", self.name, at());
        self.count += 1;
        if e > self.value {
            self.value = e;
            self.at = at();
        }
    }
    /// Prints the worst case and asserts it is within `bound`.
    pub fn check(&self, bound: f64) {
        println!(
            "[accuracy] {:<44} worst {:.3e} {} over {} cases (bound {:.1e}) at {}",
            self.name, self.value, self.unit, self.count, bound, self.at
        );
        assert!(self.value <= bound, "{} exceeds its bound: {:.3e} > {:.1e} at {}", self.name, self.value, bound, self.at);
    }
}

pub fn rot(q: Quaternion<f64>) -> Rotation<f64> {
    Rotation::from_quaternion(q).expect("a non-zero finite quaternion")
}
