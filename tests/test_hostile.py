"""Hostile input: nothing a Python caller does may break the bindings.

A. memory safety (arrays handed out can neither be resized away nor written back);
B. no panics or aborts (huge shapes, too many dimensions, huge broadcasts), each in a fresh
   interpreter; C. no wrong answers (unit rotations, no NaN from finite input, pickle
   tampering, equality, indexing, the NaN rule, dtype rules); D. error messages.

Conventions: quaternions scalar first [w, x, y, z]; a Rotation is always a unit quaternion
(to 2 ulp of its dtype); float32 and float64 are never mixed silently.
"""

import decimal
import math
import pickle
import re

import numpy as np
import pytest

import quatkit
from quatkit import Quaternion, Rotation

from conftest import EPS32, EPS64
from hostile_support import (
    assert_ordinary_exception,
    assert_unit_rotation,
    doubled_prefix,
    long_digit_run,
    norm_error_ulps,
    run_child,
    run_guarded,
)

EPS = {np.dtype(np.float64): EPS64, np.dtype(np.float32): EPS32}


# =======================================================================================
# A. Memory safety


# (id, setup, expression giving the array(s) handed out, objects that must not change).
# N is set by the test.
ARRAY_SOURCES = [
    ("Rotation.quaternion-asarray", "r = Rotation.random(N, rng=1)", "np.asarray(r.quaternion)", "r"),
    ("Rotation.quaternion.components", "r = Rotation.random(N, rng=1)", "r.quaternion.components", "r"),
    ("np.asarray(Rotation)", "r = Rotation.random(N, rng=1)", "np.asarray(r)", "r"),
    ("Rotation.__reduce__", "r = Rotation.random(N, rng=1)", "r.__reduce__()", "r"),
    ("Rotation[[0,2]]", "r = Rotation.random(N, rng=1); s = r[[0, 2]]", "s.quaternion.components", "r, s"),
    ("Rotation[::2]", "r = Rotation.random(N, rng=1); s = r[::2]", "s.quaternion.components", "r, s"),
    ("Rotation[::2].__reduce__", "r = Rotation.random(N, rng=1); s = r[::2]", "s.__reduce__()", "r, s"),
    ("Rotation.reshape", "r = Rotation.random(N, rng=1); s = r.reshape(N // 2, 2)", "s.quaternion.components", "r, s"),
    ("Rotation.reshape[0]", "r = Rotation.random(N, rng=1); s = r.reshape(N // 2, 2)[0]", "s.quaternion.components", "r, s"),
    ("Rotation.reshape[0].__reduce__", "r = Rotation.random(N, rng=1); s = r.reshape(N // 2, 2)[0]", "s.__reduce__()", "r, s"),
    ("Quaternion.components", "q = Quaternion(np.random.default_rng(1).standard_normal((N, 4)))", "q.components", "q"),
    ("np.asarray(Quaternion)", "q = Quaternion(np.random.default_rng(1).standard_normal((N, 4)))", "np.asarray(q)", "q"),
    ("Quaternion.__array__", "q = Quaternion(np.random.default_rng(1).standard_normal((N, 4)))", "q.__array__()", "q"),
    ("Quaternion.w", "q = Quaternion(np.random.default_rng(1).standard_normal((N, 4)))", "q.w", "q"),
    ("Quaternion.vector", "q = Quaternion(np.random.default_rng(1).standard_normal((N, 4)))", "q.vector", "q"),
    ("Quaternion.__reduce__", "q = Quaternion(np.random.default_rng(1).standard_normal((N, 4)))", "q.__reduce__()", "q"),
    ("Quaternion[[0,2]]", "q = Quaternion(np.random.default_rng(1).standard_normal((N, 4))); p = q[[0, 2]]", "p.components", "q, p"),
    ("Quaternion[::2]", "q = Quaternion(np.random.default_rng(1).standard_normal((N, 4))); p = q[::2]", "p.components", "q, p"),
    ("Quaternion.reshape[0]", "q = Quaternion(np.random.default_rng(1).standard_normal((N, 4))); p = q.reshape(N // 2, 2)[0]", "p.components", "q, p"),
]
SOURCE_IDS = [s[0] for s in ARRAY_SOURCES]

_RESIZE_BODY = """\
N = {n}
{setup}
_objs = ({objects},)
_before = [_snapshot(o) for o in _objs]
_raised = []
for _a in _flatten_arrays({expr}):
    try:
        _a.resize((1, 4), refcheck=False)
    except Exception as _e:
        _raised.append(type(_e).__name__)
    else:
        _raised.append(None)
del _a
_junk = _churn_heap(N * 4)
_after = [_snapshot(o) for o in _objs]
_same = all(b.shape == a.shape and np.array_equal(b, a) for b, a in zip(_before, _after))
# the objects still work
for _o in _objs:
    if isinstance(_o, Rotation):
        (_o * _o).as_quat(); _o.apply([1.0, 2.0, 3.0]); _o.inv().as_matrix()
    else:
        (_o * _o).components; _o.norm()
_report(unchanged=_same, resize=_raised)
"""


class TestMemorySafety:
    # 10**5 quaternions live in a Vec, 2·10**5 (6.4 MB, from 4 MiB on) in a memory map
    @pytest.mark.parametrize("n", [10, 10**5, 2 * 10**5])
    @pytest.mark.parametrize("source", ARRAY_SOURCES, ids=SOURCE_IDS)
    def test_resizing_a_handed_out_array_leaves_the_object_intact(self, source, n):
        """A.1: ``a.resize((1, 4), refcheck=False)`` on any array handed out either raises
        (ValueError: the array does not own its data) or is harmless; the object is unchanged."""
        _, setup, expr, objects = source
        res = run_child(_RESIZE_BODY.format(n=n, setup=setup, expr=expr, objects=objects))
        res.assert_survived()
        assert res.report["unchanged"], f"the object changed after resizing its array ({res.report['resize']})"

    @pytest.mark.parametrize("source", ARRAY_SOURCES, ids=SOURCE_IDS)
    def test_handed_out_arrays_cannot_be_made_writeable_into_the_object(self, source):
        """A.2: making a handed-out array (or its ndarray base) writeable and writing NaN either
        raises or leaves the object unchanged: the object is immutable."""
        _, setup, expr, objects = source
        ns = {"np": np, "Rotation": Rotation, "Quaternion": Quaternion, "N": 10}
        exec(setup, ns)
        objs = eval(f"({objects},)", ns)
        snap = lambda o: np.array(o.as_quat() if isinstance(o, Rotation) else o.components, copy=True)
        before = [snap(o) for o in objs]
        value = eval(expr, ns)
        arrays = []
        stack = [value]
        while stack:
            x = stack.pop()
            if isinstance(x, np.ndarray):
                arrays.append(x)
            elif isinstance(x, (tuple, list)):
                stack.extend(x)
        assert arrays, "no array was handed out"
        for a in arrays:
            chain = [a]
            while isinstance(chain[-1].base, np.ndarray):
                chain.append(chain[-1].base)
            for x in chain:
                for attempt in (lambda: setattr(x.flags, "writeable", True), lambda: x.setflags(write=True)):
                    try:
                        attempt()
                    except ValueError:
                        pass
                if x.flags.writeable and x.dtype.kind == "f":
                    x[...] = np.nan
        after = [snap(o) for o in objs]
        for o, b, a in zip(objs, before, after):
            assert np.array_equal(b, a), f"a write through a handed-out array changed the {type(o).__name__}"
            if isinstance(o, Rotation):
                assert_unit_rotation(o)

    def test_reused_result_maps_are_overwritten_whole(self):
        """A.3: results from 4 MiB on live in memory maps, and the maps of dropped results are
        kept and reused by the next ones: whichever results stay alive, and whatever a reused
        map held before (other operations, element widths, sizes), every result equals the same
        operation computed in small pieces (below 4 MiB: fresh heap memory)."""
        n = (4 << 20) // 32 + 4321
        a, b = Rotation.random(n, rng=1), Rotation.random(n, rng=2)
        v = np.random.default_rng(3).standard_normal((n, 3))

        def in_pieces(f, k=20_000):
            return np.concatenate([f(slice(i, i + k)) for i in range(0, n, k)])

        ops = {
            "a * b": (lambda: (a * b).as_quat(), lambda s: (a[s] * b[s]).as_quat()),
            "b.inv()": (lambda: b.inv().as_quat(), lambda s: b[s].inv().as_quat()),
            "a.as_matrix()": (lambda: a.as_matrix(), lambda s: a[s].as_matrix()),
            "a.apply(v)": (lambda: a.apply(v), lambda s: a[s].apply(v[s])),
            "random": (lambda: Rotation.random(n, rng=4).as_quat(), None),
        }
        want = {name: (in_pieces(piece) if piece else whole()) for name, (whole, piece) in ops.items()}
        alive = []
        for step in range(12):
            for k, (name, (whole, _)) in enumerate(ops.items()):
                got = whole()
                assert np.array_equal(got, want[name]), f"step {step}: {name} differs from the same in pieces"
                if (step + k) % 3 == 0:
                    alive.append(got)  # some results stay alive, holding their maps
            del alive[: max(0, len(alive) - 5)]



# =======================================================================================
# B. No panics or aborts (each case in a fresh interpreter)


def _assert_raises_in_child(expr, expected, setup=""):
    res = run_guarded(expr, setup=setup)
    res.assert_survived()
    rep = res.report
    assert rep["raised"] is not None, f"{expr} returned {rep.get('value')} instead of raising {expected}"
    assert rep["is_exception"], f"{expr} raised {rep['raised']}, not an Exception: {rep['message'][:300]}"
    assert rep["raised"] != "PanicException", f"{expr} panicked: {rep['message'][:300]}"
    names = expected if isinstance(expected, tuple) else (expected,)
    assert rep["raised"] in names, f"{expr}: expected {' or '.join(names)}, got {rep['raised']}: {rep['message'][:300]}"
    return rep


class TestNoPanics:
    @pytest.mark.parametrize(
        "expr, expected",
        [
            ("Rotation.random(10**12)", "MemoryError"),
            ("Rotation.identity(10**12, dtype=np.float32)", "MemoryError"),
            ("Rotation.identity((2**32, 2**32))", "ValueError"),
            ("Rotation.random((2**32, 2**32))", "ValueError"),
            ("Rotation.random(2**62)", ("ValueError", "MemoryError")),
            ("Rotation.identity((0, 2**62, 2**62))", ("ValueError", "MemoryError")),
        ],
    )
    def test_huge_shapes_raise_memory_or_value_error(self, expr, expected):
        """B.3: a shape too big to allocate is a MemoryError, one whose size overflows a
        ValueError; the interpreter survives."""
        _assert_raises_in_child(expr, expected)

    @pytest.mark.parametrize(
        "expr",
        [
            "Rotation.identity((1,)*63).as_matrix()",
            "Rotation.identity((1,)*64)",
            "Rotation.random((1,)*64, rng=1)",
            "Quaternion(1, 0, 0, 0) * np.zeros((1,)*64)",
        ],
    )
    def test_results_beyond_64_dimensions_are_value_errors(self, expr):
        """B.4: NumPy's limit is 64 dimensions, counted on the result array including its
        trailing (4,) or (3, 3) axes: beyond it, ValueError."""
        _assert_raises_in_child(expr, "ValueError")

    def test_results_of_exactly_64_dimensions_work(self):
        """B.4: the limit is exactly 64: (1,)*63 rotations give 64-d quaternion and rotvec arrays."""
        res = run_child(
            "r = Rotation.identity((1,)*63)\n"
            "_report(q=list(r.as_quat().shape), v=list(r.as_rotvec().shape), a=list(r.apply([1.0, 0, 0]).shape))"
        )
        res.assert_survived()
        assert res.report == {"q": [1] * 63 + [4], "v": [1] * 63 + [3], "a": [1] * 63 + [3]}

    @pytest.mark.parametrize(
        "setup, expr",
        [
            ("a = Rotation.random((65536, 1), rng=1); b = Rotation.random(65536, rng=2)", "a * b"),
            ("a = Rotation.random((65536, 1), rng=1); v = np.ones((65536, 3))", "a.apply(v)"),
            ("a = Rotation.random((65536, 1), rng=1); b = Rotation.random(65536, rng=2)", "a.distance(b)"),
            ("a = Quaternion(np.ones((65536, 1, 4))); b = Quaternion(np.ones((65536, 4)))", "a + b"),
            ("a = Rotation.random((65536, 1), rng=1); b = Rotation.random(65536, rng=2)", "quatkit.slerp(a, b, 0.5)"),
            ("axis = np.ones((65536, 1, 3)); angle = np.ones(65536)", "Rotation.from_axis_angle(axis, angle)"),
        ],
        ids=["compose", "apply", "distance", "quaternion-add", "slerp", "from_axis_angle"],
    )
    def test_huge_broadcasts_raise_memory_error(self, setup, expr):
        """B.5: (65536, 1) against (65536,) is 2^32 results (32-128 GiB): MemoryError, as NumPy
        says, and the interpreter survives."""
        _assert_raises_in_child(expr, "MemoryError", setup=setup)


# =======================================================================================
# C. Wrong answers


def _unit_cases():
    """Every operation returning a Rotation, for dtype dt: name -> f(dt)."""

    def inputs(dt):
        rng = np.random.default_rng(5)
        n = 3000
        return dict(
            r0=Rotation.random(n, rng=1, dtype=dt),
            r1=Rotation.random(n, rng=2, dtype=dt),
            t=rng.uniform(-0.5, 1.5, n).astype(dt),
            v=rng.standard_normal((n, 3)).astype(dt),
            q=rng.standard_normal((n, 4)).astype(dt),
            times=np.linspace(0, 1, 40).astype(dt),
            keys=Rotation.random(40, rng=3, dtype=dt),
            tt=np.sort(rng.uniform(0, 1, n)).astype(dt),
        )

    def pow_(d):
        if not hasattr(Rotation, "__pow__"):
            pytest.skip("Rotation has no **")
        return d["r0"] ** d["t"][0]

    return {
        "compose": lambda d: d["r0"] * d["r1"],
        "compose-chain": lambda d: d["r0"] * d["r1"] * d["r0"] * d["r1"] * d["r0"],
        "pow": pow_,
        "inv": lambda d: d["r0"].inv(),
        "slerp": lambda d: quatkit.slerp(d["r0"], d["r1"], d["t"]),
        "nlerp": lambda d: quatkit.nlerp(d["r0"], d["r1"], d["t"]),
        "lerp": lambda d: quatkit.lerp(d["r0"], d["r1"], d["t"]),
        "mean": lambda d: d["r0"].reshape(30, 100).mean(axis=1),
        "Slerp": lambda d: quatkit.Slerp(d["times"], d["keys"])(d["tt"]),
        "Squad": lambda d: quatkit.Squad(d["times"], d["keys"])(d["tt"]),
        "RotationSpline": lambda d: quatkit.RotationSpline(d["times"], d["keys"])(d["tt"]),
        "integrate-samples": lambda d: quatkit.integrate_angular_velocity(
            np.tile(d["v"][:1] * 5, (40, 1)), d["times"], initial=d["r0"][0]),
        "integrate-callable": lambda d: quatkit.integrate_angular_velocity(
            lambda s: (np.array([1.0, 2.0, 3.0]) * np.sin(5 * s)).astype(d["times"].dtype), d["times"], initial=d["r0"][0]),
        "from_quat": lambda d: Rotation.from_quat(d["q"]),
        "from_quat-scalar-last": lambda d: Rotation.from_quat(d["q"], scalar_first=False),
        "from_matrix": lambda d: Rotation.from_matrix(d["r0"].as_matrix()),
        "from_matrix-orthogonalize": lambda d: Rotation.from_matrix(
            d["r0"].as_matrix() + (1e-3 * d["v"][:, :, None] * d["v"][:, None, :]).astype(d["v"].dtype), orthogonalize=True),
        "from_rotvec": lambda d: Rotation.from_rotvec(3 * d["v"]),
        "from_axis_angle": lambda d: Rotation.from_axis_angle(d["v"], 7 * d["t"]),
        "from_euler": lambda d: Rotation.from_euler("xyz", 3 * d["v"]),
        "from_euler-intrinsic-proper": lambda d: Rotation.from_euler("ZXZ", 3 * d["v"]),
        "from_davenport": lambda d: Rotation.from_davenport(np.eye(3, dtype=d["v"].dtype), "e", 3 * d["v"]),
        "from_mrp": lambda d: Rotation.from_mrp(d["v"]),
        "from_gibbs": lambda d: Rotation.from_gibbs(d["v"]),
        "from_two_vectors": lambda d: Rotation.from_two_vectors(d["v"], d["v"][::-1]),
        "align_vectors": lambda d: Rotation.align_vectors(d["v"][:10], d["v"][10:20])[0],
        "random": lambda d: Rotation.random(3000, rng=7, dtype=d["v"].dtype),
        "renormalized": lambda d: (d["r0"] * d["r1"]).renormalized(),
    }, inputs


_UNIT_CASES, _UNIT_INPUTS = _unit_cases()


class TestUnitRotations:
    def test_a_long_chain_of_compositions_stays_unit(self):
        """C.6: 51 rounds of ``a = a*b*a`` keep |‖q‖ − 1| ≤ 2 eps; ``a`` still rotates vectors
        without scaling them, and ``a⁻¹ a`` is the identity."""
        a = Rotation.from_rotvec([0.3, -1.2, 2.0])
        b = Rotation.from_rotvec([1.0, 0.5, -0.7])
        for _ in range(51):
            a = a * b * a
        assert abs(np.linalg.norm(a.as_quat()) - 1) <= 2 * EPS64, norm_error_ulps(a.as_quat(), np.float64)
        assert abs(np.linalg.norm(a.apply([1.0, 0.0, 0.0])) - 1) <= 2e-15
        assert (a.inv() * a).magnitude() < 1e-14

    @pytest.mark.parametrize("dt", [np.float64, np.float32], ids=["float64", "float32"])
    @pytest.mark.parametrize("name", list(_UNIT_CASES))
    def test_every_rotation_result_is_unit_to_2_ulp(self, name, dt):
        """C.6: every operation returning a Rotation returns |‖q‖ − 1| ≤ 2 ulp of its dtype."""
        r = _UNIT_CASES[name](_UNIT_INPUTS(dt))
        assert r.dtype == dt
        assert_unit_rotation(r, what=name)


class TestExtremeQuaternionsNormalise:
    def test_from_quat_of_huge_components(self):
        """C.7: ``from_quat([1e308]*4)`` is [0.5]*4 (the norm overflows; the direction does not)."""
        r = Rotation.from_quat([1e308] * 4)
        np.testing.assert_allclose(r.as_quat(), [0.5] * 4, rtol=2 * EPS64, atol=0)

    def test_from_quat_of_huge_float32_components(self):
        """C.7: ``from_quat(np.full(4, 3e38, float32))`` is [0.5]*4 in float32."""
        r = Rotation.from_quat(np.full(4, 3e38, np.float32))
        assert r.dtype == np.float32
        np.testing.assert_allclose(r.as_quat(), np.full(4, 0.5, np.float32), rtol=2 * EPS32, atol=0)

    def test_from_quat_of_subnormal_components(self):
        """C.7 (the other end): ``from_quat([5e-324]*4)`` is [0.5]*4 too."""
        np.testing.assert_allclose(Rotation.from_quat([5e-324] * 4).as_quat(), [0.5] * 4, rtol=2 * EPS64, atol=0)


class TestNoNaNFromFiniteInput:
    def test_slerp_far_beyond_the_ends_is_a_unit_rotation(self):
        """C.8: ``slerp(identity, r, 1e300)`` extrapolates to a unit rotation, no NaN."""
        r = Rotation.from_rotvec([0.1, -0.2, 0.3])
        for dt, t in [(np.float64, 1e300), (np.float32, np.float32(3e38))]:
            out = quatkit.slerp(Rotation.identity(dtype=dt), r.astype(dt), t)
            assert_unit_rotation(out, what=f"slerp(..., {t}) {np.dtype(dt).name}")

    @pytest.mark.parametrize("name", ["left_jacobian", "right_jacobian", "left_jacobian_inv", "right_jacobian_inv"])
    def test_jacobians_of_a_huge_rotation_vector(self, name):
        """C.8: ``quatkit.so3.left_jacobian([1e200, 0, 0])`` (and the others) is finite or a ValueError."""
        f = getattr(quatkit.so3, name)
        for v in ([1e200, 0.0, 0.0], [1e300, -1e300, 1e300]):
            try:
                j = f(v)
            except ValueError:
                continue
            assert np.all(np.isfinite(j)), f"{name}({v}) = {j}"

    def test_exp_of_a_huge_quaternion_is_a_value_error(self):
        """C.8: ``Quaternion([1.7e308]*4).exp()``: e^1.7e308 has no finite value, so ValueError
        (never NaN)."""
        with pytest.raises(ValueError):
            Quaternion([1.7e308] * 4).exp()

    def test_log_of_a_huge_quaternion_is_finite_and_correct(self):
        """C.8: ``Quaternion([1.7e308]*4).log()`` = [ln‖q‖, (π/3) (1, 1, 1)/√3] with
        ‖q‖ = 2·1.7e308 (beyond float64, but its logarithm, 710.4, is not)."""
        x = 1.7e308
        with decimal.localcontext() as ctx:
            ctx.prec = 50
            ln_norm = float((decimal.Decimal(x) * 2).ln())
        vec = math.pi / 3 / math.sqrt(3)
        got = Quaternion([x] * 4).log().components
        assert np.all(np.isfinite(got)), got
        np.testing.assert_allclose(got, [ln_norm, vec, vec, vec], rtol=1e-15, atol=0)

    def test_identity_applied_to_a_huge_vector_returns_it_exactly(self):
        """C.8: ``Rotation.identity().apply([1.7e308]*3)`` is the input, bit for bit."""
        v = np.array([1.7e308] * 3)
        np.testing.assert_array_equal(Rotation.identity().apply(v), v)
        np.testing.assert_array_equal(Rotation.identity().apply(list(v)), v)
        np.testing.assert_array_equal(Rotation.identity(5).apply(v), np.tile(v, (5, 1)))

    @pytest.mark.parametrize("shape", [(), (100,)], ids=["single", "batch"])
    def test_rotating_a_huge_vector_is_finite_and_right_or_a_value_error(self, shape):
        """C.8: a rotation applied to [1.7e308]*3 gives finite values (the rotated vector) or a
        ValueError (a component would overflow); never NaN."""
        r = Rotation.random(shape, rng=3)
        v = np.array([1.7e308] * 3)
        try:
            out = r.apply(v)
        except ValueError:
            return
        assert not np.any(np.isnan(out)), out
        assert np.all(np.isfinite(out)), out
        np.testing.assert_allclose(out / 1.7e308, r.apply([1.0, 1.0, 1.0]), rtol=1e-14, atol=1e-15)

    @pytest.mark.parametrize("kind", ["Slerp", "RotationSpline"])
    def test_interpolating_across_plus_minus_1e308(self, kind):
        """C.8: keys at t = ±1e308 (the span 2e308 overflows): the midpoint t = 0 is the slerp
        half-way point (for two keys, natural ends, the spline is Slerp), or a ValueError."""
        keys = Rotation.random(2, rng=1)
        try:
            interp = getattr(quatkit, kind)([-1e308, 1e308], keys)
            mid = interp(0.0)
        except ValueError:
            return
        assert_unit_rotation(mid)
        assert float(mid.distance(quatkit.slerp(keys[0], keys[1], 0.5))) <= 1e-15

    def test_slerp_rate_across_plus_minus_1e308(self):
        """C.8: the angular velocity of Slerp over [−1e308, 1e308] is Log(q1 q0*) / 2e308 (tiny,
        finite), or a ValueError; never NaN."""
        keys = Rotation.random(2, rng=1)
        try:
            w = quatkit.Slerp([-1e308, 1e308], keys)(0.0, 1)
        except ValueError:
            return
        expected = (keys[1] * keys[0].inv()).as_rotvec() / 2 / 1e308
        assert np.all(np.isfinite(w)), w
        np.testing.assert_allclose(w, expected, rtol=1e-12, atol=1e-322)

    @pytest.mark.parametrize("kind", ["Slerp", "Squad", "RotationSpline"])
    @pytest.mark.parametrize(
        "times",
        [[0.0, 1e308, 1.7e308], [-1.7e308, 0.0, 1.7e308], [0.0, 5e-324, 1e-323], [1.0, 1.0 + 2.220446049250313e-16, 1.0 + 4.440892098500626e-16]],
        ids=["huge", "huge-symmetric", "subnormal-steps", "ulp-steps"],
    )
    def test_interpolators_with_extreme_times(self, kind, times):
        """C.8: Slerp/Squad/RotationSpline with times near 1e308 or steps of 5e-324: keys
        reproduced, unit rotations and finite rates in between, or a ValueError; never NaN."""
        keys = Rotation.random(3, rng=4)
        try:
            interp = getattr(quatkit, kind)(times, keys)
        except ValueError:
            return
        t = np.array(times)
        between = (t[:-1] / 2 + t[1:] / 2)
        for where in (t, between):
            try:
                r = interp(where)
            except ValueError:
                continue
            assert_unit_rotation(r, what=f"{kind}({where})")
        try:
            at_keys = interp(t)
        except ValueError:
            pass
        else:
            assert np.all(at_keys.distance(keys) <= 1e-15), at_keys.distance(keys)
        for order in (1, 2):
            for where in (t, between):
                try:
                    w = interp(where, order)
                except ValueError:
                    continue
                assert not np.any(np.isnan(w)), f"{kind}(t, order={order}) = {w}"
                assert np.all(np.isfinite(w)), f"{kind}(t, order={order}) = {w} (an overflow is a ValueError)"

    @pytest.mark.parametrize(
        "times",
        [[0.0, 5e-324, 1e-323], [0.0, 1e308, 1.7e308], [-1.7e308, 1.7e308]],
        ids=["subnormal-steps", "huge", "huge-span"],
    )
    @pytest.mark.parametrize("omega_kind", ["samples", "callable"])
    def test_integrate_angular_velocity_with_extreme_times(self, times, omega_kind):
        """C.8: integrate_angular_velocity with times near 1e308 or steps of 5e-324: unit
        rotations (the identity to rounding for subnormal steps), or a ValueError; never NaN."""
        w = np.array([0.5, -0.25, 1.0])
        omega = np.tile(w, (len(times), 1)) if omega_kind == "samples" else (lambda t: w)
        try:
            r = quatkit.integrate_angular_velocity(omega, times)
        except ValueError:
            return
        assert r.shape == (len(times),)
        assert_unit_rotation(r)
        if times[1] == 5e-324:
            assert np.all(r.magnitude() <= 1e-300), r.magnitude()


_TAMPERED = [
    ("two", np.array([2.0, 0.0, 0.0, 0.0])),
    ("two-float32", np.array([2.0, 0.0, 0.0, 0.0], np.float32)),
    ("two-in-a-batch", np.array([[1.0, 0.0, 0.0, 0.0], [2.0, 0.0, 0.0, 0.0]])),
    ("near-unit", np.array([1.0 + 1e-9, 0.0, 0.0, 0.0])),
    ("zeros", np.zeros(4)),
    ("zeros-in-a-batch", np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]])),
    ("nan", np.array([np.nan, 0.0, 0.0, 0.0])),
    ("inf", np.array([np.inf, 0.0, 0.0, 0.0])),
    ("last-axis-3", np.ones(3)),
    ("last-axis-5", np.ones((2, 5))),
    ("0-d", np.array(1.0)),
    ("object", np.array([1.0, 0.0, 0.0, 0.0], dtype=object)),
    ("float16", np.array([1.0, 0.0, 0.0, 0.0], np.float16)),
    ("complex", np.array([1.0, 0.0, 0.0, 0.0], complex)),
    ("list", [2.0, 0.0, 0.0, 0.0]),
    ("string", "1, 0, 0, 0"),
]


class TestPickle:
    @pytest.mark.parametrize("payload", [p for _, p in _TAMPERED], ids=[n for n, _ in _TAMPERED])
    def test_tampered_pickle_payload_never_gives_a_non_unit_rotation(self, payload):
        """C.9: the unpickling function of ``r.__reduce__()`` called with a tampered payload
        raises ValueError/TypeError or returns a normalised unit rotation; never a non-unit one."""
        f, args = Rotation.random(3, rng=1).__reduce__()
        try:
            r = f(payload)
        except (ValueError, TypeError):
            return
        except BaseException as e:  # noqa: B036
            assert_ordinary_exception(e)
            raise AssertionError(f"expected ValueError or TypeError, got {type(e).__name__}: {e}")
        assert_unit_rotation(r, what="unpickled")
        p = np.asarray(payload, dtype=np.float64)
        expected = p / np.linalg.norm(p, axis=-1, keepdims=True)
        np.testing.assert_allclose(r.as_quat(), expected, rtol=0, atol=2 * EPS[r.dtype])

    @pytest.mark.parametrize(
        "make",
        [
            lambda: Rotation.random(rng=1),
            lambda: Rotation.random((7, 3), rng=2),
            lambda: Rotation.random(rng=3, dtype=np.float32),
            lambda: Rotation.random((5, 2), rng=4, dtype=np.float32),
            lambda: Rotation.random(2000, rng=5) * Rotation.random(2000, rng=6),
            lambda: Rotation.from_quat([0.6, 0.0, 0.8, 0.0]),
        ],
        ids=["single", "batch", "single-float32", "batch-float32", "products", "exact"],
    )
    def test_pickle_round_trip_of_rotations_is_bit_exact(self, make):
        """C.9: a normal pickle round trip is bit-exact (no renormalisation that moves bits)."""
        r = make()
        for proto in range(2, pickle.HIGHEST_PROTOCOL + 1):
            back = pickle.loads(pickle.dumps(r, protocol=proto))
            assert isinstance(back, Rotation) and back.shape == r.shape and back.dtype == r.dtype
            assert back.as_quat().tobytes() == r.as_quat().tobytes()

    @pytest.mark.parametrize(
        "make",
        [
            lambda: Quaternion(1.5, -2.0, 1e300, 5e-324),
            lambda: Quaternion(np.random.default_rng(1).standard_normal((4, 3, 4)) * 1e200),
            lambda: Quaternion(1, 2, 3, 4, dtype=np.float32),
            lambda: Quaternion(np.random.default_rng(2).standard_normal((6, 4)).astype(np.float32)),
        ],
        ids=["single", "batch", "single-float32", "batch-float32"],
    )
    def test_pickle_round_trip_of_quaternions_is_bit_exact(self, make):
        """C.9: Quaternion pickles bit-exactly too (no normalisation: quaternions are not rotations)."""
        q = make()
        for proto in range(2, pickle.HIGHEST_PROTOCOL + 1):
            back = pickle.loads(pickle.dumps(q, protocol=proto))
            assert isinstance(back, Quaternion) and back.shape == q.shape and back.dtype == q.dtype
            assert np.asarray(back.components).tobytes() == np.asarray(q.components).tobytes()


class TestRotationEquality:
    def test_identity_equals_identity(self):
        """C.10: ``Rotation.identity() == Rotation.identity()`` is True (two distinct objects)."""
        a, b = Rotation.identity(), Rotation.identity()
        assert a is not b
        res = a == b
        assert isinstance(res, (bool, np.bool_)) and bool(res) is True

    @pytest.mark.parametrize("dt", [np.float64, np.float32], ids=["float64", "float32"])
    def test_q_and_minus_q_are_equal_rotations(self, dt):
        """C.10: rotation equality is exact up to sign: from_quat(q) == from_quat(-q)."""
        q = np.array([0.6, 0.0, 0.8, 0.0], dt)
        assert bool(Rotation.from_quat(q) == Rotation.from_quat(-q)) is True
        raw = np.random.default_rng(1).standard_normal((6, 4)).astype(dt)
        res = Rotation.from_quat(raw) == Rotation.from_quat(-raw)
        assert isinstance(res, np.ndarray) and res.dtype == bool and res.shape == (6,)
        assert res.all()

    def test_equality_is_exact(self):
        """C.10: equality is exact: a rotation 1e-9 rad away is not equal (approx_equal is)."""
        r = Rotation.random(rng=1)
        s = r * Rotation.from_rotvec([1e-9, 0.0, 0.0])
        assert bool(r == s) is False
        assert bool(r != s) is True
        assert r.approx_equal(s)

    def test_equality_broadcasts_elementwise(self):
        """C.10: batches compare elementwise with broadcasting: (3, 1) == (4,) is a (3, 4) bool array."""
        # exactly unit quaternions with exact components: normalising them changes no bit
        x = Rotation.from_quat([[1.0, 0, 0, 0], [0.5, 0.5, 0.5, 0.5], [0, 1.0, 0, 0], [0.5, -0.5, 0.5, -0.5]])
        y = Rotation.from_quat([[0, -1.0, 0, 0], [-0.5, -0.5, -0.5, -0.5], [0, 0, 0, 1.0]]).reshape(3, 1)
        res = y == x
        assert isinstance(res, np.ndarray) and res.dtype == bool and res.shape == (3, 4)
        expected = np.zeros((3, 4), bool)
        expected[0, 2] = expected[1, 1] = True
        np.testing.assert_array_equal(res, expected)
        np.testing.assert_array_equal(x == y, expected)  # the same broadcast, either way round
        np.testing.assert_array_equal(y != x, ~expected)

    def test_quaternion_equality_stays_componentwise(self):
        """C.10: Quaternion ``==`` is componentwise: q == -q is False, q == q True."""
        q = Quaternion(1.0, 2.0, 3.0, 4.0)
        assert bool(q == -q) is False
        assert bool(q == Quaternion(1.0, 2.0, 3.0, 4.0)) is True
        assert bool(q != -q) is True


class TestBooleanIndex:
    @pytest.mark.parametrize("key", [True, np.True_], ids=["True", "np.True_"])
    def test_true_on_a_batch_adds_an_axis(self, key):
        """C.11: ``r[True]`` on shape (3,) has shape (1, 3), as NumPy."""
        r = Rotation.random(3, rng=1)
        s = r[key]
        assert s.shape == (1, 3)
        np.testing.assert_array_equal(s.as_quat()[0], r.as_quat())

    @pytest.mark.parametrize("key", [False, np.False_], ids=["False", "np.False_"])
    def test_false_on_a_batch_gives_an_empty_axis(self, key):
        """C.11: ``r[False]`` on shape (3,) has shape (0, 3), as NumPy."""
        assert Rotation.random(3, rng=1)[key].shape == (0, 3)

    def test_true_and_false_on_a_single_rotation(self):
        """C.11: on a single rotation (shape ()), ``r[True]`` is (1,) and ``r[False]`` is (0,)."""
        r = Rotation.random(rng=1)
        assert r[True].shape == (1,)
        np.testing.assert_array_equal(r[True].as_quat(), r.as_quat()[None])
        assert r[False].shape == (0,)

    def test_true_and_false_on_quaternions(self):
        """C.11: the same for Quaternion."""
        q = Quaternion(np.arange(12.0).reshape(3, 4))
        assert q[True].shape == (1, 3) and q[False].shape == (0, 3)


class TestRealQuaternionFromZeroD:
    @pytest.mark.parametrize(
        "x, dt",
        [(np.array(2.0), np.float64), (np.float32(2), np.float32), (np.float64(2), np.float64),
         (np.array(2.0, np.float32), np.float32)],
        ids=["0-d float64 array", "np.float32", "np.float64", "0-d float32 array"],
    )
    def test_zero_d_and_numpy_scalars_are_real_quaternions(self, x, dt):
        """C.12: ``Quaternion(np.array(2.0))``, ``Quaternion(np.float32(2))`` (float32),
        ``Quaternion(np.float64(2))`` are the real quaternion [2, 0, 0, 0]."""
        q = Quaternion(x)
        assert q.shape == () and q.dtype == dt
        np.testing.assert_array_equal(q.components, np.array([2.0, 0.0, 0.0, 0.0], dt))


class TestOverflowAndZero:
    @pytest.mark.parametrize(
        "make",
        [lambda: Quaternion(1e300, 0, 0, 0, dtype=np.float32), lambda: Quaternion(1e300, dtype=np.float32),
         lambda: Quaternion([1e300, 0, 0, 0], dtype=np.float32)],
        ids=["w-x-y-z", "real", "list"],
    )
    @pytest.mark.filterwarnings("ignore::RuntimeWarning")
    def test_float32_overflow_in_the_constructor_is_a_value_error(self, make):
        """C.13: ``Quaternion(1e300, 0, 0, 0, dtype=np.float32)`` overflows float32: ValueError
        (the list form already raises)."""
        with pytest.raises(ValueError):
            make()

    def test_log_of_zero_is_a_value_error(self):
        """C.14: ``Quaternion(0).log()`` (ln 0 = −∞) is a ValueError."""
        with pytest.raises(ValueError):
            Quaternion(0).log()

    @pytest.mark.parametrize("t", [-1, -0.5, -1.0], ids=["-1", "-0.5", "-1.0"])
    def test_zero_to_a_negative_power_is_a_value_error(self, t):
        """C.14: ``Quaternion(0) ** -1`` is a ValueError, as ``1 / Quaternion(0)``."""
        with pytest.raises(ValueError):
            Quaternion(0) ** t


_BAD_REALS = [
    ("nan", float("nan")),
    ("inf", float("inf")),
    ("-inf", -float("inf")),
    ("np.float64-nan", np.float64("nan")),
    ("array-with-nan", np.array([1.0, np.nan])),
    ("0-d-inf", np.array(np.inf)),
]
_OPS = {
    "*": lambda a, b: a * b,
    "+": lambda a, b: a + b,
    "-": lambda a, b: a - b,
    "/": lambda a, b: a / b,
    "**": lambda a, b: a ** b,
}


class TestNaNRule:
    @pytest.mark.parametrize("bad", [b for _, b in _BAD_REALS], ids=[n for n, _ in _BAD_REALS])
    @pytest.mark.parametrize("op", list(_OPS))
    def test_non_finite_real_operand_is_a_value_error(self, op, bad):
        """C.15: a NaN/inf real operand in ``q * x``, ``q + x``, ``q - x``, ``q / x``, ``q ** x``
        is a ValueError naming the operand."""
        q = Quaternion(1.0, 2.0, 3.0, 4.0)
        with pytest.raises(ValueError) as e:
            _OPS[op](q, bad)
        assert re.search(r"operand|exponent|divisor", str(e.value)), str(e.value)

    @pytest.mark.parametrize("bad", [b for _, b in _BAD_REALS], ids=[n for n, _ in _BAD_REALS])
    @pytest.mark.parametrize("op", ["*", "+", "-", "/"])
    def test_non_finite_real_operand_on_the_left_is_a_value_error(self, op, bad):
        """C.15, reflected: ``x * q``, ``x + q``, ``x - q``, ``x / q`` follow the same rule."""
        q = Quaternion(1.0, 2.0, 3.0, 4.0)
        with pytest.raises(ValueError) as e:
            _OPS[op](bad, q)
        assert re.search(r"operand|dividend", str(e.value)), str(e.value)

    @pytest.mark.parametrize("op", list(_OPS))
    def test_non_finite_operand_of_a_float32_batch(self, op):
        """C.15: the rule holds for float32 batches and float32 arrays too."""
        q = Quaternion(np.ones((3, 4), np.float32))
        with pytest.raises(ValueError):
            _OPS[op](q, np.array([1.0, np.nan, 2.0], np.float32))


class TestDtypeRules:
    def test_callable_returning_float32_for_float64_times_is_a_type_error(self):
        """C.16: float64 times with ``omega(t)`` returning float32 mixes precisions: TypeError."""
        with pytest.raises(TypeError):
            quatkit.integrate_angular_velocity(lambda t: np.ones(3, np.float32), np.linspace(0, 1, 5))

    def test_callable_returning_float64_for_float32_times_is_a_type_error(self):
        """C.16, the other way round: float32 times (and initial) with a float64 ``omega(t)``."""
        with pytest.raises(TypeError):
            quatkit.integrate_angular_velocity(lambda t: np.ones(3), np.linspace(0, 1, 5, dtype=np.float32),
                                               initial=Rotation.identity(dtype=np.float32))

    def test_callable_returning_a_list_adopts_the_precision(self):
        """C.16 (what stays allowed): a list of Python numbers adopts the precision at hand."""
        r = quatkit.integrate_angular_velocity(lambda t: [1.0, 0.0, 0.0], np.linspace(0, 1, 5, dtype=np.float32))
        assert r.dtype == np.float32


class TestValidExtremeInput:
    def test_orthogonalize_a_hugely_scaled_axis(self):
        """C.17: ``from_matrix(diag(1e308, 1, 1), orthogonalize=True)`` is the nearest rotation,
        the identity."""
        r = Rotation.from_matrix(np.diag([1e308, 1.0, 1.0]), orthogonalize=True)
        assert_unit_rotation(r)
        assert r.magnitude() <= 1e-15

    def test_mean_with_huge_weights_is_the_unweighted_mean(self):
        """C.17: ``mean(weights=[1e308, 1e308])`` works and equals the unweighted mean."""
        r = Rotation.random(2, rng=0)
        m = r.mean(weights=[1e308, 1e308])
        assert_unit_rotation(m)
        assert float(m.distance(r.mean())) <= 1e-15


# =======================================================================================
# D. Error messages


def _message(f):
    try:
        f()
    except (ValueError, TypeError) as e:
        return str(e)
    except BaseException as e:  # noqa: B036
        assert_ordinary_exception(e)
        raise AssertionError(f"expected ValueError or TypeError, got {type(e).__name__}: {e}")
    raise AssertionError("no exception was raised")


_ERROR_CASES = {
    "normalized-zero": lambda: Quaternion(0).normalized(),
    "inverse-zero": lambda: Quaternion(0, 0, 0, 0).inverse(),
    "from_matrix-ones": lambda: Rotation.from_matrix(np.ones((3, 3))),
    "from_matrix-orthogonalize-zeros": lambda: Rotation.from_matrix(np.zeros((3, 3)), orthogonalize=True),
    "from_matrix-orthogonalize-nan": lambda: Rotation.from_matrix(np.full((3, 3), np.nan), orthogonalize=True),
    "from_quat-zeros": lambda: Rotation.from_quat([0.0, 0.0, 0.0, 0.0]),
    "from_axis_angle-zero-axis": lambda: Rotation.from_axis_angle([0.0, 0.0, 0.0], 1.0),
    "lerp-opposite": lambda: quatkit.lerp(Rotation.identity(), Rotation.from_quat([-1.0, 0.0, 0.0, 0.0]), 0.5),
    "mean-empty": lambda: Rotation.random(0).mean(),
    "as_gibbs-half-turn": lambda: Rotation.from_quat([0.0, 1.0, 0.0, 0.0]).as_gibbs(),
}


class TestMessages:
    @pytest.mark.parametrize("name", list(_ERROR_CASES))
    def test_no_doubled_prefix(self, name):
        """D: a message says its context once (not "normalized: normalize:", "from_matrix: from_matrix…")."""
        msg = _message(_ERROR_CASES[name])
        assert doubled_prefix(msg) is None, f"doubled prefix {doubled_prefix(msg)!r} in {msg!r}"

    @pytest.mark.parametrize(
        "f, param",
        [
            (lambda: Rotation.from_quat([0, 0, 0, 0]), "quat"),
            (lambda: Rotation.from_quat(np.zeros((2, 4))), "quat"),
            (lambda: Rotation.from_matrix(np.eye(3), orthogonalize="yes"), "orthogonalize"),
            (lambda: Rotation.from_quat([1.0, 0, 0, 0], scalar_first="yes"), "scalar_first"),
            (lambda: Rotation.identity().apply(np.zeros((2, 2))), "vectors"),
            (lambda: Rotation.from_rotvec(np.zeros((2, 2))), "rotvec"),
            (lambda: Rotation.from_matrix(np.full((3, 3), np.nan)), "matrix"),
            (lambda: Rotation.from_mrp([1.0, np.nan, 0.0]), "mrp"),
            (lambda: Rotation.from_gibbs([1.0, np.nan, 0.0]), "gibbs"),
        ],
        ids=["from_quat-zero", "from_quat-zero-batch", "orthogonalize", "scalar_first", "apply-vectors",
             "from_rotvec", "from_matrix-nan", "from_mrp-nan", "from_gibbs-nan"],
    )
    def test_the_parameter_is_named(self, f, param):
        """D: the bad parameter's name appears as a word (not only inside the function's name)."""
        msg = _message(f)
        assert re.search(rf"\b{param}\b", msg), f"{param!r} not named in {msg!r}"

    def test_huge_numbers_are_printed_short(self):
        """D: ``from_quat([1e308, inf, 0, 0])``: a message under 200 characters, no 300-digit number."""
        msg = _message(lambda: Rotation.from_quat([1e308, np.inf, 0, 0]))
        assert len(msg) < 200, msg
        assert long_digit_run(msg) is None, msg

    @pytest.mark.parametrize(
        "f",
        [
            lambda: Rotation.identity().approx_equal(Rotation.identity(), atol=-1e308),
            lambda: quatkit.Slerp([0.0, 1.0], Rotation.random(2, rng=1))(1e308),
            lambda: quatkit.Slerp([0.0, 1.0], Rotation.random(2, rng=1))(-1e300),
            lambda: quatkit.Slerp([1e308, 0.0], Rotation.random(2, rng=1)),
            lambda: quatkit.angular_velocity(Rotation.random(3, rng=1), [1e308, 0.0, 1.0]),
            lambda: quatkit.integrate_angular_velocity(np.ones((2, 3)), [1e308, 0.0]),
            lambda: quatkit.integrate_angular_velocity(lambda t: [1.0, 0, 0], [0.0, 1.0], max_step=-1e308),
            lambda: quatkit.integrate_angular_velocity(lambda t: [1.0, 0, 0], [0.0, 1.0], max_step=5e-324),
            lambda: quatkit.integrate_angular_velocity(lambda t: [1.0, 0, 0], [-1.7e308, 1.7e308], max_step=1e308),
            lambda: Rotation.from_matrix(np.diag([1e308, 1.0, 1.0])),
        ],
        ids=["approx_equal-atol", "Slerp-t-huge", "Slerp-t-huge-negative", "Slerp-times-unsorted",
             "angular_velocity-times", "integrate-times", "max_step-negative", "max_step-subnormal",
             "max_step-huge-span", "from_matrix-huge"],
    )
    def test_no_number_is_printed_in_full(self, f):
        """D: numbers in messages are short: no run of more than 25 digits (1e308, not 1000…000)."""
        msg = _message(f)
        assert long_digit_run(msg) is None, f"{len(msg)} characters: {msg[:160]}…"

    @pytest.mark.parametrize(
        "f, index, word",
        [
            (lambda: Rotation.random(3, rng=1).mean(weights=[0.5, -2.0, 0.5]), 1, "weights"),
            (lambda: Rotation.random(3, rng=1).mean(weights=[0.5, np.nan, 0.5]), 1, "weights"),
            (lambda: Rotation.align_vectors(np.eye(3), np.eye(3), weights=[0.5, -2.0, 0.5]), 1, "weights"),
            (lambda: Rotation.align_vectors(np.eye(3), [[1.0, 0, 0], [0, 1.0, 0], [0, np.nan, 1.0]]), 2, "b"),
            (lambda: Rotation.align_vectors([[1.0, 0, 0], [0, 1.0, 0], [0, np.inf, 1.0]], np.eye(3)), 2, "a"),
        ],
        ids=["mean-negative-weight", "mean-nan-weight", "align-negative-weight", "align-nan-in-b", "align-inf-in-a"],
    )
    def test_mean_and_align_vectors_name_the_bad_element(self, f, index, word):
        """D: ``mean`` and ``align_vectors`` name the bad element's index and the parameter."""
        msg = _message(f)
        assert re.search(rf"(?<![\d.]){index}(?![\d.])", msg), f"index {index} not in {msg!r}"
        assert re.search(rf"\b{word}\b", msg), f"{word!r} not in {msg!r}"

    def test_a_shape_beyond_int64_is_not_called_a_non_int(self):
        """D: ``Rotation.identity(2**63)`` does not say "must be an int, got int"."""
        try:
            Rotation.identity(2**63)
        except BaseException as e:  # noqa: B036
            assert_ordinary_exception(e)
            assert not re.search(r"must be an int.*got int\b", str(e)), str(e)
        else:
            raise AssertionError("Rotation.identity(2**63) did not raise")

    def test_from_scipy_keeps_the_original_problem(self):
        """D: ``Rotation.from_scipy(object())`` mentions (or chains, or is) what actually went
        wrong: the object has no ``as_quat``."""
        try:
            Rotation.from_scipy(object())
        except BaseException as e:  # noqa: B036
            assert_ordinary_exception(e)
            chain = [e, e.__cause__, e.__context__]
            assert "as_quat" in str(e) or any(isinstance(x, AttributeError) for x in chain), repr(e)
        else:
            raise AssertionError("no exception")

    def test_from_scipy_does_not_hide_an_error_of_as_quat(self):
        """D: an exception raised by the object's ``as_quat`` is kept (chained or quoted)."""

        class Broken:
            def as_quat(self):
                raise RuntimeError("the original problem")

        try:
            Rotation.from_scipy(Broken())
        except BaseException as e:  # noqa: B036
            assert_ordinary_exception(e)
            chain = [e, e.__cause__, e.__context__]
            assert any(x is not None and "the original problem" in str(x) for x in chain), repr(e)
        else:
            raise AssertionError("no exception")
