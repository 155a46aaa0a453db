"""Instructions one single call costs, counted by callgrind (deterministic where wall time is not).

    python3 bench/single_call_instructions.py PYTHON [STATEMENT ...]

Runs each statement 2000 and 6000 times under ``valgrind --tool=callgrind`` with the
interpreter PYTHON (a venv's python with quatkit installed) and prints the difference of the
two totals divided by 4000: the instructions of one call, plus the loop's own (~900; compare
with ``r.shape``). Useful on a loaded machine, where timings of 0.1 µs calls are noise; use it
to compare two builds, e.g. the venv of an older checkout against this one.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile

SETUP = """
import numpy as np, quatkit as qk, sys
r = qk.Rotation.from_rotvec([0.3, -1.2, 2.0]); s = qk.Rotation.from_rotvec([1.0, 0.5, -0.7])
v = [1.0, 2.0, 3.0]; va = np.array(v); v4 = [0.5, 0.5, 0.5, 0.5]; m = np.eye(3)
q = qk.Quaternion(1.0, 2.0, 3.0, 4.0); p = qk.Quaternion(0.5, 1.0, -1.0, 2.0)
a = qk.RigidTransform.random(rng=1); b = qk.RigidTransform.random(rng=2)
for _ in range(int(sys.argv[1])):
    {statement}
"""

DEFAULT = ["r.shape", "r*s", "r.apply(v)", "r.apply(va)", "r.as_matrix()", "r.inv()", "q*p", "q+p",
           "qk.Rotation.from_quat(v4)", "qk.Rotation.from_rotvec(v)", "r.as_euler('ZYX')",
           "qk.Rotation.from_euler('ZYX', v)", "r.distance(s)", "qk.slerp(r, s, 0.3)",
           "qk.Rotation.from_matrix(m)"]


def total_instructions(python: str, statement: str, n: int) -> int:
    with tempfile.TemporaryDirectory() as d:
        script, out = os.path.join(d, "calls.py"), os.path.join(d, "callgrind.out")
        with open(script, "w") as f:
            f.write(SETUP.format(statement=statement))
        env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "PYTHONHASHSEED": "0"}
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", python, script, str(n)],
                       capture_output=True, check=True, env=env)
        with open(out) as f:
            return int(re.search(r"^summary:\s+(\d+)", f.read(), re.M).group(1))


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__)
        return 2
    python, statements = argv[0], argv[1:] or DEFAULT
    for statement in statements:
        a, b = total_instructions(python, statement, 2000), total_instructions(python, statement, 6000)
        print(f"{statement:36s} {(b - a) / 4000:8.0f} instructions a call")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
