//! `quatkit.Quaternion`: an array of quaternions (any shape, `()` for one), float64 or float32.

use crate::rotation::PyRotation;
use crate::store::*;
use crate::with_t;
use numpy::{PyArrayDyn, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};
use quatkit::batch::{self, algebra};
use num_traits::Zero;
use quatkit::Error;

/// Quaternion(w, x, y, z, *, dtype=None) or Quaternion(components, *, dtype=None)
///
/// An array of quaternions ``q = w + xi + yj + zk = [s, v]`` of any shape (``()`` for a
/// single one), stored scalar first as ``[w, x, y, z]``, float64 or float32, with the
/// Hamilton algebra ``i² = j² = k² = ijk = −1``, ``ij = k``, ``ji = −k``.
///
/// ``w, x, y, z`` may be numbers or arrays (they broadcast); ``components`` is an array of
/// shape ``(..., 4)``. ``Quaternion(s)`` with one real number is the real quaternion
/// ``[s, 0]``. The dtype follows the input (float32 stays float32; Python numbers, lists and
/// integer arrays give float64) unless ``dtype`` is given. NaN or infinite components are a
/// ``ValueError``.
///
/// Arithmetic follows NumPy broadcasting: ``+ - * /`` between quaternions and with real
/// numbers or real arrays (``q / p = q p⁻¹``), ``q ** t`` (``exp(t ln q)``), ``abs(q)``
/// (the norm), ``-q``, ``==`` (componentwise, one bool per quaternion). float32 and float64
/// are never mixed: combining them is a ``TypeError``; use ``astype``.
///
/// Quaternion algebra does not identify ``q`` with ``-q``; for rotations see ``Rotation``.
#[pyclass(name = "Quaternion", module = "quatkit", frozen)]
pub struct PyQuaternion {
    pub s: QStore,
}

#[derive(Clone, Copy, PartialEq)]
enum Op {
    Add,
    Sub,
    Mul,
    Div,
}

impl Op {
    fn name(self) -> &'static str {
        match self {
            Op::Add => "+",
            Op::Sub => "-",
            Op::Mul => "*",
            Op::Div => "/",
        }
    }
}

fn wrap(py: Python<'_>, s: QStore) -> PyResult<Py<PyAny>> {
    Ok(Py::new(py, PyQuaternion { s })?.into_any())
}

fn mix_err(what: &str, a: Dt, b: Dt) -> PyErr {
    PyTypeError::new_err(format!(
        "{what}: cannot combine {} and {} quaternions; quatkit never converts silently: use .astype()",
        a.name(),
        b.name()
    ))
}

fn qq<T: Elem>(py: Python<'_>, op: Op, x: View<'_, T>, y: View<'_, T>) -> PyResult<QStore> {
    let ctx = match op {
        Op::Add => "quaternion +",
        Op::Sub => "quaternion -",
        Op::Mul => "quaternion *",
        Op::Div => "quaternion /",
    };
    let shape = broadcast(&[x.shape, y.shape], ctx)?;
    let (xa, ya) = (expand(x.data, x.shape, &shape), expand(y.data, y.shape, &shape));
    out_q::<T>(py, &shape, ctx, |o| match op {
        Op::Add => algebra::add(&xa, &ya, o),
        Op::Sub => algebra::sub(&xa, &ya, o),
        Op::Mul => algebra::mul(&xa, &ya, o),
        Op::Div => algebra::div(&xa, &ya, o),
    })
}

fn qr<T: Elem>(py: Python<'_>, op: Op, reflected: bool, q: View<'_, T>, s: &[T], s_shape: &[usize]) -> PyResult<QStore> {
    let ctx = match op {
        Op::Add => "quaternion +",
        Op::Sub => "quaternion -",
        Op::Mul => "quaternion *",
        Op::Div => "quaternion /",
    };
    let shape = broadcast(&[q.shape, s_shape], ctx)?;
    let (qa, sa) = (expand(q.data, q.shape, &shape), expand(s, s_shape, &shape));
    out_q::<T>(py, &shape, ctx, |o| match (op, reflected) {
        (Op::Add, _) => algebra::add_real(&qa, &sa, o),
        (Op::Sub, false) => algebra::sub_real(&qa, &sa, o),
        (Op::Sub, true) => algebra::real_sub(&sa, &qa, o),
        (Op::Mul, _) => algebra::scale(&qa, &sa, o),
        (Op::Div, false) => algebra::div_real(&qa, &sa, o),
        (Op::Div, true) => algebra::real_div(&sa, &qa, o),
    })
}

/// `true` for what may be read as an array of real numbers.
fn array_like(obj: &Bound<'_, PyAny>) -> PyResult<bool> {
    if obj.cast::<PyUntypedArray>().is_ok() || obj.cast::<PyList>().is_ok() || obj.cast::<PyTuple>().is_ok() {
        return Ok(true);
    }
    let generic = obj.py().import("numpy")?.getattr("generic")?;
    obj.is_instance(&generic)
}

fn binop(py: Python<'_>, a: &QStore, other: &Bound<'_, PyAny>, op: Op, reflected: bool) -> PyResult<Py<PyAny>> {
    if let Ok(b) = other.cast::<PyQuaternion>() {
        let b = &b.get().s;
        if b.dt() != a.dt() {
            return Err(mix_err(&format!("quaternion {}", op.name()), a.dt(), b.dt()));
        }
        let (x, y) = if reflected { (b, a) } else { (a, b) };
        let s = with_t!(a.dt(), T => qq::<T>(py, op, T::view(x).unwrap(), T::view(y).unwrap())?);
        return wrap(py, s);
    }
    if other.cast::<PyRotation>().is_ok() {
        return Ok(py.NotImplemented());
    }
    let dt = a.dt();
    if let Some(x) = real_scalar(other) {
        let s = with_t!(dt, T => qr::<T>(py, op, reflected, T::view(a).unwrap(), &[T::from_f64(x)], &[])?);
        return wrap(py, s);
    }
    if array_like(other)? {
        let arr = float_array(other, Some(dt), &format!("quaternion {}: the real operand", op.name()))?;
        let s = with_t!(dt, T => qr::<T>(py, op, reflected, T::view(a).unwrap(), T::farr(&arr).unwrap(), arr.shape())?);
        return wrap(py, s);
    }
    Ok(py.NotImplemented())
}

type UnaryKernel<T> = fn(&[[T; 4]], &mut [[T; 4]]) -> Result<(), Error>;

fn unary<T: Elem>(py: Python<'_>, s: &QStore, ctx: &str, k: UnaryKernel<T>) -> PyResult<QStore> {
    let v = T::view(s).unwrap();
    out_q::<T>(py, v.shape, ctx, |o| k(v.data, o))
}

/// Builds quaternions from an array `(..., 4)` (copied: the object owns its data).
pub fn from_components(py: Python<'_>, obj: &Bound<'_, PyAny>, want: Option<Dt>, what: &str) -> PyResult<QStore> {
    let arr = float_array(obj, want, what)?;
    let shape = lead(arr.shape(), &[4], what)?.to_vec();
    with_t!(arr.dt(), T => {
        let d: &[T] = T::farr(&arr).unwrap();
        check_finite(d, 4, &shape, what)?;
        let q: &[[T; 4]] = packed(d);
        out_q::<T>(py, &shape, what, |o| {
            o.copy_from_slice(q);
            Ok(())
        })
    })
}

/// Casts quaternions to another precision (float64 → float32 rounds to nearest).
pub fn astype_store(py: Python<'_>, s: &QStore, to: Dt) -> PyResult<QStore> {
    if s.dt() == to {
        return Ok(s.clone_ref(py));
    }
    with_t!(s.dt(), A => with_t!(to, B => {
        let v = A::view(s).unwrap();
        out_q::<B>(py, v.shape, "astype", |o| {
            for (o, q) in o.iter_mut().zip(v.data) {
                *o = q.map(|c| B::from_f64(quatkit::Real::as_f64(c)));
            }
            Ok(())
        })
    }))
}

pub fn reshape_store(py: Python<'_>, s: &QStore, args: &Bound<'_, PyTuple>) -> PyResult<QStore> {
    let shape: Vec<i64> = if args.len() == 1 {
        let a = args.get_item(0)?;
        if let Ok(n) = a.extract::<i64>() {
            vec![n]
        } else {
            a.extract().map_err(|_| PyTypeError::new_err("reshape: the shape must be ints or a tuple of ints"))?
        }
    } else {
        args.extract()?
    };
    let mut full: Vec<i64> = shape;
    full.push(4);
    let arr = s.components(py)?;
    let res = arr.call_method1("reshape", (PyTuple::new(py, full)?,)).map_err(|e| {
        PyValueError::new_err(format!("reshape: cannot reshape shape {} to the shape asked: {}", fmt_shape(s.shape()), e.value(py)))
    })?;
    QStore::from_own_array(py, res)
}

pub fn shape_tuple<'py>(py: Python<'py>, s: &QStore) -> PyResult<Bound<'py, PyTuple>> {
    PyTuple::new(py, s.shape())
}

/// One component (0 = w … 3 = z): a scalar for one quaternion, a read-only view for a batch.
fn component<'py>(py: Python<'py>, s: &QStore, k: usize) -> PyResult<Bound<'py, PyAny>> {
    match s {
        QStore::One64(q) => q[k].to_py(py),
        QStore::One32(q) => q[k].to_py(py),
        _ => {
            let arr = s.components(py)?;
            arr.get_item((pyo3::types::PyEllipsis::get(py), k))
        }
    }
}

pub fn array_protocol<'py>(
    py: Python<'py>,
    s: &QStore,
    dtype: Option<&Bound<'py, PyAny>>,
    copy: Option<bool>,
) -> PyResult<Bound<'py, PyAny>> {
    let arr = s.components(py)?;
    if let Some(d) = dtype.filter(|d| !d.is_none()) {
        return arr.call_method1("astype", (d,));
    }
    if copy == Some(true) && !s.is_single() {
        return arr.call_method0("copy");
    }
    Ok(arr)
}

fn fmt_float(py: Python<'_>, x: f64) -> PyResult<String> {
    Ok(pyo3::types::PyFloat::new(py, x).repr()?.to_string())
}

#[pymethods]
impl PyQuaternion {
    #[new]
    #[pyo3(signature = (*args, dtype = None))]
    fn new(py: Python<'_>, args: &Bound<'_, PyTuple>, dtype: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let want = dtype_arg(dtype)?;
        match args.len() {
            1 => {
                let a = args.get_item(0)?;
                if let Ok(q) = a.cast::<PyQuaternion>() {
                    let s = &q.get().s;
                    return Ok(PyQuaternion { s: astype_store(py, s, want.unwrap_or(s.dt()))? });
                }
                if let Some(x) = real_scalar(&a) {
                    check_finite(&[x], 1, &[], "Quaternion")?;
                    return Ok(PyQuaternion {
                        s: with_t!(want.unwrap_or(Dt::F64), T => T::wrap_one([T::from_f64(x), T::zero(), T::zero(), T::zero()])),
                    });
                }
                if let Ok(arr) = a.cast::<PyUntypedArray>() {
                    if arr.ndim() == 0 {
                        let s = from_components(py, &a.call_method1("reshape", ((1,),))?, want, "Quaternion")?;
                        return Ok(PyQuaternion { s: with_t!(s.dt(), T => T::wrap_one([T::view(&s).unwrap().data[0][0], T::zero(), T::zero(), T::zero()])) });
                    }
                }
                Ok(PyQuaternion { s: from_components(py, &a, want, "Quaternion")? })
            }
            4 => {
                let items: Vec<Bound<'_, PyAny>> = args.iter().collect();
                let scalars: Vec<Option<f64>> = items.iter().map(real_scalar).collect();
                if scalars.iter().all(Option::is_some) {
                    let v: Vec<f64> = scalars.into_iter().map(Option::unwrap).collect();
                    check_finite(&v, 4, &[], "Quaternion")?;
                    return Ok(PyQuaternion {
                        s: with_t!(want.unwrap_or(Dt::F64), T => T::wrap_one([T::from_f64(v[0]), T::from_f64(v[1]), T::from_f64(v[2]), T::from_f64(v[3])])),
                    });
                }
                // the dtype: given, else float32 if any argument is a float32 array
                let dt = want.unwrap_or_else(|| {
                    if items.iter().any(|a| a.cast::<PyArrayDyn<f32>>().is_ok()) {
                        Dt::F32
                    } else {
                        Dt::F64
                    }
                });
                let names = ["Quaternion: w", "Quaternion: x", "Quaternion: y", "Quaternion: z"];
                let arrs = items.iter().zip(names).map(|(a, n)| float_array(a, Some(dt), n)).collect::<PyResult<Vec<_>>>()?;
                let shapes: Vec<&[usize]> = arrs.iter().map(|a| a.shape()).collect();
                let shape = broadcast(&shapes, "Quaternion(w, x, y, z)")?;
                let s = with_t!(dt, T => {
                    let parts: Vec<std::borrow::Cow<'_, [T]>> = arrs.iter().map(|a| expand(T::farr(a).unwrap(), a.shape(), &shape)).collect();
                    for (p, n) in parts.iter().zip(names) {
                        check_finite(p, 1, &shape, n)?;
                    }
                    out_q::<T>(py, &shape, "Quaternion", |o| {
                        for (i, q) in o.iter_mut().enumerate() {
                            for k in 0..4 {
                                let p = &parts[k];
                                q[k] = p[if p.len() == 1 { 0 } else { i }];
                            }
                        }
                        Ok(())
                    })?
                });
                Ok(PyQuaternion { s })
            }
            n => Err(PyTypeError::new_err(format!(
                "Quaternion() takes w, x, y, z or one array of shape (..., 4); got {n} positional arguments"
            ))),
        }
    }

    /// The scalar part ``w`` (= ``s``): a number for one quaternion, an array of ``shape``
    /// (a read-only view) for a batch.
    #[getter]
    fn w<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        component(py, &self.s, 0)
    }

    /// The coefficient ``x`` of ``i``.
    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        component(py, &self.s, 1)
    }

    /// The coefficient ``y`` of ``j``.
    #[getter]
    fn y<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        component(py, &self.s, 2)
    }

    /// The coefficient ``z`` of ``k``.
    #[getter]
    fn z<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        component(py, &self.s, 3)
    }

    /// The scalar part ``s = w`` of ``q = [s, v]``.
    #[getter]
    fn scalar<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        component(py, &self.s, 0)
    }

    /// The vector part ``v = (x, y, z)`` of ``q = [s, v]``, an array of shape ``(..., 3)``.
    #[getter]
    fn vector<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let arr = self.s.components(py)?;
        let sl = pyo3::types::PySlice::new(py, 1, 4, 1);
        arr.get_item((pyo3::types::PyEllipsis::get(py), sl))
    }

    /// The components ``[w, x, y, z]`` as an array of shape ``(..., 4)`` (read-only for a
    /// batch: it is the object's own buffer; ``np.array(q)`` gives a writable copy).
    #[getter]
    fn components<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.s.components(py)
    }

    /// The shape of the array of quaternions (``()`` for one).
    #[getter]
    fn shape<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        shape_tuple(py, &self.s)
    }

    /// ``numpy.dtype('float64')`` or ``numpy.dtype('float32')``.
    #[getter]
    fn dtype<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dtype_obj(py, self.s.dt())
    }

    /// The number of dimensions of ``shape``.
    #[getter]
    fn ndim(&self) -> usize {
        self.s.shape().len()
    }

    /// The number of quaternions.
    #[getter]
    fn size(&self) -> usize {
        self.s.size()
    }

    fn __add__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binop(py, &self.s, o, Op::Add, false)
    }
    fn __radd__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binop(py, &self.s, o, Op::Add, true)
    }
    fn __sub__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binop(py, &self.s, o, Op::Sub, false)
    }
    fn __rsub__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binop(py, &self.s, o, Op::Sub, true)
    }
    /// The Hamilton product ``q q' = [s s' − v·v', v × v' + s v' + s' v]`` (or scaling by a real).
    fn __mul__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binop(py, &self.s, o, Op::Mul, false)
    }
    fn __rmul__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binop(py, &self.s, o, Op::Mul, true)
    }
    /// Right division ``q / p = q p⁻¹``; ``ValueError`` for a zero divisor.
    fn __truediv__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binop(py, &self.s, o, Op::Div, false)
    }
    fn __rtruediv__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        binop(py, &self.s, o, Op::Div, true)
    }

    /// ``q ** t = exp(t ln q)`` for a real ``t`` (number or array, broadcast), principal branch.
    fn __pow__(&self, py: Python<'_>, t: &Bound<'_, PyAny>, modulo: Option<&Bound<'_, PyAny>>) -> PyResult<Py<PyAny>> {
        if modulo.is_some_and(|m| !m.is_none()) {
            return Err(PyTypeError::new_err("pow() with a modulus is not defined for quaternions"));
        }
        let dt = self.s.dt();
        let (data, shape): (FArrOrScalar<'_>, Vec<usize>) = if let Some(x) = real_scalar(t) {
            (FArrOrScalar::Scalar(x), vec![])
        } else if t.cast::<PyQuaternion>().is_err() && array_like(t)? {
            let a = float_array(t, Some(dt), "quaternion **: the exponent")?;
            let sh = a.shape().to_vec();
            (FArrOrScalar::Arr(a), sh)
        } else {
            return Ok(py.NotImplemented());
        };
        let s = with_t!(dt, T => {
            let tt: Vec<T>;
            let ts: &[T] = match &data {
                FArrOrScalar::Scalar(x) => { tt = vec![T::from_f64(*x)]; &tt }
                FArrOrScalar::Arr(a) => T::farr(a).unwrap(),
            };
            check_finite(ts, 1, &shape, "quaternion **: the exponent")?;
            let v = T::view(&self.s).unwrap();
            let out = broadcast(&[v.shape, &shape], "quaternion **")?;
            let (qa, ta) = (expand(v.data, v.shape, &out), expand(ts, &shape, &out));
            out_q::<T>(py, &out, "quaternion **", |o| algebra::powf(&qa, &ta, o))?
        });
        wrap(py, s)
    }

    fn __neg__(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(PyQuaternion { s: with_t!(self.s.dt(), T => unary::<T>(py, &self.s, "negation", algebra::neg)?) })
    }

    fn __pos__(&self, py: Python<'_>) -> Self {
        PyQuaternion { s: self.s.clone_ref(py) }
    }

    /// The norm ``‖q‖ = sqrt(q q*)``, as ``norm()``.
    fn __abs__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.norm(py)
    }

    /// The norm (length) ``‖q‖ = sqrt(q q*) = sqrt(s² + x² + y² + z²)``, overflow- and
    /// underflow-safe: a number for one quaternion, an array of ``shape`` for a batch.
    fn norm<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            out_real::<T>(py, v.shape, "norm", |o| algebra::norm(v.data, o))
        })
    }

    /// The conjugate ``q* = [s, −v]``; ``(q1 q0)* = q0* q1*``.
    fn conj(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(PyQuaternion { s: with_t!(self.s.dt(), T => unary::<T>(py, &self.s, "conj", algebra::conj)?) })
    }

    /// The inverse ``q⁻¹ = q* / ‖q‖²`` (``q q⁻¹ = q⁻¹ q = 1``); ``ValueError`` naming the first
    /// zero quaternion.
    fn inverse(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(PyQuaternion { s: with_t!(self.s.dt(), T => unary::<T>(py, &self.s, "inverse", algebra::inverse)?) })
    }

    /// The unit quaternion ``q / ‖q‖``; ``ValueError`` naming the first zero quaternion.
    fn normalized(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(PyQuaternion { s: with_t!(self.s.dt(), T => unary::<T>(py, &self.s, "normalized", batch::normalize)?) })
    }

    /// The Euclidean inner product of the components ``q·p = s s' + v·v'`` (broadcast).
    fn dot<'py>(&self, py: Python<'py>, other: &Bound<'py, PyQuaternion>) -> PyResult<Bound<'py, PyAny>> {
        let b = &other.get().s;
        if b.dt() != self.s.dt() {
            return Err(mix_err("dot", self.s.dt(), b.dt()));
        }
        with_t!(self.s.dt(), T => {
            let (x, y) = (T::view(&self.s).unwrap(), T::view(b).unwrap());
            let shape = broadcast(&[x.shape, y.shape], "dot")?;
            let (xa, ya) = (expand(x.data, x.shape, &shape), expand(y.data, y.shape, &shape));
            out_real::<T>(py, &shape, "dot", |o| algebra::dot(&xa, &ya, o))
        })
    }

    /// The exponential ``exp([s, v]) = e^s [cos‖v‖, sin‖v‖ v/‖v‖]`` (exact for tiny ``v``).
    fn exp(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(PyQuaternion { s: with_t!(self.s.dt(), T => unary::<T>(py, &self.s, "exp", algebra::exp)?) })
    }

    /// The principal logarithm ``ln q = [ln‖q‖, atan2(‖v‖, s) v/‖v‖]``; for a negative real
    /// ``q = s < 0`` it is ``[ln|s|, (π, 0, 0)]``, and ``ln 0 = [−∞, 0]``.
    fn log(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(PyQuaternion { s: with_t!(self.s.dt(), T => unary::<T>(py, &self.s, "log", algebra::ln)?) })
    }

    /// The same quaternions in another precision (``numpy.float64`` or ``numpy.float32``).
    fn astype(&self, py: Python<'_>, dtype: &Bound<'_, PyAny>) -> PyResult<Self> {
        let to = dtype_arg(Some(dtype))?.unwrap_or(self.s.dt());
        Ok(PyQuaternion { s: astype_store(py, &self.s, to)? })
    }

    /// The same quaternions with a new ``shape`` (same number of elements; ``-1`` infers one).
    #[pyo3(signature = (*shape))]
    fn reshape(&self, py: Python<'_>, shape: &Bound<'_, PyTuple>) -> PyResult<Self> {
        Ok(PyQuaternion { s: reshape_store(py, &self.s, shape)? })
    }

    /// Componentwise equality: one bool per quaternion (``q == -q`` is False).
    fn __eq__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.compare(py, other, true)
    }

    fn __ne__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.compare(py, other, false)
    }

    fn __getitem__(&self, py: Python<'_>, key: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(PyQuaternion { s: getitem(py, &self.s, key, "Quaternion")? })
    }

    fn __len__(&self) -> PyResult<usize> {
        len(&self.s, "Quaternion")
    }

    fn __iter__(&self, py: Python<'_>) -> PyResult<crate::store_iter::Iter> {
        let n = len(&self.s, "Quaternion")?;
        Ok(crate::store_iter::Iter { src: self.s.clone_ref(py), rotation: false, i: 0, n })
    }

    #[pyo3(signature = (dtype = None, copy = None))]
    fn __array__<'py>(&self, py: Python<'py>, dtype: Option<&Bound<'py, PyAny>>, copy: Option<bool>) -> PyResult<Bound<'py, PyAny>> {
        array_protocol(py, &self.s, dtype, copy)
    }

    /// NumPy defers to quatkit's operators (``array * q`` scales ``q``).
    #[classattr]
    #[pyo3(name = "__array_ufunc__")]
    fn array_ufunc(py: Python<'_>) -> Py<PyAny> {
        py.None()
    }

    #[classattr]
    #[pyo3(name = "__hash__")]
    fn hash_none(py: Python<'_>) -> Py<PyAny> {
        py.None()
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let comps = slf.get().s.components(py)?;
        PyTuple::new(py, [slf.get_type().into_any(), PyTuple::new(py, [comps])?.into_any()])
    }

    fn __copy__(slf: Bound<'_, Self>) -> Bound<'_, Self> {
        slf
    }

    fn __deepcopy__<'py>(slf: Bound<'py, Self>, _memo: &Bound<'py, PyAny>) -> Bound<'py, Self> {
        slf
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        match &self.s {
            QStore::One64(q) => Ok(format!(
                "Quaternion({}, {}, {}, {})",
                fmt_float(py, q[0])?,
                fmt_float(py, q[1])?,
                fmt_float(py, q[2])?,
                fmt_float(py, q[3])?
            )),
            _ => Ok(format!("Quaternion({})", self.s.components(py)?.repr()?)),
        }
    }
}

impl PyQuaternion {
    fn compare<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>, eq: bool) -> PyResult<Bound<'py, PyAny>> {
        let Ok(b) = other.cast::<PyQuaternion>() else {
            return Ok(py.NotImplemented().into_bound(py));
        };
        let b = &b.get().s;
        if b.dt() != self.s.dt() {
            return Err(mix_err("==", self.s.dt(), b.dt()));
        }
        with_t!(self.s.dt(), T => {
            let (x, y) = (T::view(&self.s).unwrap(), T::view(b).unwrap());
            let shape = broadcast(&[x.shape, y.shape], "==")?;
            let (xa, ya) = (expand(x.data, x.shape, &shape), expand(y.data, y.shape, &shape));
            out_bool(py, &shape, "==", |o| {
                for (i, o) in o.iter_mut().enumerate() {
                    let a = xa[if xa.len() == 1 { 0 } else { i }];
                    let b = ya[if ya.len() == 1 { 0 } else { i }];
                    *o = (a == b) == eq;
                }
                Ok(())
            })
        })
    }
}

enum FArrOrScalar<'py> {
    Scalar(f64),
    Arr(FArr<'py>),
}
