"""quatkit.RigidTransform: the mpmath vectors (testdata/vectors.json, sections se3_* and
dual_quat, the ones the Rust accuracy tests read), scipy's RigidTransform where it has the
operation, the array behaviour shared with Rotation, composition with Rotation on either
side, hostile input (errors naming the parameter and element) and a hypothesis fuzz (only
ordinary exceptions escape, every returned transform has a unit rotation).

Conventions: a transform is ``p' = R p + t``; ``a * b`` is "``b`` first, then ``a``"; the
stored layout is ``[w, x, y, z, t_x, t_y, t_z]``; exponential coordinates are ``[ω, v]``.
"""

import copy
import pickle
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import quatkit
from quatkit import DualQuaternion, RigidTransform, Rotation

from conftest import EPS32, EPS64
from hostile_support import assert_ordinary_exception, assert_unit_rotation
from test_fuzz import FUZZ, hostile_arrays, reals, rotations

RIGID_FUZZ = settings(FUZZ, max_examples=30)  # 24 targets: the whole file stays within ~30 s


def arrays(vectors, section, *names):
    cases = vectors[section]
    assert cases, section
    return [np.array([c[n] for c in cases], dtype=np.float64) for n in names]


def rotation_error(q, ref, lo):
    """The angle (rad) between computed unit quaternions and references ``ref + lo``: twice
    the error's part perpendicular to the reference (its part along it is a norm error, no
    rotation), to first order in the error."""
    q = np.where((np.sum(q * ref, axis=-1) < 0)[..., None], -q, q)
    d = (q - ref) - lo
    d = d - np.sum(d * ref, axis=-1)[..., None] * ref
    return 2 * np.linalg.norm(d, axis=-1)


def norm(x):
    """Row norms that neither overflow nor underflow (inputs reach 1e±300)."""
    x = np.asarray(x, np.float64)
    m = np.abs(x).max(axis=-1)
    safe = np.where(m > 0, m, 1.0)
    return m * np.sqrt(np.sum((x / safe[..., None]) ** 2, axis=-1))


def rel(a, b):
    """``‖a − b‖ / ‖b‖`` by rows (``‖a − b‖`` where ``b = 0``); the difference is taken at the
    scale of ``b`` so that huge rows do not overflow."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    s = np.abs(b).max(axis=-1, keepdims=True)
    s = np.where(s > 0, s, 1.0)
    n = norm(b / s)
    d = norm(a / s - b / s)
    return np.where(n > 0, d / np.where(n > 0, n, 1), d * s[..., 0])


def assert_unit_transform(t, what="transform"):
    assert isinstance(t, RigidTransform), f"{what}: expected a RigidTransform, got {type(t).__name__}"
    assert_unit_rotation(t.rotation, what=what)
    assert not np.any(np.isnan(t.translation)), f"{what}: NaN translation"


def from_vectors(q, t):
    """The reference transforms bit for bit (their quaternions are unit to rounding; a
    normalisation could move them by an ulp), as the Rust accuracy tests build them."""
    return quatkit._core._rigid_transform_from_array(np.concatenate([q, t], axis=-1))


# ---------------------------------------------------------------------------------------
# mpmath references


def test_exp_against_mpmath(vectors):
    xi, q, q_lo, t, t_lo = arrays(vectors, "se3_exp", "xi", "q", "q_lo", "t", "t_lo")
    got = RigidTransform.from_exp_coords(xi)
    assert rotation_error(got.rotation.as_quat(), q, q_lo).max() <= 1e-15
    assert (rel(got.translation - t_lo, t)).max() <= 1e-15
    back = got.as_exp_coords()
    assert rel(back[:, :3], xi[:, :3]).max() <= 1e-15
    assert rel(back[:, 3:], xi[:, 3:]).max() <= 1e-15
    np.testing.assert_array_equal(quatkit.se3.exp(xi) == got, True)


def test_log_against_mpmath(vectors):
    q, t, xi, lo = arrays(vectors, "se3_log", "q", "t", "xi", "xi_lo")
    got = from_vectors(q, t).as_exp_coords()
    exact = xi + lo
    assert rel(got[:, :3], exact[:, :3]).max() <= 1e-15
    assert rel(got[:, 3:], exact[:, 3:]).max() <= 1e-15
    np.testing.assert_array_equal(quatkit.se3.log(from_vectors(q, t)), got)


def test_power_against_mpmath(vectors):
    q, t, h, qo, qo_lo, to, to_lo = arrays(vectors, "se3_power", "q", "t", "h", "q_out", "q_out_lo", "t_out", "t_out_lo")
    x = from_vectors(q, t)
    got = x ** h
    scale_h = np.maximum(1, np.abs(h))
    assert (rotation_error(got.rotation.as_quat(), qo, qo_lo) / scale_h).max() <= 1e-15
    scale = np.maximum(norm(to), norm(t))
    assert (norm((got.translation - to) - to_lo) / scale / scale_h).max() <= 1e-15


def test_sclerp_against_mpmath(vectors):
    q0, t0, q1, t1, h, q, q_lo, t, t_lo = arrays(vectors, "se3_sclerp", "q0", "t0", "q1", "t1", "h", "q", "q_lo", "t", "t_lo")
    got = quatkit.sclerp(from_vectors(q0, t0), from_vectors(q1, t1), h)
    assert_unit_transform(got)
    assert rotation_error(got.rotation.as_quat(), q, q_lo).max() <= 1e-15
    scale = np.maximum.reduce([norm(x) for x in (t, t0, t1)])
    assert (norm((got.translation - t) - t_lo) / scale).max() <= 1e-15


def test_dual_quat_against_mpmath(vectors):
    q, t, dq, lo = arrays(vectors, "dual_quat", "q", "t", "dq", "dq_lo")
    x = from_vectors(q, t)
    got = x.as_dual_quat()
    np.testing.assert_allclose(got[:, :4], dq[:, :4], rtol=0, atol=2 * EPS64)
    e = rel(got[:, 4:] - lo[:, 4:], dq[:, 4:])
    assert e.max() <= 4 * EPS64, e.max() / EPS64
    back = RigidTransform.from_dual_quat(dq)
    assert rel(back.translation, t).max() <= 4 * EPS64
    assert np.all(back.rotation.distance(x.rotation) <= 2 * EPS64)
    again = DualQuaternion(got).to_rigid_transform()
    assert rel(again.translation, t).max() <= 4 * EPS64


# ---------------------------------------------------------------------------------------
# scipy

def test_matches_scipy():
    scipy_transform = pytest.importorskip("scipy.spatial.transform")
    SRT = getattr(scipy_transform, "RigidTransform", None)
    if SRT is None:
        pytest.skip("scipy has no RigidTransform (scipy < 1.16)")
    a = RigidTransform.random(50, rng=1, translation_scale=3.0)
    b = RigidTransform.random(50, rng=2, translation_scale=3.0)
    sa, sb = SRT.from_matrix(a.as_matrix()), SRT.from_matrix(b.as_matrix())
    np.testing.assert_allclose((a * b).as_matrix(), (sa * sb).as_matrix(), atol=1e-14)
    np.testing.assert_allclose(a.inv().as_matrix(), sa.inv().as_matrix(), atol=1e-14)
    p = np.random.default_rng(3).normal(size=(50, 3))
    np.testing.assert_allclose(a.apply(p), sa.apply(p), atol=1e-14)
    np.testing.assert_allclose(a.apply(p, inverse=True), sa.apply(p, inverse=True), atol=1e-14)
    np.testing.assert_allclose(a.as_exp_coords(), sa.as_exp_coords(), atol=1e-12)
    xi = a.as_exp_coords()
    np.testing.assert_allclose(RigidTransform.from_exp_coords(xi).as_matrix(), SRT.from_exp_coords(xi).as_matrix(), atol=1e-14)
    ours, theirs = a.as_dual_quat(), sa.as_dual_quat()  # scipy: [x, y, z, w] twice
    theirs = theirs[:, [3, 0, 1, 2, 7, 4, 5, 6]]
    sign = np.sign(np.sum(ours[:, :4] * theirs[:, :4], -1))[:, None]
    np.testing.assert_allclose(ours, sign * theirs, atol=1e-14)
    np.testing.assert_allclose(RigidTransform.from_dual_quat(ours).as_matrix(), SRT.from_dual_quat(theirs[:, [1, 2, 3, 0, 5, 6, 7, 4]]).as_matrix(), atol=1e-14)
    t, r = a.as_components()
    st_, sr = sa.as_components()
    np.testing.assert_allclose(t, st_, atol=1e-14)
    assert np.all(r.distance(Rotation.from_scipy(sr)) < 1e-14)
    w = np.random.default_rng(4).uniform(0.1, 2, size=50)
    np.testing.assert_allclose(a.mean(w).as_matrix(), sa.mean(w).as_matrix(), atol=1e-12)
    np.testing.assert_allclose(RigidTransform.from_translation(p).as_matrix(), SRT.from_translation(p).as_matrix())
    np.testing.assert_allclose(RigidTransform.from_rotation(r).as_matrix(), SRT.from_rotation(sr).as_matrix(), atol=1e-15)


# ---------------------------------------------------------------------------------------
# Constructors, conversions, composition


def test_conventions():
    t = RigidTransform.from_components([1.0, 2.0, 3.0], Rotation.from_rotvec([0, 0, np.pi / 2]))
    np.testing.assert_allclose(t.apply([1.0, 0.0, 0.0]), [1.0, 3.0, 3.0], atol=1e-15)
    shift = RigidTransform.from_translation([1.0, 0.0, 0.0])
    # "shift first, then t"
    np.testing.assert_allclose((t * shift).apply([0.0, 0.0, 0.0]), t.apply(shift.apply([0.0, 0.0, 0.0])), atol=1e-15)
    m = t.as_matrix()
    np.testing.assert_array_equal(m[3], [0, 0, 0, 1])
    np.testing.assert_allclose(m[:3, 3], [1, 2, 3])
    np.testing.assert_allclose(np.asarray(t), np.r_[t.rotation.as_quat(), t.translation])
    assert RigidTransform(m) == t or RigidTransform(m).approx_equal(t, atol=1e-15)
    dq = t.as_dual_quat()
    qr, qd = quatkit.Quaternion(dq[:4]), quatkit.Quaternion(dq[4:])
    np.testing.assert_allclose((2 * qd * qr.conj()).components, [0, 1, 2, 3], atol=1e-15)


def test_rotation_on_either_side():
    r = Rotation.random(4, rng=5)
    t = RigidTransform.random(4, rng=6)
    p = np.random.default_rng(7).normal(size=(4, 3))
    np.testing.assert_allclose((r * t).apply(p), r.apply(t.apply(p)), atol=1e-14)
    np.testing.assert_allclose((t * r).apply(p), t.apply(r.apply(p)), atol=1e-14)
    assert isinstance(r * t, RigidTransform) and isinstance(t * r, RigidTransform)
    assert_unit_transform(r * t)
    with pytest.raises(TypeError, match="float32"):
        _ = r.astype(np.float32) * t
    with pytest.raises(TypeError):
        _ = t * quatkit.Quaternion([1.0, 0, 0, 0])


def test_inverse_power_and_identity():
    t = RigidTransform.random((3, 2), rng=8, translation_scale=5.0)
    one = RigidTransform.identity((3, 2))
    assert np.all((t * t.inv()).approx_equal(one, atol=1e-13))  # |t| up to ~15: a few ulps
    assert np.all((t ** -1).approx_equal(t.inv(), atol=1e-13))
    half = t ** 0.5
    assert np.all((half * half).approx_equal(t, atol=1e-13))
    assert np.all((t ** np.zeros((3, 1))).approx_equal(one, atol=0))
    assert np.all((t ** 1).approx_equal(t, atol=1e-13))
    assert RigidTransform.identity().shape == () and RigidTransform.identity(dtype=np.float32).dtype == np.float32


def test_matrix_checks():
    shear = np.eye(4)
    shear[0, 1] = 0.5
    with pytest.raises(ValueError, match="orthogonalize=True"):
        RigidTransform.from_matrix(shear)
    t = RigidTransform.from_matrix(shear, orthogonalize=True)
    assert_unit_transform(t)
    bad_row = np.eye(4)
    bad_row[3, 0] = 1e-3
    with pytest.raises(ValueError):
        RigidTransform.from_matrix(bad_row)
    with pytest.raises(ValueError):
        RigidTransform.from_matrix(bad_row, orthogonalize=True)
    m = np.tile(np.eye(4), (3, 1, 1))
    m[2, 0, 3] = np.nan
    with pytest.raises(ValueError, match=r"from_matrix: matrix: element 2 has a non-finite"):
        RigidTransform.from_matrix(m)
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4, 4\)"):
        RigidTransform.from_matrix(np.eye(3))


def test_mean_axes_and_weights():
    t = RigidTransform.random((4, 3), rng=9)
    assert t.mean().shape == () and t.mean(axis=0).shape == (3,) and t.mean(axis=1).shape == (4,)
    m = t.mean(axis=0)
    np.testing.assert_allclose(m.translation, t.translation.mean(axis=0), atol=1e-15)
    assert np.all(m.rotation.distance(t.rotation.mean(axis=0)) < 1e-15)
    with pytest.raises(ValueError, match="non-negative"):
        t.mean(-np.ones((4, 3)))


def test_random_is_reproducible():
    a = RigidTransform.random(10, rng=3, translation_scale=2.0)
    assert np.all(a == RigidTransform.random(10, rng=3, translation_scale=2.0))
    assert RigidTransform.random(1000, rng=1, translation_scale=2.0).translation.std() == pytest.approx(2.0, rel=0.1)
    with pytest.raises(ValueError, match="translation_scale"):
        RigidTransform.random(3, rng=1, translation_scale=-1.0)


# ---------------------------------------------------------------------------------------
# The array behaviour


def test_array_behaviour():
    t = RigidTransform.random((4, 3), rng=10)
    assert t.shape == (4, 3) and t.ndim == 2 and t.size == 12 and len(t) == 4 and not t.single
    np.testing.assert_array_equal(np.asarray(t[1:3, ::2]), np.asarray(t)[1:3, ::2])
    np.testing.assert_array_equal(np.asarray(t[[0, 2]]), np.asarray(t)[[0, 2]])
    np.testing.assert_array_equal(np.asarray(t[np.asarray(t.translation[..., 0] > 0)]), np.asarray(t)[t.translation[..., 0] > 0])
    assert t[-1, 2].single and np.all(t[-1, 2] == t[3, 2])
    assert [x.shape for x in t] == [(3,)] * 4
    assert t.reshape(-1).shape == (12,) and t.reshape(2, 6).shape == (2, 6)
    for u in (pickle.loads(pickle.dumps(t)), copy.copy(t), copy.deepcopy(t)):
        np.testing.assert_array_equal(np.asarray(u), np.asarray(t))
    f = t.astype(np.float32)
    assert f.dtype == np.float32 and f.apply(np.zeros(3, np.float32)).dtype == np.float32
    assert_unit_transform(f)
    assert repr(t[0, 0]).startswith("RigidTransform.from_components(")
    with pytest.raises(TypeError, match="len"):
        len(RigidTransform.identity())
    with pytest.raises(IndexError):
        t[4]
    v = np.asarray(t)
    with pytest.raises(ValueError):
        v[0, 0, 0] = 2.0  # a read-only view


def test_broadcasting():
    a = RigidTransform.random((3, 1), rng=11)
    b = RigidTransform.random((1, 4), rng=12)
    assert (a * b).shape == (3, 4)
    assert a.apply(np.zeros((4, 3))).shape == (3, 4, 3)
    assert (a ** np.linspace(0, 1, 4)).shape == (3, 4)
    assert quatkit.sclerp(a, b, 0.5).shape == (3, 4)
    assert (a == b).shape == (3, 4)
    with pytest.raises(ValueError, match="broadcast"):
        _ = RigidTransform.random(3, rng=1) * RigidTransform.random(4, rng=1)


@pytest.mark.parametrize("inverse", [False, True])
def test_one_point_in_any_form_is_the_batch_answer(inverse):
    # one transform and one point take a fast path: lists, tuples and float64 arrays of any
    # strides give the batch kernel's value, and bad values still get its errors
    t = RigidTransform.random(rng=3)
    expected = t.apply(np.array([[1.0, -2.0, 0.5]] * 20), inverse=inverse)[0]
    strided = np.array([1.0, 9.0, -2.0, 9.0, 0.5, 9.0])[::2]
    for p in ([1.0, -2.0, 0.5], (1.0, -2.0, 0.5), np.array([1.0, -2.0, 0.5]), strided, [1, -2, 0.5]):
        np.testing.assert_array_equal(t.apply(p, inverse=inverse), expected)
    with pytest.raises(ValueError, match=r"RigidTransform.apply: points: has a non-finite"):
        t.apply(np.array([1.0, np.inf, 0.5]), inverse=inverse)
    with pytest.raises(ValueError, match=r"RigidTransform.apply: the result overflows .* p = \[1.7e308, 1.7e308, 1.7e308\]"):
        t.apply(np.full(3, 1.7e308), inverse=inverse)


def test_float32_end_to_end():
    xi = np.random.default_rng(13).uniform(-1, 1, size=(5, 6)).astype(np.float32)  # |ω| < π: no wrap
    t = RigidTransform.from_exp_coords(xi)
    assert t.dtype == np.float32 and t.as_exp_coords().dtype == np.float32 and t.as_matrix().dtype == np.float32
    np.testing.assert_allclose(t.as_exp_coords(), xi, atol=2e-5)
    assert_unit_transform(t * t)
    with pytest.raises(TypeError, match="float32"):
        _ = t * RigidTransform.random(5, rng=1)
    with pytest.raises(TypeError, match="float64"):
        t.apply(np.zeros(3))


# ---------------------------------------------------------------------------------------
# Hostile input


def test_errors_name_parameter_and_element():
    xi = np.zeros((2, 6))
    xi[1, 4] = np.inf
    with pytest.raises(ValueError, match=r"from_exp_coords: xi: element 1 has a non-finite"):
        RigidTransform.from_exp_coords(xi)
    with pytest.raises(ValueError, match=r"apply: points: has a non-finite"):
        RigidTransform.identity().apply([np.nan, 0.0, 0.0])
    with pytest.raises(TypeError, match="rotation: expected a Rotation"):
        RigidTransform.from_components([0, 0, 0], [1, 0, 0, 0])
    with pytest.raises(TypeError, match="expected a RigidTransform"):
        quatkit.sclerp(RigidTransform.identity(), "x", 0.5)
    with pytest.raises(ValueError, match="sclerp: t"):
        quatkit.sclerp(RigidTransform.identity(), RigidTransform.identity(), np.nan)
    with pytest.raises(TypeError):
        RigidTransform.from_exp_coords("abc")
    big = RigidTransform.from_translation([1.7e308, 0, 0])
    with pytest.raises(ValueError, match="overflow"):
        _ = big * big
    with pytest.raises((MemoryError, ValueError)):
        RigidTransform.identity((2**40, 2**30))
    with pytest.raises(ValueError, match="dimensions"):
        RigidTransform.identity((1,) * 70)


@pytest.mark.parametrize("payload", [
    np.array([[2.0, 0, 0, 0, 0, 0, 0]]),        # not unit
    np.array([[1.0, 0, 0, 0, np.nan, 0, 0]]),   # NaN translation
    np.zeros((2, 4)),                           # wrong width
])
def test_unpickling_checks(payload):
    with pytest.raises((ValueError, TypeError)):
        quatkit._core._rigid_transform_from_array(payload)


@st.composite
def transforms(draw):
    r = draw(rotations(max_dims=1))
    t = draw(hostile_arrays((3,), finite=True, max_lead_dims=1, wrong_tail=False))
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")  # the test's own cast of hostile values
            return RigidTransform.from_components(np.asarray(t, dtype=r.dtype), r)
    except (ValueError, TypeError):
        return RigidTransform.from_rotation(r)


def check(v, what):
    if isinstance(v, RigidTransform):
        assert_unit_transform(v, what)
    elif isinstance(v, tuple):
        for i, x in enumerate(v):
            check(x, f"{what}[{i}]")


def guarded(what, f):
    try:
        v = f()
    except BaseException as e:  # noqa: B036 - the point is to see what escapes
        assert_ordinary_exception(e)
        return
    check(v, what)


CONSTRUCTORS = {
    "from_matrix": ((4, 4), lambda a: RigidTransform.from_matrix(a)),
    "from_matrix_orth": ((4, 4), lambda a: RigidTransform.from_matrix(a, orthogonalize=True)),
    "from_exp_coords": ((6,), RigidTransform.from_exp_coords),
    "from_translation": ((3,), RigidTransform.from_translation),
    "from_dual_quat": ((8,), RigidTransform.from_dual_quat),
    "se3.exp": ((6,), quatkit.se3.exp),
    "unpickle": ((7,), quatkit._core._rigid_transform_from_array),
}


@pytest.mark.parametrize("name", sorted(CONSTRUCTORS))
@RIGID_FUZZ
@given(data=st.data())
def test_fuzz_constructors(name, data):
    tail, ctor = CONSTRUCTORS[name]
    a = data.draw(hostile_arrays(tail))
    guarded(name, lambda: ctor(a))


OPERATIONS = {
    "compose": lambda t, u, x, h: t * u,
    "rotation_left": lambda t, u, x, h: u.rotation * t,
    "apply": lambda t, u, x, h: t.apply(x),
    "apply_inverse": lambda t, u, x, h: t.apply(x, inverse=True),
    "pow": lambda t, u, x, h: t ** h,
    "sclerp": lambda t, u, x, h: quatkit.sclerp(t, u, h),
    "inv": lambda t, u, x, h: t.inv(),
    "exp_coords": lambda t, u, x, h: t.as_exp_coords(),
    "mean": lambda t, u, x, h: t.mean(),
    "eq": lambda t, u, x, h: t == u,
    "dual": lambda t, u, x, h: DualQuaternion.from_rigid_transform(t).to_rigid_transform(),
    "plus": lambda t, u, x, h: quatkit.se3.plus(t, x, jacobians=True),
    "minus": lambda t, u, x, h: quatkit.se3.minus(t, u, side="left", jacobians=True),
    "adjoint": lambda t, u, x, h: quatkit.se3.adjoint(t),
    "getitem": lambda t, u, x, h: t[h] if isinstance(h, int) else t[...],
    "pickle": lambda t, u, x, h: pickle.loads(pickle.dumps(t)),
    "astype": lambda t, u, x, h: t.astype(np.float32),
}


@pytest.mark.parametrize("name", sorted(OPERATIONS))
@RIGID_FUZZ
@given(data=st.data())
def test_fuzz_operations(name, data):
    t, u = data.draw(transforms()), data.draw(transforms())
    x = data.draw(hostile_arrays((3,) if "apply" in name else (6,)))
    h = data.draw(reals())
    guarded(name, lambda: OPERATIONS[name](t, u, x, h))


def test_large_results_of_every_width():
    """Results from 4 MiB on live in a memory map: elements of 56 (transforms), 48 (exp
    coordinates), 64 (dual quaternions) and 288 bytes (6×6 matrices) must tile it exactly."""
    n = (32 << 20) // 48 + 1
    xi = np.zeros((n, 6))
    xi[-1] = [0, 0, 0.5, 1, 2, 3]
    t = RigidTransform.from_exp_coords(xi)
    assert t.shape == (n,) and t[-1].approx_equal(RigidTransform.from_exp_coords(xi[-1]), atol=0)
    np.testing.assert_array_equal(t.as_exp_coords()[-1], t[-1].as_exp_coords())
    dq = t.as_dual_quat()
    np.testing.assert_array_equal(dq[-1], t[-1].as_dual_quat())
    assert DualQuaternion(dq).shape == (n,)
    m = quatkit.se3.adjoint(t[: (32 << 20) // 288 + 1])
    np.testing.assert_array_equal(m[-1], quatkit.se3.adjoint(t[(32 << 20) // 288]))
