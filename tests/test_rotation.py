"""quatkit.Rotation: conversions, composition, apply, distances, random, interpolation."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import quatkit
from quatkit import Quaternion, Rotation

from conftest import EPS64, random_unit, same_rotation_quats

PI = math.pi

quats = hnp.arrays(np.float64, 4, elements=st.floats(-1, 1)).filter(lambda q: np.linalg.norm(q) > 1e-3)
vec3 = hnp.arrays(np.float64, 3, elements=st.floats(-1e3, 1e3))


def rodrigues(axis, theta, p):
    """The lecture's p' = cθ p + sθ k̂ × p + vθ (k̂·p) k̂."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    p = np.asarray(p, float)
    return math.cos(theta) * p + math.sin(theta) * np.cross(k, p) + (1 - math.cos(theta)) * np.dot(k, p) * k


def lecture_matrix(q):
    s, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - s * z), 2 * (x * z + s * y)],
        [2 * (x * y + s * z), 1 - 2 * (x * x + z * z), 2 * (y * z - s * x)],
        [2 * (x * z - s * y), 2 * (y * z + s * x), 1 - 2 * (x * x + y * y)],
    ])


class TestQuaternionConversion:
    def test_from_quat_normalises(self):
        r = Rotation.from_quat([2.0, 0, 0, 0])
        np.testing.assert_array_equal(r.as_quat(), [1, 0, 0, 0])
        r = Rotation.from_quat(np.array([[0.0, 3.0, 0.0, 4.0]]))
        np.testing.assert_allclose(r.as_quat(), [[0, 0.6, 0, 0.8]], rtol=1e-16)
        assert r.shape == (1,)

    def test_scalar_last_layout(self):
        r = Rotation.from_quat([0.0, 0.0, 1.0, 1.0], scalar_first=False)  # [x, y, z, w]
        np.testing.assert_allclose(r.as_quat(), [math.sqrt(0.5), 0, 0, math.sqrt(0.5)], rtol=1e-15)
        np.testing.assert_allclose(r.as_quat(scalar_first=False), [0, 0, math.sqrt(0.5), math.sqrt(0.5)], rtol=1e-15)

    def test_constructor_and_quaternion_input(self):
        q = Quaternion(0, 0, 0, 2)
        r = Rotation(q)
        np.testing.assert_array_equal(r.as_quat(), [0, 0, 0, 1])
        assert isinstance(r.quaternion, Quaternion)
        assert r.quaternion == Quaternion(0, 0, 0, 1)

    def test_canonical(self):
        r = Rotation.from_quat([[-0.6, 0.0, 0.8, 0.0], [0.0, 0.0, -1.0, 0.0], [0.6, 0.0, 0.8, 0.0]])
        c = r.as_quat(canonical=True)
        np.testing.assert_allclose(c, [[0.6, 0, -0.8, 0], [0, 0, 1, 0], [0.6, 0, 0.8, 0]], atol=1e-16)
        np.testing.assert_allclose(r.as_quat()[0], [-0.6, 0, 0.8, 0])

    def test_as_quat_is_a_writable_copy(self):
        r = Rotation.random(5, rng=1)
        a = r.as_quat()
        a[:] = 0
        assert np.all(r.magnitude() >= 0) and np.all(np.linalg.norm(r.as_quat(), axis=-1) > 0.99)


class TestMatrix:
    def test_matrix_is_the_lecture_formula(self, rng):
        q = random_unit(rng, 50)
        m = Rotation.from_quat(q).as_matrix()
        assert m.shape == (50, 3, 3)
        want = np.array([lecture_matrix(x) for x in q])
        np.testing.assert_allclose(m, want, atol=4e-16)

    def test_round_trip_and_half_turns(self, rng):
        q = random_unit(rng, 200)
        back = Rotation.from_matrix(Rotation.from_quat(q).as_matrix()).as_quat()
        assert np.max(same_rotation_quats(back, q)) < 1e-15
        half = Rotation.from_matrix([[-1.0, 0, 0], [0, -1, 0], [0, 0, 1]])
        np.testing.assert_array_equal(half.as_quat(), [0, 0, 0, 1])

    def test_matrices_compose_like_rotations(self, rng):
        r0, r1 = Rotation.random(rng=1), Rotation.random(rng=2)
        np.testing.assert_allclose((r1 * r0).as_matrix(), r1.as_matrix() @ r0.as_matrix(), atol=1e-15)

    def test_non_rotation_rejected_unless_orthogonalized(self):
        noisy = np.array([[1.0, 1e-3, 0.0], [-1e-3, 1.0, 0.0], [0.0, 0.0, 1.001]])
        with pytest.raises(ValueError, match="not a rotation matrix.*orthogonalize=True"):
            Rotation.from_matrix(noisy)
        r = Rotation.from_matrix(noisy, orthogonalize=True)
        assert r.magnitude() == pytest.approx(1e-3, rel=1e-6)

    def test_orthogonalize_finds_the_nearest_rotation(self, rng):
        r = Rotation.random(20, rng=3)
        m = r.as_matrix() + 1e-4 * rng.standard_normal((20, 3, 3))
        near = Rotation.from_matrix(m, orthogonalize=True)
        # the polar factor of m, via SVD
        u, _, vt = np.linalg.svd(m)
        polar = u @ vt
        np.testing.assert_allclose(near.as_matrix(), polar, atol=1e-12)


class TestAxisAngleRotvec:
    def test_from_axis_angle_is_cos_sin(self):
        r = Rotation.from_axis_angle([0, 0, 2.0], PI / 3)
        np.testing.assert_allclose(r.as_quat(), [math.cos(PI / 6), 0, 0, math.sin(PI / 6)], atol=1e-16)
        d = Rotation.from_axis_angle([0, 0, 1.0], 60.0, degrees=True)
        assert d.approx_equal(r, atol=1e-15)

    def test_axis_angle_broadcast(self):
        r = Rotation.from_axis_angle([[1.0, 0, 0], [0, 1.0, 0]], np.array([[0.1], [0.2], [0.3]]))
        assert r.shape == (3, 2)
        np.testing.assert_allclose(r.magnitude(), [[0.1, 0.1], [0.2, 0.2], [0.3, 0.3]], rtol=1e-15)

    def test_as_axis_angle(self, rng):
        axis, angle = Rotation.from_axis_angle([0.0, -3.0, 0.0], 0.5).as_axis_angle()
        np.testing.assert_allclose(axis, [0, -1, 0], atol=1e-16)
        assert angle == pytest.approx(0.5, rel=1e-15)
        axes, angles = Rotation.random((4, 5), rng=1).as_axis_angle(degrees=True)
        assert axes.shape == (4, 5, 3) and angles.shape == (4, 5)
        assert np.all((angles >= 0) & (angles <= 180))
        np.testing.assert_allclose(np.linalg.norm(axes, axis=-1), 1.0, atol=1e-15)
        axis, angle = Rotation.identity().as_axis_angle()
        np.testing.assert_array_equal(axis, [1, 0, 0])
        assert angle == 0.0

    @settings(max_examples=100, deadline=None)
    @given(vec3.filter(lambda v: np.linalg.norm(v) < PI - 1e-6))
    def test_rotvec_round_trip(self, v):
        back = Rotation.from_rotvec(v).as_rotvec()
        assert np.linalg.norm(back - v) <= 1e-15 * (1 + np.linalg.norm(v))

    def test_rotvec_tiny_and_degrees(self):
        r = Rotation.from_rotvec([1e-300, 0, 0])
        np.testing.assert_array_equal(r.as_quat(), [1.0, 5e-301, 0, 0])
        np.testing.assert_array_equal(r.as_rotvec(), [1e-300, 0, 0])
        d = Rotation.from_rotvec([0, 90.0, 0], degrees=True)
        np.testing.assert_allclose(d.as_rotvec(degrees=True), [0, 90, 0], rtol=1e-14)
        np.testing.assert_allclose(d.as_rotvec(), [0, PI / 2, 0], rtol=1e-15)


class TestApply:
    @settings(max_examples=200, deadline=None)
    @given(quats, vec3)
    def test_apply_is_rodrigues_and_the_matrix(self, q, p):
        r = Rotation.from_quat(q)
        axis, theta = r.as_axis_angle()
        got = r.apply(p)
        tol = 1e-14 * (1 + np.linalg.norm(p))
        assert np.linalg.norm(got - rodrigues(axis, theta, p)) <= tol
        assert np.linalg.norm(got - r.as_matrix() @ p) <= tol
        assert np.linalg.norm(r.apply(got, inverse=True) - p) <= tol

    def test_apply_equals_sandwich_with_zero_scalar_part(self, rng):
        r = Rotation.random(rng=4)
        p = rng.standard_normal(3)
        q = r.quaternion
        sandwich = q * Quaternion(0.0, *p) * q.conj()
        assert abs(sandwich.w) < 1e-15
        np.testing.assert_allclose(sandwich.vector, r.apply(p), atol=1e-15)

    @pytest.mark.parametrize("inverse", [False, True])
    def test_one_vector_in_any_form_is_the_batch_answer(self, inverse):
        # one rotation and one vector take a fast path: lists, tuples and float64 arrays of
        # any strides give the batch kernel's value, and bad values still get its errors
        r = Rotation.from_rotvec([0.3, -1.2, 2.0])
        expected = r.apply(np.array([[1.0, -2.0, 0.5]] * 20), inverse=inverse)[0]
        strided = np.array([1.0, 9.0, -2.0, 9.0, 0.5, 9.0])[::2]
        readonly = np.array([1.0, -2.0, 0.5])
        readonly.flags.writeable = False
        for v in ([1.0, -2.0, 0.5], (1.0, -2.0, 0.5), np.array([1.0, -2.0, 0.5]), strided, readonly, [1, -2, 0.5]):
            got = r.apply(v, inverse=inverse)
            assert got.shape == (3,) and got.dtype == np.float64
            np.testing.assert_array_equal(got, expected)
        with pytest.raises(ValueError, match=r"Rotation.apply: vectors: has a non-finite component \(NaN or infinity\): \[1.0, NaN, 0.5\]"):
            r.apply(np.array([1.0, np.nan, 0.5]), inverse=inverse)
        with pytest.raises(ValueError, match="beyond the largest float"):
            r.apply(np.array([1.7e308, 1.7e308, 1.7e308]), inverse=inverse)
        with pytest.raises(TypeError, match="float32"):
            r.apply(np.array([1.0, 2.0, 3.0], dtype=np.float32), inverse=inverse)

    @pytest.mark.parametrize(
        "rshape, vshape, out",
        [((), (3,), (3,)), ((), (7, 3), (7, 3)), ((7,), (3,), (7, 3)), ((7,), (7, 3), (7, 3)), ((3, 1), (4, 3), (3, 4, 3)), ((2,), (0, 1, 3), (0, 2, 3))],
    )
    def test_broadcasting(self, rng, rshape, vshape, out):
        r = Rotation.random(rshape, rng=5)
        v = rng.standard_normal(vshape)
        got = r.apply(v)
        assert got.shape == out
        lead = out[:-1]
        m = np.broadcast_to(r.as_matrix(), lead + (3, 3))
        want = np.einsum("...ij,...j->...i", m, np.broadcast_to(v, out))
        np.testing.assert_allclose(got, want, atol=1e-14)
        if out[0] > 0 and rshape == (3, 1):
            np.testing.assert_allclose(got[2, 1], r[2, 0].apply(v[1]), atol=1e-15)

    def test_list_and_tuple_vectors(self):
        r = Rotation.from_axis_angle([0, 0, 1], PI / 2)
        np.testing.assert_allclose(r.apply([1, 0, 0]), [0, 1, 0], atol=3e-16)
        np.testing.assert_allclose(r.apply((1.0, 0.0, 0.0)), [0, 1, 0], atol=3e-16)
        np.testing.assert_allclose(r.apply([[1, 0, 0], [0, 1, 0]]), [[0, 1, 0], [-1, 0, 0]], atol=3e-16)


class TestComposition:
    def test_order_is_q0_first_then_q1(self, rng):
        q0 = Rotation.from_axis_angle([1, 0, 0], PI / 2)
        q1 = Rotation.from_axis_angle([0, 0, 1], PI / 2)
        p = np.array([0.0, 1.0, 0.0])
        np.testing.assert_allclose((q1 * q0).apply(p), q1.apply(q0.apply(p)), atol=1e-16)
        np.testing.assert_allclose((q1 * q0).apply(p), [0, 0, 1], atol=1e-15)

    def test_batch_composition_broadcasts(self):
        a, b = Rotation.random((3, 1), rng=1), Rotation.random(4, rng=2)
        c = a * b
        assert c.shape == (3, 4)
        np.testing.assert_allclose(c[1, 2].as_quat(), (a[1, 0] * b[2]).as_quat(), atol=1e-16)

    def test_inverse_and_identity(self):
        r = Rotation.random(10, rng=3)
        e = r * r.inv()
        np.testing.assert_allclose(e.magnitude(), 0.0, atol=1e-15)
        assert Rotation.identity(10).approx_equal(e).all()
        assert Rotation.identity().shape == () and Rotation.identity((2, 3)).shape == (2, 3)

    def test_composition_does_not_drift(self):
        # every product is renormalised (first order, q (3 - |q|^2) / 2): no drift to undo
        step = Rotation.from_rotvec([0.1, 0.2, 0.3])
        r = Rotation.identity()
        for _ in range(2000):
            r = step * r
        assert abs(r.quaternion.norm() - 1) <= 2 * EPS64
        assert abs(r.renormalized().quaternion.norm() - 1) <= 2 * EPS64


class TestDistances:
    def test_angle_and_chordal(self):
        a = Rotation.random(rng=1)
        b = a * Rotation.from_rotvec([1e-8, 0, 0])
        assert a.distance(b) == pytest.approx(1e-8, rel=1e-7)
        c = Rotation.from_axis_angle([0, 1, 0], 2.0) * a
        assert a.distance(c) == pytest.approx(2.0, rel=1e-14)
        assert a.distance(c, metric="chordal") == pytest.approx(2 * math.sin(0.5), rel=1e-14)
        minus = Rotation.from_quat(-a.as_quat())
        assert a.distance(minus) == 0.0 and a.distance(minus, metric="chordal") == 0.0
        assert a.approx_equal(minus)
        with pytest.raises(ValueError, match="unknown metric"):
            a.distance(b, metric="frobenius")

    def test_lecture_distance_is_min_of_two_norms(self, rng):
        q, p = random_unit(rng, 100), random_unit(rng, 100)
        d = Rotation.from_quat(q).distance(Rotation.from_quat(p), metric="chordal")
        np.testing.assert_allclose(d, same_rotation_quats(q, p), atol=1e-15)
        assert np.all(d <= math.sqrt(2) + 1e-15)

    def test_approx_equal_tolerance(self):
        a = Rotation.identity()
        b = Rotation.from_rotvec([1e-6, 0, 0])
        assert not a.approx_equal(b)
        assert a.approx_equal(b, atol=2e-6)
        assert a.approx_equal(b, atol=1e-4, degrees=True)


class TestRandom:
    def test_seeded_and_shapes(self):
        a, b = Rotation.random((4, 5), rng=7), Rotation.random((4, 5), rng=7)
        np.testing.assert_array_equal(a.as_quat(), b.as_quat())
        assert not np.array_equal(a.as_quat(), Rotation.random((4, 5), rng=8).as_quat())
        assert Rotation.random().shape == () and Rotation.random(3).shape == (3,)
        np.testing.assert_allclose(np.linalg.norm(a.as_quat(), axis=-1), 1, atol=1e-15)

    def test_numpy_generator(self):
        g1, g2 = np.random.default_rng(5), np.random.default_rng(5)
        a = Rotation.random(10, rng=g1)
        np.testing.assert_array_equal(a.as_quat(), Rotation.random(10, rng=g2).as_quat())
        assert not np.array_equal(a.as_quat(), Rotation.random(10, rng=g1).as_quat()), "the generator advanced"

    def test_uniform_angle_distribution(self):
        # Haar measure: the angle has CDF (θ − sin θ)/π. Kolmogorov–Smirnov at n = 200k.
        n = 200_000
        th = np.sort(Rotation.random(n, rng=11).magnitude())
        cdf = (th - np.sin(th)) / PI
        ks = np.max(np.abs(cdf - np.arange(1, n + 1) / n))
        assert ks < 1.63 / math.sqrt(n), f"KS statistic {ks}: not Haar-uniform"  # 1% level
        # and the axes are isotropic
        axes, _ = Rotation.random(n, rng=12).as_axis_angle()
        assert np.all(np.abs(axes.mean(axis=0)) < 5 / math.sqrt(n))


class TestContainer:
    def test_indexing_slicing_len_iter(self):
        r = Rotation.random((6, 2), rng=1)
        q = r.as_quat()
        assert len(r) == 6
        np.testing.assert_array_equal(r[2].as_quat(), q[2])
        np.testing.assert_array_equal(r[-1, 1].as_quat(), q[-1, 1])
        assert r[-1, 1].shape == ()
        np.testing.assert_array_equal(r[1:5:2].as_quat(), q[1:5:2])
        np.testing.assert_array_equal(r[..., 0].as_quat(), q[..., 0, :])
        np.testing.assert_array_equal(r[[0, 3]].as_quat(), q[[0, 3]])
        mask = np.array([True, False, True, False, False, True])
        np.testing.assert_array_equal(r[mask].as_quat(), q[mask])
        items = list(r)
        assert len(items) == 6 and items[3].shape == (2,)
        np.testing.assert_array_equal(items[3].as_quat(), q[3])
        one = list(Rotation.random(3, rng=2))
        assert all(x.shape == () for x in one)

    def test_index_errors(self):
        r = Rotation.random(3, rng=1)
        with pytest.raises(IndexError):
            r[3]
        with pytest.raises(IndexError):
            r[0, 0]
        with pytest.raises(IndexError, match="too many indices"):
            Rotation.identity()[0]  # as for a 0-d array
        with pytest.raises(TypeError, match="len"):
            len(Rotation.identity())
        with pytest.raises(TypeError):
            iter(Rotation.identity())

    def test_concatenate(self):
        a, b = Rotation.random(3, rng=1), Rotation.random(rng=2)
        c = Rotation.concatenate([a, b, a])
        assert c.shape == (7,)
        np.testing.assert_array_equal(c[3].as_quat(), b.as_quat())
        np.testing.assert_array_equal(c[4:].as_quat(), a.as_quat())
        with pytest.raises(ValueError):
            Rotation.concatenate([Rotation.random((2, 2), rng=1), Rotation.random((2, 3), rng=1)])
        with pytest.raises(TypeError):
            Rotation.concatenate([a, Quaternion(1, 0, 0, 0)])

    def test_reshape_and_repr(self):
        r = Rotation.random(6, rng=1)
        assert r.reshape(2, 3).shape == (2, 3) and r.reshape((3, -1)).shape == (3, 2)
        assert r[0].reshape(()).shape == ()
        assert repr(Rotation.identity()).startswith("Rotation.from_quat(array([1.")
        assert Rotation.identity().single and not r.single


class TestInterpolation:
    def test_slerp_endpoints_and_constant_speed(self):
        a = Rotation.random(rng=1)
        b = Rotation.from_rotvec([0.0, 0.0, 2.0]) * a
        t = np.linspace(0, 1, 11)
        s = quatkit.slerp(a, b, t)
        assert s.shape == (11,)
        assert s[0].approx_equal(a, atol=1e-15) and s[-1].approx_equal(b, atol=1e-14)
        steps = s[1:].distance(s[:-1])
        np.testing.assert_allclose(steps, 0.2, rtol=1e-13)

    def test_slerp_is_the_power_form(self, rng):
        a, b = Rotation.random(rng=2), Rotation.random(rng=3)
        q0, q1 = a.quaternion, b.quaternion
        if q0.dot(q1) < 0:
            q1 = -q1
        for h in [0.0, 0.3, 0.5, 1.0]:
            lit = Rotation((q1 * q0.conj()) ** h * q0)
            assert quatkit.slerp(a, b, h).distance(lit) < 1e-14

    def test_lerp_is_not_constant_speed_but_nlerp_and_slerp_agree_on_ends(self):
        a = Rotation.identity()
        b = Rotation.from_rotvec([0, 0, 2.5])
        t = np.linspace(0, 1, 11)
        steps = quatkit.lerp(a, b, t)[1:].distance(quatkit.lerp(a, b, t)[:-1])
        assert steps.max() - steps.min() > 0.05
        n = quatkit.nlerp(a, b, t)
        assert n[0].approx_equal(a) and n[-1].approx_equal(b)

    def test_lerp_zero_blend_is_an_error(self):
        a = Rotation.from_quat([0.6, 0.0, 0.8, 0.0])  # exactly unit, so -a is exact too
        minus = Rotation.from_quat(-a.as_quat())
        assert (a.quaternion == -minus.quaternion) is True
        with pytest.raises(ValueError, match=r"lerp.*element 2.*q1 = -q0"):
            quatkit.lerp(a, minus, [0.0, 0.25, 0.5])
        assert quatkit.nlerp(a, minus, 0.5).approx_equal(a)
        assert quatkit.slerp(a, minus, 0.5).approx_equal(a)

    def test_broadcast_rotations_and_t(self):
        a, b = Rotation.random(4, rng=1), Rotation.random(4, rng=2)
        s = quatkit.slerp(a, b, np.array([[0.0], [0.5], [1.0]]))
        assert s.shape == (3, 4)
        assert s[0].approx_equal(a, atol=1e-15).all()
