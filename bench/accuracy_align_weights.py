"""align_vectors at extreme weight ratios: quatkit and scipy against an mpmath reference.

    .venv/bin/python bench/accuracy_align_weights.py        (needs mpmath; scipy optional)

Wahba's problem with one or two pairs weighted 10^k times the others (k = 4 … 14): the
reference is the top eigenvector of Davenport's K = K(Σ wᵢ aᵢ bᵢᵀ) in mpmath at 60 digits
(tools/testdata_gen/oracle.py: ``wahba_B``, ``bar_itzhack_K``, ``top_eigenpair``), from the
exact double inputs — K's gap is ~10^-k of its norm, so 60 digits leave ~45 for the
eigenvector. Three families:

* ``scipy``: scipy's test_align_vectors_antiparallel (``a = [dR e₁, e₂]``, ``b = [-e₁, e₂]``,
  dR a 1e-4-scaled random rotation), weights ``[10^k, 1]``;
* ``exact``: noise-free ``a = R b`` (N = 2 … 6), one weight 10^k, the others 1;
* ``noisy``: ``a = R b + noise`` (1e-3 … 1e-1), one or two weights 10^k, the others in [0.5, 2].

Prints the worst rotation error (rad) of each family and weight ratio, and how many sets a
library refused ("not unique": from ~10¹⁴ the f64 eigen-solver can no longer separate the
top two eigenvalues of K that start quatkit's polish).
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "tools"))
from mpmath import mp, mpf  # noqa: E402

from testdata_gen.oracle import bar_itzhack_K, qmul, qconj, top_eigenpair, wahba_B  # noqa: E402

import quatkit  # noqa: E402

try:
    from scipy.spatial.transform import Rotation as SR
except ImportError:  # pragma: no cover
    SR = None


def reference(a, b, w):
    """The optimal unit quaternion [w, x, y, z] (mpmath) of Σ wᵢ |aᵢ − R bᵢ|²."""
    am = [tuple(mpf(float(x)) for x in v) for v in a]
    bm = [tuple(mpf(float(x)) for x in v) for v in b]
    wm = [mpf(float(x)) for x in w]
    scale = mp.fsum(wi * mp.sqrt(sum(x * x for x in ai)) * mp.sqrt(sum(x * x for x in bi)) for ai, bi, wi in zip(am, bm, wm))
    q, _ = top_eigenpair(bar_itzhack_K(wahba_B(am, bm, wm)), mpf(10) ** -40 * scale, scale, "align (extreme weights)")
    return q


def angle_to(q, ref) -> float:
    """Rotation angle (rad) between the double quaternion q [w, x, y, z] and the mp reference."""
    d = qmul(tuple(mpf(float(x)) for x in q), qconj(ref))
    v = mp.sqrt(d[1] ** 2 + d[2] ** 2 + d[3] ** 2)
    return float(2 * mp.atan2(v, abs(d[0])))


def cases(rng, k: int):
    """(family, a, b, weights) for weight ratio 10^k."""
    big = 10.0**k
    # scipy's test: antiparallel primary, nearly exact
    rots = quatkit.Rotation.random(20, rng=0)
    for dr in quatkit.Rotation.from_rotvec(rots.as_rotvec() * 1e-4):
        a = np.array([dr.apply([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]])
        b = np.array([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        yield "scipy", a, b, np.array([big, 1.0])
    for _ in range(20):
        n = int(rng.integers(2, 7))
        r = quatkit.Rotation.random(rng=int(rng.integers(1 << 30)))
        b = rng.standard_normal((n, 3))
        w = np.ones(n)
        w[int(rng.integers(n))] = big
        yield "exact", r.apply(b), b, w
    for _ in range(20):
        n = int(rng.integers(3, 8))
        r = quatkit.Rotation.random(rng=int(rng.integers(1 << 30)))
        b = rng.standard_normal((n, 3))
        a = r.apply(b) + 10.0 ** rng.uniform(-3, -1) * rng.standard_normal((n, 3))
        w = rng.uniform(0.5, 2.0, n)
        w[rng.choice(n, size=int(rng.integers(1, 3)), replace=False)] = big
        yield "noisy", a, b, w


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ratios", default="4,6,8,10,12,13,14", help="exponents k of the weight ratios 10^k")
    args = ap.parse_args(argv)
    rng = np.random.default_rng(20261215)
    libs = ["quatkit"] + (["scipy"] if SR is not None else [])
    print("| family | weight ratio | " + " | ".join(f"{lib} (rad)" for lib in libs) + " |")
    print("|---|---|" + "---|" * len(libs))
    for k in map(int, args.ratios.split(",")):
        worst: dict[str, dict[str, float]] = {}
        for family, a, b, w in cases(rng, k):
            ref = reference(a, b, w)
            row = worst.setdefault(family, {lib: [0.0, 0] for lib in libs})
            try:
                q = quatkit.Rotation.align_vectors(a, b, w)[0].as_quat()
                row["quatkit"][0] = max(row["quatkit"][0], angle_to(q, ref))
            except ValueError:
                row["quatkit"][1] += 1
            if SR is not None:
                x, y, z, s = SR.align_vectors(a, b, w)[0].as_quat()
                row["scipy"][0] = max(row["scipy"][0], angle_to([s, x, y, z], ref))
        for family, row in worst.items():
            cells = [f"{e:.1e}" + (f" ({n} refused)" if n else "") for e, n in (row[lib] for lib in libs)]
            print(f"| {family} | 1e{k} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    mp.dps = 60
    sys.exit(main())
