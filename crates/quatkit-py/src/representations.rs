//! The representations and estimators of issue 4 on `quatkit.Rotation`: Euler angles,
//! modified Rodrigues parameters, Gibbs vectors, the shortest arc between two vectors,
//! Wahba's problem (`align_vectors`) and the chordal mean. A second `#[pymethods]` block of
//! `PyRotation` (pyo3's `multiple-pymethods`); every formula is in `quatkit`, these methods
//! only validate, shape and hand slices to `quatkit::batch`.

use crate::rotation::PyRotation;
use crate::store::*;
use crate::with_t;
use numpy::PyArrayDyn;
use pyo3::exceptions::{PyTypeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use quatkit::batch;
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

fn radians<T: Elem>(d: &[T], degrees: bool) -> Cow<'_, [T]> {
    if degrees {
        Cow::Owned(d.iter().map(|x| x.to_radians()).collect())
    } else {
        Cow::Borrowed(d)
    }
}

fn parse_seq(seq: &str, ctx: &str) -> PyResult<EulerSequence> {
    EulerSequence::parse(seq).map_err(|e| err(ctx, &[], e))
}

/// The precision of the first argument that is a float64/float32 ndarray (lists and
/// integer arrays adopt it); `None` if there is none.
fn pick_dt(objs: &[Option<&Bound<'_, PyAny>>]) -> Option<Dt> {
    objs.iter().flatten().find_map(|o| {
        if o.cast::<PyArrayDyn<f64>>().is_ok() {
            Some(Dt::F64)
        } else if o.cast::<PyArrayDyn<f32>>().is_ok() {
            Some(Dt::F32)
        } else {
            None
        }
    })
}

/// The elements of `data` (C order, `shape`) with the axes `perm` in that order.
fn permuted<E: Copy>(data: &[E], shape: &[usize], perm: &[usize]) -> Vec<E> {
    let nd = shape.len();
    let mut src_stride = vec![1usize; nd];
    for d in (0..nd.saturating_sub(1)).rev() {
        src_stride[d] = src_stride[d + 1] * shape[d + 1];
    }
    let out_shape: Vec<usize> = perm.iter().map(|&p| shape[p]).collect();
    let stride: Vec<usize> = perm.iter().map(|&p| src_stride[p]).collect();
    gather_strided(data, &out_shape, &stride)
}

/// The reduced axes of `mean(axis=...)`, normalised to `0..ndim`, sorted, no repeats.
fn mean_axes(axis: Option<&Bound<'_, PyAny>>, ndim: usize, ctx: &str) -> PyResult<Vec<usize>> {
    let Some(axis) = axis.filter(|a| !a.is_none()) else {
        return Ok((0..ndim).collect());
    };
    let list: Vec<i64> = if let Ok(t) = axis.cast::<PyTuple>() {
        t.extract().map_err(|_| PyTypeError::new_err(format!("{ctx}: axis must be None, an int or a tuple of ints")))?
    } else if let Ok(a) = axis.extract::<i64>() {
        vec![a] // Python and NumPy integers (anything with __index__)
    } else {
        return Err(PyTypeError::new_err(format!("{ctx}: axis must be None, an int or a tuple of ints, got {}", type_name(axis))));
    };
    let mut out = Vec::with_capacity(list.len());
    for a in list {
        let n = ndim as i64;
        if a < -n || a >= n {
            return Err(PyValueError::new_err(format!(
                "{ctx}: axis {a} is out of bounds for rotations of {ndim} dimension{}",
                if ndim == 1 { "" } else { "s" }
            )));
        }
        let a = if a < 0 { a + n } else { a } as usize;
        if out.contains(&a) {
            return Err(PyValueError::new_err(format!("{ctx}: axis {a} is repeated")));
        }
        out.push(a);
    }
    out.sort_unstable();
    Ok(out)
}

/// Davenport axes `(k, 3)` (or `(3,)` for one) and an order `"e"`/`"extrinsic"`/`"i"`/`"intrinsic"`.
fn davenport_axes<T: Elem>(axes: &FArr<'_>, order: &str, ctx: &str) -> PyResult<DavenportAxes<T>> {
    let intrinsic = match order {
        "e" | "extrinsic" => false,
        "i" | "intrinsic" => true,
        o => {
            return Err(PyValueError::new_err(format!(
                "{ctx}: order must be \"e\"/\"extrinsic\" or \"i\"/\"intrinsic\", got {o:?}"
            )))
        }
    };
    let ok = matches!(axes.shape(), [3] | [1..=3, 3]);
    if !ok {
        return Err(PyValueError::new_err(format!(
            "{ctx}: axes must have shape (3,) or (k, 3) with k = 1, 2 or 3, got shape {}",
            fmt_shape(axes.shape())
        )));
    }
    let a: &[[T; 3]] = packed(T::farr(axes).unwrap());
    DavenportAxes::new(a, intrinsic).map_err(|e| err(ctx, &[], e))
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
    /// its shape). Radians, or degrees with ``degrees=True`` (converted in the Rust core).
    /// ``ValueError`` for a bad sequence, a wrong last dimension or NaN/infinity.
    #[staticmethod]
    #[pyo3(signature = (seq, angles, degrees = false))]
    fn from_euler(py: Python<'_>, seq: &str, angles: &Bound<'_, PyAny>, degrees: bool) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_euler";
        let s = parse_seq(seq, CTX)?;
        let arr = float_array(angles, None, &format!("{CTX}: angles"))?;
        let k = s.len();
        let shape = if k == 1 {
            arr.shape().to_vec()
        } else {
            lead(arr.shape(), &[k], &format!("{CTX}: angles for the {k}-axis sequence {seq:?}"))?.to_vec()
        };
        let st = with_t!(arr.dt(), T => {
            let a = radians(T::farr(&arr).unwrap(), degrees);
            out_q::<T>(py, &shape, CTX, |o| batch::from_euler(s, &a, o))?
        });
        Ok(PyRotation { s: st })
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
    fn as_euler<'py>(&self, py: Python<'py>, seq: &str, degrees: bool, suppress_warnings: bool) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "Rotation.as_euler";
        let s = parse_seq(seq, CTX)?;
        if s.len() != 3 {
            return Err(PyValueError::new_err(format!(
                "{CTX}: sequence {seq:?} has {} ax{}; as_euler solves for three angles (use a sequence of 3 axes)",
                s.len(),
                if s.len() == 1 { "is" } else { "es" }
            )));
        }
        let mut locks = 0usize;
        let n = self.s.size();
        let out = with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            out_array::<T, [T; 3]>(py, v.shape, &[3], CTX, |o| {
                locks = batch::to_euler(s, v.data, o)?;
                if degrees {
                    o.iter_mut().for_each(|e| *e = e.map(|c| c.to_degrees()));
                }
                Ok(())
            })?.into_any()
        });
        if locks > 0 && !suppress_warnings {
            let msg = if self.s.is_single() {
                format!("as_euler({seq:?}): the rotation is exactly at gimbal lock; its third angle was set to 0 (only the sum or difference of the outer angles is defined). Pass suppress_warnings=True to silence this.")
            } else {
                format!("as_euler({seq:?}): {locks} of {n} rotations are exactly at gimbal lock; their third angle was set to 0 (only the sum or difference of the outer angles is defined). Pass suppress_warnings=True to silence this.")
            };
            let msg = std::ffi::CString::new(msg).expect("no NUL in the message");
            PyErr::warn(py, &py.get_type::<GimbalLockWarning>(), &msg, 1)?;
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
    fn from_davenport(py: Python<'_>, axes: &Bound<'_, PyAny>, order: &str, angles: &Bound<'_, PyAny>, degrees: bool) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_davenport";
        let dt = pick_dt(&[Some(angles), Some(axes)]);
        let arr = float_array(angles, dt, &format!("{CTX}: angles"))?;
        let ax = float_array(axes, Some(arr.dt()), &format!("{CTX}: axes"))?;
        let st = with_t!(arr.dt(), T => {
            let dav = davenport_axes::<T>(&ax, order, CTX)?;
            let k = dav.len();
            let shape = if k == 1 {
                arr.shape().to_vec()
            } else {
                lead(arr.shape(), &[k], &format!("{CTX}: angles for {k} axes"))?.to_vec()
            };
            let a = radians(T::farr(&arr).unwrap(), degrees);
            out_q::<T>(py, &shape, CTX, |o| davenport::batch::from_davenport(&dav, &a, o))?
        });
        Ok(PyRotation { s: st })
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
        order: &str,
        degrees: bool,
        suppress_warnings: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "Rotation.as_davenport";
        let ax = float_array(axes, Some(self.s.dt()), &format!("{CTX}: axes"))?;
        let mut locks = 0usize;
        let n = self.s.size();
        let out = with_t!(self.s.dt(), T => {
            let dav = davenport_axes::<T>(&ax, order, CTX)?;
            if dav.len() != 3 {
                return Err(PyValueError::new_err(format!("{CTX}: needs 3 axes to solve for, got {}", dav.len())));
            }
            let v = T::view(&self.s).unwrap();
            out_array::<T, [T; 3]>(py, v.shape, &[3], CTX, |o| {
                locks = davenport::batch::to_davenport(&dav, v.data, o)?;
                if degrees {
                    o.iter_mut().for_each(|e| *e = e.map(|c| c.to_degrees()));
                }
                Ok(())
            })?.into_any()
        });
        if locks > 0 && !suppress_warnings {
            let msg = if self.s.is_single() {
                "as_davenport: the rotation is exactly at gimbal lock; its third angle was set to 0 (only the sum or difference of the outer angles is defined). Pass suppress_warnings=True to silence this.".to_string()
            } else {
                format!("as_davenport: {locks} of {n} rotations are exactly at gimbal lock; their third angle was set to 0 (only the sum or difference of the outer angles is defined). Pass suppress_warnings=True to silence this.")
            };
            let msg = std::ffi::CString::new(msg).expect("no NUL in the message");
            PyErr::warn(py, &py.get_type::<GimbalLockWarning>(), &msg, 1)?;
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
        const CTX: &str = "Rotation.from_mrp";
        let arr = float_array(mrp, None, CTX)?;
        let shape = lead(arr.shape(), &[3], CTX)?.to_vec();
        let s = with_t!(arr.dt(), T => {
            let p: &[[T; 3]] = packed(T::farr(&arr).unwrap());
            out_q::<T>(py, &shape, CTX, |o| batch::from_mrp(p, o))?
        });
        Ok(PyRotation { s })
    }

    /// as_mrp() -> ndarray
    ///
    /// The modified Rodrigues parameters ``p = v/(1 + s) = tan(θ/4) k̂`` of the canonical
    /// quaternion (``s ≥ 0``), ``(..., 3)``: of the two shadow sets ``p`` and ``−p/|p|²`` the
    /// one with ``|p| ≤ 1`` (``|p| = 1`` exactly at θ = π).
    fn as_mrp<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            Ok(out_array::<T, [T; 3]>(py, v.shape, &[3], "Rotation.as_mrp", |o| batch::to_mrp(v.data, o))?.into_any())
        })
    }

    /// from_gibbs(gibbs) -> Rotation
    ///
    /// Rotations from classical Rodrigues (Gibbs) vectors ``g = tan(θ/2) k̂``, ``(..., 3)``:
    /// ``q = [1, g] / √(1 + |g|²)`` (overflow-safe). ``ValueError`` for NaN/infinity.
    #[staticmethod]
    fn from_gibbs(py: Python<'_>, gibbs: &Bound<'_, PyAny>) -> PyResult<Self> {
        const CTX: &str = "Rotation.from_gibbs";
        let arr = float_array(gibbs, None, CTX)?;
        let shape = lead(arr.shape(), &[3], CTX)?.to_vec();
        let s = with_t!(arr.dt(), T => {
            let g: &[[T; 3]] = packed(T::farr(&arr).unwrap());
            out_q::<T>(py, &shape, CTX, |o| batch::from_gibbs(g, o))?
        });
        Ok(PyRotation { s })
    }

    /// as_gibbs() -> ndarray
    ///
    /// The Gibbs (classical Rodrigues) vectors ``g = v/s = tan(θ/2) k̂``, ``(..., 3)`` (the
    /// same for ``q`` and ``−q``). A 180° rotation (``s = 0``) has none: ``ValueError``
    /// naming the first such element.
    fn as_gibbs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        with_t!(self.s.dt(), T => {
            let v = T::view(&self.s).unwrap();
            // the core's message names its own function, to_gibbs: name ours
            let res = out_array::<T, [T; 3]>(py, v.shape, &[3], "Rotation.as_gibbs", |o| batch::to_gibbs(v.data, o));
            Ok(res.map_err(|e| PyValueError::new_err(e.value(py).to_string().replacen("to_gibbs: ", "", 1)))?.into_any())
        })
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
        let dt = pick_dt(&[Some(a), Some(b)]);
        let (xa, xb) = (float_array(a, dt, &format!("{CTX}: a"))?, float_array(b, dt, &format!("{CTX}: b"))?);
        let sa = lead(xa.shape(), &[3], &format!("{CTX}: a"))?.to_vec();
        let sb = lead(xb.shape(), &[3], &format!("{CTX}: b"))?.to_vec();
        let shape = broadcast(&[&sa, &sb], CTX)?;
        let s = with_t!(xa.dt(), T => {
            let (pa, pb): (&[[T; 3]], &[[T; 3]]) = (packed(T::farr(&xa).unwrap()), packed(T::farr(&xb).unwrap()));
            let (ea, eb) = (expand(pa, &sa, &shape), expand(pb, &sb, &shape));
            out_q::<T>(py, &shape, CTX, |o| batch::from_two_vectors(&ea, &eb, o))?
        });
        Ok(PyRotation { s })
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
    /// ``ValueError`` when the vectors do not determine the rotation (all parallel, say).
    #[staticmethod]
    #[pyo3(signature = (a, b, weights = None))]
    fn align_vectors<'py>(
        py: Python<'py>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
        weights: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<(Self, Bound<'py, PyAny>)> {
        const CTX: &str = "Rotation.align_vectors";
        let weights = weights.filter(|w| !w.is_none());
        let dt = pick_dt(&[Some(a), Some(b), weights]);
        let (xa, xb) = (float_array(a, dt, &format!("{CTX}: a"))?, float_array(b, dt, &format!("{CTX}: b"))?);
        let dt = xa.dt();
        let vecs = |x: &FArr<'_>, name: &str| -> PyResult<usize> {
            let l = lead(x.shape(), &[3], &format!("{CTX}: {name}"))?;
            match l {
                [] => Ok(1),
                [n] => Ok(*n),
                _ => Err(PyValueError::new_err(format!(
                    "{CTX}: {name}: expected an array of shape (N, 3) or (3,), got shape {}",
                    fmt_shape(x.shape())
                ))),
            }
        };
        let (na, nb) = (vecs(&xa, "a")?, vecs(&xb, "b")?);
        if na != nb {
            return Err(PyValueError::new_err(format!("{CTX}: a has {na} vectors and b has {nb}; they must pair up")));
        }
        let xw = match weights {
            Some(w) => {
                let w = float_array(w, Some(dt), &format!("{CTX}: weights"))?;
                let ok = match w.shape() {
                    [] => na == 1,
                    [n] => *n == na,
                    _ => false,
                };
                if !ok {
                    return Err(PyValueError::new_err(format!(
                        "{CTX}: weights must have shape ({na},), one per vector pair, got shape {}",
                        fmt_shape(w.shape())
                    )));
                }
                Some(w)
            }
            None => None,
        };
        with_t!(dt, T => {
            let (pa, pb): (&[[T; 3]], &[[T; 3]]) = (packed(T::farr(&xa).unwrap()), packed(T::farr(&xb).unwrap()));
            let pw: Option<&[T]> = xw.as_ref().map(|w| T::farr(w).unwrap());
            let (r, rssd) = run(py, na, || Rotation::align_vectors(pa, pb, pw)).map_err(|e| err(CTX, &[], e))?;
            Ok((PyRotation { s: T::wrap_one(r.to_array()) }, rssd.to_py(py)?))
        })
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
        let shape = self.s.shape().to_vec();
        let nd = shape.len();
        let reduced = mean_axes(axis, nd, CTX)?;
        let kept: Vec<usize> = (0..nd).filter(|d| !reduced.contains(d)).collect();
        let perm: Vec<usize> = kept.iter().chain(&reduced).copied().collect();
        let out_shape: Vec<usize> = kept.iter().map(|&d| shape[d]).collect();
        let identity = perm.iter().enumerate().all(|(i, &p)| i == p);
        let dt = self.s.dt();
        let xw = match weights.filter(|w| !w.is_none()) {
            Some(w) => Some(float_array(w, Some(dt), &format!("{CTX}: weights"))?),
            None => None,
        };
        let s = with_t!(dt, T => {
            let v = T::view(&self.s).unwrap();
            let w: Option<Cow<'_, [T]>> = match &xw {
                None => None,
                Some(x) => {
                    let d = T::farr(x).unwrap();
                    let ws = x.shape();
                    let along_axis = reduced.len() == 1 && ws.len() == 1 && nd > 1 && ws[0] == shape[reduced[0]]
                        && axis.is_some_and(|a| !a.is_none() && a.cast::<PyTuple>().is_err());
                    let wshape: Vec<usize> = if along_axis {
                        (0..nd).map(|i| if i == reduced[0] { ws[0] } else { 1 }).collect()
                    } else {
                        ws.to_vec()
                    };
                    let fits = broadcast(&[&wshape, &shape], CTX).is_ok_and(|b| b == shape);
                    if !fits {
                        return Err(PyValueError::new_err(format!(
                            "{CTX}: weights must have the rotations' shape {} (or broadcast to it{}), got shape {}",
                            fmt_shape(&shape),
                            if reduced.len() == 1 && nd > 1 { ", or be one weight per element along the axis" } else { "" },
                            fmt_shape(ws)
                        )));
                    }
                    let full = expand(d, &wshape, &shape);
                    let total: usize = shape.iter().product();
                    let full: Cow<'_, [T]> = if full.len() == total { full } else { Cow::Owned(vec![full[0]; total]) };
                    Some(if identity { full } else { Cow::Owned(permuted(&full, &shape, &perm)) })
                }
            };
            let q: Cow<'_, [[T; 4]]> = if identity { Cow::Borrowed(v.data) } else { Cow::Owned(permuted(v.data, &shape, &perm)) };
            let groups: usize = out_shape.iter().product();
            if groups == 0 {
                out_q::<T>(py, &out_shape, CTX, |_| Ok(()))?
            } else {
                out_q::<T>(py, &out_shape, CTX, |o| batch::mean(&q, w.as_deref(), o))?
            }
        });
        Ok(PyRotation { s })
    }
}
