"""``Rotation`` with scipy's API over ``quatkit.Rotation`` (see the package docstring).

The object holds one native ``quatkit.Rotation`` in ``_r`` (immutable, Rust-owned); scipy's
mutation (``r[i] = ...``) replaces it. Every number comes from the native object: this
module checks arguments the way scipy does (its messages), reorders quaternion components
through the native ``scalar_first`` flag and shapes results.
"""

from __future__ import annotations

import itertools
import operator
import warnings

import numpy as np

from ... import _core

_Native = _core.Rotation
_from_unit = _core._rotation_from_unit

_SEQ_AXES = frozenset("xyzXYZ")


def _is_scipy(obj, name: str) -> bool:
    """``obj`` is scipy's own ``name`` (checked without importing scipy)."""
    t = type(obj)
    return t.__name__ == name and t.__module__.startswith("scipy.spatial.transform")


def _native(obj, what: str = "other"):
    """The native rotation of a compat ``Rotation``, a scipy ``Rotation`` or a native one."""
    if isinstance(obj, Rotation):
        return obj._r
    if isinstance(obj, _Native):
        return obj
    if _is_scipy(obj, "Rotation"):
        return _Native.from_quat(obj.as_quat(), scalar_first=False)
    raise TypeError(f"{what} must be a `Rotation` instance, got {type(obj).__name__}")


_new = object.__new__


def _wrap(native, cls=None) -> Rotation:
    r = _new(cls or Rotation)
    r._r = native
    return r


def _restore(native) -> Rotation:
    """Unpickling (the native object pickles itself)."""
    return _wrap(native)


def _floats(x):
    """``x`` as a float array (integers become float64, float32 stays), as scipy promotes."""
    a = np.asarray(x)
    if a.dtype.kind != "f" or a.dtype.itemsize < 4:
        a = a.astype(np.float64)
    return a


def _shape_arg(shape) -> tuple[int, ...]:
    if isinstance(shape, (int, np.integer)) and not isinstance(shape, bool):
        return (int(shape),)
    if isinstance(shape, tuple) and all(isinstance(s, (int, np.integer)) and not isinstance(s, bool) for s in shape):
        return tuple(int(s) for s in shape)
    raise ValueError("`shape` must be an int or a tuple of ints.")


def _check_seq(seq) -> None:
    if not isinstance(seq, str) or not 1 <= len(seq) <= 3:
        raise ValueError(f"Expected axis specification to be a non-empty string of up to 3 characters, got {seq}")
    if not (set(seq) <= set("xyz") or set(seq) <= set("XYZ")):
        raise ValueError(f"Expected axes from `seq` to be from ['x', 'y', 'z'] or ['X', 'Y', 'Z'], got {seq}")
    if any(seq[i] == seq[i + 1] for i in range(len(seq) - 1)):
        raise ValueError(f"Expected consecutive axes to be different, got {seq}")


#: The 24 valid three-axis sequences (``as_euler`` checks others with scipy's messages).
_EULER3 = frozenset(
    "".join(p).upper() if upper else "".join(p)
    for p in itertools.product("xyz", repeat=3)
    if p[0] != p[1] and p[1] != p[2]
    for upper in (False, True)
)


def _check_euler3(seq) -> None:
    if not isinstance(seq, str) or len(seq) != 3:
        raise ValueError(f"Expected 3 axes, got {seq}.")
    if not (set(seq) <= set("xyz") or set(seq) <= set("XYZ")):
        raise ValueError(f"Expected axes from `seq` to be from ['x', 'y', 'z'] or ['X', 'Y', 'Z'], got {seq}")
    raise ValueError(f"Expected consecutive axes to be different, got {seq}")


def _scipy_gimbal_warning() -> None:
    warnings.warn(
        "Gimbal lock detected. Setting third angle to zero since it is not possible to uniquely determine all angles.",
        UserWarning,
        stacklevel=3,
    )


def _angles_with_lock_warning(call, suppress_warnings: bool):
    """Runs a native ``as_euler``/``as_davenport``; its ``GimbalLockWarning`` (exact locks)
    becomes scipy's ``UserWarning`` text."""
    if suppress_warnings:
        return call(True)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", _core.GimbalLockWarning)
        out = call(False)
    for w in caught:
        if issubclass(w.category, _core.GimbalLockWarning):
            _scipy_gimbal_warning()
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    return out


class Rotation:
    """Rotations in 3 dimensions, with the API of ``scipy.spatial.transform.Rotation``.

    Quaternions are scalar **last** here (``[x, y, z, w]``) unless ``scalar_first=True``,
    objects are mutable (``r[i] = other``), and errors and warnings are scipy's. Every value
    is computed by quatkit's Rust core (``quatkit.Rotation``, held in ``_r``); ``r.native``
    gives it.
    """

    __slots__ = ("_r",)

    def __init__(self, quat, normalize: bool = True, copy: bool = True, scalar_first: bool = False):
        self._r = _from_quat(quat, scalar_first)

    # --- the native object -------------------------------------------------------------
    @property
    def native(self):
        """The quatkit ``Rotation`` (scalar-first, immutable) with the same rotations."""
        return self._r

    @classmethod
    def from_native(cls, r) -> Rotation:
        """Wraps a quatkit ``Rotation`` (no copy)."""
        if not isinstance(r, _Native):
            raise TypeError(f"expected a quatkit.Rotation, got {type(r).__name__}")
        return _wrap(r)

    @property
    def _quat(self) -> np.ndarray:
        """scipy's private quaternion array, ``[x, y, z, w]`` (a copy; read-only use)."""
        q = self._r.as_quat(scalar_first=False)
        return q.reshape(1, 4) if self._r.single else q

    # --- constructors ------------------------------------------------------------------
    @staticmethod
    def from_quat(quat, *, scalar_first: bool = False) -> Rotation:
        return _wrap(_from_quat(quat, scalar_first))

    @staticmethod
    def from_matrix(matrix, *, assume_valid: bool = False) -> Rotation:
        m = _floats(matrix)
        if m.ndim < 2 or m.shape[-2:] != (3, 3):
            raise ValueError(f"Expected `matrix` to have shape (..., 3, 3), got {m.shape}")
        if assume_valid:  # the caller vouches for a rotation matrix: Shepperd directly
            try:
                return _wrap(_Native.from_matrix(m))
            except ValueError:
                pass  # not one after all: project it, as below
        elif m.size:
            _check_determinants(m)
        # as scipy: the nearest rotation in the Frobenius norm (exact for rotation matrices)
        return _wrap(_Native.from_matrix(m, orthogonalize=True))

    @staticmethod
    def from_rotvec(rotvec, degrees: bool = False) -> Rotation:
        v = _floats(rotvec)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected `rot_vec` to have shape (..., 3), got {v.shape}")
        return _wrap(_Native.from_rotvec(v, degrees))

    @staticmethod
    def from_mrp(mrp) -> Rotation:
        v = _floats(mrp)
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected `mrp` to have shape (..., 3), got {v.shape}")
        return _wrap(_Native.from_mrp(v))

    @staticmethod
    def from_euler(seq: str, angles, degrees: bool = False) -> Rotation:
        _check_seq(seq)
        a = np.atleast_1d(_floats(angles))
        k = len(seq)
        if a.shape[-1] != k:
            raise ValueError(
                "Expected last dimension of `angles` to match number of sequence axes "
                f"specified, got {a.shape[-1]}."
            )
        # scipy's shapes: (..., k) → rotations (...); one axis: the native form takes (...)
        return _wrap(_Native.from_euler(seq, a[..., 0] if k == 1 else a, degrees))

    @staticmethod
    def from_davenport(axes, order: str, angles, degrees: bool = False) -> Rotation:
        if order not in ("e", "extrinsic", "i", "intrinsic"):
            raise ValueError(
                "order should be 'e'/'extrinsic' for extrinsic sequences or 'i'/"
                f"'intrinsic' for intrinsic sequences, got {order}"
            )
        ax = _floats(axes)
        if ax.shape[-1:] != (3,):
            raise ValueError("Axes must be vectors of length 3.")
        ax2 = np.atleast_2d(ax)
        k = ax2.shape[-2]
        if k > 3:
            raise ValueError(f"Expected up to 3 axes, got {k}")
        a = np.atleast_1d(_floats(angles))
        if a.shape[-1] != k:
            raise ValueError(f"Expected `angles` to match number of axes, got {a.shape} angles and {ax2.shape} axes.")
        try:
            if ax2.ndim > 2:  # one set of axes per rotation: the native call per set
                shape = np.broadcast_shapes(ax2.shape[:-2], a.shape[:-1])
                axs = np.broadcast_to(ax2, shape + (k, 3)).reshape(-1, k, 3)
                ang = np.broadcast_to(a, shape + (k,)).reshape(-1, k)
                parts = [_Native.from_davenport(x, order, y, degrees).reshape(1) for x, y in zip(axs, ang)]
                native = (_Native.concatenate(parts) if parts else _Native.identity((0,))).reshape(shape)
            else:
                native = _Native.from_davenport(ax2, order, a[..., 0] if k == 1 else a, degrees)
        except ValueError as e:
            if "orthogonal" in str(e):
                raise ValueError("Consecutive axes must be orthogonal.") from None
            raise
        return _wrap(native)

    @staticmethod
    def identity(num: int | None = None, *, shape=None) -> Rotation:
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` or `shape` can be specified.")
        if shape is not None:
            shp = _shape_arg(shape)
        elif num is not None:
            shp = (operator.index(num),)
        else:
            shp = ()
        return _wrap(_Native.identity(shp))

    @staticmethod
    def random(num: int | None = None, rng=None, *, shape=None, random_state=None) -> Rotation:
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` or `shape` can be specified.")
        if shape is not None:
            shp = _shape_arg(shape)
        elif num is not None:
            shp = (operator.index(num),)
        else:
            shp = ()
        if rng is None and random_state is not None:
            rng = random_state
        if isinstance(rng, np.random.RandomState):
            rng = int(rng.randint(0, 2**63 - 1, dtype=np.int64))  # one draw from the legacy state
        elif rng is not None and not isinstance(rng, np.random.Generator):
            rng = np.random.default_rng(rng)
        return _wrap(_scipy_sign(_Native.random(shp, rng)))

    @classmethod
    def create_group(cls, group: str, axis: str = "Z") -> Rotation:
        if not isinstance(group, str):
            raise ValueError("`group` argument must be a string")
        permitted = ["x", "y", "z", "X", "Y", "Z"]
        if not isinstance(axis, str) or axis not in permitted:
            raise ValueError("`axis` must be one of " + ", ".join(permitted))
        if group not in ("I", "O", "T") and not (group[:1] in ("C", "D") and group[1:].isdecimal()):
            raise ValueError("`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'")
        if group[:1] in ("C", "D") and int(group[1:]) < 1:
            raise ValueError("Group order must be positive")
        return _wrap(_Native.create_group(group, axis))

    @staticmethod
    def concatenate(rotations) -> Rotation:
        if isinstance(rotations, Rotation) or _is_scipy(rotations, "Rotation"):
            return _wrap(_native(rotations))
        items = list(rotations)
        if not all(isinstance(r, Rotation) or _is_scipy(r, "Rotation") for r in items):
            raise TypeError("input must contain Rotation objects only")
        return _wrap(_Native.concatenate([_native(r) for r in items]))

    @staticmethod
    def align_vectors(a, b, weights=None, return_sensitivity: bool = False):
        from ._align import align_vectors

        rot, rssd, sens = align_vectors(a, b, weights, return_sensitivity)
        r = _wrap(rot)
        return (r, rssd, sens) if return_sensitivity else (r, rssd)

    # --- representations ---------------------------------------------------------------
    def as_quat(self, canonical: bool = False, *, scalar_first: bool = False) -> np.ndarray:
        return self._r.as_quat(canonical=canonical, scalar_first=scalar_first)

    def as_matrix(self) -> np.ndarray:
        return self._r.as_matrix()

    def as_rotvec(self, degrees: bool = False) -> np.ndarray:
        return self._r.as_rotvec(degrees)

    def as_mrp(self) -> np.ndarray:
        return self._r.as_mrp()

    def as_euler(self, seq: str, degrees: bool = False, *, suppress_warnings: bool = False) -> np.ndarray:
        if seq not in _EULER3:
            _check_euler3(seq)
        angles = self._r.as_euler(seq, degrees, suppress_warnings=True)
        if not suppress_warnings and angles.size:
            # scipy's warning where scipy declares the lock: the middle angle within 1e-7 rad
            # of it (quatkit's angles stay exact there; only an exact lock sets the third to 0)
            if self._r.single:
                middle = float(angles[1]) * (np.pi / 180.0 if degrees else 1.0)
                if seq[0].lower() == seq[2].lower():
                    near = abs(middle) <= 1e-7 or abs(middle - np.pi) <= 1e-7
                else:
                    near = abs(abs(middle) - np.pi / 2) <= 1e-7
            elif seq[0].lower() == seq[2].lower():
                middle = angles[..., 1] * (np.pi / 180.0 if degrees else 1.0)
                near = np.any((np.abs(middle) <= 1e-7) | (np.abs(middle - np.pi) <= 1e-7))
            else:
                middle = angles[..., 1] * (np.pi / 180.0 if degrees else 1.0)
                near = np.any(np.abs(np.abs(middle) - np.pi / 2) <= 1e-7)
            if near:
                _scipy_gimbal_warning()
        return angles

    def as_davenport(self, axes, order: str, degrees: bool = False, *, suppress_warnings: bool = False) -> np.ndarray:
        if order not in ("e", "extrinsic", "i", "intrinsic"):
            raise ValueError(
                "order should be 'e'/'extrinsic' for extrinsic sequences or 'i'/'intrinsic'"
                f" for intrinsic sequences, got {order}"
            )
        ax = _floats(axes)
        if ax.ndim < 2 or ax.shape[-2] != 3:
            raise ValueError(f"Expected 3 axes, got {ax.shape}.")
        if ax.shape[-1] != 3:
            raise ValueError("Axes must be vectors of length 3.")
        def call(s):
            if ax.ndim == 2:
                return self._r.as_davenport(ax, order, degrees, suppress_warnings=s)
            # one set of axes per rotation: the native call per set
            shape = np.broadcast_shapes(ax.shape[:-2], self._r.shape)
            axs = np.broadcast_to(ax, shape + (3, 3)).reshape(-1, 3, 3)
            idx = np.broadcast_to(np.arange(self._r.size).reshape(self._r.shape), shape).reshape(-1)
            flat = self._r.reshape(self._r.size)
            out = [flat[int(i)].as_davenport(x, order, degrees, suppress_warnings=s) for i, x in zip(idx, axs)]
            return np.asarray(out, dtype=ax.dtype).reshape(shape + (3,))

        try:
            return _angles_with_lock_warning(call, suppress_warnings)
        except ValueError as e:
            if "orthogonal" in str(e):
                raise ValueError("Consecutive axes must be orthogonal.") from None
            raise

    # --- operations --------------------------------------------------------------------
    def apply(self, vectors, inverse: bool = False) -> np.ndarray:
        try:
            return self._r.apply(vectors, inverse)
        except ValueError:
            v = np.asarray(vectors)
            if v.ndim == 0 or v.shape[-1] != 3:
                raise ValueError(f"Expected input of shape (..., 3), got {v.shape}.") from None
            if not _broadcastable(self._r.shape, v.shape[:-1]):
                raise ValueError(f"Cannot broadcast {self._r.shape} rotations to {v.shape[:-1]} vectors.") from None
            raise

    def __mul__(self, other):
        if type(other) is Rotation:  # the hot path: one attribute load, one native product
            try:
                r = _new(Rotation)
                r._r = self._r * other._r
                return r
            except ValueError:
                o = other._r
        elif isinstance(other, Rotation):
            o = other._r
        elif _is_scipy(other, "Rotation"):
            o = _native(other)
        else:
            from ._rigid import _after_rotation  # noqa: PLC0415 (the modules import each other)

            return _after_rotation(self._r, other)  # a RigidTransform, or NotImplemented
        try:
            return _wrap(self._r * o)
        except ValueError:
            if not _broadcastable(self._r.shape, o.shape):
                raise ValueError(
                    f"Cannot broadcast {self._r.shape} rotations in first to {o.shape} rotations in second object."
                ) from None
            raise

    def __rmul__(self, other):
        if _is_scipy(other, "Rotation"):
            return _wrap(_native(other) * self._r)
        return NotImplemented

    def __pow__(self, n, modulus=None) -> Rotation:
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if isinstance(n, np.ndarray) or hasattr(n, "__array_namespace__"):
            a = np.asarray(n)
            if a.shape == (1,):
                a = a[0]
            elif a.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
            n = a
        return _wrap(self._r ** n)

    def inv(self) -> Rotation:
        r = _new(Rotation)
        r._r = self._r.inv()
        return r

    def magnitude(self):
        m = self._r.magnitude()
        return np.float64(m) if type(m) is float else m

    def approx_equal(self, other, atol=None, degrees: bool = False):
        o = _native(other)
        if atol is not None and np.ndim(atol) == 0:
            atol = float(atol)
        if atol is None and degrees:
            warnings.warn("atol must be set to use the degrees flag, defaulting to 1e-8 radians.", stacklevel=2)
            degrees = False
        if not _broadcastable(self._r.shape, o.shape):
            raise ValueError(
                f"Expected broadcastable shapes in both rotations, got {self._r.shape} rotations in first and "
                f"{o.shape} rotations in second object."
            )
        return np.asarray(self._r.approx_equal(o, atol, degrees))

    def mean(self, weights=None, axis=None) -> Rotation:
        shape = self._r.shape
        if self._r.size == 0:
            raise ValueError("Mean of an empty rotation set is undefined.")
        axis = _mean_axis(axis, shape, "rotation")
        if weights is not None:
            w = _floats(weights)
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
            try:
                np.broadcast_shapes(w.shape, shape)
            except ValueError:
                raise ValueError(
                    f"Expected `weights` to be broadcastable to rotation shape, got shape {w.shape} for {shape} rotations."
                ) from None
            weights = w
        r = self._r if not self._r.single else self._r.reshape(1)
        if axis is not None and isinstance(axis, tuple) and len(axis) == 0:
            return _wrap(self._r)
        return _wrap(r.mean(weights=weights, axis=axis))

    def reduce(self, left=None, right=None, return_indices: bool = False):
        lo = _native(left, "left") if left is not None else None
        ro = _native(right, "right") if right is not None else None
        red, li, ri = self._r.reduce(lo, ro, return_indices=True)
        if not return_indices:
            return _wrap(red)
        fix = (lambda i: None if i is None else np.atleast_1d(np.asarray(i)))
        return _wrap(red), fix(li), fix(ri)

    # --- container behaviour -----------------------------------------------------------
    @property
    def single(self) -> bool:
        return self._r.single

    @property
    def shape(self) -> tuple[int, ...]:
        return self._r.shape

    def __bool__(self) -> bool:
        return True

    def __len__(self) -> int:
        if self._r.single:
            raise TypeError("Single rotation has no len().")
        return len(self._r)

    def __iter__(self):
        if self._r.single:
            raise TypeError("Single rotation is not iterable.")
        for i in range(len(self._r)):
            yield _wrap(self._r[i])

    def __getitem__(self, indexer) -> Rotation:
        if self._r.single:
            raise TypeError("Single rotation is not subscriptable.")
        if isinstance(indexer, np.ndarray) and indexer.dtype.kind in "iu" and self._r.shape[0] == 0:
            raise IndexError("cannot do a non-empty take from an empty axes.")
        if isinstance(indexer, (list, tuple)) and not any(isinstance(i, (slice, type(Ellipsis))) or i is None for i in indexer):
            indexer = np.asarray(indexer)
            if indexer.size == 0:
                indexer = indexer.astype(np.intp)
        return _wrap(self._r[indexer])

    def __setitem__(self, indexer, value) -> None:
        if self._r.single:
            raise TypeError("Single rotation is not subscriptable.")
        if not (isinstance(value, Rotation) or _is_scipy(value, "Rotation")):
            raise TypeError("value must be a Rotation object")
        q = self._r.as_quat()  # a copy, scalar first
        v = _native(value)
        q[_element_key(indexer)] = (v if v.dtype == q.dtype else v.astype(q.dtype)).as_quat()
        self._r = _from_unit(q)

    def __reduce__(self):
        return (_restore, (self._r,))

    def __copy__(self) -> Rotation:
        return _wrap(self._r)

    def __deepcopy__(self, memo) -> Rotation:
        return _wrap(self._r)

    def __repr__(self) -> str:
        m = repr(self.as_matrix()).splitlines()
        m[1:] = [" " * 21 + line for line in m[1:]]
        return "Rotation.from_matrix(" + "\n".join(m) + ")"


def _scipy_sign(r):
    """The same rotations with the sign scipy's matrix → quaternion step gives (Shepperd's
    branch: the largest component positive); negation is exact."""
    q = r.as_quat()
    if q.size == 0:
        return r
    big = np.take_along_axis(q, np.argmax(np.abs(q), axis=-1)[..., None], axis=-1)
    return _from_unit(np.where(big < 0, -q, q)) if np.any(big < 0) else r


def _broadcastable(a, b) -> bool:
    try:
        np.broadcast_shapes(tuple(a), tuple(b))
        return True
    except ValueError:
        return False


def _element_key(indexer):
    """scipy's index over the elements of a ``(..., k)`` component array: ``[indexer, ...]``
    (so a tuple is a fancy index along the first axis, as in scipy), ``[...]`` for ``...``."""
    return (Ellipsis,) if indexer is Ellipsis else (indexer, Ellipsis)


def _check_determinants(m) -> None:
    """scipy's refusal of matrices ``(..., 3, 3)`` with ``det <= 0`` (its message, naming the
    first); the determinants are the core's (validation only)."""
    det = _core._matrix_determinants(m)
    if type(det) is float:
        bad = None if det > 0 else 0
    else:
        ok = det > 0
        bad = None if ok.all() else int(np.argmin(ok.reshape(-1)))
    if bad is not None:
        flat = m.reshape(-1, 3, 3)
        raise ValueError(
            "Non-positive determinant (left-handed or null coordinate frame) in "
            f"rotation matrix {bad}: {flat[bad]}."
        )


def _mean_axis(axis, shape, what: str):
    """scipy's checks of a ``mean`` axis argument (``what``: "rotation" or "transform");
    returns it with a tuple sorted, deduplicated and made non-negative."""
    if axis is None:
        return None
    if isinstance(axis, bool) or not (
        isinstance(axis, (int, np.integer)) or (isinstance(axis, tuple) and all(isinstance(a, (int, np.integer)) for a in axis))
    ):
        raise ValueError("`axis` must be None, int, or tuple of ints.")
    axes = axis if isinstance(axis, tuple) else (axis,)
    nd = max(len(shape), 1)
    if axes and (min(axes) < -nd or max(axes) > nd - 1):
        raise ValueError(f"axis {axis} is out of bounds for {what} with shape {shape}.")
    return tuple(sorted({int(a) % nd for a in axes})) if isinstance(axis, tuple) else axis


def _from_quat(quat, scalar_first: bool):
    if isinstance(quat, (list, tuple)) and len(quat) == 4 and all(type(x) in (float, int) for x in quat):
        a = quat
        shape = (4,)
    else:
        a = _floats(quat)
        shape = a.shape
    if len(shape) == 0 or shape[-1] != 4:
        raise ValueError(f"Expected `quat` to have shape (..., 4), got {shape}.")
    try:
        return _Native.from_quat(a, scalar_first=scalar_first)
    except ValueError as e:
        if "zero" in str(e):
            raise ValueError("Found zero norm quaternions in `quat`.") from None
        raise
