"""Section ``apply``: rotating a vector.

Reference: ``R(q/|q|) p`` (``oracle.rotate``) for a rounded unit q and p of
mixed magnitude.  Cases: the identity, the basis quaternions and two exact
rotations applied to basis and small integer vectors, then random q with p
of moderate scale (1e-3..1e3), independent component magnitudes
(1e-8..1e8), and a common scale 1e-300..1e300.
Checks: ``|p_rot| = |p|`` and ``p_rot`` equals the sandwich ``q p q*``
(relative to ``|p|``, absolute below 1e-290).
"""

from mpmath import mp

from .oracle import dbl, mpv, rotate, rotate_sandwich, to_double, vnorm
from .sampling import HURWITZ, rounded_unit_quat
from .section import TINY, Deviation, Spec, maxdiff, stored


def reference(e):
    return {"p_rot": rotate(mpv(e["q"]), mpv(e["p"]))}


def generate(sec, S, n=500):
    r2 = to_double(1 / mp.sqrt(2))
    edge_q = [list(q) for q in HURWITZ[:4]] + [[r2, 0.0, 0.0, r2], [0.5, 0.5, 0.5, 0.5]]
    edge_p = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 2.0, 3.0]]
    sec.add("edge_cases", ({"q": q, "p": p} for q in edge_q for p in edge_p))

    def p_moderate():
        s = S.pow10(-3, 3)
        return dbl([S.gauss() * s for _ in range(3)])

    def p_independent():
        return dbl([S.sign() * S.pow10(-8, 8) for _ in range(3)])

    def p_extreme():
        s = S.pow10(-300, 300)
        return dbl([S.gauss() * s for _ in range(3)])

    rest = n - len(sec)
    a, b = rest // 2, rest * 3 // 10
    sec.add("p_moderate_scale", ({"q": rounded_unit_quat(S)[0], "p": p_moderate()} for _ in range(a)))
    sec.add("p_independent_magnitudes_1e-8_1e8",
            ({"q": rounded_unit_quat(S)[0], "p": p_independent()} for _ in range(b)))
    sec.add("p_scale_1e-300_1e300",
            ({"q": rounded_unit_quat(S)[0], "p": p_extreme()} for _ in range(rest - a - b)))


def check(entries, labels, sample_every):
    length = Deviation("| |p_rot| - |p| | / |p|")
    sandwich = Deviation("p_rot vs q p q*, / |p|")
    for e in entries:
        pr, q, p = stored(e, "p_rot"), mpv(e["q"]), mpv(e["p"])
        n = max(vnorm(p), TINY)
        length.see(abs(vnorm(pr) - vnorm(p)) / n)
        sandwich.see(maxdiff(pr, rotate_sandwich(q, p)) / n)
    return ", ".join(d.verify() for d in (length, sandwich))


SECTIONS = [Spec("apply", ("q", "p"), reference, generate, check=check)]
