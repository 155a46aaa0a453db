"""float32 stays float32 end to end, with float32 tolerances."""

import numpy as np
import pytest

import quatkit
from quatkit import Quaternion, Rotation

from conftest import EPS32, random_unit, same_rotation_quats


@pytest.fixture
def q32(rng):
    return random_unit(rng, 500, np.float32)


def test_every_output_is_float32(q32, rng):
    r = Rotation.from_quat(q32)
    assert r.dtype == np.float32
    v = rng.standard_normal((500, 3)).astype(np.float32)
    outputs = [
        r.as_quat(), r.as_matrix(), r.as_rotvec(), r.as_axis_angle()[0], r.as_axis_angle()[1], r.apply(v),
        r.magnitude(), r.distance(r.inv()), r.distance(r, metric="chordal"), r.quaternion.components,
    ]
    for o in outputs:
        assert o.dtype == np.float32, o.dtype
    for rr in [r * r, r.inv(), r.renormalized(), quatkit.slerp(r, r.inv(), np.float32(0.3)),
               quatkit.nlerp(r, r.inv(), 0.3), quatkit.lerp(r, r, 0.3), Rotation.from_matrix(r.as_matrix()),
               Rotation.from_rotvec(r.as_rotvec()), Rotation.random(3, rng=1, dtype=np.float32),
               Rotation.identity(2, dtype=np.float32), r[3:7], Rotation.concatenate([r, r])]:
        assert rr.dtype == np.float32
    q = Quaternion(q32)
    for qq in [q * q, q + 1.0, 2.0 * q, q / 3.0, q ** 0.5, q.exp(), q.log(), q.conj(), q.inverse(), -q, q.normalized()]:
        assert qq.dtype == np.float32
    assert q.norm().dtype == np.float32 and q.dot(q).dtype == np.float32


def test_single_float32_scalars_stay_float32():
    q = Quaternion(1, 2, 3, 4, dtype=np.float32)
    assert type(q.w) is np.float32 and type(abs(q)) is np.float32
    r = Rotation.from_quat(q)
    assert type(r.magnitude()) is np.float32
    assert r.apply([1.0, 0.0, 0.0]).dtype == np.float32, "a Python list adopts the rotation's precision"
    assert r.apply(np.array([1, 0, 0])).dtype == np.float32, "so does an integer array"


def test_float32_accuracy(q32, rng):
    r32 = Rotation.from_quat(q32)
    r64 = Rotation.from_quat(q32.astype(np.float64))
    v = rng.standard_normal((500, 3)).astype(np.float32)
    tol = 8 * EPS32
    np.testing.assert_allclose(r32.as_matrix(), r64.as_matrix(), atol=tol)
    np.testing.assert_allclose(r32.apply(v), r64.apply(v.astype(np.float64)), atol=tol * np.abs(v).max() * 2)
    back = Rotation.from_matrix(r32.as_matrix()).as_quat()
    assert np.max(same_rotation_quats(back, q32)) < tol
    np.testing.assert_allclose(r32.magnitude(), r64.magnitude(), atol=1e-3)  # angle near 0 is ill-conditioned in f32 input
    m = (r32 * r32).as_quat().astype(np.float64)
    m64 = (r64 * r64).as_quat()
    assert np.max(np.abs(m - m64)) < tol


def test_astype_round_trip(q32):
    r = Rotation.from_quat(q32)
    r64 = r.astype(np.float64)
    assert r64.dtype == np.float64
    # a Rotation is unit to 2 ulp of its own dtype: in float64 the float32 data is renormalised,
    # so the way back may differ by an ulp of float32 (the same rotation to float32 rounding)
    assert np.all(np.abs(np.linalg.norm(r64.as_quat(), axis=-1) - 1) <= 2 * np.finfo(np.float64).eps)
    back = r64.astype(np.float32)
    np.testing.assert_allclose(back.as_quat(), r.as_quat(), rtol=0, atol=2 * np.finfo(np.float32).eps)
    assert np.max(back.astype(np.float64).distance(r64)) < 1e-6
    assert Quaternion(q32).astype("float64").dtype == np.float64


def test_float32_matrix_tolerance_is_float32():
    m = Rotation.from_rotvec(np.array([0.3, -0.2, 0.1], dtype=np.float32)).as_matrix()
    noisy = m + np.float32(5e-6)
    Rotation.from_matrix(noisy)  # inside float32's tolerance (1e-4)
    with pytest.raises(ValueError, match="not a rotation matrix"):
        Rotation.from_matrix(noisy.astype(np.float64))  # outside float64's (1e-6)
