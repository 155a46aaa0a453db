"""The shared mpmath reference vectors (testdata/vectors.json), the same the Rust tests read.

Every reference X comes with X_lo = double(exact − X), so the true error of a result c is
(c − X) − X_lo. Bounds are in units of eps = 2^-52, scaled as the Rust accuracy tests scale
them (by the size of the result or of the inputs).
"""

import numpy as np
import pytest

import quatkit
from quatkit import Quaternion, Rotation

from conftest import EPS64 as EPS


def arrays(vectors, section, *names):
    cases = vectors[section]
    assert cases, section
    return [np.array([c[n] for c in cases], dtype=np.float64) for n in names]


def err(computed, ref, lo):
    return (np.asarray(computed, np.float64) - ref) - lo


def norm(x):
    """Row norms that neither overflow nor underflow (inputs reach 1e±300)."""
    x = np.asarray(x, np.float64)
    m = np.abs(x).max(axis=-1)
    safe = np.where(m > 0, m, 1.0)
    return m * np.sqrt(np.sum((x / safe[..., None]) ** 2, axis=-1))


def test_hamilton(vectors):
    a, b, ab, lo = arrays(vectors, "hamilton", "a", "b", "ab", "ab_lo")
    got = (Quaternion(a) * Quaternion(b)).components
    scale = norm(a) * norm(b)
    assert np.all(err(got, ab, lo)[scale == 0] == 0)
    e = norm(err(got, ab, lo))[scale > 0] / norm(a)[scale > 0] / norm(b)[scale > 0]
    assert e.max() <= 4 * EPS, e.max() / EPS
    np.testing.assert_array_equal(got[:16], ab[:16])  # the 16 basis products are exact


def test_norm(vectors):
    q, n, lo = arrays(vectors, "norm", "q", "norm", "norm_lo")
    got = Quaternion(q).norm()
    nz = n > 0
    e = np.abs(err(got, n, lo))[nz] / n[nz]
    assert e.max() <= 2 * EPS, e.max() / EPS
    assert np.all(got[~nz] == 0)


def test_exp(vectors):
    q, x, lo = arrays(vectors, "exp", "q", "exp", "exp_lo")
    got = Quaternion(q).exp().components
    scale = np.linalg.norm(x, axis=-1) * (1 + np.linalg.norm(q[:, 1:], axis=-1))
    e = np.linalg.norm(err(got, x, lo), axis=-1) / scale
    assert e.max() <= 8 * EPS, e.max() / EPS


def test_ln(vectors):
    q, x, lo = arrays(vectors, "ln", "q", "ln", "ln_lo")
    got = Quaternion(q).log().components
    e = np.linalg.norm(err(got, x, lo), axis=-1) / np.maximum(np.linalg.norm(x, axis=-1), np.finfo(float).tiny)
    assert e.max() <= 8 * EPS, e.max() / EPS


def test_axis_angle(vectors):
    axis, angle, q, lo = arrays(vectors, "axis_angle", "axis", "angle", "q", "q_lo")
    got = Rotation.from_axis_angle(axis, angle).as_quat()
    e = np.linalg.norm(err(got, q, lo), axis=-1)
    assert e.max() <= 4 * EPS, e.max() / EPS


def test_quat_to_matrix(vectors):
    q, m, lo = arrays(vectors, "quat_to_matrix", "q", "m", "m_lo")
    got = Rotation.from_quat(q).as_matrix().reshape(-1, 9)
    e = np.abs(err(got, m, lo)).max(axis=-1)
    assert e.max() <= 8 * EPS, e.max() / EPS


def test_matrix_to_quat(vectors):
    m, q, lo = arrays(vectors, "matrix_to_quat", "m", "q", "q_lo")
    got = Rotation.from_matrix(m.reshape(-1, 3, 3)).as_quat(canonical=True)
    e = np.minimum(np.linalg.norm(err(got, q, lo), axis=-1), np.linalg.norm(err(-got, q, lo), axis=-1))
    assert e.max() <= 4 * EPS, e.max() / EPS


def test_rotvec_exp(vectors):
    v, q, lo = arrays(vectors, "rotvec_exp", "v", "q", "q_lo")
    got = Rotation.from_rotvec(v).as_quat()
    e = np.linalg.norm(err(got, q, lo), axis=-1)
    assert e.max() <= 4 * EPS, e.max() / EPS
    # the vector part keeps relative accuracy down to θ = 1e-300
    vn = norm(q[:, 1:])
    nz = vn > 0
    rel = norm(err(got[:, 1:], q[:, 1:], lo[:, 1:]))[nz] / vn[nz]
    assert rel.max() <= 8 * EPS, rel.max() / EPS


def test_rotvec_log(vectors):
    q, v, lo = arrays(vectors, "rotvec_log", "q", "v", "v_lo")
    got = Rotation.from_quat(q).as_rotvec()
    n = np.linalg.norm(v, axis=-1)
    e = np.linalg.norm(err(got, v, lo), axis=-1)
    at_pi = np.abs(n - np.pi) < 1e-12  # θ = π: v and −v are the same rotation
    e[at_pi] = np.minimum(e[at_pi], np.linalg.norm(err(-got, v, lo), axis=-1)[at_pi])
    nz = n > 0
    rel = e[nz] / n[nz]
    assert rel.max() <= 8 * EPS, rel.max() / EPS


def test_slerp(vectors):
    q0, q1, h, q, lo = arrays(vectors, "slerp", "q0", "q1", "h", "q", "q_lo")
    got = quatkit.slerp(Rotation.from_quat(q0), Rotation.from_quat(q1), h).as_quat()
    e = np.minimum(np.linalg.norm(err(got, q, lo), axis=-1), np.linalg.norm(err(-got, q, lo), axis=-1))
    assert e.max() <= 16 * EPS, e.max() / EPS


def test_angle_between(vectors):
    q0, q1, a, lo = arrays(vectors, "angle_between", "q0", "q1", "angle", "angle_lo")
    got = Rotation.from_quat(q0).distance(Rotation.from_quat(q1))
    e = np.abs(err(got, a, lo))
    # The inputs are unit quaternions rounded to doubles, so normalising each one moves it
    # by up to about eps/2: that bounds the absolute accuracy any method can reach. Beyond
    # it the error is relative (no cancellation: 4 atan2(|q - p|, |q + p|)).
    assert np.all(e <= 16 * EPS * a + EPS), (e - 16 * EPS * a).max() / EPS
    assert np.all(e[:5] == 0), "identical rotations are at distance 0"


def test_apply(vectors):
    q, p, pr, lo = arrays(vectors, "apply", "q", "p", "p_rot", "p_rot_lo")
    got = Rotation.from_quat(q).apply(p)
    e = norm(err(got, pr, lo)) / norm(p)
    assert e.max() <= 8 * EPS, e.max() / EPS


@pytest.mark.parametrize("section", ["hamilton", "quat_to_matrix", "apply"])
def test_float32_against_the_references(vectors, section):
    """float32 results against the same references, to float32 tolerances."""
    eps32 = np.finfo(np.float32).eps
    if section == "hamilton":
        a, b, ab = arrays(vectors, section, "a", "b", "ab")
        keep = (np.abs(a).max(-1) < 1e15) & (np.abs(b).max(-1) < 1e15) & (np.abs(a).max(-1) > 1e-15) & (np.abs(b).max(-1) > 1e-15)
        a32, b32 = a[keep].astype(np.float32), b[keep].astype(np.float32)
        got = (Quaternion(a32) * Quaternion(b32)).components
        assert got.dtype == np.float32
        ref = (Quaternion(a32.astype(float)) * Quaternion(b32.astype(float))).components
        e = np.linalg.norm(got - ref, axis=-1) / (np.linalg.norm(a32, axis=-1).astype(float) * np.linalg.norm(b32, axis=-1))
        assert e.max() <= 4 * eps32
    elif section == "quat_to_matrix":
        q, m = arrays(vectors, section, "q", "m")
        got = Rotation.from_quat(q.astype(np.float32)).as_matrix().reshape(-1, 9)
        assert got.dtype == np.float32
        assert np.abs(got - m).max() <= 8 * eps32
    else:
        q, p, pr = arrays(vectors, section, "q", "p", "p_rot")
        keep = (np.abs(p).max(-1) < 1e30) & (np.abs(p).max(-1) > 1e-30)
        got = Rotation.from_quat(q[keep].astype(np.float32)).apply(p[keep].astype(np.float32))
        assert got.dtype == np.float32
        e = np.linalg.norm(got - pr[keep], axis=-1) / np.linalg.norm(p[keep], axis=-1)
        assert e.max() <= 16 * eps32
