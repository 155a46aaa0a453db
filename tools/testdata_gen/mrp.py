"""Sections ``mrp`` and ``mrp_to_quat``: modified Rodrigues parameters.

References (Shuster 1993): ``p = v/(1 + w) = tan(theta/4) k`` of q normalised
and flipped to ``w >= 0``, so ``|p| <= 1`` (``oracle.quat_to_mrp``; at
``w == 0`` exactly, ``|p| = 1`` and ``p`` and ``-p`` are both valid: the stored
one is ``v/|v|`` of the input as given), and the inverse
``q = [1 - |p|^2, 2p]/(1 + |p|^2)``, canonical sign, for any ``|p|`` (``|p| > 1``
is the shadow set ``-p/|p|^2`` of the same rotation; ``oracle.mrp_to_quat``).
``mrp`` cases: edge cases, exact half turns (``w == 0``), tiny angles,
angles near pi and above pi (``w < 0``), non-unit inputs and uniform
rotations with random signs.  ``mrp_to_quat`` cases: edge cases (``+-e_i``:
``w == 0``), ``|p|`` = 1 up to rounding (``w`` is noise: compare up to sign),
tiny ``|p|``, ``|p|`` just below and just above 1, shadow sets up to ``|p|`` = 3,
and uniform ``|p|`` in [0, 1].
Checks: the inverse map of the stored output gives the input rotation back
(``p`` or its shadow where ``|p| ~ 1``), ``|p| <= 1``, and the stored
quaternions are unit and canonical; on exact data ``|p| = tan(theta/4)`` and
the shadow set is the same rotation.
"""

from mpmath import mp, mpf

from .oracle import (ONE, PI_D, dbl, mpv, mrp_shadow, mrp_to_quat, qneg, qnormalize, quat_axis_angle, quat_to_mrp,
                     to_double, vnorm)
from .sampling import quat_input
from .section import TINY, Deviation, Spec, assert_unit_canonical, close, dist_pm, maxdiff, stored

TOL = mpf(10) ** -50


def mrp_reference(e):
    return {"p": quat_to_mrp(mpv(e["q"]))}


def generate_mrp(sec, S, n=500):
    c = to_double(mp.cos(mpf(PI_D) / 2))
    edge = [[1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.5, 0.5, 0.5, 0.5],
            [-0.5, 0.5, -0.5, 0.5], [c, 1.0, 0.0, 0.0], [-c, 0.0, 1.0, 0.0],
            [1.0, 1e-300, 0.0, 0.0], [2.0, 0.0, 0.0, 0.0]]
    sec.add("edge_cases", ({"q": q} for q in edge))
    exact_pi = [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 0.0, 0.0, 3.0]]
    exact_pi += [[0.0] + dbl(S.direction()) for _ in range(27)]
    sec.add("exactly_pi_w0_either_shadow", ({"q": q} for q in exact_pi))

    sec.add("tiny_theta_1e-300_1e-5",
            (quat_input(S, S.log_uniform(1e-300, 1e-5)) for _ in range(60)))
    sec.add("theta_near_pi_1e-15_1e-1",
            (quat_input(S, mp.pi - S.log_uniform(1e-15, 1e-1)) for _ in range(60)))
    sec.add("theta_above_pi_w_negative",
            (quat_input(S, mp.pi + S.log_uniform(1e-15, 1e-1), 0.0) for _ in range(40)))
    sec.add("non_unit_scale_1e-5_1e5",
            (quat_input(S, S.uniform(0, 2 * mp.pi), 0.3, S.pow10(-5, 5)) for _ in range(50)))
    rest = n - len(sec)
    sec.add("uniform_random_sign", (quat_input(S, S.uniform(0, 2 * mp.pi)) for _ in range(rest)))


def mrp_identities(S):
    for _ in range(20):
        k = S.direction()
        th = S.uniform(0, mp.pi)
        qk = quat_axis_angle(k, th)
        pm = quat_to_mrp(qk)
        assert close(pm, [mp.tan(th / 4) * c for c in k], TOL)
        assert close(quat_to_mrp(qneg(qk)), pm, TOL)
        assert close(mrp_to_quat(pm), qk, TOL)
        assert close(mrp_to_quat(mrp_shadow(pm)), qk, TOL)


def mrp_check(entries, labels, sample_every):
    tol = mpf("1e-30")
    dev = Deviation("q(p) vs q")
    for e, lab in zip(entries, labels):
        p = stored(e, "p")
        dev.see(dist_pm(mrp_to_quat(p), qnormalize(mpv(e["q"]))))
        np_ = vnorm(p)
        assert np_ <= 1 + tol
        if lab.startswith("exactly_pi"):
            assert abs(np_ - 1) < tol and e["q"][0] == 0
    return dev.verify()


def mrp_to_quat_reference(e):
    return {"q": mrp_to_quat(mpv(e["p"]))}


def generate_mrp_to_quat(sec, S, n=500):
    edge = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0],
            [-1.0, 0.0, 0.0], [3.0, 0.0, 0.0], [0.0, 0.0, -3.0], [0.5, 0.5, 0.5],
            [1e-300, 0.0, 0.0], [0.0, 5e-324, 0.0]]
    sec.add("edge_cases", ({"p": p} for p in edge))

    def vec(r):
        return {"p": dbl([r * c for c in S.direction()])}

    sec.add("norm_1_rounded_either_sign", (vec(ONE) for _ in range(40)))
    sec.add("tiny_norm_1e-300_1e-5", (vec(S.log_uniform(1e-300, 1e-5)) for _ in range(60)))
    sec.add("norm_1_minus_1e-15_1e-1", (vec(1 - S.log_uniform(1e-15, 1e-1)) for _ in range(40)))
    sec.add("norm_1_plus_1e-15_1e-1_shadow", (vec(1 + S.log_uniform(1e-15, 1e-1)) for _ in range(40)))
    sec.add("shadow_norm_1_3", (vec(S.uniform(1, 3)) for _ in range(130)))
    rest = n - len(sec)
    sec.add("uniform_norm_0_1", (vec(S.uniform(0, 1)) for _ in range(rest)))


def mrp_to_quat_check(entries, labels, sample_every):
    assert_unit_canonical(entries)
    dev = Deviation("p(q) vs p or its shadow, relative")
    for e in entries:
        p = mpv(e["p"])
        x = quat_to_mrp(stored(e, "q"))
        s = vnorm(p)
        err_p = maxdiff(x, p) / max(s, mpf("1e-300"))
        if s == 0:
            err = max(abs(c) for c in x)
        elif s > 1 + mpf("1e-10"):
            sh = mrp_shadow(p)
            err = maxdiff(x, sh) / vnorm(sh)
        elif s < 1 - mpf("1e-10"):
            err = err_p
        else:                         # |p| ~ 1: p or its shadow (~ -p)
            sh = mrp_shadow(p)
            err = min(err_p, maxdiff(x, sh) / vnorm(sh))
        if s < TINY:
            err = err * s / TINY      # subnormal outputs: absolute floor
        dev.see(err)
    return dev.verify()


SECTIONS = [
    Spec("mrp", ("q",), mrp_reference, generate_mrp, mrp_identities, mrp_check),
    Spec("mrp_to_quat", ("p",), mrp_to_quat_reference, generate_mrp_to_quat, check=mrp_to_quat_check),
]
