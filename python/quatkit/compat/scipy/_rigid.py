"""``RigidTransform`` with scipy's API over ``quatkit.RigidTransform`` (see the package docstring).

The object holds one native ``quatkit.RigidTransform`` in ``_t`` (immutable, Rust-owned,
``[w, x, y, z, t_x, t_y, t_z]``); scipy's mutation (``tf[i] = ...``) replaces it. Every number
comes from the native object: this module checks arguments the way scipy does (its messages),
reorders dual quaternions between scipy's scalar-last and quatkit's scalar-first layout, and
shapes results. scipy's conventions kept here, beyond the layout:

* ``from_matrix`` (and ``RigidTransform(matrix)``) projects the rotation block onto the
  nearest rotation, as scipy does; ``normalize=False`` takes it as it is when it is a rotation
  to the core's tolerance and projects it otherwise, and ``copy=False`` with it keeps the
  caller's array, as scipy does, so later writes to it show (:class:`_SharedMatrix`);
* ``from_dual_quat`` reads a real part of exactly zero as the identity (scipy's
  normalisation), the core normalises the rest;
* ``as_dual_quat`` returns the sign scipy's matrix → quaternion step gives (the real part's
  largest component positive; ``q`` and ``-q`` are the same transform).
"""

from __future__ import annotations

import operator

import numpy as np

from ... import _core
from ._rotation import Rotation, _broadcastable, _check_determinants, _element_key, _floats, _is_scipy, _mean_axis, _shape_arg
from ._rotation import _native as _native_rotation
from ._rotation import _wrap as _wrap_rotation

_Native = _core.RigidTransform
_from_array = _core._rigid_transform_from_array
_new = object.__new__

#: scipy's dual quaternion ``[x, y, z, w, dx, dy, dz, dw]`` → quatkit's ``[w, x, y, z, dw, dx, dy, dz]``
_DQ_TO_NATIVE = [3, 0, 1, 2, 7, 4, 5, 6]
#: and back
_DQ_FROM_NATIVE = [1, 2, 3, 0, 5, 6, 7, 4]
_LAST_ROW = np.array([0.0, 0.0, 0.0, 1.0])


def _wrap(native, cls=None) -> RigidTransform:
    t = _new(cls or RigidTransform)
    t._t = native
    return t


def _restore(native) -> RigidTransform:
    """Unpickling (the native object pickles itself)."""
    return _wrap(native)


def _native(obj, what: str = "other"):
    """The native transform of a compat ``RigidTransform``, a scipy one or a native one."""
    if isinstance(obj, RigidTransform):
        return obj._t
    if isinstance(obj, _Native):
        return obj
    if _is_scipy(obj, "RigidTransform"):
        return _from_matrix(obj.as_matrix(), normalize=False)
    raise TypeError(f"{what} must be a `RigidTransform` instance, got {type(obj).__name__}")


def _is_transform(obj) -> bool:
    return isinstance(obj, RigidTransform) or _is_scipy(obj, "RigidTransform")


def _check_rotation(rotation) -> None:
    if not (isinstance(rotation, Rotation) or _is_scipy(rotation, "Rotation")):
        raise TypeError(f"Expected `rotation` to be a `Rotation` instance, got {type(rotation)}.")


def _rows(x, k: int, name: str):
    """``x`` as a float array ``(..., k)``, or scipy's ``ValueError`` naming ``name``."""
    a = _floats(x)
    if a.ndim == 0 or a.shape[-1] != k:
        raise ValueError(f"Expected `{name}` to have shape (..., {k}), got {a.shape}.")
    return a


def _from_matrix(matrix, normalize: bool):
    """The native transforms of homogeneous matrices, with scipy's checks and messages."""
    m = _floats(matrix)
    if m.ndim < 2 or m.shape[-2:] != (4, 4):
        raise ValueError(f"Expected `matrix` to have shape (..., 4, 4), got {m.shape}.")
    if m.size:
        ok = (m[..., 3, :] == _LAST_ROW).all(axis=-1)  # validation: scipy's exact last row
        if not ok.all():
            idx = () if ok.ndim == 0 else tuple(int(i[0]) for i in np.nonzero(~ok))
            raise ValueError(f"Expected last row of transformation matrix {idx} to be exactly [0, 0, 0, 1], got {m[idx + (3, ...)]}")
        if normalize:
            _check_determinants(m[..., :3, :3])
    if not normalize:  # the caller vouches for a rotation block: taken as it is if it is one
        try:
            return _Native.from_matrix(m)
        except ValueError:
            pass  # not one after all: projected, as below
    # as scipy: the rotation block's nearest rotation (exact for rotation matrices)
    return _Native.from_matrix(m, orthogonalize=True)


def _after_rotation(r, other):
    """``Rotation * other`` for a compat or scipy ``RigidTransform`` (the rotation after the
    transform), else ``NotImplemented``; ``r`` is the native rotation."""
    if not _is_transform(other):
        return NotImplemented
    t = _native(other)
    try:
        return _wrap(r * t)
    except ValueError:
        if not _broadcastable(r.shape, t.shape):
            raise ValueError(f"Cannot broadcast {r.shape} rotations in first to {t.shape} transforms in second object.") from None
        raise


def _scipy_dual_sign(dq):
    """Dual quaternions ``(..., 8)`` with the sign scipy's matrix → quaternion step gives the
    real part (its largest component positive); negation is exact."""
    if dq.size == 0:
        return dq
    real = dq[..., :4]
    big = np.take_along_axis(real, np.argmax(np.abs(real), axis=-1)[..., None], axis=-1)
    return np.where(big < 0, -dq, dq) if np.any(big < 0) else dq


class RigidTransform:
    """Rigid transforms ``p' = R p + t`` in 3 dimensions, with the API of
    ``scipy.spatial.transform.RigidTransform``.

    ``a * b`` is "``b`` first, then ``a``"; dual quaternions are scalar **last** unless
    ``scalar_first=True``; objects are mutable (``tf[i] = other``); errors are scipy's. Every
    value is computed by quatkit's Rust core (``quatkit.RigidTransform``, held in ``_t``);
    ``tf.native`` gives it.
    """

    __slots__ = ("_t",)

    def __new__(cls, matrix=None, normalize: bool = True, copy: bool = True):
        if cls is RigidTransform and not copy and not normalize and isinstance(matrix, np.ndarray):
            return _new(_SharedMatrix)  # scipy keeps a reference to the caller's array
        return _new(cls)

    def __init__(self, matrix, normalize: bool = True, copy: bool = True):
        self._t = _from_matrix(matrix, normalize)

    # --- the native object -------------------------------------------------------------
    @property
    def native(self):
        """The quatkit ``RigidTransform`` (immutable) with the same transforms."""
        return self._t

    @classmethod
    def from_native(cls, t) -> RigidTransform:
        """Wraps a quatkit ``RigidTransform`` (no copy)."""
        if not isinstance(t, _Native):
            raise TypeError(f"expected a quatkit.RigidTransform, got {type(t).__name__}")
        return _wrap(t)

    @property
    def _matrix(self) -> np.ndarray:
        """scipy's private matrix array (a copy; read-only use)."""
        return self.as_matrix()

    # --- constructors ------------------------------------------------------------------
    @staticmethod
    def from_matrix(matrix) -> RigidTransform:
        return _wrap(_from_matrix(matrix, normalize=True))

    @staticmethod
    def from_rotation(rotation) -> RigidTransform:
        _check_rotation(rotation)
        return _wrap(_Native.from_rotation(_native_rotation(rotation)))

    @staticmethod
    def from_translation(translation) -> RigidTransform:
        return _wrap(_Native.from_translation(_rows(translation, 3, "translation")))

    @staticmethod
    def from_components(translation, rotation) -> RigidTransform:
        _check_rotation(rotation)
        r = _native_rotation(rotation)
        t = _rows(translation, 3, "translation")
        if t.dtype != r.dtype:
            t = t.astype(r.dtype)  # scipy: the rotation's precision
        return _wrap(_Native.from_components(t, r))

    @staticmethod
    def from_exp_coords(exp_coords) -> RigidTransform:
        try:  # the core takes lists and float arrays as they are (one list of 6 floats: its fast path)
            return _wrap(_Native.from_exp_coords(exp_coords))
        except (ValueError, TypeError):  # scipy's message for a wrong shape, its promotion otherwise
            return _wrap(_Native.from_exp_coords(_rows(exp_coords, 6, "exp_coords")))

    @staticmethod
    def from_dual_quat(dual_quat, *, scalar_first: bool = False) -> RigidTransform:
        d = _rows(dual_quat, 8, "dual_quat")
        d = d[..., _DQ_TO_NATIVE] if not scalar_first else d.copy()
        zero = ~d[..., :4].any(axis=-1)
        if zero.any():  # scipy's normalisation: a zero real part stands for the identity
            d[zero, 0] = 1.0
        return _wrap(_Native.from_dual_quat(d))

    @staticmethod
    def identity(num: int | None = None, *, shape=None) -> RigidTransform:
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` and `shape` can be specified.")
        if shape is not None:
            shp = _shape_arg(shape)
        elif num is not None:
            shp = (operator.index(num),)
        else:
            shp = ()
        return _wrap(_Native.identity(shp))

    @staticmethod
    def concatenate(transforms) -> RigidTransform:
        if _is_transform(transforms):
            return _wrap(_native(transforms))
        items = list(transforms)
        if not all(_is_transform(t) for t in items):
            raise TypeError("input must contain RigidTransform objects only")
        return _wrap(_Native.concatenate([_native(t) for t in items]))

    # --- representations ---------------------------------------------------------------
    def as_matrix(self) -> np.ndarray:
        return self._t.as_matrix()

    def as_components(self) -> tuple[np.ndarray, Rotation]:
        t = self._t
        return t.translation, _wrap_rotation(t.rotation)

    def as_exp_coords(self) -> np.ndarray:
        return self._t.as_exp_coords()

    def as_dual_quat(self, *, scalar_first: bool = False) -> np.ndarray:
        dq = _scipy_dual_sign(self._t.as_dual_quat())
        return dq if scalar_first else dq[..., _DQ_FROM_NATIVE]

    @property
    def rotation(self) -> Rotation:
        return _wrap_rotation(self._t.rotation)

    @property
    def translation(self) -> np.ndarray:
        return self._t.translation

    # --- operations --------------------------------------------------------------------
    def apply(self, vector, inverse: bool = False) -> np.ndarray:
        t = self._t
        try:
            return t.apply(vector, inverse)
        except (ValueError, TypeError):
            v = np.asarray(vector)
            if v.ndim == 0 or v.shape[-1] != 3:
                raise ValueError(f"Expected vector to have shape (..., 3), got {v.shape}.") from None
            if not _broadcastable(t.shape, v.shape[:-1]):
                raise ValueError(f"operands could not be broadcast together with shapes {t.shape} {v.shape[:-1]}") from None
            if v.dtype != t.dtype and v.dtype.kind in "fiub":  # scipy: the transform's precision
                return t.apply(v.astype(t.dtype), inverse)
            raise

    def __mul__(self, other):
        if type(other) is RigidTransform:  # the hot path: one attribute load, one native product
            try:
                r = _new(RigidTransform)
                r._t = self._t * other._t
                return r
            except ValueError:
                o = other._t
        elif _is_transform(other):
            o = _native(other)
        elif isinstance(other, Rotation) or _is_scipy(other, "Rotation"):
            o = _native_rotation(other)  # the rotation first, as (R, 0)
        else:
            return NotImplemented
        try:
            return _wrap(self._t * o)
        except ValueError:
            if not _broadcastable(self._t.shape, o.shape):
                raise ValueError(
                    f"Cannot broadcast {self._t.shape} transforms in first to {o.shape} transforms in second object."
                ) from None
            raise

    def __rmul__(self, other):
        if isinstance(other, Rotation) or _is_scipy(other, "Rotation"):
            return _after_rotation(_native_rotation(other), self)
        if _is_scipy(other, "RigidTransform"):
            return _wrap(_native(other) * self._t)
        return NotImplemented

    def __pow__(self, n, modulus=None) -> RigidTransform:
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if isinstance(n, np.ndarray) or hasattr(n, "__array_namespace__"):
            a = np.asarray(n)
            if a.shape == (1,):
                a = a[0]
            elif a.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
            n = float(a)
        return _wrap(self._t ** n)

    def inv(self) -> RigidTransform:
        r = _new(RigidTransform)
        r._t = self._t.inv()
        return r

    def mean(self, weights=None, axis=None) -> RigidTransform:
        t = self._t
        shape = t.shape
        if t.size == 0:
            raise ValueError("Mean of an empty rotation set is undefined.")
        axis = _mean_axis(axis, shape, "transform")
        if weights is not None:
            w = _floats(weights)
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
            if w.shape != shape:
                raise ValueError(f"Expected `weights` to match transform shape, got shape {w.shape} for {shape} transformations.")
            weights = w.reshape(1) if t.single else w
        if axis == ():
            return _wrap(t)
        return _wrap((t.reshape(1) if t.single else t).mean(weights=weights, axis=axis))

    # --- container behaviour -----------------------------------------------------------
    @property
    def single(self) -> bool:
        return self._t.single

    @property
    def shape(self) -> tuple[int, ...]:
        return self._t.shape

    def __len__(self) -> int:
        t = self._t
        if t.single:
            raise TypeError("Single transform has no len")
        return len(t)

    def __iter__(self):
        t = self._t
        if t.single:
            raise TypeError("Single transform is not iterable.")
        for i in range(len(t)):
            yield _wrap(t[i])

    def __getitem__(self, indexer) -> RigidTransform:
        t = self._t
        if t.single:
            raise TypeError("Single transform is not subscriptable.")
        if isinstance(indexer, (list, tuple)) and not any(isinstance(i, (slice, type(Ellipsis))) or i is None for i in indexer):
            indexer = np.asarray(indexer)
            if indexer.size == 0:
                indexer = indexer.astype(np.intp)
        if isinstance(indexer, np.ndarray) and indexer.dtype.kind in "iu" and t.shape[0] == 0:
            raise IndexError("cannot take from an empty array")
        return _wrap(t[indexer])

    def __setitem__(self, indexer, value) -> None:
        t = self._t
        if t.single:
            raise TypeError("Single transform is not subscriptable.")
        if not _is_transform(value):
            raise TypeError("value must be a RigidTransform object")
        a = np.asarray(t).copy()  # [w, x, y, z, t_x, t_y, t_z] rows
        v = _native(value)
        a[_element_key(indexer)] = np.asarray(v if v.dtype == t.dtype else v.astype(t.dtype))
        self._t = _from_array(a)  # the same elements, rearranged: taken bit for bit

    def __reduce__(self):
        return (_restore, (self._t,))

    def __copy__(self) -> RigidTransform:
        return _wrap(self._t)

    def __deepcopy__(self, memo) -> RigidTransform:
        return _wrap(self._t)

    def __repr__(self) -> str:
        m = repr(self.as_matrix()).splitlines()
        m[1:] = [" " * 27 + line for line in m[1:]]
        return "RigidTransform.from_matrix(" + "\n".join(m) + ")"


class _SharedMatrix(RigidTransform):
    """``RigidTransform(matrix, normalize=False, copy=False)``: scipy keeps a reference to the
    caller's array, so that later writes to it show. This object does the same: it holds the
    array and builds the native transforms from it at each use (``as_matrix`` returns a copy
    of it as it is, as scipy's does); ``tf[i] = other`` writes into it, as scipy's does."""

    __slots__ = ("_m",)

    def __init__(self, matrix, normalize: bool = False, copy: bool = False):
        _from_matrix(matrix, normalize=False)  # scipy's shape and last-row checks, now
        self._m = matrix

    @property
    def _t(self):
        return _from_matrix(self._m, normalize=False)

    @_t.setter
    def _t(self, native) -> None:
        self._m[...] = native.as_matrix()

    def as_matrix(self) -> np.ndarray:
        return self._m.copy()
