"""Sections ``exp`` and ``ln``: the quaternion exponential and logarithm.

References: ``e^q = e^w [cos|v|, sin|v| v/|v|]`` and the principal logarithm
``ln q = [ln|q|, atan2(|v|, w) v/|v|]`` (``oracle.qexp``, ``oracle.qlog``);
negative reals, where the branch is ambiguous, are not included.
``exp`` cases: real q, tiny ``|v|`` (1e-300..1e-5), ``|v|`` near pi, pure
vectors, and ``w`` in [-5, 5] with ``|v|`` up to 12.  ``ln`` cases: positive
reals 1e-300..1e300, tiny ``|v|`` with ``w`` of either sign, rounded unit
quaternions, ``w = 0``, ``w < 0`` and non-unit q (1e-10..1e10).
Checks: ``|e^q| = e^w``; ``exp(ln q) = q`` on the stored logarithms.
"""

from mpmath import mp, mpf

from .oracle import ONE, ZERO, dbl, mpv, qexp, qlog, to_double, vnorm
from .sampling import rounded_unit_quat
from .section import Deviation, Spec, close, stored

TOL = mpf(10) ** -50


def exp_reference(e):
    return {"exp": qexp(mpv(e["q"]))}


def generate_exp(sec, S, n=400):
    real = [[2.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0, 0.0], [-5.0, 0.0, 0.0, 0.0], [5.0, 0.0, 0.0, 0.0]]
    real += [[to_double(S.uniform(-5, 5)), 0.0, 0.0, 0.0] for _ in range(14)]
    sec.add("real", ({"q": q} for q in real))

    def with_vnorm(t):
        w = S.uniform(-5, 5)
        d = S.direction()
        return {"q": [to_double(w)] + dbl([t * c for c in d])}

    sec.add("tiny_vector_1e-300_1e-5",
            (with_vnorm(S.log_uniform(1e-300, 1e-5)) for _ in range(100)))
    sec.add("vnorm_near_pi",
            (with_vnorm(mp.pi + S.sign() * S.log_uniform(1e-15, 1e-2)) for _ in range(60)))
    sec.add("pure_vector", ({"q": [0.0] + dbl([S.uniform(0, 4) * c for c in S.direction()])}
                            for _ in range(10)))
    rest = n - len(sec)
    sec.add("general_w_-5_5_vnorm_0_12",
            (with_vnorm(S.uniform(0, 12)) for _ in range(rest)))


def exp_identities(S):
    for _ in range(20):
        q = S.unit_quat()
        assert close(qexp(qlog(q)), q, TOL)              # exp(ln q) = q
        g = tuple(S.gauss() for _ in range(4))
        assert close(qexp(qlog(g)), g, TOL)
        v = tuple(S.gauss() for _ in range(3))           # exp of a pure vector is unit
        assert abs(vnorm(qexp((ZERO,) + v)) - ONE) < TOL


def exp_check(entries, labels, sample_every):
    dev = Deviation("|e^q| vs e^w, relative")
    for e in entries:
        dev.see(abs(vnorm(stored(e, "exp")) / mp.exp(mpf(e["q"][0])) - 1))
    return dev.verify()


def ln_reference(e):
    return {"ln": qlog(mpv(e["q"]))}


def generate_ln(sec, S, n=400):
    pos = [[2.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.5, 0.0, 0.0, 0.0],
           [10.0, 0.0, 0.0, 0.0], [1e-300, 0.0, 0.0, 0.0], [1e300, 0.0, 0.0, 0.0]]
    pos += [[to_double(S.pow10(-300, 300)), 0.0, 0.0, 0.0] for _ in range(14)]
    sec.add("positive_real", ({"q": q} for q in pos))

    def make(w, t):
        return {"q": [to_double(w)] + dbl([t * c for c in S.direction()])}

    sec.add("tiny_vector_w_positive",
            (make(S.pow10(-3, 3), S.log_uniform(1e-300, 1e-5)) for _ in range(50)))
    sec.add("tiny_vector_w_negative",
            (make(-S.pow10(-3, 3), S.log_uniform(1e-300, 1e-5)) for _ in range(30)))
    sec.add("unit_rounded", ({"q": rounded_unit_quat(S)[0]} for _ in range(50)))
    sec.add("pure_vector_w_0",
            ({"q": [0.0] + dbl([S.pow10(-3, 3) * c for c in S.direction()])} for _ in range(10)))

    def w_negative():
        q = S.unit_quat()
        s = S.pow10(-5, 5)
        return {"q": dbl([-abs(q[0]) * s] + [c * s for c in q[1:]])}

    sec.add("w_negative_nonunit", (w_negative() for _ in range(60)))

    def general():
        s = S.pow10(-10, 10)
        return {"q": dbl([c * s for c in S.unit_quat()])}

    rest = n - len(sec)
    sec.add("general_nonunit", (general() for _ in range(rest)))


def ln_check(entries, labels, sample_every):
    # (ln|q| reaches 690 and is stored to ~1e-32 relative: exp of it to ~1e-29)
    dev = Deviation("exp(ln q) vs q, relative")
    for e in entries:
        q = mpv(e["q"])
        dev.see(max(abs(a - b) for a, b in zip(qexp(stored(e, "ln")), q)) / vnorm(q))
    return dev.verify()


SECTIONS = [
    Spec("exp", ("q",), exp_reference, generate_exp, exp_identities, exp_check),
    Spec("ln", ("q",), ln_reference, generate_ln, check=ln_check),
]
