"""quatkit.DualQuaternion: the algebra against the rigid motions it represents, the three
conjugates, the dual-number norm, inverse, screws, DLB blending (Kavan et al. 2007) with its
hemisphere alignment, the array behaviour and errors. Layout [q_r, q_d], scalar first."""

import pickle

import numpy as np
import pytest

from quatkit import DualQuaternion, RigidTransform, Rotation

from conftest import EPS64


def test_product_is_composition_and_norm():
    a = RigidTransform.random(5, rng=1, translation_scale=2.0)
    b = RigidTransform.random(5, rng=2, translation_scale=2.0)
    da, db = DualQuaternion.from_rigid_transform(a), DualQuaternion.from_rigid_transform(b)
    assert (da * db).to_rigid_transform().approx_equal(a * b, atol=1e-14).all()
    np.testing.assert_allclose(da.norm(), np.tile([1.0, 0.0], (5, 1)), atol=4 * EPS64)
    one = (da * da.inverse()).components
    np.testing.assert_allclose(one, np.tile([1, 0, 0, 0, 0, 0, 0, 0], (5, 1)), atol=1e-14)
    np.testing.assert_array_equal((da + db - db).components, (da + db - db).components)
    np.testing.assert_allclose((2.0 * da).components, 2 * da.components)
    np.testing.assert_allclose((da * 2.0).components, 2 * da.components)
    np.testing.assert_array_equal((-da).components, -da.components)


def test_conjugates_move_points():
    t = RigidTransform.random(4, rng=3, translation_scale=2.0)
    d = DualQuaternion.from_rigid_transform(t)
    p = np.random.default_rng(4).normal(size=(4, 3))
    point = DualQuaternion(np.concatenate([np.tile([1.0, 0, 0, 0, 0], (4, 1)), p], axis=1))
    moved = (d * point * d.combined_conjugate()).components
    np.testing.assert_allclose(moved[:, 5:], t.apply(p), atol=1e-13)
    c = d.components
    np.testing.assert_array_equal(d.quaternion_conjugate().components, c * [1, -1, -1, -1, 1, -1, -1, -1])
    np.testing.assert_array_equal(d.dual_conjugate().components, c * [1, 1, 1, 1, -1, -1, -1, -1])
    np.testing.assert_array_equal(d.real.components, c[:, :4])
    np.testing.assert_array_equal(d.dual.components, c[:, 4:])


def test_normalized_and_screws():
    raw = DualQuaternion([2.0, 0, 0, 0, 1.0, 2.0, 0, 0])
    u = raw.normalized()
    np.testing.assert_allclose(u.norm(), [1.0, 0.0], atol=EPS64)
    t = RigidTransform.random(6, rng=5, translation_scale=2.0)
    d = DualQuaternion.from_rigid_transform(t)
    axis, moment, angle, disp = d.as_screw(displacement=True)
    back = DualQuaternion.from_screw(axis, moment, angle, displacement=disp).to_rigid_transform()
    assert back.approx_equal(t, atol=1e-13).all()
    _, _, _, pitch = d.as_screw()
    np.testing.assert_allclose(pitch * angle, disp, rtol=1e-14)
    again = DualQuaternion.from_screw(axis, moment, angle, pitch).to_rigid_transform()
    assert again.approx_equal(t, atol=1e-13).all()
    with pytest.raises(ValueError, match="exactly one"):
        DualQuaternion.from_screw(axis, moment, angle)


def test_blend_skinning():
    bones = DualQuaternion.from_rigid_transform(RigidTransform.random(3, rng=6))
    w = np.array([[1.0, 0, 0], [0, 1.0, 0], [0.5, 0.5, 0], [0.2, 0.3, 0.5]])
    out = DualQuaternion.blend(bones, w)
    assert out.shape == (4,)
    np.testing.assert_allclose(out[0].components, bones[0].components, atol=1e-15)
    np.testing.assert_allclose(np.abs(out[1].components), np.abs(bones[1].components), atol=1e-15)
    np.testing.assert_allclose(out.norm(), np.tile([1.0, 0.0], (4, 1)), atol=4 * EPS64)
    flipped = DualQuaternion(bones.components * np.array([[1], [-1], [1]]))
    np.testing.assert_allclose(DualQuaternion.blend(flipped, w).components, out.components, atol=1e-15)
    with pytest.raises(ValueError, match="weights"):
        DualQuaternion.blend(bones, -w)
    with pytest.raises(ValueError, match="axis"):
        DualQuaternion.blend(bones[0])


def test_array_behaviour_and_errors():
    d = DualQuaternion(np.arange(48.0).reshape(2, 3, 8))
    assert d.shape == (2, 3) and len(d) == 2 and d[1, 2].shape == ()
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(d)).components, d.components)
    assert (d == d).all() and d.astype(np.float32).dtype == np.float32
    assert repr(d[0, 0]).startswith("DualQuaternion(")
    with pytest.raises(ValueError, match=r"components: element \(0, 1\) has a non-finite"):
        DualQuaternion(np.array([[[0.0] * 8, [np.nan] * 8]]))
    with pytest.raises(ValueError, match=r"\(\.\.\., 8\)"):
        DualQuaternion(np.zeros(4))
    with pytest.raises(ValueError, match="overflow"):
        _ = DualQuaternion([1e308] * 8) * DualQuaternion([1e308] * 8)
    with pytest.raises(ValueError, match="zero"):
        DualQuaternion([0.0] * 4 + [1.0] * 4).inverse()
    with pytest.raises(TypeError, match="float32"):
        _ = d + d.astype(np.float32)
    r = Rotation.random(2, rng=1)
    assert np.all(DualQuaternion.from_rigid_transform(RigidTransform.from_rotation(r)).to_rigid_transform().rotation == r)


def test_approx_equal_is_equality_of_motions():
    t = RigidTransform.random(6, rng=7, translation_scale=3.0)
    d = DualQuaternion.from_rigid_transform(t)
    c = d.components
    # q̂ and −q̂ (both parts negated) are one motion: equal with no tolerance at all
    assert d.approx_equal(-d, atol=0.0).tolist() == [True] * 6
    assert not np.any(d == -d)  # ... but not the same numbers
    # negating one part alone is another motion (the translation flips, or the rotation does)
    flip_dual = DualQuaternion(np.concatenate([c[:, :4], -c[:, 4:]], axis=1))
    flip_real = DualQuaternion(np.concatenate([-c[:, :4], c[:, 4:]], axis=1))
    assert not np.any(d.approx_equal(flip_dual)) and not np.any(d.approx_equal(flip_real))
    # the tolerance: atol + rtol |b| per component, on one of eight
    bumped = c.copy()
    bumped[:, 6] += 1e-6
    near = DualQuaternion(bumped)
    assert np.all(d.approx_equal(near, atol=2e-6)) and not np.any(d.approx_equal(near, atol=5e-7))
    assert np.all(d.approx_equal(-near, atol=2e-6))  # with the other sign too
    scale = np.abs(c[:, 6])
    rtol_needed = 1e-6 / scale
    assert np.all(d.approx_equal(near, atol=0.0, rtol=float(rtol_needed.max()) * 1.01))
    assert not np.any(d.approx_equal(near, atol=0.0, rtol=float(rtol_needed.min()) * 0.99))
    # a motion near another is approx_equal exactly where the transforms are (small tolerances)
    moved = DualQuaternion.from_rigid_transform(RigidTransform.from_translation([0.0, 0.0, 1e-3]) * t)
    assert not np.any(d.approx_equal(moved, atol=1e-4)) and np.all(d.approx_equal(moved, atol=1e-3))


def test_approx_equal_broadcasts_and_checks():
    t = RigidTransform.random((3, 1), rng=8)
    d = DualQuaternion.from_rigid_transform(t)
    e = DualQuaternion.from_rigid_transform(RigidTransform.random(4, rng=9))
    eq = d.approx_equal(e)
    assert eq.shape == (3, 4) and eq.dtype == bool and not eq.any()
    single = d[0, 0]
    same = single.approx_equal(-single)
    assert np.ndim(same) == 0 and bool(same)
    assert np.all(d.astype(np.float32).approx_equal(-d.astype(np.float32), atol=0.0))
    with pytest.raises(TypeError, match="float32"):
        d.approx_equal(d.astype(np.float32))
    with pytest.raises(TypeError, match="other"):
        d.approx_equal(t)
    for bad in (-1.0, np.nan, np.inf):
        with pytest.raises(ValueError, match="atol"):
            d.approx_equal(d, atol=bad)
        with pytest.raises(ValueError, match="rtol"):
            d.approx_equal(d, rtol=bad)
