"""Section ``matrix_to_quat``: the quaternion of a (rounded) rotation matrix.

Reference: the quaternion, canonical sign, of the orthogonal polar factor of
the double matrix ``m``: the top eigenvector of Bar-Itzhack's symmetric
``K(m)`` (``oracle.matrix_to_quat_polar``).  The matrices are ``R(q)`` of exact
unit quaternions rounded to doubles (entries that are 0 in exact arithmetic
stored as 0.0).  Cases: uniform rotations, angles near pi (pi - 1e-12..1e-2),
exact half turns (the 9 with 0/+-1 entries, then random axes), small angles,
rotations by about pi/2 about nearly coordinate axes (trace ties a diagonal
entry: Shepperd's branch choice), and quaternions whose largest components
are nearly tied.
Checks: for a sample of each subset, ``R(q)`` equals the polar factor
``U V`` of ``mp.svd_r(m)``; every stored q is unit and canonical; on exact
data the eigenvector method recovers the rotation.
"""

from mpmath import mp, mpf

from .oracle import (ZERO, dbl, matrix_to_quat_polar, mpv, polar_factor_svd, qnormalize, quat_axis_angle,
                     rotmat)
from .sampling import half_turn_matrices, rel_rotation
from .section import Deviation, Spec, assert_unit_canonical, close, maxdiff, stored

POLAR_SAMPLES = 40


def reference(e):
    return {"q": matrix_to_quat_polar(mpv(e["m"]))}


def from_q(q):
    """The input entry of the rotation of the exact unit quaternion q.

    Entries that are exactly zero in exact arithmetic (e.g. cos(pi/2) terms
    of a pi/2 rotation about a coordinate axis) come out as ~1e-61 noise at
    60 digits; store those inputs as 0.0."""
    return {"m": [0.0 if abs(c) < 1e-40 else c for c in dbl(rotmat(q))]}


def generate(sec, S, n=4000):
    n_uniform = n // 2
    n_near_pi = n // 4
    n_180 = n // 20
    n_small = n // 10
    n_tied = n - n_uniform - n_near_pi - n_180 - n_small

    sec.add("uniform", (from_q(S.unit_quat()) for _ in range(n_uniform)))
    sec.add("near_pi_delta_1e-12_1e-2",
            (from_q(rel_rotation(S, S.near_pi())) for _ in range(n_near_pi)))

    # exactly 180 degrees: exact matrices first, then random axes
    exact = half_turn_matrices()
    sec.add("exact_180_representable",
            ({"m": [float(c) for c in m]} for m in exact))
    sec.add("exact_180_random_axis",
            (from_q((ZERO,) + S.direction()) for _ in range(n_180 - len(exact))))
    sec.add("small_angle_1e-12_1e-2",
            (from_q(rel_rotation(S, S.log_uniform(1e-12, 1e-2))) for _ in range(n_small)))

    # near pi/2 about (nearly) coordinate axes: w ~ |q_i|, trace ~ M_ii
    def near_half_pi():
        i = S.rng.randrange(3)
        axis = [ZERO, ZERO, ZERO]
        axis[i] = S.sign()
        if S.random() < 0.75:
            eps = S.log_uniform(1e-16, 1e-3)
            axis = [a + eps * d for a, d in zip(axis, S.direction())]
        eta = ZERO if S.random() < 0.2 else S.sign() * S.log_uniform(1e-16, 1e-3)
        return quat_axis_angle(axis, mp.pi / 2 + eta)

    # two or more largest |components| nearly tied (any of w, x, y, z)
    def tied():
        k = S.choice([2, 2, 2, 3, 4])
        idx = list(range(4))
        S.rng.shuffle(idx)
        a = S.uniform(0.5, 1)
        q = [ZERO] * 4
        for t in range(4):
            if t < k:
                rel = ZERO if S.random() < 0.15 else S.sign() * S.log_uniform(1e-16, 1e-3)
                q[idx[t]] = S.sign() * a * (1 + rel)
            else:
                q[idx[t]] = S.sign() * a * S.uniform(0, 0.9)
        return qnormalize(q)

    n_half = n_tied // 2
    sec.add("near_half_pi_trace_vs_diag_tie",
            (from_q(near_half_pi()) for _ in range(n_half)))
    sec.add("largest_components_nearly_tied",
            (from_q(tied()) for _ in range(n_tied - n_half)))


def identities(S):
    for _ in range(20):
        R = rotmat(S.unit_quat())
        assert close(rotmat(matrix_to_quat_polar(R)), R, mpf(10) ** -50)


def check(entries, labels, sample_every):
    assert_unit_canonical(entries)
    ranges = {}
    for i, lab in enumerate(labels):
        a, _b = ranges.get(lab, (i, i))
        ranges[lab] = (a, i + 1)
    per = max(1, POLAR_SAMPLES // len(ranges))
    picks = []
    for a, b in ranges.values():
        picks += list(range(a, b, max(1, (b - a) // per)))[:per]
    # q is stored as double-double (~106 bits), so agreement is ~1e-32
    dev = Deviation("R(q) vs svd_r polar factor", mpf("1e-30"))
    for idx in picks:
        e = entries[idx]
        dev.see(maxdiff(polar_factor_svd(mpv(e["m"])), rotmat(qnormalize(stored(e, "q")))))
    return "%s (%d matrices)" % (dev.verify(), len(picks))


SECTIONS = [Spec("matrix_to_quat", ("m",), reference, generate, identities, check)]
