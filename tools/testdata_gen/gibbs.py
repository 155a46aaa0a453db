"""Sections ``gibbs`` and ``gibbs_to_quat``: Gibbs (classical Rodrigues) vectors.

References: ``g = v/w = tan(theta/2) k`` of the normalised q, independent of
the sign and norm of q (``oracle.quat_to_gibbs``), and the inverse
``q = [1, g]/sqrt(1 + |g|^2)``, ``w > 0`` (``oracle.gibbs_to_quat``).  ``gibbs``
cases: edge cases, tiny angles, theta up to pi - 1e-8 (``|g|`` up to about
2e8), non-unit inputs and uniform angles in [0, pi - 1e-8].
``gibbs_to_quat`` cases: edge cases, ``|g|`` 1e3..1e8, tiny ``|g|``, independent
component magnitudes 1e-8..1e8, and uniform / log-uniform ``|g|``.
Checks: the inverse map of the stored output gives the input back, and the
stored quaternions are unit and canonical; on exact data
``g = tan(theta/2) k`` and the round trip is the identity.
"""

from mpmath import mp, mpf

from .oracle import dbl, gibbs_to_quat, mpv, qneg, qnormalize, quat_axis_angle, quat_to_gibbs, to_double, vnorm
from .sampling import quat_input
from .section import TINY, Deviation, Spec, assert_unit_canonical, close, dist_pm, maxdiff, stored

TOL = mpf(10) ** -50


def gibbs_reference(e):
    return {"g": quat_to_gibbs(mpv(e["q"]))}


def generate_gibbs(sec, S, n=400):
    r2 = to_double(1 / mp.sqrt(2))
    edge = [[1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [r2, r2, 0.0, 0.0],
            [r2, 0.0, 0.0, -r2], [0.5, 0.5, 0.5, 0.5], [-0.5, 0.5, -0.5, 0.5],
            [1.0, 1e-300, 0.0, 0.0], [3.0, 0.0, 4.0, 0.0]]
    sec.add("edge_cases", ({"q": q} for q in edge))

    sec.add("tiny_theta_1e-300_1e-5",
            (quat_input(S, S.log_uniform(1e-300, 1e-5)) for _ in range(60)))
    sec.add("near_pi_pi-1e-8_pi-1e-1_large_g",
            (quat_input(S, mp.pi - S.log_uniform(1e-8, 1e-1)) for _ in range(80)))
    sec.add("non_unit_scale_1e-5_1e5",
            (quat_input(S, S.uniform(0, mp.pi - mpf("1e-8")), 0.3, S.pow10(-5, 5)) for _ in range(30)))
    rest = n - len(sec)
    sec.add("uniform_theta_0_pi-1e-8",
            (quat_input(S, S.uniform(0, mp.pi - mpf("1e-8"))) for _ in range(rest)))


def gibbs_identities(S):
    for _ in range(20):
        k = S.direction()
        th = S.uniform(0, mp.pi)
        qk = quat_axis_angle(k, th)
        assert close(quat_to_gibbs(qk), [mp.tan(th / 2) * c for c in k], mpf(10) ** -45)
        assert close(gibbs_to_quat(quat_to_gibbs(qneg(qk))), qk, TOL)


def gibbs_check(entries, labels, sample_every):
    dev = Deviation("q(g) vs q up to sign")
    for e in entries:
        dev.see(dist_pm(gibbs_to_quat(stored(e, "g")), qnormalize(mpv(e["q"]))))
    return dev.verify()


def gibbs_to_quat_reference(e):
    return {"q": gibbs_to_quat(mpv(e["g"]))}


def generate_gibbs_to_quat(sec, S, n=400):
    edge = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [1e8, 0.0, 0.0],
            [0.0, 0.0, -1e-300], [1.0, 1.0, 1.0], [5e-324, 0.0, 0.0], [0.0, 1e8, -1e8]]
    sec.add("edge_cases", ({"g": g} for g in edge))

    def vec(r):
        return {"g": dbl([r * c for c in S.direction()])}

    sec.add("large_norm_1e3_1e8", (vec(S.log_uniform(1e3, 1e8)) for _ in range(60)))
    sec.add("tiny_norm_1e-300_1e-5", (vec(S.log_uniform(1e-300, 1e-5)) for _ in range(60)))
    sec.add("independent_components_1e-8_1e8",
            ({"g": dbl([S.sign() * S.pow10(-8, 8) for _ in range(3)])} for _ in range(30)))
    sec.add("uniform_norm_0_10", (vec(S.uniform(0, 10)) for _ in range(80)))
    rest = n - len(sec)
    sec.add("log_uniform_norm_1e-300_1e8", (vec(S.log_uniform(1e-300, 1e8)) for _ in range(rest)))


def gibbs_to_quat_check(entries, labels, sample_every):
    assert_unit_canonical(entries)
    dev = Deviation("g(q) vs g, relative")
    for e in entries:
        g = mpv(e["g"])
        dev.see(maxdiff(quat_to_gibbs(stored(e, "q")), g) / max(vnorm(g), TINY))
    return dev.verify()


SECTIONS = [
    Spec("gibbs", ("q",), gibbs_reference, generate_gibbs, gibbs_identities, gibbs_check),
    Spec("gibbs_to_quat", ("g",), gibbs_to_quat_reference, generate_gibbs_to_quat,
         check=gibbs_to_quat_check),
]
