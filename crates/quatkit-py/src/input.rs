//! Inputs: Python objects as borrowed, C-contiguous float arrays, numbers, shapes, dtypes.
//!
//! Dtype rule (documented in the Python package): float64 and float32 are both native and
//! never mixed. A float ndarray of the other precision than the data it meets is a
//! `TypeError`; Python numbers, NumPy scalars, lists and integer/boolean arrays are
//! converted to the precision at hand. A C-contiguous, aligned, native-endian array is
//! borrowed without a copy (rust-numpy's read-only borrow); anything else is copied first.
//!
//! Threading: while the GIL is released for a large batch, another Python thread can still
//! write to a borrowed input array (NumPy has no locks); the result is then unspecified for
//! the elements written, but memory stays safe — rust-numpy's stance, see the README.

use crate::errors::{dtype_mismatch, internal};
use crate::output::COPY_BELOW;
use crate::storage::Elem;
use numpy::{PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyTuple};
use quatkit::Matrix3;

/// A NumPy attribute, imported once.
pub fn numpy_attr<'py>(py: Python<'py>, name: &'static str) -> PyResult<&'py Bound<'py, PyAny>> {
    static ASARRAY: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    static ARRAY: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    static FLOAT32: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    static GENERIC: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    static DTYPE: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    let cell = match name {
        "asarray" => &ASARRAY,
        "array" => &ARRAY,
        "float32" => &FLOAT32,
        "generic" => &GENERIC,
        "dtype" => &DTYPE,
        other => return Err(crate::errors::internal(format!("numpy.{other} is not cached"))),
    };
    cell.import(py, "numpy", name)
}

/// The precision of a batch or an argument.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Precision {
    /// float64
    F64,
    /// float32
    F32,
}

impl Precision {
    /// NumPy's name.
    pub fn name(self) -> &'static str {
        match self {
            Precision::F64 => "float64",
            Precision::F32 => "float32",
        }
    }
}

/// A float array from Python, C-contiguous, aligned, native byte order: borrowed, or —
/// below [`COPY_BELOW`] values — copied (a copy of a few values costs less than
/// rust-numpy's borrow bookkeeping, ~0.1 µs a borrow and its release).
pub struct Floats<'py, T: Elem> {
    array: Bound<'py, PyArrayDyn<T>>,
    values: Values<'py, T>,
}

/// Where the values of a [`Floats`] are.
enum Values<'py, T: Elem> {
    Borrowed(PyReadonlyArrayDyn<'py, T>),
    Copied(Vec<T>),
}

impl<'py, T: Elem> Floats<'py, T> {
    /// `array` (C-contiguous and aligned, checked by the caller's `as_slice`) borrowed, or
    /// copied when small.
    fn new(array: Bound<'py, PyArrayDyn<T>>, what: &str) -> PyResult<Option<Self>> {
        if array.len() < COPY_BELOW {
            return Ok(array.to_vec().ok().map(|v| Floats { values: Values::Copied(v), array }));
        }
        let ro = array.try_readonly().map_err(|e| PyValueError::new_err(format!("{what}: cannot read the array: {e}")))?;
        Ok(ro.as_slice().is_ok().then(|| Floats { values: Values::Borrowed(ro), array }))
    }

    /// The array's shape.
    pub fn shape(&self) -> &[usize] {
        self.array.shape()
    }

    /// The values in C order.
    pub fn values(&self) -> PyResult<&[T]> {
        match &self.values {
            Values::Borrowed(ro) => ro.as_slice().map_err(internal),
            Values::Copied(v) => Ok(v),
        }
    }

    /// The values as rows of `K` (the caller checked that the last axis is `K`).
    pub fn rows<const K: usize>(&self) -> PyResult<&[[T; K]]> {
        match self.values()?.as_chunks::<K>() {
            (rows, []) => Ok(rows),
            _ => Err(internal(format!("a last axis of {K} was checked before"))),
        }
    }

    /// The values as 3×3 matrices (the caller checked the last two axes are `(3, 3)`).
    pub fn matrices(&self) -> PyResult<&[Matrix3<T>]> {
        bytemuck::try_cast_slice(self.values()?).map_err(internal)
    }

    /// The leading shape before `tail`, or a `ValueError` saying what shape was expected.
    pub fn lead(&self, tail: &[usize], what: &str) -> PyResult<Vec<usize>> {
        lead(self.shape(), tail, what)
    }
}

/// A float array of its own precision (float32 arrays stay float32; the rest is float64).
pub enum AnyFloats<'py> {
    /// float64
    F64(Floats<'py, f64>),
    /// float32
    F32(Floats<'py, f32>),
}

/// Runs `$body` with `$a` bound to the [`Floats`] inside an [`AnyFloats`].
#[macro_export]
macro_rules! dispatch_floats {
    ($floats:expr, $a:ident => $body:expr) => {
        match $floats {
            $crate::input::AnyFloats::F64($a) => $body,
            $crate::input::AnyFloats::F32($a) => $body,
        }
    };
}

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "?".into())
}

/// The Python type name of `obj`, for messages.
pub fn name_of(obj: &Bound<'_, PyAny>) -> String {
    type_name(obj)
}

/// `obj` as an ndarray (itself if it is one), or a `TypeError` naming `what`.
fn as_ndarray<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyUntypedArray>> {
    if let Ok(a) = obj.cast::<PyUntypedArray>() {
        return Ok(a.clone());
    }
    let py = obj.py();
    let arr = numpy_attr(py, "asarray")?.call1((obj,)).map_err(|e| {
        PyTypeError::new_err(format!("{what}: expected an array of real numbers, got {}: {}", type_name(obj), e.value(py)))
    })?;
    Ok(arr.cast_into::<PyUntypedArray>()?)
}

/// `true` for an ndarray or NumPy scalar whose dtype is float32 (the inputs that make a new
/// object float32 when no dtype is asked for).
pub fn is_float32(obj: &Bound<'_, PyAny>) -> bool {
    let arr = match obj.cast::<PyUntypedArray>() {
        Ok(a) => Some(a.clone()),
        Err(_) => match numpy_attr(obj.py(), "generic") {
            Ok(g) if obj.is_instance(g).unwrap_or(false) => as_ndarray(obj, "").ok(),
            _ => None,
        },
    };
    arr.is_some_and(|a| {
        let d = a.dtype();
        d.kind() == b'f' && d.itemsize() == 4
    })
}

/// `true` for an ndarray of a real dtype (float, integer or boolean).
pub fn is_real_dtype(obj: &Bound<'_, PyAny>) -> bool {
    obj.cast::<PyUntypedArray>().is_ok_and(|a| matches!(a.dtype().kind(), b'f' | b'i' | b'u' | b'b'))
}

/// `obj` as a C-contiguous `T` array, by the dtype rule of this module.
pub fn floats<'py, T: Elem>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Floats<'py, T>> {
    let py = obj.py();
    let is_ndarray = obj.cast::<PyUntypedArray>().is_ok();
    let arr = as_ndarray(obj, what)?;
    let descr = arr.dtype();
    let (kind, size) = (descr.kind(), descr.itemsize());
    let typed = match kind {
        b'f' if size == size_of::<T>() || !is_ndarray => arr.cast::<PyArrayDyn<T>>().ok().cloned(),
        b'f' if is_ndarray && (size == 8 || size == 4) => {
            let got = if size == 8 { "float64" } else { "float32" };
            return Err(dtype_mismatch(what, got, T::NAME));
        }
        b'i' | b'u' | b'b' => None,
        _ => {
            return Err(PyTypeError::new_err(format!(
                "{what}: expected real numbers (float64, float32 or integers), got {} of dtype {}",
                if is_ndarray { "an array" } else { "input" },
                descr.str()?
            )))
        }
    };
    // taken as it is when C-contiguous and aligned (rust-numpy's `as_slice`/`to_vec` check both)
    if let Some(a) = typed.filter(|a| a.is_c_contiguous()) {
        if let Some(f) = Floats::new(a, what)? {
            return Ok(f);
        }
    }
    // a real copy: `ascontiguousarray` keeps a contiguous but misaligned array as it is
    let kw = PyDict::new(py);
    kw.set_item("dtype", T::NAME)?;
    kw.set_item("order", "C")?;
    kw.set_item("copy", true)?;
    let copy = numpy_attr(py, "array")?.call((arr,), Some(&kw))?.cast_into::<PyArrayDyn<T>>()?;
    Floats::new(copy, what)?.ok_or_else(|| internal("numpy.array(order='C') gave a non-contiguous array"))
}

/// `obj` as a float array of its own precision (`want` if given: then as [`floats`]).
pub fn any_floats<'py>(obj: &Bound<'py, PyAny>, want: Option<Precision>, what: &str) -> PyResult<AnyFloats<'py>> {
    let p = want.unwrap_or(if is_float32(obj) { Precision::F32 } else { Precision::F64 });
    Ok(match p {
        Precision::F64 => AnyFloats::F64(floats::<f64>(obj, what)?),
        Precision::F32 => AnyFloats::F32(floats::<f32>(obj, what)?),
    })
}

/// `shape` must end with `tail`; returns the leading shape.
pub fn lead(shape: &[usize], tail: &[usize], what: &str) -> PyResult<Vec<usize>> {
    match shape.len().checked_sub(tail.len()) {
        Some(k) if &shape[k..] == tail => Ok(shape[..k].to_vec()),
        _ => {
            let t: Vec<String> = tail.iter().map(|d| d.to_string()).collect();
            Err(PyValueError::new_err(format!(
                "{what}: expected an array of shape (..., {}), got shape {}",
                t.join(", "),
                quatkit::batch::shape::format_shape(shape)
            )))
        }
    }
}

/// The `K` numbers of a list or tuple of exactly `K` Python floats, or of a one-dimensional
/// float64 ndarray of length `K` (the single-call fast path: ~0.1 µs cheaper than NumPy's
/// conversion and the batch machinery); `None` for anything else, which the general path
/// converts or rejects.
pub fn small_floats<const K: usize>(obj: &Bound<'_, PyAny>) -> Option<[f64; K]> {
    let value = |item: Bound<'_, PyAny>| item.cast_exact::<PyFloat>().ok().map(|f| f.value());
    let mut out = [0.0; K];
    if let Ok(list) = obj.cast_exact::<PyList>() {
        if list.len() != K {
            return None;
        }
        for (slot, item) in out.iter_mut().zip(list.iter()) {
            *slot = value(item)?;
        }
    } else if let Ok(tuple) = obj.cast_exact::<PyTuple>() {
        if tuple.len() != K {
            return None;
        }
        for (slot, item) in out.iter_mut().zip(tuple.iter()) {
            *slot = value(item)?;
        }
    } else if let Ok(array) = obj.cast::<numpy::PyArray1<f64>>() {
        // any strides: `get_owned` reads through them (a copy of each value, no borrow)
        if array.len() != K {
            return None;
        }
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = array.get_owned(i)?;
        }
    } else {
        return None;
    }
    Some(out)
}

/// `true` when every value is finite (the fast paths' check; the general path names the
/// element that is not).
pub fn all_finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// A real number — Python `int`/`float`/`bool` or a NumPy real scalar — if `obj` is one.
pub fn real_scalar(obj: &Bound<'_, PyAny>) -> Option<f64> {
    if let Ok(f) = obj.cast::<PyFloat>() {
        return Some(f.value());
    }
    if obj.cast::<PyInt>().is_ok() {
        return obj.extract::<f64>().ok();
    }
    let generic = numpy_attr(obj.py(), "generic").ok()?;
    if obj.is_instance(generic).ok()? {
        let kind = as_ndarray(obj, "").ok()?.dtype().kind();
        if matches!(kind, b'f' | b'i' | b'u' | b'b') {
            return obj.extract::<f64>().ok();
        }
    }
    None
}

/// `x` in precision `T`: `ValueError` naming `what` if it is NaN, infinite, or beyond `T`'s range.
pub fn finite_as<T: Elem>(x: f64, what: &str) -> PyResult<T> {
    let y = T::lit(x);
    if !x.is_finite() {
        return Err(PyValueError::new_err(format!("{what} is non-finite (NaN or infinity): {}", crate::errors::num(x))));
    }
    if !y.is_finite() {
        return Err(PyValueError::new_err(format!(
            "{what} = {} overflows {} (largest {})",
            crate::errors::num(x),
            T::NAME,
            crate::errors::num(T::max_value().as_f64())
        )));
    }
    Ok(y)
}

/// `ValueError` naming `what` and the first bad element unless every value is finite.
pub fn check_finite<T: Elem>(values: &[T], k: usize, shape: &[usize], what: &str) -> PyResult<()> {
    // the core's branch-free (and, for large inputs, parallel) pass first: the early-exit
    // search does not vectorise and was 15 % of a 10⁶-point RigidTransform.apply; the element
    // is searched for only when it fails
    if quatkit::batch::all_finite(values) {
        return Ok(());
    }
    if let Some(p) = values.iter().position(|v| !v.is_finite()) {
        let e = p / k.max(1);
        let bad: Vec<String> = values[e * k..(e * k + k).min(values.len())].iter().map(|v| crate::errors::num(v.as_f64())).collect();
        let at = if shape.is_empty() { String::new() } else { format!(" element {}", crate::errors::index_text(e, shape)) };
        return Err(PyValueError::new_err(format!("{what}:{at} has a non-finite component (NaN or infinity): [{}]", bad.join(", "))));
    }
    Ok(())
}

/// A leading shape from a Python `shape` argument: an int or a tuple/list of ints.
pub fn shape_arg(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<usize>> {
    let dim = |o: &Bound<'_, PyAny>| -> PyResult<usize> {
        if o.cast::<PyBool>().is_ok() {
            return Err(PyTypeError::new_err(format!("{what}: shape must be an int or a tuple of ints, got a bool")));
        }
        let i = o.py().import("operator")?.getattr("index")?.call1((o,)).map_err(|_| {
            PyTypeError::new_err(format!("{what}: shape must be an int or a tuple of ints, got {}", type_name(o)))
        })?;
        let n: i128 = i.extract().map_err(|_| PyValueError::new_err(format!("{what}: dimension {i} is too large")))?;
        if n < 0 {
            return Err(PyValueError::new_err(format!("{what}: negative dimension {n}")));
        }
        usize::try_from(n).map_err(|_| PyValueError::new_err(format!("{what}: dimension {n} is too large for this machine")))
    };
    if obj.cast::<PyTuple>().is_ok() || obj.cast::<PyList>().is_ok() {
        return obj.try_iter()?.map(|o| dim(&o?)).collect();
    }
    Ok(vec![dim(obj)?])
}

/// A dtype argument: `None`, `numpy.float64`/`float32`, `"float64"`/`"float32"`, or a dtype.
pub fn dtype_arg(obj: Option<&Bound<'_, PyAny>>, what: &str) -> PyResult<Option<Precision>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else { return Ok(None) };
    let py = obj.py();
    let d = numpy_attr(py, "dtype")?.call1((obj,)).map_err(|_| {
        PyTypeError::new_err(format!("{what}: dtype must be numpy.float64 or numpy.float32, got {}", obj.repr().map(|r| r.to_string()).unwrap_or_default()))
    })?;
    let name: String = d.getattr("name")?.extract()?;
    match name.as_str() {
        "float64" => Ok(Some(Precision::F64)),
        "float32" => Ok(Some(Precision::F32)),
        other => Err(PyTypeError::new_err(format!("{what}: dtype must be float64 or float32, got {other}"))),
    }
}

/// A `bool` argument (Python `bool` or `numpy.bool_`), or a `TypeError` naming it.
pub fn bool_arg(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<bool> {
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(b.is_true());
    }
    let generic = numpy_attr(obj.py(), "generic")?;
    if obj.is_instance(generic)? && as_ndarray(obj, name)?.dtype().kind() == b'b' {
        return obj.is_truthy();
    }
    Err(PyTypeError::new_err(format!("{name} must be True or False, got {}", type_name(obj))))
}

/// A `str` argument, or a `TypeError` naming it.
pub fn str_arg(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<String> {
    obj.extract::<String>().map_err(|_| PyTypeError::new_err(format!("{name} must be a str, got {}", type_name(obj))))
}

/// A real-number argument, or a `TypeError` naming it (NaN and infinity pass: the caller
/// decides).
pub fn f64_arg(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    real_scalar(obj).ok_or_else(|| PyTypeError::new_err(format!("{name} must be a real number, got {}", type_name(obj))))
}

/// Extractors for pyo3's `from_py_with` that name their parameter in the error (pyo3 itself
/// only adds the name as a note, which `str(e)` does not show).
pub mod param {
    use pyo3::prelude::*;
    macro_rules! named {
        ($($f:ident: $t:ty = $conv:ident($name:literal);)*) => {$(
            #[doc = concat!("The `", $name, "` argument.")]
            pub fn $f(obj: &Bound<'_, PyAny>) -> PyResult<$t> {
                super::$conv(obj, $name)
            }
        )*};
    }
    named! {
        degrees: bool = bool_arg("degrees");
        inverse: bool = bool_arg("inverse");
        canonical: bool = bool_arg("canonical");
        scalar_first: bool = bool_arg("scalar_first");
        orthogonalize: bool = bool_arg("orthogonalize");
        suppress_warnings: bool = bool_arg("suppress_warnings");
        metric: String = str_arg("metric");
        seq: String = str_arg("seq");
        order: String = str_arg("order");
        frame: String = str_arg("frame");
        max_step: f64 = f64_arg("max_step");
    }
}

/// A real operand — a number or an array of real numbers — in precision `T`, all finite.
pub enum Reals<'py, T: Elem> {
    /// A number.
    One([T; 1]),
    /// An array.
    Array(Floats<'py, T>),
}

impl<'py, T: Elem> Reals<'py, T> {
    /// `obj` as a real operand named `what`; `Ok(None)` if it is not number- or array-like
    /// (the caller returns `NotImplemented`). NaN or infinity is a `ValueError`.
    pub fn parse(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Option<Self>> {
        if let Some(x) = real_scalar(obj) {
            return Ok(Some(Reals::One([finite_as::<T>(x, what)?])));
        }
        let array_like = obj.cast::<PyUntypedArray>().is_ok() || obj.cast::<PyList>().is_ok() || obj.cast::<PyTuple>().is_ok();
        if !array_like {
            return Ok(None);
        }
        let a = floats::<T>(obj, what)?;
        check_finite(a.values()?, 1, a.shape(), what)?;
        Ok(Some(Reals::Array(a)))
    }

    /// The values, C order.
    pub fn values(&self) -> PyResult<&[T]> {
        match self {
            Reals::One(x) => Ok(x),
            Reals::Array(a) => a.values(),
        }
    }

    /// The shape (`()` for a number).
    pub fn shape(&self) -> &[usize] {
        match self {
            Reals::One(_) => &[],
            Reals::Array(a) => a.shape(),
        }
    }
}

/// Angles (or rotation-vector components) in radians: `values` as they are, or converted from
/// degrees into a new buffer (`MemoryError` if it cannot be allocated).
pub fn radians<'a, T: Elem>(values: &'a [T], degrees: bool, ctx: &str) -> PyResult<std::borrow::Cow<'a, [T]>> {
    if !degrees {
        return Ok(std::borrow::Cow::Borrowed(values));
    }
    let mut v = crate::errors::vec_with_capacity(ctx, values.len())?;
    v.extend(values.iter().map(|x| x.to_radians()));
    Ok(std::borrow::Cow::Owned(v))
}
