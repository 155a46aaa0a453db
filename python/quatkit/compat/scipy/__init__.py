"""``scipy.spatial.transform`` on quatkit: change one import line, keep your scipy code.

    from quatkit.compat.scipy import Rotation, RigidTransform, Slerp, RotationSpline   # was: from scipy.spatial.transform import ...

The classes have scipy's signatures, defaults and observable behaviour — quaternions scalar
**last** (``[x, y, z, w]``) unless ``scalar_first=True``, mutable objects (``r[i] = other``),
``random(num, rng, *, shape)`` and ``random_state``, ``from_matrix(..., assume_valid=)`` with
non-orthogonal matrices projected onto the nearest rotation, ``reduce``, ``**``,
``create_group``, ``align_vectors(..., return_sensitivity=)`` with an infinite weight as an exact
constraint, ``RotationSpline`` with scipy's end conditions, extrapolation and body-frame rates,
``RigidTransform`` (``from_matrix``/``from_components``/``from_exp_coords``/``from_dual_quat``
and their ``as_`` forms, ``apply``, ``*``, ``**``, ``inv``, ``mean``, ``concatenate``, indexing and
item assignment; dual quaternions scalar last; ``RigidTransform(m, normalize=False,
copy=False)`` shares the caller's array), scipy's exception types, warnings and messages — and
they accept scipy's own ``Rotation`` and ``RigidTransform`` objects where scipy would. A
``Rotation`` composes with a ``RigidTransform`` on either side (as the transform ``(R, 0)``; an
addition: scipy 1.17 raises ``TypeError`` for ``Rotation * RigidTransform``). Every number
comes from quatkit's Rust core: a compat ``Rotation`` holds an immutable native
``quatkit.Rotation`` (``r.native``), a compat ``RigidTransform`` a native
``quatkit.RigidTransform`` (``tf.native``), replaced on mutation. Importing this module does
not import scipy.

Where compat differs from scipy on purpose (the deviations of scipy's own test suite, run by
``make scipy-suite``; ``DEVIATIONS`` maps each failing test id to its reason):

* **Private attributes.** scipy's backends (``r._backend`` is its Cython or array-API module)
  do not exist here; ``r._quat`` and ``tf._matrix`` are provided (scipy's ``[x, y, z, w]`` and 4×4
  arrays, copies).
* **The exact gimbal lock.** scipy declares gimbal lock when the middle Euler angle is within
  about 1e-7 rad of the lock and then loses the angles' accuracy (up to 2e-7 rad, see the README
  accuracy table); quatkit computes every angle by ``atan2`` of exact-to-rounding arguments,
  declares the lock only where it is exact, and warns only there (with scipy's text, a
  ``UserWarning``).

Native quatkit (``quatkit.Rotation``, ``quatkit.RigidTransform``) keeps quatkit's own
conventions: scalar-first quaternions and dual quaternions, immutable objects,
``GimbalLockWarning``.
"""

from ._rigid import RigidTransform
from ._rotation import Rotation
from ._slerp import Slerp
from ._spline import RotationSpline

__all__ = ["Rotation", "Slerp", "RotationSpline", "RigidTransform", "DEVIATIONS", "KNOWN_GAPS", "PENDING"]

#: scipy tests that fail on purpose: test id (``file::test``, covering all parametrisations,
#: or ``file::test[params]``) → the reason. Checked by ``tools/scipy_suite.py``: a failure not
#: listed, or a listed test that passes, fails ``make scipy-suite``.
DEVIATIONS: dict[str, str] = {
    "test_rotation.py::test_cython_backend_selection": "private attribute: scipy's r._backend (its Cython / array-API backend modules)",
    "test_rotation.py::test_as_davenport_degenerate[numpy-False]": (
        "exact gimbal lock: Davenport angles 1e-16 from the lock are computed exactly and not declared locked, "
        "so scipy's near-lock warning is not given there (as_euler gives it; for arbitrary axes the lock "
        "angle is the core's)"
    ),
}

#: Failures that are quatkit's to fix (not deviations): test id → what is wrong. Reported by
#: ``tools/scipy_suite.py`` on every run and counted as failures in its figures.
KNOWN_GAPS: dict[str, str] = {}

#: Whole scipy test files waiting for a feature of quatkit's core: file → what they wait for.
PENDING: dict[str, str] = {}
