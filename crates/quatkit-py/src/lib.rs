//! `quatkit._core`: the PyO3 bindings of the quatkit core crate. Python holds no math: these
//! classes validate and shape their inputs, hand slices to `quatkit::batch` and keep or
//! return the results.
//!
//! | module | holds |
//! |---|---|
//! | [`storage`] | [`storage::Batch`]: Rust-owned fixed-width elements + shape; read-only NumPy views |
//! | [`input`] | Python objects → borrowed float arrays (the dtype rule), numbers, shapes, dtypes |
//! | [`broadcast`] | NumPy broadcasting of operands, by `quatkit::batch::shape` |
//! | [`buffer`] | result memory: a `Vec`, or a huge-page memory map for large results |
//! | [`output`] | kernels into new buffers (GIL released), results as `Batch`es or NumPy arrays |
//! | [`errors`] | core errors → `ValueError`/`MemoryError`; the bindings' own messages |
//! | [`array_base`] | the array behaviour every class shares, emitted by `array_methods!` |
//! | `quaternion`, `rotation` | the `Quaternion` and `Rotation` classes; `lerp`, `nlerp`, `slerp` |
//! | `representations` | Euler, Davenport, MRP, Gibbs, two vectors, `align_vectors`, `mean` on `Rotation` |
//! | `alignment` | `align_vectors_constrained` (one exact pair), `align_vectors_sensitivity` on `Rotation` |
//! | `checks` | `_matrix_determinants` (for the scipy layer's `from_matrix` check) |
//! | `groups` | `create_group`, `reduce`, `**` on `Rotation` (a further `#[pymethods]` block) |
//! | `trajectory` | `Slerp`, `Squad`, `RotationSpline`; angular velocity; integration |
//! | `so3` | the SO(3) Jacobians |
//! | `accumulate` | the chordal mean in parts: accumulators of blocks, merged, finished once |
//! | `rigid_transform` | the `RigidTransform` class (`[w, x, y, z, t_x, t_y, t_z]`, `Batch<T, 7>`); `sclerp` |
//! | `dual_quaternion` | the `DualQuaternion` class (`[q_r, q_d]`, `Batch<T, 8>`) |
//! | `transform_slerp` | `TransformSlerp`, keyframe interpolation of poses |
//! | `se3` | the SE(3) toolkit: hat/vee, exp/log, adjoints, Jacobians, ⊕/⊖ |
//!
//! Safety: no panic crosses into Python (allocation failure is `MemoryError`, impossible
//! shapes `ValueError`). Three `unsafe` expressions, each with its SAFETY comment: lending
//! Rust-owned memory to NumPy (`storage::lend_to_numpy`), the view of just-zeroed
//! spare capacity as elements (`buffer::zeroed`), and the length of a result `Vec` whose
//! spare capacity a kernel wrote in place (`Buffer::fill`, after its output reports every
//! slot written).

#![deny(clippy::undocumented_unsafe_blocks)]

use pyo3::prelude::*;

mod accumulate;
mod alignment;
pub mod array_base;
pub mod broadcast;
pub mod buffer;
mod checks;
pub mod errors;
mod groups;
pub mod input;
pub mod output;
mod dual_quaternion;
mod quaternion;
mod representations;
mod rigid_transform;
mod rotation;
mod se3;
mod so3;
pub mod storage;
mod trajectory;
mod transform_slerp;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    output::init_max_dims(m.py())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<quaternion::PyQuaternion>()?;
    m.add_class::<quaternion::QuaternionIterator>()?;
    m.add_class::<rotation::PyRotation>()?;
    m.add_class::<rotation::RotationIterator>()?;
    m.add_class::<storage::SharedBuffer>()?;
    m.add_class::<buffer::MappedResult>()?;
    representations::register(m)?;
    trajectory::register(m)?;
    so3::register(m)?;
    accumulate::register(m)?;
    checks::register(m)?;
    rigid_transform::register(m)?;
    dual_quaternion::register(m)?;
    transform_slerp::register(m)?;
    se3::register(m)?;
    m.add_function(wrap_pyfunction!(rotation::lerp, m)?)?;
    m.add_function(wrap_pyfunction!(rotation::nlerp, m)?)?;
    m.add_function(wrap_pyfunction!(rotation::slerp, m)?)?;
    m.add_function(wrap_pyfunction!(rotation::_rotation_from_unit, m)?)?;
    Ok(())
}
