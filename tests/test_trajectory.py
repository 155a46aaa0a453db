"""Trajectories end to end through the bindings: quatkit.Slerp, Squad, RotationSpline
(interp(t, order)), angular_velocity and integrate_angular_velocity.

The core measures most of this in Rust (crates/quatkit/tests/trajectory.rs); here the
Python calls are checked: shapes, dtypes, errors, and the measured properties again."""

import math

import numpy as np
import pytest

import quatkit as qk
from quatkit import Rotation

EPS = np.finfo(np.float64).eps
INTERPOLATORS = [qk.Slerp, qk.Squad, qk.RotationSpline]


def random_keys(rng, n=7, spread=1.0, dtype=np.float64):
    times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.3, 2.0, n - 1))])
    # a random walk, neighbours well under π apart
    steps = rng.normal(size=(n, 3)) * spread
    r = Rotation.from_rotvec(steps[0])
    keys = [r]
    for s in steps[1:]:
        r = Rotation.from_rotvec(s) * r
        keys.append(r)
    quats = np.stack([k.as_quat() for k in keys])
    return times.astype(dtype), Rotation.from_quat(quats.astype(dtype))


@pytest.fixture
def keyframes(rng):
    return random_keys(rng)


def test_public_names():
    for name in ["Slerp", "Squad", "RotationSpline", "Interpolator", "angular_velocity", "integrate_angular_velocity", "so3"]:
        assert name in qk.__all__ and hasattr(qk, name)
    for cls in INTERPOLATORS:
        assert issubclass(cls, qk.Interpolator)
        assert "order=0" in (cls.__doc__ or "") or "order=0" in (qk.Interpolator.__doc__ or "")


@pytest.mark.parametrize("cls", INTERPOLATORS)
def test_shapes_and_properties(cls, keyframes):
    times, keys = keyframes
    interp = cls(times, keys)
    assert len(interp) == len(times)
    np.testing.assert_array_equal(interp.times, times)
    assert interp.rotations.shape == (len(times),)
    assert interp.dtype == np.float64
    assert cls.__name__ in repr(interp)
    one = interp(0.5 * (times[0] + times[1]))
    assert isinstance(one, Rotation) and one.shape == ()
    grid = np.linspace(times[0], times[-1], 12).reshape(3, 4)
    assert interp(grid).shape == (3, 4)
    assert interp(grid, order=1).shape == (3, 4, 3)
    assert interp(grid, 2).shape == (3, 4, 3)
    assert interp(times[1], order=1).shape == (3,)
    assert interp(list(grid.ravel())).shape == (12,)
    assert interp(np.array([], dtype=np.float64)).shape == (0,)
    assert interp(np.array([], dtype=np.float64), 1).shape == (0, 3)


@pytest.mark.parametrize("cls", INTERPOLATORS)
def test_keys_reproduced(cls, rng):
    worst = 0.0
    for _ in range(20):
        times, keys = random_keys(rng, n=int(rng.integers(2, 12)), spread=1.2)
        interp = cls(times, keys)
        worst = max(worst, float(np.max(interp(times).distance(keys))))
        # one at a time as well (the scalar path)
        worst = max(worst, max(float(interp(t).distance(keys[i])) for i, t in enumerate(times)))
    assert worst <= 1e-15, worst


def test_slerp_constant_rate(keyframes):
    times, keys = keyframes
    s = qk.Slerp(times, keys)
    for i in range(len(times) - 1):
        a, b = times[i], times[i + 1]
        t = np.linspace(a, b, 201)
        r = s(t)
        steps = r[1:].distance(r[:-1]) / np.diff(t)
        expected = float(keys[i].distance(keys[i + 1])) / (b - a)
        assert np.max(np.abs(steps - expected)) <= 1e-9 * max(1.0, expected)
        w = s(t[:-1], order=1)
        # the rate is one constant vector on the segment, of norm Δ/h
        assert np.max(np.abs(w - w[0])) == 0.0
        assert abs(np.linalg.norm(w[0]) - expected) <= 1e-14 * max(1.0, expected)
        np.testing.assert_array_equal(s(t[1:-1], order=2), 0.0)


def test_slerp_world_frame_rate():
    # one segment about z from a non-trivial start: ω is Δ/h in the world frame
    r0 = Rotation.from_rotvec([0.4, -0.3, 0.2])
    r1 = Rotation.from_rotvec([0.0, 0.0, 0.9]) * r0
    s = qk.Slerp([0.0, 3.0], Rotation.concatenate([r0, r1]))
    np.testing.assert_allclose(s(1.3, order=1), [0.0, 0.0, 0.3], atol=1e-15)


def one_sided(interp, order):
    """For each interior knot: (value at nextafter(knot, -inf), value at the knot) = (left, right)."""
    knots = interp.times[1:-1]
    left = interp(np.nextafter(knots, -np.inf), order)
    right = interp(knots, order)
    return left, right


def test_spline_c2_at_every_knot(rng):
    worst = {0: 0.0, 1: 0.0, 2: 0.0}
    for _ in range(20):
        times, keys = random_keys(rng, n=int(rng.integers(3, 14)), spread=1.0)
        sp = qk.RotationSpline(times, keys)
        grid = np.linspace(times[0], times[-1], 2001)
        scale = {1: np.max(np.linalg.norm(sp(grid, 1), axis=-1)), 2: np.max(np.linalg.norm(sp(grid, 2), axis=-1))}
        l0, r0 = one_sided(sp, 0)
        worst[0] = max(worst[0], float(np.max(l0.distance(r0))))
        for order in (1, 2):
            l, r = one_sided(sp, order)
            worst[order] = max(worst[order], float(np.max(np.linalg.norm(l - r, axis=-1)) / scale[order]))
    assert worst[0] <= 1e-12
    assert worst[1] <= 1e-6 and worst[2] <= 1e-6, worst


def test_squad_is_c1_and_slerp_c0(rng):
    times, keys = random_keys(rng, n=8)
    grid = np.linspace(times[0], times[-1], 2001)
    sq = qk.Squad(times, keys)
    l, r = one_sided(sq, 1)
    scale = np.max(np.linalg.norm(sq(grid, 1), axis=-1))
    assert np.max(np.linalg.norm(l - r, axis=-1)) / scale <= 1e-6
    sl = qk.Slerp(times, keys)
    l, r = one_sided(sl, 1)
    assert np.min(np.linalg.norm(l - r, axis=-1)) > 1e-3  # Slerp's rate jumps at every knot


def test_spline_derivatives_match_finite_differences(keyframes):
    times, keys = keyframes
    sp = qk.RotationSpline(times, keys)
    # interior points of segments, away from knots
    t = np.sort(np.concatenate([(times[:-1] + times[1:]) / 2, times[:-1] + 0.3 * np.diff(times)]))
    h = 1e-5
    # ω from the rotations: Log(q(t+h) q(t−h)*) / 2h, world frame
    dq = (sp(t + h) * sp(t - h).inv()).as_rotvec() / (2 * h)
    w = sp(t, 1)
    assert np.max(np.abs(dq - w)) <= 1e-8 * max(1.0, np.abs(w).max())
    dw = (sp(t + h, 1) - sp(t - h, 1)) / (2 * h)
    a = sp(t, 2)
    assert np.max(np.abs(dw - a)) <= 1e-6 * max(1.0, np.abs(a).max())


def test_spline_boundary_conditions(keyframes):
    times, keys = keyframes
    natural = qk.RotationSpline(times, keys)
    np.testing.assert_allclose(natural(times[[0, -1]], 2), 0.0, atol=1e-12)
    w0, w1 = np.array([0.2, -0.5, 1.0]), np.array([0.0, 0.3, 0.0])
    clamped = qk.RotationSpline(times, keys, start=w0, end=("angular_velocity", w1))
    np.testing.assert_allclose(clamped(times[0], 1), w0, atol=1e-12)
    np.testing.assert_allclose(clamped(times[-1], 1), w1, atol=1e-12)
    a0 = [0.1, 0.0, -0.2]
    acc = qk.RotationSpline(times, keys, start=("angular_acceleration", a0), end="natural")
    np.testing.assert_allclose(acc(times[0], 2), a0, atol=1e-12)
    np.testing.assert_allclose(acc(times[-1], 2), 0.0, atol=1e-12)
    assert np.max(acc(times, 0).distance(keys)) <= 1e-15
    # two keys, natural ends: Slerp
    two = qk.RotationSpline(times[:2], keys[:2])
    t = np.linspace(times[0], times[1], 9)
    assert np.max(two(t).distance(qk.Slerp(times[:2], keys[:2])(t))) <= 1e-14


@pytest.mark.parametrize("cls", INTERPOLATORS)
def test_sign_flipped_keys_same_curve(cls, keyframes, rng):
    times, keys = keyframes
    q = keys.as_quat()
    flips = rng.choice([-1.0, 1.0], size=len(times))
    flips[0] = 1.0
    flipped = Rotation.from_quat(q * flips[:, None])
    assert not np.array_equal(flipped.as_quat(), q)  # really flipped
    a, b = cls(times, keys), cls(times, flipped)
    t = np.linspace(times[0], times[-1], 301)
    assert np.max(a(t).distance(b(t))) <= 1e-14
    for order in (1, 2):
        np.testing.assert_allclose(a(t, order), b(t, order), atol=1e-12)
    # the stored keys are sign-aligned: neighbours on the same side of the sphere
    k = b.rotations.as_quat()
    assert np.all(np.sum(k[1:] * k[:-1], axis=-1) >= 0)


@pytest.mark.parametrize("cls", INTERPOLATORS)
def test_errors(cls, keyframes):
    times, keys = keyframes
    interp = cls(times, keys)
    with pytest.raises(ValueError, match="strictly increasing"):
        cls(times[::-1].copy(), keys)
    repeated = times.copy()
    repeated[2] = repeated[1]
    with pytest.raises(ValueError, match=r"strictly increasing.*times\[2\]"):
        cls(repeated, keys)
    with pytest.raises(ValueError, match="time 1234.5 is outside the keyframe range"):
        interp(1234.5)
    with pytest.raises(ValueError, match=r"element 1: time -1 is outside"):
        interp([times[0], -1.0])
    with pytest.raises(ValueError, match="element 2"):
        interp(np.array([times[0], times[1], np.nan]))
    with pytest.raises(ValueError, match="order"):
        interp(times[0], order=3)
    with pytest.raises(ValueError):
        cls(times[:3], keys)  # count mismatch
    with pytest.raises(ValueError):
        cls(times[:1], keys[:1])  # one key
    with pytest.raises(ValueError, match=r"shape \(n,\)"):
        cls(times, keys[0])
    with pytest.raises(TypeError, match="Rotation"):
        cls(times, keys.as_quat())
    with pytest.raises(ValueError, match="1-d"):
        cls(times[None, :], keys)
    with pytest.raises(TypeError, match="float32"):
        interp(np.array([times[0]], dtype=np.float32))


def test_spline_boundary_errors(keyframes):
    times, keys = keyframes
    with pytest.raises(ValueError, match="start"):
        qk.RotationSpline(times, keys, start="clamped")
    with pytest.raises(ValueError, match="end"):
        qk.RotationSpline(times, keys, end=[1.0, 2.0])
    with pytest.raises(ValueError, match="non-finite"):
        qk.RotationSpline(times, keys, start=[np.nan, 0.0, 0.0])
    with pytest.raises(ValueError, match="angular_velocity"):
        qk.RotationSpline(times, keys, start=("jerk", [0.0, 0.0, 0.0]))


@pytest.mark.parametrize("cls", INTERPOLATORS)
def test_float32(cls, rng):
    times, keys = random_keys(rng, n=6)
    f32 = cls(times.astype(np.float32), keys.astype(np.float32))
    f64 = cls(times, keys)
    assert f32.dtype == np.float32 and f32.times.dtype == np.float32
    t = np.linspace(times[0], times[-1], 50)
    r32 = f32(t.astype(np.float32))
    assert r32.dtype == np.float32
    assert float(f32(float(t[3])).distance(f64(t[3]).astype(np.float32))) < 1e-5
    assert np.max(r32.astype(np.float64).distance(f64(t))) < 2e-5
    for order in (1, 2):
        w32 = f32(t.astype(np.float32), order)
        assert w32.dtype == np.float32
        w64 = f64(t, order)
        assert np.max(np.abs(w32 - w64)) <= 2e-3 * max(1.0, np.abs(w64).max())


# ---------------------------------------------------------------------------------------
# scipy cross-check


def test_against_scipy_rotation_spline(rng):
    """scipy's RotationSpline is the same construction (cubics in the rotation vector, C²)
    with its own end conditions, and its angular rates are in the body frame. Clamped with
    scipy's end rates (turned into the world frame), quatkit's spline solves the same
    problem: the curves, rates and accelerations agree. With natural ends they differ
    (scipy's end accelerations are not zero), but both go through the keys."""
    st = pytest.importorskip("scipy.spatial.transform")
    for _ in range(5):
        times, keys = random_keys(rng, n=int(rng.integers(3, 10)), spread=0.8)
        ss = st.RotationSpline(times, keys.to_scipy())
        t = np.linspace(times[0], times[-1], 401)
        ends_body = ss(times[[0, -1]], 1)
        ends_world = keys[[0, -1]].apply(ends_body)
        sp = qk.RotationSpline(times, keys, start=ends_world[0], end=ends_world[1])
        r = sp(t)
        # scipy solves its knot equations iteratively to ~1e-9; its own C² residual (the
        # jump of the acceleration at the knots) bounds how well the two can agree
        knots, left = times[1:-1], np.nextafter(times[1:-1], -np.inf)
        scipy_jump = float(np.max(np.abs(ss(left, 2) - ss(knots, 2))))
        our_jump = float(np.max(np.abs(sp(left, 2) - sp(knots, 2))))
        assert our_jump <= 1e-12 * max(1.0, float(np.abs(sp(t, 2)).max()))
        assert np.max(r.distance(Rotation.from_scipy(ss(t)))) <= 1e-10 + scipy_jump
        np.testing.assert_allclose(r.apply(sp(t, 1), inverse=True), ss(t, 1), atol=1e-9 + 10 * scipy_jump)
        np.testing.assert_allclose(r.apply(sp(t, 2), inverse=True), ss(t, 2), atol=1e-8 + 10 * scipy_jump)
        # natural ends: a different curve, the same keys
        nat = qk.RotationSpline(times, keys)
        assert np.max(nat(times).distance(Rotation.from_scipy(ss(times)))) <= 1e-12


# ---------------------------------------------------------------------------------------
# angular_velocity of samples


def test_angular_velocity_constant_rate_exact():
    w = np.array([0.3, -1.2, 0.5])
    t = np.array([0.0, 0.1, 0.25, 0.3, 0.7])
    r0 = Rotation.from_rotvec([0.2, 0.1, -0.4])
    world = Rotation.from_rotvec(t[:, None] * w) * r0
    np.testing.assert_allclose(qk.angular_velocity(world, t), np.tile(w, (5, 1)), atol=1e-13)
    body = r0 * Rotation.from_rotvec(t[:, None] * w)
    np.testing.assert_allclose(qk.angular_velocity(body, t, frame="body"), np.tile(w, (5, 1)), atol=1e-13)
    two = qk.angular_velocity(world[:2], t[:2])
    np.testing.assert_allclose(two, np.tile(w, (2, 1)), atol=1e-13)
    # signs of the samples do not matter
    flipped = Rotation.from_quat(-world.as_quat())
    np.testing.assert_allclose(qk.angular_velocity(flipped, t), np.tile(w, (5, 1)), atol=1e-13)


def test_angular_velocity_second_order(keyframes):
    times, keys = keyframes
    sp = qk.RotationSpline(times, keys)
    # one segment, sampled ever finer: error O(h²)
    a, b = times[2], times[3]
    errs = []
    for n in (20, 40, 80, 160):
        t = np.linspace(a, b, n + 1)
        est = qk.angular_velocity(sp(t), t)
        errs.append(np.max(np.abs(est - sp(t, 1))))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(orders > 1.8), (errs, orders)


def test_angular_velocity_errors(keyframes):
    times, keys = keyframes
    with pytest.raises(ValueError, match="frame"):
        qk.angular_velocity(keys, times, frame="space")
    with pytest.raises(ValueError):
        qk.angular_velocity(keys[:1], times[:1])
    with pytest.raises(ValueError):
        qk.angular_velocity(keys, times[:-1])
    with pytest.raises(ValueError, match="strictly increasing"):
        qk.angular_velocity(keys, times[::-1].copy())


# ---------------------------------------------------------------------------------------
# integrate_angular_velocity


def test_integrate_samples_exact(rng):
    """Piecewise-constant samples: the result is the product of the step exponentials."""
    n = 200
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.001, 0.05, n - 1))])
    w = rng.normal(size=(n, 3)) * 3
    r0 = Rotation.from_rotvec([0.5, -0.2, 1.0])
    for frame in ("world", "body"):
        got = qk.integrate_angular_velocity(w, t, initial=r0, frame=frame)
        assert got.shape == (n,)
        ref = [r0]
        for k in range(n - 1):
            step = Rotation.from_rotvec(w[k] * (t[k + 1] - t[k]))
            ref.append(step * ref[-1] if frame == "world" else ref[-1] * step)
        ref = Rotation.concatenate(ref)
        err = float(np.max(got.distance(ref)))
        assert err <= n * 4 * EPS, (frame, err)
    # one constant rate: the exact exponential
    one = qk.integrate_angular_velocity(np.tile([0.0, 0.0, 2.0], (3, 1)), [0.0, 1.0, 1.5])
    assert float(one[2].distance(Rotation.from_rotvec([0.0, 0.0, 3.0]))) <= 4 * EPS


def nasty_omega(t):
    # a rate whose direction turns: the axes do not commute
    return np.array([math.cos(2 * t), math.sin(3 * t), 0.5 + 0.3 * t])


@pytest.mark.parametrize("frame", ["world", "body"])
def test_integrate_callable_fourth_order(frame):
    T = 2.0
    ref = qk.integrate_angular_velocity(nasty_omega, [0.0, T], frame=frame, max_step=T / 4096)[1]
    errs = []
    ns = [8, 16, 32, 64]
    for n in ns:
        t = np.linspace(0.0, T, n + 1)
        errs.append(float(qk.integrate_angular_velocity(nasty_omega, t, frame=frame)[-1].distance(ref)))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(orders - 4) < 0.4), (errs, orders)
    # max_step subdivides: 1 interval with 64 steps == 64 intervals
    sub = qk.integrate_angular_velocity(nasty_omega, [0.0, T], frame=frame, max_step=T / 64)[1]
    assert float(sub.distance(qk.integrate_angular_velocity(nasty_omega, np.linspace(0, T, 65), frame=frame)[-1])) <= 1e-13


def test_integrate_recovers_spline(keyframes):
    """Integrating the spline's own angular velocity (world, and body) gives the spline back."""
    times, keys = keyframes
    sp = qk.RotationSpline(times, keys)
    # the knots are in the grid: no Magnus step straddles the jump of the spline's jerk
    t = np.union1d(np.linspace(times[0], times[-1], 41), times)
    world = qk.integrate_angular_velocity(lambda s: sp(s, 1), t, initial=sp(times[0]), max_step=0.005)
    assert float(np.max(world.distance(sp(t)))) <= 1e-9
    body = qk.integrate_angular_velocity(lambda s: sp(s).apply(sp(s, 1), inverse=True), t,
                                         initial=sp(times[0]), frame="body", max_step=0.005)
    assert float(np.max(body.distance(sp(t)))) <= 1e-9


def test_integrate_callable_exceptions_propagate():
    class Boom(Exception):
        pass

    exc = Boom("no data at this time")
    calls = []

    def omega(t):
        calls.append(t)
        if t > 0.5:
            raise exc
        return [0.0, 0.0, 1.0]

    with pytest.raises(Boom) as info:
        qk.integrate_angular_velocity(omega, np.linspace(0, 1, 5))
    assert info.value is exc
    assert calls and max(calls) > 0.5
    with pytest.raises(ZeroDivisionError):
        qk.integrate_angular_velocity(lambda t: [1 / 0, 0, 0], [0.0, 1.0])


def test_integrate_callable_results():
    # lists, tuples, integer arrays and arrays of the precision at hand are accepted
    for f in (lambda t: [0, 0, 1], lambda t: (0.0, 0.0, 1.0), lambda t: np.array([0, 0, 1]),
              lambda t: np.array([0.0, 0.0, 1.0])):
        r = qk.integrate_angular_velocity(f, [0.0, 0.5])
        assert float(r[1].distance(Rotation.from_rotvec([0.0, 0.0, 0.5]))) <= 4 * EPS
    with pytest.raises(TypeError, match="float32"):  # the dtype rule: never converted silently
        qk.integrate_angular_velocity(lambda t: np.array([0, 0, 1], dtype=np.float32), [0.0, 0.5])
    with pytest.raises(ValueError, match=r"omega\(.*\) must return 3 numbers"):
        qk.integrate_angular_velocity(lambda t: np.zeros(4), [0.0, 1.0])
    with pytest.raises(ValueError, match="non-finite"):
        qk.integrate_angular_velocity(lambda t: [np.nan, 0.0, 0.0], [0.0, 1.0])


def test_integrate_errors():
    with pytest.raises(ValueError, match="frame"):
        qk.integrate_angular_velocity(np.zeros((2, 3)), [0.0, 1.0], frame="space")
    with pytest.raises(ValueError, match="strictly increasing"):
        qk.integrate_angular_velocity(np.zeros((3, 3)), [0.0, 1.0, 1.0])
    with pytest.raises(ValueError, match=r"\(3, 3\)"):
        qk.integrate_angular_velocity(np.zeros((3, 2)), [0.0, 1.0, 2.0])
    with pytest.raises(ValueError):
        qk.integrate_angular_velocity(np.zeros((2, 3)), [0.0, 1.0, 2.0])  # count
    with pytest.raises(ValueError, match="max_step"):
        qk.integrate_angular_velocity(np.zeros((2, 3)), [0.0, 1.0], max_step=0.1)
    with pytest.raises(ValueError, match="max_step"):
        qk.integrate_angular_velocity(lambda t: [0, 0, 0], [0.0, 1.0], max_step=-1.0)
    with pytest.raises(ValueError, match="single Rotation"):
        qk.integrate_angular_velocity(np.zeros((2, 3)), [0.0, 1.0], initial=Rotation.identity(2))
    with pytest.raises(TypeError, match="initial"):
        qk.integrate_angular_velocity(np.zeros((2, 3)), [0.0, 1.0], initial=[1, 0, 0, 0])


def test_integrate_float32():
    r0 = Rotation.from_rotvec([0.1, 0.2, 0.3]).astype(np.float32)
    t = np.linspace(0, 1, 11)
    samples = qk.integrate_angular_velocity([[0.0, 1.0, 0.0]] * 11, t.tolist(), initial=r0)
    assert samples.dtype == np.float32  # the initial rotation's precision; lists follow it
    assert float(samples[-1].distance(Rotation.from_rotvec([0.0, 1.0, 0.0]).astype(np.float32) * r0)) < 1e-6
    f = qk.integrate_angular_velocity(lambda s: nasty_omega(s).astype(np.float32), t.astype(np.float32))
    assert f.dtype == np.float32
    ref = qk.integrate_angular_velocity(nasty_omega, t)
    assert float(np.max(f.astype(np.float64).distance(ref))) < 1e-5
    with pytest.raises(TypeError, match="float"):
        qk.integrate_angular_velocity(np.zeros((11, 3)), t, initial=r0)  # float64 samples, float32 initial
