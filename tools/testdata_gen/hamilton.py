"""Section ``hamilton``: the Hamilton product ``a*b`` of double quaternions.

Reference: ``ab = a*b`` with ``i*j = k`` (``oracle.ham_exact``: the products of
doubles are exact in 2400-bit arithmetic, so the reference is exact before its
final rounding).  Cases: the 16 products of the basis ``1, i, j, k``, then
random pairs of mixed magnitudes (unit, a common scale 1e-50..1e50,
independent component magnitudes 1e-20..1e20, and vectors with zeros).
Checks: the basis products follow ``i^2 = j^2 = k^2 = ijk = -1``, and
``|ab| = |a||b|`` on every stored entry.
"""

from .oracle import ONE, ZERO, dbl, ham_exact, mpv, qmul, qneg, vnorm
from .sampling import BASIS
from .section import Deviation, Spec, stored


def reference(e):
    return {"ab": ham_exact(e["a"], e["b"])}


def generate(sec, S, n=500):
    sec.add("basis_products", ({"a": a, "b": b} for a in BASIS for b in BASIS))

    def mixed():
        kind = S.rng.randrange(4)
        if kind == 0:   # unit
            return dbl(S.unit_quat())
        if kind == 1:   # common scale
            s = S.pow10(-50, 50)
            return dbl([S.gauss() * s for _ in range(4)])
        if kind == 2:   # independent per-component magnitudes
            return dbl([S.sign() * S.pow10(-20, 20) for _ in range(4)])
        q = [S.gauss() * S.pow10(-3, 3) for _ in range(4)]   # with zeros
        for i in range(4):
            if S.random() < 0.4:
                q[i] = ZERO
        return dbl(q)

    rest = n - len(sec)
    sec.add("random_mixed_magnitude", ({"a": mixed(), "b": mixed()} for _ in range(rest)))


def identities(S):
    one, i, j, k = (mpv(b) for b in BASIS)
    assert qmul(i, j) == k and qmul(j, k) == i and qmul(k, i) == j
    assert qmul(j, i) == qneg(k) and qmul(i, i) == (-ONE, ZERO, ZERO, ZERO)
    assert qmul(qmul(i, j), k) == qneg(one)


# The basis product table: (row, column) -> (sign, index of the basis element).
_TABLE = {(0, c): (1, c) for c in range(4)}
_TABLE.update({(r, 0): (1, r) for r in range(1, 4)})
_TABLE.update({(r, r): (-1, 0) for r in range(1, 4)})
_TABLE.update({(1, 2): (1, 3), (2, 3): (1, 1), (3, 1): (1, 2),
               (2, 1): (-1, 3), (3, 2): (-1, 1), (1, 3): (-1, 2)})


def check(entries, labels, sample_every):
    for e, lab in zip(entries, labels):
        if lab == "basis_products":
            r, c = e["a"].index(1.0), e["b"].index(1.0)
            s, t = _TABLE[(r, c)]
            assert e["ab"] == [float(s) if m == t else 0.0 for m in range(4)], e
            assert e["ab_lo"] == [0.0] * 4, e
    dev = Deviation("|ab| vs |a||b|, relative")
    for e in entries:
        na, nb = vnorm(mpv(e["a"])), vnorm(mpv(e["b"]))
        if na * nb != 0:
            dev.see(abs(vnorm(stored(e, "ab")) / (na * nb) - 1))
    return dev.verify()


SECTIONS = [Spec("hamilton", ("a", "b"), reference, generate, identities, check)]
