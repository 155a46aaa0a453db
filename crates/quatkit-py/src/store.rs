//! Storage shared by `Quaternion` and `Rotation`: one quaternion inline, or a batch in a
//! C-contiguous, read-only NumPy array of shape `(..., 4)` that the object owns; input
//! conversion (dtype rules, zero-copy borrows), output allocation (uninitialised, GIL
//! released for large batches), NumPy broadcasting and error messages.
//!
//! Dtype rule (documented in the Python package): float64 and float32 are both native.
//! An operation never mixes them: a float ndarray of the other precision is a `TypeError`.
//! Python numbers, lists and integer arrays are converted to the precision at hand.

use numpy::npyffi;
use numpy::{
    Element, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArray,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyIndexError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyFloat, PyInt, PyList, PySlice, PyTuple};
use quatkit::{Error, Real};
use std::borrow::Cow;

/// Batches at least this long run with the GIL released.
pub const DETACH_THRESHOLD: usize = 1024;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Dt {
    F64,
    F32,
}

impl Dt {
    pub fn name(self) -> &'static str {
        match self {
            Dt::F64 => "float64",
            Dt::F32 => "float32",
        }
    }
}

/// Instantiates `$body` with `$T` = `f64` or `f32` according to `$dt`.
#[macro_export]
macro_rules! with_t {
    ($dt:expr, $T:ident => $body:expr) => {
        match $dt {
            $crate::store::Dt::F64 => {
                #[allow(dead_code)]
                type $T = f64;
                $body
            }
            $crate::store::Dt::F32 => {
                #[allow(dead_code)]
                type $T = f32;
                $body
            }
        }
    };
}

/// A float type the bindings compute in.
pub trait Elem: Real + Element + Copy + Send + Sync {
    const DT: Dt;
    fn wrap_one(q: [Self; 4]) -> QStore;
    fn wrap_batch(b: Batch<Self>) -> QStore;
    fn view(s: &QStore) -> Option<View<'_, Self>>;
    fn farr<'a>(a: &'a FArr<'_>) -> Option<&'a [Self]>;
    /// A Python scalar: `float` for float64, `numpy.float32` for float32.
    fn to_py(self, py: Python<'_>) -> PyResult<Bound<'_, PyAny>>;
    /// From a Python float argument (rounded to nearest for float32).
    fn from_f64(x: f64) -> Self;
}

impl Elem for f64 {
    const DT: Dt = Dt::F64;
    fn wrap_one(q: [f64; 4]) -> QStore {
        QStore::One64(q)
    }
    fn wrap_batch(b: Batch<f64>) -> QStore {
        QStore::B64(b)
    }
    fn view(s: &QStore) -> Option<View<'_, f64>> {
        match s {
            QStore::One64(q) => Some(View { data: std::slice::from_ref(q), shape: &[] }),
            QStore::B64(b) => Some(View { data: b.data(), shape: &b.shape }),
            _ => None,
        }
    }
    fn farr<'a>(a: &'a FArr<'_>) -> Option<&'a [f64]> {
        match a {
            FArr::F64(x) => x.as_slice().ok(),
            _ => None,
        }
    }
    fn to_py(self, py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
        Ok(PyFloat::new(py, self).into_any())
    }
    fn from_f64(x: f64) -> f64 {
        x
    }
}

impl Elem for f32 {
    const DT: Dt = Dt::F32;
    fn wrap_one(q: [f32; 4]) -> QStore {
        QStore::One32(q)
    }
    fn wrap_batch(b: Batch<f32>) -> QStore {
        QStore::B32(b)
    }
    fn view(s: &QStore) -> Option<View<'_, f32>> {
        match s {
            QStore::One32(q) => Some(View { data: std::slice::from_ref(q), shape: &[] }),
            QStore::B32(b) => Some(View { data: b.data(), shape: &b.shape }),
            _ => None,
        }
    }
    fn farr<'a>(a: &'a FArr<'_>) -> Option<&'a [f32]> {
        match a {
            FArr::F32(x) => x.as_slice().ok(),
            _ => None,
        }
    }
    fn to_py(self, py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
        np_attr(py, &NP_FLOAT32, "float32")?.call1((self as f64,))
    }
    fn from_f64(x: f64) -> f32 {
        x as f32
    }
}

static NP_FLOAT32: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
static NP_ASARRAY: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
static NP_ARRAY: PyOnceLock<Py<PyAny>> = PyOnceLock::new();

fn np_attr<'py>(py: Python<'py>, cell: &'static PyOnceLock<Py<PyAny>>, name: &str) -> PyResult<&'py Bound<'py, PyAny>> {
    cell.import(py, "numpy", name)
}

/// A view of quaternions: the flat data and the leading shape (`[]` for one).
#[derive(Clone, Copy)]
pub struct View<'a, T> {
    pub data: &'a [[T; 4]],
    pub shape: &'a [usize],
}

/// A batch: a read-only, C-contiguous array `(..., 4)` owned by the object, plus a cached
/// pointer to its data (valid for as long as `arr` is alive and never written).
pub struct Batch<T: Element> {
    arr: Py<PyArrayDyn<T>>,
    ptr: *const [T; 4],
    len: usize,
    pub shape: Box<[usize]>,
}

// SAFETY: the data behind `ptr` belongs to `arr`, which we keep alive, and is never written
// after construction (the array is marked non-writeable and not handed out writeable).
unsafe impl<T: Element + Send> Send for Batch<T> {}
unsafe impl<T: Element + Sync> Sync for Batch<T> {}

impl<T: Elem> Batch<T> {
    /// Adopts `arr` (dtype T, shape `(..., 4)`, ndim ≥ 2), copying it if it is not
    /// C-contiguous and aligned, and clears its WRITEABLE flag. Only for arrays that nobody
    /// else writes: ones we created, or views of our own read-only arrays.
    pub fn adopt(py: Python<'_>, arr: Bound<'_, PyArrayDyn<T>>) -> PyResult<Self> {
        let arr = if arr.is_c_contiguous() && is_aligned(arr.as_untyped()) {
            arr
        } else {
            let copy = np_attr(py, &NP_ARRAY, "array")?.call((arr,), Some(&kw_copy_c(py)?))?;
            copy.cast_into::<PyArrayDyn<T>>()?
        };
        unsafe {
            (*npyffi::objects::_PyArray_GET_ITEM_DATA(arr.as_array_ptr())).flags &= !npyffi::flags::NPY_ARRAY_WRITEABLE;
        }
        let dims = arr.shape();
        debug_assert!(dims.len() >= 2 && dims[dims.len() - 1] == 4);
        let shape: Box<[usize]> = dims[..dims.len() - 1].into();
        let len = shape.iter().product();
        let ptr = arr.data() as *const [T; 4];
        Ok(Batch { arr: arr.unbind(), ptr, len, shape })
    }

    pub fn data(&self) -> &[[T; 4]] {
        if self.len == 0 {
            return &[];
        }
        // SAFETY: see the Send/Sync comment; `len` quaternions are there.
        unsafe { std::slice::from_raw_parts(self.ptr, self.len) }
    }

    pub fn array<'py>(&self, py: Python<'py>) -> &Bound<'py, PyArrayDyn<T>> {
        self.arr.bind(py)
    }

    pub fn clone_ref(&self, py: Python<'_>) -> Self {
        Batch { arr: self.arr.clone_ref(py), ptr: self.ptr, len: self.len, shape: self.shape.clone() }
    }
}

fn is_aligned(a: &Bound<'_, PyUntypedArray>) -> bool {
    unsafe { (*npyffi::objects::_PyArray_GET_ITEM_DATA(a.as_array_ptr())).flags & npyffi::flags::NPY_ARRAY_ALIGNED != 0 }
}

fn kw_copy_c<'py>(py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    let kw = pyo3::types::PyDict::new(py);
    kw.set_item("order", "C")?;
    kw.set_item("copy", true)?;
    Ok(kw)
}

/// Quaternions of either precision, one or a batch.
pub enum QStore {
    One64([f64; 4]),
    One32([f32; 4]),
    B64(Batch<f64>),
    B32(Batch<f32>),
}

impl QStore {
    pub fn dt(&self) -> Dt {
        match self {
            QStore::One64(_) | QStore::B64(_) => Dt::F64,
            QStore::One32(_) | QStore::B32(_) => Dt::F32,
        }
    }

    pub fn shape(&self) -> &[usize] {
        match self {
            QStore::One64(_) | QStore::One32(_) => &[],
            QStore::B64(b) => &b.shape,
            QStore::B32(b) => &b.shape,
        }
    }

    pub fn is_single(&self) -> bool {
        matches!(self, QStore::One64(_) | QStore::One32(_))
    }

    pub fn size(&self) -> usize {
        self.shape().iter().product()
    }

    pub fn clone_ref(&self, py: Python<'_>) -> QStore {
        match self {
            QStore::One64(q) => QStore::One64(*q),
            QStore::One32(q) => QStore::One32(*q),
            QStore::B64(b) => QStore::B64(b.clone_ref(py)),
            QStore::B32(b) => QStore::B32(b.clone_ref(py)),
        }
    }

    /// The quaternions as an array `(..., 4)`: the object's own read-only array for a
    /// batch, a new array `(4,)` for one.
    pub fn components<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(match self {
            QStore::One64(q) => numpy::PyArray1::from_slice(py, q).into_any(),
            QStore::One32(q) => numpy::PyArray1::from_slice(py, q).into_any(),
            QStore::B64(b) => b.array(py).clone().into_any(),
            QStore::B32(b) => b.array(py).clone().into_any(),
        })
    }

    /// From an array `(..., 4)` of dtype float32/float64 that we own or that is a view of
    /// one of our read-only arrays: shape `(4,)` becomes one quaternion.
    pub fn from_own_array(py: Python<'_>, a: Bound<'_, PyAny>) -> PyResult<QStore> {
        if let Ok(a) = a.cast::<PyArrayDyn<f64>>() {
            return from_own_typed::<f64>(py, a.clone());
        }
        let a = a.cast_into::<PyArrayDyn<f32>>()?;
        from_own_typed::<f32>(py, a)
    }
}

fn from_own_typed<T: Elem>(py: Python<'_>, a: Bound<'_, PyArrayDyn<T>>) -> PyResult<QStore> {
    if a.ndim() == 1 {
        let q = unsafe { a.as_slice() };
        let q = match q {
            Ok(s) if s.len() == 4 => [s[0], s[1], s[2], s[3]],
            _ => {
                let v: Vec<T> = a.to_vec().map_err(|e| PyValueError::new_err(e.to_string()))?;
                [v[0], v[1], v[2], v[3]]
            }
        };
        return Ok(T::wrap_one(q));
    }
    Ok(T::wrap_batch(Batch::adopt(py, a)?))
}

// ---------------------------------------------------------------------------------------
// Inputs

/// A float array borrowed from Python, C-contiguous (zero-copy when it already was).
pub enum FArr<'py> {
    F64(PyReadonlyArrayDyn<'py, f64>),
    F32(PyReadonlyArrayDyn<'py, f32>),
}

impl<'py> FArr<'py> {
    pub fn dt(&self) -> Dt {
        match self {
            FArr::F64(_) => Dt::F64,
            FArr::F32(_) => Dt::F32,
        }
    }
    pub fn shape(&self) -> &[usize] {
        match self {
            FArr::F64(a) => a.shape(),
            FArr::F32(a) => a.shape(),
        }
    }
}

fn contiguous<'py, T: Elem>(py: Python<'py>, a: &Bound<'py, PyArrayDyn<T>>) -> PyResult<FArr<'py>> {
    let a = if a.is_c_contiguous() && is_aligned(a.as_untyped()) {
        a.clone()
    } else {
        np_attr(py, &NP_ARRAY, "array")?.call((a,), Some(&kw_copy_c(py)?))?.cast_into::<PyArrayDyn<T>>()?
    };
    let ro = a.try_readonly().map_err(|e| PyValueError::new_err(format!("cannot read the array: {e}")))?;
    Ok(if T::DT == Dt::F64 {
        // SAFETY of the casts: T is f64 here.
        FArr::F64(ro.cast_into_f64())
    } else {
        FArr::F32(ro.cast_into_f32())
    })
}

/// Re-typing of a readonly borrow once the dtype is known (T is exactly f64 or f32).
trait CastRo<'py> {
    fn cast_into_f64(self) -> PyReadonlyArrayDyn<'py, f64>;
    fn cast_into_f32(self) -> PyReadonlyArrayDyn<'py, f32>;
}
impl<'py, T: Elem> CastRo<'py> for PyReadonlyArrayDyn<'py, T> {
    fn cast_into_f64(self) -> PyReadonlyArrayDyn<'py, f64> {
        assert!(T::DT == Dt::F64);
        // SAFETY: T is f64 (checked), the layout is identical.
        unsafe { std::mem::transmute::<PyReadonlyArrayDyn<'py, T>, PyReadonlyArrayDyn<'py, f64>>(self) }
    }
    fn cast_into_f32(self) -> PyReadonlyArrayDyn<'py, f32> {
        assert!(T::DT == Dt::F32);
        // SAFETY: T is f32 (checked).
        unsafe { std::mem::transmute::<PyReadonlyArrayDyn<'py, T>, PyReadonlyArrayDyn<'py, f32>>(self) }
    }
}

fn dtype_mismatch(what: &str, got: Dt, want: Dt) -> PyErr {
    PyTypeError::new_err(format!(
        "{what}: got a {} array for {} data; quatkit never converts between float32 and float64 \
         silently: convert the array with .astype(numpy.{}) or the object with .astype(numpy.{})",
        got.name(),
        want.name(),
        want.name(),
        got.name()
    ))
}

/// Converts `obj` to a C-contiguous float array.
///
/// * float64 / float32 ndarrays are borrowed without a copy when C-contiguous; if `want`
///   names the other precision, that is a `TypeError`.
/// * integer and boolean ndarrays, Python numbers, lists and tuples are converted to `want`
///   (float64 when `want` is `None`).
/// * anything else (complex, float16, strings, objects) is a `TypeError`.
pub fn float_array<'py>(obj: &Bound<'py, PyAny>, want: Option<Dt>, what: &str) -> PyResult<FArr<'py>> {
    let py = obj.py();
    if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
        if let Some(w) = want.filter(|w| *w != Dt::F64) {
            return Err(dtype_mismatch(what, Dt::F64, w));
        }
        return contiguous(py, a);
    }
    if let Ok(a) = obj.cast::<PyArrayDyn<f32>>() {
        if let Some(w) = want.filter(|w| *w != Dt::F32) {
            return Err(dtype_mismatch(what, Dt::F32, w));
        }
        return contiguous(py, a);
    }
    let is_ndarray = obj.cast::<PyUntypedArray>().is_ok();
    let arr = if is_ndarray {
        obj.clone()
    } else {
        np_attr(py, &NP_ASARRAY, "asarray")?.call1((obj,)).map_err(|e| {
            PyTypeError::new_err(format!("{what}: expected an array of real numbers, got {}: {}", type_name(obj), e.value(py)))
        })?
    };
    let untyped = arr.cast::<PyUntypedArray>()?;
    let descr = untyped.dtype();
    let kind = descr.kind();
    let size = descr.itemsize();
    let target = match kind {
        b'i' | b'u' | b'b' => want.unwrap_or(Dt::F64),
        // non-native byte order float64/float32, or (from Python lists) float64
        b'f' if size == 8 && (!is_ndarray || want.is_none() || want == Some(Dt::F64)) => want.unwrap_or(Dt::F64),
        b'f' if size == 4 && (!is_ndarray || want.is_none() || want == Some(Dt::F32)) => want.unwrap_or(Dt::F32),
        b'f' if is_ndarray && (size == 8 || size == 4) => {
            let got = if size == 8 { Dt::F64 } else { Dt::F32 };
            return Err(dtype_mismatch(what, got, want.unwrap()));
        }
        _ => {
            return Err(PyTypeError::new_err(format!(
                "{what}: expected real numbers (float64, float32 or integers), got {} of dtype {}",
                if is_ndarray { "an array" } else { "input" },
                descr.str()?
            )))
        }
    };
    let conv = arr.call_method1("astype", (target.name(),))?;
    with_t!(target, T => {
        let a = conv.cast::<PyArrayDyn<T>>()?;
        contiguous(py, a)
    })
}

pub fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "?".into())
}

/// `shape` must end with `tail`; returns the leading shape.
pub fn lead<'a>(shape: &'a [usize], tail: &[usize], what: &str) -> PyResult<&'a [usize]> {
    let k = tail.len();
    if shape.len() >= k && &shape[shape.len() - k..] == tail {
        Ok(&shape[..shape.len() - k])
    } else {
        let t: Vec<String> = tail.iter().map(|d| d.to_string()).collect();
        Err(PyValueError::new_err(format!(
            "{what}: expected an array of shape (..., {}), got shape {}",
            t.join(", "),
            fmt_shape(shape)
        )))
    }
}

pub fn fmt_shape(shape: &[usize]) -> String {
    match shape.len() {
        0 => "()".into(),
        1 => format!("({},)", shape[0]),
        _ => format!("({})", shape.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(", ")),
    }
}

/// The multi-index of flat position `i` in `shape`, as NumPy prints it.
pub fn fmt_index(i: usize, shape: &[usize]) -> String {
    if shape.len() <= 1 {
        return i.to_string();
    }
    let mut idx = vec![0; shape.len()];
    let mut r = i;
    for d in (0..shape.len()).rev() {
        let n = shape[d].max(1);
        idx[d] = r % n;
        r /= n;
    }
    format!("({})", idx.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(", "))
}

/// `ValueError` unless every value is finite; names the first bad element of `shape`.
pub fn check_finite<T: Real>(data: &[T], k: usize, shape: &[usize], what: &str) -> PyResult<()> {
    if let Some(p) = data.iter().position(|v| !v.is_finite()) {
        let e = p / k.max(1);
        let vals = &data[e * k..(e * k + k).min(data.len())];
        let where_ = if shape.is_empty() { String::new() } else { format!(" element {}", fmt_index(e, shape)) };
        return Err(PyValueError::new_err(format!(
            "{what}:{where_} has a non-finite component (NaN or infinity): {vals:?}"
        )));
    }
    Ok(())
}

/// A quatkit error as a Python `ValueError`, with the batch index as a multi-index of `shape`.
pub fn err(context: &str, shape: &[usize], e: Error) -> PyErr {
    // the core names the function too ("inverse: ..."): say it once
    let short = context.rsplit(['.', ' ']).next().unwrap_or(context);
    let body = |e: &Error| {
        let m = e.to_string();
        match m.strip_prefix(short).and_then(|r| r.strip_prefix(": ")) {
            Some(rest) => rest.to_string(),
            None => m,
        }
    };
    let msg = match &e {
        Error::AtIndex { source, .. } if shape.is_empty() => body(source),
        Error::AtIndex { index, source } => format!("element {}: {}", fmt_index(*index, shape), body(source)),
        e => body(e),
    };
    let msg = msg.replace("ask for orthogonalization", "pass orthogonalize=True");
    PyValueError::new_err(format!("{context}: {msg}"))
}

// ---------------------------------------------------------------------------------------
// Broadcasting

/// NumPy's broadcast of `shapes`; `ValueError` naming them when they do not broadcast.
pub fn broadcast(shapes: &[&[usize]], what: &str) -> PyResult<Vec<usize>> {
    let nd = shapes.iter().map(|s| s.len()).max().unwrap_or(0);
    let mut out = vec![1usize; nd];
    for s in shapes {
        let pad = nd - s.len();
        for (d, &n) in s.iter().enumerate() {
            let o = &mut out[pad + d];
            if *o == 1 {
                *o = n;
            } else if n != 1 && n != *o {
                let list: Vec<String> = shapes.iter().map(|s| fmt_shape(s)).collect();
                return Err(PyValueError::new_err(format!(
                    "{what}: shapes {} do not broadcast together",
                    list.join(" and ")
                )));
            }
        }
    }
    Ok(out)
}

/// `data` (of `shape`) broadcast to `out`: borrowed when the kernel can take it as it is
/// (same shape, or a single element), else materialised.
pub fn expand<'a, E: Copy>(data: &'a [E], shape: &[usize], out: &[usize]) -> Cow<'a, [E]> {
    if data.len() == 1 || shape == out {
        return Cow::Borrowed(data);
    }
    let nd = out.len();
    let pad = nd - shape.len();
    let mut istr = vec![0usize; nd];
    let mut s = 1;
    for d in (0..shape.len()).rev() {
        istr[pad + d] = if shape[d] == 1 { 0 } else { s };
        s *= shape[d];
    }
    Cow::Owned(gather_strided(data, out, &istr))
}

/// The elements `data[Σ idx[d]·stride[d]]` for every multi-index `idx` of `out_shape`, in C
/// order: broadcasting (stride 0) and transposition (permuted strides) in one loop.
pub fn gather_strided<E: Copy>(data: &[E], out_shape: &[usize], stride: &[usize]) -> Vec<E> {
    let nd = out_shape.len();
    let total: usize = out_shape.iter().product();
    let mut res = Vec::with_capacity(total);
    if total == 0 {
        return res;
    }
    let mut idx = vec![0usize; nd];
    let mut off = 0usize;
    for _ in 0..total {
        res.push(data[off]);
        let mut d = nd;
        while d > 0 {
            d -= 1;
            idx[d] += 1;
            off += stride[d];
            if idx[d] < out_shape[d] {
                break;
            }
            off -= stride[d] * idx[d];
            idx[d] = 0;
        }
    }
    res
}

// ---------------------------------------------------------------------------------------
// Outputs

/// `&[S]` viewed as `&[E]`, where `E` is `[S; K]` or `[[S; 3]; 3]` (checked: same alignment,
/// size a multiple; only used with arrays of `S`).
pub fn packed<S: Copy, E: Copy>(s: &[S]) -> &[E] {
    let k = std::mem::size_of::<E>() / std::mem::size_of::<S>();
    assert!(k >= 1 && std::mem::size_of::<E>() == k * std::mem::size_of::<S>());
    assert!(std::mem::align_of::<E>() == std::mem::align_of::<S>() && s.len() % k == 0);
    // SAFETY: E is an array of S (same alignment, size k S), and the length is a multiple of k.
    unsafe { std::slice::from_raw_parts(s.as_ptr() as *const E, s.len() / k) }
}

fn packed_mut<S: Copy, E: Copy>(s: &mut [S]) -> &mut [E] {
    let k = std::mem::size_of::<E>() / std::mem::size_of::<S>();
    assert!(k >= 1 && std::mem::size_of::<E>() == k * std::mem::size_of::<S>());
    assert!(std::mem::align_of::<E>() == std::mem::align_of::<S>() && s.len() % k == 0);
    // SAFETY: as `packed`.
    unsafe { std::slice::from_raw_parts_mut(s.as_mut_ptr() as *mut E, s.len() / k) }
}

/// Runs `f`, with the GIL released when `n` is large.
pub fn run<R: Send>(py: Python<'_>, n: usize, f: impl FnOnce() -> R + Send) -> R {
    if n >= DETACH_THRESHOLD {
        py.detach(f)
    } else {
        f()
    }
}

/// A fresh uninitialised array of `shape ++ E::TAIL` filled by `f` (GIL released for
/// large outputs); errors become `ValueError`s prefixed by `ctx`.
pub fn out_array<'py, S: Element + Copy, E: Copy + Send>(
    py: Python<'py>,
    shape: &[usize],
    tail: &[usize],
    ctx: &str,
    f: impl FnOnce(&mut [E]) -> Result<(), Error> + Send,
) -> PyResult<Bound<'py, PyArrayDyn<S>>> {
    let dims: Vec<usize> = shape.iter().chain(tail).copied().collect();
    assert_eq!(std::mem::size_of::<E>(), tail.iter().product::<usize>() * std::mem::size_of::<S>());
    // SAFETY: every element is written by `f` before the array is read (or it is dropped).
    let arr = unsafe { PyArrayDyn::<S>::new(py, dims, false) };
    let n: usize = shape.iter().product();
    {
        let s = unsafe { arr.as_slice_mut() }.expect("a new array is contiguous");
        let s = packed_mut::<S, E>(s);
        run(py, n, || f(s)).map_err(|e| err(ctx, shape, e))?;
    }
    Ok(arr)
}

/// Quaternion output of leading `shape`: one stored inline for `()`, else a new batch.
pub fn out_q<T: Elem>(
    py: Python<'_>,
    shape: &[usize],
    ctx: &str,
    f: impl FnOnce(&mut [[T; 4]]) -> Result<(), Error> + Send,
) -> PyResult<QStore> {
    if shape.is_empty() {
        let mut o = [[T::zero(); 4]];
        f(&mut o).map_err(|e| err(ctx, shape, e))?;
        return Ok(T::wrap_one(o[0]));
    }
    let arr = out_array::<T, [T; 4]>(py, shape, &[4], ctx, f)?;
    Ok(T::wrap_batch(Batch::adopt(py, arr)?))
}

/// Real output of `shape`: a Python scalar for `()`, else a new array.
pub fn out_real<'py, T: Elem>(
    py: Python<'py>,
    shape: &[usize],
    ctx: &str,
    f: impl FnOnce(&mut [T]) -> Result<(), Error> + Send,
) -> PyResult<Bound<'py, PyAny>> {
    if shape.is_empty() {
        let mut o = [T::zero()];
        f(&mut o).map_err(|e| err(ctx, shape, e))?;
        return o[0].to_py(py);
    }
    Ok(out_array::<T, T>(py, shape, &[], ctx, f)?.into_any())
}

/// Boolean output of `shape`: a Python bool for `()`, else a new array.
pub fn out_bool<'py>(
    py: Python<'py>,
    shape: &[usize],
    ctx: &str,
    f: impl FnOnce(&mut [bool]) -> Result<(), Error> + Send,
) -> PyResult<Bound<'py, PyAny>> {
    if shape.is_empty() {
        let mut o = [false];
        f(&mut o).map_err(|e| err(ctx, shape, e))?;
        return Ok(pyo3::types::PyBool::new(py, o[0]).to_owned().into_any());
    }
    Ok(out_array::<bool, bool>(py, shape, &[], ctx, f)?.into_any())
}

// ---------------------------------------------------------------------------------------
// Indexing

/// `store[key]`, NumPy's indexing rules on the leading axes.
pub fn getitem(py: Python<'_>, s: &QStore, key: &Bound<'_, PyAny>, type_name: &str) -> PyResult<QStore> {
    if s.is_single() {
        return Err(PyTypeError::new_err(format!("a single {type_name} (shape ()) cannot be indexed")));
    }
    let shape = s.shape();
    // fast path: an integer on a 1-d batch
    if shape.len() == 1 {
        if let Ok(i) = key.cast::<PyInt>() {
            let i: isize = i.extract()?;
            let n = shape[0] as isize;
            let j = if i < 0 { i + n } else { i };
            if j < 0 || j >= n {
                return Err(PyIndexError::new_err(format!("index {i} is out of bounds for a {type_name} of shape {}", fmt_shape(shape))));
            }
            return Ok(with_t!(s.dt(), T => T::wrap_one(T::view(s).unwrap().data[j as usize])));
        }
    }
    let all = PySlice::full(py);
    let full_key = if let Ok(t) = key.cast::<PyTuple>() {
        let mut items: Vec<Bound<'_, PyAny>> = t.iter().collect();
        items.push(all.into_any());
        PyTuple::new(py, items)?
    } else {
        PyTuple::new(py, [key.clone(), all.into_any()])?
    };
    let arr = s.components(py)?;
    let res = arr.get_item(full_key).map_err(|e| {
        if e.is_instance_of::<PyIndexError>(py) {
            let msg = e.value(py).to_string();
            if msg.starts_with("too many indices") {
                return PyIndexError::new_err(format!("too many indices for a {type_name} of shape {}", fmt_shape(shape)));
            }
        }
        e
    })?;
    QStore::from_own_array(py, res)
}

pub fn len(s: &QStore, type_name: &str) -> PyResult<usize> {
    match s.shape().first() {
        Some(&n) => Ok(n),
        None => Err(PyTypeError::new_err(format!("len() of a single {type_name} (shape ()) is undefined"))),
    }
}

/// Element `i` along the first axis.
pub fn item(py: Python<'_>, s: &QStore, i: usize) -> PyResult<QStore> {
    if s.shape().len() == 1 {
        return Ok(with_t!(s.dt(), T => T::wrap_one(T::view(s).unwrap().data[i])));
    }
    let arr = s.components(py)?;
    QStore::from_own_array(py, arr.get_item(i)?)
}

/// The leading shape from a Python `shape` argument: an int or a tuple/list of ints.
pub fn shape_arg(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<usize>> {
    if let Ok(n) = obj.extract::<i64>() {
        if n < 0 {
            return Err(PyValueError::new_err(format!("{what}: negative dimension {n}")));
        }
        return Ok(vec![n as usize]);
    }
    if obj.cast::<PyTuple>().is_ok() || obj.cast::<PyList>().is_ok() {
        let v: Vec<i64> = obj
            .extract()
            .map_err(|_| PyTypeError::new_err(format!("{what}: shape must be an int or a tuple of ints")))?;
        if let Some(n) = v.iter().find(|n| **n < 0) {
            return Err(PyValueError::new_err(format!("{what}: negative dimension {n}")));
        }
        return Ok(v.into_iter().map(|n| n as usize).collect());
    }
    Err(PyTypeError::new_err(format!("{what}: shape must be an int or a tuple of ints, got {}", type_name(obj))))
}

/// A dtype argument: `None`, `numpy.float64`/`float32`, `"float64"`/`"float32"`, or a dtype.
pub fn dtype_arg(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Option<Dt>> {
    let Some(obj) = obj else { return Ok(None) };
    if obj.is_none() {
        return Ok(None);
    }
    let py = obj.py();
    let d = py.import("numpy")?.getattr("dtype")?.call1((obj,)).map_err(|_| {
        PyTypeError::new_err(format!("dtype must be numpy.float64 or numpy.float32, got {}", obj.repr().map(|r| r.to_string()).unwrap_or_default()))
    })?;
    let name: String = d.getattr("name")?.extract()?;
    match name.as_str() {
        "float64" => Ok(Some(Dt::F64)),
        "float32" => Ok(Some(Dt::F32)),
        other => Err(PyTypeError::new_err(format!("dtype must be float64 or float32, got {other}"))),
    }
}

pub fn dtype_obj<'py>(py: Python<'py>, dt: Dt) -> PyResult<Bound<'py, PyAny>> {
    py.import("numpy")?.getattr("dtype")?.call1((dt.name(),))
}

/// A Python real number (int, float, NumPy real scalar), if `obj` is one.
pub fn real_scalar(obj: &Bound<'_, PyAny>) -> Option<f64> {
    if let Ok(f) = obj.cast::<PyFloat>() {
        return Some(f.value());
    }
    if obj.cast::<PyInt>().is_ok() {
        return obj.extract::<f64>().ok();
    }
    None
}
