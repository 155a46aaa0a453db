//! `quatkit._core`: the PyO3 bindings of the quatkit core crate. Python holds no math: these
//! classes validate and shape their inputs and hand slices to `quatkit::batch`.

use pyo3::prelude::*;

pub mod store;
mod quaternion;
mod rotation;
mod representations;
mod so3;
mod trajectory;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<quaternion::PyQuaternion>()?;
    m.add_class::<rotation::PyRotation>()?;
    representations::register(m)?;
    trajectory::register(m)?;
    so3::register(m)?;
    m.add_class::<store_iter::Iter>()?;
    m.add_function(wrap_pyfunction!(rotation::lerp, m)?)?;
    m.add_function(wrap_pyfunction!(rotation::nlerp, m)?)?;
    m.add_function(wrap_pyfunction!(rotation::slerp, m)?)?;
    m.add_function(wrap_pyfunction!(rotation::_rotation_from_unit, m)?)?;
    Ok(())
}

mod store_iter {
    use super::quaternion::PyQuaternion;
    use super::rotation::PyRotation;
    use super::store::{item, QStore};
    use pyo3::prelude::*;

    /// Iterator over the first axis of a `Quaternion` or `Rotation`.
    #[pyclass(module = "quatkit", name = "_Iter")]
    pub struct Iter {
        pub src: QStore,
        pub rotation: bool,
        pub i: usize,
        pub n: usize,
    }

    #[pymethods]
    impl Iter {
        fn __iter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
            slf
        }
        fn __next__(&mut self, py: Python<'_>) -> PyResult<Option<Py<PyAny>>> {
            if self.i >= self.n {
                return Ok(None);
            }
            let s = item(py, &self.src, self.i)?;
            self.i += 1;
            Ok(Some(if self.rotation {
                Py::new(py, PyRotation { s })?.into_any()
            } else {
                Py::new(py, PyQuaternion { s })?.into_any()
            }))
        }
        fn __length_hint__(&self) -> usize {
            self.n - self.i
        }
    }
}
