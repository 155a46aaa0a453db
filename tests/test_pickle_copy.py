"""Pickling, copy, NumPy interop."""

import copy
import pickle

import numpy as np

from quatkit import Quaternion, Rotation


def test_pickle_rotations_bit_exact():
    for r in [Rotation.random(rng=1), Rotation.random((3, 2), rng=2), Rotation.random(4, rng=3, dtype=np.float32)]:
        for proto in range(2, pickle.HIGHEST_PROTOCOL + 1):
            back = pickle.loads(pickle.dumps(r, protocol=proto))
            assert isinstance(back, Rotation)
            assert back.shape == r.shape and back.dtype == r.dtype
            np.testing.assert_array_equal(back.as_quat(), r.as_quat())


def test_pickle_quaternions():
    for q in [Quaternion(1, 2, 3, 4), Quaternion(np.arange(24.0).reshape(2, 3, 4)), Quaternion(1, 2, 3, 4, dtype=np.float32)]:
        back = pickle.loads(pickle.dumps(q))
        assert back.shape == q.shape and back.dtype == q.dtype
        assert np.all(back == q)


def test_copy_and_deepcopy():
    r = Rotation.random(5, rng=1)
    for c in [copy.copy(r), copy.deepcopy(r)]:
        np.testing.assert_array_equal(c.as_quat(), r.as_quat())
    q = Quaternion(1, 2, 3, 4)
    assert copy.deepcopy([q])[0] == q


def test_numpy_interop():
    q = Quaternion(np.arange(8.0).reshape(2, 4))
    a = np.asarray(q)
    assert a.shape == (2, 4) and not a.flags.writeable
    assert np.array(q).flags.writeable
    assert np.asarray(q, dtype=np.float32).dtype == np.float32
    s = q * np.float64(2.0)
    assert isinstance(s, Quaternion)
    s = np.float64(2.0) * q
    assert isinstance(s, Quaternion)
    np.testing.assert_array_equal(s.components, 2 * np.arange(8.0).reshape(2, 4))
