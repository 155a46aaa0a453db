"""The lecture's figures, drawn with matplotlib (the optional extra: ``pip install 'quatkit[plot]'``).

* :func:`lerp_vs_slerp`: the angular speed against ``h`` of Lerp and Slerp between two
  rotations. Slerp's is constant; Lerp's is not (fast in the middle).
* :func:`trajectories`: the path of a body axis on the unit sphere for ``Slerp``, ``Squad``
  and ``RotationSpline`` through the same keys, beside their angular speeds against time
  (Slerp's jumps at the keys, Squad's is continuous, the spline's is smooth).
* :func:`screw_vs_decoupled`: two rigid motions between the same two poses, side by side —
  the screw motion (``sclerp``, ``TransformSlerp``) and the decoupled path
  (``TransformSlerp(..., decoupled=True)``: slerp of the rotation, straight line of the
  translation) — as the trajectory of the body origin and body frames along it.
* :func:`write_figures`: all three, as PNG files in a directory (each written atomically).

Every number comes from quatkit calls (``lerp``, ``slerp``, ``angular_velocity``, the
interpolators, ``Rotation.apply``, ``TransformSlerp``, ``DualQuaternion.as_screw``);
matplotlib only draws. It is imported when a figure
is drawn, not with this module, and with the non-interactive Agg canvas: nothing here
changes pyplot's backend or opens a window.
"""

from __future__ import annotations

import os
import pathlib
import tempfile
from typing import Any

import numpy as np

from . import (DualQuaternion, RigidTransform, Rotation, RotationSpline, Slerp, Squad, TransformSlerp, angular_velocity,
               lerp, slerp)

__all__ = ["available", "lerp_vs_slerp", "default_keys", "trajectories", "default_poses", "screw_vs_decoupled", "save",
           "write_figures", "FIGURES"]

#: The files :func:`write_figures` writes.
FIGURES = ("lerp_vs_slerp.png", "trajectories.png", "screw_vs_decoupled.png")

_MISSING = ("quatkit.plot needs matplotlib (>= 3.7), the optional extra 'plot': "
            "pip install 'quatkit[plot]'  (or: pip install matplotlib)")


def _mpl() -> Any:
    try:
        import matplotlib
        from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: F401
        from matplotlib.figure import Figure  # noqa: F401
    except ImportError as e:
        raise ImportError(_MISSING) from e
    return matplotlib


def available() -> bool:
    """Whether matplotlib can be imported (the figures can be drawn)."""
    try:
        _mpl()
    except ImportError:
        return False
    return True


def _figure(**kw: Any) -> Any:
    _mpl()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(**kw)
    FigureCanvasAgg(fig)
    return fig


def _default_pair() -> tuple[Rotation, Rotation]:
    return Rotation.identity(), Rotation.from_axis_angle([0.0, 0.0, 1.0], np.radians(160.0))


def lerp_vs_slerp(r0: Rotation | None = None, r1: Rotation | None = None, *, n: int = 401) -> Any:
    """The angular speed ``‖ω(h)‖`` (rad per unit ``h``) of ``lerp(r0, r1, h)`` and
    ``slerp(r0, r1, h)`` for ``h ∈ [0, 1]``, measured with ``quatkit.angular_velocity`` on
    ``n`` samples. Default: from the identity to 160° about z. Returns a matplotlib
    ``Figure`` (Agg canvas)."""
    if r0 is None or r1 is None:
        r0, r1 = _default_pair()
    h = np.linspace(0.0, 1.0, n)
    speed_l = np.linalg.norm(angular_velocity(lerp(r0, r1, h), h), axis=-1)
    speed_s = np.linalg.norm(angular_velocity(slerp(r0, r1, h), h), axis=-1)
    angle = float(r0.distance(r1))
    fig = _figure(figsize=(6.4, 4.0), layout="constrained")
    ax = fig.add_subplot()
    ax.plot(h, speed_l, color="tab:red", lw=2, label="Lerp: normalize((1−h) q₀ + h q₁)")
    ax.plot(h, speed_s, color="tab:blue", lw=2, label="Slerp: (q₁ q₀*)ʰ q₀")
    ax.axhline(angle, color="0.5", lw=0.8, ls="--")
    ax.text(0.5, 0.97 * angle, f"the mean: total angle {np.degrees(angle):.0f}° = {angle:.3f} rad", va="top", ha="center",
            color="0.35", fontsize=8)
    ax.set_xlabel("h")
    ax.set_ylabel("angular speed ‖ω‖ (rad per unit h)")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.1 * max(speed_l.max(), speed_s.max()))
    ax.set_title(f"Lerp vs Slerp over {np.degrees(angle):.0f}°: Lerp's speed varies "
                 f"{speed_l.max() / speed_l.min():.1f}×, Slerp's is constant", fontsize=10)
    ax.legend(loc="lower center", fontsize=9)
    ax.grid(alpha=0.3)
    return fig


def default_keys() -> tuple[np.ndarray, Rotation]:
    """The keyframes of :func:`trajectories`: six rotations at uneven times."""
    times = np.array([0.0, 1.0, 1.6, 3.0, 3.6, 5.0])
    rotvecs = np.array([[0.0, 0.0, 0.0], [0.0, -0.5, 0.9], [0.4, -1.0, 1.3], [0.3, 0.2, 2.4],
                        [-0.5, 0.9, 1.6], [0.2, 0.8, 0.2]])
    return times, Rotation.from_rotvec(rotvecs)


def trajectories(times: Any = None, rotations: Rotation | None = None, *, axis: Any = (1.0, 0.0, 0.0),
                 n: int = 600) -> Any:
    """Left: the path on the unit sphere of the body axis ``axis`` (``interp(t).apply(axis)``)
    for ``Slerp``, ``Squad`` and ``RotationSpline`` through the keys (default
    :func:`default_keys`), keys marked. Right: their angular speeds ``‖interp(t, 1)‖``.
    Returns a matplotlib ``Figure`` (Agg canvas)."""
    if times is None or rotations is None:
        times, rotations = default_keys()
    times = np.asarray(times, dtype=np.float64)
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis)
    t = np.linspace(times[0], times[-1], n)
    curves = [("Slerp (C⁰)", Slerp(times, rotations), "tab:orange"),
              ("Squad (C¹)", Squad(times, rotations), "tab:green"),
              ("RotationSpline (C²)", RotationSpline(times, rotations), "tab:blue")]
    _mpl()
    import mpl_toolkits.mplot3d  # noqa: F401  (registers the 3d projection)

    fig = _figure(figsize=(11.0, 4.8), layout="constrained")
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    ax3.plot_wireframe(np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v), color="0.88", lw=0.4)
    for label, interp, color in curves:
        p = interp(t).apply(axis)
        ax3.plot(p[:, 0], p[:, 1], p[:, 2], color=color, lw=2, label=label)
    k = rotations.apply(axis)
    ax3.scatter(k[:, 0], k[:, 1], k[:, 2], color="k", s=25, depthshade=False, label="keys", zorder=5)
    ax3.set_box_aspect((1, 1, 1))
    ax3.set_xlim(-1, 1)
    ax3.set_ylim(-1, 1)
    ax3.set_zlim(-1, 1)
    for set_ticks in (ax3.set_xticks, ax3.set_yticks, ax3.set_zticks):
        set_ticks([-1, 0, 1])
    ax3.set_xlabel("x")
    ax3.set_ylabel("y")
    ax3.set_zlabel("z")
    ax3.view_init(elev=25, azim=35)
    name = "[" + ", ".join(f"{c:g}" for c in np.round(axis, 3)) + "]"
    ax3.set_title(f"the body axis {name} on the unit sphere", fontsize=10)
    ax3.legend(loc="upper left", fontsize=8)

    ax = fig.add_subplot(1, 2, 2)
    for label, interp, color in curves:
        ax.plot(t, np.linalg.norm(interp(t, 1), axis=-1), color=color, lw=2, label=label)
    for tk in times:
        ax.axvline(tk, color="0.8", lw=0.8, zorder=0)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("angular speed ‖ω‖ (rad/s)")
    ax.set_xlim(times[0], times[-1])
    ax.set_ylim(bottom=0)
    ax.set_title("angular speed: jumps (Slerp), kinks (Squad), smooth (spline)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def default_poses() -> tuple[RigidTransform, RigidTransform]:
    """The two poses of :func:`screw_vs_decoupled`: the identity, and a turn of 150° about
    an axis tilted from z followed by a translation ``[2, 1, 1.5]``."""
    turn = Rotation.from_axis_angle([0.2, -0.3, 1.0], np.radians(150.0))
    return RigidTransform.identity(), RigidTransform.from_components([2.0, 1.0, 1.5], turn)


def _interpolators(t0: RigidTransform, t1: RigidTransform) -> tuple[TransformSlerp, TransformSlerp]:
    """``TransformSlerp`` through ``t0`` at 0 and ``t1`` at 1: screw, then decoupled."""
    keys = RigidTransform.from_components(np.stack([t0.translation, t1.translation]),
                                          Rotation.concatenate([t0.rotation, t1.rotation]))
    return TransformSlerp([0.0, 1.0], keys), TransformSlerp([0.0, 1.0], keys, decoupled=True)


def screw_vs_decoupled(t0: RigidTransform | None = None, t1: RigidTransform | None = None, *, n: int = 201,
                       frames: int = 6, axis_length: float | None = None) -> Any:
    """Two paths from the pose ``t0`` to ``t1`` (single ``RigidTransform`` s; default
    :func:`default_poses`), side by side in 3-D with the same limits. Left, the screw motion
    ``TransformSlerp([0, 1], [t0, t1])`` (= ``sclerp(t0, t1, h)``): a turn about one line
    and a slide along it at constant speeds, so the body origin moves on a helix about the
    screw axis (drawn, from ``DualQuaternion.as_screw`` of ``t1 t0⁻¹``). Right, the decoupled
    path ``TransformSlerp(..., decoupled=True)``: the same slerp of the rotation, the
    translation on a straight line.

    In each panel: the trajectory of the body origin (``T(h).translation`` at ``n`` values of
    ``h``, the first line of the panel) and ``frames`` body frames at evenly spaced ``h`` (from
    0 to 1), each drawn as its three axes ``T(h).translation + axis_length · R(h) e_k``
    (x red, y green, z blue; default length a fifth of the distance between the poses).
    Returns a matplotlib ``Figure`` (Agg canvas)."""
    if t0 is None or t1 is None:
        t0, t1 = default_poses()
    for name, t in (("t0", t0), ("t1", t1)):
        if not isinstance(t, RigidTransform) or not t.single:
            raise ValueError(f"screw_vs_decoupled: {name} must be a single RigidTransform, got {t!r}")
    if n < 2 or frames < 2:
        raise ValueError(f"screw_vs_decoupled: n and frames must be at least 2, got n={n}, frames={frames}")
    screw, decoupled = _interpolators(t0, t1)
    h = np.linspace(0.0, 1.0, n)
    hf = np.linspace(0.0, 1.0, frames)
    size = float(np.linalg.norm(t1.translation - t0.translation))
    if axis_length is None:
        axis_length = 0.2 * size if size > 0 else 0.5
    axis, moment, angle, displacement = DualQuaternion.from_rigid_transform(t1 * t0.inv()).as_screw(displacement=True)
    foot = np.cross(axis, moment)  # the axis' point nearest the origin, l × m

    paths = [("screw motion (ScLERP)", screw, "tab:purple"), ("decoupled: slerp + straight line", decoupled, "tab:orange")]
    origins = [interp(h).translation for _, interp, _ in paths]
    everything = np.concatenate(origins + [interp(hf).translation for _, interp, _ in paths])
    lo, hi = everything.min(axis=0) - axis_length, everything.max(axis=0) + axis_length
    centre, half = (lo + hi) / 2, float(np.max(hi - lo)) / 2

    _mpl()
    import mpl_toolkits.mplot3d  # noqa: F401  (registers the 3d projection)

    fig = _figure(figsize=(11.0, 5.0), layout="constrained")
    for col, ((label, interp, color), origin) in enumerate(zip(paths, origins)):
        ax = fig.add_subplot(1, 2, col + 1, projection="3d")
        ax.plot(origin[:, 0], origin[:, 1], origin[:, 2], color=color, lw=2, label="body origin")
        poses = interp(hf)
        at, m = poses.translation, poses.rotation.as_matrix()
        for k, axis_color in enumerate(("tab:red", "tab:green", "tab:blue")):
            for p, r in zip(at, m):
                tip = p + axis_length * r[:, k]
                ax.plot([p[0], tip[0]], [p[1], tip[1]], [p[2], tip[2]], color=axis_color, lw=1.5)
        ax.scatter(at[:, 0], at[:, 1], at[:, 2], color="k", s=12, depthshade=False, label=f"{frames} body frames")
        if col == 0 and angle > 0:
            ends = foot + np.outer([-1.5 * half, 1.5 * half], axis) + np.outer([1.0, 1.0], axis * ((centre - foot) @ axis))
            ax.plot(ends[:, 0], ends[:, 1], ends[:, 2], color="0.4", lw=1, ls="--", label="screw axis")
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_zlim(centre[2] - half, centre[2] + half)
        ax.set_box_aspect((1, 1, 1))
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_zlabel("z")
        ax.view_init(elev=22, azim=-60)
        length = float(np.sum(np.linalg.norm(np.diff(origin, axis=0), axis=1)))
        ax.set_title(f"{label}\npath of the origin: {length:.2f} (straight line {size:.2f})", fontsize=10)
        ax.legend(loc="upper left", fontsize=8)
    fig.suptitle(f"the same two poses: {np.degrees(angle):.0f}° about the screw axis with a slide of "
                 f"{displacement:.2f} along it, or rotation and translation apart", fontsize=10)
    return fig


def save(fig: Any, path: str | os.PathLike[str], *, dpi: int = 100) -> pathlib.Path:
    """Writes ``fig`` as a PNG to ``path`` atomically: to a temporary file in the same
    directory, then ``os.replace`` (a reader never sees a partial file). Returns the path."""
    path = pathlib.Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=dpi)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes it private; a figure is not
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    return path


def write_figures(directory: str | os.PathLike[str] = "quatkit-figures") -> list[pathlib.Path]:
    """Draws :func:`lerp_vs_slerp`, :func:`trajectories` and :func:`screw_vs_decoupled` and
    writes them to ``directory`` (created if needed) as the :data:`FIGURES`. Returns the
    paths. ``ImportError`` naming the ``plot`` extra when matplotlib is missing."""
    _mpl()
    d = pathlib.Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    return [save(draw(), d / name) for draw, name in zip((lerp_vs_slerp, trajectories, screw_vs_decoupled), FIGURES)]
