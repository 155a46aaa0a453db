//! `quatkit.RigidTransform`: rigid motions `p' = R p + t` of any shape, stored as
//! `[w, x, y, z, t_x, t_y, t_z]` (unit quaternion, then translation); and `quatkit.sclerp`.
//! Every formula is in `quatkit` (`quatkit::rigid`, `quatkit::batch::rigid`).
//!
//! Class invariant: every element is finite and its quaternion is unit to 2 ulp (the core's
//! transform-returning kernels guarantee it; unpickling checks it).

use crate::array_base::ArrayClass;
use crate::broadcast::{pair, triple};
use crate::buffer::Dest;
use crate::errors::{internal, vec_with_capacity};
use crate::input::{all_finite, any_floats, check_finite, dtype_arg, small_floats, floats, param, Floats, Precision};
use crate::output::{array, batch, bools, compute_one};
use crate::rotation::{optional_shape, reals_arg, rotation_data, seed_from, PyRotation};
use crate::storage::{Batch, Data, Elem, Transforms};
use crate::{array_methods, both_precisions, dispatch, dispatch_floats};
use numpy::PyArray1;
use pyo3::exceptions::{PyImportError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use quatkit::batch::kernel::map1;
use quatkit::batch::{rigid, Output};
use quatkit::{Quaternion, RigidTransform, Rotation};

/// RigidTransform(matrix, *, orthogonalize=False): the same as ``RigidTransform.from_matrix(matrix)``.
///
/// Rigid motions of 3-space (elements of SE(3)) of any shape (``()`` for one): a rotation
/// ``R`` followed by a translation ``t``, acting on points as ``p' = R p + t``, stored as
/// ``[w, x, y, z, t_x, t_y, t_z]`` (the unit quaternion of ``R``, scalar first, then ``t``;
/// ``numpy.asarray(T)`` shows that layout), float64 or float32. Immutable; every operation
/// that returns a ``RigidTransform`` returns a unit rotation (to 2 ulp).
///
/// Conventions (as ``Rotation``, and as scipy's ``RigidTransform``):
///
/// * ``a * b`` is "``b`` first, then ``a``": ``(a * b).apply(p) == a.apply(b.apply(p))``,
///   ``(R_a, t_a)(R_b, t_b) = (R_a R_b, R_a t_b + t_a)``; 4×4 matrices ``[[R, t], [0, 1]]``
///   act on column vectors; a ``Rotation`` composes on either side (as ``(R, 0)``);
/// * exponential coordinates are ``ξ = [ω, v]``, rotation vector first (scipy's order),
///   ``T = expm([[ω^, v], [0, 0]])``;
/// * dual quaternions are ``[q_r, q_d]``, scalar first, ``q_d = ½ t q_r``.
///
/// Batches follow NumPy broadcasting; indexing, slicing, ``len``, iteration, pickling and
/// ``copy`` work as for arrays. float32 stays float32; mixing precisions is a ``TypeError``.
#[pyclass(name = "RigidTransform", module = "quatkit", frozen)]
pub struct PyRigidTransform {
    pub data: Transforms,
}

impl ArrayClass<7> for PyRigidTransform {
    const NAME: &'static str = "RigidTransform";
    fn data(&self) -> &Transforms {
        &self.data
    }
    fn from_data(data: Transforms) -> Self {
        PyRigidTransform { data }
    }
    fn after_cast(data: Transforms) -> PyResult<Transforms> {
        fn renormalized<T: Elem>(b: &Batch<T, 7>) -> PyResult<Batch<T, 7>> {
            let mut v = vec_with_capacity("astype", b.len())?;
            rigid::normalize(b.items(), quatkit::batch::Append::new(&mut v, b.len())).map_err(|e| crate::errors::core_error("astype", b.shape(), e))?;
            Batch::new(v, b.shape())
        }
        Ok(dispatch!(&data, b => Data::from(renormalized(b)?)))
    }
    fn reduce<'py>(py: Python<'py>, components: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        let f = py.import("quatkit._core")?.getattr("_rigid_transform_from_array")?;
        PyTuple::new(py, [f, PyTuple::new(py, [components])?.into_any()])
    }
}

array_methods!(PyRigidTransform, RigidTransformIterator, "transforms", 7);

impl<T: Elem> From<Batch<T, 7>> for PyRigidTransform {
    fn from(b: Batch<T, 7>) -> Self {
        PyRigidTransform { data: T::wrap(b) }
    }
}

#[inline]
fn xf<T: Elem>(a: [T; 7]) -> RigidTransform<T> {
    RigidTransform::from_array_unchecked(a)
}

/// The data of a `RigidTransform` argument, or a `TypeError` naming `what`.
pub fn transform_data<'a>(obj: &'a Bound<'_, PyAny>, what: &str) -> PyResult<&'a Transforms> {
    match obj.cast::<PyRigidTransform>() {
        Ok(r) => Ok(&r.get().data),
        Err(_) => Err(PyTypeError::new_err(format!("{what}: expected a RigidTransform, got {}", crate::input::name_of(obj)))),
    }
}

/// The rows `[T; K]` of an array argument `(..., K)`, all finite, and their leading shape.
fn finite_rows<'a, T: Elem, const K: usize>(a: &'a Floats<'_, T>, what: &str) -> PyResult<(Vec<usize>, &'a [[T; K]])> {
    let shape = a.lead(&[K], what)?;
    check_finite(a.values()?, K, &shape, what)?;
    Ok((shape, a.rows::<K>()?))
}

/// Transforms from an array `(..., K)` of any precision by `$kernel` (rows bound to `$rows`,
/// the output to `$o`).
macro_rules! from_rows {
    ($py:expr, $obj:expr, $what:expr, $k:literal, |$rows:ident, $o:ident| $kernel:expr) => {
        dispatch_floats!(any_floats($obj, None, $what)?, a => {
            let (shape, $rows) = finite_rows::<_, $k>(&a, $what)?;
            Ok(PyRigidTransform::from(batch($py, $what, &shape, |$o| $kernel)?))
        })
    };
}

/// The number or array argument `h` of `**` and `sclerp`, in precision `T`.
fn exponent<'py, T: Elem>(h: &Bound<'py, PyAny>, what: &str) -> PyResult<crate::input::Reals<'py, T>> {
    reals_arg::<T>(h, what)
}

/// sclerp(t0, t1, t) -> RigidTransform
///
/// Screw linear interpolation ``ScLERP(T0, T1, t) = T0 (T0⁻¹ T1)^t``: the motion along the
/// screw (a rotation about and a translation along one axis, at constant speeds) that takes
/// ``T0`` to ``T1``, on the shortest path (rotation angle ≤ π), exact to rounding at every
/// separation. ``t = 0`` gives ``T0``, ``t = 1`` gives ``T1``; outside ``[0, 1]`` it
/// extrapolates along the same screw. ``T0``, ``T1`` and ``t`` (a number or an array) broadcast.
#[pyfunction]
pub fn sclerp(py: Python<'_>, t0: &Bound<'_, PyAny>, t1: &Bound<'_, PyAny>, t: &Bound<'_, PyAny>) -> PyResult<PyRigidTransform> {
    const CTX: &str = "sclerp";
    let (a, b) = (transform_data(t0, "sclerp: t0")?, transform_data(t1, "sclerp: t1")?);
    fn typed<T: Elem>(py: Python<'_>, x: &Batch<T, 7>, y: &Batch<T, 7>, t: &Bound<'_, PyAny>) -> PyResult<PyRigidTransform> {
        let h = exponent::<T>(t, "sclerp: t")?;
        let (shape, a, b, hh) = triple(CTX, (x.items(), x.shape()), (y.items(), y.shape()), (h.values()?, h.shape()))?;
        Ok(PyRigidTransform::from(batch(py, CTX, &shape, |o| rigid::sclerp(&a, &b, &hh, o))?))
    }
    both_precisions!(CTX, "transforms", a, b, |x, y| typed(py, x, y, t))
}

/// Unpickling: transforms `(..., 7)` taken bit for bit. Anything else — not finite, a
/// quaternion not unit to 4 ulp, another dtype — is a `ValueError`/`TypeError`.
#[pyfunction]
pub fn _rigid_transform_from_array(array: &Bound<'_, PyAny>) -> PyResult<PyRigidTransform> {
    const CTX: &str = "RigidTransform (unpickling)";
    fn typed<T: Elem>(a: &Floats<'_, T>) -> PyResult<PyRigidTransform> {
        let (shape, rows) = finite_rows::<T, 7>(a, CTX)?;
        let tol = T::lit(4.0) * T::epsilon();
        if let Some(i) = rows.iter().position(|r| (Quaternion::new(r[0], r[1], r[2], r[3]).norm() - T::one()).abs() > tol) {
            return Err(PyValueError::new_err(format!(
                "{CTX}: element {} does not hold a unit quaternion: {:?} (build transforms with RigidTransform.from_components)",
                crate::errors::index_text(i, &shape),
                rows[i]
            )));
        }
        Ok(PyRigidTransform::from(Batch::new(crate::array_base::vec_copy(rows, CTX)?, &shape)?))
    }
    dispatch_floats!(any_floats(array, None, CTX)?, a => typed(&a))
}

#[pymethods]
impl PyRigidTransform {
    #[new]
    #[pyo3(signature = (matrix, *, orthogonalize = false))]
    fn new(py: Python<'_>, matrix: &Bound<'_, PyAny>, #[pyo3(from_py_with = param::orthogonalize)] orthogonalize: bool) -> PyResult<Self> {
        Self::from_matrix(py, matrix, orthogonalize)
    }

    /// from_matrix(matrix, *, orthogonalize=False) -> RigidTransform
    ///
    /// Transforms from homogeneous matrices ``(..., 4, 4)`` ``[[R, t], [0, 0, 0, 1]]``
    /// acting on column vectors. The last row must be exactly ``[0, 0, 0, 1]`` and ``R`` a
    /// rotation (as ``Rotation.from_matrix``: ``det > 0``, ``‖RᵀR − I‖_F`` within 1e-6 for
    /// float64, 1e-4 for float32), else a ``ValueError`` naming the first bad matrix — unless
    /// ``orthogonalize=True``, which takes the nearest rotation to the upper-left block (the
    /// last row is still checked).
    #[staticmethod]
    #[pyo3(signature = (matrix, *, orthogonalize = false))]
    fn from_matrix(py: Python<'_>, matrix: &Bound<'_, PyAny>, #[pyo3(from_py_with = param::orthogonalize)] orthogonalize: bool) -> PyResult<Self> {
        const WHAT: &str = "RigidTransform.from_matrix: matrix";
        fn typed<T: Elem>(py: Python<'_>, a: &Floats<'_, T>, orthogonalize: bool) -> PyResult<PyRigidTransform> {
            let shape = a.lead(&[4, 4], WHAT)?;
            check_finite(a.values()?, 16, &shape, WHAT)?;
            let m: &[[[T; 4]; 4]] = bytemuck::try_cast_slice(a.values()?).map_err(internal)?;
            Ok(PyRigidTransform::from(batch(py, WHAT, &shape, |o| rigid::from_matrix(m, orthogonalize, o))?))
        }
        dispatch_floats!(any_floats(matrix, None, WHAT)?, a => typed(py, &a, orthogonalize))
    }

    /// as_matrix() -> ndarray
    ///
    /// The homogeneous matrices ``[[R, t], [0, 0, 0, 1]]``, a new array ``(..., 4, 4)``.
    fn as_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(&self.data, b => array(py, "RigidTransform.as_matrix", b.shape(), &[4, 4], |o| rigid::as_matrix(b.items(), o)))
    }

    /// from_components(translation, rotation) -> RigidTransform
    ///
    /// "Rotate by ``rotation``, then translate by ``translation``": ``p' = R p + t``
    /// (scipy's argument order). ``translation`` is ``(..., 3)``, ``rotation`` a ``Rotation``;
    /// they broadcast, and the precision is the rotation's.
    #[staticmethod]
    fn from_components(py: Python<'_>, translation: &Bound<'_, PyAny>, rotation: &Bound<'_, PyAny>) -> PyResult<Self> {
        const CTX: &str = "RigidTransform.from_components";
        const WHAT: &str = "RigidTransform.from_components: translation";
        let r = rotation_data(rotation, "RigidTransform.from_components: rotation")?;
        fn typed<T: Elem>(py: Python<'_>, translation: &Bound<'_, PyAny>, r: &Batch<T>) -> PyResult<PyRigidTransform> {
            let t = floats::<T>(translation, WHAT)?;
            let (tshape, rows) = finite_rows::<T, 3>(&t, WHAT)?;
            let (shape, tt, q) = pair(CTX, (rows, &tshape), (r.items(), r.shape()))?;
            Ok(PyRigidTransform::from(batch(py, CTX, &shape, |o| rigid::from_components(&tt, &q, o))?))
        }
        dispatch!(r, b => typed(py, translation, b))
    }

    /// from_rotation(rotation) -> RigidTransform
    ///
    /// The pure rotations ``(R, 0)`` of a ``Rotation`` (same shape and precision).
    #[staticmethod]
    fn from_rotation(py: Python<'_>, rotation: &Bound<'_, PyAny>) -> PyResult<Self> {
        const CTX: &str = "RigidTransform.from_rotation";
        let r = rotation_data(rotation, "RigidTransform.from_rotation: rotation")?;
        Ok(dispatch!(r, b => PyRigidTransform::from(batch(py, CTX, b.shape(), |o| rigid::from_components(&[[num_traits::Zero::zero(); 3]], b.items(), o))?)))
    }

    /// from_translation(translation) -> RigidTransform
    ///
    /// The pure translations ``(I, t)`` of an array ``(..., 3)``.
    #[staticmethod]
    fn from_translation(py: Python<'_>, translation: &Bound<'_, PyAny>) -> PyResult<Self> {
        const WHAT: &str = "RigidTransform.from_translation: translation";
        from_rows!(py, translation, WHAT, 3, |rows, o| rigid::from_components(rows, &[Rotation::identity().to_array()], o))
    }

    /// from_exp_coords(xi) -> RigidTransform
    ///
    /// The exponential map ``T = Exp(ξ) = expm([[ω^, v], [0, 0]])`` of exponential
    /// coordinates ``ξ = [ω, v]`` ``(..., 6)`` (rotation vector first, scipy's order):
    /// ``R = Exp(ω)``, ``t = J_l(ω) v`` with the SO(3) left Jacobian (series near
    /// ``‖ω‖ = 0``; exact to rounding from ``‖ω‖ = 1e-300`` to ``π`` and beyond).
    #[staticmethod]
    fn from_exp_coords(py: Python<'_>, xi: &Bound<'_, PyAny>) -> PyResult<Self> {
        const WHAT: &str = "RigidTransform.from_exp_coords: xi";
        // fast path: one vector given as a list or tuple of floats
        if let Some(v) = small_floats::<6>(xi) {
            check_finite(&v, 6, &[], WHAT)?;
            return Ok(PyRigidTransform::from(Batch::one(compute_one(WHAT, |o| rigid::from_exp_coords(&[v], o))?)));
        }
        from_rows!(py, xi, WHAT, 6, |rows, o| rigid::from_exp_coords(rows, o))
    }

    /// as_exp_coords() -> ndarray
    ///
    /// The logarithm map ``Log(T) = [ω, J_l(ω)⁻¹ t]`` ``(..., 6)``: the shortest screw
    /// (``‖ω‖ ≤ π``), so that ``from_exp_coords(T.as_exp_coords()) == T`` to rounding.
    fn as_exp_coords<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "RigidTransform.as_exp_coords";
        if let Data::F64(b) = &self.data {
            if let Some(t) = b.single() {
                let xi = compute_one(CTX, |o| rigid::as_exp_coords(&[t], o))?;
                return Ok(PyArray1::from_slice(py, &xi).into_any());
            }
        }
        dispatch!(&self.data, b => array(py, CTX, b.shape(), &[6], |o| rigid::as_exp_coords(b.items(), o)))
    }

    /// from_dual_quat(dual_quat) -> RigidTransform
    ///
    /// Transforms from dual quaternions ``[q_r, q_d]`` ``(..., 8)`` (or a ``DualQuaternion``),
    /// normalised first (``q_r / ‖q_r‖``, and the dual part made orthogonal to it), then
    /// ``R = R(q_r)``, ``t = 2 q_d q_r*``. ``ValueError`` for a zero real part or NaN/infinity.
    #[staticmethod]
    fn from_dual_quat(py: Python<'_>, dual_quat: &Bound<'_, PyAny>) -> PyResult<Self> {
        const WHAT: &str = "RigidTransform.from_dual_quat: dual_quat";
        if let Ok(d) = dual_quat.cast::<crate::dual_quaternion::PyDualQuaternion>() {
            return Ok(dispatch!(&d.get().data, b => PyRigidTransform::from(batch(py, WHAT, b.shape(), |o| rigid::from_dual_quat(b.items(), o))?)));
        }
        from_rows!(py, dual_quat, WHAT, 8, |rows, o| rigid::from_dual_quat(rows, o))
    }

    /// as_dual_quat() -> ndarray
    ///
    /// The unit dual quaternions ``[q_r, q_d]`` ``(..., 8)``, ``q_d = ½ t q_r`` (scalar first).
    fn as_dual_quat<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(&self.data, b => array(py, "RigidTransform.as_dual_quat", b.shape(), &[8], |o| rigid::as_dual_quat(b.items(), o)))
    }

    /// as_components() -> (ndarray, Rotation)
    ///
    /// ``(translation, rotation)``: the translations ``(..., 3)`` and the rotations, so that
    /// ``RigidTransform.from_components(*T.as_components()) == T``.
    fn as_components<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, PyRotation)> {
        Ok((self.translation(py)?, self.rotation(py)?))
    }

    /// The rotations ``R`` (a ``Rotation`` of the same shape and precision).
    #[getter]
    fn rotation(&self, py: Python<'_>) -> PyResult<PyRotation> {
        const CTX: &str = "RigidTransform.rotation";
        Ok(dispatch!(&self.data, b => crate::rotation::wrap(batch(py, CTX, b.shape(), |o| map1(("t", b.items()), o, |t| [t[0], t[1], t[2], t[3]]))?)))
    }

    /// The translations ``t`` (a new array ``(..., 3)``).
    #[getter]
    fn translation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "RigidTransform.translation";
        dispatch!(&self.data, b => array(py, CTX, b.shape(), &[3], |o| map1(("t", b.items()), o, |t| [t[4], t[5], t[6]])))
    }

    /// identity(shape=(), *, dtype=numpy.float64) -> RigidTransform
    ///
    /// Identity transforms ``(I, 0)`` of ``shape`` (an int or a tuple).
    #[staticmethod]
    #[pyo3(signature = (shape = None, *, dtype = None))]
    fn identity(py: Python<'_>, shape: Option<&Bound<'_, PyAny>>, dtype: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        const CTX: &str = "RigidTransform.identity";
        let shape = optional_shape(shape, CTX)?;
        fn typed<T: Elem>(py: Python<'_>, shape: &[usize]) -> PyResult<PyRigidTransform> {
            let one = RigidTransform::<T>::identity().to_array();
            Ok(PyRigidTransform::from(batch(py, CTX, shape, |o: Dest<'_, [T; 7]>| o.write_each(|_| one))?))
        }
        match dtype_arg(dtype, CTX)?.unwrap_or(Precision::F64) {
            Precision::F64 => typed::<f64>(py, &shape),
            Precision::F32 => typed::<f32>(py, &shape),
        }
    }

    /// random(shape=(), rng=None, translation_scale=1.0, *, dtype=numpy.float64) -> RigidTransform
    ///
    /// Random transforms: a uniformly random rotation (Haar measure) and a translation of
    /// independent normal components with standard deviation ``translation_scale``. ``rng``
    /// is ``None``, an int seed or a ``numpy.random.Generator`` (as ``Rotation.random``;
    /// results do not depend on the number of threads).
    #[staticmethod]
    #[pyo3(signature = (shape = None, rng = None, translation_scale = None, *, dtype = None))]
    fn random(py: Python<'_>, shape: Option<&Bound<'_, PyAny>>, rng: Option<&Bound<'_, PyAny>>, translation_scale: Option<&Bound<'_, PyAny>>, dtype: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        const CTX: &str = "RigidTransform.random";
        let shape = optional_shape(shape, CTX)?;
        let seed = seed_from(py, rng, CTX)?;
        let scale = match translation_scale.filter(|s| !s.is_none()) {
            Some(s) => crate::input::f64_arg(s, "RigidTransform.random: translation_scale")?,
            None => 1.0,
        };
        if !scale.is_finite() || scale < 0.0 {
            return Err(PyValueError::new_err(format!("{CTX}: translation_scale must be a finite non-negative number, got {}", crate::errors::num(scale))));
        }
        Ok(match dtype_arg(dtype, CTX)?.unwrap_or(Precision::F64) {
            Precision::F64 => PyRigidTransform::from(batch::<f64, 7>(py, CTX, &shape, |o| rigid::random(o, seed, scale))?),
            Precision::F32 => {
                let s = crate::input::finite_as::<f32>(scale, "RigidTransform.random: translation_scale")?;
                PyRigidTransform::from(batch::<f32, 7>(py, CTX, &shape, |o| rigid::random(o, seed, s))?)
            }
        })
    }

    /// apply(points, inverse=False) -> ndarray
    ///
    /// Moves points ``(..., 3)``: ``p' = R p + t`` (with ``inverse=True``, ``Rᵀ (p − t)``).
    /// Transforms and points broadcast. ``ValueError`` for NaN/infinity, or for a result
    /// beyond the largest float, naming the element.
    #[pyo3(signature = (points, inverse = false))]
    fn apply<'py>(&self, py: Python<'py>, points: &Bound<'py, PyAny>, #[pyo3(from_py_with = param::inverse)] inverse: bool) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "RigidTransform.apply";
        const WHAT: &str = "RigidTransform.apply: points";
        // fast path: one float64 transform and one finite point (three floats in a list, tuple
        // or ndarray), the core's method (as the batch kernel's scalar reference); anything
        // else, or a result beyond the largest float, takes the general path and its errors
        if let (Data::F64(b), Some(p)) = (&self.data, small_floats::<3>(points)) {
            if let (Some(t), true) = (b.single(), all_finite(&p)) {
                let out = if inverse { xf(t).apply_inverse(p) } else { xf(t).apply(p) };
                if all_finite(&out) {
                    return Ok(PyArray1::from_slice(py, &out).into_any());
                }
            }
        }
        fn typed<'py, T: Elem>(py: Python<'py>, b: &Batch<T, 7>, points: &Bound<'py, PyAny>, inverse: bool) -> PyResult<Bound<'py, PyAny>> {
            let v = floats::<T>(points, WHAT)?;
            let (vshape, rows) = finite_rows::<T, 3>(&v, WHAT)?;
            let (shape, t, p) = pair(CTX, (b.items(), b.shape()), (rows, &vshape))?;
            array(py, CTX, &shape, &[3], |o| if inverse { rigid::apply_inverse(&t, &p, o) } else { rigid::apply(&t, &p, o) })
        }
        dispatch!(&self.data, b => typed(py, b, points, inverse))
    }

    /// ``a * b``: the composition "``b`` first, then ``a``" (broadcast),
    /// ``(R_a R_b, R_a t_b + t_a)``; ``b`` may be a ``Rotation`` (as ``(R, 0)``).
    fn __mul__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        const CTX: &str = "RigidTransform *";
        if let Ok(o) = other.cast::<PyRigidTransform>() {
            let b = &o.get().data;
            // fast path: one and one, float64
            if let (Data::F64(x), Data::F64(y)) = (&self.data, b) {
                if let (Some(p), Some(q)) = (x.single(), y.single()) {
                    // the scalar product directly (stored transforms are valid); a translation
                    // that overflows takes the batch path below, which reports it
                    let ab = (quatkit::RigidTransform::from_array_unchecked(p) * quatkit::RigidTransform::from_array_unchecked(q)).to_array();
                    if ab.iter().all(|c| c.is_finite()) {
                        return Ok(Py::new(py, PyRigidTransform::from(Batch::one(ab)))?.into_any());
                    }
                }
            }
            fn typed<T: Elem>(py: Python<'_>, x: &Batch<T, 7>, y: &Batch<T, 7>) -> PyResult<PyRigidTransform> {
                let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
                Ok(PyRigidTransform::from(batch(py, CTX, &shape, |o| rigid::compose(&a, &b, o))?))
            }
            let r = both_precisions!(CTX, "transforms", &self.data, b, |x, y| typed(py, x, y))?;
            return Ok(Py::new(py, r)?.into_any());
        }
        if let Ok(o) = other.cast::<PyRotation>() {
            fn typed<T: Elem>(py: Python<'_>, x: &Batch<T, 7>, y: &Batch<T>) -> PyResult<PyRigidTransform> {
                let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
                Ok(PyRigidTransform::from(batch(py, CTX, &shape, |o| rigid::compose_transform_rotation(&a, &b, o))?))
            }
            let r = both_precisions!(CTX, "transform and rotation", &self.data, &o.get().data, |x, y| typed(py, x, y))?;
            return Ok(Py::new(py, r)?.into_any());
        }
        Ok(py.NotImplemented())
    }

    /// ``r * T`` for a ``Rotation`` ``r``: ``T`` first, then the rotation, ``(R_r R, R_r t)``.
    fn __rmul__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        const CTX: &str = "Rotation * RigidTransform";
        let Ok(o) = other.cast::<PyRotation>() else {
            return Ok(py.NotImplemented());
        };
        fn typed<T: Elem>(py: Python<'_>, r: &Batch<T>, x: &Batch<T, 7>) -> PyResult<PyRigidTransform> {
            let (shape, a, b) = pair(CTX, (r.items(), r.shape()), (x.items(), x.shape()))?;
            Ok(PyRigidTransform::from(batch(py, CTX, &shape, |o| rigid::compose_rotation_transform(&a, &b, o))?))
        }
        let r = both_precisions!(CTX, "rotation and transform", &o.get().data, &self.data, |x, y| typed(py, x, y))?;
        Ok(Py::new(py, r)?.into_any())
    }

    /// ``T ** h``: the screw power ``Exp(h Log(T))`` — ``h`` times the motion along its
    /// screw (``T ** 0.5`` applied twice is ``T``; ``T ** -1 == T.inv()``). ``h`` is a number
    /// or an array; they broadcast.
    fn __pow__(&self, py: Python<'_>, h: &Bound<'_, PyAny>, modulo: Option<&Bound<'_, PyAny>>) -> PyResult<Py<PyAny>> {
        const CTX: &str = "RigidTransform **";
        if modulo.is_some_and(|m| !m.is_none()) {
            return Err(PyTypeError::new_err(format!("{CTX}: a modulo argument is not supported")));
        }
        fn typed<T: Elem>(py: Python<'_>, x: &Batch<T, 7>, h: &Bound<'_, PyAny>) -> PyResult<Option<PyRigidTransform>> {
            let Some(h) = crate::input::Reals::<T>::parse(h, "RigidTransform **: exponent")? else {
                return Ok(None);
            };
            let (shape, a, hh) = pair(CTX, (x.items(), x.shape()), (h.values()?, h.shape()))?;
            Ok(Some(PyRigidTransform::from(batch(py, CTX, &shape, |o| rigid::powf(&a, &hh, o))?)))
        }
        match dispatch!(&self.data, b => typed(py, b, h))? {
            Some(r) => Ok(Py::new(py, r)?.into_any()),
            None => Ok(py.NotImplemented()),
        }
    }

    /// The inverse transforms ``(Rᵀ, −Rᵀ t)``.
    fn inv(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(dispatch!(&self.data, b => PyRigidTransform::from(batch(py, "RigidTransform.inv", b.shape(), |o| rigid::inverse(b.items(), o))?)))
    }

    /// mean(weights=None, axis=None) -> RigidTransform
    ///
    /// The mean of rigid transforms, as scipy's: the chordal L2 mean of the rotations
    /// (``Rotation.mean``) and the weighted arithmetic mean of the translations. ``axis`` and
    /// ``weights`` as in ``Rotation.mean`` (``axis=None`` averages everything; weights
    /// non-negative, broadcastable to the transforms' shape, or one per element along an int
    /// ``axis``).
    #[pyo3(signature = (weights = None, axis = None))]
    fn mean(&self, py: Python<'_>, weights: Option<&Bound<'_, PyAny>>, axis: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        const CTX: &str = "RigidTransform.mean";
        Ok(dispatch!(&self.data, b => PyRigidTransform::from(crate::representations::grouped_mean(py, b, weights, axis, CTX, "transform", |t, w, o| rigid::mean(t, w, o))?)))
    }

    /// approx_equal(other, atol=1e-8, rtol=0.0) -> bool or ndarray
    ///
    /// ``True`` where the rotation angle between the two is at most ``atol`` (radians) and
    /// their translations differ by at most ``atol + rtol ‖t_other‖`` (Euclidean). Broadcast.
    #[pyo3(signature = (other, atol = 1e-8, rtol = 0.0))]
    fn approx_equal<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>, atol: f64, rtol: f64) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "RigidTransform.approx_equal";
        let b = transform_data(other, "RigidTransform.approx_equal: other")?;
        for (name, v) in [("atol", atol), ("rtol", rtol)] {
            if !v.is_finite() || v < 0.0 {
                return Err(PyValueError::new_err(format!("{CTX}: {name} must be a finite non-negative number, got {}", crate::errors::num(v))));
            }
        }
        fn typed<'py, T: Elem>(py: Python<'py>, x: &Batch<T, 7>, y: &Batch<T, 7>, atol: f64, rtol: f64) -> PyResult<Bound<'py, PyAny>> {
            let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
            let (atol, rtol) = (T::lit(atol), T::lit(rtol));
            bools(py, CTX, &shape, |o| {
                quatkit::batch::kernel::map2(("a", &a), ("other", &b), o, |p, q| {
                    let size = Quaternion::new(T::zero(), q[4], q[5], q[6]).norm();
                    xf(p).approx_eq(xf(q), atol, atol + rtol * size)
                })
            })
        }
        both_precisions!(CTX, "transforms", &self.data, b, |x, y| typed(py, x, y, atol, rtol))
    }

    /// Equality of rigid motions, exact and elementwise (broadcast): the same translation and
    /// the same rotation (``q == p`` or ``q == −p``).
    fn __eq__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.equal(py, other, true)
    }

    fn __ne__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.equal(py, other, false)
    }

    /// ``True`` for a single transform (shape ``()``), as scipy's ``RigidTransform.single``.
    #[getter]
    fn single(&self) -> bool {
        self.data.is_single()
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let r = self.rotation(py)?;
        Ok(format!(
            "RigidTransform.from_components({}, Rotation.from_quat({}))",
            self.translation(py)?.repr()?,
            r.data.view(py)?.repr()?
        ))
    }

    /// concatenate(transforms) -> RigidTransform
    ///
    /// Joins transforms along the first axis (a single transform counts as shape ``(1,)``);
    /// the other axes must agree, and so must the dtypes. ``TypeError`` for an item that is
    /// not a ``RigidTransform``, ``ValueError`` for none or mismatched shapes (naming the item).
    #[staticmethod]
    fn concatenate(transforms: &Bound<'_, PyAny>) -> PyResult<Self> {
        const CTX: &str = "RigidTransform.concatenate";
        let items: Vec<Bound<'_, PyAny>> = transforms.try_iter()?.collect::<PyResult<_>>()?;
        let parts: Vec<&Transforms> = items.iter().enumerate().map(|(i, t)| transform_data(t, &format!("{CTX}: transforms[{i}]"))).collect::<PyResult<_>>()?;
        Ok(PyRigidTransform { data: concatenate_data(CTX, "transforms", &parts)? })
    }

    /// from_scipy(tf) -> RigidTransform
    ///
    /// From a ``scipy.spatial.transform.RigidTransform`` (scipy ≥ 1.16), through its components
    /// — the translations and scipy's unit quaternions — so nothing is re-orthogonalised
    /// (both libraries: active transforms ``p' = R p + t``, the same composition order).
    #[staticmethod]
    fn from_scipy(py: Python<'_>, tf: &Bound<'_, PyAny>) -> PyResult<Self> {
        let parts = tf.call_method0("as_components").map_err(|e| {
            PyTypeError::new_err(format!(
                "RigidTransform.from_scipy: expected a scipy.spatial.transform.RigidTransform, got {} (calling its as_components() failed: {})",
                crate::input::name_of(tf),
                e.value(py)
            ))
        })?;
        let (translation, rotation): (Bound<'_, PyAny>, Bound<'_, PyAny>) = parts.extract().map_err(|_| {
            PyTypeError::new_err("RigidTransform.from_scipy: as_components() did not return (translation, rotation)")
        })?;
        let rotation = py.get_type::<PyRotation>().call_method1("from_scipy", (rotation,))?;
        Self::from_components(py, &translation, &rotation)
    }

    /// to_scipy() -> scipy.spatial.transform.RigidTransform
    ///
    /// The same transforms as a scipy ``RigidTransform`` (scipy ≥ 1.16, which quatkit does not
    /// depend on), built from the components.
    fn to_scipy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        const NEEDS: &str = "RigidTransform.to_scipy needs scipy >= 1.16 (its RigidTransform), which quatkit does not depend on: pip install scipy";
        let module = py.import("scipy.spatial.transform").map_err(|_| PyImportError::new_err(NEEDS))?;
        let class = module.getattr("RigidTransform").map_err(|_| PyImportError::new_err(NEEDS))?;
        let rotation = Bound::new(py, self.rotation(py)?)?.call_method0("to_scipy")?;
        class.call_method1("from_components", (self.translation(py)?, rotation))
    }
}

/// The elements of `parts` joined along their first axis (a single element counts as shape
/// `(1,)`): the axes after the first must agree, and so must the precisions. `kind` names the
/// items in errors (`"transforms[2] has shape …"`).
fn concatenate_data<const N: usize>(ctx: &str, kind: &str, parts: &[&Data<N>]) -> PyResult<Data<N>> {
    use quatkit::batch::shape::format_shape;
    let Some(first) = parts.first() else {
        return Err(PyValueError::new_err(format!("{ctx}: need at least one of the {kind}")));
    };
    let rest = |s: &[usize]| -> Vec<usize> { s.get(1..).map(<[usize]>::to_vec).unwrap_or_default() };
    let tail = rest(first.shape());
    let mut n0 = 0usize;
    for (i, p) in parts.iter().enumerate() {
        if p.dtype_name() != first.dtype_name() {
            return Err(crate::errors::mixed_precision(ctx, kind, first.dtype_name(), p.dtype_name()));
        }
        if rest(p.shape()) != tail {
            return Err(PyValueError::new_err(format!(
                "{ctx}: {kind}[{i}] has shape {}, which does not match shape {} on the axes after the first",
                format_shape(p.shape()),
                format_shape(first.shape())
            )));
        }
        n0 = n0.checked_add(p.shape().first().copied().unwrap_or(1)).ok_or_else(|| internal("too many elements"))?;
    }
    let mut shape = vec![n0];
    shape.extend(&tail);
    fn join<'a, T: Elem, const N: usize>(ctx: &str, parts: impl Iterator<Item = Option<&'a Batch<T, N>>>, shape: &[usize]) -> PyResult<Batch<T, N>> {
        let mut v = vec_with_capacity(ctx, crate::errors::count(ctx, shape)?)?;
        for p in parts {
            v.extend_from_slice(p.ok_or_else(|| internal("precision checked above"))?.items());
        }
        Batch::new(v, shape)
    }
    Ok(match first {
        Data::F64(_) => Data::F64(join(ctx, parts.iter().map(|p| if let Data::F64(b) = p { Some(b) } else { None }), &shape)?),
        Data::F32(_) => Data::F32(join(ctx, parts.iter().map(|p| if let Data::F32(b) = p { Some(b) } else { None }), &shape)?),
    })
}

impl PyRigidTransform {
    fn equal<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>, eq: bool) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "RigidTransform ==";
        let Ok(o) = other.cast::<PyRigidTransform>() else {
            return Ok(py.NotImplemented().into_bound(py));
        };
        fn typed<'py, T: Elem>(py: Python<'py>, x: &Batch<T, 7>, y: &Batch<T, 7>, eq: bool) -> PyResult<Bound<'py, PyAny>> {
            let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
            bools(py, CTX, &shape, |o| {
                quatkit::batch::kernel::map2(("a", &a), ("b", &b), o, |p, q| {
                    let same = xf(p).rotation().same_rotation(xf(q).rotation()) && p[4..] == q[4..];
                    same == eq
                })
            })
        }
        both_precisions!(CTX, "transforms", &self.data, &o.get().data, |x, y| typed(py, x, y, eq))
    }
}

/// Adds `RigidTransform`, its iterator, `sclerp` and the unpickler to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRigidTransform>()?;
    m.add_class::<RigidTransformIterator>()?;
    m.add_function(wrap_pyfunction!(sclerp, m)?)?;
    m.add_function(wrap_pyfunction!(_rigid_transform_from_array, m)?)?;
    Ok(())
}
