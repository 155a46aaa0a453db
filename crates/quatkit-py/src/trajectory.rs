//! Trajectories: the keyframe interpolators `quatkit.Slerp`, `quatkit.Squad` and
//! `quatkit.RotationSpline` (subclasses of `quatkit.Interpolator`), and the functions
//! `angular_velocity` and `integrate_angular_velocity`. Every formula is in
//! `quatkit::trajectory`; this file validates, shapes and hands slices to it.

use crate::rotation::PyRotation;
use crate::store::*;
use crate::with_t;
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyString, PyTuple};
use quatkit::trajectory::{self as tr, Boundary, Frame, Interpolator, Order};
use num_traits::Zero;
use pyo3::PyClassInitializer;
use quatkit::{Quaternion, Real, Rotation};

type Dyn<T> = Box<dyn Interpolator<T> + Send + Sync>;

/// A core interpolator of either precision.
enum Interp {
    F64(Dyn<f64>),
    F32(Dyn<f32>),
}

/// The precisions an interpolator is built in.
trait IElem: Elem {
    fn wrap(b: Dyn<Self>) -> Interp;
    fn get(i: &Interp) -> Option<&Dyn<Self>>;
}

impl IElem for f64 {
    fn wrap(b: Dyn<f64>) -> Interp {
        Interp::F64(b)
    }
    fn get(i: &Interp) -> Option<&Dyn<f64>> {
        match i {
            Interp::F64(b) => Some(b),
            Interp::F32(_) => None,
        }
    }
}

impl IElem for f32 {
    fn wrap(b: Dyn<f32>) -> Interp {
        Interp::F32(b)
    }
    fn get(i: &Interp) -> Option<&Dyn<f32>> {
        match i {
            Interp::F32(b) => Some(b),
            Interp::F64(_) => None,
        }
    }
}

fn rot<T: Elem>(q: [T; 4]) -> Rotation<T> {
    Rotation::from_quaternion_unchecked(Quaternion::from_array(q))
}

/// The store of a `Rotation` of shape `(n,)`.
fn rotations_of<'a>(obj: &'a Bound<'_, PyAny>, ctx: &str) -> PyResult<&'a QStore> {
    let r = obj
        .cast::<PyRotation>()
        .map_err(|_| PyTypeError::new_err(format!("{ctx}: rotations must be a Rotation of shape (n,), got {}", type_name(obj))))?;
    let s = &r.get().s;
    if s.shape().len() != 1 {
        return Err(PyValueError::new_err(format!(
            "{ctx}: rotations must be a Rotation of shape (n,), got shape {}",
            fmt_shape(s.shape())
        )));
    }
    Ok(s)
}

/// Times `(n,)` in precision `dt` (lists and integers adopt it).
fn times_of<'py>(obj: &Bound<'py, PyAny>, dt: Option<Dt>, ctx: &str) -> PyResult<FArr<'py>> {
    let a = float_array(obj, dt, &format!("{ctx}: times"))?;
    if a.shape().len() != 1 {
        return Err(PyValueError::new_err(format!(
            "{ctx}: times must be a 1-d array, got shape {}",
            fmt_shape(a.shape())
        )));
    }
    Ok(a)
}

/// A vector `[3]` in precision `T`.
fn vec3_arg<T: Elem>(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<[T; 3]> {
    let a = float_array(obj, Some(T::DT), what)?;
    if a.shape() != [3] {
        return Err(PyValueError::new_err(format!("{what}: expected 3 numbers (shape (3,)), got shape {}", fmt_shape(a.shape()))));
    }
    let d = T::farr(&a).unwrap();
    check_finite(d, 3, &[], what)?;
    Ok([d[0], d[1], d[2]])
}

/// A spline end condition: `"natural"`, an angular velocity `[3]`, or a pair
/// `("angular_velocity", w)` / `("angular_acceleration", a)`.
fn boundary_arg<T: Elem>(obj: Option<&Bound<'_, PyAny>>, which: &str) -> PyResult<Boundary<T>> {
    let what = format!("RotationSpline: {which}");
    let Some(obj) = obj else { return Ok(Boundary::Natural) };
    if obj.is_none() {
        return Ok(Boundary::Natural);
    }
    if let Ok(s) = obj.cast::<PyString>() {
        let s = s.to_str()?;
        return match s {
            "natural" => Ok(Boundary::Natural),
            other => Err(PyValueError::new_err(format!(
                "{what}: expected \"natural\", an angular velocity [3], or (\"angular_velocity\" | \"angular_acceleration\", [3]), got {other:?}"
            ))),
        };
    }
    if let Ok(t) = obj.cast::<PyTuple>() {
        if t.len() == 2 {
            if let Ok(kind) = t.get_item(0)?.cast::<PyString>() {
                let v = t.get_item(1)?;
                return match kind.to_str()? {
                    "angular_velocity" | "velocity" => Ok(Boundary::AngularVelocity(vec3_arg::<T>(&v, &what)?)),
                    "angular_acceleration" | "acceleration" => Ok(Boundary::AngularAcceleration(vec3_arg::<T>(&v, &what)?)),
                    other => Err(PyValueError::new_err(format!(
                        "{what}: the kind must be \"angular_velocity\" or \"angular_acceleration\", got {other:?}"
                    ))),
                };
            }
        }
    }
    Ok(Boundary::AngularVelocity(vec3_arg::<T>(obj, &what)?))
}

/// Base class of the keyframe interpolators.
///
/// ``interp(t, order=0)``: at the times ``t`` (a number or an array of any shape ``S``),
/// ``order=0`` gives the rotations (a ``Rotation`` of shape ``S``), ``order=1`` the angular
/// velocity ω (rad/s) and ``order=2`` the angular acceleration dω/dt (rad/s²), arrays
/// ``S + (3,)``, in the **world frame**: ``q̇ = ½ [0, ω] q`` (the body-frame rate is
/// ``r.apply(ω, inverse=True)``).
///
/// * Keys are reproduced exactly at ``t = tᵢ``.
/// * Consecutive keys are put on the same side of the quaternion sphere (shortest path):
///   a key given as ``-q`` makes the same curve; ``.rotations`` are the keys with those signs.
/// * At a knot, rates are those of the segment that starts there (of the last segment at
///   ``tₙ``); the limit from the left is the value at ``numpy.nextafter(tᵢ, -inf)``.
/// * ``ValueError`` for a time outside ``[t₀, tₙ]`` (no extrapolation) or not finite,
///   naming the time and its index.
///
/// float32 keys give a float32 interpolator; ``t`` adopts its precision (a float ndarray of
/// the other precision is a ``TypeError``).
#[pyclass(name = "Interpolator", module = "quatkit", subclass, frozen)]
pub struct PyInterpolator {
    inner: Interp,
    kind: &'static str,
}

impl PyInterpolator {
    fn dt(&self) -> Dt {
        match self.inner {
            Interp::F64(_) => Dt::F64,
            Interp::F32(_) => Dt::F32,
        }
    }
}

/// Builds the core interpolator from Python `times` and `rotations`.
fn build(
    times: &Bound<'_, PyAny>,
    rotations: &Bound<'_, PyAny>,
    kind: &'static str,
    spline_ends: Option<(Option<&Bound<'_, PyAny>>, Option<&Bound<'_, PyAny>>)>,
) -> PyResult<PyInterpolator> {
    let s = rotations_of(rotations, kind)?;
    let tarr = times_of(times, Some(s.dt()), kind)?;
    let inner = with_t!(s.dt(), T => {
        let ts = T::farr(&tarr).unwrap();
        let keys: Vec<Rotation<T>> = T::view(s).unwrap().data.iter().map(|&q| rot(q)).collect();
        let shape = [ts.len()];
        let b: Dyn<T> = match kind {
            "Slerp" => Box::new(tr::Slerp::new(ts, &keys).map_err(|e| err(kind, &shape, e))?),
            "Squad" => Box::new(tr::Squad::new(ts, &keys).map_err(|e| err(kind, &shape, e))?),
            _ => {
                let (a, b) = spline_ends.unwrap_or((None, None));
                let (start, end) = (boundary_arg::<T>(a, "start")?, boundary_arg::<T>(b, "end")?);
                Box::new(tr::RotationSpline::new(ts, &keys, start, end).map_err(|e| err(kind, &shape, e))?)
            }
        };
        T::wrap(b)
    });
    Ok(PyInterpolator { inner, kind })
}

fn call_impl<'py, T: IElem>(
    me: &PyInterpolator,
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
    order: Order,
) -> PyResult<Bound<'py, PyAny>> {
    let ctx = me.kind;
    let ip = T::get(&me.inner).unwrap();
    let one;
    let arr;
    let (ts, shape): (&[T], Vec<usize>) = match real_scalar(t) {
        Some(x) => {
            one = [T::from_f64(x)];
            (&one, vec![])
        }
        None => {
            arr = float_array(t, Some(T::DT), &format!("{ctx}: t"))?;
            (T::farr(&arr).unwrap(), arr.shape().to_vec())
        }
    };
    if order == Order::Rotation {
        let s = out_q::<T>(py, &shape, ctx, |o| ip.rotations_into(ts, o))?;
        Ok(Bound::new(py, PyRotation { s })?.into_any())
    } else {
        Ok(out_array::<T, [T; 3]>(py, &shape, &[3], ctx, |o| ip.derivatives_into(ts, order, o))?.into_any())
    }
}

#[pymethods]
impl PyInterpolator {
    /// interp(t, order=0) -> Rotation | ndarray
    ///
    /// ``order=0``: the rotations at ``t`` (shape of ``t``); ``order=1``: the angular velocity
    /// (rad/s, world frame), ``order=2``: the angular acceleration (rad/s², world frame),
    /// arrays ``t.shape + (3,)``.
    #[pyo3(signature = (t, order = 0))]
    fn __call__<'py>(&self, py: Python<'py>, t: &Bound<'py, PyAny>, order: i64) -> PyResult<Bound<'py, PyAny>> {
        let order = Order::try_from(order).map_err(|e| err(self.kind, &[], e))?;
        with_t!(self.dt(), T => call_impl::<T>(self, py, t, order))
    }

    /// The key times ``t₀ < … < tₙ`` (a new array, the interpolator's precision).
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        with_t!(self.dt(), T => PyArray1::from_slice(py, T::get(&self.inner).unwrap().times()).into_any())
    }

    /// The keys as a ``Rotation`` of shape ``(n,)``, with the signs chosen for the shortest
    /// path (``qᵢ·qᵢ₊₁ ≥ 0``, the first as given).
    #[getter]
    fn rotations(&self, py: Python<'_>) -> PyResult<PyRotation> {
        with_t!(self.dt(), T => {
            let keys = T::get(&self.inner).unwrap().keys();
            let s = out_q::<T>(py, &[keys.len()], self.kind, |o| {
                for (o, k) in o.iter_mut().zip(keys) {
                    *o = k.to_array();
                }
                Ok(())
            })?;
            Ok(PyRotation { s })
        })
    }

    /// The precision, ``numpy.float64`` or ``numpy.float32`` (that of the keys).
    #[getter]
    fn dtype<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dtype_obj(py, self.dt())
    }

    /// The number of keys.
    fn __len__(&self) -> usize {
        with_t!(self.dt(), T => T::get(&self.inner).unwrap().times().len())
    }

    fn __repr__(&self) -> String {
        with_t!(self.dt(), T => {
            let ts = T::get(&self.inner).unwrap().times();
            format!(
                "quatkit.{}({} keys, t in [{}, {}], dtype={})",
                self.kind,
                ts.len(),
                ts[0],
                ts[ts.len() - 1],
                self.dt().name()
            )
        })
    }
}

/// Slerp(times, rotations)
///
/// Piecewise Slerp through the keys ``rotations[i]`` (a ``Rotation`` of shape ``(n,)``) at
/// ``times[i]`` (strictly increasing, n ≥ 2): ``q(t) = Exp((t − tᵢ) Δᵢ/hᵢ) qᵢ`` with
/// ``Δᵢ = Log(qᵢ₊₁ qᵢ*)``, a **constant** angular velocity ``Δᵢ/hᵢ`` (world frame) on each
/// segment and zero angular acceleration; C⁰ (the rate jumps at the knots). Called as
/// ``interp(t, order=0)``: see ``quatkit.Interpolator``. ``ValueError`` for unsorted or
/// repeated times, fewer than two keys or a count mismatch.
#[pyclass(name = "Slerp", module = "quatkit", extends = PyInterpolator, frozen)]
pub struct PySlerp;

#[pymethods]
impl PySlerp {
    #[new]
    fn new(times: &Bound<'_, PyAny>, rotations: &Bound<'_, PyAny>) -> PyResult<PyClassInitializer<Self>> {
        Ok(PyClassInitializer::from(build(times, rotations, "Slerp", None)?).add_subclass(PySlerp))
    }
}

/// Squad(times, rotations)
///
/// Shoemake's spherical quadrangle interpolation through the keys, with tangents adapted
/// to uneven key times: C¹ (continuous angular velocity), the angular acceleration jumps at
/// the knots. Arguments, calls and errors as ``quatkit.Slerp``.
#[pyclass(name = "Squad", module = "quatkit", extends = PyInterpolator, frozen)]
pub struct PySquad;

#[pymethods]
impl PySquad {
    #[new]
    fn new(times: &Bound<'_, PyAny>, rotations: &Bound<'_, PyAny>) -> PyResult<PyClassInitializer<Self>> {
        Ok(PyClassInitializer::from(build(times, rotations, "Squad", None)?).add_subclass(PySquad))
    }
}

/// RotationSpline(times, rotations, *, start="natural", end="natural")
///
/// A C² curve through the keys: on each segment ``q(t) = Exp(θᵢ(t − tᵢ)) qᵢ`` with a cubic
/// ``θᵢ`` in the rotation vector; the angular velocity and the angular acceleration are
/// continuous at every knot (the knot rates solve a block-tridiagonal system by Newton's
/// method). Derivatives are analytic: ``ω = J_l(θ) θ̇``, ``ω̇ = J_l(θ) θ̈ + (d/dt J_l) θ̇``.
///
/// End conditions ``start`` (at ``t₀``) and ``end`` (at ``tₙ``), world frame:
///
/// * ``"natural"`` (default): zero angular acceleration there;
/// * an array ``[3]``: the angular velocity there (rad/s), a "clamped" end; the same as
///   ``("angular_velocity", w)``;
/// * ``("angular_acceleration", a)``: the angular acceleration there (rad/s²).
///
/// With two keys and natural ends it is Slerp. Like ``scipy.spatial.transform.RotationSpline``
/// in construction (cubics in the rotation vector), but scipy's end conditions differ, so
/// the curves differ in general (the keys agree). ``ValueError`` as ``quatkit.Slerp``, and if
/// the knot equations do not converge (extreme data only).
#[pyclass(name = "RotationSpline", module = "quatkit", extends = PyInterpolator, frozen)]
pub struct PyRotationSpline;

#[pymethods]
impl PyRotationSpline {
    #[new]
    #[pyo3(signature = (times, rotations, *, start = None, end = None))]
    fn new(
        times: &Bound<'_, PyAny>,
        rotations: &Bound<'_, PyAny>,
        start: Option<&Bound<'_, PyAny>>,
        end: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(PyClassInitializer::from(build(times, rotations, "RotationSpline", Some((start, end)))?).add_subclass(PyRotationSpline))
    }
}

fn frame_arg(frame: &str, ctx: &str) -> PyResult<Frame> {
    frame.parse::<Frame>().map_err(|e| err(ctx, &[], e))
}

/// angular_velocity(rotations, times, frame="world") -> ndarray
///
/// The angular velocity (rad/s) of sampled rotations ``rotations[k]`` (a ``Rotation`` of
/// shape ``(n,)``, n ≥ 2) at ``times[k]`` (strictly increasing), an array ``(n, 3)``:
/// second-order finite differences of the logarithm map (central inside, one-sided
/// three-point at the ends; exact for a constant rate; uneven steps allowed). ``frame``:
/// ``"world"`` (``q̇ = ½ ω q``) or ``"body"`` (``q̇ = ½ q ω``). Neighbouring samples must be
/// less than π apart; the sign of each quaternion does not matter.
#[pyfunction]
#[pyo3(signature = (rotations, times, frame = "world"))]
pub fn angular_velocity<'py>(
    py: Python<'py>,
    rotations: &Bound<'py, PyAny>,
    times: &Bound<'py, PyAny>,
    frame: &str,
) -> PyResult<Bound<'py, PyAny>> {
    const CTX: &str = "angular_velocity";
    let s = rotations_of(rotations, CTX)?;
    let frame = frame_arg(frame, CTX)?;
    let tarr = times_of(times, Some(s.dt()), CTX)?;
    with_t!(s.dt(), T => {
        let ts = T::farr(&tarr).unwrap();
        let keys: Vec<Rotation<T>> = T::view(s).unwrap().data.iter().map(|&q| rot(q)).collect();
        let n = keys.len();
        Ok(out_array::<T, [T; 3]>(py, &[n], &[3], CTX, |o| tr::angular_velocity(ts, &keys, frame, o))?.into_any())
    })
}

/// An error from the Python callable (returned unchanged) or from the core.
enum CbErr {
    Core(quatkit::Error),
    Py(PyErr),
}

impl From<quatkit::Error> for CbErr {
    fn from(e: quatkit::Error) -> Self {
        CbErr::Core(e)
    }
}

/// The value of `omega(t)` as `[3]`.
fn omega_value<T: Elem>(r: &Bound<'_, PyAny>, t: f64) -> PyResult<[T; 3]> {
    const CTX: &str = "integrate_angular_velocity";
    let is_array = r.cast::<numpy::PyUntypedArray>().is_ok();
    if !is_array {
        if let Ok(a) = r.extract::<[f64; 3]>() {
            return Ok(a.map(T::from_f64));
        }
    }
    let a = float_array(r, None, &format!("{CTX}: omega({t})"))?;
    if a.shape() != [3] {
        return Err(PyValueError::new_err(format!(
            "{CTX}: omega({t}) must return 3 numbers (shape (3,)), got shape {}",
            fmt_shape(a.shape())
        )));
    }
    Ok(match &a {
        FArr::F64(x) => {
            let d = x.as_slice()?;
            [d[0], d[1], d[2]].map(T::from_f64)
        }
        FArr::F32(x) => {
            let d = x.as_slice()?;
            [d[0], d[1], d[2]].map(|v| T::from_f64(v as f64))
        }
    })
}

/// integrate_angular_velocity(omega, times, initial=None, frame="world", *, max_step=None) -> Rotation
///
/// Integrates ``q̇ = ½ [0, ω] q`` (``frame="world"``) or ``q̇ = ½ q [0, ω]``
/// (``frame="body"``) from ``q(t₀) = initial`` (identity if ``None``), returning the
/// rotations at ``times`` (strictly increasing), a ``Rotation`` of shape ``(len(times),)``.
///
/// * ``omega`` an array ``(len(times), 3)`` (rad/s): samples held constant on each step,
///   ``[t_k, t_{k+1})``, integrated exactly, ``q_{k+1} = Exp(ω_k Δt_k) q_k`` (world) or
///   ``q_k Exp(ω_k Δt_k)`` (body); the last sample is not used. Error: rounding only.
/// * ``omega`` a callable ``omega(t) -> [3]``: the 4th-order Magnus integrator (two Gauss
///   points per step, error ``O(h⁴)``), one step per interval of ``times`` or steps of at
///   most ``max_step``. Exceptions raised by ``omega`` propagate unchanged.
///
/// The precision is that of ``initial`` if given, else of ``times`` (float64 for lists).
#[pyfunction]
#[pyo3(signature = (omega, times, initial = None, frame = "world", *, max_step = None))]
pub fn integrate_angular_velocity(
    py: Python<'_>,
    omega: &Bound<'_, PyAny>,
    times: &Bound<'_, PyAny>,
    initial: Option<&Bound<'_, PyAny>>,
    frame: &str,
    max_step: Option<f64>,
) -> PyResult<PyRotation> {
    const CTX: &str = "integrate_angular_velocity";
    let frame = frame_arg(frame, CTX)?;
    let init: Option<&QStore> = match initial {
        Some(o) if !o.is_none() => {
            let r = o.cast::<PyRotation>().map_err(|_| {
                PyTypeError::new_err(format!("{CTX}: initial must be a single Rotation or None, got {}", type_name(o)))
            })?;
            let s = &r.get().s;
            if !s.is_single() {
                return Err(PyValueError::new_err(format!(
                    "{CTX}: initial must be a single Rotation (shape ()), got shape {}",
                    fmt_shape(s.shape())
                )));
            }
            Some(s)
        }
        _ => None,
    };
    let tarr = times_of(times, init.map(|s| s.dt()), CTX)?;
    let dt = tarr.dt();
    with_t!(dt, T => {
        let ts = T::farr(&tarr).unwrap();
        let n = ts.len();
        let q0: Rotation<T> = match init {
            Some(s) => rot(T::view(s).unwrap().data[0]),
            None => Rotation::identity(),
        };
        if omega.is_callable() {
            let step = match max_step {
                Some(m) => Some(T::from_f64(m)),
                None => None,
            };
            let mut out = vec![[T::zero(); 4]; n];
            let res = tr::try_integrate_angular_velocity_fn(
                |t: T| -> Result<[T; 3], CbErr> {
                    let tf = t.as_f64();
                    let r = omega.call1((tf,)).map_err(CbErr::Py)?;
                    omega_value::<T>(&r, tf).map_err(CbErr::Py)
                },
                ts,
                q0,
                frame,
                step,
                &mut out,
            );
            match res {
                Ok(()) => {}
                Err(CbErr::Py(e)) => return Err(e),
                Err(CbErr::Core(e)) => return Err(err(CTX, &[n], e)),
            }
            let flat: Vec<T> = out.iter().flatten().copied().collect();
            let arr: Bound<'_, PyArrayDyn<T>> = PyArray1::from_vec(py, flat).reshape(vec![n, 4])?;
            Ok(PyRotation { s: T::wrap_batch(Batch::adopt(py, arr)?) })
        } else {
            if max_step.is_some() {
                return Err(PyValueError::new_err(format!(
                    "{CTX}: max_step applies to a callable omega only (samples are integrated exactly)"
                )));
            }
            let warr = float_array(omega, Some(dt), &format!("{CTX}: omega"))?;
            if warr.shape().len() != 2 || warr.shape()[1] != 3 {
                return Err(PyValueError::new_err(format!(
                    "{CTX}: omega must be a callable or an array of shape (len(times), 3) = ({n}, 3), got shape {}",
                    fmt_shape(warr.shape())
                )));
            }
            let w: &[[T; 3]] = packed(T::farr(&warr).unwrap());
            let s = out_q::<T>(py, &[n], CTX, |o| tr::integrate_angular_velocity(w, ts, q0, frame, o))?;
            Ok(PyRotation { s })
        }
    })
}

/// Adds the classes and functions of this file to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyInterpolator>()?;
    m.add_class::<PySlerp>()?;
    m.add_class::<PySquad>()?;
    m.add_class::<PyRotationSpline>()?;
    m.add_function(wrap_pyfunction!(angular_velocity, m)?)?;
    m.add_function(wrap_pyfunction!(integrate_angular_velocity, m)?)?;
    Ok(())
}
