//! `quatkit.Rotation`: rotations of any shape, stored as unit quaternions; and the
//! interpolation functions `lerp`, `nlerp`, `slerp`. Every formula is in `quatkit`.
//!
//! Class invariant: every quaternion a `Rotation` holds is finite with `| ‖q‖ − 1 | ≤ 2 ulp`
//! (the core's rotation-returning kernels guarantee it; unpickling checks it).

use crate::array_base::ArrayClass;
use crate::buffer::Dest;
use crate::broadcast::{pair, triple};
use crate::errors::{internal, mixed_precision, vec_with_capacity};
use crate::input::{all_finite, radians, any_floats, check_finite, dtype_arg, small_floats, floats, param, shape_arg, Floats, Precision, Reals};
use crate::output::{array, bools, quats, reals};
use crate::quaternion::PyQuaternion;
use crate::storage::{Batch, Elem, Quats};
use crate::{array_methods, dispatch, dispatch_floats};
use numpy::PyArray1;
use pyo3::exceptions::{PyImportError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};
use quatkit::batch::{self, algebra, Append, Output};
use quatkit::{Quaternion, Rotation};
use std::borrow::Cow;

/// Rotation(quat, *, scalar_first=True): the same as ``Rotation.from_quat(quat)``.
///
/// Rotations of 3-space of any shape (``()`` for one), stored as unit quaternions
/// ``q = [cos(θ/2), sin(θ/2) k̂]`` (scalar first), float64 or float32. Immutable; every
/// operation that returns a ``Rotation`` returns unit quaternions (to 2 ulp).
///
/// Conventions (as in the lecture, and as scipy's active rotations):
///
/// * active: ``r.apply(p)`` rotates the vector, ``p' = q p q*``;
/// * ``r1 * r0`` is "``r0`` first, then ``r1``": ``(r1 * r0).apply(p) == r1.apply(r0.apply(p))``,
///   and matrices act on column vectors, ``R(r1 * r0) = R(r1) R(r0)``;
/// * angles are radians unless ``degrees=True``;
/// * ``q`` and ``-q`` are the same rotation: ``==`` (exact), ``approx_equal`` and
///   ``distance`` know that.
///
/// Batches follow NumPy broadcasting; indexing, slicing, ``len``, iteration, pickling and
/// ``copy`` work as for arrays. float32 stays float32; mixing precisions is a ``TypeError``.
#[pyclass(name = "Rotation", module = "quatkit", frozen)]
pub struct PyRotation {
    pub data: Quats,
}

impl ArrayClass for PyRotation {
    const NAME: &'static str = "Rotation";
    fn data(&self) -> &Quats {
        &self.data
    }
    fn from_data(data: Quats) -> Self {
        PyRotation { data }
    }
    fn after_cast(data: Quats) -> PyResult<Quats> {
        fn renormalized<T: Elem>(b: &Batch<T>) -> PyResult<Batch<T>> {
            let mut v = vec_with_capacity("astype", b.len())?;
            batch::renormalize(b.items(), Append::new(&mut v, b.len())).map_err(|e| crate::errors::core_error("astype", b.shape(), e))?;
            Batch::new(v, b.shape())
        }
        Ok(match &data {
            Quats::F64(b) => Quats::F64(renormalized(b)?),
            Quats::F32(b) => Quats::F32(renormalized(b)?),
        })
    }
    fn reduce<'py>(py: Python<'py>, components: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        let f = py.import("quatkit._core")?.getattr("_rotation_from_unit")?;
        PyTuple::new(py, [f, PyTuple::new(py, [components])?.into_any()])
    }
}

array_methods!(PyRotation, RotationIterator, "rotations");

pub(crate) fn wrap<T: Elem>(b: Batch<T>) -> PyRotation {
    PyRotation { data: T::wrap(b) }
}

fn rot<T: Elem>(q: [T; 4]) -> Rotation<T> {
    Rotation::from_quaternion_unchecked(Quaternion::from_array(q))
}

/// The data of a `Rotation` argument, or a `TypeError` naming `what`.
pub fn rotation_data<'a>(obj: &'a Bound<'_, PyAny>, what: &str) -> PyResult<&'a Quats> {
    match obj.cast::<PyRotation>() {
        Ok(r) => Ok(&r.get().data),
        Err(_) => Err(PyTypeError::new_err(format!("{what}: expected a Rotation, got {}", crate::input::name_of(obj)))),
    }
}

/// Two rotation batches of one precision, or the `TypeError` for mixing.
macro_rules! same_precision {
    ($ctx:expr, $a:expr, $b:expr, |$x:ident, $y:ident| $body:expr) => {
        match ($a, $b) {
            (Quats::F64($x), Quats::F64($y)) => $body,
            (Quats::F32($x), Quats::F32($y)) => $body,
            (a, b) => Err(mixed_precision($ctx, "rotations", a.dtype_name(), b.dtype_name())),
        }
    };
}

/// `[..., 3]` rows in radians (see [`crate::input::radians`]).
fn radian_rows<'a, T: Elem>(a: &'a Floats<'_, T>, degrees: bool, ctx: &str) -> PyResult<Cow<'a, [[T; 3]]>> {
    if !degrees {
        return Ok(Cow::Borrowed(a.rows::<3>()?));
    }
    let mut v = vec_with_capacity(ctx, a.rows::<3>()?.len())?;
    v.extend(a.rows::<3>()?.iter().map(|r| r.map(|x| x.to_radians())));
    Ok(Cow::Owned(v))
}

/// Normalises `[w, x, y, z]` (or `[x, y, z, w]`) quaternions into rotations.
fn normalized<T: Elem>(py: Python<'_>, q: &[[T; 4]], shape: &[usize], scalar_first: bool, ctx: &str) -> PyResult<Batch<T>> {
    let result = if scalar_first {
        quats(py, ctx, shape, |o| batch::normalize(q, o))
    } else {
        quats(py, ctx, shape, |o| batch::normalize_scalar_last(q, o))
    };
    // The kernel rejects non-finite input too; on failure, the first non-finite element (if
    // any) is reported as `check_finite` words it, as if it had run first — without a
    // separate pass over valid input.
    result.map_err(|e| check_finite(q.as_flattened(), 4, shape, ctx).err().unwrap_or(e))
}

fn from_quat_impl(py: Python<'_>, quat: &Bound<'_, PyAny>, scalar_first: bool) -> PyResult<PyRotation> {
    const CTX: &str = "Rotation.from_quat: quat";
    if let Ok(q) = quat.cast::<PyQuaternion>() {
        return Ok(dispatch!(&q.get().data, b => wrap(normalized(py, b.items(), b.shape(), true, CTX)?)));
    }
    // fast path: a list of four Python numbers
    if quat.cast::<PyList>().is_ok_and(|l| l.len() == 4) {
        if let Ok(a) = quat.extract::<[f64; 4]>() {
            return Ok(wrap(normalized::<f64>(py, &[a], &[], scalar_first, CTX)?));
        }
    }
    dispatch_floats!(any_floats(quat, None, CTX)?, a => {
        let shape = a.lead(&[4], CTX)?;
        Ok(wrap(normalized(py, a.rows::<4>()?, &shape, scalar_first, CTX)?))
    })
}

/// A real argument (number or array) in precision `T`: the values and their shape.
pub(crate) fn reals_arg<'py, T: Elem>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Reals<'py, T>> {
    Reals::parse(obj, what)?.ok_or_else(|| {
        PyTypeError::new_err(format!("{what}: expected a real number or an array of them, got {}", crate::input::name_of(obj)))
    })
}

/// A 64-bit seed from `rng`: `None` (OS entropy), an int (or NumPy integer, reduced mod
/// 2⁶⁴), or a `numpy.random.Generator` (one draw).
pub(crate) fn seed_from(py: Python<'_>, rng: Option<&Bound<'_, PyAny>>, ctx: &str) -> PyResult<u64> {
    match rng.filter(|r| !r.is_none()) {
        None => {
            let b: [u8; 8] = py.import("os")?.getattr("urandom")?.call1((8,))?.extract()?;
            Ok(u64::from_le_bytes(b))
        }
        Some(r) if r.cast::<pyo3::types::PyBool>().is_ok() => {
            Err(PyTypeError::new_err(format!("{ctx}: rng must be None, an int seed or a numpy.random.Generator, got a bool")))
        }
        Some(r) => {
            if let Ok(n) = py.import("operator")?.getattr("index")?.call1((r,)) {
                let mask = py.eval(c"(1 << 64) - 1", None, None)?;
                return n.call_method1("__and__", (mask,))?.extract::<u64>();
            }
            if let Ok(bg) = r.getattr("bit_generator") {
                return bg.call_method0("random_raw")?.extract::<u64>();
            }
            Err(PyTypeError::new_err(format!(
                "{ctx}: rng must be None, an int seed or a numpy.random.Generator, got {}",
                crate::input::name_of(r)
            )))
        }
    }
}

/// The leading shape of an optional `shape` argument (`None` = `()`).
pub(crate) fn optional_shape(shape: Option<&Bound<'_, PyAny>>, what: &str) -> PyResult<Vec<usize>> {
    match shape.filter(|s| !s.is_none()) {
        Some(s) => shape_arg(s, what),
        None => Ok(vec![]),
    }
}

/// The interpolation kernels of `lerp`, `nlerp`, `slerp`.
#[derive(Clone, Copy)]
enum Blend {
    Lerp,
    Nlerp,
    Slerp,
}

impl Blend {
    /// The function's name, and its parameters' names for messages.
    fn names(self) -> [&'static str; 4] {
        match self {
            Blend::Lerp => ["lerp", "lerp: r0", "lerp: r1", "lerp: t"],
            Blend::Nlerp => ["nlerp", "nlerp: r0", "nlerp: r1", "nlerp: t"],
            Blend::Slerp => ["slerp", "slerp: r0", "slerp: r1", "slerp: t"],
        }
    }
}

fn blend_typed<T: Elem>(py: Python<'_>, x: &Batch<T>, y: &Batch<T>, t: &Bound<'_, PyAny>, how: Blend) -> PyResult<PyRotation> {
    let [ctx, _, _, what_t] = how.names();
    let h = reals_arg::<T>(t, what_t)?;
    let (shape, a, b, hh) = triple(ctx, (x.items(), x.shape()), (y.items(), y.shape()), (h.values()?, h.shape()))?;
    Ok(wrap(quats(py, ctx, &shape, |o| match how {
        Blend::Lerp => algebra::lerp(&a, &b, &hh, o),
        Blend::Nlerp => batch::nlerp(&a, &b, &hh, o),
        Blend::Slerp => batch::slerp(&a, &b, &hh, o),
    })?))
}

fn blend(py: Python<'_>, r0: &Bound<'_, PyAny>, r1: &Bound<'_, PyAny>, t: &Bound<'_, PyAny>, how: Blend) -> PyResult<PyRotation> {
    let [ctx, what_r0, what_r1, _] = how.names();
    let (a, b) = (rotation_data(r0, what_r0)?, rotation_data(r1, what_r1)?);
    same_precision!(ctx, a, b, |x, y| blend_typed(py, x, y, t, how))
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
    blend(py, r0, r1, t, Blend::Lerp)
}

/// nlerp(r0, r1, t) -> Rotation
///
/// Normalised linear interpolation on the shortest path: ``q1`` is flipped when
/// ``q0·q1 < 0``, then ``f / ‖f‖`` as in ``lerp``. Never fails; angular speed not constant.
#[pyfunction]
pub fn nlerp(py: Python<'_>, r0: &Bound<'_, PyAny>, r1: &Bound<'_, PyAny>, t: &Bound<'_, PyAny>) -> PyResult<PyRotation> {
    blend(py, r0, r1, t, Blend::Nlerp)
}

/// slerp(r0, r1, t) -> Rotation
///
/// Spherical linear interpolation ``Slerp(q0, q1, t) = (q1 q0*)^t q0`` on the shortest
/// path: constant angular speed, unit results, exact to rounding at every separation
/// (evaluated as ``[sin((1−t)Ω) q0 + sin(tΩ) q1] / sin Ω`` with ``sinc`` weights).
/// ``t`` outside ``[0, 1]`` extrapolates along the same great circle.
#[pyfunction]
pub fn slerp(py: Python<'_>, r0: &Bound<'_, PyAny>, r1: &Bound<'_, PyAny>, t: &Bound<'_, PyAny>) -> PyResult<PyRotation> {
    blend(py, r0, r1, t, Blend::Slerp)
}

/// Unpickling: unit quaternions `(..., 4)` taken bit for bit. Anything else — not finite,
/// not unit to 4 ulp, another dtype — is a `ValueError`/`TypeError`: a `Rotation` is unit.
#[pyfunction]
pub fn _rotation_from_unit(quat: &Bound<'_, PyAny>) -> PyResult<PyRotation> {
    const CTX: &str = "Rotation (unpickling)";
    fn check<T: Elem>(b: &Batch<T>) -> PyResult<()> {
        let tol = T::lit(4.0) * T::epsilon();
        match b.items().iter().position(|q| (Quaternion::from_array(*q).norm() - T::one()).abs() > tol) {
            Some(i) => Err(PyValueError::new_err(format!(
                "{CTX}: element {} is not a unit quaternion: {:?} (use Rotation.from_quat to normalise)",
                crate::errors::index_text(i, b.shape()),
                b.items()[i]
            ))),
            None => Ok(()),
        }
    }
    let data = crate::quaternion::from_components(quat, None, CTX)?;
    dispatch!(&data, b => check(b))?;
    Ok(PyRotation { data })
}

#[pymethods]
impl PyRotation {
    #[new]
    #[pyo3(signature = (quat, *, scalar_first = true))]
    fn new(py: Python<'_>, quat: &Bound<'_, PyAny>, #[pyo3(from_py_with = param::scalar_first)] scalar_first: bool) -> PyResult<Self> {
        from_quat_impl(py, quat, scalar_first)
    }

    /// from_quat(quat, *, scalar_first=True) -> Rotation
    ///
    /// Rotations from quaternions ``(..., 4)``, normalised to ``q / ‖q‖`` (overflow-safe:
    /// ``[1e308]*4`` gives ``[0.5]*4``). Layout ``[w, x, y, z]``; ``scalar_first=False``
    /// reads scipy/ROS/Eigen-coefficient order ``[x, y, z, w]``. A ``Quaternion`` is always
    /// read as ``[w, x, y, z]``. ``ValueError`` for a zero quaternion or NaN/infinity,
    /// naming the first bad element.
    #[staticmethod]
    #[pyo3(signature = (quat, *, scalar_first = true))]
    fn from_quat(py: Python<'_>, quat: &Bound<'_, PyAny>, #[pyo3(from_py_with = param::scalar_first)] scalar_first: bool) -> PyResult<Self> {
        from_quat_impl(py, quat, scalar_first)
    }

    /// as_quat(*, canonical=False, scalar_first=True) -> ndarray
    ///
    /// The unit quaternions, a new array ``(..., 4)``. ``canonical=True`` picks the sign with
    /// ``w ≥ 0`` (when ``w = 0``, the first non-zero of ``x, y, z`` positive), so that a
    /// rotation has one representation; ``scalar_first=False`` gives ``[x, y, z, w]``.
    #[pyo3(signature = (*, canonical = false, scalar_first = true))]
    fn as_quat<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = param::canonical)] canonical: bool,
        #[pyo3(from_py_with = param::scalar_first)] scalar_first: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(&self.data, b => array(py, "Rotation.as_quat", b.shape(), &[4], |o| {
            let q = b.items();
            match (canonical, scalar_first) {
                (false, true) => batch::kernel::map1(("q", q), o, |q| q),
                (false, false) => batch::kernel::map1(("q", q), o, |q| [q[1], q[2], q[3], q[0]]),
                (true, true) => batch::canonical(q, o),
                (true, false) => batch::kernel::map1(("q", q), o, |q| {
                    let c = rot(q).canonical().to_array();
                    [c[1], c[2], c[3], c[0]]
                }),
            }
        }))
    }

    /// from_matrix(matrix, *, orthogonalize=False) -> Rotation
    ///
    /// Rotations from rotation matrices ``(..., 3, 3)`` acting on column vectors
    /// (``p' = R p``), by Shepperd's method: the largest of ``s², x², y², z²`` (from the trace
    /// and the diagonal) picks the best-conditioned row of ``4 q qᵀ``, exact to rounding at
    /// every angle, 180° included. A matrix that is not a rotation (``det ≤ 0`` or
    /// ``‖RᵀR − I‖_F`` above 1e-6 for float64, 1e-4 for float32) is a ``ValueError`` naming
    /// the first one, unless ``orthogonalize=True``, which takes the nearest rotation in the
    /// Frobenius norm (Davenport's q-method; any finite scale).
    #[staticmethod]
    #[pyo3(signature = (matrix, *, orthogonalize = false))]
    fn from_matrix(py: Python<'_>, matrix: &Bound<'_, PyAny>, #[pyo3(from_py_with = param::orthogonalize)] orthogonalize: bool) -> PyResult<Self> {
        const WHAT: &str = "Rotation.from_matrix: matrix";
        dispatch_floats!(any_floats(matrix, None, WHAT)?, a => {
            let shape = a.lead(&[3, 3], WHAT)?;
            let m = a.matrices()?;
            Ok(wrap(quats(py, WHAT, &shape, |o| if orthogonalize { batch::from_matrix_orthogonalized(m, o) } else { batch::from_matrix(m, o) })?))
        })
    }

    /// as_matrix() -> ndarray
    ///
    /// The rotation matrices ``(..., 3, 3)`` of the lecture,
    /// ``[[1 − 2(y² + z²), 2(xy − sz), 2(xz + sy)], [2(xy + sz), 1 − 2(x² + z²), 2(yz − sx)],
    /// [2(xz − sy), 2(yz + sx), 1 − 2(x² + y²)]]``, acting on column vectors.
    fn as_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(&self.data, b => array(py, "Rotation.as_matrix", b.shape(), &[3, 3], |o| batch::to_matrix(b.items(), o)))
    }

    /// from_axis_angle(axis, angle, degrees=False) -> Rotation
    ///
    /// The rotation by ``angle`` about ``axis`` (right-hand rule):
    /// ``q = [cos(θ/2), sin(θ/2) k̂]`` with ``k̂ = axis / ‖axis‖``. ``axis`` is ``(..., 3)``
    /// (any non-zero length), ``angle`` a number or an array; they broadcast. ``ValueError``
    /// for a zero axis or NaN/infinity.
    #[staticmethod]
    #[pyo3(signature = (axis, angle, degrees = false))]
    fn from_axis_angle(
        py: Python<'_>,
        axis: &Bound<'_, PyAny>,
        angle: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = param::degrees)] degrees: bool,
    ) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_axis_angle";
        const AXIS: &str = "Rotation.from_axis_angle: axis";
        fn typed<T: Elem>(py: Python<'_>, ax: &Floats<'_, T>, angle: &Bound<'_, PyAny>, degrees: bool) -> PyResult<PyRotation> {
            let ashape = ax.lead(&[3], AXIS)?;
            let ang = reals_arg::<T>(angle, "Rotation.from_axis_angle: angle")?;
            let rad = radians(ang.values()?, degrees, CTX)?;
            let (shape, k, a) = pair(CTX, (ax.rows::<3>()?, &ashape), (&rad, ang.shape()))?;
            Ok(wrap(quats(py, CTX, &shape, |o| batch::from_axis_angle(&k, &a, o))?))
        }
        dispatch_floats!(any_floats(axis, None, AXIS)?, ax => typed(py, &ax, angle, degrees))
    }

    /// as_axis_angle(degrees=False) -> (axis, angle)
    ///
    /// Unit axes ``(..., 3)`` and angles ``θ ∈ [0, π]`` (``θ = 2 atan2(‖v‖, s)`` on the
    /// canonical quaternion, ``k̂ = v/‖v‖``); the identity gives axis ``(1, 0, 0)``, angle 0.
    #[pyo3(signature = (degrees = false))]
    fn as_axis_angle<'py>(&self, py: Python<'py>, #[pyo3(from_py_with = param::degrees)] degrees: bool) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        dispatch!(&self.data, b => {
            let q = b.items();
            let axes = array(py, "Rotation.as_axis_angle", b.shape(), &[3], |o| batch::kernel::map1(("q", q), o, |q| rot(q).to_axis_angle().0))?;
            let angles = reals(py, "Rotation.as_axis_angle", b.shape(), |o| {
                batch::kernel::map1(("q", q), o, |q| if degrees { rot(q).angle().to_degrees() } else { rot(q).angle() })
            })?;
            Ok((axes, angles))
        })
    }

    /// from_rotvec(rotvec, degrees=False) -> Rotation
    ///
    /// The exponential map: ``φ = θ k̂ ↦ [cos(θ/2), sin(θ/2) k̂]``, exact for tiny ``θ``
    /// (``sin(θ/2)/θ`` by a series). ``rotvec`` is ``(..., 3)``.
    #[staticmethod]
    #[pyo3(signature = (rotvec, degrees = false))]
    fn from_rotvec(py: Python<'_>, rotvec: &Bound<'_, PyAny>, #[pyo3(from_py_with = param::degrees)] degrees: bool) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_rotvec";
        const WHAT: &str = "Rotation.from_rotvec: rotvec";
        dispatch_floats!(any_floats(rotvec, None, WHAT)?, a => {
            let shape = a.lead(&[3], WHAT)?;
            let v = radian_rows(&a, degrees, CTX)?;
            Ok(wrap(quats(py, WHAT, &shape, |o| batch::from_rotvec(&v, o))?))
        })
    }

    /// as_rotvec(degrees=False) -> ndarray
    ///
    /// The logarithm map: rotation vectors ``θ k̂`` with ``θ ∈ [0, π]``, ``(..., 3)``,
    /// ``θ = 2 atan2(‖v‖, s)`` on the canonical quaternion (full accuracy at every angle).
    #[pyo3(signature = (degrees = false))]
    fn as_rotvec<'py>(&self, py: Python<'py>, #[pyo3(from_py_with = param::degrees)] degrees: bool) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(&self.data, b => array(py, "Rotation.as_rotvec", b.shape(), &[3], |o| {
            if degrees {
                batch::kernel::map1(("q", b.items()), o, |q| rot(q).to_rotvec().map(|c| c.to_degrees()))
            } else {
                batch::to_rotvec(b.items(), o)
            }
        }))
    }

    /// identity(shape=(), *, dtype=numpy.float64) -> Rotation
    ///
    /// Identity rotations ``[1, 0, 0, 0]`` of ``shape`` (an int or a tuple).
    #[staticmethod]
    #[pyo3(signature = (shape = None, *, dtype = None))]
    fn identity(py: Python<'_>, shape: Option<&Bound<'_, PyAny>>, dtype: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        const CTX: &str = "Rotation.identity";
        let shape = optional_shape(shape, CTX)?;
        fn typed<T: Elem>(py: Python<'_>, shape: &[usize]) -> PyResult<PyRotation> {
            let one = Rotation::<T>::identity().to_array();
            Ok(wrap(quats(py, CTX, shape, |o: Dest<'_, [T; 4]>| o.write_each(|_| one))?))
        }
        match dtype_arg(dtype, CTX)?.unwrap_or(Precision::F64) {
            Precision::F64 => typed::<f64>(py, &shape),
            Precision::F32 => typed::<f32>(py, &shape),
        }
    }

    /// random(shape=(), rng=None, *, dtype=numpy.float64) -> Rotation
    ///
    /// Uniformly random rotations (Haar measure on SO(3)), by Shoemake's method (Graphics Gems
    /// III, 1992): three uniforms, two sines and cosines per rotation, in SIMD lanes. The angle
    /// has density ``(1 − cos θ)/π``. ``rng`` is ``None`` (fresh OS entropy), an int
    /// seed, or a ``numpy.random.Generator`` (one 64-bit draw from it seeds quatkit's PCG-64
    /// streams, so results do not depend on the number of threads).
    #[staticmethod]
    #[pyo3(signature = (shape = None, rng = None, *, dtype = None))]
    fn random(py: Python<'_>, shape: Option<&Bound<'_, PyAny>>, rng: Option<&Bound<'_, PyAny>>, dtype: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        const CTX: &str = "Rotation.random";
        let shape = optional_shape(shape, CTX)?;
        let seed = seed_from(py, rng, CTX)?;
        Ok(match dtype_arg(dtype, CTX)?.unwrap_or(Precision::F64) {
            Precision::F64 => wrap(quats::<f64>(py, CTX, &shape, |o| batch::random(o, seed))?),
            Precision::F32 => wrap(quats::<f32>(py, CTX, &shape, |o| batch::random(o, seed))?),
        })
    }

    /// concatenate(rotations) -> Rotation
    ///
    /// Joins rotations along the first axis (a single rotation counts as shape ``(1,)``);
    /// the other axes must agree, and so must the dtypes.
    #[staticmethod]
    fn concatenate(rotations: &Bound<'_, PyAny>) -> PyResult<Self> {
        const CTX: &str = "Rotation.concatenate";
        let items: Vec<Bound<'_, PyAny>> = rotations.try_iter()?.collect::<PyResult<_>>()?;
        let parts: Vec<&Quats> = items.iter().enumerate().map(|(i, r)| rotation_data(r, &format!("{CTX}: rotations[{i}]"))).collect::<PyResult<_>>()?;
        let Some(first) = parts.first() else {
            return Err(PyValueError::new_err(format!("{CTX}: need at least one rotation")));
        };
        let rest = |s: &[usize]| -> Vec<usize> { s.get(1..).map(<[usize]>::to_vec).unwrap_or_default() };
        let tail = rest(first.shape());
        let mut n0 = 0usize;
        for (i, p) in parts.iter().enumerate() {
            if p.dtype_name() != first.dtype_name() {
                return Err(mixed_precision(CTX, "rotations", first.dtype_name(), p.dtype_name()));
            }
            if rest(p.shape()) != tail {
                return Err(PyValueError::new_err(format!(
                    "{CTX}: rotations[{i}] has shape {}, which does not match shape {} on the axes after the first",
                    quatkit::batch::shape::format_shape(p.shape()),
                    quatkit::batch::shape::format_shape(first.shape())
                )));
            }
            n0 = n0.checked_add(p.shape().first().copied().unwrap_or(1)).ok_or_else(|| internal("too many rotations"))?;
        }
        let mut shape = vec![n0];
        shape.extend(&tail);
        fn join<T: Elem>(parts: &[&Batch<T>], shape: &[usize]) -> PyResult<PyRotation> {
            let n = crate::errors::count(CTX, shape)?;
            let mut v = vec_with_capacity(CTX, n)?;
            for p in parts {
                v.extend_from_slice(p.items());
            }
            Ok(wrap(Batch::new(v, shape)?))
        }
        match first {
            Quats::F64(_) => join(&parts.iter().filter_map(|p| if let Quats::F64(b) = p { Some(b) } else { None }).collect::<Vec<_>>(), &shape),
            Quats::F32(_) => join(&parts.iter().filter_map(|p| if let Quats::F32(b) = p { Some(b) } else { None }).collect::<Vec<_>>(), &shape),
        }
    }

    /// apply(vectors, inverse=False) -> ndarray
    ///
    /// Rotates vectors ``(..., 3)``: ``p' = q p q*`` (with ``inverse=True``, ``q* p q``),
    /// evaluated as ``t = 2 v × p``, ``p' = p + s t + v × t``. Rotations and vectors broadcast:
    /// one rotation and many vectors, many and many pairwise, ``(3, 1)`` rotations with
    /// ``(4, 3)`` vectors give ``(3, 4, 3)``.
    #[pyo3(signature = (vectors, inverse = false))]
    fn apply<'py>(&self, py: Python<'py>, vectors: &Bound<'py, PyAny>, #[pyo3(from_py_with = param::inverse)] inverse: bool) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "Rotation.apply";
        const WHAT: &str = "Rotation.apply: vectors";
        // fast path: one float64 rotation and one finite vector (three floats in a list, tuple or
        // ndarray), the core's method (as the batch kernel's scalar reference); anything else,
        // or a result beyond the largest float, takes the general path and its errors
        if let (Quats::F64(b), Some(p)) = (&self.data, small_floats::<3>(vectors)) {
            if let (Some(q), true) = (b.single(), all_finite(&p)) {
                let out = if inverse { rot(q).apply_inverse(p) } else { rot(q).apply(p) };
                if all_finite(&out) {
                    return Ok(PyArray1::from_slice(py, &out).into_any());
                }
            }
        }
        fn typed<'py, T: Elem>(py: Python<'py>, b: &Batch<T>, vectors: &Bound<'py, PyAny>, inverse: bool) -> PyResult<Bound<'py, PyAny>> {
            let v = floats::<T>(vectors, WHAT)?;
            let vshape = v.lead(&[3], WHAT)?;
            check_finite(v.values()?, 3, &vshape, WHAT)?;
            let (shape, q, p) = pair(CTX, (b.items(), b.shape()), (v.rows::<3>()?, &vshape))?;
            array(py, CTX, &shape, &[3], |o| if inverse { batch::apply_inverse(&q, &p, o) } else { batch::apply(&q, &p, o) })
        }
        dispatch!(&self.data, b => typed(py, b, vectors, inverse))
    }

    /// ``r1 * r0``: the composition "``r0`` first, then ``r1``", the Hamilton product
    /// ``q1 q0`` (broadcast), with ``R(q1 q0) = R(q1) R(q0)``; unit to 2 ulp.
    fn __mul__(slf: &Bound<'_, Self>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        // `slf: &Bound<Self>`, not `&self`: pyo3 then checks the left operand's type without
        // building a borrow guard (an out-of-line call per product)
        const CTX: &str = "Rotation *";
        let py = slf.py();
        let Ok(o) = other.cast::<PyRotation>() else {
            return Ok(py.NotImplemented());
        };
        let (a, b) = (&slf.get().data, &o.get().data);
        // fast path: one and one, float64
        if let (Quats::F64(x), Quats::F64(y)) = (a, b) {
            if let (Some(p), Some(q)) = (x.single(), y.single()) {
                return Ok(Py::new(py, wrap(Batch::one((rot(p) * rot(q)).to_array())))?.into_any());
            }
        }
        fn typed<T: Elem>(py: Python<'_>, x: &Batch<T>, y: &Batch<T>) -> PyResult<PyRotation> {
            let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
            Ok(wrap(quats(py, CTX, &shape, |o| batch::compose(&a, &b, o))?))
        }
        let r = same_precision!(CTX, a, b, |x, y| typed(py, x, y))?;
        Ok(Py::new(py, r)?.into_any())
    }

    /// The inverse rotations ``q* = [s, −v]``.
    fn inv(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(dispatch!(&self.data, b => wrap(quats(py, "Rotation.inv", b.shape(), |o| batch::inverse(b.items(), o))?)))
    }

    /// The rotation angles ``θ = 2 atan2(‖v‖, |s|)`` in ``[0, π]``.
    fn magnitude<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(&self.data, b => reals(py, "Rotation.magnitude", b.shape(), |o| batch::angle(b.items(), o)))
    }

    /// approx_equal(other, atol=1e-8, degrees=False) -> bool or ndarray
    ///
    /// ``True`` where the angle of the rotation taking one to the other is at most ``atol``
    /// (radians unless ``degrees``); ``q`` and ``-q`` are equal. Broadcast.
    #[pyo3(signature = (other, atol = None, degrees = false))]
    fn approx_equal<'py>(
        &self,
        py: Python<'py>,
        other: &Bound<'py, PyAny>,
        atol: Option<&Bound<'py, PyAny>>,
        #[pyo3(from_py_with = param::degrees)] degrees: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "Rotation.approx_equal";
        const OTHER: &str = "Rotation.approx_equal: other";
        let b = rotation_data(other, OTHER)?;
        let tol = match atol.filter(|a| !a.is_none()) {
            Some(a) => crate::input::f64_arg(a, "atol")?,
            None if degrees => 1e-8f64.to_degrees(),
            None => 1e-8,
        };
        if !tol.is_finite() || tol < 0.0 {
            return Err(PyValueError::new_err(format!("{CTX}: atol must be a finite non-negative number, got {}", crate::errors::num(tol))));
        }
        let tol = if degrees { tol.to_radians() } else { tol };
        fn typed<'py, T: Elem>(py: Python<'py>, x: &Batch<T>, y: &Batch<T>, tol: f64) -> PyResult<Bound<'py, PyAny>> {
            let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
            let tol = T::lit(tol);
            bools(py, CTX, &shape, |o| batch::kernel::map2(("r", &a), ("other", &b), o, |p, q| rot(p).approx_eq(rot(q), tol)))
        }
        same_precision!(CTX, &self.data, b, |x, y| typed(py, x, y, tol))
    }

    /// distance(other, metric="angle") -> float or ndarray
    ///
    /// ``metric="angle"``: the geodesic angle ``θ ∈ [0, π]`` of the rotation taking ``self``
    /// to ``other`` (``4 atan2(‖q − p‖, ‖q + p‖)``, accurate down to tiny angles);
    /// ``metric="chordal"``: the lecture's ``d(q, p) = min(‖q − p‖, ‖q + p‖) = 2 sin(θ/4)``,
    /// at most ``√2``. Broadcast.
    #[pyo3(signature = (other, metric = "angle".to_string()))]
    fn distance<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>, #[pyo3(from_py_with = param::metric)] metric: String) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "Rotation.distance";
        const OTHER: &str = "Rotation.distance: other";
        let b = rotation_data(other, OTHER)?;
        let chordal = match metric.as_str() {
            "angle" => false,
            "chordal" => true,
            m => return Err(PyValueError::new_err(format!("{CTX}: unknown metric {m:?}; use \"angle\" or \"chordal\""))),
        };
        fn typed<'py, T: Elem>(py: Python<'py>, x: &Batch<T>, y: &Batch<T>, chordal: bool) -> PyResult<Bound<'py, PyAny>> {
            let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
            reals(py, CTX, &shape, |o| if chordal { batch::chordal_distance(&a, &b, o) } else { batch::angle_between(&a, &b, o) })
        }
        same_precision!(CTX, &self.data, b, |x, y| typed(py, x, y, chordal))
    }

    /// The same rotations with their quaternions renormalised exactly, ``q / ‖q‖``.
    fn renormalized(&self, py: Python<'_>) -> PyResult<Self> {
        Ok(dispatch!(&self.data, b => wrap(quats(py, "Rotation.renormalized", b.shape(), |o| batch::renormalize(b.items(), o))?)))
    }

    /// Rotation equality, exact and elementwise (broadcast): ``q == p`` or ``q == −p``.
    fn __eq__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.equal(py, other, true)
    }

    fn __ne__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.equal(py, other, false)
    }

    /// The unit quaternions as a ``Quaternion`` (same shape and dtype; shares the buffer).
    #[getter]
    fn quaternion(&self) -> PyQuaternion {
        PyQuaternion { data: self.data.clone() }
    }

    /// ``True`` for a single rotation (shape ``()``), as scipy's ``Rotation.single``.
    #[getter]
    fn single(&self) -> bool {
        self.data.is_single()
    }

    /// from_scipy(r) -> Rotation
    ///
    /// From a ``scipy.spatial.transform.Rotation`` (scipy's quaternions are scalar last;
    /// both libraries use active rotations and the same composition order).
    #[staticmethod]
    fn from_scipy(py: Python<'_>, r: &Bound<'_, PyAny>) -> PyResult<Self> {
        let q = r.call_method0("as_quat").map_err(|e| {
            PyTypeError::new_err(format!(
                "Rotation.from_scipy: expected a scipy.spatial.transform.Rotation, got {} (calling its as_quat() failed: {})",
                crate::input::name_of(r),
                e.value(py)
            ))
        })?;
        from_quat_impl(py, &q, false)
    }

    /// to_scipy() -> scipy.spatial.transform.Rotation
    ///
    /// The same rotations as a scipy ``Rotation`` (needs scipy, which quatkit does not depend on).
    fn to_scipy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let m = py.import("scipy.spatial.transform").map_err(|_| {
            PyImportError::new_err("Rotation.to_scipy needs scipy, which quatkit does not depend on: pip install scipy")
        })?;
        let q = self.as_quat(py, false, false)?;
        m.getattr("Rotation")?.call_method1("from_quat", (q,))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!("Rotation.from_quat({})", self.data.view(py)?.repr()?))
    }
}

impl PyRotation {
    fn equal<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>, eq: bool) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "Rotation ==";
        let Ok(o) = other.cast::<PyRotation>() else {
            return Ok(py.NotImplemented().into_bound(py));
        };
        fn typed<'py, T: Elem>(py: Python<'py>, x: &Batch<T>, y: &Batch<T>, eq: bool) -> PyResult<Bound<'py, PyAny>> {
            let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
            bools(py, CTX, &shape, |o| batch::kernel::map2(("a", &a), ("b", &b), o, |p, q| rot(p).same_rotation(rot(q)) == eq))
        }
        same_precision!(CTX, &self.data, &o.get().data, |x, y| typed(py, x, y, eq))
    }
}
