"""Section ``slerp``: spherical linear interpolation of rotations.

Reference: the short path; q0 and q1 are normalised, q1 is negated if
``q0.q1 < 0``, and ``q = (q1 q0*)^h q0`` is evaluated as
``exp(h log(q1 q0*)) q0`` (Shoemake 1985; ``oracle.slerp_ref``).  Cases: Hurwitz
units exactly pi apart (``q0.q1 == 0`` exactly, so no flip), identical
endpoints, q1 near -q0, rotations nearly pi apart, and separations
log-uniform in [1e-12, pi - 1e-12]; ``h`` is 0, 1/2, 1 or uniform.
Checks: q is unit and splits the geodesic: ``angle(q0, q) = h angle(q0, q1)``
and ``angle(q, q1) = (1 - h) angle(q0, q1)``; on exact data the endpoints are
reproduced.
"""

from mpmath import mp, mpf

from .oracle import ONE, ZERO, angle_between_ref, dbl, mpv, qdot, qmul, qneg, slerp_ref, vnorm
from .sampling import BASIS, HURWITZ, rotated_pair, rounded_unit_quat
from .section import Deviation, Spec, close, stored

TOL = mpf(10) ** -50


def reference(e):
    return {"q": slerp_ref(mpv(e["q0"]), mpv(e["q1"]), mpf(e["h"]))}


def _h(S):
    u = S.random()
    if u < 0.1:
        return 0.0
    if u < 0.2:
        return 1.0
    if u < 0.3:
        return 0.5
    return S.random()


def generate(sec, S, n=2000):
    def exact_pi():
        # Hurwitz-unit q0 (exactly unit in doubles), q1 = q0 * (i|j|k):
        # dot(q0, q1) == 0 exactly, rotations exactly pi apart.
        q0 = S.choice(HURWITZ)
        e = S.choice(BASIS[1:])
        q1 = qmul(mpv(q0), mpv(e))
        return {"q0": list(q0), "q1": dbl(q1),
                "h": S.choice([0.0, 0.25, 0.5, 1.0, S.random()])}

    def pair(theta, **kw):
        q0, q1 = rotated_pair(S, theta, **kw)
        return {"q0": q0, "q1": q1, "h": _h(S)}

    sec.add("exactly_pi_apart_dot_zero", (exact_pi() for _ in range(30)))
    sec.add("identical_endpoints", ({"q0": q, "q1": q, "h": _h(S)}
                                    for q in (rounded_unit_quat(S)[0] for _ in range(10))))
    sec.add("q1_near_minus_q0",
            (pair(S.log_uniform(1e-12, 1), negate_q1=True) for _ in range(200)))
    sec.add("near_pi_apart",
            (pair(S.near_pi(1e-12, 1e-2), flip_prob=0.25) for _ in range(150)))
    rest = n - len(sec)
    sec.add("log_uniform_1e-12_pi-1e-12",
            (pair(S.log_uniform(1e-12, mp.pi - mpf("1e-12")), flip_prob=0.25)
             for _ in range(rest)))


def identities(S):
    for _ in range(20):
        q, q1 = S.unit_quat(), S.unit_quat()
        s1 = q1 if qdot(q, q1) >= 0 else qneg(q1)
        assert close(slerp_ref(q, q1, ZERO), q, TOL)            # endpoints
        assert close(slerp_ref(q, q1, ONE), s1, TOL)
        th = angle_between_ref(q, q1)
        assert abs(angle_between_ref(q, slerp_ref(q, q1, mpf(0.5))) - th / 2) < TOL


def check(entries, labels, sample_every):
    norm = Deviation("| |q| - 1 |")
    split = Deviation("angles q0-q-q1 vs h, 1-h of the whole")
    for e in entries:
        q, q0, q1, h = stored(e, "q"), mpv(e["q0"]), mpv(e["q1"]), mpf(e["h"])
        total = angle_between_ref(q0, q1)
        norm.see(abs(vnorm(q) - 1))
        split.see(abs(angle_between_ref(q0, q) - h * total))
        split.see(abs(angle_between_ref(q, q1) - (1 - h) * total))
    return ", ".join(d.verify() for d in (norm, split))


SECTIONS = [Spec("slerp", ("q0", "q1", "h"), reference, generate, identities, check)]
