import os
import pathlib
from typing import Any

import numpy as np
import numpy.typing as npt

from . import Rotation

FIGURES: tuple[str, str]

def available() -> bool: ...
def lerp_vs_slerp(r0: Rotation | None = None, r1: Rotation | None = None, *, n: int = 401) -> Any: ...
def default_keys() -> tuple[npt.NDArray[np.float64], Rotation]: ...
def trajectories(times: npt.ArrayLike | None = None, rotations: Rotation | None = None, *,
                 axis: npt.ArrayLike = (1.0, 0.0, 0.0), n: int = 600) -> Any: ...
def save(fig: Any, path: str | os.PathLike[str], *, dpi: int = 100) -> pathlib.Path: ...
def write_figures(directory: str | os.PathLike[str] = "quatkit-figures") -> list[pathlib.Path]: ...

__all__ = ["available", "lerp_vs_slerp", "default_keys", "trajectories", "save", "write_figures", "FIGURES"]
