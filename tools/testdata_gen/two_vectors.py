"""Section ``two_vectors``: the smallest rotation taking one direction to another.

Reference: ``q ~ [|a||b| + a.b, a x b]`` normalised (``w >= 0``), computed
from the rounded double inputs; when ``a.b < 0`` the scalar is evaluated as
``|a x b|^2 / (|a||b| - a.b)`` (Lagrange's identity) so that it keeps full
precision near antiparallel (``oracle.two_vectors_quat``).  Lengths are mostly
1e-3..1e3 and sometimes 1e-100..1e100, independently for a and b.  Cases:
edge cases (down to pi - 1e-300), exactly parallel pairs (``b = 2^j a``),
20 pairs at each angle 10^-k and 36 at each pi - 10^-k (k = 1..15: b is
-a rotated by 10^-k about a random axis perpendicular to a, then rounded),
and uniform angles.  Exactly antiparallel pairs are not included: their
axis is a convention.
Checks: q is unit and canonical, ``R(q) a/|a| = b/|b|``, and the rotation
angle equals the angle between a and b; on exact data also the stable
scalar against the naive one at 3x the precision.
"""

from mpmath import mp, mpf

from .oracle import DPS, dbl, matvec, mpv, qnormalize, rotmat, two_vectors_quat, vcross, vdot, vnorm
from .section import Deviation, Spec, assert_unit_canonical, close, maxdiff, stored, unit

TOL = mpf(10) ** -50


def reference(e):
    return {"q": two_vectors_quat(mpv(e["a"]), mpv(e["b"]))}


def _perp_unit(S, u):
    """Random unit vector perpendicular to the unit vector u."""
    while True:
        r = S.direction()
        p = tuple(x - vdot(r, u) * y for x, y in zip(r, u))
        n = vnorm(p)
        if n > mpf("0.1"):
            return tuple(c / n for c in p)


def _magnitude(S):
    """Vector length: mostly 1e-3..1e3, sometimes 1e-100..1e100."""
    if S.random() < 0.2:
        return S.log_uniform(1e-100, 1e100)
    return S.log_uniform(1e-3, 1e3)


def _pair_at_angle(S, theta):
    """(a, b) as doubles with angle(a, b) = theta before rounding: b is the
    direction of a rotated by theta about a random axis perpendicular to a."""
    u = S.direction()
    n = _perp_unit(S, u)
    nu = vcross(n, u)
    c, s = mp.cos(theta), mp.sin(theta)
    v = tuple(c * x + s * y for x, y in zip(u, nu))
    ma, mb = _magnitude(S), _magnitude(S)
    return dbl([ma * x for x in u]), dbl([mb * x for x in v])


def _not_antiparallel(a, b):
    a, b = mpv(a), mpv(b)
    return not (vdot(a, b) < 0 and all(c == 0 for c in vcross(a, b)))


EDGE = [([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), ([1.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]), ([0.0, 2.0, 0.0], [0.0, 0.0, -3.0]),
        ([1.0, 1.0, 0.0], [1.0, 0.0, 0.0]), ([1.0, 1.0, 1.0], [-1.0, 1.0, 1.0]),
        ([1e100, 0.0, 0.0], [0.0, 1e-100, 0.0]), ([0.0, 0.0, 1e-300], [5.0, 0.0, 5.0]),
        ([1.0, 0.0, 0.0], [-1.0, 1e-160, 0.0]), ([1.0, 0.0, 0.0], [-1.0, 0.0, 1e-300]),
        ([0.0, 3.0, 0.0], [1e-8, -3.0, 0.0]), ([1.0, 2.0, 3.0], [-1.0, -2.0, -3.0000000000000004])]


def generate(sec, S, n=1500):
    sec.add("edge_cases", ({"a": a, "b": b} for a, b in EDGE))

    def parallel():
        a = dbl([_magnitude(S) * c for c in S.direction()])
        f = 2.0 ** S.rng.randrange(-20, 21) if S.random() < 0.7 else 1.0
        return {"a": a, "b": [f * c for c in a]}   # exact scaling by 2^j

    sec.add("exactly_parallel", (parallel() for _ in range(20)))

    def at_angle(theta):
        while True:
            a, b = _pair_at_angle(S, theta)
            if _not_antiparallel(a, b):
                return {"a": a, "b": b}

    for k in range(1, 16):
        sec.add("near_parallel_1e-%d" % k,
                (at_angle(mpf(10) ** -k) for _ in range(20)))
    for k in range(1, 16):
        sec.add("near_antiparallel_pi-1e-%d" % k,
                (at_angle(mp.pi - mpf(10) ** -k) for _ in range(36)))
    rest = n - len(sec)
    sec.add("uniform_angle_0_pi", (at_angle(S.uniform(0, mp.pi)) for _ in range(rest)))


def identities(S):
    for _ in range(20):
        a = tuple(S.gauss() for _ in range(3))
        b = tuple(S.pow10(-5, 5) * S.gauss() for _ in range(3))
        q = two_vectors_quat(a, b)
        ah, bh = unit(a), unit(b)
        assert close(matvec(rotmat(q), ah), bh, TOL) and q[0] >= 0
        ang = 2 * mp.atan2(vnorm(q[1:]), q[0])
        assert abs(ang - mp.acos(vdot(ah, bh))) < mpf(10) ** -45
        # near antiparallel (double inputs): stable scalar vs the naive one
        # evaluated at 3x precision
        a = mpv(dbl(a))
        bb = mpv(dbl([-x + mpf("1e-12") * y for x, y in zip(a, S.direction())]))
        with mp.workdps(3 * DPS):
            naive = qnormalize((vnorm(a) * vnorm(bb) + vdot(a, bb),) + vcross(a, bb))
        assert close(two_vectors_quat(a, bb), naive, TOL)


def check(entries, labels, sample_every):
    assert_unit_canonical(entries)
    dev = Deviation("R(q) a/|a| vs b/|b|, angle")
    for e in entries:
        q = stored(e, "q")
        ah, bh = unit(mpv(e["a"])), unit(mpv(e["b"]))
        dev.see(maxdiff(matvec(rotmat(q), ah), bh))
        ang = 2 * mp.atan2(vnorm(q[1:]), q[0])
        dev.see(abs(ang - mp.atan2(vnorm(vcross(ah, bh)), vdot(ah, bh))))
    return dev.verify()


SECTIONS = [Spec("two_vectors", ("a", "b"), reference, generate, identities, check)]
