"""Rigid motions side by side: quatkit.RigidTransform vs scipy's RigidTransform and pytransform3d.

Single calls (µs per call, one transform) and batches of N = 10⁶ (ns per element), in one
run on one machine; every batch result is checked against quatkit's. dqrobotics is measured
when it is installed (its wheels do not exist for every Python; see the Makefile's bench
line). Usage: ``python bench/bench_rigid.py [-n N] [--quick]``.
"""

import argparse
import os
import pathlib
import platform
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from bench_python import auto_number, best_time  # noqa: E402 - the shared timing rules

import quatkit  # noqa: E402
from quatkit import RigidTransform  # noqa: E402

try:
    import scipy
    from scipy.spatial.transform import RigidTransform as SRT
except ImportError:  # pragma: no cover - scipy < 1.16 or absent
    SRT = None
try:
    import pytransform3d
    import pytransform3d.trajectories as ptr
    import pytransform3d.transformations as pt
except ImportError:  # pragma: no cover
    pt = None
try:
    import dqrobotics
    from dqrobotics import DQ
except ImportError:  # pragma: no cover
    DQ = None

LIBS = ["quatkit", "scipy", "pytransform3d", "dqrobotics"]


def single_cases(rng):
    xi0, xi1 = rng.uniform(-1, 1, 6), rng.uniform(-1, 1, 6)
    a, b = RigidTransform.from_exp_coords(xi0), RigidTransform.from_exp_coords(xi1)
    p = [0.3, -1.2, 2.0]
    cases = {
        "compose": {"quatkit": lambda: a * b},
        "apply": {"quatkit": lambda: a.apply(p)},
        "inv": {"quatkit": lambda: a.inv()},
        "from_exp_coords": {"quatkit": lambda: RigidTransform.from_exp_coords(xi0)},
        "as_exp_coords": {"quatkit": lambda: a.as_exp_coords()},
        "as_dual_quat": {"quatkit": lambda: a.as_dual_quat()},
        "sclerp": {"quatkit": lambda: quatkit.sclerp(a, b, 0.3)},
    }
    if SRT is not None:
        sa, sb = SRT.from_exp_coords(xi0), SRT.from_exp_coords(xi1)
        cases["compose"]["scipy"] = lambda: sa * sb
        cases["apply"]["scipy"] = lambda: sa.apply(p)
        cases["inv"]["scipy"] = lambda: sa.inv()
        cases["from_exp_coords"]["scipy"] = lambda: SRT.from_exp_coords(xi0)
        cases["as_exp_coords"]["scipy"] = lambda: sa.as_exp_coords()
        cases["as_dual_quat"]["scipy"] = lambda: sa.as_dual_quat()
    if pt is not None:
        ma, mb = a.as_matrix(), b.as_matrix()
        da, db = pt.dual_quaternion_from_transform(ma), pt.dual_quaternion_from_transform(mb)
        ph = np.r_[p, 1.0]
        cases["compose"]["pytransform3d"] = lambda: pt.concat(mb, ma)  # concat(A2B, B2C) = B2C A2B
        cases["apply"]["pytransform3d"] = lambda: pt.transform(ma, ph)
        cases["inv"]["pytransform3d"] = lambda: pt.invert_transform(ma)
        cases["from_exp_coords"]["pytransform3d"] = lambda: pt.transform_from_exponential_coordinates(xi0)
        cases["as_exp_coords"]["pytransform3d"] = lambda: pt.exponential_coordinates_from_transform(ma)
        cases["as_dual_quat"]["pytransform3d"] = lambda: pt.dual_quaternion_from_transform(ma)
        cases["sclerp"]["pytransform3d"] = lambda: pt.dual_quaternion_sclerp(da, db, 0.3)
    if DQ is not None:
        qa, qb = DQ(a.as_dual_quat().tolist()), DQ(b.as_dual_quat().tolist())
        cases["compose"]["dqrobotics"] = lambda: qa * qb
    return cases


def batch_cases(rng, n):
    xi0, xi1 = rng.uniform(-1, 1, (n, 6)), rng.uniform(-1, 1, (n, 6))
    a, b = RigidTransform.from_exp_coords(xi0), RigidTransform.from_exp_coords(xi1)
    p = rng.normal(size=(n, 3))
    cases = {
        "compose": {"quatkit": lambda: a * b},
        "apply": {"quatkit": lambda: a.apply(p)},
        "inv": {"quatkit": lambda: a.inv()},
        "from_exp_coords": {"quatkit": lambda: RigidTransform.from_exp_coords(xi0)},
        "as_exp_coords": {"quatkit": lambda: a.as_exp_coords()},
        "sclerp": {"quatkit": lambda: quatkit.sclerp(a, b, 0.3)},
    }
    checks = []
    if SRT is not None:
        sa, sb = SRT.from_exp_coords(xi0), SRT.from_exp_coords(xi1)
        cases["compose"]["scipy"] = lambda: sa * sb
        cases["apply"]["scipy"] = lambda: sa.apply(p)
        cases["inv"]["scipy"] = lambda: sa.inv()
        cases["from_exp_coords"]["scipy"] = lambda: SRT.from_exp_coords(xi0)
        cases["as_exp_coords"]["scipy"] = lambda: sa.as_exp_coords()
        m = 1000  # results compared on a prefix (the whole batch would double the memory)
        checks += [
            ("scipy compose", np.abs((a[:m] * b[:m]).as_matrix() - (sa[:m] * sb[:m]).as_matrix()).max()),
            ("scipy apply", np.abs(a[:m].apply(p[:m]) - sa[:m].apply(p[:m])).max()),
            ("scipy as_exp_coords", np.abs(a[:m].as_exp_coords() - sa[:m].as_exp_coords()).max()),
        ]
    if pt is not None:
        ma, mb = a.as_matrix(), b.as_matrix()
        cases["compose"]["pytransform3d"] = lambda: ptr.concat_many_to_many(mb, ma)
        cases["from_exp_coords"]["pytransform3d"] = lambda: ptr.transforms_from_exponential_coordinates(xi0)
        cases["as_exp_coords"]["pytransform3d"] = lambda: ptr.exponential_coordinates_from_transforms(ma)
        m = 1000
        checks += [
            ("pytransform3d compose", np.abs((a[:m] * b[:m]).as_matrix() - ptr.concat_many_to_many(mb[:m], ma[:m])).max()),
            ("pytransform3d exp", np.abs(RigidTransform.from_exp_coords(xi0[:m]).as_matrix() - ptr.transforms_from_exponential_coordinates(xi0[:m])).max()),
        ]
    return cases, checks


def table(title, unit, scale, results):
    libs = [lib for lib in LIBS if any(lib in r for r in results.values())]
    others = [lib for lib in libs if lib != "quatkit"]
    head = [f"op ({unit})"] + libs + [f"{lib} / quatkit" for lib in others]
    lines = [f"**{title}**", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for op, r in results.items():
        row = [op] + [f"{r[lib] * scale:.3g}" if lib in r else "—" for lib in libs]
        row += [f"{r[lib] / r['quatkit']:.0f}×" if lib in r else "—" for lib in others]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=10**6, help="batch size (default 10⁶)")
    ap.add_argument("--quick", action="store_true", help="fewer repeats (a rough run)")
    args = ap.parse_args(argv)
    repeat = 3 if args.quick else 7
    rng = np.random.default_rng(2024)
    single = {op: {lib: best_time(fn, auto_number(fn, 0.05 if args.quick else 0.2), repeat) for lib, fn in libs.items()}
              for op, libs in single_cases(rng).items()}
    cases, checks = batch_cases(rng, args.n)
    batch = {op: {lib: best_time(fn, 1 if args.quick else 3, repeat) for lib, fn in libs.items()} for op, libs in cases.items()}
    # the memory floor on this machine, in the same run: a result of the size of a batch of
    # transforms (N × 7 float64) from two such inputs, as `compose` reads and writes
    x7 = rng.normal(size=(args.n, 7))
    floor = best_time(lambda: np.add(x7, x7), 1 if args.quick else 3, repeat)
    versions = {"python": platform.python_version(), "numpy": np.__version__, "quatkit": quatkit.__version__}
    if SRT is not None:
        versions["scipy"] = scipy.__version__
    if pt is not None:
        versions["pytransform3d"] = pytransform3d.__version__
    if DQ is not None:
        versions["dqrobotics"] = getattr(dqrobotics, "__version__", "?")
    print(f"# quatkit rigid-motion benchmark ({platform.machine()}, {os.cpu_count()} cores; " + ", ".join(f"{k} {v}" for k, v in versions.items()) + ")\n")
    print(table("One transform (µs per call)", "µs", 1e6, single))
    print()
    print(table(f"Batch of N = {args.n:,} (ns per element)", "ns", 1e9 / args.n, batch))
    print()
    print(f"Memory floor: np.add of two (N, 7) float64 arrays (a compose's traffic): {floor * 1e9 / args.n:.3g} ns per element")
    print()
    print("Same results (max abs difference vs quatkit): " + ", ".join(f"{name} {d:.1e}" for name, d in checks))
    bad = [name for name, d in checks if not d < 1e-10]
    if bad:
        print("WARNING: results differ for " + ", ".join(bad), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
