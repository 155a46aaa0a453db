"""quatkit.compat.scipy vs native quatkit vs scipy, in one run.

For one-object operations (µs per operation) and batches of N = 10⁶ (ms per batch): compose,
apply, as_matrix, from_matrix, as_quat, inv, as_euler, slerp through ``Slerp``, and for
``RigidTransform`` compose, apply, as_matrix and from_exp_coords. Prints a
Markdown table with "compat / native" (the cost of the compatibility layer; targets: single
compose ≤ 0.3 µs, apply ≤ 0.5 µs, as_matrix ≤ 0.5 µs, batches within 1.1× of native) and
"scipy / compat" (the speed-up of switching the import line); each figure is the minimum
of 7 rounds that time the libraries in turn. Also times ``import
quatkit.compat.scipy`` and ``import scipy.spatial.transform`` in fresh interpreters.

    .venv/bin/python bench/bench_compat.py [--quick] [-n N]

Results also go to bench/results/compat.json.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import subprocess
import sys
import time
import timeit

import numpy as np

import quatkit
from quatkit.compat import scipy as compat

try:
    from scipy.spatial.transform import RigidTransform as ST
    from scipy.spatial.transform import Rotation as SR
    from scipy.spatial.transform import Slerp as SSlerp
except ImportError:  # pragma: no cover
    SR = ST = None

LIBS = ["native", "compat", "scipy"]


def best_times(fns: dict, number, repeat: int) -> dict:
    """Seconds per call of each function: the minimum over ``repeat`` rounds, each round timing
    every library once in turn (interleaved, so that a change of the machine's load hits all of
    them alike). ``number`` is the calls per timing, an int or a function of ``fn``."""
    counts = {lib: number(fn) if callable(number) else number for lib, fn in fns.items()}
    best = dict.fromkeys(fns, float("inf"))
    for fn in fns.values():
        fn()
    for _ in range(repeat):
        for lib, fn in fns.items():
            best[lib] = min(best[lib], timeit.timeit(fn, number=counts[lib]) / counts[lib])
    return best


def auto_number(fn, target: float) -> int:
    n = 1
    while True:
        t = timeit.timeit(fn, number=n)
        if t >= target / 5 or n >= 1 << 22:
            return max(1, int(n * target / max(t, 1e-9)))
        n *= 4


def cases(rng, n: int | None):
    shape = () if n is None else (n,)
    q0 = rng.standard_normal(shape + (4,))
    q1 = rng.standard_normal(shape + (4,))
    v = rng.standard_normal(shape + (3,))
    c0, c1 = compat.Rotation.from_quat(q0), compat.Rotation.from_quat(q1)
    r0, r1 = c0.native, c1.native
    m = r0.as_matrix()
    times = np.arange(2 if n is None else n, dtype=float)
    keys_q = rng.standard_normal((len(times), 4))
    tq = 0.3 if n is None else times[:-1] + 0.3
    ck = compat.Slerp(times, compat.Rotation.from_quat(keys_q))
    nk = quatkit.Slerp(times, quatkit.Rotation.from_quat(keys_q, scalar_first=False))
    out = {
        "compose": {"native": lambda: r1 * r0, "compat": lambda: c1 * c0},
        "apply": {"native": lambda: r0.apply(v), "compat": lambda: c0.apply(v)},
        "as_matrix": {"native": lambda: r0.as_matrix(), "compat": lambda: c0.as_matrix()},
        "from_matrix": {"native": lambda: quatkit.Rotation.from_matrix(m, orthogonalize=True), "compat": lambda: compat.Rotation.from_matrix(m)},
        "as_quat (xyzw)": {"native": lambda: r0.as_quat(scalar_first=False), "compat": lambda: c0.as_quat()},
        "inv": {"native": lambda: r0.inv(), "compat": lambda: c0.inv()},
        "as_euler": {"native": lambda: r0.as_euler("xyz", suppress_warnings=True), "compat": lambda: c0.as_euler("xyz")},
        "Slerp": {"native": lambda: nk(tq), "compat": lambda: ck(tq)},
    }
    # rigid transforms: exp coordinates (rotation vector of norm ~1, translation ~1)
    xi0, xi1 = rng.standard_normal(shape + (6,)), rng.standard_normal(shape + (6,))
    xi_in = xi0.tolist() if n is None else xi0  # a scipy user's single call passes a list
    ct0, ct1 = compat.RigidTransform.from_exp_coords(xi0), compat.RigidTransform.from_exp_coords(xi1)
    t0, t1 = ct0.native, ct1.native
    out.update({
        "Tf compose": {"native": lambda: t1 * t0, "compat": lambda: ct1 * ct0},
        "Tf apply": {"native": lambda: t0.apply(v), "compat": lambda: ct0.apply(v)},
        "Tf as_matrix": {"native": lambda: t0.as_matrix(), "compat": lambda: ct0.as_matrix()},
        "Tf from_exp_coords": {"native": lambda: quatkit.RigidTransform.from_exp_coords(xi_in),
                               "compat": lambda: compat.RigidTransform.from_exp_coords(xi_in)},
    })
    if ST is not None:
        st0, st1 = ST.from_exp_coords(xi0), ST.from_exp_coords(xi1)
        out["Tf compose"]["scipy"] = lambda: st1 * st0
        out["Tf apply"]["scipy"] = lambda: st0.apply(v)
        out["Tf as_matrix"]["scipy"] = lambda: st0.as_matrix()
        out["Tf from_exp_coords"]["scipy"] = lambda: ST.from_exp_coords(xi_in)
    if SR is not None:
        s0, s1 = SR.from_quat(q0), SR.from_quat(q1)
        sk = SSlerp(times, SR.from_quat(keys_q))
        for op, fn in {
            "compose": lambda: s1 * s0, "apply": lambda: s0.apply(v), "as_matrix": lambda: s0.as_matrix(),
            "from_matrix": lambda: SR.from_matrix(m), "as_quat (xyzw)": lambda: s0.as_quat(), "inv": lambda: s0.inv(),
            "as_euler": lambda: s0.as_euler("xyz"), "Slerp": lambda: sk(tq),
        }.items():
            out[op]["scipy"] = fn
    return out


def import_time(stmt: str) -> float:
    """Seconds for ``stmt`` in a fresh interpreter (best of 5)."""
    code = f"import time; t = time.perf_counter(); {stmt}; print(time.perf_counter() - t)"
    return min(float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout) for _ in range(5))


def table(title, unit, scale, res):
    libs = [lib for lib in LIBS if any(lib in r for r in res.values())]
    head = [f"op ({unit})"] + libs + ["compat / native"] + (["scipy / compat"] if "scipy" in libs else [])
    lines = [f"**{title}**", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for op, r in res.items():
        row = [op] + [f"{r[lib] * scale:.3g}" if lib in r else "—" for lib in libs]
        row.append(f"{r['compat'] / r['native']:.2f}×")
        if "scipy" in libs:
            row.append(f"{r['scipy'] / r['compat']:.1f}×" if "scipy" in r else "—")
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=10**6)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    repeat = 3 if args.quick else 7
    rng = np.random.default_rng(2026)
    target = 0.05 if args.quick else 0.2
    single = {op: best_times(libs, lambda fn: auto_number(fn, target / repeat * 3), repeat) for op, libs in cases(rng, None).items()}
    batch = {op: best_times(libs, 1 if args.quick else 3, repeat) for op, libs in cases(rng, args.n).items()}
    imports = {"quatkit.compat.scipy": import_time("import quatkit.compat.scipy"),
               "scipy.spatial.transform": import_time("import scipy.spatial.transform")}
    compat_pulls_scipy = subprocess.run([sys.executable, "-c", "import sys, quatkit.compat.scipy; print('scipy' in sys.modules)"],
                                        capture_output=True, text=True, check=True).stdout.strip()
    print(table("single rotation / transform", "µs", 1e6, single))
    print()
    print(table(f"batches of N = {args.n:,}", "ms", 1e3, batch))
    print()
    print(f"import: quatkit.compat.scipy {imports['quatkit.compat.scipy'] * 1e3:.1f} ms (imports scipy: {compat_pulls_scipy}), "
          f"scipy.spatial.transform {imports['scipy.spatial.transform'] * 1e3:.1f} ms")
    out = pathlib.Path(__file__).parent / "results"
    out.mkdir(exist_ok=True)
    (out / "compat.json").write_text(json.dumps({"single_s": single, "batch_s": batch, "n": args.n, "import_s": imports,
                                                   "time": time.strftime("%Y-%m-%d %H:%M:%S")}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
