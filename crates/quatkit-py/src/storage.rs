//! The data of every array class (`Quaternion`, `Rotation`): quaternions owned by Rust.
//!
//! A [`Batch<T>`] is a shape plus its quaternions in C order, either one inline (any batch
//! of one element) or a shared, immutable `Arc<Vec<[T; 4]>>`. Nothing in it is ever
//! written after construction, so objects can share a buffer (`r.quaternion`, reshapes,
//! iteration) and NumPy can be shown read-only views of it ([`Batch::view`]) whose base
//! is a [`SharedBuffer`] — a Rust object that keeps the `Arc` alive and exposes no buffer
//! protocol, so NumPy can neither resize the view nor make it writeable again.
//!
//! [`Quats`] is a batch of either precision; [`dispatch!`] runs generic code on it.

use numpy::ndarray::{ArrayView, IxDyn};
use crate::buffer::Buffer;
use numpy::{Element, PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyFloat;
use std::sync::Arc;

/// A float type the bindings compute in: `f64` or `f32`.
pub trait Elem: quatkit::Real + Element + bytemuck::Pod {
    /// NumPy's name of the type.
    const NAME: &'static str;
    /// The batch as a [`Quats`].
    fn wrap(b: Batch<Self>) -> Quats;
    /// The buffer as a [`SharedBuffer`] (the base object of NumPy views).
    fn share(items: Arc<Buffer<[Self; 4]>>) -> SharedBuffer;
    /// A Python scalar: `float` for float64, `numpy.float32` for float32.
    fn to_py(self, py: Python<'_>) -> PyResult<Bound<'_, PyAny>>;
}

impl Elem for f64 {
    const NAME: &'static str = "float64";
    fn wrap(b: Batch<f64>) -> Quats {
        Quats::F64(b)
    }
    fn share(items: Arc<Buffer<[f64; 4]>>) -> SharedBuffer {
        SharedBuffer { _items: SharedItems::F64(items) }
    }
    fn to_py(self, py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
        Ok(PyFloat::new(py, self).into_any())
    }
}

impl Elem for f32 {
    const NAME: &'static str = "float32";
    fn wrap(b: Batch<f32>) -> Quats {
        Quats::F32(b)
    }
    fn share(items: Arc<Buffer<[f32; 4]>>) -> SharedBuffer {
        SharedBuffer { _items: SharedItems::F32(items) }
    }
    fn to_py(self, py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
        crate::input::numpy_attr(py, "float32")?.call1((f64::from(self),))
    }
}

/// The quaternions of a batch.
#[derive(Clone)]
enum Items<T> {
    /// A batch of one element (of any shape of size 1), stored inline.
    One([T; 4]),
    /// Any other batch: shared, never written.
    Shared(Arc<Buffer<[T; 4]>>),
}

/// Quaternions of one precision with a shape: the data of a `Quaternion` or `Rotation`.
///
/// Invariant: the number of items is the product of `shape` (checked by every constructor).
#[derive(Clone)]
pub struct Batch<T> {
    items: Items<T>,
    shape: Box<[usize]>,
}

impl<T: Elem> Batch<T> {
    /// One quaternion, shape `()`.
    pub fn one(q: [T; 4]) -> Self {
        Batch { items: Items::One(q), shape: Box::new([]) }
    }

    /// `items` with `shape` (C order).
    ///
    /// # Errors
    /// `ValueError` if the counts differ or the shape has more dimensions than NumPy allows
    /// for the components array `shape + (4,)`.
    pub fn new(items: impl Into<Buffer<[T; 4]>>, shape: &[usize]) -> PyResult<Self> {
        let items: Buffer<[T; 4]> = items.into();
        let n = crate::errors::count("quaternions", shape)?;
        if n != items.len() {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "{} quaternions do not fill shape {}",
                items.len(),
                quatkit::batch::shape::format_shape(shape)
            )));
        }
        crate::output::check_dims(shape, &[4])?;
        let items = match items.as_slice() {
            [q] => Items::One(*q),
            _ => Items::Shared(Arc::new(items)),
        };
        Ok(Batch { items, shape: shape.into() })
    }

    /// The same quaternions with another shape of the same size (no copy).
    ///
    /// # Errors
    /// As [`Batch::new`].
    pub fn with_shape(&self, shape: &[usize]) -> PyResult<Self> {
        if crate::errors::count("quaternions", shape)? != self.len() {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "cannot give shape {} to {} quaternions",
                quatkit::batch::shape::format_shape(shape),
                self.len()
            )));
        }
        crate::output::check_dims(shape, &[4])?;
        Ok(Batch { items: self.items.clone(), shape: shape.into() })
    }

    /// The quaternions, C order.
    pub fn items(&self) -> &[[T; 4]] {
        match &self.items {
            Items::One(q) => std::slice::from_ref(q),
            Items::Shared(v) => v.as_slice(),
        }
    }

    /// The leading shape (`()` for one quaternion).
    pub fn shape(&self) -> &[usize] {
        &self.shape
    }

    /// The number of quaternions.
    pub fn len(&self) -> usize {
        self.items().len()
    }

    /// `true` for a batch of no quaternions (a shape with a 0).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The single quaternion of a shape-`()` batch.
    pub fn single(&self) -> Option<[T; 4]> {
        match (&self.items, self.shape.is_empty()) {
            (Items::One(q), true) => Some(*q),
            _ => None,
        }
    }

    /// The components as a read-only NumPy array `shape + (4,)`: a view of the shared
    /// buffer (no copy), or a small new array for a batch of one.
    pub fn view<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
        let mut dims = self.shape.to_vec();
        dims.push(4);
        let arr = match &self.items {
            Items::One(q) => {
                let copy = crate::output::to_numpy(py, q.to_vec(), dims)?;
                (*copy.try_readwrite().map_err(crate::errors::internal)?.make_nonwriteable()).clone()
            }
            Items::Shared(v) => {
                let owner = Bound::new(py, T::share(Arc::clone(v)))?.into_any();
                lend_to_numpy(v.as_slice().as_flattened(), &dims, owner, false)?
            }
        };
        Ok(arr)
    }
}

/// A batch of quaternions of either precision.
#[derive(Clone)]
pub enum Quats {
    /// float64 data.
    F64(Batch<f64>),
    /// float32 data.
    F32(Batch<f32>),
}

impl<T: Elem> From<Batch<T>> for Quats {
    fn from(b: Batch<T>) -> Quats {
        T::wrap(b)
    }
}

/// Runs `$body` with `$b` bound to the [`Batch`] inside a [`Quats`] (of either precision):
/// generic code is written once and instantiated for f64 and f32.
#[macro_export]
macro_rules! dispatch {
    ($quats:expr, $b:ident => $body:expr) => {
        match $quats {
            $crate::storage::Quats::F64($b) => $body,
            $crate::storage::Quats::F32($b) => $body,
        }
    };
}

impl Quats {
    /// NumPy's name of the precision.
    pub fn dtype_name(&self) -> &'static str {
        match self {
            Quats::F64(_) => f64::NAME,
            Quats::F32(_) => f32::NAME,
        }
    }

    /// The leading shape.
    pub fn shape(&self) -> &[usize] {
        dispatch!(self, b => b.shape())
    }

    /// The number of quaternions.
    pub fn len(&self) -> usize {
        dispatch!(self, b => b.len())
    }

    /// `true` for no quaternions.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// `true` for one quaternion of shape `()`.
    pub fn is_single(&self) -> bool {
        self.shape().is_empty()
    }

    /// The components as a read-only NumPy array (see [`Batch::view`]).
    pub fn view<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(self, b => Ok(b.view(py)?.into_any()))
    }
}

/// `flat` as a NumPy array of `dims` whose base object is `owner`, which owns `flat`'s
/// memory and keeps it in place while it lives. `writeable = false` for shared data (the
/// array, and for more than rust-numpy's 32 dimensions the flat array NumPy reshapes, are
/// made read-only before Python sees them); `true` only where the array is the memory's
/// sole user (a result handed to the caller).
pub fn lend_to_numpy<'py, T: Element>(flat: &[T], dims: &[usize], owner: Bound<'py, PyAny>, writeable: bool) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    let wide = dims.len() > crate::output::RUST_NUMPY_MAX_DIMS;
    let view_dims = if wide { vec![flat.len()] } else { dims.to_vec() };
    let view = ArrayView::from_shape(IxDyn(&view_dims), flat).map_err(crate::errors::internal)?;
    // SAFETY: `owner` becomes the array's base object and owns the memory `view` points into
    // (a `SharedBuffer`'s `Arc` or a `MappedResult`'s map), which is not moved, resized or
    // freed while `owner` lives, and is written only through this array when `writeable`.
    let mut arr = unsafe { PyArrayDyn::borrow_from_array(&view, owner) };
    if !writeable {
        arr = (*arr.try_readwrite().map_err(crate::errors::internal)?.make_nonwriteable()).clone();
    }
    if wide {
        arr = crate::output::reshape_by_numpy(arr, dims)?;
    }
    Ok(arr)
}

/// The owner of a shared quaternion buffer, set as the base object of the read-only NumPy
/// views of it: it keeps the data alive and offers no buffer protocol.
#[pyclass(module = "quatkit._core", frozen, name = "_SharedBuffer")]
pub struct SharedBuffer {
    _items: SharedItems,
}

/// The buffer a [`SharedBuffer`] keeps alive (held, never read: dropping it frees the data).
#[allow(dead_code)]
enum SharedItems {
    F64(Arc<Buffer<[f64; 4]>>),
    F32(Arc<Buffer<[f32; 4]>>),
}
