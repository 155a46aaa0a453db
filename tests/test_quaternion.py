"""quatkit.Quaternion: construction, attributes, the algebra, broadcasting."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from quatkit import Quaternion

from conftest import EPS64

one = Quaternion(1, 0, 0, 0)
i, j, k = Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0), Quaternion(0, 0, 0, 1)


def hamilton(a, b):
    """Reference product written out from the lecture's [s s' - v.v', v x v' + s v' + s' v]."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    s, v, s2, v2 = a[..., 0], a[..., 1:], b[..., 0], b[..., 1:]
    w = s * s2 - np.sum(v * v2, axis=-1)
    vec = np.cross(v, v2) + s[..., None] * v2 + s2[..., None] * v
    return np.concatenate([w[..., None], vec], axis=-1)


class TestConstruction:
    def test_four_numbers_make_one_quaternion(self):
        q = Quaternion(1, 2.5, -3, 4)
        assert q.shape == () and q.ndim == 0 and q.size == 1
        assert q.dtype == np.float64
        assert (q.w, q.x, q.y, q.z) == (1.0, 2.5, -3.0, 4.0)
        assert q.scalar == 1.0
        np.testing.assert_array_equal(q.vector, [2.5, -3, 4])
        np.testing.assert_array_equal(q.components, [1, 2.5, -3, 4])
        assert isinstance(q.w, float)

    def test_array_of_components(self, rng):
        a = rng.standard_normal((2, 3, 4))
        q = Quaternion(a)
        assert q.shape == (2, 3) and len(q) == 2 and q.size == 6
        np.testing.assert_array_equal(q.components, a)
        np.testing.assert_array_equal(q.w, a[..., 0])
        np.testing.assert_array_equal(q.z, a[..., 3])
        np.testing.assert_array_equal(q.vector, a[..., 1:])

    def test_input_is_copied_not_aliased(self, rng):
        a = rng.standard_normal((5, 4))
        q = Quaternion(a)
        a[0, 0] = 99.0
        assert q.components[0, 0] != 99.0
        assert a.flags.writeable, "the caller's array must stay writeable"

    def test_components_are_read_only_and_np_array_copies(self, rng):
        q = Quaternion(rng.standard_normal((5, 4)))
        with pytest.raises(ValueError):
            q.components[0, 0] = 1.0
        c = np.array(q)
        c[0, 0] = 123.0
        assert q.components[0, 0] != 123.0
        assert np.asarray(q).shape == (5, 4)

    def test_broadcast_w_x_y_z(self):
        q = Quaternion(np.arange(3.0), 0.0, np.array([[1.0], [2.0]]), 5)
        assert q.shape == (2, 3)
        np.testing.assert_array_equal(q.w, [[0, 1, 2], [0, 1, 2]])
        np.testing.assert_array_equal(q.y, [[1, 1, 1], [2, 2, 2]])
        np.testing.assert_array_equal(q.z, np.full((2, 3), 5.0))

    def test_real_number_is_a_real_quaternion(self):
        q = Quaternion(2.5)
        np.testing.assert_array_equal(q.components, [2.5, 0, 0, 0])

    def test_from_quaternion_and_dtype_argument(self):
        q = Quaternion(1, 2, 3, 4, dtype=np.float32)
        assert q.dtype == np.float32
        assert Quaternion(q).dtype == np.float32
        assert Quaternion(q, dtype=np.float64).dtype == np.float64
        assert Quaternion([[1, 2, 3, 4]], dtype="float32").dtype == np.float32

    def test_repr_round_trips(self, rng):
        q = Quaternion(1.5, -2, 0.1, 3e-300)
        assert repr(q) == "Quaternion(1.5, -2.0, 0.1, 3e-300)"
        assert eval(repr(q), {"Quaternion": Quaternion}) == q
        b = Quaternion(rng.standard_normal((2, 4)))
        assert repr(b).startswith("Quaternion(array(")


class TestAlgebra:
    def test_units_multiply_as_hamilton_said(self):
        minus_one = Quaternion(-1, 0, 0, 0)
        assert i * j == k and j * k == i and k * i == j
        assert j * i == -k and k * j == -i and i * k == -j
        assert i * i == minus_one and j * j == minus_one and k * k == minus_one
        assert i * j * k == minus_one

    @settings(max_examples=200, deadline=None)
    @given(hnp.arrays(np.float64, (2, 4), elements=st.floats(-1e3, 1e3)))
    def test_product_is_the_lecture_formula(self, a):
        got = (Quaternion(a[0]) * Quaternion(a[1])).components
        want = hamilton(a[0], a[1])
        scale = math.hypot(*a[0]) * math.hypot(*a[1])  # np.linalg.norm underflows below ~1e-154
        assert np.all(np.abs(got - want) <= 8 * EPS64 * scale)

    def test_batch_product_matches_reference(self, rng):
        a, b = rng.standard_normal((100, 4)), rng.standard_normal((100, 4))
        got = (Quaternion(a) * Quaternion(b)).components
        np.testing.assert_allclose(got, hamilton(a, b), rtol=0, atol=1e-14)

    def test_addition_subtraction_commute_associate(self, rng):
        a, b, c = (Quaternion(rng.standard_normal(4)) for _ in range(3))
        assert a + b == b + a
        np.testing.assert_allclose(((a + b) + c).components, (a + (b + c)).components, atol=1e-15)
        np.testing.assert_allclose((a - b + b).components, a.components, atol=1e-15)

    def test_reals_act_on_the_scalar_part(self):
        q = Quaternion(1, 2, 3, 4)
        assert q + 1 == Quaternion(2, 2, 3, 4)
        assert 1 + q == Quaternion(2, 2, 3, 4)
        assert q - 1 == Quaternion(0, 2, 3, 4)
        assert 10 - q == Quaternion(9, -2, -3, -4)
        assert q * 2 == Quaternion(2, 4, 6, 8) == 2 * q
        assert q / 2 == Quaternion(0.5, 1, 1.5, 2)
        assert 2 / Quaternion(0, 0, 2, 0) == Quaternion(0, 0, -1, 0)

    def test_real_arrays_broadcast(self):
        q = Quaternion(1, 2, 3, 4)
        r = q * np.array([1.0, 2.0, 3.0])
        assert r.shape == (3,)
        np.testing.assert_array_equal(r.components[2], [3, 6, 9, 12])
        r = np.array([1.0, 2.0]) * q  # NumPy defers to quatkit
        assert isinstance(r, Quaternion) and r.shape == (2,)
        r = q + [[1.0], [2.0]]
        assert r.shape == (2, 1)

    def test_conjugate_norm_inverse(self, rng):
        q = Quaternion(rng.standard_normal(4))
        qq = q * q.conj()
        np.testing.assert_allclose(qq.components, [q.norm() ** 2, 0, 0, 0], atol=1e-15)
        assert abs(q) == q.norm() == pytest.approx(np.linalg.norm(q.components), rel=1e-15)
        np.testing.assert_allclose((q * q.inverse()).components, [1, 0, 0, 0], atol=1e-15)
        np.testing.assert_allclose((q.inverse() * q).components, [1, 0, 0, 0], atol=1e-15)
        np.testing.assert_allclose(q.inverse().components, (q.conj() / q.norm() ** 2).components, rtol=1e-15)

    def test_conjugate_of_product_reverses(self, rng):
        q0, q1 = Quaternion(rng.standard_normal(4)), Quaternion(rng.standard_normal(4))
        np.testing.assert_allclose((q1 * q0).conj().components, (q0.conj() * q1.conj()).components, atol=1e-15)

    def test_norm_is_overflow_and_underflow_safe(self):
        assert Quaternion(1e-200, 0, 0, 0).norm() == 1e-200
        assert Quaternion(1e200, 1e200, 0, 0).norm() == pytest.approx(math.sqrt(2) * 1e200, rel=1e-15)

    def test_division_is_right_division(self, rng):
        a, b = Quaternion(rng.standard_normal(4)), Quaternion(rng.standard_normal(4))
        np.testing.assert_allclose((a / b * b).components, a.components, atol=1e-14)
        np.testing.assert_allclose((a / b).components, (a * b.inverse()).components, atol=1e-15)

    def test_normalized_and_dot(self, rng):
        a = rng.standard_normal((6, 4))
        q = Quaternion(a)
        np.testing.assert_allclose(q.normalized().norm(), 1.0, atol=1e-15)
        np.testing.assert_allclose(q.dot(q), np.sum(a * a, axis=-1), rtol=1e-15)
        assert q.dot(Quaternion(1, 0, 0, 0)).shape == (6,)

    def test_exp_log_pow(self, rng):
        q = Quaternion(0.3, -1.2, 0.4, 2.0)
        np.testing.assert_allclose(q.log().exp().components, q.components, atol=1e-15)
        assert Quaternion(2.0).exp() == Quaternion(math.exp(2.0))
        np.testing.assert_allclose((q ** 3).components, (q * q * q).components, rtol=1e-13)
        half = q ** 0.5
        np.testing.assert_allclose((half * half).components, q.components, atol=1e-14)
        ts = q ** np.array([0.0, 1.0, 2.0])
        assert ts.shape == (3,)
        np.testing.assert_allclose(ts[0].components, [1, 0, 0, 0], atol=1e-15)
        np.testing.assert_allclose(ts[2].components, (q * q).components, atol=1e-13)
        # the exp of a pure quaternion is the lecture's [cos θ, sin θ k̂]
        e = Quaternion(0, 0, 0, 0.5).exp()
        np.testing.assert_allclose(e.components, [math.cos(0.5), 0, 0, math.sin(0.5)], atol=1e-16)
        # ln of a negative real: documented branch
        np.testing.assert_allclose(Quaternion(-2.0).log().components, [math.log(2), math.pi, 0, 0])

    def test_equality_is_componentwise(self, rng):
        a = rng.standard_normal((4, 4))
        q = Quaternion(a)
        b = a.copy()
        b[2, 1] += 1.0
        np.testing.assert_array_equal(q == Quaternion(b), [True, True, False, True])
        np.testing.assert_array_equal(q != Quaternion(b), [False, False, True, False])
        assert Quaternion(1, 0, 0, 0) != Quaternion(-1, 0, 0, 0)
        assert (Quaternion(1, 2, 3, 4) == Quaternion(1, 2, 3, 4)) is True
        assert (Quaternion(1, 2, 3, 4) == "text") is False

    def test_unhashable(self):
        with pytest.raises(TypeError):
            hash(Quaternion(1, 0, 0, 0))


class TestBroadcasting:
    @pytest.mark.parametrize(
        "sa, sb, out",
        [((), (5,), (5,)), ((5,), (), (5,)), ((3, 1), (4,), (3, 4)), ((2, 1, 3), (4, 1), (2, 4, 3)), ((0,), (), (0,))],
    )
    def test_shapes(self, rng, sa, sb, out):
        a = rng.standard_normal(sa + (4,))
        b = rng.standard_normal(sb + (4,))
        got = Quaternion(a) * Quaternion(b)
        assert got.shape == out
        np.testing.assert_allclose(got.components.reshape(out + (4,)), hamilton(*np.broadcast_arrays(a, b)), atol=1e-14)

    def test_shapes_that_do_not_broadcast(self, rng):
        with pytest.raises(ValueError, match=r"\(3,\) and \(4,\) do not broadcast"):
            Quaternion(rng.standard_normal((3, 4))) + Quaternion(rng.standard_normal((4, 4)))

    def test_large_batch_runs_in_parallel_and_agrees(self, rng):
        n = 100_000  # above the parallel and GIL-release thresholds
        a, b = rng.standard_normal((n, 4)), rng.standard_normal((n, 4))
        got = (Quaternion(a) * Quaternion(b)).components
        np.testing.assert_allclose(got, hamilton(a, b), atol=1e-13)
