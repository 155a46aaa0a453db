//! The SO(3) Jacobians, vectorised: `quatkit.so3.left_jacobian` and friends (registered in
//! `_core` as `so3_left_jacobian`, …; `python/quatkit/so3.py` re-exports them). The
//! formulas are in `quatkit::so3`.

use crate::dispatch_floats;
use crate::input::{any_floats, check_finite, Floats};
use crate::output::array;
use crate::storage::Elem;
use pyo3::prelude::*;
use quatkit::so3::batch;

/// Which of the four Jacobians.
#[derive(Clone, Copy)]
enum Which {
    Left,
    Right,
    LeftInverse,
    RightInverse,
}

fn jacobian_typed<'py, T: Elem>(py: Python<'py>, a: &Floats<'_, T>, which: Which, ctx: &str) -> PyResult<Bound<'py, PyAny>> {
    let what = format!("{ctx}: rotvec");
    let shape = a.lead(&[3], &what)?;
    check_finite(a.values()?, 3, &shape, &what)?;
    let v = a.rows::<3>()?;
    array(py, ctx, &shape, &[3, 3], |o| match which {
        Which::Left => batch::left_jacobian(v, o),
        Which::Right => batch::right_jacobian(v, o),
        Which::LeftInverse => batch::left_jacobian_inv(v, o),
        Which::RightInverse => batch::right_jacobian_inv(v, o),
    })
}

fn jacobian<'py>(py: Python<'py>, rotvec: &Bound<'py, PyAny>, which: Which, ctx: &str) -> PyResult<Bound<'py, PyAny>> {
    dispatch_floats!(any_floats(rotvec, None, &format!("{ctx}: rotvec"))?, a => jacobian_typed(py, &a, which, ctx))
}

/// left_jacobian(rotvec) -> ndarray
///
/// The left Jacobian of SO(3), ``J_l(φ) = I + (1 − cos θ)/θ² Φ + (θ − sin θ)/θ³ Φ²``
/// (``Φ = φ^``, ``θ = ‖φ‖``), for rotation vectors ``(..., 3)`` → ``(..., 3, 3)``:
/// ``Exp(φ + δ) ≈ Exp(J_l(φ) δ) Exp(φ)``, and the world-frame angular velocity of
/// ``Exp(φ(t)) q₀`` is ``J_l(φ) φ̇``. Accurate to rounding at every angle (series near 0).
#[pyfunction]
#[pyo3(name = "so3_left_jacobian")]
pub fn left_jacobian<'py>(py: Python<'py>, rotvec: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    jacobian(py, rotvec, Which::Left, "so3.left_jacobian")
}

/// right_jacobian(rotvec) -> ndarray
///
/// The right Jacobian ``J_r(φ) = J_l(−φ) = J_l(φ)ᵀ``, ``(..., 3)`` → ``(..., 3, 3)``:
/// ``Exp(φ + δ) ≈ Exp(φ) Exp(J_r(φ) δ)``; the body-frame angular velocity of
/// ``q₀ Exp(φ(t))`` is ``J_r(φ) φ̇``.
#[pyfunction]
#[pyo3(name = "so3_right_jacobian")]
pub fn right_jacobian<'py>(py: Python<'py>, rotvec: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    jacobian(py, rotvec, Which::Right, "so3.right_jacobian")
}

/// left_jacobian_inv(rotvec) -> ndarray
///
/// ``J_l⁻¹(φ) = I − ½ Φ + (1/θ² − (1 + cos θ)/(2θ sin θ)) Φ²``, ``(..., 3)`` →
/// ``(..., 3, 3)``: the derivative of the logarithm, ``Log(Exp(ε) Exp(φ)) ≈ φ + J_l⁻¹(φ) ε``.
/// Accurate for ``θ ≤ π``; it grows like ``1/(2π − θ)`` beyond and is singular at ``2π``.
#[pyfunction]
#[pyo3(name = "so3_left_jacobian_inv")]
pub fn left_jacobian_inv<'py>(py: Python<'py>, rotvec: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    jacobian(py, rotvec, Which::LeftInverse, "so3.left_jacobian_inv")
}

/// right_jacobian_inv(rotvec) -> ndarray
///
/// ``J_r⁻¹(φ) = J_l⁻¹(−φ) = I + ½ Φ + c(θ) Φ²``, ``(..., 3)`` → ``(..., 3, 3)``:
/// ``Log(Exp(φ) Exp(ε)) ≈ φ + J_r⁻¹(φ) ε``. Same range as ``left_jacobian_inv``.
#[pyfunction]
#[pyo3(name = "so3_right_jacobian_inv")]
pub fn right_jacobian_inv<'py>(py: Python<'py>, rotvec: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    jacobian(py, rotvec, Which::RightInverse, "so3.right_jacobian_inv")
}

/// Adds the four Jacobians to the module (as `so3_*`).
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(left_jacobian, m)?)?;
    m.add_function(wrap_pyfunction!(right_jacobian, m)?)?;
    m.add_function(wrap_pyfunction!(left_jacobian_inv, m)?)?;
    m.add_function(wrap_pyfunction!(right_jacobian_inv, m)?)?;
    Ok(())
}
