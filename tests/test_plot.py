"""quatkit.plot and the demo's figures: PNG files are written (atomically), non-empty and
valid; a missing matplotlib gives a clear ImportError, and the demo skips the figures."""

import io
import os
import subprocess
import sys

import pytest

import quatkit
from quatkit import demo, plot

PNG = b"\x89PNG\r\n\x1a\n"

needs_mpl = pytest.mark.skipif(not plot.available(), reason="matplotlib is not installed (the 'plot' extra)")


def check_png(path):
    data = path.read_bytes()
    assert data[:8] == PNG, path
    assert len(data) > 5000, (path, len(data))
    assert b"IEND" in data[-16:]


@needs_mpl
def test_write_figures(tmp_path):
    out = tmp_path / "new" / "dir"
    paths = plot.write_figures(out)
    assert [p.name for p in paths] == list(plot.FIGURES)
    for p in paths:
        check_png(p)
        assert p.stat().st_size < 400_000
    # nothing else left behind (no temporary files); rewriting replaces
    assert sorted(os.listdir(out)) == sorted(plot.FIGURES)
    plot.write_figures(out)
    assert sorted(os.listdir(out)) == sorted(plot.FIGURES)


@needs_mpl
def test_figures_are_figures():
    fig = plot.lerp_vs_slerp()
    ax = fig.axes[0]
    lerp_line, slerp_line = ax.lines[0], ax.lines[1]
    s = slerp_line.get_ydata()
    assert s.max() - s.min() < 1e-9  # Slerp's speed is flat
    ll = lerp_line.get_ydata()
    assert ll.max() / ll.min() > 1.5  # Lerp's is not
    fig2 = plot.trajectories()
    assert len(fig2.axes) == 2
    # the body-axis paths lie on the unit sphere
    import numpy as np

    for line in fig2.axes[0].lines:
        x, y, z = line.get_data_3d()
        assert np.allclose(x**2 + y**2 + z**2, 1.0)


@needs_mpl
def test_save_failure_leaves_nothing(tmp_path):
    class Broken:
        def savefig(self, f, **kw):
            f.write(b"partial")
            raise RuntimeError("disk full")

    with pytest.raises(RuntimeError):
        plot.save(Broken(), tmp_path / "x.png")
    assert os.listdir(tmp_path) == []


def test_missing_matplotlib(monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib -> ImportError
    assert not plot.available()
    with pytest.raises(ImportError, match=r"quatkit\[plot\]"):
        plot.lerp_vs_slerp()
    out = io.StringIO()
    assert demo.run(out, figures_dir=tmp_path / "figs") == 0
    assert "matplotlib is not installed" in out.getvalue()
    assert not (tmp_path / "figs").exists()


@needs_mpl
def test_cli_demo_writes_figures(tmp_path):
    out = tmp_path / "figs"
    r = subprocess.run([sys.executable, "-m", "quatkit", "demo", "--out", str(out)], capture_output=True, text=True,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    for name in plot.FIGURES:
        check_png(out / name)
        assert f"wrote {(out / name).resolve()}" in r.stdout
    assert "Every claim of the lecture holds" in r.stdout


@needs_mpl
def test_cli_default_directory(tmp_path):
    r = subprocess.run([sys.executable, "-m", "quatkit", "demo"], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    for name in plot.FIGURES:
        check_png(tmp_path / "quatkit-figures" / name)


def test_cli_no_figures(tmp_path):
    r = subprocess.run([sys.executable, "-m", "quatkit", "demo", "--no-figures"], capture_output=True, text=True,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert not (tmp_path / "quatkit-figures").exists()
    assert "Trajectories through keyframes" in r.stdout


def test_plot_module_imports_without_drawing():
    # importing quatkit (and quatkit.plot) does not import matplotlib
    code = "import sys, quatkit, quatkit.plot; print('matplotlib' in sys.modules)"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "False"
    assert quatkit.plot is plot


def test_console_script():
    import pathlib
    import shutil

    exe = pathlib.Path(sys.executable).parent / "quatkit"
    exe = str(exe) if exe.exists() else shutil.which("quatkit")
    if exe is None:
        pytest.skip("the quatkit console script is not installed")
    r = subprocess.run([exe, "demo", "--help"], capture_output=True, text=True, check=True)
    assert "--out DIR" in r.stdout and "--no-figures" in r.stdout


@needs_mpl
def test_screw_vs_decoupled_draws_the_transforms():
    import numpy as np

    from quatkit import RigidTransform, Rotation, TransformSlerp, sclerp

    t0 = RigidTransform.from_components([0.5, -1.0, 0.2], Rotation.from_rotvec([0.1, 0.4, -0.3]))
    t1 = RigidTransform.from_components([2.0, 1.0, 1.5], Rotation.from_rotvec([0.3, -0.5, 2.2]))
    n, frames, length = 41, 4, 0.3
    fig = plot.screw_vs_decoupled(t0, t1, n=n, frames=frames, axis_length=length)
    screw_ax, straight_ax = fig.axes
    h, hf = np.linspace(0, 1, n), np.linspace(0, 1, frames)
    screw = sclerp(t0, t1, h)
    straight = TransformSlerp([0.0, 1.0], RigidTransform.from_components(
        np.stack([t0.translation, t1.translation]), Rotation.concatenate([t0.rotation, t1.rotation])), decoupled=True)
    # the first line of each panel is the body origin: the transforms' translations
    drawn_screw = np.array(screw_ax.lines[0].get_data_3d()).T
    drawn_straight = np.array(straight_ax.lines[0].get_data_3d()).T
    np.testing.assert_allclose(drawn_screw, screw.translation, rtol=0, atol=1e-14)
    np.testing.assert_array_equal(drawn_straight, straight(h).translation)
    # the decoupled origin moves on the straight line (1 - h) t0 + h t1; the screw one does not
    line = np.outer(1 - h, t0.translation) + np.outer(h, t1.translation)
    np.testing.assert_allclose(drawn_straight, line, rtol=0, atol=1e-14)
    assert np.max(np.linalg.norm(drawn_screw - line, axis=1)) > 0.1
    # then the body frames: x, y, z axes of the poses at `frames` evenly spaced h
    for panel, poses in ((screw_ax, sclerp(t0, t1, hf)), (straight_ax, straight(hf))):
        m = poses.rotation.as_matrix()
        for k in range(3):
            for j in range(frames):
                seg = np.array(panel.lines[1 + k * frames + j].get_data_3d()).T
                np.testing.assert_allclose(seg[0], poses.translation[j], rtol=0, atol=1e-14)
                np.testing.assert_allclose(seg[1], poses.translation[j] + length * m[j][:, k], rtol=0, atol=1e-14)
        dots = np.array(panel.collections[0]._offsets3d).T
        np.testing.assert_allclose(dots, poses.translation, rtol=0, atol=1e-14)
    # the screw axis (the last line of the screw panel): the origin's helix keeps one distance from it
    a = np.array(screw_ax.lines[-1].get_data_3d()).T
    u = (a[1] - a[0]) / np.linalg.norm(a[1] - a[0])
    dist = np.linalg.norm(np.cross(drawn_screw - a[0], u), axis=1)
    assert dist.min() > 0.1
    np.testing.assert_allclose(dist, dist[0], rtol=1e-12)
    assert len(straight_ax.lines) == 1 + 3 * frames  # no axis on the decoupled side
    # both panels share the limits
    assert screw_ax.get_xlim3d() == straight_ax.get_xlim3d() and screw_ax.get_zlim3d() == straight_ax.get_zlim3d()


@needs_mpl
def test_screw_vs_decoupled_checks_its_arguments():
    from quatkit import RigidTransform

    with pytest.raises(ValueError, match="t0 must be a single RigidTransform"):
        plot.screw_vs_decoupled(RigidTransform.identity(2), RigidTransform.identity())
    with pytest.raises(ValueError, match="frames"):
        plot.screw_vs_decoupled(frames=1)
