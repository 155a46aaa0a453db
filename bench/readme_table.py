"""Rewrites README.md's performance section from the results of the last ``make bench``.

Reads ``bench/results/python.json`` (written by ``bench_python.py``) and criterion's estimates
under ``target/criterion/<group>/<library>/new/estimates.json`` (written by ``cargo bench -p
quatkit --bench core``), and replaces the text between the ``<!-- perf-table:start -->`` and
``<!-- perf-table:end -->`` markers of README.md with

* the Python table: single calls (µs) and batches (ns per element) of quatkit beside scipy,
  numpy-quaternion and quaternionic, each batch also as a multiple of ``np.add`` on the same
  number of (N, 4) float64 rows, the memory-traffic reference of the same run;
* the Rust table: criterion's median (ns per element) of quatkit, glam and nalgebra for every
  group (``_x256``: 256 distinct inputs per iteration; ``batch_*_100k``: 10⁵ elements);
* the machine and versions it ran on.

Nothing is measured here: a missing result is shown as "—", and a README without the markers
is an error (the section is not invented elsewhere).
"""

from __future__ import annotations

import json
import os
import pathlib
import platform
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
START, END = "<!-- perf-table:start -->", "<!-- perf-table:end -->"
PY_LIBS = ["quatkit", "scipy", "numpy-quaternion", "quaternionic"]
RUST_LIBS = ["quatkit", "glam", "nalgebra"]


def machine() -> str:
    """The CPU model, core count and operating system of this machine."""
    model = platform.processor() or platform.machine()
    try:
        for line in open("/proc/cpuinfo", encoding="utf-8"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def number(x: float | None, digits: int = 3) -> str:
    if x is None:
        return "—"
    return f"{x:.{digits}g}" if x < 100 else f"{x:.0f}"


def python_table(res: dict) -> list[str]:
    n = res["n"]
    ref = res.get("reference_s", {}).get("np.add")
    libs = [lib for lib in PY_LIBS if any(lib in r for r in res["batch_s"].values()) or any(lib in r for r in res["single_s"].values())]
    out = ["**Python, single calls** (µs per call; in brackets: the other library's time / quatkit's)", ""]
    out += ["| op | " + " | ".join(libs) + " |", "|---|" + "---|" * len(libs)]
    for op, r in res["single_s"].items():
        q = r.get("quatkit")
        cells = []
        for lib in libs:
            t = r.get(lib)
            cell = number(t * 1e6 if t is not None else None)
            if lib != "quatkit" and t is not None and q:
                cell += f" ({t / q:.0f}×)"
            cells.append(cell)
        out.append(f"| {op} | " + " | ".join(cells) + " |")
    add = f"; `np.add` of two ({n:,}, 4) float64 arrays: {ref * 1e9 / n:.2f} ns per row" if ref else ""
    out += ["", f"**Python, batches of N = {n:,}** (ns per element{add}; quatkit's time in `np.add`s in brackets)", ""]
    out += ["| op | " + " | ".join(libs) + " |", "|---|" + "---|" * len(libs)]
    for op, r in res["batch_s"].items():
        cells = []
        for lib in libs:
            t = r.get(lib)
            cell = number(t * 1e9 / n if t is not None else None)
            if lib == "quatkit" and t is not None and ref:
                cell += f" ({t / ref:.2f}×)"
            cells.append(cell)
        out.append(f"| {op} | " + " | ".join(cells) + " |")
    return out


def per_element(group: str) -> int:
    if group.endswith("_x256"):
        return 256
    if group.endswith("_100k"):
        return 100_000
    return 1


def rust_table(criterion: pathlib.Path) -> list[str]:
    rows = []
    for group in sorted(p.name for p in criterion.iterdir() if p.is_dir() and p.name != "report"):
        times = {}
        for lib_dir in sorted((criterion / group).iterdir()):
            est = lib_dir / "new" / "estimates.json"
            if est.is_file():
                times[lib_dir.name] = json.loads(est.read_text())["median"]["point_estimate"] / per_element(group)
        if times:
            rows.append((group, times))
    if not rows:
        return ["**Rust**: no criterion results (run `cargo bench -p quatkit --bench core`)."]
    extra = sorted({lib for _, t in rows for lib in t} - set(RUST_LIBS))
    libs = RUST_LIBS + extra
    out = ["**Rust, criterion** (median ns per element; `_x256`: 256 distinct inputs per iteration, "
           "`batch_*_100k`: 10⁵ elements, `quatkit_batch*`: the batch kernels on 2 / 1 thread(s) and at the scalar level)", ""]
    out += ["| group | " + " | ".join(libs) + " |", "|---|" + "---|" * len(libs)]
    for group, t in rows:
        out.append(f"| {group} | " + " | ".join(number(t.get(lib)) for lib in libs) + " |")
    return out


def main() -> int:
    readme = ROOT / "README.md"
    text = readme.read_text(encoding="utf-8")
    if START not in text or END not in text:
        print(f"README.md has no {START} … {END} section", file=sys.stderr)
        return 1
    py = ROOT / "bench" / "results" / "python.json"
    lines = [START, ""]
    if py.is_file():
        res = json.loads(py.read_text())
        versions = ", ".join(f"{k} {v}" for k, v in res["versions"].items())
        lines += [f"Measured by `make bench` on {machine()} ({versions}); one run, each figure the best of its repeats.", ""]
        lines += python_table(res)
    else:
        lines += ["**Python**: no results (run `bench/bench_python.py`)."]
    lines.append("")
    lines += rust_table(ROOT / "target" / "criterion") if (ROOT / "target" / "criterion").is_dir() else ["**Rust**: no criterion results."]
    lines += ["", END]
    head, rest = text.split(START, 1)
    _, tail = rest.split(END, 1)
    readme.write_text(head + "\n".join(lines) + tail, encoding="utf-8")
    print(f"README.md: performance section rewritten ({len(lines)} lines)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
