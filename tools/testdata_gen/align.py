"""Section ``align``: Wahba's problem, as scipy's ``align_vectors(a, b, weights)``.

Reference: the rotation R (active, ``a_i ~ R b_i``) minimising
``sum w_i |a_i - R b_i|^2`` (``w_i = 1`` for ``weights: null``), by Davenport's
q-method: q (canonical sign) is the top eigenvector of
``K = [[tr B, z^T], [z, B + B^T - tr(B) I]]``, ``B = sum w a b^T``,
``z = (B21 - B12, B02 - B20, B10 - B01)``; ``rssd = sqrt(sum w |a - R(q) b|^2)``
(``oracle.align_ref``).  Every case has an eigen-gap above 1e-6 sum w |a||b|
(cases are redrawn otherwise).  Cases: noise-free sets (``a = round(R b)``,
N = 2..12 and N = 2), Gaussian noise of 1e-3..1e-1 times ``|b|``, true half
turns (0/+-1 matrices, so ``a`` is exact, and random axes, where ``w`` is noise
level), and mirrored sets ``a = M b`` with ``det M = -1`` (a Householder
reflection, -I, -R or a coordinate reflection), N >= 3, ``rssd`` clearly > 0.
Checks: q is unit and canonical, ``R(q)`` equals the SVD solution
``U diag(1, 1, det U det V) V`` (Markley 1988, ``oracle.align_svd``),
``rssd^2 = sum w (|a|^2 + |b|^2) - 2 q^T K q``, the noise-free subsets have
``R b ~ a`` and the mirrored ones ``rssd > 1e-3 sqrt(sum w (|a|^2 + |b|^2))``;
on exact data the true rotation is recovered, also for half turns.
"""

from mpmath import mp, mpf

from .oracle import (DPS, ZERO, DegenerateError, align_ref, align_svd, bar_itzhack_K, dbl, matvec, mpv,
                     qdot, qneg, qnormalize, rotmat, vdot, vnorm, wahba_B, weights_or_ones)
from .sampling import half_turn_matrices, weights_or_null
from .section import Deviation, Spec, assert_unit_canonical, close, maxdiff, stored

TOL = mpf(10) ** -50


def _weights(w):
    return None if w is None else mpv(w)


def reference(e):
    q, rssd = align_ref([mpv(v) for v in e["a"]], [mpv(v) for v in e["b"]], _weights(e["weights"]))
    return {"q": q, "rssd": rssd}


def generate(sec, S, n=300):
    """a_i ~ T b_i for a true map T (rotation, half turn or reflection), b_i
    random with a common scale 1e-3..1e3; each case is re-drawn until the
    eigen-gap of Davenport's K exceeds 1e-6 of sum w |a||b|."""

    def draw(T, noise=None, N=None, scale=None, mirrored=False):
        while True:
            # (2 vectors, or coplanar ones, can always be matched exactly by a
            # rotation, also when mirrored: mirrored cases use N >= 3 and
            # must leave a residual, rssd > 1e-3 sqrt(sum w (|a|^2+|b|^2)))
            k = N if N is not None else S.rng.randrange(3 if mirrored else 2, 13)
            sc = S.pow10(-3, 3) if scale is None else scale
            bs = [dbl([sc * S.uniform(0.5, 2) * c for c in S.direction()]) for _ in range(k)]
            as_ = []
            for b in bs:
                a = matvec(T, mpv(b))
                if noise is not None:
                    nb = vnorm(mpv(b))
                    a = tuple(x + noise * nb * S.gauss() for x in a)
                as_.append(dbl(a))
            ws = weights_or_null(S, k)
            try:
                with mp.workdps(DPS):
                    am, bm = [mpv(v) for v in as_], [mpv(v) for v in bs]
                    wm = weights_or_ones(_weights(ws), k)
                    _q, rssd = align_ref(am, bm, wm)
                    tot = mp.fsum(w * (vdot(a, a) + vdot(b, b)) for a, b, w in zip(am, bm, wm))
            except DegenerateError:
                continue
            if mirrored and not rssd > mpf("1e-3") * mp.sqrt(tot):
                continue
            return {"a": as_, "b": bs, "weights": ws}

    def rand_rot():
        return rotmat(S.unit_quat())

    def noise():
        return S.log_uniform(1e-3, 1e-1)

    sec.add("noise_free", (draw(rand_rot()) for _ in range(80)))
    sec.add("noise_free_N2", (draw(rand_rot(), N=2) for _ in range(15)))
    sec.add("noisy_1e-3_1e-1", (draw(rand_rot(), noise()) for _ in range(90)))
    exact = [tuple(mpf(c) for c in m) for m in half_turn_matrices()]
    sec.add("true_180_exact_matrix_noise_free",
            (draw(m, scale=S.pow10(-1, 1)) for m in exact + exact[:6]))
    sec.add("true_180_random_axis_noise_free",
            (draw(rotmat((ZERO,) + S.direction())) for _ in range(20)))
    sec.add("true_180_random_axis_noisy",
            (draw(rotmat((ZERO,) + S.direction()), noise()) for _ in range(15)))

    def mirror():
        kind = S.rng.randrange(4)
        if kind == 0:     # Householder reflection I - 2 n n^T
            nv = S.direction()
            return tuple((1 if i == j else 0) - 2 * nv[i] * nv[j]
                         for i in range(3) for j in range(3))
        if kind == 1:     # point reflection -I
            return tuple(mpf(-1 if i == j else 0) for i in range(3) for j in range(3))
        if kind == 2:     # improper rotation -R
            return tuple(-c for c in rand_rot())
        i = S.rng.randrange(3)   # coordinate reflection diag(.., -1, ..)
        return tuple(mpf(0 if r != c else (-1 if r == i else 1))
                     for r in range(3) for c in range(3))

    sec.add("mirrored_det_-1_noise_free", (draw(mirror(), mirrored=True) for _ in range(25)))
    sec.add("mirrored_det_-1_noisy", (draw(mirror(), noise(), mirrored=True) for _ in range(20)))
    rest = n - len(sec)
    sec.add("noisy_1e-3_1e-1_more", (draw(rand_rot(), noise()) for _ in range(rest)))


def identities(S):
    """Davenport's K equals ``bar_itzhack_K(B)``; exact data is recovered."""
    for trial in range(12):
        qt = S.unit_quat() if trial % 3 else (ZERO,) + S.direction()   # incl. half turns
        R = rotmat(qt)
        nvec = 2 + trial % 5
        bs = [tuple(S.gauss() for _ in range(3)) for _ in range(nvec)]
        as_ = [matvec(R, b) for b in bs]
        ws = None if trial % 2 else [S.uniform(0.1, 3) for _ in range(nvec)]
        B = wahba_B(as_, bs, weights_or_ones(ws, nvec))
        tr = B[0] + B[4] + B[8]
        z = (B[7] - B[5], B[2] - B[6], B[3] - B[1])
        Kb = [[tr] + list(z)] + [[z[r]] + [B[3 * r + c] + B[3 * c + r] - (tr if r == c else 0)
                                            for c in range(3)] for r in range(3)]
        K = bar_itzhack_K(B)
        assert all(abs(K[r, c] - Kb[r][c]) < TOL for r in range(4) for c in range(4))
        q, rssd = align_ref(as_, bs, ws)
        s1 = qt if qdot(q, qt) >= 0 else qneg(qt)
        assert close(q, s1, mpf(10) ** -45) and rssd < mpf(10) ** -45, (q, qt, rssd)
        for a, b in zip(as_, bs):                    # R(q) b == a
            assert close(matvec(rotmat(q), b), a, mpf(10) ** -45)
        noisy = [tuple(x + mpf("0.05") * S.gauss() for x in a) for a in as_]
        qn, _ = align_ref(noisy, bs, ws)
        assert close(rotmat(qn), align_svd(noisy, bs, ws), mpf(10) ** -40)
        M = tuple(-c for c in R)                     # improper: -R
        mir = [matvec(M, b) for b in bs]
        try:
            qm, _ = align_ref(mir, bs, ws)
        except DegenerateError:
            continue
        assert close(rotmat(qm), align_svd(mir, bs, ws), mpf(10) ** -40)


def check(entries, labels, sample_every):
    assert_unit_canonical(entries)
    tol = mpf("1e-30")
    dev = Deviation("R(q) vs the SVD solution")
    for e, lab in zip(entries, labels):
        as_ = [mpv(v) for v in e["a"]]
        bs = [mpv(v) for v in e["b"]]
        ws = weights_or_ones(_weights(e["weights"]), len(as_))
        q, rssd = qnormalize(stored(e, "q")), stored(e, "rssd")
        R = rotmat(q)
        dev.see(maxdiff(R, align_svd(as_, bs, ws)))
        tot = mp.fsum(w * (vdot(a, a) + vdot(b, b)) for a, b, w in zip(as_, bs, ws))
        K = bar_itzhack_K(wahba_B(as_, bs, ws))
        lam = mp.fsum(q[r] * K[r, c] * q[c] for r in range(4) for c in range(4))
        # (rssd is stored to ~1e-32 relative, q to ~1e-32: lam to second order)
        assert abs(rssd ** 2 - (tot - 2 * lam)) < tol * rssd ** 2 + mpf("1e-45") * tot, (lab, rssd)
        if "noise_free" in lab and not lab.startswith("mirrored"):
            rel = rssd / mp.sqrt(mp.fsum(w * vdot(a, a) for a, w in zip(as_, ws)))
            assert rel < mpf("1e-15"), (lab, rel)
            for a, b in zip(as_, bs):
                assert vnorm([x - y for x, y in zip(matvec(R, b), a)]) < mpf("1e-15") * vnorm(a)
        if lab.startswith("mirrored"):
            assert rssd > mpf("1e-3") * mp.sqrt(tot)
    return dev.verify()


SECTIONS = [Spec("align", ("a", "b", "weights"), reference, generate, identities, check)]
