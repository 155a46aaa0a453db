from ._core import Quaternion as Quaternion
from ._core import Rotation as Rotation
from ._core import GimbalLockWarning as GimbalLockWarning
from ._core import __version__ as __version__
from ._core import lerp as lerp
from ._core import nlerp as nlerp
from ._core import slerp as slerp

__all__ = ["Quaternion", "Rotation", "lerp", "nlerp", "slerp", "GimbalLockWarning", "__version__"]
