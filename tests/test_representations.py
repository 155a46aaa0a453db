"""Issue 4 on quatkit.Rotation: Euler angles (24 sequences), modified Rodrigues parameters,
Gibbs vectors, the shortest arc, Wahba's problem (align_vectors) and the chordal mean.

Accuracy is measured against the mpmath vectors of testdata/vectors.json (X + X_lo is the
exact value, see testdata/README.md) and, where scipy's answer is right, against scipy.
The side-by-side figures print with ``pytest -s tests/test_representations.py -k scipy``.
"""

import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import quatkit
from quatkit import GimbalLockWarning, Rotation

from conftest import EPS64 as EPS, random_unit
from test_vectors import arrays, err, norm

SEQS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
ALL_SEQS = SEQS + [s.upper() for s in SEQS]
TAIT_BRYAN = [s for s in ALL_SEQS if s[0].lower() != s[2].lower()]
PROPER = [s for s in ALL_SEQS if s[0].lower() == s[2].lower()]


def is_proper(seq):
    return seq[0].lower() == seq[2].lower()


def rotation_error(computed, hi, lo=None):
    """Angle (rad) between the computed unit quaternion and the reference hi + lo, up to sign:
    twice the component of the error tangent to the sphere (as the Rust accuracy tests)."""
    c = np.asarray(computed, np.float64)
    hi = np.asarray(hi, np.float64)
    lo = np.zeros_like(hi) if lo is None else np.asarray(lo, np.float64)
    c = np.where((np.sum(c * hi, axis=-1) < 0)[..., None], -c, c)
    d = (c - hi) - lo
    radial = np.sum(d * hi, axis=-1)
    return 2 * np.linalg.norm(d - radial[..., None] * hi, axis=-1)


def subset_mask(vectors, section, label_part, exact=False):
    n = len(vectors[section])
    m = np.zeros(n, bool)
    for label, a, b in vectors["meta"]["subsets"][section]:
        if (label == label_part) if exact else (label_part in label):
            m[a:b] = True
    return m


def by_sequence(vectors):
    cases = vectors["euler"]
    out = {}
    for i, c in enumerate(cases):
        out.setdefault(c["seq"], []).append(i)
    return {s: np.array(ix) for s, ix in out.items()}


def lock_distance(seq, mid):
    mid = np.asarray(mid, np.float64)
    if is_proper(seq):
        return np.minimum(np.abs(mid), np.abs(np.pi - mid))
    return np.abs(np.pi / 2 - np.abs(mid))


def scipy_rotation():
    sp = pytest.importorskip("scipy.spatial.transform")
    return sp.Rotation


# ---------------------------------------------------------------------------------------
# Euler angles against the mpmath vectors


def test_euler_vectors_cover_all_24_sequences(vectors):
    assert sorted(by_sequence(vectors)) == sorted(ALL_SEQS)


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_from_euler_against_mpmath(vectors, seq):
    ix = by_sequence(vectors)[seq]
    angles, q, lo = [a[ix] for a in arrays(vectors, "euler", "angles", "q", "q_lo")]
    got = Rotation.from_euler(seq, angles).as_quat()
    e = rotation_error(got, q, lo)
    assert e.max() <= 1e-15, (seq, e.max())


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_as_euler_against_mpmath(vectors, seq):
    """Quaternion -> angles -> quaternion from the rounded reference, measured against that
    input (as the Rust test): no loss at any distance from the lock, the vectors' at-lock
    doubles included; and the angles themselves where they are well conditioned."""
    ix = by_sequence(vectors)[seq]
    angles, q = [a[ix] for a in arrays(vectors, "euler", "angles", "q")]
    r = Rotation.from_quat(q)
    e = r.as_euler(seq, suppress_warnings=True)
    back = Rotation.from_euler(seq, e).as_quat()
    round_trip = rotation_error(back, r.as_quat())
    assert round_trip.max() <= 1e-15, (seq, round_trip.max())
    near = lock_distance(seq, angles[:, 1]) <= 1e-7
    assert near.sum() >= 10 and round_trip[near].max() <= 1e-15
    # the angles: ranges always; values where no lock is near (cond ~ 1/sin of the distance)
    mid = e[:, 1]
    if is_proper(seq):
        assert np.all((mid >= 0) & (mid <= np.pi))
    else:
        assert np.all(np.abs(mid) <= np.pi / 2)
    assert np.all(np.abs(e[:, [0, 2]]) <= np.pi)
    far = lock_distance(seq, angles[:, 1]) > 1e-2
    d = np.abs(np.angle(np.exp(1j * (e[far] - angles[far]))))
    assert d.max() <= 2e-13, (seq, d.max())


def test_euler_accuracy_summary(vectors):
    """All 1440 cases at once (the figure the README quotes)."""
    angles, q, lo = arrays(vectors, "euler", "angles", "q", "q_lo")
    seqs = [c["seq"] for c in vectors["euler"]]
    worst_from = worst_round = worst_near = 0.0
    for seq, ix in by_sequence(vectors).items():
        worst_from = max(worst_from, rotation_error(Rotation.from_euler(seq, angles[ix]).as_quat(), q[ix], lo[ix]).max())
        r = Rotation.from_quat(q[ix])
        back = Rotation.from_euler(seq, r.as_euler(seq, suppress_warnings=True)).as_quat()
        e = rotation_error(back, r.as_quat())
        worst_round = max(worst_round, e.max())
        worst_near = max(worst_near, e[lock_distance(seq, angles[ix, 1]) <= 1e-7].max())
    print(f"\nEuler vs mpmath, {len(seqs)} cases: angles->q {worst_from:.2e} rad, "
          f"q->angles->q {worst_round:.2e} rad, within 1e-7 of lock {worst_near:.2e} rad")
    assert max(worst_from, worst_round, worst_near) <= 1e-15


# ---------------------------------------------------------------------------------------
# Sweeps towards gimbal lock


def lock_sweep_angles(seq, rng, deltas, n):
    """n random outer-angle pairs for every middle angle lock ∓ delta (both locks)."""
    locks = [0.0, np.pi] if is_proper(seq) else [-np.pi / 2, np.pi / 2]
    rows = []
    for lock in locks:
        for d in deltas:
            mid = lock - d if lock > 0 else lock + d
            a = rng.uniform(-np.pi, np.pi, (n, 3))
            a[:, 1] = mid
            rows.append(a)
    return np.concatenate(rows)


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_gimbal_lock_sweep(seq, rng):
    """≤ 1e-15 rad round trip at every distance from the lock down to 1e-16, and exactly at
    the lock (where the convention applies)."""
    deltas = [0.3] + [10.0**-k for k in range(1, 17)]
    a = lock_sweep_angles(seq, rng, deltas, 40)
    r = Rotation.from_euler(seq, a)
    e = r.as_euler(seq, suppress_warnings=True)
    back = Rotation.from_euler(seq, e)
    err = rotation_error(back.as_quat(), r.as_quat())
    assert err.max() <= 1e-15, (seq, err.max())
    # within 1e-7 of the lock specifically
    near = lock_distance(seq, a[:, 1]) <= 1e-7
    assert near.sum() > 100 and err[near].max() <= 1e-15


def test_gimbal_lock_side_by_side_with_scipy(rng):
    """quatkit keeps ≤ 1e-15 rad within 1e-7 of the lock; scipy's as_euler switches to its
    lock branch below a threshold and loses about twice the distance to the lock there."""
    S = scipy_rotation()
    print("\nEuler round trip q -> angles -> q near gimbal lock, worst over 24 sequences (rad):")
    print(f"{'distance to lock':>18} {'quatkit':>10} {'scipy':>10}")
    for d in [1e-5, 1e-7, 1e-8, 1e-10, 1e-12]:
        worst_q = worst_s = 0.0
        for seq in ALL_SEQS:
            a = lock_sweep_angles(seq, rng, [d], 50)
            r = Rotation.from_euler(seq, a)
            back = Rotation.from_euler(seq, r.as_euler(seq, suppress_warnings=True))
            eq = rotation_error(back.as_quat(), r.as_quat()).max()
            s = S.from_quat(r.as_quat(scalar_first=False))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                es = s.as_euler(seq)
            es_q = S.from_euler(seq, es).as_quat()
            es_q = np.concatenate([es_q[:, 3:], es_q[:, :3]], axis=1)  # to [w, x, y, z]
            e_s = rotation_error(es_q, r.as_quat()).max()
            assert eq <= 1e-15, (seq, d, eq)
            assert eq <= max(e_s, 1e-15), (seq, d, eq, e_s)
            worst_q, worst_s = max(worst_q, eq), max(worst_s, e_s)
        print(f"{d:>18.0e} {worst_q:>10.2e} {worst_s:>10.2e}")


# ---------------------------------------------------------------------------------------
# The lock convention and its warning


def exact_lock(seq):
    """A rotation exactly at the lock of seq: β = 0 (proper) or a quarter turn about the middle
    axis, built exactly (Tait–Bryan)."""
    if is_proper(seq):
        return Rotation.from_euler(seq, [0.5, 0.0, 0.25])
    j = "xyz".index(seq[1].lower())
    q = [math.sqrt(0.5), 0.0, 0.0, 0.0]
    q[j + 1] = math.sqrt(0.5)
    return Rotation.from_quat(q)


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_exact_lock_warns_sets_third_angle_zero_and_round_trips(seq):
    r = exact_lock(seq)
    with pytest.warns(GimbalLockWarning, match="gimbal lock"):
        e = r.as_euler(seq)
    assert e[2] == 0.0
    assert Rotation.from_euler(seq, e).distance(r) <= 1e-15
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        e2 = r.as_euler(seq, suppress_warnings=True)
    np.testing.assert_array_equal(e, e2)


def test_lock_warning_counts_the_elements_and_is_a_user_warning():
    assert issubclass(GimbalLockWarning, UserWarning)
    assert quatkit.GimbalLockWarning is GimbalLockWarning
    locked = exact_lock("xyz")
    many = Rotation.concatenate([locked, Rotation.from_euler("xyz", [0.1, 0.2, 0.3]), locked])
    with pytest.warns(GimbalLockWarning, match="2 of 3"):
        e = many.as_euler("xyz")
    assert e.shape == (3, 3) and e[0, 2] == 0.0 and e[2, 2] == 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        Rotation.from_euler("xyz", [[0.1, 1.5707963, 0.3]]).as_euler("xyz")  # near, not at: no warning
        many.as_euler("xyz", suppress_warnings=True)


def test_double_pi_over_2_is_not_an_exact_lock():
    """float(π/2) is 6e-17 below π/2: a defined angle set, reproduced exactly, no warning."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r = Rotation.from_euler("zyx", [0.3, np.pi / 2, -0.4])
        e = r.as_euler("zyx")
    assert Rotation.from_euler("zyx", e).distance(r) <= 1e-15


# ---------------------------------------------------------------------------------------
# Shapes, degrees, short sequences, errors


def test_euler_shapes_and_dtypes(rng):
    a = rng.uniform(-1, 1, (4, 5, 3))
    r = Rotation.from_euler("ZXZ", a)
    assert r.shape == (4, 5)
    e = r.as_euler("ZXZ")
    assert e.shape == (4, 5, 3)
    one = Rotation.from_euler("xyz", [0.1, 0.2, 0.3])
    assert one.shape == () and one.as_euler("xyz").shape == (3,)
    r32 = Rotation.from_euler("xyz", a.astype(np.float32))
    assert r32.dtype == np.float32
    e32 = r32.as_euler("xyz")
    assert e32.dtype == np.float32
    assert np.abs(e32 - a).max() < 1e-5
    assert Rotation.from_euler("xyz", np.zeros((0, 3))).shape == (0,)
    assert Rotation.identity(0).as_euler("xyz").shape == (0, 3)
    # a NumPy float32 scalar gives float32
    assert Rotation.from_euler("x", np.float32(0.5)).dtype == np.float32


def test_degrees(rng):
    a = rng.uniform(-np.pi, np.pi, (50, 3))
    a[:, 1] = rng.uniform(-1.5, 1.5, 50)
    deg = np.degrees(a)
    r_deg = Rotation.from_euler("YXZ", deg, degrees=True)
    r_rad = Rotation.from_euler("YXZ", a)
    assert np.max(r_deg.distance(r_rad)) <= 2e-15
    np.testing.assert_allclose(r_rad.as_euler("YXZ", degrees=True), np.degrees(r_rad.as_euler("YXZ")), rtol=1e-15, atol=1e-13)
    assert Rotation.from_euler("z", 90, degrees=True).distance(Rotation.from_axis_angle([0, 0, 1], np.pi / 2)) <= 1e-16


def test_one_and_two_axis_sequences(rng):
    r = Rotation.from_euler("z", 0.5)
    assert r.shape == ()
    assert r.distance(Rotation.from_axis_angle([0, 0, 1], 0.5)) <= 1e-16
    t = rng.uniform(-3, 3, (6, 2))
    rz = Rotation.from_euler("Y", t)  # every element an angle: shape (6, 2)
    assert rz.shape == (6, 2)
    assert np.max(rz.distance(Rotation.from_axis_angle([0, 1, 0], t))) <= 1e-16
    assert Rotation.from_euler("x", [0.1, 0.2, 0.3]).shape == (3,)
    xy = Rotation.from_euler("xy", t)
    assert xy.shape == (6,)
    expect = Rotation.from_axis_angle([0, 1, 0], t[:, 1]) * Rotation.from_axis_angle([1, 0, 0], t[:, 0])
    assert np.max(xy.distance(expect)) <= 1e-15
    XY = Rotation.from_euler("XY", t)  # intrinsic: about x, then the moved y
    expect = Rotation.from_axis_angle([1, 0, 0], t[:, 0]) * Rotation.from_axis_angle([0, 1, 0], t[:, 1])
    assert np.max(XY.distance(expect)) <= 1e-15
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 2\)"):
        Rotation.from_euler("xy", rng.uniform(size=(6, 3)))
    with pytest.raises(ValueError, match="3 axes"):
        xy.as_euler("xy")


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_intrinsic_is_extrinsic_reversed(seq, rng):
    a = rng.uniform(-3, 3, (20, 3))
    rev = seq[::-1].swapcase()
    r1 = Rotation.from_euler(seq, a)
    r2 = Rotation.from_euler(rev, a[:, ::-1])
    assert np.max(r1.distance(r2)) <= 1e-15


@pytest.mark.parametrize("bad", ["", "xyzx", "xxz", "xYz", "abc", "x y", "xyy"])
def test_bad_sequences(bad):
    with pytest.raises(ValueError, match="Euler sequence"):
        Rotation.from_euler(bad, [0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="Euler sequence"):
        Rotation.identity().as_euler(bad)


def test_euler_non_finite_names_the_element():
    a = np.zeros((3, 3))
    a[1, 2] = np.nan
    with pytest.raises(ValueError, match=r"Rotation.from_euler: angles: element 1 .*non-finite"):
        Rotation.from_euler("xyz", a)


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_euler_matches_scipy_away_from_lock(seq, rng):
    S = scipy_rotation()
    a = rng.uniform(-np.pi, np.pi, (200, 3))
    a[:, 1] = rng.uniform(0.1, np.pi - 0.1, 200) if is_proper(seq) else rng.uniform(-1.4, 1.4, 200)
    ours = Rotation.from_euler(seq, a)
    theirs = Rotation.from_scipy(S.from_euler(seq, a))
    assert np.max(ours.distance(theirs)) <= 2e-15
    np.testing.assert_allclose(ours.as_euler(seq), S.from_euler(seq, a).as_euler(seq), atol=1e-12)


# ---------------------------------------------------------------------------------------
# Modified Rodrigues parameters and Gibbs vectors


def test_mrp_against_mpmath(vectors):
    q, p, lo = arrays(vectors, "mrp", "q", "p", "p_lo")
    got = Rotation.from_quat(q).as_mrp()
    e = norm(err(got, p, lo))
    either = subset_mask(vectors, "mrp", "either_shadow")
    e[either] = np.minimum(e[either], norm(err(-got[either], p[either], lo[either])))
    assert e.max() <= 4 * EPS, e.max() / EPS
    assert np.all(norm(got) <= 1.0 + 2 * EPS)  # = 1 at θ = π, up to the rounding of the norm


def test_mrp_to_quat_against_mpmath(vectors):
    p, q, lo = arrays(vectors, "mrp_to_quat", "p", "q", "q_lo")
    e = rotation_error(Rotation.from_mrp(p).as_quat(), q, lo)
    assert e.max() <= 5e-16, e.max()


def test_mrp_shadow_set_and_bound(rng):
    r = Rotation.random(1000, rng=3)
    p = r.as_mrp()
    n = np.linalg.norm(p, axis=-1)
    assert np.all(n <= 1.0)
    shadow = -p / (n**2)[:, None]
    assert np.max(Rotation.from_mrp(shadow).distance(r)) <= 2e-15
    assert np.max(Rotation.from_mrp(p).distance(r)) <= 1e-15
    half = Rotation.from_axis_angle([0, 0, 1], np.pi)
    np.testing.assert_allclose(np.abs(half.as_mrp()), [0, 0, 1], atol=1e-16)
    assert Rotation.from_mrp(np.full(3, 1e200)).shape == ()  # |p|² would overflow: the shadow
    with pytest.raises(ValueError, match=r"element 1: .*non-finite"):
        Rotation.from_mrp([[0, 0, 0], [np.inf, 0, 0]])


def test_gibbs_against_mpmath(vectors):
    q, g, lo = arrays(vectors, "gibbs", "q", "g", "g_lo")
    got = Rotation.from_quat(q).as_gibbs()
    gn = norm(g)
    rel = norm(err(got, g, lo)) / np.where(gn > 0, gn, 1.0)
    assert rel.max() <= 4 * EPS, rel.max() / EPS


def test_gibbs_to_quat_against_mpmath(vectors):
    g, q, lo = arrays(vectors, "gibbs_to_quat", "g", "q", "q_lo")
    e = rotation_error(Rotation.from_gibbs(g).as_quat(), q, lo)
    assert e.max() <= 5e-16, e.max()


def test_gibbs_has_no_180_degree_rotation():
    half = Rotation.from_quat([[1, 0, 0, 0], [0, 0, 1, 0]])
    with pytest.raises(ValueError, match=r"Rotation.as_gibbs: element 1: a 180° rotation has no Gibbs vector"):
        half.as_gibbs()
    with pytest.raises(ValueError, match=r"^Rotation.as_gibbs: a 180° rotation"):
        half[1].as_gibbs()
    r = Rotation.from_axis_angle([1, 2, 3], np.pi - 1e-8)
    g = r.as_gibbs()
    assert Rotation.from_gibbs(g).distance(r) <= 1e-15


def test_mrp_gibbs_match_scipy(rng):
    S = scipy_rotation()
    r = Rotation.random(500, rng=int(rng.integers(1 << 62)))
    s = r.to_scipy()
    np.testing.assert_allclose(r.as_mrp(), s.as_mrp(), atol=1e-15)
    assert np.max(Rotation.from_mrp(s.as_mrp()).distance(r)) <= 2e-15
    q = r.as_quat()  # scipy has no Gibbs vectors: compare with v/w
    np.testing.assert_allclose(r.as_gibbs(), q[:, 1:] / q[:, :1], rtol=1e-14)


def test_mrp_gibbs_float32():
    r = Rotation.random(10, rng=1, dtype=np.float32)
    assert r.as_mrp().dtype == np.float32 and r.as_gibbs().dtype == np.float32
    assert Rotation.from_mrp(r.as_mrp()).dtype == np.float32
    assert np.max(Rotation.from_gibbs(r.as_gibbs()).astype(np.float64).distance(r.astype(np.float64))) < 1e-6
    with pytest.raises(TypeError, match="float32"):
        Rotation.from_two_vectors(np.ones(3, np.float32), np.ones(3, np.float64))


# ---------------------------------------------------------------------------------------
# Shortest arc


def test_two_vectors_against_mpmath(vectors):
    a, b, q, lo = arrays(vectors, "two_vectors", "a", "b", "q", "q_lo")
    e = rotation_error(Rotation.from_two_vectors(a, b).as_quat(), q, lo)
    anti = subset_mask(vectors, "two_vectors", "antiparallel")
    print(f"\nshortest arc vs mpmath: all {e.max():.2e} rad, near 180° {e[anti].max():.2e} rad")
    assert e.max() <= 1e-15, e.max()
    assert e[anti].max() <= 1e-15


def test_two_vectors_near_180_side_by_side_with_scipy(vectors):
    """scipy's align_vectors with one pair is its shortest arc (it maps b onto a, so the arc
    a -> b is align_vectors([b], [a])). Near π scipy loses digits; quatkit does not."""
    S = scipy_rotation()
    a, b, q, lo = arrays(vectors, "two_vectors", "a", "b", "q", "q_lo")
    ours = rotation_error(Rotation.from_two_vectors(a, b).as_quat(), q, lo)
    print("\nshortest arc near 180° vs mpmath, worst (rad):")
    print(f"{'angle':>12} {'quatkit':>10} {'scipy':>10}")
    worse = 0
    for k in range(1, 16):
        m = subset_mask(vectors, "two_vectors", f"near_antiparallel_pi-1e-{k}", exact=True)
        m &= (norm(a) > 1e-50) & (norm(a) < 1e50) & (norm(b) > 1e-50) & (norm(b) < 1e50)
        theirs = []
        for i in np.flatnonzero(m):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                r = S.align_vectors(b[i][None], a[i][None])[0]
            x, y, z, w = r.as_quat()
            theirs.append(rotation_error([w, x, y, z], q[i], lo[i]))
        theirs = np.array(theirs)
        print(f"{'pi - 1e-%d' % k:>12} {ours[m].max():>10.2e} {theirs.max():>10.2e}")
        assert ours[m].max() <= 1e-15
        if k >= 4:
            worse += theirs.max() > ours[m].max()
    assert worse == 12  # scipy is worse at every step from π − 1e-4 on (it loses ~eps/δ)


def test_two_vectors_edge_cases():
    a = np.array([1.0, 2.0, 3.0])
    r = Rotation.from_two_vectors(a, -2 * a)  # exactly opposite: a half turn, convention
    assert r.magnitude() == np.pi or abs(r.magnitude() - np.pi) <= 1e-15
    np.testing.assert_allclose(r.apply(a), -a, atol=1e-14)
    assert Rotation.from_two_vectors([0, 0, 5], [0, 0, 1]).magnitude() == 0.0
    with pytest.raises(ValueError, match=r"element 2: a vector is zero"):
        Rotation.from_two_vectors([[1, 0, 0], [0, 1, 0], [0, 0, 0]], [1, 1, 1])
    with pytest.raises(ValueError, match=r"^Rotation.from_two_vectors: a vector is zero"):
        Rotation.from_two_vectors([1, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match="broadcast"):
        Rotation.from_two_vectors(np.ones((2, 3)), np.ones((3, 3)))


def test_two_vectors_broadcasts_and_maps_a_to_b(rng):
    a = rng.standard_normal((5, 1, 3))
    b = rng.standard_normal((4, 3)) * 7
    r = Rotation.from_two_vectors(a, b)
    assert r.shape == (5, 4)
    ah = a / np.linalg.norm(a, axis=-1, keepdims=True)
    bh = b / np.linalg.norm(b, axis=-1, keepdims=True)
    np.testing.assert_allclose(r.apply(ah), np.broadcast_to(bh, (5, 4, 3)), atol=2e-15)
    cos = np.clip(np.sum(ah * bh, axis=-1), -1, 1)
    np.testing.assert_allclose(r.magnitude(), np.arccos(cos), atol=1e-7)  # the smallest angle
    r32 = Rotation.from_two_vectors(a.astype(np.float32), [0, 0, 1])
    assert r32.dtype == np.float32 and r32.shape == (5, 1)


# ---------------------------------------------------------------------------------------
# Wahba's problem


def align_cases(vectors):
    for i, c in enumerate(vectors["align"]):
        a, b = np.array(c["a"], np.float64), np.array(c["b"], np.float64)
        w = None if c["weights"] is None else np.array(c["weights"], np.float64)
        yield i, a, b, w, np.array(c["q"]), np.array(c["q_lo"]), c["rssd"], c["rssd_lo"]


def test_align_vectors_against_mpmath(vectors):
    noise_free = subset_mask(vectors, "align", "noise_free")
    worst = worst_spread = worst_rssd = 0.0
    for i, a, b, w, q, lo, rssd_ref, rssd_lo in align_cases(vectors):
        r, rssd = Rotation.align_vectors(a, b, w)
        assert r.shape == () and isinstance(rssd, float)
        e = rotation_error(r.as_quat(), q, lo)
        worst = max(worst, e)
        if len(a) >= 3 and noise_free[i]:
            worst_spread = max(worst_spread, e)
        ww = np.ones(len(b)) if w is None else w
        scale = math.sqrt(np.sum(ww * np.sum(b * b, axis=-1)))
        worst_rssd = max(worst_rssd, abs((rssd - rssd_ref) - rssd_lo) / scale)
    print(f"\nalign_vectors vs mpmath: rotation {worst:.2e} rad (noise-free N>=3: {worst_spread:.2e}), rssd {worst_rssd:.2e} rel")
    assert worst <= 5e-15
    assert worst_spread <= 2e-15
    assert worst_rssd <= 2e-15


def test_align_vectors_proper_on_mirrored_data(vectors):
    mirrored = subset_mask(vectors, "align", "mirrored")
    for i, a, b, w, q, lo, *_ in align_cases(vectors):
        if mirrored[i]:
            r, rssd = Rotation.align_vectors(a, b, w)
            assert abs(np.linalg.det(r.as_matrix()) - 1) <= 1e-15
            assert rssd > 0
            assert rotation_error(r.as_quat(), q, lo) <= 5e-15


def test_align_vectors_side_by_side_with_scipy(vectors):
    """The same 300 sets through scipy: quatkit's worst rotation error is below scipy's and no
    set is worse than scipy's beyond rounding (4e-15 rad), and its rssd is accurate where
    scipy's cancels: scipy takes the root
    of Σw(|a|² + |b|²) − 2λ, which loses everything when the fit is nearly exact."""
    S = scipy_rotation()
    noisy = subset_mask(vectors, "align", "noisy")
    worst_q = worst_s = rssd_q = rssd_s = 0.0
    for i, a, b, w, q, lo, rssd_ref, rssd_lo in align_cases(vectors):
        r, rssd = Rotation.align_vectors(a, b, w)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            s, s_rssd = S.align_vectors(a, b, w)[:2]
        x, y, z, ww = s.as_quat()
        e_q, e_s = rotation_error(r.as_quat(), q, lo), rotation_error([ww, x, y, z], q, lo)
        worst_q, worst_s = max(worst_q, e_q), max(worst_s, e_s)
        assert e_q <= max(4e-15, e_s), i
        ww_ = np.ones(len(b)) if w is None else w
        scale = math.sqrt(np.sum(ww_ * np.sum(b * b, axis=-1)))
        rssd_q = max(rssd_q, abs((rssd - rssd_ref) - rssd_lo) / scale)
        rssd_s = max(rssd_s, abs((s_rssd - rssd_ref) - rssd_lo) / scale)
        if noisy[i]:  # there scipy's rssd is right too
            assert abs(rssd - s_rssd) <= 1e-6 * rssd_ref, i
    print(f"\nalign_vectors vs mpmath, 300 sets: rotation quatkit {worst_q:.2e} rad, scipy {worst_s:.2e} rad; "
          f"rssd (relative to sqrt(sum w|b|^2)) quatkit {rssd_q:.2e}, scipy {rssd_s:.2e}")
    assert rssd_q <= 2e-15 and rssd_q <= rssd_s
    assert worst_q <= worst_s


def test_align_vectors_shapes_and_errors(rng):
    truth = Rotation.random(rng=4)
    b = rng.standard_normal((6, 3))
    a = truth.apply(b)
    r, rssd = Rotation.align_vectors(a, b)
    assert r.distance(truth) <= 1e-15 and rssd <= 1e-14
    r, rssd = Rotation.align_vectors(a, b, np.arange(1.0, 7.0))
    assert r.distance(truth) <= 1e-15
    # one pair, as (3,) or (1, 3): the shortest arc from b to a
    r1, _ = Rotation.align_vectors([0, 1, 0], [1, 0, 0])
    np.testing.assert_allclose(r1.apply([1, 0, 0]), [0, 1, 0], atol=1e-15)
    assert Rotation.align_vectors([[0, 1, 0]], [[1, 0, 0]], [2.0])[0].distance(r1) == 0
    r32, rssd32 = Rotation.align_vectors(a.astype(np.float32), b.astype(np.float32))
    assert r32.dtype == np.float32 and isinstance(rssd32, np.float32)
    with pytest.raises(ValueError, match="pair up"):
        Rotation.align_vectors(a, b[:5])
    with pytest.raises(ValueError, match=r"weights must have shape \(6,\)"):
        Rotation.align_vectors(a, b, np.ones(5))
    with pytest.raises(ValueError, match="non-negative"):
        Rotation.align_vectors(a, b, -np.ones(6))
    with pytest.raises(ValueError, match="do not determine"):
        Rotation.align_vectors([[1, 0, 0], [2, 0, 0]], [[1, 0, 0], [3, 0, 0]])
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        Rotation.align_vectors(np.ones((2, 2, 3)), np.ones((2, 2, 3)))


# ---------------------------------------------------------------------------------------
# Mean


def test_mean_against_mpmath(vectors):
    worst = 0.0
    for c in vectors["mean"]:
        qs = np.array(c["quats"], np.float64)
        w = None if c["weights"] is None else np.array(c["weights"], np.float64)
        m = Rotation.from_quat(qs).mean(w)
        assert m.shape == ()
        worst = max(worst, rotation_error(m.as_quat(), c["q"], c["q_lo"]))
    print(f"\nchordal mean vs mpmath, 200 sets: {worst:.2e} rad")
    assert worst <= 2e-15


def test_mean_sign_invariance(rng):
    q = random_unit(rng, (7, 9))
    flips = np.where(rng.uniform(size=(7, 9, 1)) < 0.5, -1.0, 1.0)
    w = rng.uniform(0.1, 2, (7, 9))
    for axis in [None, 0, 1, -1]:
        a = Rotation.from_quat(q).mean(w, axis=axis).as_quat()
        b = Rotation.from_quat(q * flips).mean(w, axis=axis).as_quat()
        np.testing.assert_array_equal(a, b)  # Σ w q qᵀ is exactly unchanged by q -> -q
        assert np.all(a[..., 0] >= 0)


def test_mean_axis_handling(rng):
    r = Rotation.from_rotvec(rng.normal(scale=0.3, size=(3, 4, 5, 3))) * Rotation.random(rng=2)
    assert r.mean().shape == ()
    assert r.mean(axis=(0, 1, 2)).distance(r.mean()) == 0
    for axis, keep in [(0, (4, 5)), (1, (3, 5)), (2, (3, 4)), (-1, (3, 4)), ((0, 2), (4,)), ((2, 0), (4,))]:
        m = r.mean(axis=axis)
        assert m.shape == keep, axis
    # against explicit loops
    m1 = r.mean(axis=1)
    for i in range(3):
        for k in range(5):
            assert m1[i, k].distance(r[i, :, k].mean()) == 0
    m02 = r.mean(axis=(0, 2))
    for j in range(4):
        assert m02[j].distance(r[:, j, :].mean()) <= 1e-16
    # weights: the rotations' shape, or one per element along an int axis
    w = rng.uniform(0.5, 1.5, 4)
    mw = r.mean(w, axis=1)
    for i in range(3):
        assert mw[i, 0].distance(r[i, :, 0].mean(w)) == 0
    full = np.broadcast_to(w[None, :, None], (3, 4, 5))
    assert np.max(r.mean(full, axis=1).distance(mw)) == 0
    w5 = rng.uniform(0.5, 1.5, 5)  # broadcasts to (3, 4, 5)
    assert r.mean(w5).distance(r.mean(np.broadcast_to(w5, (3, 4, 5)))) == 0
    single = Rotation.from_rotvec([0.1, 0.2, 0.3])
    assert single.mean().distance(single) <= 1e-16
    assert r.mean(axis=np.int64(1)).distance(m1).max() == 0
    with pytest.raises(ValueError, match="out of bounds"):
        r.mean(axis=3)
    with pytest.raises(ValueError, match="repeated"):
        r.mean(axis=(1, -2))
    with pytest.raises(TypeError, match="axis"):
        r.mean(axis=1.0)
    with pytest.raises(ValueError, match="weights"):
        r.mean(np.ones(4))  # (4,) does not broadcast to (3, 4, 5) with axis=None
    assert Rotation.identity((2, 0)).mean(axis=0).shape == (0,)
    with pytest.raises(ValueError, match="no rotations"):
        Rotation.identity((0, 2)).mean(axis=0)


def test_mean_errors_name_the_group():
    opposite = Rotation.from_quat([[[1, 0, 0, 0], [0, 1, 0, 0]], [[1, 0, 0, 0], [1, 0, 0, 0]]])
    assert opposite[1].mean().distance(Rotation.identity()) == 0
    with pytest.raises(ValueError, match=r"Rotation.mean: element 0: .*(no single|unique)"):
        opposite.mean(axis=1)
    with pytest.raises(ValueError, match="non-negative"):
        Rotation.random(3, rng=1).mean([1.0, -1.0, 1.0])
    with pytest.raises(ValueError, match="no rotations"):
        Rotation.identity(0).mean()


def test_mean_matches_scipy(rng):
    S = scipy_rotation()
    r = Rotation.from_rotvec(rng.normal(scale=0.5, size=(40, 3))) * Rotation.random(rng=9)
    w = rng.uniform(0, 1, 40)
    s = r.to_scipy()
    assert r.mean().distance(Rotation.from_scipy(s.mean())) <= 1e-14
    assert r.mean(w).distance(Rotation.from_scipy(s.mean(w))) <= 1e-14


def test_mean_float32():
    r = Rotation.random((4, 6), rng=5, dtype=np.float32)
    m = r.mean(axis=1)
    assert m.dtype == np.float32 and m.shape == (4,)
    with pytest.raises(TypeError, match="float"):
        r.mean(np.ones((4, 6)), axis=1)  # float64 weights for float32 rotations: never mixed


# ---------------------------------------------------------------------------------------
# Properties


angle = st.floats(-math.pi, math.pi, allow_nan=False)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(st.sampled_from(ALL_SEQS), angle, st.floats(0, 1, allow_nan=False), angle)
def test_prop_euler_round_trip(seq, a0, t, a2):
    mid = t * math.pi if is_proper(seq) else (t - 0.5) * math.pi
    r = Rotation.from_euler(seq, [a0, mid, a2])
    e = r.as_euler(seq, suppress_warnings=True)
    assert rotation_error(Rotation.from_euler(seq, e).as_quat(), r.as_quat()) <= 1e-15
    assert np.linalg.det(r.as_matrix()) == pytest.approx(1.0, abs=1e-14)


quat = st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4).filter(lambda q: sum(x * x for x in q) > 1e-6)
vec = st.lists(st.floats(-1e3, 1e3, allow_nan=False), min_size=3, max_size=3).filter(lambda v: sum(x * x for x in v) > 1e-12)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(quat)
def test_prop_mrp_and_gibbs_round_trip(q):
    r = Rotation.from_quat(q)
    p = r.as_mrp()
    assert np.linalg.norm(p) <= 1.0 + 4 * EPS  # |p| = 1 at θ = π, up to rounding
    assert Rotation.from_mrp(p).distance(r) <= 2e-15
    if r.magnitude() < math.pi - 1e-6:
        assert Rotation.from_gibbs(r.as_gibbs()).distance(r) <= 2e-15


@settings(max_examples=300, deadline=None, derandomize=True)
@given(vec, vec)
def test_prop_two_vectors(a, b):
    r = Rotation.from_two_vectors(a, b)
    a, b = np.array(a), np.array(b)
    ah, bh = a / np.linalg.norm(a), b / np.linalg.norm(b)
    assert np.linalg.norm(r.apply(ah) - bh) <= 4e-15
    assert np.linalg.det(r.as_matrix()) == pytest.approx(1.0, abs=1e-14)
    # the smallest such rotation: its angle is the angle between the vectors
    ang = math.atan2(np.linalg.norm(np.cross(ah, bh)), float(np.dot(ah, bh)))
    assert abs(r.magnitude() - ang) <= 1e-14


@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.lists(quat, min_size=1, max_size=8), st.integers(0, 255))
def test_prop_mean_sign_invariant_and_proper(qs, flips):
    q = np.array(qs)
    f = np.array([-1.0 if (flips >> i) & 1 else 1.0 for i in range(len(qs))])[:, None]
    try:
        a = Rotation.from_quat(q).mean()
    except ValueError:
        with pytest.raises(ValueError):
            Rotation.from_quat(q * f).mean()
        return
    b = Rotation.from_quat(q * f).mean()
    np.testing.assert_array_equal(a.as_quat(), b.as_quat())
    assert np.linalg.det(a.as_matrix()) == pytest.approx(1.0, abs=1e-14)


@settings(max_examples=100, deadline=None, derandomize=True)
@given(quat, st.lists(vec, min_size=3, max_size=6), st.booleans())
def test_prop_align_vectors_recovers_and_is_proper(q, bs, mirror):
    truth = Rotation.from_quat(q)
    b = np.array(bs)
    a = truth.apply(b)
    if mirror:
        a = a * np.array([1.0, 1.0, -1.0])
    try:
        r, rssd = Rotation.align_vectors(a, b)
    except ValueError:
        return  # vectors that do not determine a rotation (e.g. all parallel)
    assert np.linalg.det(r.as_matrix()) == pytest.approx(1.0, abs=1e-14)
    if not mirror:
        assert rssd <= 1e-9 * np.linalg.norm(b)


# ---------------------------------------------------------------------------------------
# Davenport angles (arbitrary axes, n2 ⊥ n1 and n2 ⊥ n3)

EXYZ = np.eye(3)


def random_davenport_axes(rng):
    """n1 random, n2 ⊥ n1, n3 ⊥ n2 at a random angle from n1 (Gram–Schmidt in float64)."""
    n1 = rng.standard_normal(3)
    n1 /= np.linalg.norm(n1)
    n2 = rng.standard_normal(3)
    n2 -= n2 @ n1 * n1
    n2 /= np.linalg.norm(n2)
    t = rng.uniform(-np.pi, np.pi)
    n3 = np.cos(t) * n1 + np.sin(t) * np.cross(n2, n1)
    return np.array([n1, n2, n3 / np.linalg.norm(n3)])


def davenport_middle_range(axes, order):
    n1, n2, n3 = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
    lam = math.atan2(np.cross(n1, n3) @ n2, n1 @ n3)
    mu = -lam if order[0] == "i" else lam
    if mu == np.pi:
        mu = -np.pi
    lo = mu if mu <= 0 else mu - np.pi
    return lo, lo + np.pi


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_davenport_with_coordinate_axes_is_euler(seq, rng):
    axes = EXYZ[["xyz".index(c) for c in seq.lower()]]
    order = "intrinsic" if seq.isupper() else "extrinsic"
    a = rng.uniform(-np.pi, np.pi, (50, 3))
    a[:, 1] = rng.uniform(0.1, 3.0, 50) if is_proper(seq) else rng.uniform(-1.5, 1.5, 50)
    r = Rotation.from_davenport(axes, order, a)
    assert np.max(r.distance(Rotation.from_euler(seq, a))) <= 1e-15
    np.testing.assert_allclose(r.as_davenport(axes, order[0]), r.as_euler(seq), atol=4e-15, rtol=0)


@pytest.mark.parametrize("order", ["e", "i"])
def test_davenport_general_axes_lock_sweep(order, rng):
    worst = worst_near = 0.0
    for _ in range(20):
        axes = random_davenport_axes(rng)
        lo, hi = davenport_middle_range(axes, order)
        for d in [0.3] + [10.0**-k for k in range(1, 17)]:
            a = rng.uniform(-np.pi, np.pi, (20, 3))
            a[:10, 1], a[10:, 1] = lo + d, hi - d
            r = Rotation.from_davenport(axes, order, a)
            e = r.as_davenport(axes, order, suppress_warnings=True)
            assert np.all((e[:, 1] >= lo - 1e-15) & (e[:, 1] <= hi + 1e-15))
            err_ = rotation_error(Rotation.from_davenport(axes, order, e).as_quat(), r.as_quat()).max()
            worst = max(worst, err_)
            if d <= 1e-7:
                worst_near = max(worst_near, err_)
    print(f"\nDavenport round trip, random axes, order {order}: {worst:.2e} rad (within 1e-7 of lock {worst_near:.2e})")
    # a few ulp more than Euler angles (the frame change and the λ turn are two more products),
    # and no loss towards the lock
    assert worst <= 4e-15 and worst_near <= 4e-15


@pytest.mark.parametrize("order", ["e", "i"])
def test_davenport_matches_scipy_and_is_better_near_lock(order, rng):
    S = scipy_rotation()
    if not hasattr(S, "from_davenport"):
        pytest.skip("scipy without Davenport angles")
    worst_s_near = worst_q_near = 0.0
    for _ in range(10):
        axes = random_davenport_axes(rng)
        lo, hi = davenport_middle_range(axes, order)
        a = rng.uniform(-np.pi, np.pi, (100, 3))
        a[:, 1] = rng.uniform(lo + 0.1, hi - 0.1, 100)
        ours = Rotation.from_davenport(axes, order, a)
        theirs = S.from_davenport(axes, order, a)
        assert np.max(ours.distance(Rotation.from_scipy(theirs))) <= 4e-15
        np.testing.assert_allclose(ours.as_davenport(axes, order), theirs.as_davenport(axes, order), atol=1e-12, rtol=0)
        a[:, 1] = lo + 1e-8
        r = Rotation.from_davenport(axes, order, a)
        e_q = rotation_error(Rotation.from_davenport(axes, order, r.as_davenport(axes, order)).as_quat(), r.as_quat()).max()
        s = r.to_scipy()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            back = Rotation.from_scipy(S.from_davenport(axes, order, s.as_davenport(axes, order)))
        e_s = rotation_error(back.as_quat(), r.as_quat()).max()
        worst_q_near, worst_s_near = max(worst_q_near, e_q), max(worst_s_near, e_s)
    print(f"\nDavenport round trip 1e-8 from lock, order {order}: quatkit {worst_q_near:.2e} rad, scipy {worst_s_near:.2e} rad")
    assert worst_q_near <= 4e-15 and 1000 * worst_q_near <= worst_s_near


def test_davenport_lock_warning_shapes_and_errors(rng):
    lock_axes = [[1, 0, 0], [0, 0, 2], [1, 0, 0]]  # β = 0 is an exact lock here
    r = Rotation.from_davenport(lock_axes, "e", [[0.4, 0.0, 0.3]] * 3)
    with pytest.warns(GimbalLockWarning, match="3 of 3"):
        e = r.as_davenport(lock_axes, "e")
    assert np.all(e[:, 2] == 0) and np.max(Rotation.from_davenport(lock_axes, "e", e).distance(r)) <= 1e-15
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r.as_davenport(lock_axes, "e", suppress_warnings=True)
    axes = [[1, 0, 0], [0, 0, 2], [0.5, 0.75**0.5, 0]]
    deg = Rotation.from_davenport(axes, "i", [10.0, 20.0, 30.0], degrees=True)
    assert deg.distance(Rotation.from_davenport(axes, "i", np.radians([10.0, 20.0, 30.0]))) <= 1e-15
    np.testing.assert_allclose(deg.as_davenport(axes, "i", degrees=True), [10, 20, 30], atol=1e-12)
    one = Rotation.from_davenport([1, 1, 0], "e", [0.1, 0.2])
    assert one.shape == (2,)
    assert np.max(one.distance(Rotation.from_axis_angle([1, 1, 0], [0.1, 0.2]))) <= 1e-16
    assert Rotation.from_davenport(axes, "e", rng.uniform(size=(4, 5, 3))).shape == (4, 5)
    r32 = Rotation.from_davenport(axes, "e", np.zeros((2, 3), np.float32))
    assert r32.dtype == np.float32 and r32.as_davenport(axes, "e").dtype == np.float32
    with pytest.raises(ValueError, match="not orthogonal"):
        Rotation.from_davenport([[1, 0, 0], [1, 1, 0], [0, 0, 1]], "e", [0, 0, 0])
    with pytest.raises(ValueError, match="order"):
        Rotation.from_davenport(axes, "x", [0, 0, 0])
    with pytest.raises(ValueError, match="3 axes"):
        r.as_davenport(axes[:2], "e")
    with pytest.raises(ValueError, match=r"shape \(3,\) or \(k, 3\)"):
        Rotation.from_davenport(np.ones((4, 3)), "e", [0, 0, 0, 0])
