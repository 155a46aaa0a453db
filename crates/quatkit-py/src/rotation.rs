//! `quatkit.Rotation`: rotations of any shape, stored as unit quaternions; and the
//! interpolation functions `lerp`, `nlerp`, `slerp`.

use crate::quaternion::{astype_store, reshape_store, shape_tuple, PyQuaternion};
use crate::store::*;
use crate::with_t;
use num_traits::{One, Zero};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyImportError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};
use quatkit::batch::{self, algebra};
use quatkit::{Quaternion, Rotation};

/// Rotation(quat, *, scalar_first=True): the same as ``Rotation.from_quat(quat)``.
///
/// Rotations of 3-space of any shape (``()`` for one), stored as unit quaternions
/// ``q = [cos(θ/2), sin(θ/2) k̂]`` (scalar first), float64 or float32.
///
/// Conventions (as in the lecture, and as scipy's active rotations):
///
/// * active: ``r.apply(p)`` rotates the vector, ``p' = q p q*``;
/// * ``r1 * r0`` is "``r0`` first, then ``r1``": ``(r1 * r0).apply(p) == r1.apply(r0.apply(p))``,
///   and matrices act on column vectors, ``R(r1 * r0) = R(r1) R(r0)``;
/// * angles are radians unless ``degrees=True``;
/// * ``q`` and ``-q`` are the same rotation (``approx_equal`` and ``distance`` know that).
///
/// Batches follow NumPy broadcasting; indexing, slicing, ``len``, iteration, pickling and
/// ``copy`` work as for arrays. float32 stays float32; mixing precisions is a ``TypeError``.
#[pyclass(name = "Rotation", module = "quatkit", frozen)]
pub struct PyRotation {
    pub s: QStore,
}

fn rot<T: Elem>(q: [T; 4]) -> Rotation<T> {
    Rotation::from_quaternion_unchecked(Quaternion::from_array(q))
}

fn same_dt(what: &str, a: &QStore, b: &QStore) -> PyResult<()> {
    if a.dt() != b.dt() {
        return Err(PyTypeError::new_err(format!(
            "{what}: cannot combine {} and {} rotations; quatkit never converts silently: use .astype()",
            a.dt().name(),
            b.dt().name()
        )));
    }
    Ok(())
}

/// Normalises `[w, x, y, z]` (or `[x, y, z, w]`) quaternions into a rotation store.
fn normalize_into<T: Elem>(py: Python<'_>, d: &[T], shape: &[usize], scalar_first: bool, ctx: &str) -> PyResult<QStore> {
    let q: &[[T; 4]] = packed(d);
    check_finite(d, 4, shape, ctx)?;
    if scalar_first {
        out_q::<T>(py, shape, ctx, |o| batch::normalize(q, o))
    } else {
        let re: Vec<[T; 4]> = q.iter().map(|a| [a[3], a[0], a[1], a[2]]).collect();
        out_q::<T>(py, shape, ctx, |o| batch::normalize(&re, o))
    }
}

fn from_quat_impl(py: Python<'_>, quat: &Bound<'_, PyAny>, scalar_first: bool) -> PyResult<QStore> {
    const CTX: &str = "Rotation.from_quat";
    if let Ok(q) = quat.cast::<PyQuaternion>() {
        let s = &q.get().s;
        return with_t!(s.dt(), T => {
            let v = T::view(s).unwrap();
            out_q::<T>(py, v.shape, CTX, |o| batch::normalize(v.data, o))
        });
    }
    // fast path: a list or tuple of four Python numbers
    if let Ok(seq) = quat.cast::<PyList>() {
        if seq.len() == 4 {
            if let Ok(a) = quat.extract::<[f64; 4]>() {
                return normalize_into::<f64>(py, &a, &[], scalar_first, CTX);
            }
        }
    }
    let arr = float_array(quat, None, CTX)?;
    let shape = lead(arr.shape(), &[4], CTX)?.to_vec();
    with_t!(arr.dt(), T => normalize_into::<T>(py, T::farr(&arr).unwrap(), &shape, scalar_first, CTX))
}

/// A rotation vector or angle array in radians (converted from degrees if asked).
fn radians<T: Elem>(d: &[T], degrees: bool) -> std::borrow::Cow<'_, [T]> {
    if degrees {
        std::borrow::Cow::Owned(d.iter().map(|x| x.to_radians()).collect())
    } else {
        std::borrow::Cow::Borrowed(d)
    }
}

fn seed_from(py: Python<'_>, rng: Option<&Bound<'_, PyAny>>) -> PyResult<u64> {
    match rng {
        None => {
            let b: Vec<u8> = py.import("os")?.getattr("urandom")?.call1((8,))?.extract()?;
            Ok(u64::from_le_bytes(b.try_into().unwrap()))
        }
        Some(r) if r.is_none() => seed_from(py, None),
        Some(r) => {
            // Python ints and anything with __index__ (NumPy integers), reduced mod 2^64
            if let Ok(n) = py.import("operator")?.getattr("index")?.call1((r,)) {
                let mask = py.eval(c"(1 << 64) - 1", None, None)?;
                return n.call_method1("__and__", (mask,))?.extract::<u64>();
            }
            if let Ok(bg) = r.getattr("bit_generator") {
                return bg.call_method0("random_raw")?.extract::<u64>();
            }
            Err(PyTypeError::new_err(format!(
                "random: rng must be None, an int seed or a numpy.random.Generator, got {}",
                type_name(r)
            )))
        }
    }
}

fn store_of<'a>(obj: &'a Bound<'_, PyAny>, what: &str) -> PyResult<&'a QStore> {
    match obj.cast::<PyRotation>() {
        Ok(r) => Ok(&r.get().s),
        Err(_) => Err(PyTypeError::new_err(format!("{what}: expected a Rotation, got {}", type_name(obj)))),
    }
}

/// Interpolation parameter `t` (number or array) in the rotations' precision.
fn t_arg<'py>(t: &Bound<'py, PyAny>, dt: Dt, what: &str) -> PyResult<Result<f64, FArr<'py>>> {
    if let Some(x) = real_scalar(t) {
        check_finite(&[x], 1, &[], what)?;
        return Ok(Ok(x));
    }
    Ok(Err(float_array(t, Some(dt), what)?))
}

type InterpKernel<T> = fn(&[[T; 4]], &[[T; 4]], &[T], &mut [[T; 4]]) -> Result<(), quatkit::Error>;

fn interp<T: Elem>(
    py: Python<'_>,
    a: &QStore,
    b: &QStore,
    t: &Result<f64, FArr<'_>>,
    ctx: &str,
    k: InterpKernel<T>,
) -> PyResult<PyRotation> {
    let (x, y) = (T::view(a).unwrap(), T::view(b).unwrap());
    let tt;
    let (ts, tshape): (&[T], &[usize]) = match t {
        Ok(v) => {
            tt = [T::from_f64(*v)];
            (&tt, &[])
        }
        Err(arr) => (T::farr(arr).unwrap(), arr.shape()),
    };
    check_finite(ts, 1, tshape, &format!("{ctx}: t"))?;
    let shape = broadcast(&[x.shape, y.shape, tshape], ctx)?;
    let (xa, ya, ta) = (expand(x.data, x.shape, &shape), expand(y.data, y.shape, &shape), expand(ts, tshape, &shape));
    Ok(PyRotation { s: out_q::<T>(py, &shape, ctx, |o| k(&xa, &ya, &ta, o))? })
}

fn interp_entry(
    py: Python<'_>,
    r0: &Bound<'_, PyAny>,
    r1: &Bound<'_, PyAny>,
    t: &Bound<'_, PyAny>,
    ctx: &str,
    which: u8,
) -> PyResult<PyRotation> {
    let (a, b) = (store_of(r0, ctx)?, store_of(r1, ctx)?);
    same_dt(ctx, a, b)?;
    let tv = t_arg(t, a.dt(), &format!("{ctx}: t"))?;
    with_t!(a.dt(), T => {
        let k: InterpKernel<T> = match which {
            0 => algebra::lerp,
            1 => batch::nlerp,
            _ => batch::slerp,
        };
        interp::<T>(py, a, b, &tv, ctx, k)
    })
}

/// lerp(r0, r1, t) -> Rotation
///
/// The lecture's Lerp, taken literally: ``Lerp(q0, q1, t) = f / ‖f‖`` with
/// ``f = q0 (1 − t) + q1 t``, on the stored quaternions (no shortest-path flip, so it may
/// take the long way round; its angular speed is not constant). ``ValueError`` where
/// ``f = 0`` (``q1 = −q0`` at ``t = 1/2``). ``r0``, ``r1`` and ``t`` (a number or an array)
/// broadcast.
#[pyfunction]
pub fn lerp(py: Python<'_>, r0: &Bound<'_, PyAny>, r1: &Bound<'_, PyAny>, t: &Bound<'_, PyAny>) -> PyResult<PyRotation> {
    interp_entry(py, r0, r1, t, "lerp", 0)
}

/// nlerp(r0, r1, t) -> Rotation
///
/// Normalised linear interpolation on the shortest path: ``q1`` is flipped when
/// ``q0·q1 < 0``, then ``f / ‖f‖`` as in ``lerp``. Never fails; angular speed not constant.
#[pyfunction]
pub fn nlerp(py: Python<'_>, r0: &Bound<'_, PyAny>, r1: &Bound<'_, PyAny>, t: &Bound<'_, PyAny>) -> PyResult<PyRotation> {
    interp_entry(py, r0, r1, t, "nlerp", 1)
}

/// slerp(r0, r1, t) -> Rotation
///
/// Spherical linear interpolation ``Slerp(q0, q1, t) = (q1 q0*)^t q0`` on the shortest
/// path: constant angular speed, unit results, exact to rounding at every separation
/// (evaluated as ``[sin((1−t)Ω) q0 + sin(tΩ) q1] / sin Ω`` with ``sinc`` weights).
/// ``t`` outside ``[0, 1]`` extrapolates along the same great circle.
#[pyfunction]
pub fn slerp(py: Python<'_>, r0: &Bound<'_, PyAny>, r1: &Bound<'_, PyAny>, t: &Bound<'_, PyAny>) -> PyResult<PyRotation> {
    interp_entry(py, r0, r1, t, "slerp", 2)
}

/// Unpickling: unit quaternions `(..., 4)` taken as they are (bit-exact round trip).
#[pyfunction]
pub fn _rotation_from_unit(py: Python<'_>, quat: &Bound<'_, PyAny>) -> PyResult<PyRotation> {
    let s = crate::quaternion::from_components(py, quat, None, "Rotation (unpickling)")?;
    Ok(PyRotation { s })
}

#[pymethods]
impl PyRotation {
    #[new]
    #[pyo3(signature = (quat, *, scalar_first = true))]
    fn new(py: Python<'_>, quat: &Bound<'_, PyAny>, scalar_first: bool) -> PyResult<Self> {
        Ok(PyRotation { s: from_quat_impl(py, quat, scalar_first)? })
    }

    /// from_quat(quat, *, scalar_first=True) -> Rotation
    ///
    /// Rotations from quaternions ``(..., 4)``, normalised to ``q / ‖q‖``. Layout
    /// ``[w, x, y, z]``; ``scalar_first=False`` reads scipy/ROS/Eigen-coefficient order
    /// ``[x, y, z, w]``. A ``Quaternion`` is always read as ``[w, x, y, z]``. ``ValueError``
    /// for a zero quaternion or NaN/infinity, naming the first bad element.
    #[staticmethod]
    #[pyo3(signature = (quat, *, scalar_first = true))]
    fn from_quat(py: Python<'_>, quat: &Bound<'_, PyAny>, scalar_first: bool) -> PyResult<Self> {
        Ok(PyRotation { s: from_quat_impl(py, quat, scalar_first)? })
    }

    /// as_quat(*, canonical=False, scalar_first=True) -> ndarray
    ///
    /// The unit quaternions, a new array ``(..., 4)``. ``canonical=True`` picks the sign with
    /// ``w ≥ 0`` (when ``w = 0``, the first non-zero of ``x, y, z`` positive), so that a
    /// rotation has one representation; ``scalar_first=False`` gives ``[x, y, z, w]``.
    #[pyo3(signature = (*, canonical = false, scalar_first = true))]
    fn as_quat<'py>(&self, py: Python<'py>, canonical: bool, scalar_first: bool) -> PyResult<Bound<'py, PyAny>> {
        with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            Ok(out_array::<T, [T; 4]>(py, v.shape, &[4], "as_quat", |o| {
                if canonical {
                    batch::canonical(v.data, o)?;
                } else {
                    o.copy_from_slice(v.data);
                }
                if !scalar_first {
                    for q in o.iter_mut() {
                        *q = [q[1], q[2], q[3], q[0]];
                    }
                }
                Ok(())
            })?.into_any())
        })
    }

    /// from_matrix(matrix, *, orthogonalize=False) -> Rotation
    ///
    /// Rotations from rotation matrices ``(..., 3, 3)`` acting on column vectors
    /// (``p' = R p``), by Shepperd's method: the largest of ``s², x², y², z²`` (from the trace
    /// and the diagonal) picks the best-conditioned row of ``4 q qᵀ``, exact to rounding at
    /// every angle, 180° included. A matrix that is not a rotation (``det ≤ 0`` or
    /// ``‖RᵀR − I‖_F`` above 1e-6 for float64, 1e-4 for float32) is a ``ValueError`` naming
    /// the first one, unless ``orthogonalize=True``, which takes the nearest rotation in the
    /// Frobenius norm (Davenport's q-method).
    #[staticmethod]
    #[pyo3(signature = (matrix, *, orthogonalize = false))]
    fn from_matrix(py: Python<'_>, matrix: &Bound<'_, PyAny>, orthogonalize: bool) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_matrix";
        let arr = float_array(matrix, None, CTX)?;
        let shape = lead(arr.shape(), &[3, 3], CTX)?.to_vec();
        let s = with_t!(arr.dt(), T => {
            let m: &[[[T; 3]; 3]] = packed(T::farr(&arr).unwrap());
            out_q::<T>(py, &shape, CTX, |o| if orthogonalize { batch::from_matrix_orthogonalized(m, o) } else { batch::from_matrix(m, o) })?
        });
        Ok(PyRotation { s })
    }

    /// as_matrix() -> ndarray
    ///
    /// The rotation matrices ``(..., 3, 3)`` of the lecture,
    /// ``[[1 − 2(y² + z²), 2(xy − sz), 2(xz + sy)], [2(xy + sz), 1 − 2(x² + z²), 2(yz − sx)],
    /// [2(xz − sy), 2(yz + sx), 1 − 2(x² + y²)]]``, acting on column vectors.
    fn as_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            Ok(out_array::<T, [[T; 3]; 3]>(py, v.shape, &[3, 3], "as_matrix", |o| batch::to_matrix(v.data, o))?.into_any())
        })
    }

    /// from_axis_angle(axis, angle, degrees=False) -> Rotation
    ///
    /// The rotation by ``angle`` about ``axis`` (right-hand rule):
    /// ``q = [cos(θ/2), sin(θ/2) k̂]`` with ``k̂ = axis / ‖axis‖``. ``axis`` is ``(..., 3)``
    /// (any non-zero length), ``angle`` a number or an array; they broadcast. ``ValueError``
    /// for a zero axis or NaN/infinity.
    #[staticmethod]
    #[pyo3(signature = (axis, angle, degrees = false))]
    fn from_axis_angle(py: Python<'_>, axis: &Bound<'_, PyAny>, angle: &Bound<'_, PyAny>, degrees: bool) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_axis_angle";
        let ax = float_array(axis, None, &format!("{CTX}: axis"))?;
        let ashape = lead(ax.shape(), &[3], &format!("{CTX}: axis"))?.to_vec();
        let dt = ax.dt();
        let ang = t_arg(angle, dt, &format!("{CTX}: angle"))?;
        let s = with_t!(dt, T => {
            let k: &[[T; 3]] = packed(T::farr(&ax).unwrap());
            let tt;
            let (a, sh): (&[T], &[usize]) = match &ang {
                Ok(v) => { tt = [T::from_f64(*v)]; (&tt, &[]) }
                Err(arr) => (T::farr(arr).unwrap(), arr.shape()),
            };
            let a = radians(a, degrees);
            let shape = broadcast(&[&ashape, sh], CTX)?;
            let (ka, aa) = (expand(k, &ashape, &shape), expand(&a, sh, &shape));
            out_q::<T>(py, &shape, CTX, |o| batch::from_axis_angle(&ka, &aa, o))?
        });
        Ok(PyRotation { s })
    }

    /// as_axis_angle(degrees=False) -> (axis, angle)
    ///
    /// Unit axes ``(..., 3)`` and angles ``θ ∈ [0, π]`` (``θ = 2 atan2(‖v‖, s)`` on the
    /// canonical quaternion, ``k̂ = v/‖v‖``); the identity gives axis ``(1, 0, 0)``, angle 0.
    #[pyo3(signature = (degrees = false))]
    fn as_axis_angle<'py>(&self, py: Python<'py>, degrees: bool) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            let mut angles = vec![T::zero(); v.data.len()];
            let axes = out_array::<T, [T; 3]>(py, v.shape, &[3], "as_axis_angle", |o| {
                batch::to_axis_angle(v.data, o, &mut angles)
            })?;
            if degrees {
                angles.iter_mut().for_each(|a| *a = a.to_degrees());
            }
            let ang = if v.shape.is_empty() {
                angles[0].to_py(py)?
            } else {
                PyArray1::from_vec(py, angles).reshape(v.shape.to_vec())?.into_any()
            };
            Ok((axes.into_any(), ang))
        })
    }

    /// from_rotvec(rotvec, degrees=False) -> Rotation
    ///
    /// The exponential map: ``φ = θ k̂ ↦ [cos(θ/2), sin(θ/2) k̂]``, exact for tiny ``θ``
    /// (``sin(θ/2)/θ`` by a series). ``rotvec`` is ``(..., 3)``.
    #[staticmethod]
    #[pyo3(signature = (rotvec, degrees = false))]
    fn from_rotvec(py: Python<'_>, rotvec: &Bound<'_, PyAny>, degrees: bool) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_rotvec";
        let arr = float_array(rotvec, None, CTX)?;
        let shape = lead(arr.shape(), &[3], CTX)?.to_vec();
        let s = with_t!(arr.dt(), T => {
            let d = radians(T::farr(&arr).unwrap(), degrees);
            let v: &[[T; 3]] = packed(&d);
            out_q::<T>(py, &shape, CTX, |o| batch::from_rotvec(v, o))?
        });
        Ok(PyRotation { s })
    }

    /// as_rotvec(degrees=False) -> ndarray
    ///
    /// The logarithm map: rotation vectors ``θ k̂`` with ``θ ∈ [0, π]``, ``(..., 3)``,
    /// ``θ = 2 atan2(‖v‖, s)`` on the canonical quaternion (full accuracy at every angle).
    #[pyo3(signature = (degrees = false))]
    fn as_rotvec<'py>(&self, py: Python<'py>, degrees: bool) -> PyResult<Bound<'py, PyAny>> {
        with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            Ok(out_array::<T, [T; 3]>(py, v.shape, &[3], "as_rotvec", |o| {
                batch::to_rotvec(v.data, o)?;
                if degrees {
                    o.iter_mut().for_each(|p| *p = p.map(|c| c.to_degrees()));
                }
                Ok(())
            })?.into_any())
        })
    }

    /// identity(shape=(), *, dtype=numpy.float64) -> Rotation
    ///
    /// Identity rotations ``[1, 0, 0, 0]`` of ``shape`` (an int or a tuple).
    #[staticmethod]
    #[pyo3(signature = (shape = None, *, dtype = None))]
    fn identity(py: Python<'_>, shape: Option<&Bound<'_, PyAny>>, dtype: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let shape = match shape {
            Some(s) if !s.is_none() => shape_arg(s, "Rotation.identity")?,
            _ => vec![],
        };
        let dt = dtype_arg(dtype)?.unwrap_or(Dt::F64);
        let s = with_t!(dt, T => out_q::<T>(py, &shape, "identity", |o| {
            o.fill([T::one(), T::zero(), T::zero(), T::zero()]);
            Ok(())
        })?);
        Ok(PyRotation { s })
    }

    /// random(shape=(), rng=None, *, dtype=numpy.float64) -> Rotation
    ///
    /// Uniformly random rotations (Haar measure on SO(3)): four standard normals, normalised.
    /// The angle has density ``(1 − cos θ)/π``. ``rng`` is ``None`` (fresh OS entropy), an int
    /// seed, or a ``numpy.random.Generator`` (one 64-bit draw from it seeds quatkit's PCG-64
    /// streams, so results do not depend on the number of threads).
    #[staticmethod]
    #[pyo3(signature = (shape = None, rng = None, *, dtype = None))]
    fn random(py: Python<'_>, shape: Option<&Bound<'_, PyAny>>, rng: Option<&Bound<'_, PyAny>>, dtype: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let shape = match shape {
            Some(s) if !s.is_none() => shape_arg(s, "Rotation.random")?,
            _ => vec![],
        };
        let seed = seed_from(py, rng)?;
        let dt = dtype_arg(dtype)?.unwrap_or(Dt::F64);
        let s = with_t!(dt, T => out_q::<T>(py, &shape, "random", |o| {
            batch::random(o, seed);
            Ok(())
        })?);
        Ok(PyRotation { s })
    }

    /// concatenate(rotations) -> Rotation
    ///
    /// Joins rotations along the first axis (a single rotation counts as shape ``(1,)``);
    /// the other axes must agree, and so must the dtypes.
    #[staticmethod]
    fn concatenate(py: Python<'_>, rotations: &Bound<'_, PyAny>) -> PyResult<Self> {
        const CTX: &str = "Rotation.concatenate";
        let items: Vec<Bound<'_, PyAny>> = rotations.try_iter()?.collect::<PyResult<_>>()?;
        if items.is_empty() {
            return Err(PyValueError::new_err(format!("{CTX}: need at least one rotation")));
        }
        let stores: Vec<&QStore> = items.iter().map(|r| store_of(r, CTX)).collect::<PyResult<_>>()?;
        let dt = stores[0].dt();
        let rest = |s: &QStore| -> Vec<usize> { if s.is_single() { vec![] } else { s.shape()[1..].to_vec() } };
        let tail = rest(stores[0]);
        let mut n0 = 0;
        for (i, s) in stores.iter().enumerate() {
            same_dt(CTX, stores[0], s)?;
            if rest(s) != tail {
                return Err(PyValueError::new_err(format!(
                    "{CTX}: rotation {i} has shape {}, which does not match shape {} on the axes after the first",
                    fmt_shape(s.shape()),
                    fmt_shape(stores[0].shape())
                )));
            }
            n0 += if s.is_single() { 1 } else { s.shape()[0] };
        }
        let mut shape = vec![n0];
        shape.extend(&tail);
        let s = with_t!(dt, T => {
            let parts: Vec<&[[T; 4]]> = stores.iter().map(|s| T::view(s).unwrap().data).collect();
            out_q::<T>(py, &shape, CTX, |o| {
                let mut at = 0;
                for p in &parts {
                    o[at..at + p.len()].copy_from_slice(p);
                    at += p.len();
                }
                Ok(())
            })?
        });
        Ok(PyRotation { s })
    }

    /// apply(vectors, inverse=False) -> ndarray
    ///
    /// Rotates vectors ``(..., 3)``: ``p' = q p q*`` (with ``inverse=True``, ``q* p q``),
    /// evaluated as ``t = 2 v × p``, ``p' = p + s t + v × t``. Rotations and vectors broadcast:
    /// one rotation and many vectors, many and many pairwise, ``(3, 1)`` rotations with
    /// ``(4, 3)`` vectors give ``(3, 4, 3)``.
    #[pyo3(signature = (vectors, inverse = false))]
    fn apply<'py>(&self, py: Python<'py>, vectors: &Bound<'py, PyAny>, inverse: bool) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "Rotation.apply";
        // fast path: one rotation, one float64 vector given as a list or tuple of numbers
        if let QStore::One64(q) = &self.s {
            if vectors.cast::<PyList>().is_ok() || vectors.cast::<PyTuple>().is_ok() {
                if let Ok(p) = vectors.extract::<[f64; 3]>() {
                    check_finite(&p, 3, &[], "Rotation.apply: vectors")?;
                    let r = rot(*q);
                    let out = if inverse { r.apply_inverse(p) } else { r.apply(p) };
                    return Ok(PyArray1::from_slice(py, &out).into_any());
                }
            }
        }
        let dt = self.s.dt();
        let arr = float_array(vectors, Some(dt), "Rotation.apply: vectors")?;
        let vshape = lead(arr.shape(), &[3], "Rotation.apply: vectors")?.to_vec();
        with_t!(dt, T => {
            let d = T::farr(&arr).unwrap();
            check_finite(d, 3, &vshape, "Rotation.apply: vectors")?;
            let p: &[[T; 3]] = packed(d);
            let r = T::view(&self.s).unwrap();
            if r.shape.is_empty() && vshape.is_empty() {
                let r = rot(r.data[0]);
                let out = if inverse { r.apply_inverse(p[0]) } else { r.apply(p[0]) };
                return Ok(PyArray1::from_slice(py, &out).into_any());
            }
            let shape = broadcast(&[r.shape, &vshape], CTX)?;
            let (ra, pa) = (expand(r.data, r.shape, &shape), expand(p, &vshape, &shape));
            Ok(out_array::<T, [T; 3]>(py, &shape, &[3], CTX, |o| {
                if inverse { batch::apply_inverse(&ra, &pa, o) } else { batch::apply(&ra, &pa, o) }
            })?.into_any())
        })
    }

    /// ``r1 * r0``: the composition "``r0`` first, then ``r1``", the Hamilton product
    /// ``q1 q0`` (broadcast), with ``R(q1 q0) = R(q1) R(q0)``.
    fn __mul__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let Ok(o) = other.cast::<PyRotation>() else {
            return Ok(py.NotImplemented());
        };
        let b = &o.get().s;
        // fast path: one and one
        if let (QStore::One64(x), QStore::One64(y)) = (&self.s, b) {
            let q = (Quaternion::from_array(*x) * Quaternion::from_array(*y)).to_array();
            return Ok(Py::new(py, PyRotation { s: QStore::One64(q) })?.into_any());
        }
        same_dt("Rotation *", &self.s, b)?;
        let s = with_t!(self.s.dt(), T => {
            let (x, y) = (T::view(&self.s).unwrap(), T::view(b).unwrap());
            let shape = broadcast(&[x.shape, y.shape], "Rotation *")?;
            let (xa, ya) = (expand(x.data, x.shape, &shape), expand(y.data, y.shape, &shape));
            out_q::<T>(py, &shape, "Rotation *", |o| batch::compose(&xa, &ya, o))?
        });
        Ok(Py::new(py, PyRotation { s })?.into_any())
    }

    /// The inverse rotations ``q* = [s, −v]``.
    fn inv(&self, py: Python<'_>) -> PyResult<Self> {
        let s = with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            out_q::<T>(py, v.shape, "inv", |o| batch::inverse(v.data, o))?
        });
        Ok(PyRotation { s })
    }

    /// The rotation angles ``θ = 2 atan2(‖v‖, |s|)`` in ``[0, π]``.
    fn magnitude<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            out_real::<T>(py, v.shape, "magnitude", |o| batch::angle(v.data, o))
        })
    }

    /// approx_equal(other, atol=1e-8, degrees=False) -> bool or ndarray
    ///
    /// ``True`` where the angle of the rotation taking one to the other is at most ``atol``
    /// (radians unless ``degrees``); ``q`` and ``-q`` are equal. Broadcast.
    #[pyo3(signature = (other, atol = None, degrees = false))]
    fn approx_equal<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>, atol: Option<f64>, degrees: bool) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "approx_equal";
        let b = store_of(other, CTX)?;
        same_dt(CTX, &self.s, b)?;
        let mut tol = atol.unwrap_or(if degrees { 1e-8f64.to_degrees() } else { 1e-8 });
        if !(tol >= 0.0) {
            return Err(PyValueError::new_err(format!("{CTX}: atol must be a non-negative number, got {tol}")));
        }
        if degrees {
            tol = tol.to_radians();
        }
        with_t!(self.s.dt(), T => {
            let (x, y) = (T::view(&self.s).unwrap(), T::view(b).unwrap());
            let shape = broadcast(&[x.shape, y.shape], CTX)?;
            let (xa, ya) = (expand(x.data, x.shape, &shape), expand(y.data, y.shape, &shape));
            let n: usize = shape.iter().product();
            out_bool(py, &shape, CTX, |o| {
                let mut ang = vec![T::zero(); n];
                batch::angle_between(&xa, &ya, &mut ang)?;
                let tol = T::from_f64(tol);
                o.iter_mut().zip(&ang).for_each(|(o, a)| *o = *a <= tol);
                Ok(())
            })
        })
    }

    /// distance(other, metric="angle") -> float or ndarray
    ///
    /// ``metric="angle"``: the geodesic angle ``θ ∈ [0, π]`` of the rotation taking ``self``
    /// to ``other`` (``4 atan2(‖q − p‖, ‖q + p‖)``, accurate down to tiny angles);
    /// ``metric="chordal"``: the lecture's ``d(q, p) = min(‖q − p‖, ‖q + p‖) = 2 sin(θ/4)``,
    /// at most ``√2``. Broadcast.
    #[pyo3(signature = (other, metric = "angle"))]
    fn distance<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>, metric: &str) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "distance";
        let b = store_of(other, CTX)?;
        same_dt(CTX, &self.s, b)?;
        let chordal = match metric {
            "angle" => false,
            "chordal" => true,
            m => return Err(PyValueError::new_err(format!("distance: unknown metric {m:?}; use \"angle\" or \"chordal\""))),
        };
        with_t!(self.s.dt(), T => {
            let (x, y) = (T::view(&self.s).unwrap(), T::view(b).unwrap());
            let shape = broadcast(&[x.shape, y.shape], CTX)?;
            let (xa, ya) = (expand(x.data, x.shape, &shape), expand(y.data, y.shape, &shape));
            out_real::<T>(py, &shape, CTX, |o| if chordal { batch::chordal_distance(&xa, &ya, o) } else { batch::angle_between(&xa, &ya, o) })
        })
    }

    /// The same rotations with their quaternions renormalised exactly, ``q / ‖q‖`` (undoes
    /// the rounding drift of long chains of compositions).
    fn renormalized(&self, py: Python<'_>) -> PyResult<Self> {
        let s = with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            out_q::<T>(py, v.shape, "renormalized", |o| batch::renormalize(v.data, o))?
        });
        Ok(PyRotation { s })
    }

    /// The unit quaternions as a ``Quaternion`` (same shape and dtype; shares the buffer).
    #[getter]
    fn quaternion(&self, py: Python<'_>) -> PyQuaternion {
        PyQuaternion { s: self.s.clone_ref(py) }
    }

    /// The shape of the array of rotations (``()`` for one).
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

    /// The number of rotations.
    #[getter]
    fn size(&self) -> usize {
        self.s.size()
    }

    /// ``True`` for a single rotation (shape ``()``), as scipy's ``Rotation.single``.
    #[getter]
    fn single(&self) -> bool {
        self.s.is_single()
    }

    /// The same rotations in another precision (``numpy.float64`` or ``numpy.float32``).
    fn astype(&self, py: Python<'_>, dtype: &Bound<'_, PyAny>) -> PyResult<Self> {
        let to = dtype_arg(Some(dtype))?.unwrap_or(self.s.dt());
        Ok(PyRotation { s: astype_store(py, &self.s, to)? })
    }

    /// The same rotations with a new ``shape``.
    #[pyo3(signature = (*shape))]
    fn reshape(&self, py: Python<'_>, shape: &Bound<'_, PyTuple>) -> PyResult<Self> {
        Ok(PyRotation { s: reshape_store(py, &self.s, shape)? })
    }

    /// from_scipy(r) -> Rotation
    ///
    /// From a ``scipy.spatial.transform.Rotation`` (scipy's quaternions are scalar last;
    /// both libraries use active rotations and the same composition order).
    #[staticmethod]
    fn from_scipy(py: Python<'_>, r: &Bound<'_, PyAny>) -> PyResult<Self> {
        let q = r.call_method0("as_quat").map_err(|_| {
            PyTypeError::new_err(format!("from_scipy: expected a scipy.spatial.transform.Rotation, got {}", type_name(r)))
        })?;
        Ok(PyRotation { s: from_quat_impl(py, &q, false)? })
    }

    /// to_scipy() -> scipy.spatial.transform.Rotation
    ///
    /// The same rotations as a scipy ``Rotation`` (needs scipy, which quatkit does not depend on).
    fn to_scipy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let m = py.import("scipy.spatial.transform").map_err(|_| {
            PyImportError::new_err("to_scipy needs scipy, which quatkit does not depend on: pip install scipy")
        })?;
        let q = self.as_quat(py, false, false)?;
        m.getattr("Rotation")?.call_method1("from_quat", (q,))
    }

    fn __getitem__(&self, py: Python<'_>, key: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(PyRotation { s: getitem(py, &self.s, key, "Rotation")? })
    }

    fn __len__(&self) -> PyResult<usize> {
        len(&self.s, "Rotation")
    }

    fn __iter__(&self, py: Python<'_>) -> PyResult<crate::store_iter::Iter> {
        let n = len(&self.s, "Rotation")?;
        Ok(crate::store_iter::Iter { src: self.s.clone_ref(py), rotation: true, i: 0, n })
    }

    #[classattr]
    #[pyo3(name = "__array_ufunc__")]
    fn array_ufunc(py: Python<'_>) -> Py<PyAny> {
        py.None()
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let f = py.import("quatkit._core")?.getattr("_rotation_from_unit")?;
        let comps = self.s.components(py)?;
        PyTuple::new(py, [f, PyTuple::new(py, [comps])?.into_any()])
    }

    fn __copy__(slf: Bound<'_, Self>) -> Bound<'_, Self> {
        slf
    }

    fn __deepcopy__<'py>(slf: Bound<'py, Self>, _memo: &Bound<'py, PyAny>) -> Bound<'py, Self> {
        slf
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let comps = self.s.components(py)?;
        Ok(format!("Rotation.from_quat({})", comps.repr()?))
    }
}

