"""Sections ``rotvec_exp`` and ``rotvec_log``: rotation vector <-> quaternion.

References: ``exp: v -> [cos(theta/2), sin(theta/2) v/theta]``, ``theta = |v|``
(``oracle.rotvec_to_quat``), and its inverse, the shortest rotation vector
(``|v| <= pi``) of q normalised and flipped to ``w >= 0``:
``v = 2 atan2(|u|, w) u/|u|`` (``oracle.quat_to_rotvec``).
``rotvec_exp`` cases: edge cases (0, 1e-300, subnormal, pi and the doubles
just below it on each axis), ``|v| = pi`` in random directions, just below pi,
and ``|v|`` log-uniform in [1e-300, pi] and uniform in [0, pi].
``rotvec_log`` cases: edge cases, theta slightly above pi (``w < 0``), theta in
[pi, 2pi], just below pi, and log-uniform / uniform theta with random signs.
Checks: ``rotvec_exp``: q is unit, its rotation angle is ``|v|`` and its axis
``v/|v|``; ``rotvec_log``: ``|v| <= pi`` and ``exp(v)`` is q (up to sign); on exact
data, ``log(exp(v)) = v`` and ``exp(v) = e^[0, v/2]``.
"""

from mpmath import mp, mpf

from .oracle import (PI_D, ZERO, dbl, mpv, qexp, qneg, qnormalize, quat_to_rotvec, rotvec_to_quat, to_double,
                     vnorm)
from .sampling import rel_rotation
from .section import TINY, Deviation, Spec, close, dist_pm, maxdiff, stored, unit

TOL = mpf(10) ** -50


def exp_reference(e):
    return {"q": rotvec_to_quat(mpv(e["v"]))}


def generate_exp(sec, S, n=3000):
    below = [PI_D]
    x = PI_D
    for _ in range(5):   # the doubles just below pi
        x = to_double(mpf(x) - mpf(2.0) ** -51)
        below.append(x)
    edge = [[0.0, 0.0, 0.0], [1e-300, 0.0, 0.0], [0.0, -1e-300, 0.0], [0.0, 0.0, 1e-300],
            [5e-324, 0.0, 0.0]]
    for t in below:
        edge += [[t, 0.0, 0.0], [0.0, -t, 0.0], [0.0, 0.0, t]]
    sec.add("edge_cases", ({"v": v} for v in edge))

    def vec(t):
        return {"v": dbl([t * c for c in S.direction()])}

    sec.add("norm_pi_random_direction", (vec(mp.pi) for _ in range(20)))
    sec.add("just_below_pi", (vec(mp.pi - S.log_uniform(1e-15, 1e-3)) for _ in range(80)))
    n_log = (n - len(sec)) * 2 // 3
    sec.add("log_uniform_1e-300_pi", (vec(S.log_uniform(1e-300, mp.pi)) for _ in range(n_log)))
    rest = n - len(sec)
    sec.add("uniform_0_pi", (vec(S.uniform(0, mp.pi)) for _ in range(rest)))


def identities(S):
    for _ in range(20):
        v = tuple(S.uniform(0, 1) * c for c in S.direction())   # |v| < pi
        q = rotvec_to_quat(v)
        assert close(quat_to_rotvec(q), v, TOL)
        assert close(quat_to_rotvec(qneg(q)), v, TOL)
        assert close(qexp((ZERO,) + tuple(c / 2 for c in v)), q, TOL)


def exp_check(entries, labels, sample_every):
    norm = Deviation("| |q| - 1 |")
    angle = Deviation("angle(q) vs |v|")
    axis = Deviation("axis(q) vs v/|v|")
    for e in entries:
        q, v = stored(e, "q"), mpv(e["v"])
        norm.see(abs(vnorm(q) - 1))
        angle.see(abs(2 * mp.atan2(vnorm(q[1:]), q[0]) - vnorm(v)))
        if vnorm(q[1:]) > TINY:
            axis.see(maxdiff(unit(q[1:]), unit(v)))
    return ", ".join(d.verify() for d in (norm, angle, axis))


def log_reference(e):
    return {"v": quat_to_rotvec(mpv(e["q"]))}


def generate_log(sec, S, n=3000):
    edge = [[1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0],
            [1.0, 1e-300, 0.0, 0.0], [-1.0, 0.0, 0.0, 1e-300]]
    c = to_double(mp.cos(mpf(PI_D) / 2))
    edge += [[c, 1.0, 0.0, 0.0], [c, 0.0, -1.0, 0.0], [-c, 0.0, 0.0, 1.0]]
    sec.add("edge_cases", ({"q": q} for q in edge))

    def quat(t, flip_prob=0.3):
        q = rel_rotation(S, t)
        if S.random() < flip_prob:
            q = qneg(q)
        return {"q": dbl(q)}

    sec.add("theta_slightly_above_pi_w_negative",
            (quat(mp.pi + S.log_uniform(1e-15, 1e-1), 0.0) for _ in range(300)))
    sec.add("theta_pi_to_2pi", (quat(S.uniform(mp.pi, 2 * mp.pi), 0.0) for _ in range(100)))
    sec.add("theta_just_below_pi", (quat(mp.pi - S.log_uniform(1e-15, 1e-1)) for _ in range(100)))
    n_log = (n - len(sec)) * 2 // 3
    sec.add("log_uniform_1e-300_pi_random_sign",
            (quat(S.log_uniform(1e-300, mp.pi)) for _ in range(n_log)))
    rest = n - len(sec)
    sec.add("uniform_0_pi_random_sign", (quat(S.uniform(0, mp.pi)) for _ in range(rest)))


def log_check(entries, labels, sample_every):
    length = Deviation("|v| - pi (if above)")
    back = Deviation("exp(v) vs q/|q| up to sign")
    for e in entries:
        v = stored(e, "v")
        length.see(max(ZERO, vnorm(v) - mp.pi))
        back.see(dist_pm(rotvec_to_quat(v), qnormalize(mpv(e["q"]))))
    return ", ".join(d.verify() for d in (length, back))


SECTIONS = [
    Spec("rotvec_exp", ("v",), exp_reference, generate_exp, identities, exp_check),
    Spec("rotvec_log", ("q",), log_reference, generate_log, check=log_check),
]
