"""Section ``mean``: the chordal L2 mean of rotations.

Reference (Markley, Cheng, Crassidis, Oshman 2007): the top eigenvector of
``M = sum w_i qh_i qh_i^T``, ``qh_i`` the input doubles normalised in mp,
canonical sign (``oracle.chordal_mean``); it does not depend on the signs of
the inputs, which are flipped at random.  Inputs are clustered about a random
centre (rotation vectors with per-axis standard deviation 1e-6..1 rad); the
top eigen-gap exceeds 1e-6 sum w (cases are redrawn otherwise).  Cases: N = 1,
N = 2, all the same rotation, a centre near pi (``w`` of the mean is small),
non-unit inputs (1e-3..1e3), and clustered sets with N = 1..50.
Checks: q is unit and canonical and equals the top left singular vector of
``[sqrt(w_i) qh_i]`` (``mp.svd_r``, on every ``sample_every // 5``-th set); on
exact data the mean ignores the signs of the inputs.
"""

from mpmath import mp, mpf

from .oracle import (DPS, ZERO, DegenerateError, canonical_sign, chordal_mean, dbl, mpv, qmul, qneg, qnormalize,
                     rotvec_to_quat, weights_or_ones)
from .sampling import rel_rotation, weights_or_null
from .section import Deviation, Spec, assert_unit_canonical, close, dist_pm, stored

TOL = mpf(10) ** -50


def _weights(w):
    return None if w is None else mpv(w)


def reference(e):
    return {"q": chordal_mean([mpv(v) for v in e["quats"]], _weights(e["weights"]))}


def generate(sec, S, n=200):
    """Quaternions clustered about a random centre (rotation vectors with
    per-axis standard deviation ``spread``), each sign flipped at random;
    re-drawn until the top eigen-gap of M exceeds 1e-6 sum w."""

    def draw(N, spread, center=None, nonunit=False):
        while True:
            c = S.unit_quat() if center is None else center
            k = N if N is not None else S.rng.randrange(1, 51)
            qs = []
            for _ in range(k):
                q = qmul(c, rotvec_to_quat(tuple(spread * S.gauss() for _ in range(3))))
                if S.random() < 0.5:
                    q = qneg(q)
                if nonunit:
                    q = tuple(S.pow10(-3, 3) * x for x in q)
                qs.append(dbl(q))
            ws = weights_or_null(S, k)
            try:
                with mp.workdps(DPS):
                    chordal_mean([mpv(v) for v in qs], _weights(ws))
            except DegenerateError:
                continue
            return {"quats": qs, "weights": ws}

    def spread():
        return S.log_uniform(1e-6, 1)

    sec.add("single_N1", (draw(1, spread()) for _ in range(10)))
    sec.add("pair_N2", (draw(2, spread()) for _ in range(10)))
    sec.add("all_same_rotation_random_signs", (draw(None, ZERO) for _ in range(10)))
    sec.add("center_near_pi",
            (draw(None, S.log_uniform(1e-6, 1e-2), center=rel_rotation(S, S.near_pi(1e-9, 1e-3)))
             for _ in range(15)))
    sec.add("non_unit_inputs_1e-3_1e3", (draw(None, spread(), nonunit=True) for _ in range(15)))
    rest = n - len(sec)
    sec.add("clustered_spread_1e-6_1", (draw(None, spread()) for _ in range(rest)))


def identities(S):
    """Sign invariance; identical inputs."""
    for _ in range(5):
        c = S.unit_quat()
        qs = [qmul(c, rotvec_to_quat([mpf("0.1") * S.gauss() for _ in range(3)]))
              for _ in range(7)]
        m1 = chordal_mean(qs, None)
        m2 = chordal_mean([qneg(q) if S.random() < 0.5 else q for q in qs], None)
        assert close(m1, m2, TOL)
        assert close(chordal_mean([c, qneg(c), c], [1, 2, 3]), canonical_sign(c), TOL)


def check(entries, labels, sample_every):
    assert_unit_canonical(entries)
    dev = Deviation("q vs the top singular vector (svd_r)")
    n = 0
    for idx, e in enumerate(entries):
        if idx % max(1, sample_every // 5):
            continue
        n += 1
        ws = weights_or_ones(_weights(e["weights"]), len(e["quats"]))
        cols = [tuple(mp.sqrt(w) * c for c in qnormalize(mpv(v))) for v, w in zip(e["quats"], ws)]
        A = mp.matrix([[col[r] for col in cols] for r in range(4)])
        U, Sv, _V = mp.svd_r(A, compute_uv=True)
        top = max(range(len(Sv)), key=lambda j: Sv[j])
        dev.see(dist_pm([U[r, top] for r in range(4)], stored(e, "q")))
    return "%s (%d sets)" % (dev.verify(), n)


SECTIONS = [Spec("mean", ("quats", "weights"), reference, generate, identities, check)]
