"""quatkit: quaternions and 3-D rotations, numerically sound and fast (a Rust core).

Conventions, everywhere:

* quaternions are scalar first, ``[w, x, y, z] = [s, v]``, Hamilton algebra (``ij = k``);
* rotations are active, ``p' = q p q*``; ``r1 * r0`` is "``r0`` first, then ``r1``", and
  matrices act on column vectors, ``R(r1 * r0) = R(r1) R(r0)``;
* angles are radians unless ``degrees=True``;
* ``q`` and ``-q`` are the same rotation; the canonical one has ``w >= 0``.

float64 and float32 are both native and never mixed silently: float32 in gives float32 out,
and combining the two precisions is a ``TypeError`` (convert with ``.astype``). Python
numbers, lists and integer arrays adopt the precision at hand.

The classes are implemented in Rust (``quatkit._core``); Python holds no math.
"""

from ._core import Quaternion, Rotation, __version__, lerp, nlerp, slerp
from ._core import GimbalLockWarning

__all__ = ["Quaternion", "Rotation", "lerp", "nlerp", "slerp", "GimbalLockWarning", "__version__"]
