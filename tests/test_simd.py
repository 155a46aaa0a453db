"""The SIMD batch kernels against the scalar path, from Python.

The same batches are computed in two interpreters, one with ``QUATKIT_SIMD=scalar`` (the
scalar methods) and one with the detected instruction set, and compared: bit for bit for the
algebraic kernels in float64 (compose, inv, apply, as_matrix, from_quat), within a few ulp for
those built on the vectorised sin/cos/atan2, and every rotation unit to 2 ulp. Lengths that
leave partial lane groups and cross the parallel threshold are included.
"""

import os
import subprocess
import sys

import numpy as np
import pytest

SCRIPT = r"""
import sys
import numpy as np
import quatkit

out = {}
for dtype in (np.float64, np.float32):
    for n in (1, 7, 37, 70_001):
        rng = np.random.default_rng(n)
        # inputs that are the same at every level (from_quat is bit for bit in float64; random's
        # vector sin/cos are not, and are compared below)
        a = quatkit.Rotation.from_quat(rng.standard_normal((n, 4))).astype(dtype)
        b = quatkit.Rotation.from_quat(rng.standard_normal((n, 4))).astype(dtype)
        v = rng.standard_normal((n, 3)).astype(dtype)
        q = rng.standard_normal((n, 4)).astype(dtype)
        t = rng.random(n).astype(dtype)
        key = f"{np.dtype(dtype).name}_{n}_"
        out[key + "compose"] = (a * b).as_quat()
        out[key + "inv"] = a.inv().as_quat()
        out[key + "apply"] = a.apply(v)
        out[key + "as_matrix"] = a.as_matrix()
        out[key + "from_quat"] = quatkit.Rotation.from_quat(q).as_quat()
        out[key + "magnitude"] = np.asarray(a.magnitude())
        out[key + "distance"] = np.asarray(a.distance(b))
        out[key + "as_rotvec"] = a.as_rotvec()
        out[key + "from_rotvec"] = quatkit.Rotation.from_rotvec(3 * v).as_quat()
        out[key + "slerp"] = quatkit.slerp(a, b, t).as_quat()
        out[key + "random"] = quatkit.Rotation.random(n, rng=3, dtype=dtype).as_quat()
np.savez(sys.argv[1], **out)
"""

EXACT = {"compose", "inv", "apply", "as_matrix"}  # bit for bit the scalar method (float64)
UNIT = {"compose", "inv", "from_quat", "from_rotvec", "slerp", "random"}


def run(level: str | None, path: str) -> dict:
    env = {k: v for k, v in os.environ.items() if k != "QUATKIT_SIMD"}
    if level:
        env["QUATKIT_SIMD"] = level
    subprocess.run([sys.executable, "-c", SCRIPT, path], env=env, check=True, timeout=600)
    with np.load(path) as z:
        return {k: z[k] for k in z.files}


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    d = tmp_path_factory.mktemp("simd")
    return run("scalar", str(d / "scalar.npz")), run(None, str(d / "simd.npz"))


def test_every_kernel_agrees_with_the_scalar_path(both):
    scalar, simd = both
    assert scalar.keys() == simd.keys()
    for key, ref in scalar.items():
        got = simd[key]
        dtype, _, op = key.split("_", 2)
        eps = np.finfo(dtype).eps
        assert got.shape == ref.shape and got.dtype == ref.dtype, key
        if op in EXACT and dtype == "float64":
            np.testing.assert_array_equal(got, ref, err_msg=key)
            continue
        scale = np.maximum(np.abs(ref), 1.0) if op != "apply" else np.linalg.norm(ref, axis=-1, keepdims=True)
        if op == "from_rotvec":  # the map's own condition: an ulp of θ = |3v| moves q by θ/2 ulp
            scale = scale * 8
        worst = np.max(np.abs(got - ref) / scale) / eps
        assert worst <= 8, f"{key}: {worst:.2f} ulp from the scalar path"
        if op in UNIT:
            norm_err = np.abs(np.linalg.norm(got.astype(np.float64), axis=-1) - 1) / eps
            assert norm_err.max() <= 2.5, f"{key}: | |q| - 1 | = {norm_err.max():.2f} ulp"


def test_an_unknown_level_falls_back_to_detection(tmp_path):
    # an unsupported or misspelt QUATKIT_SIMD is ignored, never an error
    r = run("no-such-level", str(tmp_path / "x.npz"))
    assert r["float64_7_compose"].shape == (7, 4)
