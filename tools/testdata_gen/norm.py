"""Section ``norm``: the Euclidean norm ``|q|`` of a double quaternion.

Reference: ``sqrt(w^2 + x^2 + y^2 + z^2)`` in mpmath (no overflow or
underflow there).  Cases: edge cases of the double range (overflow of the
squares, subnormal components, 0), then random quaternions with a common
scale 1e-300..1e300 and with independent component magnitudes.
Check: ``norm^2`` equals the exact sum of squares of the double inputs
(relative, with an absolute floor where ``X_lo`` underflows).
"""

from mpmath import mp, mpf

from .oracle import dbl, mpv, vnorm
from .section import Deviation, Spec, stored


def reference(e):
    return {"norm": vnorm(mpv(e["q"]))}


EDGE = [(1e200, 1e200, 0.0, 0.0), (1e-200, 0.0, 0.0, 0.0),
        (1e-310, 0.0, 0.0, 0.0), (1e300, 1e300, 1e300, 1e300),
        (3.0, 4.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1e-320),
        (0.0, 0.0, 0.0, 0.0), (1.0, 1.0, 1.0, 1.0), (-1.0, 2.0, -2.0, 4.0),
        (5e-324, 5e-324, 5e-324, 5e-324), (1e-160, 1e-160, 1e-160, 1e-160),
        (1e-300, -1e-300, 1e-300, -1e-300), (1.7e308, 0.0, 0.0, 0.0),
        (1e308, 1e308, 0.0, 0.0), (8e307, -8e307, 8e307, -8e307),
        (1e300, 1.0, 1e-300, 0.0), (1e154, 1e154, 1e154, 1e154),
        (2.2250738585072014e-308, 0.0, 2.2250738585072014e-308, 0.0)]


def generate(sec, S, n_random=200):
    sec.add("edge_cases", ({"q": list(q)} for q in EDGE))
    half = n_random // 2

    def common_scale():
        s = S.pow10(-300, 300)
        return dbl([S.gauss() * s for _ in range(4)])

    def independent():
        return dbl([S.sign() * S.pow10(-300, 300) for _ in range(4)])

    sec.add("random_common_scale_1e-300_1e300", ({"q": common_scale()} for _ in range(half)))
    sec.add("random_independent_exponents", ({"q": independent()} for _ in range(n_random - half)))


FLOOR2 = mpf("1e-580")   # (1e-290)^2


def check(entries, labels, sample_every):
    dev = Deviation("norm^2 vs sum of squares, relative")
    for e in entries:
        ss = mp.fsum(c * c for c in mpv(e["q"]))
        n = stored(e, "norm")
        # X_lo underflows below about 1e-290: there the error is absolute
        dev.see(abs(n * n - ss) / max(ss, FLOOR2))
    return dev.verify()


SECTIONS = [Spec("norm", ("q",), reference, generate, check=check)]
