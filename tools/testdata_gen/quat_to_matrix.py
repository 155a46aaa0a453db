"""Section ``quat_to_matrix``: the rotation matrix of a quaternion.

Reference: ``R(q/|q|)``, row-major, ``R = I + 2w[v]x + 2[v]x^2`` written out
entrywise (``oracle.rotmat``).  Cases: the 24 Hurwitz units and other
exactly representable edge cases, small angles (1e-12..1e-2), angles near pi,
and uniform random unit quaternions rounded to doubles.
Checks: every stored matrix is orthogonal with determinant 1 and fixes the
vector part of q (the axis); on exact data, ``R(q) p`` equals the sandwich
``q p q*``.
"""

from mpmath import mp, mpf

from .oracle import dbl, mat3, matvec, mpv, qnormalize, rotate_sandwich, rotmat, to_double
from .sampling import HURWITZ, rel_rotation, rounded_unit_quat
from .section import Deviation, Spec, close, maxdiff, stored

TOL = mpf(10) ** -50


def reference(e):
    return {"m": rotmat(qnormalize(mpv(e["q"])))}


def generate(sec, S, n=1000):
    r2 = to_double(1 / mp.sqrt(2))
    edge = [list(q) for q in HURWITZ] + [[-1.0, 0.0, 0.0, 0.0],
                                         [r2, r2, 0.0, 0.0], [r2, 0.0, -r2, 0.0],
                                         [0.0, 0.0, r2, r2], [-0.0, 1.0, -0.0, 0.0]]
    sec.add("edge_cases", ({"q": [float(c) for c in q]} for q in edge))
    sec.add("small_angle_1e-12_1e-2",
            ({"q": dbl(rel_rotation(S, S.log_uniform(1e-12, 1e-2)))} for _ in range(100)))
    sec.add("near_pi", ({"q": dbl(rel_rotation(S, S.near_pi()))} for _ in range(100)))
    rest = n - len(sec)
    sec.add("uniform", ({"q": rounded_unit_quat(S)[0]} for _ in range(rest)))


def orthogonality_error(R):
    """max |R R^T - I| entrywise."""
    return max(abs(mp.fsum(R[3 * a + t] * R[3 * b + t] for t in range(3)) - (1 if a == b else 0))
               for a in range(3) for b in range(3))


def identities(S):
    for _ in range(20):
        q = S.unit_quat()
        R = rotmat(q)
        assert orthogonality_error(R) < TOL
        assert abs(mp.det(mat3(R)) - 1) < TOL
        p = tuple(S.gauss() for _ in range(3))
        assert close(rotate_sandwich(q, p), matvec(R, p), TOL)


def check(entries, labels, sample_every):
    ortho = Deviation("|R R^T - I|")
    det = Deviation("|det R - 1|")
    axis = Deviation("|R v - v|")
    for e in entries:
        R = stored(e, "m")
        ortho.see(orthogonality_error(R))
        det.see(abs(mp.det(mat3(R)) - 1))
        v = qnormalize(mpv(e["q"]))[1:]
        axis.see(maxdiff(matvec(R, v), v))
    return ", ".join(d.verify() for d in (ortho, det, axis))


SECTIONS = [Spec("quat_to_matrix", ("q",), reference, generate, identities, check)]
