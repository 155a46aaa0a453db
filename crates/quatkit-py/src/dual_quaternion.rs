//! `quatkit.DualQuaternion`: dual quaternions `q̂ = q_r + ε q_d` of any shape, stored as
//! `[q_r, q_d]` (8 numbers, each quaternion scalar first). The algebra, the conjugates, the
//! norm, the inverse, screws and blending are the core's (`quatkit::rigid::DualQuaternion`).
//!
//! Class invariant: every component is finite (operations whose result would overflow are a
//! `ValueError`, naming the element).

use crate::array_base::ArrayClass;
use crate::broadcast::{expand, pair, shape_of};
use crate::input::{any_floats, check_finite, floats, Floats, Reals};
use crate::output::{array, batch, bools, compute};
use crate::quaternion::PyQuaternion;
use crate::rigid_transform::{transform_data, PyRigidTransform};
use crate::storage::{Batch, DualQuats, Elem};
use crate::{array_methods, both_precisions, dispatch, dispatch_floats};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use quatkit::batch::kernel::{map1, map2, try_map1, try_map2};
use quatkit::batch::rigid;
use quatkit::rigid::{DualQuaternion, Screw};
use quatkit::Error;

/// DualQuaternion(components)
///
/// Dual quaternions ``q̂ = q_r + ε q_d`` (``ε² = 0``) of any shape, from an array
/// ``(..., 8)`` ``[q_r, q_d]``, each quaternion scalar first ``[w, x, y, z]``. A unit dual
/// quaternion (``‖q_r‖ = 1``, ``q_r·q_d = 0``) is a rigid motion: ``q_d = ½ t q_r``; ``q̂`` and
/// ``−q̂`` are the same motion. Any finite components are allowed (the algebra is a ring);
/// ``to_rigid_transform`` normalises first.
///
/// ``+``, ``−`` and ``*`` (the dual-quaternion product, and products with real numbers)
/// broadcast like NumPy; float32 stays float32, mixing precisions is a ``TypeError``.
/// Indexing, ``len``, iteration, pickling and ``copy`` work as for arrays.
#[pyclass(name = "DualQuaternion", module = "quatkit", frozen)]
pub struct PyDualQuaternion {
    pub data: DualQuats,
}

impl ArrayClass<8> for PyDualQuaternion {
    const NAME: &'static str = "DualQuaternion";
    fn data(&self) -> &DualQuats {
        &self.data
    }
    fn from_data(data: DualQuats) -> Self {
        PyDualQuaternion { data }
    }
    fn reduce<'py>(py: Python<'py>, components: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        let cls = py.get_type::<PyDualQuaternion>().into_any();
        PyTuple::new(py, [cls, PyTuple::new(py, [components])?.into_any()])
    }
}

array_methods!(PyDualQuaternion, DualQuaternionIterator, "dual quaternions", 8);

impl<T: Elem> From<Batch<T, 8>> for PyDualQuaternion {
    fn from(b: Batch<T, 8>) -> Self {
        PyDualQuaternion { data: T::wrap(b) }
    }
}

#[inline]
fn dq<T: Elem>(a: [T; 8]) -> DualQuaternion<T> {
    DualQuaternion::from_array(a)
}

/// `Ok(r)` if every component of `r` is finite, else the core's `Overflow` for `what`.
fn finite<T: Elem>(what: &'static str, r: DualQuaternion<T>) -> Result<[T; 8], Error> {
    if r.is_finite() {
        Ok(r.to_array())
    } else {
        Err(Error::Overflow { what, value: "a component beyond the largest float".into() })
    }
}

/// The data of a `DualQuaternion` argument, or a `TypeError` naming `what`.
fn dual_data<'a>(obj: &'a Bound<'_, PyAny>, what: &str) -> PyResult<&'a DualQuats> {
    obj.cast::<PyDualQuaternion>().map(|d| &d.get().data).map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err(format!("{what}: expected a DualQuaternion, got {}", crate::input::name_of(obj)))
    })
}

/// The binary operations.
#[derive(Clone, Copy)]
enum Op {
    Add,
    Sub,
    Mul,
}

fn dual_op<T: Elem>(py: Python<'_>, op: Op, x: &Batch<T, 8>, y: &Batch<T, 8>, ctx: &'static str) -> PyResult<PyDualQuaternion> {
    let (shape, a, b) = pair(ctx, (x.items(), x.shape()), (y.items(), y.shape()))?;
    Ok(PyDualQuaternion::from(batch(py, ctx, &shape, |o| {
        try_map2(("a", &a), ("b", &b), o, |p, q| {
            let (p, q) = (dq(p), dq(q));
            finite(ctx, match op {
                Op::Add => p + q,
                Op::Sub => p - q,
                Op::Mul => p * q,
            })
        })
    })?))
}

fn scale<T: Elem>(py: Python<'_>, x: &Batch<T, 8>, s: &Reals<'_, T>, ctx: &'static str) -> PyResult<PyDualQuaternion> {
    let (shape, a, k) = pair(ctx, (x.items(), x.shape()), (s.values()?, s.shape()))?;
    Ok(PyDualQuaternion::from(batch(py, ctx, &shape, |o| try_map2(("a", &a), ("s", &k), o, |p, k| finite(ctx, dq(p) * k)))?))
}

/// The product with `other` (a dual quaternion or a real operand) in either order.
fn product(py: Python<'_>, this: &DualQuats, other: &Bound<'_, PyAny>, reflected: bool) -> PyResult<Py<PyAny>> {
    const CTX: &str = "DualQuaternion *";
    if let Ok(o) = other.cast::<PyDualQuaternion>() {
        let r = if reflected {
            both_precisions!(CTX, "dual quaternions", &o.get().data, this, |x, y| dual_op(py, Op::Mul, x, y, CTX))?
        } else {
            both_precisions!(CTX, "dual quaternions", this, &o.get().data, |x, y| dual_op(py, Op::Mul, x, y, CTX))?
        };
        return Ok(Py::new(py, r)?.into_any());
    }
    fn typed<T: Elem>(py: Python<'_>, x: &Batch<T, 8>, other: &Bound<'_, PyAny>) -> PyResult<Option<PyDualQuaternion>> {
        match Reals::<T>::parse(other, "DualQuaternion *: factor")? {
            Some(s) => Ok(Some(scale(py, x, &s, CTX)?)),
            None => Ok(None),
        }
    }
    match dispatch!(this, b => typed(py, b, other))? {
        Some(r) => Ok(Py::new(py, r)?.into_any()),
        None => Ok(py.NotImplemented()),
    }
}

/// A unary map `f` over the dual quaternions (its errors, and non-finite results, reported).
fn unary<T: Elem>(py: Python<'_>, b: &Batch<T, 8>, ctx: &'static str, f: impl Fn(DualQuaternion<T>) -> Result<DualQuaternion<T>, Error> + Sync + Send) -> PyResult<PyDualQuaternion> {
    Ok(PyDualQuaternion::from(batch(py, ctx, b.shape(), |o| try_map1(("dual quaternions", b.items()), o, |p| finite(ctx, f(dq(p))?)))?))
}

/// The screw parameters as `[axis, moment, angle, pitch or displacement]` rows of 8.
fn screws<T: Elem>(py: Python<'_>, b: &Batch<T, 8>, displacement: bool, ctx: &str) -> PyResult<crate::buffer::Buffer<[T; 8]>> {
    crate::output::check_dims(b.shape(), &[3])?;
    compute(py, ctx, b.shape(), |o| {
        try_map1(("dual quaternions", b.items()), o, |p| {
            let s = dq(p).as_screw()?;
            let last = if displacement { s.displacement } else { s.pitch() };
            Ok([s.axis[0], s.axis[1], s.axis[2], s.moment[0], s.moment[1], s.moment[2], s.angle, last])
        })
    })
}

#[pymethods]
impl PyDualQuaternion {
    #[new]
    fn new(components: &Bound<'_, PyAny>) -> PyResult<Self> {
        const WHAT: &str = "DualQuaternion: components";
        if let Ok(d) = components.cast::<PyDualQuaternion>() {
            return Ok(PyDualQuaternion { data: d.get().data.clone() });
        }
        fn typed<T: Elem>(a: &Floats<'_, T>) -> PyResult<PyDualQuaternion> {
            let shape = a.lead(&[8], WHAT)?;
            check_finite(a.values()?, 8, &shape, WHAT)?;
            Ok(PyDualQuaternion::from(Batch::new(crate::array_base::vec_copy(a.rows::<8>()?, WHAT)?, &shape)?))
        }
        dispatch_floats!(any_floats(components, None, WHAT)?, a => typed(&a))
    }

    /// The components ``[q_r, q_d]``, a read-only array ``(..., 8)`` (a view, no copy).
    #[getter]
    fn components<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.data.view(py)
    }

    /// The real part ``q_r`` (a ``Quaternion``).
    #[getter]
    fn real(&self, py: Python<'_>) -> PyResult<PyQuaternion> {
        self.part(py, 0)
    }

    /// The dual part ``q_d`` (a ``Quaternion``).
    #[getter]
    fn dual(&self, py: Python<'_>) -> PyResult<PyQuaternion> {
        self.part(py, 4)
    }

    /// from_rigid_transform(transform) -> DualQuaternion
    ///
    /// The unit dual quaternions ``[q_r, ½ t q_r]`` of a ``RigidTransform``.
    #[staticmethod]
    fn from_rigid_transform(py: Python<'_>, transform: &Bound<'_, PyAny>) -> PyResult<Self> {
        const CTX: &str = "DualQuaternion.from_rigid_transform";
        let t = transform_data(transform, "DualQuaternion.from_rigid_transform: transform")?;
        Ok(dispatch!(t, b => PyDualQuaternion::from(batch(py, CTX, b.shape(), |o| rigid::as_dual_quat(b.items(), o))?)))
    }

    /// to_rigid_transform() -> RigidTransform
    ///
    /// The rigid motions, after normalising (see ``normalized``): ``R = R(q_r)``,
    /// ``t = 2 q_d q_r*``. ``ValueError`` for a zero real part.
    fn to_rigid_transform(&self, py: Python<'_>) -> PyResult<PyRigidTransform> {
        const CTX: &str = "DualQuaternion.to_rigid_transform";
        Ok(dispatch!(&self.data, b => PyRigidTransform::from(batch(py, CTX, b.shape(), |o| rigid::from_dual_quat(b.items(), o))?)))
    }

    /// The quaternion conjugate ``q̂* = q_r* + ε q_d*``.
    fn quaternion_conjugate(&self, py: Python<'_>) -> PyResult<Self> {
        dispatch!(&self.data, b => unary(py, b, "DualQuaternion.quaternion_conjugate", |d| Ok(d.quaternion_conjugate())))
    }

    /// The dual conjugate ``q_r − ε q_d``.
    fn dual_conjugate(&self, py: Python<'_>) -> PyResult<Self> {
        dispatch!(&self.data, b => unary(py, b, "DualQuaternion.dual_conjugate", |d| Ok(d.dual_conjugate())))
    }

    /// The combined (quaternion and dual) conjugate ``q_r* − ε q_d*``: for a unit dual
    /// quaternion, ``q̂ (0 + ε p) q̂⁽*ᶜ⁾`` moves the point ``p`` by the rigid motion.
    fn combined_conjugate(&self, py: Python<'_>) -> PyResult<Self> {
        dispatch!(&self.data, b => unary(py, b, "DualQuaternion.combined_conjugate", |d| Ok(d.combined_conjugate())))
    }

    /// The dual-number norm ``‖q̂‖ = ‖q_r‖ + ε (q_r·q_d)/‖q_r‖`` as an array ``(..., 2)``
    /// ``[real, dual]`` (``[1, 0]`` for a rigid motion; ``[0, 0]`` when ``q_r = 0``).
    fn norm<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dispatch!(&self.data, b => array(py, "DualQuaternion.norm", b.shape(), &[2], |o| map1(("dual quaternions", b.items()), o, |p| {
            let n = dq(p).norm();
            [n.real, n.dual]
        })))
    }

    /// The inverse ``q̂⁻¹ = q_r⁻¹ − ε q_r⁻¹ q_d q_r⁻¹`` (``q̂ q̂⁻¹ = 1``); ``ValueError`` for a
    /// zero real part.
    fn inverse(&self, py: Python<'_>) -> PyResult<Self> {
        dispatch!(&self.data, b => unary(py, b, "DualQuaternion.inverse", |d| d.inverse()))
    }

    /// The unit dual quaternions ``q̂ / ‖q̂‖`` (rigid motions); ``ValueError`` for a zero real part.
    fn normalized(&self, py: Python<'_>) -> PyResult<Self> {
        dispatch!(&self.data, b => unary(py, b, "DualQuaternion.normalized", |d| d.normalize()))
    }

    /// as_screw(*, displacement=False) -> (axis, moment, angle, pitch)
    ///
    /// The screw parameters of the rigid motions (Chasles): turn by ``angle ∈ [0, π]`` about
    /// the line with unit direction ``axis`` ``(..., 3)`` and moment ``moment = p × axis``
    /// ``(..., 3)`` (``p`` any point on it), and slide along it by ``pitch · angle``. A pure
    /// translation has ``angle = 0`` and infinite pitch: ``displacement=True`` returns the
    /// slide itself in place of the pitch (then ``from_screw(..., displacement=d)``
    /// round-trips every motion).
    #[pyo3(signature = (*, displacement = false))]
    fn as_screw<'py>(&self, py: Python<'py>, displacement: bool) -> PyResult<Bound<'py, PyTuple>> {
        const CTX: &str = "DualQuaternion.as_screw";
        fn typed<'py, T: Elem>(py: Python<'py>, b: &Batch<T, 8>, displacement: bool) -> PyResult<Bound<'py, PyTuple>> {
            let rows = screws(py, b, displacement, CTX)?;
            let rows = rows.as_slice();
            let axis = array(py, CTX, b.shape(), &[3], |o| map1(("screws", rows), o, |r| [r[0], r[1], r[2]]))?;
            let moment = array(py, CTX, b.shape(), &[3], |o| map1(("screws", rows), o, |r| [r[3], r[4], r[5]]))?;
            let angle = crate::output::reals(py, CTX, b.shape(), |o| map1(("screws", rows), o, |r| r[6]))?;
            let last = crate::output::reals(py, CTX, b.shape(), |o| map1(("screws", rows), o, |r| r[7]))?;
            PyTuple::new(py, [axis, moment, angle, last])
        }
        dispatch!(&self.data, b => typed(py, b, displacement))
    }

    /// from_screw(axis, moment, angle, pitch=None, *, displacement=None) -> DualQuaternion
    ///
    /// The unit dual quaternions ``cos(θ̂/2) + sin(θ̂/2) l̂`` of screws: unit ``axis``
    /// ``(..., 3)`` (normalised), ``moment`` ``(..., 3)`` (its part along the axis is
    /// dropped), ``angle`` (radians) and either ``pitch`` (slide per radian) or
    /// ``displacement`` (the slide). All broadcast; the precision is ``axis``'s.
    #[staticmethod]
    #[pyo3(signature = (axis, moment, angle, pitch = None, *, displacement = None))]
    fn from_screw(
        py: Python<'_>,
        axis: &Bound<'_, PyAny>,
        moment: &Bound<'_, PyAny>,
        angle: &Bound<'_, PyAny>,
        pitch: Option<&Bound<'_, PyAny>>,
        displacement: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        const CTX: &str = "DualQuaternion.from_screw";
        let (last, by_pitch) = match (pitch.filter(|p| !p.is_none()), displacement.filter(|d| !d.is_none())) {
            (Some(p), None) => (p, true),
            (None, Some(d)) => (d, false),
            _ => return Err(PyValueError::new_err(format!("{CTX}: give exactly one of pitch and displacement"))),
        };
        fn typed<T: Elem>(py: Python<'_>, axis: &Floats<'_, T>, moment: &Bound<'_, PyAny>, angle: &Bound<'_, PyAny>, last: &Bound<'_, PyAny>, by_pitch: bool) -> PyResult<PyDualQuaternion> {
            let what_axis = format!("{CTX}: axis");
            let what_moment = format!("{CTX}: moment");
            let ashape = axis.lead(&[3], &what_axis)?;
            check_finite(axis.values()?, 3, &ashape, &what_axis)?;
            let m = floats::<T>(moment, &what_moment)?;
            let mshape = m.lead(&[3], &what_moment)?;
            check_finite(m.values()?, 3, &mshape, &what_moment)?;
            let ang = crate::rotation::reals_arg::<T>(angle, "DualQuaternion.from_screw: angle")?;
            let l = crate::rotation::reals_arg::<T>(last, if by_pitch { "DualQuaternion.from_screw: pitch" } else { "DualQuaternion.from_screw: displacement" })?;
            let shape = shape_of(CTX, &[&ashape, &mshape, ang.shape(), l.shape()])?;
            let ax = expand(CTX, (axis.rows::<3>()?, &ashape), &shape)?;
            let mo = expand(CTX, (m.rows::<3>()?, &mshape), &shape)?;
            let an = expand(CTX, (ang.values()?, ang.shape()), &shape)?;
            let la = expand(CTX, (l.values()?, l.shape()), &shape)?;
            let n = crate::errors::count(CTX, &shape)?;
            let rows: Vec<([T; 3], [T; 3], T, T)> = {
                let mut v = crate::errors::vec_with_capacity(CTX, n)?;
                v.extend((0..n).map(|i| (ax[i], mo[i], an[i], la[i])));
                v
            };
            Ok(PyDualQuaternion::from(batch(py, CTX, &shape, |o| {
                try_map1(("screws", &rows), o, |(axis, moment, angle, last)| {
                    let displacement = if by_pitch { last * angle } else { last };
                    Ok(DualQuaternion::from_screw(Screw { axis, moment, angle, displacement })?.to_array())
                })
            })?))
        }
        let what = format!("{CTX}: axis");
        dispatch_floats!(any_floats(axis, None, &what)?, a => typed(py, &a, moment, angle, last, by_pitch))
    }

    /// blend(dual_quats, weights=None) -> DualQuaternion
    ///
    /// Dual-quaternion linear blending (DLB; Kavan, Collins, Žára and O'Sullivan, "Skinning
    /// with dual quaternions", Proc. ACM SIGGRAPH Symposium on Interactive 3D Graphics and
    /// Games, 2007, pp. 39–46): ``b̂ = Σ wᵢ sᵢ q̂ᵢ / ‖Σ wᵢ sᵢ q̂ᵢ‖`` over the **last axis**,
    /// with signs ``sᵢ = ±1`` that put every ``q̂ᵢ`` on the hemisphere of the first. For
    /// skinning: bones ``(k,)`` and per-vertex weights ``(n, k)`` broadcast to ``(n, k)`` and
    /// give one unit dual quaternion per vertex, ``(n,)``. ``weights=None`` weighs alike.
    #[staticmethod]
    #[pyo3(signature = (dual_quats, weights = None))]
    fn blend(py: Python<'_>, dual_quats: &Bound<'_, PyAny>, weights: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        const CTX: &str = "DualQuaternion.blend";
        let d = dual_data(dual_quats, "DualQuaternion.blend: dual_quats")?;
        fn typed<T: Elem>(py: Python<'_>, b: &Batch<T, 8>, weights: Option<&Bound<'_, PyAny>>) -> PyResult<PyDualQuaternion> {
            let w = match weights.filter(|w| !w.is_none()) {
                Some(w) => Some(floats::<T>(w, "DualQuaternion.blend: weights")?),
                None => None,
            };
            let wshape = w.as_ref().map(|w| w.shape().to_vec());
            let shape = match &wshape {
                Some(ws) => shape_of(CTX, &[b.shape(), ws])?,
                None => b.shape().to_vec(),
            };
            let Some((&k, out_shape)) = shape.split_last() else {
                return Err(PyValueError::new_err(format!("{CTX}: need an axis to blend over (got a single dual quaternion)")));
            };
            if k == 0 {
                return Err(PyValueError::new_err(format!("{CTX}: need at least one dual quaternion to blend")));
            }
            let items = expand(CTX, (b.items(), b.shape()), &shape)?;
            let wv = match (&w, &wshape) {
                (Some(w), Some(ws)) => {
                    check_finite(w.values()?, 1, ws, "DualQuaternion.blend: weights")?;
                    Some(expand(CTX, (w.values()?, ws), &shape)?)
                }
                _ => None,
            };
            Ok(PyDualQuaternion::from(batch(py, CTX, out_shape, |o| rigid::blend(&items, wv.as_deref(), o))?))
        }
        dispatch!(d, b => typed(py, b, weights))
    }

    fn __add__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        const CTX: &str = "DualQuaternion +";
        let Ok(o) = other.cast::<PyDualQuaternion>() else { return Ok(py.NotImplemented()) };
        let r = both_precisions!(CTX, "dual quaternions", &self.data, &o.get().data, |x, y| dual_op(py, Op::Add, x, y, CTX))?;
        Ok(Py::new(py, r)?.into_any())
    }

    fn __sub__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        const CTX: &str = "DualQuaternion -";
        let Ok(o) = other.cast::<PyDualQuaternion>() else { return Ok(py.NotImplemented()) };
        let r = both_precisions!(CTX, "dual quaternions", &self.data, &o.get().data, |x, y| dual_op(py, Op::Sub, x, y, CTX))?;
        Ok(Py::new(py, r)?.into_any())
    }

    fn __neg__(&self, py: Python<'_>) -> PyResult<Self> {
        dispatch!(&self.data, b => unary(py, b, "DualQuaternion -", |d| Ok(-d)))
    }

    /// ``a * b``: the dual-quaternion product ``(a_r b_r) + ε (a_r b_d + a_d b_r)``; for unit
    /// dual quaternions the composition "``b`` first, then ``a``". A real factor scales.
    fn __mul__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        product(py, &self.data, other, false)
    }

    fn __rmul__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        product(py, &self.data, other, true)
    }

    /// approx_equal(other, atol=1e-8, rtol=0.0) -> bool or ndarray
    ///
    /// ``True`` where the two are the same rigid motion to within the tolerances: every
    /// component of ``[q_r, q_d]`` within ``atol + rtol |b|`` of ``other``'s ``b`` (NumPy's
    /// ``isclose`` rule), or every one within that of ``−b`` — ``q̂`` and ``−q̂`` (both parts
    /// negated) are one motion, as ``q`` and ``−q`` are one rotation (``Rotation.approx_equal``,
    /// ``RigidTransform.approx_equal``). Negating one part alone is a different motion.
    /// Broadcast. For tolerances as an angle and a distance, compare
    /// ``to_rigid_transform()`` with ``RigidTransform.approx_equal``.
    #[pyo3(signature = (other, atol = 1e-8, rtol = 0.0))]
    fn approx_equal<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>, atol: f64, rtol: f64) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "DualQuaternion.approx_equal";
        let o = dual_data(other, "DualQuaternion.approx_equal: other")?;
        for (name, v) in [("atol", atol), ("rtol", rtol)] {
            if !v.is_finite() || v < 0.0 {
                return Err(PyValueError::new_err(format!("{CTX}: {name} must be a finite non-negative number, got {}", crate::errors::num(v))));
            }
        }
        fn typed<'py, T: Elem>(py: Python<'py>, x: &Batch<T, 8>, y: &Batch<T, 8>, atol: f64, rtol: f64) -> PyResult<Bound<'py, PyAny>> {
            let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
            let (atol, rtol) = (T::lit(atol), T::lit(rtol));
            bools(py, CTX, &shape, |o| map2(("a", &a), ("other", &b), o, |p, q| dq(p).approx_eq(dq(q), atol, rtol)))
        }
        both_precisions!(CTX, "dual quaternions", &self.data, o, |x, y| typed(py, x, y, atol, rtol))
    }

    /// Exact componentwise equality (broadcast; ``q̂`` and ``−q̂`` differ here, as for ``Quaternion``).
    fn __eq__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.equal(py, other, true)
    }

    fn __ne__<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.equal(py, other, false)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!("DualQuaternion({})", self.data.view(py)?.repr()?))
    }
}

impl PyDualQuaternion {
    /// The quaternion at offset `k` (0: real part, 4: dual part) of every element.
    fn part(&self, py: Python<'_>, k: usize) -> PyResult<PyQuaternion> {
        const CTX: &str = "DualQuaternion part";
        Ok(PyQuaternion {
            data: dispatch!(&self.data, b => crate::storage::Data::from(batch(py, CTX, b.shape(), |o| map1(("dual quaternions", b.items()), o, |p| [p[k], p[k + 1], p[k + 2], p[k + 3]]))?)),
        })
    }

    fn equal<'py>(&self, py: Python<'py>, other: &Bound<'py, PyAny>, eq: bool) -> PyResult<Bound<'py, PyAny>> {
        const CTX: &str = "DualQuaternion ==";
        let Ok(o) = other.cast::<PyDualQuaternion>() else {
            return Ok(py.NotImplemented().into_bound(py));
        };
        fn typed<'py, T: Elem>(py: Python<'py>, x: &Batch<T, 8>, y: &Batch<T, 8>, eq: bool) -> PyResult<Bound<'py, PyAny>> {
            let (shape, a, b) = pair(CTX, (x.items(), x.shape()), (y.items(), y.shape()))?;
            bools(py, CTX, &shape, |o| map2(("a", &a), ("b", &b), o, |p, q| (p == q) == eq))
        }
        both_precisions!(CTX, "dual quaternions", &self.data, &o.get().data, |x, y| typed(py, x, y, eq))
    }
}

/// Adds `DualQuaternion` and its iterator to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyDualQuaternion>()?;
    m.add_class::<DualQuaternionIterator>()?;
    Ok(())
}
