//! Conversions between [`crate::Rotation`] and other representations, one file each:
//!
//! | file | representation |
//! |---|---|
//! | [`axis_angle`] | `(k̂, θ)` ↔ `[cos θ/2, sin θ/2 k̂]` |
//! | [`matrix`] | 3×3 rotation matrix (row-major `[[T; 3]; 3]`, acting on column vectors) |
//! | [`rotvec`] | rotation vector `θ k̂` (the exponential / logarithm map of SO(3)) |
//!
//! All of them are methods on `Rotation`; these modules hold the implementations and
//! their documentation.

pub mod axis_angle;
pub mod euler;
pub mod matrix;
pub mod rotvec;
