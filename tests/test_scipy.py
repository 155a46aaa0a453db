"""Cross-checks against scipy.spatial.transform.Rotation (a test dependency only).

scipy stores quaternions scalar last and uses active rotations with the same composition
order: (r1 * r0).apply(v) == r1.apply(r0.apply(v)). Where the conventions agree the results
agree to 1e-15.
"""

import numpy as np
import pytest

import quatkit
from quatkit import Rotation

sp = pytest.importorskip("scipy.spatial.transform")
SR = sp.Rotation

N = 2000


def xyzw(q):
    return np.concatenate([q[..., 1:], q[..., :1]], axis=-1)


def wxyz(q):
    return np.concatenate([q[..., 3:], q[..., :3]], axis=-1)


@pytest.fixture
def pair(rng):
    q = rng.standard_normal((N, 4))
    return Rotation.from_quat(q), SR.from_quat(xyzw(q))


def test_quaternions_agree(pair):
    ours, theirs = pair
    np.testing.assert_allclose(ours.as_quat(scalar_first=False), theirs.as_quat(), atol=1e-15)
    np.testing.assert_allclose(ours.as_quat(canonical=True), wxyz(theirs.as_quat(canonical=True)), atol=1e-15)


def test_matrices_agree(pair):
    ours, theirs = pair
    np.testing.assert_allclose(ours.as_matrix(), theirs.as_matrix(), atol=1e-15)


def test_from_matrix_agrees(pair):
    _, theirs = pair
    m = theirs.as_matrix()
    ours = Rotation.from_matrix(m)
    np.testing.assert_allclose(ours.as_quat(canonical=True), wxyz(SR.from_matrix(m).as_quat(canonical=True)), atol=1e-15)


def test_apply_agrees(pair, rng):
    ours, theirs = pair
    v = rng.standard_normal((N, 3))
    np.testing.assert_allclose(ours.apply(v), theirs.apply(v), atol=1e-15 * 8)
    np.testing.assert_allclose(ours.apply(v, inverse=True), theirs.apply(v, inverse=True), atol=1e-15 * 8)
    np.testing.assert_allclose(ours[0].apply(v), theirs[0].apply(v), atol=1e-15 * 8)


def test_composition_agrees(pair, rng):
    ours, theirs = pair
    o2, t2 = ours[::-1], theirs[::-1]
    np.testing.assert_allclose((ours * o2).as_quat(scalar_first=False), (theirs * t2).as_quat(), atol=1e-15)
    v = rng.standard_normal(3)
    np.testing.assert_allclose((ours * o2).apply(v), ours.apply(o2.apply(v)), atol=1e-14)


def test_rotvec_agrees(pair, rng):
    ours, theirs = pair
    np.testing.assert_allclose(ours.as_rotvec(), theirs.as_rotvec(), atol=1e-15 * 4)
    v = rng.uniform(-2, 2, (N, 3))
    np.testing.assert_allclose(Rotation.from_rotvec(v).as_quat(scalar_first=False), SR.from_rotvec(v).as_quat(), atol=1e-15)
    np.testing.assert_allclose(Rotation.from_rotvec(v, degrees=True).as_matrix(), SR.from_rotvec(v, degrees=True).as_matrix(), atol=1e-15)


def test_magnitude_inverse_agree(pair):
    ours, theirs = pair
    np.testing.assert_allclose(ours.magnitude(), theirs.magnitude(), atol=1e-15 * 4)
    np.testing.assert_allclose(ours.inv().as_matrix(), theirs.inv().as_matrix(), atol=1e-15)


def test_slerp_agrees(pair):
    ours, theirs = pair
    a, b = ours[0], ours[1]
    t = np.linspace(0, 1, 9)
    key = SR.concatenate([theirs[0], theirs[1]])
    want = sp.Slerp([0, 1], key)(t)
    got = quatkit.slerp(a, b, t)
    # scipy takes the path from key 0 to key 1 as stored; ours is the shortest path
    np.testing.assert_allclose(got.as_matrix(), want.as_matrix(), atol=1e-14)


def test_round_trip_through_scipy(pair):
    ours, theirs = pair
    back = Rotation.from_scipy(theirs)
    np.testing.assert_allclose(back.as_quat(), ours.as_quat(), atol=1e-16)
    s = ours.to_scipy()
    assert isinstance(s, SR)
    np.testing.assert_allclose(s.as_matrix(), ours.as_matrix(), atol=1e-15)
    one = Rotation.random(rng=1).to_scipy()
    assert one.single
    with pytest.raises(TypeError, match="scipy"):
        Rotation.from_scipy(np.eye(3))


def test_rigid_transforms_round_trip_through_scipy():
    ours = quatkit.RigidTransform.random((3, 2), rng=4, translation_scale=5.0)
    theirs = ours.to_scipy()
    assert isinstance(theirs, sp.RigidTransform)
    # the same transforms: matrices agree, and scipy applies them as quatkit does
    np.testing.assert_allclose(theirs.as_matrix(), ours.as_matrix(), atol=1e-14)
    flat = ours.reshape(6)
    p = np.random.default_rng(2).normal(size=(6, 3))
    np.testing.assert_allclose(flat.to_scipy().apply(p), flat.apply(p), atol=1e-13)
    # back through the components: translations exactly, quaternions to rounding (up to q = -q)
    back = quatkit.RigidTransform.from_scipy(theirs)
    assert back.shape == ours.shape
    np.testing.assert_array_equal(back.translation, ours.translation)
    assert np.all(back.rotation.distance(ours.rotation) < 1e-15)
    one = quatkit.RigidTransform.random(rng=1).to_scipy()
    assert one.single
    with pytest.raises(TypeError, match="RigidTransform.from_scipy: expected a scipy.spatial.transform.RigidTransform"):
        quatkit.RigidTransform.from_scipy(np.eye(4))
