//! `quatkit.Quaternion`: an array of quaternions (any shape, `()` for one), float64 or
//! float32, with the Hamilton algebra. Every formula is in `quatkit::batch::algebra`.

use crate::array_base::{vec_copy, ArrayClass};
use crate::buffer::Dest;
use crate::broadcast::pair;
use crate::errors::{internal, mixed_precision};
use crate::input::{any_floats, check_finite, dtype_arg, finite_as, is_float32, real_scalar, Floats, Precision, Reals};
use crate::output::{quats, reals};
use crate::storage::{Batch, Elem, Quats};
use crate::{array_methods, dispatch, dispatch_floats};
use numpy::{PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyEllipsis, PySlice, PyTuple};
use quatkit::batch::algebra;
use quatkit::Error;

/// Quaternion(w, x, y, z, *, dtype=None) or Quaternion(components, *, dtype=None)
///
/// An array of quaternions ``q = w + xi + yj + zk = [s, v]`` of any shape (``()`` for a
/// single one), stored scalar first as ``[w, x, y, z]``, float64 or float32, with the
/// Hamilton algebra ``i² = j² = k² = ijk = −1``, ``ij = k``, ``ji = −k``. Immutable.
///
/// ``w, x, y, z`` may be numbers or arrays (they broadcast); ``components`` is an array of
/// shape ``(..., 4)``. ``Quaternion(s)`` with one real number (or a 0-d array) is the real
/// quaternion ``[s, 0]``. The dtype follows the input (float32 arrays and NumPy float32
/// numbers give float32; Python numbers, lists and integer arrays give float64) unless
/// ``dtype`` is given. NaN, infinite or (for float32) out-of-range components are a
/// ``ValueError``.
///
/// Arithmetic follows NumPy broadcasting: ``+ - * /`` between quaternions and with real
/// numbers or real arrays (``q / p = q p⁻¹``), ``q ** t`` (``exp(t ln q)``), ``abs(q)``
/// (the norm), ``-q``, ``==`` (componentwise, one bool per quaternion). Real operands must
/// be finite (NaN or infinity is a ``ValueError``, for every operator alike). float32 and
/// float64 are never mixed: combining them is a ``TypeError``; use ``astype``.
///
/// Quaternion algebra does not identify ``q`` with ``-q``; for rotations see ``Rotation``.
#[pyclass(name = "Quaternion", module = "quatkit", frozen)]
pub struct PyQuaternion {
    pub data: Quats,
}

impl ArrayClass for PyQuaternion {
    const NAME: &'static str = "Quaternion";
    fn data(&self) -> &Quats {
        &self.data
    }
    fn from_data(data: Quats) -> Self {
        PyQuaternion { data }
    }
    fn reduce<'py>(py: Python<'py>, components: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        let cls = py.get_type::<PyQuaternion>().into_any();
        PyTuple::new(py, [cls, PyTuple::new(py, [components])?.into_any()])
    }
}

array_methods!(PyQuaternion, QuaternionIterator, "quaternions");

/// A binary operator of the algebra.
#[derive(Clone, Copy, PartialEq)]
enum Op {
    Add,
    Sub,
    Mul,
    Div,
}

impl Op {
    fn context(self) -> &'static str {
        match self {
            Op::Add => "Quaternion +",
            Op::Sub => "Quaternion -",
            Op::Mul => "Quaternion *",
            Op::Div => "Quaternion /",
        }
    }
}

/// `x op y` for two quaternion batches (broadcast).
fn quat_op<T: Elem>(py: Python<'_>, op: Op, x: &Batch<T>, y: &Batch<T>) -> PyResult<Batch<T>> {
    let ctx = op.context();
    let (shape, a, b) = pair(ctx, (x.items(), x.shape()), (y.items(), y.shape()))?;
    quats(py, ctx, &shape, |o: Dest<'_, [T; 4]>| match op {
        Op::Add => algebra::add(&a, &b, o),
        Op::Sub => algebra::sub(&a, &b, o),
        Op::Mul => algebra::mul(&a, &b, o),
        Op::Div => algebra::div(&a, &b, o),
    })
}

/// `q op s` (or `s op q` when `reflected`) for a quaternion batch and a real operand.
fn real_op<T: Elem>(py: Python<'_>, op: Op, reflected: bool, q: &Batch<T>, s: &Reals<'_, T>) -> PyResult<Batch<T>> {
    let ctx = op.context();
    let (shape, a, r) = pair(ctx, (q.items(), q.shape()), (s.values()?, s.shape()))?;
    quats(py, ctx, &shape, |o: Dest<'_, [T; 4]>| match (op, reflected) {
        (Op::Add, _) => algebra::add_real(&a, &r, o),
        (Op::Sub, false) => algebra::sub_real(&a, &r, o),
        (Op::Sub, true) => algebra::real_sub(&r, &a, o),
        (Op::Mul, _) => algebra::scale(&a, &r, o),
        (Op::Div, false) => algebra::div_real(&a, &r, o),
        (Op::Div, true) => algebra::real_div(&r, &a, o),
    })
}

fn binop(py: Python<'_>, a: &Quats, other: &Bound<'_, PyAny>, op: Op, reflected: bool) -> PyResult<Option<Quats>> {
    if let Ok(b) = other.cast::<PyQuaternion>() {
        let b = &b.get().data;
        return Ok(Some(match (a, b) {
            (Quats::F64(x), Quats::F64(y)) => Quats::F64(if reflected { quat_op(py, op, y, x)? } else { quat_op(py, op, x, y)? }),
            (Quats::F32(x), Quats::F32(y)) => Quats::F32(if reflected { quat_op(py, op, y, x)? } else { quat_op(py, op, x, y)? }),
            _ => return Err(mixed_precision(op.context(), "quaternions", a.dtype_name(), b.dtype_name())),
        }));
    }
    let what = format!("{}: the real operand", op.context());
    dispatch!(a, q => match Reals::parse(other, &what)? {
        Some(s) => Ok(Some(Quats::from(real_op(py, op, reflected, q, &s)?))),
        None => Ok(None),
    })
}

/// A new `Quaternion` holding `data`, or `NotImplemented` (so that Python tries the other
/// operand's method) for `None`.
fn or_not_implemented(py: Python<'_>, data: Option<Quats>) -> PyResult<Py<PyAny>> {
    match data {
        Some(data) => Ok(Py::new(py, PyQuaternion { data })?.into_any()),
        None => Ok(py.NotImplemented()),
    }
}


/// A unary kernel over a batch, same shape out.
fn unary<T: Elem>(
    py: Python<'_>,
    b: &Batch<T>,
    ctx: &str,
    k: impl Fn(&[[T; 4]], Dest<'_, [T; 4]>) -> Result<(), Error> + Send + Sync,
) -> PyResult<Quats> {
    Ok(T::wrap(quats(py, ctx, b.shape(), |o| k(b.items(), o))?))
}

/// Quaternions from an array `(..., 4)` of precision `T` (copied: the object owns its data).
fn from_components_typed<T: Elem>(a: &Floats<'_, T>, what: &str) -> PyResult<Quats> {
    let shape = a.lead(&[4], what)?;
    check_finite(a.values()?, 4, &shape, what)?;
    Ok(T::wrap(Batch::new(vec_copy(a.rows::<4>()?, what)?, &shape)?))
}

/// Quaternions from an array `(..., 4)`, in precision `want` or the array's own.
pub fn from_components(obj: &Bound<'_, PyAny>, want: Option<Precision>, what: &str) -> PyResult<Quats> {
    dispatch_floats!(any_floats(obj, want, what)?, a => from_components_typed(&a, what))
}

/// The real quaternion `[s, 0, 0, 0]` in precision `p`.
fn real_quaternion(s: f64, p: Precision) -> PyResult<Quats> {
    const WHAT: &str = "Quaternion: the real part";
    Ok(match p {
        Precision::F64 => Quats::F64(Batch::one([finite_as(s, WHAT)?, 0.0, 0.0, 0.0])),
        Precision::F32 => Quats::F32(Batch::one([finite_as(s, WHAT)?, 0.0, 0.0, 0.0])),
    })
}

/// `Quaternion(w, x, y, z)` from four numbers or arrays (broadcast).
fn from_parts(items: &[Bound<'_, PyAny>], want: Option<Precision>) -> PyResult<Quats> {
    const NAMES: [&str; 4] = ["Quaternion: w", "Quaternion: x", "Quaternion: y", "Quaternion: z"];
    let p = want.unwrap_or(if items.iter().any(is_float32) { Precision::F32 } else { Precision::F64 });
    fn build<T: Elem>(items: &[Bound<'_, PyAny>]) -> PyResult<Quats> {
        if let Some(v) = items.iter().map(real_scalar).collect::<Option<Vec<f64>>>() {
            let mut q = [T::zero(); 4];
            for ((c, x), n) in q.iter_mut().zip(v).zip(NAMES) {
                *c = finite_as(x, n)?;
            }
            return Ok(T::wrap(Batch::one(q)));
        }
        let parts = items.iter().zip(NAMES).map(|(a, n)| crate::input::floats::<T>(a, n)).collect::<PyResult<Vec<_>>>()?;
        for (a, n) in parts.iter().zip(NAMES) {
            check_finite(a.values()?, 1, a.shape(), n)?;
        }
        let shapes: Vec<&[usize]> = parts.iter().map(|a| a.shape()).collect();
        let shape = crate::broadcast::shape_of("Quaternion(w, x, y, z)", &shapes)?;
        let cols = parts
            .iter()
            .map(|a| crate::broadcast::expand("Quaternion(w, x, y, z)", (a.values()?, a.shape()), &shape))
            .collect::<PyResult<Vec<_>>>()?;
        let n = crate::errors::count("Quaternion", &shape)?;
        let at = |k: usize, i: usize| cols[k][if cols[k].len() == 1 { 0 } else { i }];
        let mut v = crate::errors::vec_with_capacity("Quaternion", n)?;
        v.extend((0..n).map(|i| [at(0, i), at(1, i), at(2, i), at(3, i)]));
        Ok(T::wrap(Batch::new(v, &shape)?))
    }
    match p {
        Precision::F64 => build::<f64>(items),
        Precision::F32 => build::<f32>(items),
    }
}

/// One component (0 = w … 3 = z): a scalar for one quaternion, a read-only view for a batch.
fn component<'py>(py: Python<'py>, data: &Quats, k: usize) -> PyResult<Bound<'py, PyAny>> {
    dispatch!(data, b => match b.single() {
        Some(q) => q[k].to_py(py),
        None => b.view(py)?.into_any().get_item((PyEllipsis::get(py), k)),
    })
}

#[pymethods]
impl PyQuaternion {
    #[new]
    #[pyo3(signature = (*args, dtype = None))]
    fn new(args: &Bound<'_, PyTuple>, dtype: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let want = dtype_arg(dtype, "Quaternion")?;
        let items: Vec<Bound<'_, PyAny>> = args.iter().collect();
        let data = match items.as_slice() {
            [a] => {
                if let Ok(q) = a.cast::<PyQuaternion>() {
                    let d = &q.get().data;
                    return Ok(PyQuaternion { data: match want { Some(p) => crate::array_base::astype(d, p)?, None => d.clone() } });
                }
                let zero_d = a.cast::<PyUntypedArray>().is_ok_and(|arr| arr.ndim() == 0);
                // a 0-d array is read through its one element (a NumPy scalar of its dtype)
                let scalar = if zero_d { real_scalar(&a.call_method0("item")?).filter(|_| crate::input::is_real_dtype(a)) } else { real_scalar(a) };
                match scalar {
                    Some(s) => {
                        let p = want.unwrap_or(if is_float32(a) { Precision::F32 } else { Precision::F64 });
                        real_quaternion(s, p)?
                    }
                    None if zero_d => return Err(PyTypeError::new_err("Quaternion: a 0-d array must hold a real number")),
                    None => from_components(a, want, "Quaternion")?,
                }
            }
            [_, _, _, _] => from_parts(&items, want)?,
            _ => {
                return Err(PyTypeError::new_err(format!(
                    "Quaternion() takes w, x, y, z or one array of shape (..., 4); got {} positional arguments",
                    items.len()
                )))
            }
        };
        Ok(PyQuaternion { data })
    }

    /// The scalar part ``w`` (= ``s``): a number for one quaternion, a read-only array of
    /// ``shape`` for a batch.
    #[getter]
    fn w<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        component(py, &self.data, 0)
    }

    /// The coefficient ``x`` of ``i``.
    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        component(py, &self.data, 1)
    }

    /// The coefficient ``y`` of ``j``.
    #[getter]
    fn y<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        component(py, &self.data, 2)
    }

    /// The coefficient ``z`` of ``k``.
    #[getter]
    fn z<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        component(py, &self.data, 3)
    }

    /// The scalar part ``s = w`` of ``q = [s, v]``.
    #[getter]
    fn scalar<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        component(py, &self.data, 0)
    }

    /// The vector part ``v = (x, y, z)`` of ``q = [s, v]``, a read-only array ``(..., 3)``.
    #[getter]
    fn vector<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.data.view(py)?.get_item((PyEllipsis::get(py), PySlice::new(py, 1, 4, 1)))
    }

    /// The components ``[w, x, y, z]``, a read-only array ``(..., 4)`` sharing the object's
    /// buffer (``numpy.array(q)`` gives a writable copy).
    #[getter]
    fn components<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.data.view(py)
    }

    fn __add__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        or_not_implemented(py, binop(py, &self.data, o, Op::Add, false)?)
    }
    fn __radd__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        or_not_implemented(py, binop(py, &self.data, o, Op::Add, true)?)
    }
    fn __sub__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        or_not_implemented(py, binop(py, &self.data, o, Op::Sub, false)?)
    }
    fn __rsub__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        or_not_implemented(py, binop(py, &self.data, o, Op::Sub, true)?)
    }
    /// The Hamilton product ``q q' = [s s' − v·v', v × v' + s v' + s' v]`` (or scaling by a real).
    fn __mul__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        or_not_implemented(py, binop(py, &self.data, o, Op::Mul, false)?)
    }
    fn __rmul__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        or_not_implemented(py, binop(py, &self.data, o, Op::Mul, true)?)
    }
    /// Right division ``q / p = q p⁻¹``; ``ValueError`` for a zero divisor.
    fn __truediv__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        or_not_implemented(py, binop(py, &self.data, o, Op::Div, false)?)
    }
    fn __rtruediv__(&self, py: Python<'_>, o: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        or_not_implemented(py, binop(py, &self.data, o, Op::Div, true)?)
    }

    /// ``q ** t = exp(t ln q)`` for a real ``t`` (number or array, broadcast), principal
    /// branch. ``ValueError`` for ``0 ** t`` with ``t ≤ 0`` and for results that overflow.
    fn __pow__(&self, py: Python<'_>, t: &Bound<'_, PyAny>, modulo: Option<&Bound<'_, PyAny>>) -> PyResult<Py<PyAny>> {
        const CTX: &str = "Quaternion **";
        if modulo.is_some_and(|m| !m.is_none()) {
            return Err(PyTypeError::new_err("pow() with a modulus is not defined for quaternions"));
        }
        if t.cast::<PyQuaternion>().is_ok() {
            return Ok(py.NotImplemented());
        }
        let data = dispatch!(&self.data, q => {
            let Some(e) = Reals::parse(t, "Quaternion **: the exponent")? else { return Ok(py.NotImplemented()) };
            let (shape, a, x) = pair(CTX, (q.items(), q.shape()), (e.values()?, e.shape()))?;
            Quats::from(quats(py, CTX, &shape, |o| algebra::powf(&a, &x, o))?)
        });
        or_not_implemented(py, Some(data))
    }

    fn __neg__(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(Self::from_data(dispatch!(&self.data, b => unary(py, b, "Quaternion negation", |a, o| algebra::neg(a, o))?)))
    }

    fn __pos__(&self) -> Self {
        Self::from_data(self.data.clone())
    }

    /// The norm ``‖q‖``, as ``norm()``.
    fn __abs__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.norm(py)
    }

    /// The norm (length) ``‖q‖ = sqrt(q q*) = sqrt(s² + x² + y² + z²)``, overflow- and
    /// underflow-safe: a number for one quaternion, an array of ``shape`` for a batch.
    fn norm<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(&self.data, b => reals(py, "Quaternion.norm", b.shape(), |o| algebra::norm(b.items(), o)))
    }

    /// The conjugate ``q* = [s, −v]``; ``(q1 q0)* = q0* q1*``.
    fn conj(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(Self::from_data(dispatch!(&self.data, b => unary(py, b, "Quaternion.conj", |a, o| algebra::conj(a, o))?)))
    }

    /// The inverse ``q⁻¹ = q* / ‖q‖²`` (``q q⁻¹ = q⁻¹ q = 1``); ``ValueError`` naming the first
    /// zero quaternion.
    fn inverse(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(Self::from_data(dispatch!(&self.data, b => unary(py, b, "Quaternion.inverse", |a, o| algebra::inverse(a, o))?)))
    }

    /// The unit quaternion ``q / ‖q‖`` (overflow-safe); ``ValueError`` naming the first zero
    /// quaternion.
    fn normalized(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(Self::from_data(dispatch!(&self.data, b => unary(py, b, "Quaternion.normalized", |a, o| quatkit::batch::normalize(a, o))?)))
    }

    /// The Euclidean inner product of the components ``q·p = s s' + v·v'`` (broadcast).
    fn dot<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "Quaternion.dot";
        let b = other.cast::<PyQuaternion>().map_err(|_| {
            PyTypeError::new_err(format!("{CTX}: other must be a Quaternion, got {}", crate::input::name_of(other)))
        })?;
        match (&self.data, &b.get().data) {
            (Quats::F64(x), Quats::F64(y)) => dot_typed(py, x, y),
            (Quats::F32(x), Quats::F32(y)) => dot_typed(py, x, y),
            (a, b) => Err(mixed_precision(CTX, "quaternions", a.dtype_name(), b.dtype_name())),
        }
    }

    /// The exponential ``exp([s, v]) = e^s [cos‖v‖, sin‖v‖ v/‖v‖]`` (exact for tiny ``v``);
    /// ``ValueError`` where it overflows.
    fn exp(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(Self::from_data(dispatch!(&self.data, b => unary(py, b, "Quaternion.exp", |a, o| algebra::exp(a, o))?)))
    }

    /// The principal logarithm ``ln q = [ln‖q‖, atan2(‖v‖, s) v/‖v‖]``; for a negative real
    /// ``q = s < 0`` it is ``[ln|s|, (π, 0, 0)]``. ``ValueError`` for ``q = 0`` (``ln 0 = −∞``).
    fn log(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(Self::from_data(dispatch!(&self.data, b => unary(py, b, "Quaternion.log", |a, o| algebra::ln(a, o))?)))
    }

    /// Componentwise equality: one bool per quaternion (``q == -q`` is False).
    fn __eq__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        compare(py, &self.data, other, true)
    }

    fn __ne__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        compare(py, &self.data, other, false)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        match &self.data {
            Quats::F64(b) if b.shape().is_empty() => {
                let q = b.single().ok_or_else(|| internal("a shape-() batch holds one quaternion"))?;
                let parts: Vec<String> = q.iter().map(|c| pyo3::types::PyFloat::new(py, *c).repr().map(|r| r.to_string())).collect::<PyResult<_>>()?;
                Ok(format!("Quaternion({})", parts.join(", ")))
            }
            d => Ok(format!("Quaternion({})", d.view(py)?.repr()?)),
        }
    }
}

fn dot_typed<'py, T: Elem>(py: Python<'py>, x: &Batch<T>, y: &Batch<T>) -> PyResult<Bound<'py, PyAny>> {
    const CTX: &str = "Quaternion.dot";
    let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
    reals(py, CTX, &shape, |o| algebra::dot(&a, &b, o))
}

/// `==` / `!=` between quaternion batches: componentwise, broadcast.
fn compare<'py>(py: Python<'py>, a: &Quats, other: &Bound<'py, PyAny>, eq: bool) -> PyResult<Bound<'py, PyAny>> {
    let Ok(b) = other.cast::<PyQuaternion>() else {
        return Ok(py.NotImplemented().into_bound(py));
    };
    fn typed<'py, T: Elem>(py: Python<'py>, x: &Batch<T>, y: &Batch<T>, eq: bool) -> PyResult<Bound<'py, PyAny>> {
        let (shape, a, b) = pair("Quaternion ==", (x.items(), x.shape()), (y.items(), y.shape()))?;
        crate::output::bools(py, "Quaternion ==", &shape, |o| quatkit::batch::kernel::map2(("a", &a), ("b", &b), o, |p, q| (p == q) == eq))
    }
    match (a, &b.get().data) {
        (Quats::F64(x), Quats::F64(y)) => typed(py, x, y, eq),
        (Quats::F32(x), Quats::F32(y)) => typed(py, x, y, eq),
        (x, y) => Err(mixed_precision("Quaternion ==", "quaternions", x.dtype_name(), y.dtype_name())),
    }
}
