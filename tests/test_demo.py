"""The lecture walk-through runs and every claim in it holds."""

import io
import subprocess
import sys

from quatkit import demo


def test_demo_claims_all_hold():
    out = io.StringIO()
    failed = demo.run(out)
    text = out.getvalue()
    assert failed == 0, text
    for needle in ["ij = k", "ji = -k", "Shepperd", "Lerp", "Slerp", "Kolmogorov", "renormalized()", "2 sin(θ/4)",
                   "RotationSpline: ω and dω/dt continuous", "Magnus: convergence order 4",
                   "q̂ and −q̂ are one motion", "tip = Σ_k (cos φ_k, sin φ_k, 0)", "a helix",
                   "the origin moves on the straight line", "DLB at equal weights is ScLERP's midpoint"]:
        assert needle in text
    assert "FAIL" not in text


def test_module_entry_point():
    r = subprocess.run([sys.executable, "-m", "quatkit", "version"], capture_output=True, text=True, check=True)
    assert r.stdout.strip() == __import__("quatkit").__version__
