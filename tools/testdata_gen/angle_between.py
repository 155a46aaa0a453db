"""Section ``angle_between``: the geodesic angle between two rotations.

Reference: ``2 atan2(|v_r|, |w_r|)`` of ``r = q1 q0*`` (both normalised), in
[0, pi] (``oracle.angle_between_ref``).  Cases: identical rotations (angle 0),
Hurwitz units exactly pi apart, angles of about 1e-8 (relative accuracy of
small angles), near pi, q1 near -q0, and log-uniform angles in [1e-12, pi].
Checks: the angle is in [0, pi] and equals the chordal form
``4 atan2(|q1 - s q0|, |q1 + s q0|)``, ``s = sign(q0.q1)``; on exact data it is
symmetric and ignores the signs of q0 and q1.
"""

from mpmath import mp, mpf

from .oracle import ZERO, angle_between_ref, dbl, mpv, qdot, qmul, qneg, qnormalize, vnorm
from .sampling import BASIS, HURWITZ, rotated_pair, rounded_unit_quat
from .section import Deviation, Spec, stored

TOL = mpf(10) ** -50


def reference(e):
    return {"angle": angle_between_ref(mpv(e["q0"]), mpv(e["q1"]))}


def generate(sec, S, n=2000):
    def pair(theta, **kw):
        q0, q1 = rotated_pair(S, theta, **kw)
        return {"q0": q0, "q1": q1}

    sec.add("identical", ({"q0": q, "q1": q} for q in (rounded_unit_quat(S)[0] for _ in range(5))))
    sec.add("exactly_pi_hurwitz",
            ({"q0": list(q0), "q1": dbl(qmul(mpv(q0), mpv(S.choice(BASIS[1:]))))}
             for q0 in (S.choice(HURWITZ) for _ in range(15))))
    sec.add("about_1e-8",
            (pair(mpf("1e-8") * S.log_uniform(0.5, 2), flip_prob=0.25) for _ in range(500)))
    sec.add("near_pi", (pair(S.near_pi(1e-12, 1e-2), flip_prob=0.25) for _ in range(300)))
    sec.add("q1_near_minus_q0",
            (pair(S.log_uniform(1e-12, mp.pi), negate_q1=True) for _ in range(200)))
    rest = n - len(sec)
    sec.add("log_uniform_1e-12_pi",
            (pair(S.log_uniform(1e-12, mp.pi), flip_prob=0.25) for _ in range(rest)))


def chordal_angle(q0, q1):
    """4 atan2(|q1 - s q0|, |q1 + s q0|) of the normalised q0, q1."""
    q0, q1 = qnormalize(q0), qnormalize(q1)
    if qdot(q0, q1) < 0:
        q0 = qneg(q0)
    return 4 * mp.atan2(vnorm([b - a for a, b in zip(q0, q1)]),
                        vnorm([b + a for a, b in zip(q0, q1)]))


def identities(S):
    for _ in range(20):
        q, q1 = S.unit_quat(), S.unit_quat()
        th = angle_between_ref(q, q1)
        assert abs(angle_between_ref(q1, q) - th) < TOL
        assert abs(angle_between_ref(q, qneg(q1)) - th) < TOL
        assert abs(chordal_angle(q, q1) - th) < TOL


def check(entries, labels, sample_every):
    dev = Deviation("angle vs chordal form")
    for e in entries:
        a = stored(e, "angle")
        assert ZERO <= a <= mp.pi + mpf("1e-30"), e   # (X + X_lo is pi to ~106 bits)
        dev.see(abs(a - chordal_angle(mpv(e["q0"]), mpv(e["q1"]))))
    return dev.verify()


SECTIONS = [Spec("angle_between", ("q0", "q1"), reference, generate, identities, check)]
