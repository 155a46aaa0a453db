//! Conversions between [`crate::Rotation`] and other representations, one file each:
//!
//! | file | representation |
//! |---|---|
//! | [`axis_angle`] | `(k̂, θ)` ↔ `[cos θ/2, sin θ/2 k̂]` |
//! | [`davenport`] | Davenport angles about arbitrary axes (`n₂ ⊥ n₁, n₃`), via the Euler code |
//! | [`euler`] | Euler angles, 12 sequences × intrinsic/extrinsic (Bernardes & Viollet 2022) |
//! | [`gibbs`] | classical Rodrigues / Gibbs vector `tan(θ/2) k̂` |
//! | [`matrix`] | 3×3 rotation matrix (row-major `[[T; 3]; 3]`, acting on column vectors) |
//! | [`mrp`] | modified Rodrigues parameters `tan(θ/4) k̂`, shadow set with `|p| ≤ 1` |
//! | [`rotvec`] | rotation vector `θ k̂` (the exponential / logarithm map of SO(3)) |
//!
//! All of them are methods on `Rotation`; these modules hold the implementations and
//! their documentation.

pub mod axis_angle;
pub mod davenport;
pub mod euler;
pub mod gibbs;
pub mod matrix;
pub mod mrp;
pub mod rotvec;
