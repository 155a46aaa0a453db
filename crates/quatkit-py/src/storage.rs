//! The data of every array class (`Quaternion`, `Rotation`, `RigidTransform`,
//! `DualQuaternion`): fixed-width elements owned by Rust.
//!
//! A [`Batch<T, N>`] is a shape plus its elements `[T; N]` in C order (`N = 4` by default:
//! quaternions; 7 for transforms `[w, x, y, z, t_x, t_y, t_z]`, 8 for dual quaternions),
//! either one inline (shape `()`) or a shared, immutable `Arc<Vec<[T; N]>>` with its shape. Nothing in it is ever
//! written after construction, so objects can share a buffer (`r.quaternion`, reshapes,
//! iteration) and NumPy can be shown read-only views of it ([`Batch::view`]) whose base
//! is a [`SharedBuffer`] — a Rust object that keeps the `Arc` alive and exposes no buffer
//! protocol, so NumPy can neither resize the view nor make it writeable again.
//!
//! [`Data<N>`] is a batch of either precision ([`Quats`] = `Data<4>`, [`Transforms`] =
//! `Data<7>`, [`DualQuats`] = `Data<8>`); [`dispatch!`] runs generic code on it.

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
    /// The batch as a [`Data`] of its width.
    fn wrap<const N: usize>(b: Batch<Self, N>) -> Data<N>;
    /// A Python scalar: `float` for float64, `numpy.float32` for float32.
    fn to_py(self, py: Python<'_>) -> PyResult<Bound<'_, PyAny>>;
}

impl Elem for f64 {
    const NAME: &'static str = "float64";
    fn wrap<const N: usize>(b: Batch<f64, N>) -> Data<N> {
        Data::F64(b)
    }
    fn to_py(self, py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
        Ok(PyFloat::new(py, self).into_any())
    }
}

impl Elem for f32 {
    const NAME: &'static str = "float32";
    fn wrap<const N: usize>(b: Batch<f32, N>) -> Data<N> {
        Data::F32(b)
    }
    fn to_py(self, py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
        crate::input::numpy_attr(py, "float32")?.call1((f64::from(self),))
    }
}

/// The elements of a batch and its shape.
#[derive(Clone)]
enum Items<T, const N: usize> {
    /// One element of shape `()`, stored inline: no heap allocation for the commonest
    /// object, and a Python object of 72 bytes (with its GC header) instead of 88, which
    /// CPython's allocator serves from a smaller size class.
    One([T; N]),
    /// Any other batch (a batch of one element with a non-empty shape included): the
    /// elements, shared and never written, and the leading shape.
    Shared(Arc<Buffer<[T; N]>>, Box<[usize]>),
}

/// Elements `[T; N]` of one precision with a shape: the data of an array class.
///
/// Invariant: the number of items is the product of the shape (checked by every constructor).
#[derive(Clone)]
pub struct Batch<T, const N: usize = 4> {
    items: Items<T, N>,
}

/// The word for `N`-wide elements in messages.
fn noun(n: usize) -> &'static str {
    match n {
        4 => "quaternions",
        7 => "transforms",
        8 => "dual quaternions",
        _ => "elements",
    }
}

impl<T: Elem, const N: usize> Batch<T, N> {
    /// One element, shape `()`.
    pub fn one(q: [T; N]) -> Self {
        Batch { items: Items::One(q) }
    }

    /// `items` with `shape` (C order).
    ///
    /// # Errors
    /// `ValueError` if the counts differ or the shape has more dimensions than NumPy allows
    /// for the components array `shape + (N,)`.
    pub fn new(items: impl Into<Buffer<[T; N]>>, shape: &[usize]) -> PyResult<Self> {
        let items: Buffer<[T; N]> = items.into();
        let n = crate::errors::count(noun(N), shape)?;
        if n != items.len() {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "{} {} do not fill shape {}",
                items.len(),
                noun(N),
                quatkit::batch::shape::format_shape(shape)
            )));
        }
        crate::output::check_dims(shape, &[N])?;
        let items = match (items.as_slice(), shape) {
            ([q], []) => Items::One(*q),
            _ => Items::Shared(Arc::new(items), shape.into()),
        };
        Ok(Batch { items })
    }

    /// The same quaternions with another shape of the same size (no copy of a shared buffer).
    ///
    /// # Errors
    /// As [`Batch::new`].
    pub fn with_shape(&self, shape: &[usize]) -> PyResult<Self> {
        if crate::errors::count(noun(N), shape)? != self.len() {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "cannot give shape {} to {} {}",
                quatkit::batch::shape::format_shape(shape),
                self.len(),
                noun(N)
            )));
        }
        crate::output::check_dims(shape, &[N])?;
        let items = match (self.items(), shape, &self.items) {
            ([q], [], _) => Items::One(*q),
            (_, _, Items::Shared(v, _)) => Items::Shared(Arc::clone(v), shape.into()),
            (all, _, Items::One(_)) => Items::Shared(Arc::new(all.to_vec().into()), shape.into()),
        };
        Ok(Batch { items })
    }

    /// The elements, C order.
    pub fn items(&self) -> &[[T; N]] {
        match &self.items {
            Items::One(q) => std::slice::from_ref(q),
            Items::Shared(v, _) => v.as_slice(),
        }
    }

    /// The leading shape (`()` for one element).
    pub fn shape(&self) -> &[usize] {
        match &self.items {
            Items::One(_) => &[],
            Items::Shared(_, shape) => shape,
        }
    }

    /// The number of elements.
    pub fn len(&self) -> usize {
        self.items().len()
    }

    /// `true` for a batch of no elements (a shape with a 0).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The single element of a shape-`()` batch.
    pub fn single(&self) -> Option<[T; N]> {
        match &self.items {
            Items::One(q) => Some(*q),
            Items::Shared(..) => None,
        }
    }

    /// The components as a read-only NumPy array `shape + (N,)`: a view of the shared
    /// buffer (no copy), or a small new array for a single element.
    pub fn view<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
        let mut dims = self.shape().to_vec();
        dims.push(N);
        let arr = match &self.items {
            Items::One(q) => {
                let copy = crate::output::to_numpy(py, q.to_vec(), dims)?;
                (*copy.try_readwrite().map_err(crate::errors::internal)?.make_nonwriteable()).clone()
            }
            Items::Shared(v, _) => {
                let owner = Bound::new(py, SharedBuffer { _items: Box::new(Arc::clone(v)) })?.into_any();
                lend_to_numpy(v.as_slice().as_flattened(), &dims, owner, false)?
            }
        };
        Ok(arr)
    }
}

/// A batch of `N`-wide elements of either precision.
#[derive(Clone)]
pub enum Data<const N: usize> {
    /// float64 data.
    F64(Batch<f64, N>),
    /// float32 data.
    F32(Batch<f32, N>),
}

/// Quaternions of either precision (the data of `Quaternion` and `Rotation`).
pub type Quats = Data<4>;
/// Rigid transforms `[w, x, y, z, t_x, t_y, t_z]` of either precision (`RigidTransform`).
pub type Transforms = Data<7>;
/// Dual quaternions `[q_r, q_d]` of either precision (`DualQuaternion`).
pub type DualQuats = Data<8>;

impl<T: Elem, const N: usize> From<Batch<T, N>> for Data<N> {
    fn from(b: Batch<T, N>) -> Data<N> {
        T::wrap(b)
    }
}

/// Runs `$body` with `$b` bound to the [`Batch`] inside a [`Data`] (of either precision):
/// generic code is written once and instantiated for f64 and f32.
#[macro_export]
macro_rules! dispatch {
    ($quats:expr, $b:ident => $body:expr) => {
        match $quats {
            $crate::storage::Data::F64($b) => $body,
            $crate::storage::Data::F32($b) => $body,
        }
    };
}

impl<const N: usize> Data<N> {
    /// NumPy's name of the precision.
    pub fn dtype_name(&self) -> &'static str {
        match self {
            Data::F64(_) => f64::NAME,
            Data::F32(_) => f32::NAME,
        }
    }

    /// The leading shape.
    pub fn shape(&self) -> &[usize] {
        dispatch!(self, b => b.shape())
    }

    /// The number of elements.
    pub fn len(&self) -> usize {
        dispatch!(self, b => b.len())
    }

    /// `true` for no elements.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// `true` for one element of shape `()`.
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

/// The owner of a shared buffer, set as the base object of the read-only NumPy views of it:
/// it keeps the data alive and offers no buffer protocol.
#[pyclass(module = "quatkit._core", frozen, name = "_SharedBuffer")]
pub struct SharedBuffer {
    /// The `Arc` of the buffer (of any element type), held, never read: dropping it frees the data.
    _items: Box<dyn Send + Sync>,
}

/// Runs `$body` with `$x`, `$y` bound to the batches inside two [`Data`] of one precision
/// (of any widths); mixing float32 and float64 is the `TypeError` naming `$ctx` and `$kind`.
#[macro_export]
macro_rules! both_precisions {
    ($ctx:expr, $kind:expr, $a:expr, $b:expr, |$x:ident, $y:ident| $body:expr) => {
        match ($a, $b) {
            ($crate::storage::Data::F64($x), $crate::storage::Data::F64($y)) => $body,
            ($crate::storage::Data::F32($x), $crate::storage::Data::F32($y)) => $body,
            (a, b) => Err($crate::errors::mixed_precision($ctx, $kind, a.dtype_name(), b.dtype_name())),
        }
    };
}
