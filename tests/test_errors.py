"""Bad input: a ValueError / TypeError that names the problem and the first bad element."""

import numpy as np
import pytest

import quatkit
from quatkit import Quaternion, Rotation


class TestShapes:
    @pytest.mark.parametrize("shape", [(3,), (5, 3), (4, 5), ()])
    def test_quaternion_arrays_need_a_last_axis_of_4(self, shape):
        with pytest.raises(ValueError, match=r"expected an array of shape \(\.\.\., 4\), got shape"):
            Rotation.from_quat(np.zeros(shape) + 1)
        if shape:
            with pytest.raises(ValueError, match=r"\(\.\.\., 4\)"):
                Quaternion(np.ones(shape))

    def test_matrix_shape(self):
        with pytest.raises(ValueError, match=r"\(\.\.\., 3, 3\), got shape \(3, 4\)"):
            Rotation.from_matrix(np.eye(3, 4))

    def test_vector_shape(self):
        with pytest.raises(ValueError, match=r"vectors: expected an array of shape \(\.\.\., 3\), got shape \(4,\)"):
            Rotation.identity().apply([1.0, 2.0, 3.0, 4.0])
        with pytest.raises(ValueError, match=r"\(\.\.\., 3\)"):
            Rotation.from_rotvec(np.zeros((2, 2)))

    def test_broadcast_failures_name_the_shapes(self):
        with pytest.raises(ValueError, match=r"\(3,\) and \(4,\) do not broadcast"):
            Rotation.random(3, rng=1).apply(np.ones((4, 3)))
        with pytest.raises(ValueError, match="do not broadcast"):
            Rotation.random(3, rng=1) * Rotation.random(2, rng=1)
        with pytest.raises(ValueError, match="do not broadcast"):
            quatkit.slerp(Rotation.random(3, rng=1), Rotation.random(3, rng=2), [0.1, 0.2])

    def test_wrong_argument_count(self):
        with pytest.raises(TypeError, match="w, x, y, z"):
            Quaternion(1, 2)

    def test_bad_shape_argument(self):
        with pytest.raises(ValueError, match="negative"):
            Rotation.random(-1)
        with pytest.raises(TypeError, match="shape"):
            Rotation.identity("big")


class TestDtypes:
    def test_non_real_dtypes_are_type_errors(self):
        with pytest.raises(TypeError, match="complex"):
            Rotation.from_quat(np.ones(4, dtype=complex))
        with pytest.raises(TypeError, match="float16"):
            Quaternion(np.ones(4, dtype=np.float16))
        with pytest.raises(TypeError):
            Rotation.from_quat(["a", "b", "c", "d"])
        with pytest.raises(TypeError):
            Rotation.from_quat(np.array([object()] * 4))

    def test_integers_are_converted(self):
        r = Rotation.from_quat(np.array([0, 0, 0, 2]))
        assert r.dtype == np.float64
        np.testing.assert_array_equal(r.as_quat(), [0, 0, 0, 1])

    def test_mixing_precisions_is_a_type_error(self):
        r32, r64 = Rotation.random(3, rng=1, dtype=np.float32), Rotation.random(3, rng=1)
        with pytest.raises(TypeError, match="cannot combine float32 and float64"):
            r32 * r64
        with pytest.raises(TypeError, match="float64 array for float32 data"):
            r32.apply(np.ones((3, 3)))
        with pytest.raises(TypeError, match="float32 array for float64 data"):
            r64.apply(np.ones((3, 3), dtype=np.float32))
        with pytest.raises(TypeError, match="cannot combine"):
            Quaternion(1, 2, 3, 4) + Quaternion(1, 2, 3, 4, dtype=np.float32)
        with pytest.raises(TypeError, match="cannot combine"):
            quatkit.slerp(r32, r64, 0.5)
        with pytest.raises(TypeError):
            quatkit.slerp(r32, r32, np.array([0.5]))  # a float64 t for float32 rotations

    def test_operands_of_the_wrong_kind(self):
        with pytest.raises(TypeError):
            Rotation.identity() * Quaternion(1, 0, 0, 0)
        with pytest.raises(TypeError):
            Rotation.identity() * 2.0
        with pytest.raises(TypeError):
            Quaternion(1, 0, 0, 0) + "x"
        with pytest.raises(TypeError):
            Quaternion(1, 0, 0, 0) * Rotation.identity()
        with pytest.raises(TypeError, match="expected a Rotation"):
            Rotation.identity().distance(Quaternion(1, 0, 0, 0))
        with pytest.raises(TypeError, match="rng"):
            Rotation.random(rng="seed")
        with pytest.raises(TypeError, match="dtype"):
            Rotation.identity(dtype=np.int32)


class TestValues:
    def test_zero_quaternion_names_the_element(self):
        q = np.ones((3, 4))
        q[1] = 0
        with pytest.raises(ValueError, match=r"from_quat: quat: element 1: the quaternion is zero"):
            Rotation.from_quat(q)
        q = np.ones((2, 3, 4))
        q[1, 2] = 0
        with pytest.raises(ValueError, match=r"element \(1, 2\): .*zero"):
            Rotation.from_quat(q)
        with pytest.raises(ValueError, match="zero"):
            Rotation.from_quat([0.0, 0.0, 0.0, 0.0])

    def test_zero_in_a_large_batch_is_found_first(self):
        q = np.ones((200_000, 4))
        q[[150_000, 70_001]] = 0
        with pytest.raises(ValueError, match=r"element 70001: "):
            Rotation.from_quat(q)

    @pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
    def test_non_finite_input(self, bad):
        q = np.ones((4, 4))
        q[2, 3] = bad
        with pytest.raises(ValueError, match=r"element 2 has a non-finite component"):
            Rotation.from_quat(q)
        with pytest.raises(ValueError, match=r"element 2 has a non-finite"):
            Quaternion(q)
        with pytest.raises(ValueError, match="non-finite"):
            Quaternion(1.0, bad, 0.0, 0.0)
        v = np.ones((2, 5, 3))
        v[1, 4, 0] = bad
        with pytest.raises(ValueError, match=r"vectors: element \(1, 4\) has a non-finite"):
            Rotation.identity().apply(v)
        with pytest.raises(ValueError, match="non-finite"):
            Rotation.identity().apply([bad, 0.0, 0.0])
        m = np.tile(np.eye(3), (3, 1, 1))
        m[2, 1, 1] = bad
        with pytest.raises(ValueError, match=r"from_matrix: matrix: element 2: .*non-finite"):
            Rotation.from_matrix(m)
        with pytest.raises(ValueError, match="non-finite"):
            Rotation.from_rotvec([0.0, bad, 0.0])
        with pytest.raises(ValueError, match="non-finite"):
            Rotation.from_axis_angle([0.0, 0.0, 1.0], bad)
        with pytest.raises(ValueError, match="non-finite"):
            quatkit.slerp(Rotation.identity(), Rotation.identity(), bad)

    def test_non_rotation_matrices_name_the_element_and_the_fix(self):
        m = np.tile(np.eye(3), (4, 1, 1))
        m[3] = np.diag([1.0, 1.0, -1.0])  # a reflection
        with pytest.raises(ValueError, match=r"element 3: not a rotation matrix: det = -1.*orthogonalize=True"):
            Rotation.from_matrix(m)
        with pytest.raises(ValueError, match="not a rotation matrix"):
            Rotation.from_matrix(2 * np.eye(3))
        assert Rotation.from_matrix(2 * np.eye(3), orthogonalize=True).magnitude() < 1e-15
        with pytest.raises(ValueError, match="too far from any rotation"):
            Rotation.from_matrix(np.zeros((3, 3)), orthogonalize=True)

    def test_zero_axis(self):
        with pytest.raises(ValueError, match=r"element 1: .*axis is the zero vector"):
            Rotation.from_axis_angle([[1.0, 0, 0], [0, 0, 0]], 0.5)

    def test_quaternion_division_and_inverse_of_zero(self):
        q = Quaternion(np.array([[1.0, 0, 0, 0], [0, 0, 0, 0]]))
        with pytest.raises(ValueError, match=r"inverse: element 1: .*zero"):
            q.inverse()
        with pytest.raises(ValueError, match=r"element 1: .*zero"):
            Quaternion(1, 2, 3, 4) / q
        with pytest.raises(ValueError, match=r"division by zero"):
            Quaternion(1, 2, 3, 4) / 0
        with pytest.raises(ValueError, match=r"element 2: division: division by zero"):
            Quaternion(1, 2, 3, 4) / np.array([1.0, 2.0, 0.0])
        with pytest.raises(ValueError, match="zero"):
            Quaternion(0, 0, 0, 0).normalized()
        with pytest.raises(ValueError, match="zero"):
            1 / Quaternion(0, 0, 0, 0)

    def test_no_panic_on_odd_input(self):
        # empty batches are fine, not crashes
        assert Rotation.from_quat(np.zeros((0, 4))).shape == (0,)
        assert Rotation.random(0).apply(np.zeros((0, 3))).shape == (0, 3)
        assert Quaternion(np.zeros((0, 2, 4))).norm().shape == (0, 2)
        # non-contiguous and Fortran-ordered input is copied, not misread
        a = np.asfortranarray(np.arange(1.0, 25.0).reshape(6, 4))
        np.testing.assert_array_equal(Quaternion(a).components, a)
        b = np.arange(1.0, 49.0).reshape(6, 8)[:, ::2]
        np.testing.assert_array_equal(Quaternion(b).components, b)
        c = np.arange(1.0, 13.0).reshape(4, 3).astype(">f8")  # non-native byte order
        np.testing.assert_array_equal(Rotation.identity().apply(c), c)


def test_random_takes_numpy_integer_seeds():
    # np.int64 seeds are common (from np.arange, a config array): the same as the Python int
    a = Rotation.random(4, rng=np.int64(5))
    b = Rotation.random(4, rng=5)
    assert np.array_equal(a.as_quat(), b.as_quat())
    with pytest.raises(TypeError, match="rng"):
        Rotation.random(rng=1.5)
