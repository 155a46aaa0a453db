"""quatkit.compat.scipy.RigidTransform beyond scipy's own suite (make scipy-suite runs that): the
numbers are the native core's, bit for bit; dual quaternions are scipy's layout and sign;
mutation replaces the native object; scipy's objects are accepted; a Rotation composes on
either side."""

import copy
import pickle

import numpy as np
import pytest

import quatkit
from quatkit.compat.scipy import RigidTransform, Rotation


def random_transforms(shape=(), seed=0):
    rng = np.random.default_rng(seed)
    return RigidTransform.from_components(rng.standard_normal(shape + (3,)), Rotation.random(shape=shape, rng=seed))


def test_numbers_are_the_native_cores():
    a, b = random_transforms((4,), 1), random_transforms((4,), 2)
    na, nb = a.native, b.native
    assert isinstance(na, quatkit.RigidTransform)
    assert np.array_equal((a * b).as_matrix(), (na * nb).as_matrix())
    p = np.random.default_rng(3).standard_normal((4, 3))
    assert np.array_equal(a.apply(p), na.apply(p)) and np.array_equal(a.apply(p, inverse=True), na.apply(p, inverse=True))
    assert np.array_equal(a.as_exp_coords(), na.as_exp_coords())
    assert np.array_equal(a.inv().as_matrix(), na.inv().as_matrix())
    assert np.array_equal((a ** 0.3).as_matrix(), (na ** 0.3).as_matrix())
    xi = a.as_exp_coords()
    assert np.array_equal(RigidTransform.from_exp_coords(xi).as_matrix(), quatkit.RigidTransform.from_exp_coords(xi).as_matrix())
    t, r = a.as_components()
    assert isinstance(r, Rotation) and np.array_equal(t, na.translation) and np.all(r.native == na.rotation)
    assert RigidTransform.from_native(na).native is na
    with pytest.raises(TypeError, match="quatkit.RigidTransform"):
        RigidTransform.from_native(np.eye(4))


def test_dual_quaternions_are_scalar_last_with_scipys_sign():
    rng = np.random.default_rng(4)  # quaternions of either sign
    tf = RigidTransform.from_components(rng.standard_normal((50, 3)), Rotation.from_quat(rng.standard_normal((50, 4))))
    native = tf.native.as_dual_quat()  # [w, x, y, z, dw, dx, dy, dz]
    first = tf.as_dual_quat(scalar_first=True)
    last = tf.as_dual_quat()
    sign = np.where(np.all(first == native, axis=-1), 1.0, -1.0)
    assert np.array_equal(first, native * sign[:, None])  # the same numbers, up to the sign of q
    assert np.array_equal(last, first[:, [1, 2, 3, 0, 5, 6, 7, 4]])
    big = np.take_along_axis(first[:, :4], np.argmax(np.abs(first[:, :4]), axis=1)[:, None], axis=1)
    assert np.all(big > 0) and np.any(sign < 0)  # scipy's sign: the largest real component positive
    back = RigidTransform.from_dual_quat(last)
    assert np.allclose(back.as_matrix(), tf.as_matrix(), atol=1e-15)
    assert np.allclose(RigidTransform.from_dual_quat(first, scalar_first=True).as_matrix(), tf.as_matrix(), atol=1e-15)
    # scipy's normalisation: a zero real part is the identity rotation; the dual part stays
    zero = RigidTransform.from_dual_quat([0, 0, 0, 0, 0.5, 0.0, -1.0, 0.25])
    assert np.allclose(zero.as_matrix(), [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, -2], [0, 0, 0, 1]], atol=1e-15)


def test_mutation_replaces_the_native_object():
    tf = RigidTransform.from_translation(np.arange(12.0).reshape(4, 3))
    before = tf.native
    tf[1] = RigidTransform.from_exp_coords([0.0, 0.0, 0.5, 1.0, 0.0, 0.0])
    assert tf.native is not before and np.array_equal(before.translation[1], [3, 4, 5])  # native stays immutable
    assert np.allclose(tf[1].as_exp_coords(), [0, 0, 0.5, 1, 0, 0], atol=1e-15)
    tf[[0, 3]] = RigidTransform.identity()  # broadcast into a fancy index
    assert np.array_equal(tf.translation[[0, 3]], np.zeros((2, 3)))
    grid = RigidTransform.identity(shape=(2, 3))
    grid[1] = RigidTransform.from_translation([1.0, 2.0, 3.0])
    grid[...] = grid
    assert np.array_equal(grid.translation[1], [[1, 2, 3]] * 3) and not grid.translation[0].any()
    with pytest.raises(TypeError, match="value must be a RigidTransform"):
        tf[0] = Rotation.identity()


def test_copy_false_shares_the_callers_matrix():
    m = np.eye(4)
    tf = RigidTransform(m, normalize=False, copy=False)
    m[:3, 3] = [1.0, 2.0, 3.0]  # the caller writes: the transform sees it, as scipy's does
    assert np.array_equal(tf.apply([0.0, 0.0, 0.0]), [1, 2, 3]) and np.array_equal(tf.translation, [1, 2, 3])
    assert type(tf.as_matrix()) is np.ndarray and tf.as_matrix() is not m
    ms = np.tile(np.eye(4), (2, 1, 1))
    tfs = RigidTransform(ms, normalize=False, copy=False)
    tfs[1] = RigidTransform.from_translation([0.0, 0.0, 5.0])  # writes into the caller's array
    assert ms[1, 2, 3] == 5.0
    own = RigidTransform(m, normalize=False)  # copy=True: a snapshot
    m[0, 3] = 9.0
    assert own.translation[0] == 1.0 and tf.translation[0] == 9.0
    assert pickle.loads(pickle.dumps(tf)).translation[0] == 9.0


def test_rotation_composes_on_either_side():
    r = Rotation.from_rotvec([[0.1, -0.4, 1.0], [0.0, 0.3, 0.2]])
    tf = random_transforms((2,), 5)
    p = np.array([0.3, -2.0, 1.5])
    assert np.allclose((r * tf).apply(p), r.apply(tf.apply(p)), atol=1e-14)
    assert np.allclose((tf * r).apply(p), tf.apply(r.apply(p)), atol=1e-14)
    assert isinstance(r * tf, RigidTransform) and isinstance(tf * r, RigidTransform)
    assert np.array_equal((r * tf).as_matrix(), (RigidTransform.from_rotation(r) * tf).as_matrix())
    with pytest.raises(ValueError, match="Cannot broadcast"):
        Rotation.identity(3) * tf
    with pytest.raises(TypeError):
        tf * 2.0


def test_scipy_objects_are_accepted():
    sp = pytest.importorskip("scipy.spatial.transform")
    s = sp.RigidTransform.from_exp_coords([[0.1, 0.2, 0.3, 1.0, -1.0, 2.0], [0.0, -1.0, 0.5, 0.0, 0.0, 1.0]])
    c = RigidTransform.from_exp_coords([[0.3, 0.0, 0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.2, 1.0, 1.0, 1.0]])
    expect = (sp.RigidTransform.from_matrix(c.as_matrix()) * s).as_matrix()
    assert np.allclose((c * s).as_matrix(), expect, atol=1e-14)
    assert np.allclose((s * c).as_matrix(), (s * sp.RigidTransform.from_matrix(c.as_matrix())).as_matrix(), atol=1e-14)
    assert len(RigidTransform.concatenate([c, s])) == 4
    sr = sp.Rotation.from_rotvec([0.0, 0.5, 0.0])
    assert np.allclose(RigidTransform.from_rotation(sr).as_matrix()[:3, :3], sr.as_matrix(), atol=1e-15)
    assert np.allclose(RigidTransform.from_components([1, 2, 3], sr).translation, [1, 2, 3])
    # the same numbers as scipy's, to rounding, for what scipy computes
    assert np.allclose(c.as_exp_coords(), sp.RigidTransform.from_matrix(c.as_matrix()).as_exp_coords(), atol=1e-15)
    assert np.allclose(c.as_dual_quat(), sp.RigidTransform.from_matrix(c.as_matrix()).as_dual_quat(), atol=1e-15)


def test_scipy_errors_and_messages():
    with pytest.raises(ValueError, match=r"last row of transformation matrix \(1,\) to be exactly \[0, 0, 0, 1\]"):
        m = np.tile(np.eye(4), (3, 1, 1))
        m[1, 3, 0] = 0.5
        RigidTransform.from_matrix(m)
    with pytest.raises(ValueError, match="Non-positive determinant"):
        RigidTransform.from_matrix(np.diag([1.0, -1.0, 1.0, 1.0]))
    with pytest.raises(TypeError, match="Expected `rotation` to be a `Rotation` instance"):
        RigidTransform.from_components([0, 0, 0], np.eye(3))
    with pytest.raises(ValueError, match=r"Expected `exp_coords` to have shape \(\.\.\., 6\)"):
        RigidTransform.from_exp_coords([1.0, 2.0])
    with pytest.raises(ValueError, match=r"Expected `dual_quat` to have shape \(\.\.\., 8\)"):
        RigidTransform.from_dual_quat(np.zeros(7))
    tf = RigidTransform.identity(2)
    with pytest.raises(ValueError, match="operands could not be broadcast together"):
        tf.apply(np.zeros((3, 3)))
    with pytest.raises(TypeError, match="Single transform is not iterable"):
        iter(RigidTransform.identity()).__next__()
    with pytest.raises(ValueError, match="Expected `weights` to match transform shape"):
        tf.mean(weights=[1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="out of bounds for transform"):
        tf.mean(axis=2)
    with pytest.raises(ValueError, match="Array exponent must be a scalar"):
        tf ** np.array([1.0, 2.0])


def test_projection_precision_and_containers():
    skewed = np.eye(4)
    skewed[0, 1] = 1e-3  # not a rotation: projected onto the nearest, as scipy does
    tf = RigidTransform.from_matrix(skewed)
    r = tf.as_matrix()[:3, :3]
    assert np.allclose(r @ r.T, np.eye(3), atol=1e-15)
    assert np.array_equal(RigidTransform.from_matrix(skewed).as_matrix(), RigidTransform(skewed, normalize=False).as_matrix())
    f32 = RigidTransform.from_matrix(np.eye(4, dtype=np.float32))
    assert f32.as_matrix().dtype == np.float32 and f32.apply([1.0, 2.0, 3.0]).dtype == np.float32
    assert (f32 * f32).as_matrix().dtype == np.float32
    many = random_transforms((3, 2), 6)
    assert many.shape == (3, 2) and len(many) == 3 and many[1].shape == (2,) and many[1][0].single
    assert many[1, 0].shape == (2, 2)  # scipy's tuple index: rows 1 and 0
    assert np.array_equal(pickle.loads(pickle.dumps(many)).as_matrix(), many.as_matrix())
    assert copy.deepcopy(many).native is many.native  # immutable inside: shared safely
    assert [t.shape for t in many] == [(2,)] * 3
    assert repr(RigidTransform.identity()).startswith("RigidTransform.from_matrix(array([[1., 0., 0., 0.],")
    m = many.mean(axis=0)
    assert m.shape == (2,) and np.allclose(m.translation, many.translation.mean(axis=0), atol=1e-15)
    assert np.array_equal(many._matrix, many.as_matrix())
