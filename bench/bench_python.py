"""quatkit vs scipy vs numpy-quaternion vs quaternionic, in one run.

Times one-object operations (µs per operation) and batches of N = 10⁶ (ms per batch) for
compose, apply, to/from matrix, slerp and random, and prints a Markdown table with the
ratios "other library's time / quatkit's time" (above 1: quatkit is faster).

Run with ``make bench`` (which installs numpy-quaternion and quaternionic into the venv if
they are missing); this script installs nothing. Libraries that are not installed, or that
lack an operation, show "—". Results are also written to bench/results/python.json.

Notes on fairness:
* quatkit's batches use both cores above 32k elements (rayon); the others run on one.
* numpy-quaternion's single "apply" is the sandwich q p q* on its scalar type, with p a
  pure quaternion made beforehand (its rotate_vectors makes arrays).
* scipy has no pairwise slerp: its batch row is ``Slerp`` over N keyframes evaluated at N−1
  times (one slerp per interval); its single row evaluates a prebuilt two-key ``Slerp``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import platform
import sys
import time
import timeit

import numpy as np

import quatkit
from quatkit import Rotation

try:
    from scipy.spatial.transform import Rotation as SR
    from scipy.spatial.transform import Slerp as SSlerp
    import scipy
except ImportError:  # pragma: no cover
    SR = None
try:
    import quaternion as nq
except ImportError:  # pragma: no cover
    nq = None
try:
    import quaternionic as qn
except ImportError:  # pragma: no cover
    qn = None

LIBS = ["quatkit", "scipy", "numpy-quaternion", "quaternionic"]


def best_time(fn, number: int, repeat: int = 5) -> float:
    """Seconds per call: the minimum over `repeat` runs of `number` calls."""
    t0 = time.perf_counter()
    fn()  # warm-up (imports, JIT, caches)
    warm = time.perf_counter() - t0
    if warm > 0.5:  # a slow operation: the better of two runs is enough
        t0 = time.perf_counter()
        fn()
        return min(warm, time.perf_counter() - t0)
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number


def auto_number(fn, target: float = 0.1) -> int:
    n = 1
    while True:
        t = timeit.timeit(fn, number=n)
        if t >= target / 5 or n >= 1 << 22:
            return max(1, int(n * target / max(t, 1e-9)))
        n *= 4


def xyzw(q):
    return np.concatenate([q[..., 1:], q[..., :1]], axis=-1)


def single_cases(rng):
    q0, q1 = rng.standard_normal(4), rng.standard_normal(4)
    q0, q1 = q0 / np.linalg.norm(q0), q1 / np.linalg.norm(q1)
    v = rng.standard_normal(3)
    r0, r1 = Rotation.from_quat(q0), Rotation.from_quat(q1)
    m = r0.as_matrix()
    g = np.random.default_rng(1)
    cases = {
        "compose": {"quatkit": lambda: r1 * r0},
        "apply": {"quatkit": lambda: r0.apply(v)},
        "to matrix": {"quatkit": lambda: r0.as_matrix()},
        "from matrix": {"quatkit": lambda: Rotation.from_matrix(m)},
        "slerp": {"quatkit": lambda: quatkit.slerp(r0, r1, 0.3)},
        "random": {"quatkit": lambda: Rotation.random(rng=g)},
    }
    if SR is not None:
        s0, s1 = SR.from_quat(xyzw(q0)), SR.from_quat(xyzw(q1))
        key = SSlerp([0.0, 1.0], SR.concatenate([s0, s1]))
        cases["compose"]["scipy"] = lambda: s1 * s0
        cases["apply"]["scipy"] = lambda: s0.apply(v)
        cases["to matrix"]["scipy"] = lambda: s0.as_matrix()
        cases["from matrix"]["scipy"] = lambda: SR.from_matrix(m)
        cases["slerp"]["scipy"] = lambda: key(0.3)
        cases["random"]["scipy"] = lambda: SR.random(rng=g)
    if nq is not None:
        a0, a1 = nq.quaternion(*q0), nq.quaternion(*q1)
        p = nq.quaternion(0.0, *v)
        cases["compose"]["numpy-quaternion"] = lambda: a1 * a0
        cases["apply"]["numpy-quaternion"] = lambda: a0 * p * a0.conjugate()
        cases["to matrix"]["numpy-quaternion"] = lambda: nq.as_rotation_matrix(a0)
        cases["from matrix"]["numpy-quaternion"] = lambda: nq.from_rotation_matrix(m)
        cases["slerp"]["numpy-quaternion"] = lambda: nq.slerp_evaluate(a0, a1, 0.3)
    if qn is not None:
        b0, b1 = qn.array(q0), qn.array(q1)
        cases["compose"]["quaternionic"] = lambda: b1 * b0
        cases["apply"]["quaternionic"] = lambda: b0.rotate(v)
        cases["to matrix"]["quaternionic"] = lambda: b0.to_rotation_matrix
        cases["from matrix"]["quaternionic"] = lambda: qn.array.from_rotation_matrix(m)
        cases["slerp"]["quaternionic"] = lambda: qn.slerp(b0, b1, 0.3)
    return cases


def batch_cases(rng, n):
    q0 = rng.standard_normal((n, 4))
    q1 = rng.standard_normal((n, 4))
    q0 /= np.linalg.norm(q0, axis=-1, keepdims=True)
    q1 /= np.linalg.norm(q1, axis=-1, keepdims=True)
    v = rng.standard_normal((n, 3))
    t = rng.uniform(0, 1, n)
    r0, r1 = Rotation.from_quat(q0), Rotation.from_quat(q1)
    m = r0.as_matrix()
    rv = r0.as_rotvec()
    eu = r0.as_euler("ZYX")
    cases = {
        "compose": {"quatkit": lambda: r1 * r0},
        "apply": {"quatkit": lambda: r0.apply(v)},
        "to matrix": {"quatkit": lambda: r0.as_matrix()},
        "from matrix": {"quatkit": lambda: Rotation.from_matrix(m)},
        "slerp": {"quatkit": lambda: quatkit.slerp(r0, r1, t)},
        "random": {"quatkit": lambda: Rotation.random(n, rng=7)},
        "inv": {"quatkit": lambda: r0.inv()},
        "from_quat": {"quatkit": lambda: Rotation.from_quat(q0)},
        "magnitude": {"quatkit": lambda: r0.magnitude()},
        "as_rotvec": {"quatkit": lambda: r0.as_rotvec()},
        "from_rotvec": {"quatkit": lambda: Rotation.from_rotvec(rv)},
        "as_euler ZYX": {"quatkit": lambda: r0.as_euler("ZYX")},
        "from_euler ZYX": {"quatkit": lambda: Rotation.from_euler("ZYX", eu)},
        "mean": {"quatkit": lambda: r0.mean()},
        "distance": {"quatkit": lambda: r0.distance(r1)},
    }
    checks = []
    if SR is not None:
        s0, s1 = SR.from_quat(xyzw(q0)), SR.from_quat(xyzw(q1))
        times = np.arange(n, dtype=float)
        key = SSlerp(times, s0)
        tq = times[:-1] + 0.3
        cases["compose"]["scipy"] = lambda: s1 * s0
        cases["apply"]["scipy"] = lambda: s0.apply(v)
        cases["to matrix"]["scipy"] = lambda: s0.as_matrix()
        cases["from matrix"]["scipy"] = lambda: SR.from_matrix(m)
        cases["slerp"]["scipy"] = lambda: key(tq)
        cases["random"]["scipy"] = lambda: SR.random(n, rng=7)
        q0_xyzw = xyzw(q0)
        cases["inv"]["scipy"] = lambda: s0.inv()
        cases["from_quat"]["scipy"] = lambda: SR.from_quat(q0_xyzw)
        cases["magnitude"]["scipy"] = lambda: s0.magnitude()
        cases["as_rotvec"]["scipy"] = lambda: s0.as_rotvec()
        cases["from_rotvec"]["scipy"] = lambda: SR.from_rotvec(rv)
        cases["as_euler ZYX"]["scipy"] = lambda: s0.as_euler("ZYX")
        cases["from_euler ZYX"]["scipy"] = lambda: SR.from_euler("ZYX", eu)
        cases["mean"]["scipy"] = lambda: s0.mean()
        cases["distance"]["scipy"] = lambda: (s0.inv() * s1).magnitude()
        checks.append(("scipy compose", np.abs((r1 * r0).as_matrix()[:1000] - (s1 * s0).as_matrix()[:1000]).max()))
        checks.append(("scipy apply", np.abs(r0.apply(v) - s0.apply(v)).max()))
    if nq is not None:
        a0, a1 = nq.as_quat_array(q0), nq.as_quat_array(q1)
        pv = nq.from_vector_part(v)
        cases["compose"]["numpy-quaternion"] = lambda: a1 * a0
        cases["apply"]["numpy-quaternion"] = lambda: nq.as_vector_part(a0 * pv * np.conjugate(a0))
        cases["to matrix"]["numpy-quaternion"] = lambda: nq.as_rotation_matrix(a0)
        cases["from matrix"]["numpy-quaternion"] = lambda: nq.from_rotation_matrix(m)
        cases["slerp"]["numpy-quaternion"] = lambda: np.slerp_vectorized(a0, a1, t)
        checks.append(("numpy-quaternion compose", np.abs(nq.as_float_array(a1 * a0) - (r1 * r0).as_quat()).max()))
        checks.append(("numpy-quaternion apply", np.abs(nq.as_vector_part(a0 * pv * np.conjugate(a0)) - r0.apply(v)).max()))
    if qn is not None:
        b0, b1 = qn.array(q0), qn.array(q1)
        pv2 = qn.array.from_vector_part(v)
        cases["compose"]["quaternionic"] = lambda: b1 * b0
        cases["apply"]["quaternionic"] = lambda: (b0 * pv2 * b0.conj()).vector
        cases["to matrix"]["quaternionic"] = lambda: b0.to_rotation_matrix
        cases["from matrix"]["quaternionic"] = lambda: qn.array.from_rotation_matrix(m)
        cases["slerp"]["quaternionic"] = lambda: qn.slerp(b0, b1, t)
        cases["random"]["quaternionic"] = lambda: qn.array.random((n, 4), normalize=True)
        checks.append(("quaternionic compose", np.abs(np.asarray(b1 * b0) - (r1 * r0).as_quat()).max()))
    return cases, checks


def fmt(x: float | None, unit_scale: float) -> str:
    if x is None:
        return "—"
    v = x * unit_scale
    return f"{v:.3g}" if v < 100 else f"{v:.0f}"


def table(title: str, unit: str, scale: float, results: dict) -> str:
    libs = [lib for lib in LIBS if any(lib in r for r in results.values())]
    others = [lib for lib in libs if lib != "quatkit"]
    head = [f"op ({unit})"] + libs + [f"{lib} / quatkit" for lib in others]
    lines = [f"**{title}**", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for op, r in results.items():
        row = [op] + [fmt(r.get(lib), scale) for lib in libs]
        for lib in others:
            row.append(f"{r[lib] / r['quatkit']:.1f}×" if lib in r else "—")
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=10**6, help="batch size (default 10⁶)")
    ap.add_argument("--quick", action="store_true", help="fewer repeats (a rough run)")
    args = ap.parse_args(argv)
    repeat = 3 if args.quick else 7
    rng = np.random.default_rng(12345)

    single = {}
    for op, libs in single_cases(rng).items():
        single[op] = {}
        for lib, fn in libs.items():
            single[op][lib] = best_time(fn, auto_number(fn, 0.05 if args.quick else 0.2), repeat)
    cases, checks = batch_cases(rng, args.n)
    batch = {}
    number = 1 if args.quick else 3
    # the memory-traffic reference: np.add of two (N, 4) float64 arrays (read 64, write 32
    # bytes per row, as compose), timed before and after the batches (the better of the two)
    x, y = rng.standard_normal((args.n, 4)), rng.standard_normal((args.n, 4))
    reference = best_time(lambda: np.add(x, y), number, repeat)
    for op, libs in cases.items():
        batch[op] = {}
        for lib, fn in libs.items():
            batch[op][lib] = best_time(fn, number, repeat)
    reference = min(reference, best_time(lambda: np.add(x, y), number, repeat))

    versions = {"python": platform.python_version(), "numpy": np.__version__, "quatkit": quatkit.__version__}
    if SR is not None:
        versions["scipy"] = scipy.__version__
    if nq is not None:
        versions["numpy-quaternion"] = getattr(nq, "__version__", "?")
    if qn is not None:
        versions["quaternionic"] = getattr(qn, "__version__", "?")
    print(f"# quatkit Python benchmark ({platform.machine()}, {os.cpu_count()} cores; " + ", ".join(f"{k} {v}" for k, v in versions.items()) + ")\n")
    print(table("One object (µs per operation)", "µs", 1e6, single))
    print()
    print(table(f"Batch of N = {args.n:,} (ms per batch)", "ms", 1e3, batch))
    print(f"\nnp.add of two ({args.n:,}, 4) float64 arrays: {reference * 1e3:.3g} ms; quatkit's batches in np.adds: "
          + ", ".join(f"{op} {r['quatkit'] / reference:.2f}×" for op, r in batch.items()))
    print()
    print("Same results (max abs difference vs quatkit): " + ", ".join(f"{name} {d:.1e}" for name, d in checks))
    out = pathlib.Path(__file__).resolve().parent / "results"
    out.mkdir(exist_ok=True)
    with open(out / "python.json", "w") as f:
        json.dump({"versions": versions, "n": args.n, "single_s": single, "batch_s": batch, "reference_s": {"np.add": reference}}, f, indent=1)
    bad = [name for name, d in checks if not d < 1e-12]
    if bad:
        print("WARNING: results differ for " + ", ".join(bad), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
