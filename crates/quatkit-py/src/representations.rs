//! The representations and estimators on `quatkit.Rotation`: Euler angles,
//! modified Rodrigues parameters, Gibbs vectors, the shortest arc between two vectors,
//! Wahba's problem (`align_vectors`) and the chordal mean. A second `#[pymethods]` block of
//! `PyRotation` (pyo3's `multiple-pymethods`); every formula is in `quatkit`, these methods
//! only validate, shape and hand slices to `quatkit::batch`.

use crate::buffer::Dest;
use crate::broadcast::pair;
use crate::errors::{core_error, value_error, vec_with_capacity};
use crate::input::{radians, any_floats, check_finite, floats, is_float32, param, Floats, Precision};
use crate::output::{array, quats, run};
use crate::rotation::PyRotation;
use crate::storage::{Batch, Elem};
use crate::{dispatch, dispatch_floats};
use pyo3::exceptions::{PyTypeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use quatkit::batch;
use quatkit::batch::shape::{broadcast_to, format_shape, gather_strided};
use quatkit::convert::davenport::{self, DavenportAxes};
use quatkit::convert::euler::EulerSequence;
use quatkit::Rotation;
use std::borrow::Cow;

pyo3::create_exception!(
    quatkit,
    GimbalLockWarning,
    PyUserWarning,
    "Warned by ``Rotation.as_euler`` where a rotation is exactly at gimbal lock: only the sum \
     (or difference) of the outer angles is defined there, and the third angle is set to 0. \
     Silence it with ``suppress_warnings=True``."
);

/// Adds what this file defines besides `Rotation`'s methods to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("GimbalLockWarning", m.py().get_type::<GimbalLockWarning>())
}

fn parse_seq(seq: &str, ctx: &str) -> PyResult<EulerSequence> {
    EulerSequence::parse(seq).map_err(|e| value_error(ctx, e))
}

/// The precision of the first float32 array among `objs` (float64 otherwise): lists and
/// integer arrays adopt it.
fn precision_of(objs: &[Option<&Bound<'_, PyAny>>]) -> Precision {
    if objs.iter().flatten().any(|o| is_float32(o)) {
        Precision::F32
    } else {
        Precision::F64
    }
}

/// Warns `GimbalLockWarning` for `locks` of `n` elements at an exact gimbal lock (`what`
/// names the call; built only for a warning).
fn warn_locks(py: Python<'_>, what: impl FnOnce() -> String, locks: usize, n: usize, single: bool) -> PyResult<()> {
    if locks == 0 {
        return Ok(());
    }
    let what = what();
    let msg = if single {
        format!("{what}: the rotation is exactly at gimbal lock; its third angle was set to 0 (only the sum or difference of the outer angles is defined). Pass suppress_warnings=True to silence this.")
    } else {
        format!("{what}: {locks} of {n} rotations are exactly at gimbal lock; their third angle was set to 0 (only the sum or difference of the outer angles is defined). Pass suppress_warnings=True to silence this.")
    };
    let msg = std::ffi::CString::new(msg).map_err(crate::errors::internal)?;
    PyErr::warn(py, &py.get_type::<GimbalLockWarning>(), &msg, 1)
}

/// The leading shape of angles for a `k`-axis sequence: `(..., k)`, or any shape for one axis
/// (`what` names the angles in the error; built only for one).
fn angle_shape(shape: &[usize], k: usize, what: impl FnOnce() -> String) -> PyResult<Vec<usize>> {
    match shape.split_last() {
        _ if k == 1 => Ok(shape.to_vec()),
        Some((&last, lead)) if last == k => Ok(lead.to_vec()),
        _ => crate::input::lead(shape, &[k], &what()),
    }
}

/// The elements of `data` (C order, `shape`) with the axes `perm` in that order.
fn permuted<E: Copy>(data: &[E], shape: &[usize], perm: &[usize], ctx: &str) -> PyResult<Vec<E>> {
    let nd = shape.len();
    let mut src_stride = vec![1usize; nd];
    for d in (0..nd.saturating_sub(1)).rev() {
        src_stride[d] = src_stride[d + 1] * shape[d + 1];
    }
    let out_shape: Vec<usize> = perm.iter().map(|&p| shape[p]).collect();
    let stride: Vec<usize> = perm.iter().map(|&p| src_stride[p]).collect();
    gather_strided(data, &out_shape, &stride).map_err(|e| core_error(ctx, shape, e))
}

/// The reduced axes of `mean(axis=...)`, normalised to `0..ndim`, sorted, no repeats.
fn mean_axes(axis: Option<&Bound<'_, PyAny>>, ndim: usize, ctx: &str) -> PyResult<Vec<usize>> {
    let Some(axis) = axis.filter(|a| !a.is_none()) else {
        return Ok((0..ndim).collect());
    };
    let bad = || PyTypeError::new_err(format!("{ctx}: axis must be None, an int or a tuple of ints, got {}", crate::input::name_of(axis)));
    let list: Vec<i64> = if let Ok(t) = axis.cast::<PyTuple>() {
        t.extract().map_err(|_| bad())?
    } else if axis.cast::<pyo3::types::PyBool>().is_ok() {
        return Err(bad());
    } else {
        vec![axis.extract::<i64>().map_err(|_| bad())?] // Python and NumPy integers
    };
    let n = i64::try_from(ndim).map_err(crate::errors::internal)?;
    let mut out = Vec::with_capacity(list.len());
    for a in list {
        if a < -n || a >= n {
            return Err(PyValueError::new_err(format!(
                "{ctx}: axis {a} is out of bounds for an array of {ndim} dimension{}",
                if ndim == 1 { "" } else { "s" }
            )));
        }
        let a = usize::try_from(if a < 0 { a + n } else { a }).map_err(crate::errors::internal)?;
        if out.contains(&a) {
            return Err(PyValueError::new_err(format!("{ctx}: axis {a} is repeated")));
        }
        out.push(a);
    }
    out.sort_unstable();
    Ok(out)
}

/// Davenport axes `(k, 3)` (or `(3,)` for one) and an order `"e"`/`"extrinsic"`/`"i"`/`"intrinsic"`.
fn davenport_axes<T: Elem>(axes: &Floats<'_, T>, order: &str, ctx: &str) -> PyResult<DavenportAxes<T>> {
    let intrinsic = match order {
        "e" | "extrinsic" => false,
        "i" | "intrinsic" => true,
        o => return Err(PyValueError::new_err(format!("{ctx}: order must be \"e\"/\"extrinsic\" or \"i\"/\"intrinsic\", got {o:?}"))),
    };
    if !matches!(axes.shape(), [3] | [1..=3, 3]) {
        return Err(PyValueError::new_err(format!(
            "{ctx}: axes must have shape (3,) or (k, 3) with k = 1, 2 or 3, got shape {}",
            format_shape(axes.shape())
        )));
    }
    check_finite(axes.values()?, 3, &[], &format!("{ctx}: axes"))?;
    DavenportAxes::new(axes.rows::<3>()?, intrinsic).map_err(|e| value_error(ctx, e))
}

fn wrap<T: Elem>(b: Batch<T>) -> PyRotation {
    PyRotation { data: T::wrap(b) }
}

/// Rotations from `(..., 3)` parameter vectors by `kernel` (MRP, Gibbs).
fn from_vectors<T: Elem>(
    py: Python<'_>,
    a: &Floats<'_, T>,
    what: &str,
    kernel: impl Fn(&[[T; 3]], Dest<'_, [T; 4]>) -> Result<(), quatkit::Error> + Send + Sync,
) -> PyResult<PyRotation> {
    let shape = a.lead(&[3], what)?;
    let v = a.rows::<3>()?;
    Ok(wrap(quats(py, what, &shape, |o| kernel(v, o))?))
}

/// Three angles per rotation, `(..., 3)`, from `kernel` (radians), in degrees if asked.
fn euler_like<'py, T: Elem>(
    py: Python<'py>,
    ctx: &str,
    b: &Batch<T>,
    degrees: bool,
    kernel: impl FnOnce(Dest<'_, [T; 3]>) -> Result<(), quatkit::Error> + Send,
) -> PyResult<Bound<'py, PyAny>> {
    crate::output::check_dims(b.shape(), &[3])?;
    let mut angles = crate::output::compute(py, ctx, b.shape(), kernel)?;
    if degrees {
        angles.as_mut_slice().iter_mut().for_each(|e| *e = e.map(|c| c.to_degrees()));
    }
    let dims = b.shape().iter().chain(&[3]).copied().collect();
    Ok(crate::output::to_numpy::<T, [T; 3]>(py, angles, dims)?.into_any())
}

#[pymethods]
impl PyRotation {
    /// from_euler(seq, angles, degrees=False) -> Rotation
    ///
    /// Rotations from Euler angles about the coordinate axes of ``seq``: 1 to 3 of
    /// ``x, y, z``, all lower case for **extrinsic** (fixed axes: ``"xyz"`` is about x, then
    /// the fixed y, then the fixed z, ``q = q_z(γ) q_y(β) q_x(α)``) or all upper case for
    /// **intrinsic** (moving axes: ``"XYZ"`` is ``q = q_X(α) q_Y(β) q_Z(γ)``), as in scipy;
    /// ``"ABC"(a, b, c)`` equals ``"cba"(c, b, a)``. All 12 three-axis sequences (6
    /// Tait–Bryan, 6 proper) and any 1- or 2-axis one.
    ///
    /// ``angles``: for a sequence of ``k ≥ 2`` axes an array ``(..., k)``; for one axis a
    /// number (one rotation) or an array whose every element is an angle (the rotations have
    /// its shape). Radians, or degrees with ``degrees=True``.
    /// ``ValueError`` for a bad sequence, a wrong last dimension or NaN/infinity.
    #[staticmethod]
    #[pyo3(signature = (seq, angles, degrees = false))]
    fn from_euler(
        py: Python<'_>,
        #[pyo3(from_py_with = param::seq)] seq: String,
        angles: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = param::degrees)] degrees: bool,
    ) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_euler";
        let s = parse_seq(&seq, CTX)?;
        const WHAT: &str = "Rotation.from_euler: angles";
        dispatch_floats!(any_floats(angles, None, WHAT)?, a => {
            let shape = angle_shape(a.shape(), s.len(), || format!("{WHAT} for the {}-axis sequence {seq:?}", s.len()))?;
            check_finite(a.values()?, s.len(), &shape, WHAT)?;
            let rad = radians(a.values()?, degrees, CTX)?;
            Ok(wrap(quats(py, CTX, &shape, |o| batch::from_euler(s, &rad, o))?))
        })
    }

    /// as_euler(seq, degrees=False, *, suppress_warnings=False) -> ndarray
    ///
    /// Euler angles ``(..., 3)`` for the three-axis sequence ``seq`` (see ``from_euler``),
    /// by the direct quaternion method of Bernardes & Viollet (2022): every angle is an
    /// ``atan2`` of exact-to-rounding arguments (no matrix, no ``asin``, no threshold), so
    /// ``from_euler(seq, r.as_euler(seq))`` gives ``r`` back to about 1e-16 rad arbitrarily
    /// close to gimbal lock.
    ///
    /// Ranges: the first and third angles in ``(−π, π]``; the middle one in ``[0, π]`` for
    /// proper sequences (``"zxz"``…) and ``[−π/2, π/2]`` for Tait–Bryan ones (``"xyz"``…).
    ///
    /// Gimbal lock (middle angle 0 or π for proper, ±π/2 for Tait–Bryan sequences) is declared
    /// only where it is **exact**; there only the sum or difference of the outer angles is
    /// defined, the **third angle is set to 0** and the whole turn about the locked axis goes
    /// in the first. A ``quatkit.GimbalLockWarning`` (a ``UserWarning``) then says how many
    /// elements were locked, unless ``suppress_warnings=True``.
    #[pyo3(signature = (seq, degrees = false, *, suppress_warnings = false))]
    fn as_euler<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = param::seq)] seq: String,
        #[pyo3(from_py_with = param::degrees)] degrees: bool,
        #[pyo3(from_py_with = param::suppress_warnings)] suppress_warnings: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "Rotation.as_euler";
        let s = parse_seq(&seq, CTX)?;
        if s.len() != 3 {
            return Err(PyValueError::new_err(format!(
                "{CTX}: sequence {seq:?} has {} ax{}; as_euler solves for three angles (use a sequence of 3 axes)",
                s.len(),
                if s.len() == 1 { "is" } else { "es" }
            )));
        }
        fn typed<'py, T: Elem>(py: Python<'py>, b: &Batch<T>, s: EulerSequence, degrees: bool) -> PyResult<(Bound<'py, PyAny>, usize)> {
            let mut locks = 0;
            let angles = euler_like(py, CTX, b, degrees, |o| {
                locks = batch::to_euler(s, b.items(), o)?;
                Ok(())
            })?;
            Ok((angles, locks))
        }
        let (out, locks) = dispatch!(&self.data, b => typed(py, b, s, degrees))?;
        if !suppress_warnings {
            warn_locks(py, || format!("as_euler({seq:?})"), locks, self.data.len(), self.data.is_single())?;
        }
        Ok(out)
    }
    /// from_davenport(axes, order, angles, degrees=False) -> Rotation
    ///
    /// Rotations from Davenport angles: turns about arbitrary ``axes`` ``(k, 3)`` (``k`` = 1 to
    /// 3, any non-zero lengths; ``(3,)`` for one), each orthogonal to the next (to 1e-7).
    /// ``order="extrinsic"`` (``"e"``): ``q = q_{n₃}(γ) q_{n₂}(β) q_{n₁}(α)`` about the fixed
    /// axes; ``"intrinsic"`` (``"i"``): ``q = q_{n₁}(α) q_{n₂}(β) q_{n₃}(γ)`` about the moving
    /// ones, as scipy's ``from_davenport``. Euler angles are the case of coordinate axes.
    /// ``angles`` as in ``from_euler``: ``(..., k)``, or for one axis any shape.
    #[staticmethod]
    #[pyo3(signature = (axes, order, angles, degrees = false))]
    fn from_davenport(
        py: Python<'_>,
        axes: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = param::order)] order: String,
        angles: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = param::degrees)] degrees: bool,
    ) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_davenport";
        fn typed<T: Elem>(py: Python<'_>, axes: &Bound<'_, PyAny>, order: &str, a: &Floats<'_, T>, degrees: bool) -> PyResult<PyRotation> {
            let ax = floats::<T>(axes, &format!("{CTX}: axes"))?;
            let dav = davenport_axes::<T>(&ax, order, CTX)?;
            const WHAT: &str = "Rotation.from_davenport: angles";
            let shape = angle_shape(a.shape(), dav.len(), || format!("{WHAT} for {} axes", dav.len()))?;
            check_finite(a.values()?, dav.len(), &shape, WHAT)?;
            let rad = radians(a.values()?, degrees, CTX)?;
            Ok(wrap(quats(py, CTX, &shape, |o| davenport::batch::from_davenport(&dav, &rad, o))?))
        }
        let p = precision_of(&[Some(angles), Some(axes)]);
        dispatch_floats!(any_floats(angles, Some(p), "Rotation.from_davenport: angles")?, a => typed(py, axes, &order, &a, degrees))
    }

    /// as_davenport(axes, order, degrees=False, *, suppress_warnings=False) -> ndarray
    ///
    /// Davenport angles ``(..., 3)`` about three ``axes`` ``(3, 3)`` (see ``from_davenport``),
    /// by reduction to the Euler angles of the proper sequence ``n₁, n₂, n₁`` (Bernardes &
    /// Viollet 2022): the same accuracy near gimbal lock. With ``λ`` the angle from ``n₁`` to
    /// ``n₃`` about ``n₂`` and ``μ = λ`` (extrinsic) or ``−λ`` (intrinsic), the middle angle is
    /// in the interval of length π ending at ``μ`` that holds 0 (``[0, π]`` for proper Euler
    /// axes, ``[−π/2, π/2]`` for Tait–Bryan ones, as scipy), the outer ones in ``(−π, π]``.
    /// At an exact gimbal lock the third angle is 0 and a ``GimbalLockWarning`` is warned
    /// unless ``suppress_warnings=True``.
    #[pyo3(signature = (axes, order, degrees = false, *, suppress_warnings = false))]
    fn as_davenport<'py>(
        &self,
        py: Python<'py>,
        axes: &Bound<'py, PyAny>,
        #[pyo3(from_py_with = param::order)] order: String,
        #[pyo3(from_py_with = param::degrees)] degrees: bool,
        #[pyo3(from_py_with = param::suppress_warnings)] suppress_warnings: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "Rotation.as_davenport";
        fn typed<'py, T: Elem>(py: Python<'py>, b: &Batch<T>, axes: &Bound<'py, PyAny>, order: &str, degrees: bool, locks: &mut usize) -> PyResult<Bound<'py, PyAny>> {
            let ax = floats::<T>(axes, &format!("{CTX}: axes"))?;
            let dav = davenport_axes::<T>(&ax, order, CTX)?;
            if dav.len() != 3 {
                return Err(PyValueError::new_err(format!("{CTX}: needs 3 axes to solve for, got {}", dav.len())));
            }
            euler_like(py, CTX, b, degrees, |o| {
                *locks = davenport::batch::to_davenport(&dav, b.items(), o)?;
                Ok(())
            })
        }
        let mut locks = 0usize;
        let out = dispatch!(&self.data, b => typed(py, b, axes, &order, degrees, &mut locks))?;
        if !suppress_warnings {
            warn_locks(py, || "as_davenport".to_owned(), locks, self.data.len(), self.data.is_single())?;
        }
        Ok(out)
    }

    /// from_mrp(mrp) -> Rotation
    ///
    /// Rotations from modified Rodrigues parameters ``p = tan(θ/4) k̂``, ``(..., 3)``:
    /// ``q = [1 − |p|², 2p] / (1 + |p|²)``. Any length is accepted: ``p`` and its shadow set
    /// ``−p/|p|²`` are the same rotation. ``ValueError`` for NaN/infinity.
    #[staticmethod]
    fn from_mrp(py: Python<'_>, mrp: &Bound<'_, PyAny>) -> PyResult<Self> {
        const WHAT: &str = "Rotation.from_mrp: mrp";
        dispatch_floats!(any_floats(mrp, None, WHAT)?, a => from_vectors(py, &a, WHAT, |v, o| batch::from_mrp(v, o)))
    }

    /// as_mrp() -> ndarray
    ///
    /// The modified Rodrigues parameters ``p = v/(1 + s) = tan(θ/4) k̂`` of the canonical
    /// quaternion (``s ≥ 0``), ``(..., 3)``: of the two shadow sets ``p`` and ``−p/|p|²`` the
    /// one with ``|p| ≤ 1`` (``|p| = 1`` exactly at θ = π).
    fn as_mrp<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(&self.data, b => array(py, "Rotation.as_mrp", b.shape(), &[3], |o| batch::to_mrp(b.items(), o)))
    }

    /// from_gibbs(gibbs) -> Rotation
    ///
    /// Rotations from classical Rodrigues (Gibbs) vectors ``g = tan(θ/2) k̂``, ``(..., 3)``:
    /// ``q = [1, g] / √(1 + |g|²)`` (overflow-safe). ``ValueError`` for NaN/infinity.
    #[staticmethod]
    fn from_gibbs(py: Python<'_>, gibbs: &Bound<'_, PyAny>) -> PyResult<Self> {
        const WHAT: &str = "Rotation.from_gibbs: gibbs";
        dispatch_floats!(any_floats(gibbs, None, WHAT)?, a => from_vectors(py, &a, WHAT, |v, o| batch::from_gibbs(v, o)))
    }

    /// as_gibbs() -> ndarray
    ///
    /// The Gibbs (classical Rodrigues) vectors ``g = v/s = tan(θ/2) k̂``, ``(..., 3)`` (the
    /// same for ``q`` and ``−q``). A 180° rotation (``s = 0``) has none: ``ValueError``
    /// naming the first such element.
    fn as_gibbs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(&self.data, b => array(py, "Rotation.as_gibbs", b.shape(), &[3], |o| batch::to_gibbs(b.items(), o)))
    }

    /// from_two_vectors(a, b) -> Rotation
    ///
    /// The shortest arc: the smallest rotation taking the direction of ``a`` to that of ``b``
    /// (``R â = b̂``, axis along ``a × b``, angle ``∠(a, b)``); ``a`` and ``b`` are
    /// ``(..., 3)``, any non-zero length, and broadcast. ``q ∝ [|a||b| + a·b, a × b]``
    /// evaluated without cancellation (Kahan's cross product; ``|a × b|²/(|a||b| − a·b)``
    /// past 90°), accurate to rounding up to and at 180°. Exactly opposite vectors turn by π
    /// about ``â × e``, ``e`` the coordinate axis least aligned with ``a``. ``ValueError``
    /// for a zero vector or NaN/infinity, naming the element.
    #[staticmethod]
    fn from_two_vectors(py: Python<'_>, a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_two_vectors";
        fn typed<T: Elem>(py: Python<'_>, a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>) -> PyResult<PyRotation> {
            let (wa, wb) = (format!("{CTX}: a"), format!("{CTX}: b"));
            let (xa, xb) = (floats::<T>(a, &wa)?, floats::<T>(b, &wb)?);
            let (sa, sb) = (xa.lead(&[3], &wa)?, xb.lead(&[3], &wb)?);
            let (shape, ea, eb) = pair(CTX, (xa.rows::<3>()?, &sa), (xb.rows::<3>()?, &sb))?;
            Ok(wrap(quats(py, CTX, &shape, |o| batch::from_two_vectors(&ea, &eb, o))?))
        }
        match precision_of(&[Some(a), Some(b)]) {
            Precision::F64 => typed::<f64>(py, a, b),
            Precision::F32 => typed::<f32>(py, a, b),
        }
    }

    /// align_vectors(a, b, weights=None) -> (Rotation, float)
    ///
    /// Wahba's problem, in scipy's sense: the rotation ``R`` (shape ``()``) that best maps the
    /// vectors ``b`` onto ``a``, minimising ``Σ wᵢ |aᵢ − R bᵢ|²``, and
    /// ``rssd = √(Σ wᵢ |aᵢ − R bᵢ|²)``. ``a`` and ``b`` are ``(N, 3)`` (or ``(3,)`` for one
    /// pair), ``weights`` ``(N,)`` non-negative (``None``: all 1). Davenport's q-method (the
    /// top eigenvector of his 4×4 ``K``): always a proper rotation (det +1), mirrored data
    /// included, and exact for half turns. One pair (or one non-zero weight) has no unique
    /// answer: then the shortest arc from ``b`` to ``a`` (``from_two_vectors(b, a)``).
    /// ``ValueError`` when the vectors do not determine the rotation (all parallel, say),
    /// or for a bad vector or weight, naming its index.
    #[staticmethod]
    #[pyo3(signature = (a, b, weights = None))]
    fn align_vectors<'py>(
        py: Python<'py>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
        weights: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<(Self, Bound<'py, PyAny>)> {
        const CTX: &str = "Rotation.align_vectors";
        fn count_vectors<T: Elem>(x: &Floats<'_, T>, name: &str) -> PyResult<usize> {
            match x.lead(&[3], &format!("{CTX}: {name}"))?.as_slice() {
                [] => Ok(1),
                [n] => Ok(*n),
                _ => Err(PyValueError::new_err(format!(
                    "{CTX}: {name}: expected an array of shape (N, 3) or (3,), got shape {}",
                    format_shape(x.shape())
                ))),
            }
        }
        fn typed<'py, T: Elem>(py: Python<'py>, a: &Bound<'py, PyAny>, b: &Bound<'py, PyAny>, weights: Option<&Bound<'py, PyAny>>) -> PyResult<(PyRotation, Bound<'py, PyAny>)> {
            let (xa, xb) = (floats::<T>(a, &format!("{CTX}: a"))?, floats::<T>(b, &format!("{CTX}: b"))?);
            let (na, nb) = (count_vectors(&xa, "a")?, count_vectors(&xb, "b")?);
            if na != nb {
                return Err(PyValueError::new_err(format!("{CTX}: a has {na} vectors and b has {nb}; they must pair up")));
            }
            check_finite(xa.values()?, 3, &[na], &format!("{CTX}: a"))?;
            check_finite(xb.values()?, 3, &[nb], &format!("{CTX}: b"))?;
            let xw = match weights {
                Some(w) => {
                    let w = floats::<T>(w, &format!("{CTX}: weights"))?;
                    let ok = match w.shape() {
                        [] => na == 1,
                        [n] => *n == na,
                        _ => false,
                    };
                    if !ok {
                        return Err(PyValueError::new_err(format!(
                            "{CTX}: weights must have shape ({na},), one per vector pair, got shape {}",
                            format_shape(w.shape())
                        )));
                    }
                    Some(w)
                }
                None => None,
            };
            let (pa, pb) = (xa.rows::<3>()?, xb.rows::<3>()?);
            let pw: Option<&[T]> = match &xw {
                Some(w) => Some(w.values()?),
                None => None,
            };
            let (r, rssd) = run(py, na, || Rotation::align_vectors(pa, pb, pw)).map_err(|e| core_error(CTX, &[na], e))?;
            Ok((wrap(Batch::one(r.to_array())), rssd.to_py(py)?))
        }
        let weights = weights.filter(|w| !w.is_none());
        match precision_of(&[Some(a), Some(b), weights]) {
            Precision::F64 => typed::<f64>(py, a, b, weights),
            Precision::F32 => typed::<f32>(py, a, b, weights),
        }
    }

    /// mean(weights=None, axis=None) -> Rotation
    ///
    /// The chordal L2 mean (Markley, Cheng, Crassidis & Oshman 2007): the rotation ``q``
    /// maximising ``Σ wᵢ (qᵢ·q)²``, the top eigenvector of ``Σ wᵢ qᵢ qᵢᵀ``; it minimises
    /// ``Σ wᵢ ‖R(q) − R(qᵢ)‖²_F`` and does not change when any ``qᵢ`` changes sign. Returned
    /// in canonical form (``w ≥ 0``).
    ///
    /// ``axis=None`` averages all the rotations (result shape ``()``); an int or a tuple of
    /// ints averages over those axes only (the others remain). ``weights``: non-negative, of
    /// the rotations' shape (or broadcastable to it), or, with an int ``axis``, ``(n,)``
    /// along that axis. ``ValueError`` for no rotations, negative or all-zero weights, or
    /// when no single rotation is the mean (e.g. two rotations 180° apart), naming the group.
    #[pyo3(signature = (weights = None, axis = None))]
    fn mean(&self, py: Python<'_>, weights: Option<&Bound<'_, PyAny>>, axis: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        const CTX: &str = "Rotation.mean";
        dispatch!(&self.data, b => Ok(wrap(grouped_mean(py, b, weights, axis, CTX, "rotation", |q, w, o| batch::mean(q, w, o))?)))
    }
}

/// The shaping of `mean(weights=None, axis=None)` for any array class (rotations,
/// transforms): the reduced axes moved last (a copy, when they are not already), weights
/// broadcast to the elements' shape (or one per element along an int `axis`) and checked,
/// then `kernel` reduces each group of consecutive elements (`noun` names one in messages).
pub(crate) fn grouped_mean<T: Elem, const N: usize>(
    py: Python<'_>,
    b: &Batch<T, N>,
    weights: Option<&Bound<'_, PyAny>>,
    axis: Option<&Bound<'_, PyAny>>,
    ctx: &str,
    noun: &str,
    kernel: impl FnOnce(&[[T; N]], Option<&[T]>, crate::buffer::Dest<'_, [T; N]>) -> Result<(), quatkit::Error> + Send,
) -> PyResult<Batch<T, N>> {
    let shape = b.shape().to_vec();
    let shape = shape.as_slice();
    let nd = shape.len();
    let reduced = mean_axes(axis, nd, ctx)?;
    let kept: Vec<usize> = (0..nd).filter(|d| !reduced.contains(d)).collect();
    let perm: Vec<usize> = kept.iter().chain(&reduced).copied().collect();
    let out_shape: Vec<usize> = kept.iter().map(|&d| shape[d]).collect();
    let identity = perm.iter().enumerate().all(|(i, &p)| i == p);
    let int_axis = axis.is_some_and(|a| !a.is_none() && a.cast::<PyTuple>().is_err());
    let weights = weights.filter(|w| !w.is_none());
    let xw = match weights {
        Some(w) => Some(floats::<T>(w, &format!("{ctx}: weights"))?),
        None => None,
    };
    let w: Option<Cow<'_, [T]>> = match &xw {
        None => None,
        Some(x) => {
            let ws = x.shape();
            let along_axis = reduced.len() == 1 && ws.len() == 1 && nd > 1 && ws[0] == shape[reduced[0]] && int_axis;
            let wshape: Vec<usize> = if along_axis { (0..nd).map(|i| if i == reduced[0] { ws[0] } else { 1 }).collect() } else { ws.to_vec() };
            let full = broadcast_to(x.values()?, &wshape, shape).map_err(|_| {
                PyValueError::new_err(format!(
                    "{ctx}: weights must have the {noun}s' shape {} (or broadcast to it{}), got shape {}",
                    format_shape(shape),
                    if reduced.len() == 1 && nd > 1 { ", or be one weight per element along the axis" } else { "" },
                    format_shape(ws)
                ))
            })?;
            let total = crate::errors::count(ctx, shape)?;
            let full: Cow<'_, [T]> = if full.len() == total {
                full
            } else {
                let mut v = vec_with_capacity(ctx, total)?;
                v.resize(total, full[0]);
                Cow::Owned(v)
            };
            // name a bad weight by its index among the elements, before any transposition (a
            // branch-free pass first: 10⁶ weights went through the branchy search in ~1 ms)
            let bad = if quatkit::batch::all_finite_non_negative(&full) { None } else { full.iter().position(|x| !x.is_finite() || *x < T::zero()) };
            if let Some(i) = bad {
                return Err(PyValueError::new_err(format!(
                    "{ctx}: weights must be finite and non-negative, but the weight of {noun} {} is {}",
                    crate::errors::index_text(i, shape),
                    crate::errors::num(full[i].as_f64())
                )));
            }
            Some(if identity { full } else { Cow::Owned(permuted(&full, shape, &perm, ctx)?) })
        }
    };
    let q: Cow<'_, [[T; N]]> = if identity { Cow::Borrowed(b.items()) } else { Cow::Owned(permuted(b.items(), shape, &perm, ctx)?) };
    let groups = crate::errors::count(ctx, &out_shape)?;
    if groups == 0 {
        return Batch::new(Vec::new(), &out_shape);
    }
    crate::output::batch(py, ctx, &out_shape, |o| kernel(&q, w.as_deref(), o))
}
