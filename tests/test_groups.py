"""Native quatkit: rotation groups, reduce, powers, RotationSpline secant ends and
extrapolation, align_vectors with one exact pair and its sensitivity matrix."""

import itertools

import numpy as np
import pytest

import quatkit as qk
from quatkit import Rotation

NAMES = ["I", "O", "T"] + [f"C{n}" for n in range(1, 9)] + [f"D{n}" for n in range(1, 9)]
SIZES = [60, 24, 12] + list(range(1, 9)) + [2 * n for n in range(1, 9)]
PHI = (1 + 5**0.5) / 2


def _point_set_distance(p, q):
    """max over p of the distance to the nearest point of q."""
    return np.max(np.min(np.linalg.norm(p[:, None] - q[None], axis=-1), axis=1))


@pytest.mark.parametrize("name, size", list(zip(NAMES, SIZES)))
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_group_sizes_unit_distinct_closed(name, size, dtype):
    g = Rotation.create_group(name, dtype=dtype)
    assert g.shape == (size,) and g.dtype == dtype
    q = g.as_quat()
    assert np.all(np.abs(np.linalg.norm(q.astype(np.float64), axis=-1) - 1) <= 4 * np.finfo(dtype).eps)
    d = g[:, None].distance(g[None, :])
    assert np.all(d[~np.eye(size, dtype=bool)] > 1e-3)  # distinct rotations
    prod = g[:, None] * g[None, :]
    nearest = prod[..., None].distance(g).min(axis=-1)
    assert nearest.max() < (1e-14 if dtype == np.float64 else 1e-6)  # closed under composition
    assert g[0] == Rotation.identity(dtype=dtype)


def test_polyhedra_and_prisms_are_invariant():
    ico = np.concatenate([np.roll(np.array([[0, s1, s2 * PHI] for s1 in (-1, 1) for s2 in (-1, 1)]), i, axis=1) for i in range(3)])
    cube = np.array(list(itertools.product([-1.0, 1.0], repeat=3)))
    tet = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], float)
    for name, pts in [("I", ico), ("O", cube), ("T", tet)]:
        for g in Rotation.create_group(name):
            assert _point_set_distance(g.apply(pts), pts) < 1e-14
    for n in range(1, 7):
        for k, axis in enumerate("xyz"):
            th = 2 * np.pi * np.arange(n) / n
            ring = np.stack([np.zeros(n), np.cos(th), np.sin(th)], axis=-1)
            prism = np.roll(np.concatenate([ring + [1, 0, 0], ring - [1, 0, 0]]), k, axis=1)
            pyramid = np.roll(np.concatenate([ring, [[1.0, 0, 0]]]), k, axis=1)
            for g in Rotation.create_group(f"D{n}", axis.upper()):
                assert _point_set_distance(g.apply(prism), prism) < 1e-14
            for g in Rotation.create_group(f"C{n}", axis):
                assert _point_set_distance(g.apply(pyramid), pyramid) < 1e-14


def test_groups_match_scipy():
    sp = pytest.importorskip("scipy.spatial.transform")
    for name in NAMES:
        ours = Rotation.create_group(name)
        theirs = Rotation.from_scipy(sp.Rotation.create_group(name))
        assert ours[:, None].distance(theirs[None, :]).min(axis=1).max() < 1e-14, name


@pytest.mark.parametrize("bad, exc", [("Q", ValueError), ("C0", ValueError), ("D", ValueError), ("I2", ValueError), ("", ValueError), (3, TypeError), (None, TypeError)])
def test_group_errors(bad, exc):
    with pytest.raises(exc, match="create_group"):
        Rotation.create_group(bad)
    with pytest.raises(ValueError, match="axis"):
        Rotation.create_group("C3", "w")


def test_reduce():
    g = Rotation.create_group("O")
    assert np.all(g.reduce(g).magnitude() < 1e-15)
    p = Rotation.from_rotvec([0, 0, np.radians(100)])
    red, li, ri = p.reduce(g, return_indices=True)
    assert abs(red.magnitude() - np.radians(10)) < 1e-14 and ri is None
    assert red.distance(g[li] * p) < 1e-15
    # batches keep their shape; both sides; indices are the choice
    r = Rotation.random((4, 5), rng=3)
    c3 = Rotation.create_group("C3")
    red, li, ri = r.reduce(g, c3, return_indices=True)
    assert red.shape == (4, 5) and li.shape == (4, 5) and ri.shape == (4, 5) and li.dtype == np.int64
    assert np.all(red.distance(g[li] * r * c3[ri]) < 1e-15)
    every = (g[:, None, None, None] * r[None, None] * c3[None, :, None, None]).magnitude()
    assert np.allclose(red.magnitude(), every.min(axis=(0, 1)), atol=1e-15)
    with pytest.raises(TypeError):
        r.reduce(g.astype(np.float32))


def test_pow():
    r = Rotation.random(6, rng=5)
    v = r.as_rotvec()
    for t in [-2.5, -1, -0.5, 0, 0.25, 1, 3]:
        assert np.all((r**t).distance(Rotation.from_rotvec(t * v)) < 1e-14)
        assert np.all(np.abs(np.linalg.norm((r**t).as_quat(), axis=-1) - 1) < 3e-16)
    assert np.all(r**1 == r) and np.all((r**-1) == r.inv())
    t = np.linspace(-1, 2, 6)
    assert np.all((r**t).distance(Rotation.from_rotvec(t[:, None] * v)) < 1e-14)  # batched exponents
    assert (r[0] ** t).shape == (6,) and (r[:, None] ** t[None, :]).shape == (6, 6)
    p = Rotation.from_rotvec([0, 0, np.radians(240)])
    assert abs((p**0.5).as_rotvec(degrees=True)[2] + 60) < 1e-12  # the principal root
    with pytest.raises(ValueError):
        r ** np.nan
    with pytest.raises(TypeError):
        pow(r, 2, 3)


def test_spline_secant_extrapolation_matches_scipy():
    sp = pytest.importorskip("scipy.spatial.transform")
    times = np.array([0.0, 1.0, 2.5, 3.0, 4.5])
    # Keys a few tenths of a radian apart: scipy solves for the knot rates by a fixed-point
    # iteration (at most 10 steps, to 1e-9) that stops short for widely separated keys (five
    # Haar-random keys gave jumps of the angular acceleration at its knots up to 2e-3 rad/s²,
    # ours 1e-8 at the finite difference used, and the two splines 1e-8 to 1e-4 apart).
    steps = 0.15 * Rotation.random(5, rng=12).as_rotvec()
    keys = Rotation.random(rng=11) * Rotation.from_rotvec(np.cumsum(steps, axis=0))
    ours = qk.RotationSpline(times, keys, start="secant", end="secant", extrapolate=True)
    theirs = sp.RotationSpline(times, keys.to_scipy())
    t = np.linspace(-1, 5.5, 131)
    r = ours(t)
    assert np.max(r.distance(Rotation.from_scipy(theirs(t)))) < 5e-11  # 7.7e-12 measured
    body = r.apply(ours(t, 1), inverse=True)
    assert np.max(np.abs(body - theirs(t, 1))) < 1e-10  # 1.7e-11 measured
    with pytest.raises(ValueError, match="outside"):
        qk.RotationSpline(times, keys)(5.0)
    # extrapolation continues the end cubics: two keys give constant-rate motion
    two = qk.RotationSpline([0.0, 1.0], Rotation.from_rotvec([[0, 0, 0], [0, 0, 1.0]]), start="secant", end="secant", extrapolate=True)
    assert np.allclose(two([-2.0, 3.0]).as_rotvec()[:, 2], [-2.0, 3.0], atol=1e-14)


def test_align_vectors_constrained_and_sensitivity():
    sp = pytest.importorskip("scipy.spatial.transform")
    rng = np.random.default_rng(4)
    truth = Rotation.random(rng=rng)
    b = rng.normal(size=(6, 3))
    a = truth.apply(b) + 1e-3 * rng.normal(size=(6, 3))
    w = rng.uniform(0.5, 2, 6)
    r, _ = Rotation.align_vectors(a, b, w)
    ours = Rotation.align_vectors_sensitivity(a, b, w, r)
    _, _, theirs = sp.Rotation.align_vectors(a, b, w, return_sensitivity=True)
    assert np.allclose(ours, theirs, rtol=1e-10, atol=0)
    winf = w.copy()
    winf[2] = np.inf
    rc, rssd = Rotation.align_vectors_constrained(a, b, winf, 2)
    sc, srssd = sp.Rotation.align_vectors(a, b, winf)
    assert rc.distance(Rotation.from_scipy(sc)) < 1e-13 and abs(rssd - srssd) < 1e-13
    d = rc.apply(b[2])
    assert np.allclose(d / np.linalg.norm(d), a[2] / np.linalg.norm(a[2]), atol=1e-15)
    with pytest.raises(ValueError):
        Rotation.align_vectors_constrained(a, b, None, 9)
    with pytest.raises(ValueError):
        Rotation.align_vectors_sensitivity([[1, 0, 0]] * 2, [[1, 0, 0]] * 2, None, Rotation.identity())
