"""Helpers for test_hostile.py and test_fuzz.py: running a case in a fresh interpreter,
telling an ordinary exception from a panic, and measuring how far a Rotation is from unit."""

import json
import os
import re
import subprocess
import sys
import textwrap

import numpy as np

from quatkit import Quaternion, Rotation

# The address-space cap of the child interpreters: far above what any sane case needs, far
# below the 32 GiB … 32 TiB the huge cases ask for, so that "too big to allocate" fails the
# same way (MemoryError) on every machine, whatever its RAM and overcommit policy.
CHILD_ADDRESS_SPACE = 16 * 2**30

_CHILD_PRELUDE = """\
import json, sys
try:
    import resource
    resource.setrlimit(resource.RLIMIT_AS, ({limit}, {limit}))
except (ImportError, ValueError, OSError):
    pass
import numpy as np
import quatkit
from quatkit import Quaternion, Rotation

def _flatten_arrays(x):
    if isinstance(x, np.ndarray):
        return [x]
    if isinstance(x, (tuple, list)):
        return [a for item in x for a in _flatten_arrays(item)]
    return []

def _snapshot(obj):
    if isinstance(obj, Rotation):
        return np.array(obj.as_quat(), copy=True)
    return np.array(obj.components, copy=True)

def _churn_heap(n):
    # allocate and fill buffers of the sizes just released, so that a dangling pointer
    # reads someone else's data (or faults) instead of the stale values
    return [np.full(max(int(n), 1), 7.0) for _ in range(4)] + [np.full((max(int(n) // 4, 1), 4), -3.0) for _ in range(4)]

def _report(**kw):
    print("RESULT " + json.dumps(kw))
"""

_GUARDED = """\
try:
    _value = ({expr})
except BaseException as _e:
    _report(raised=type(_e).__name__, is_exception=isinstance(_e, Exception), message=str(_e)[:3000])
else:
    try:
        _shown = repr(_value)[:500]
    except BaseException as _e:
        _shown = ("<a " + type(_value).__name__ + " whose repr raised " + type(_e).__name__ + ": " + str(_e) + ">")[:500]
    _report(raised=None, value=_shown)
"""


class ChildResult:
    """What a child interpreter did: exit code, stderr, and the dict it reported (if any)."""

    def __init__(self, proc):
        self.returncode = proc.returncode
        self.stdout = proc.stdout
        self.stderr = proc.stderr
        self.report = None
        for line in proc.stdout.splitlines():
            if line.startswith("RESULT "):
                self.report = json.loads(line[len("RESULT "):])

    def describe(self):
        tail = self.stderr.strip().splitlines()[-12:]
        return f"exit code {self.returncode}; report {self.report}; stderr tail:\n" + "\n".join(tail)

    def assert_survived(self):
        """Exit 0, no Rust panic, a report line: the interpreter lived through the case."""
        assert self.returncode == 0, "the interpreter did not survive: " + self.describe()
        assert "panicked" not in self.stderr, "a Rust panic: " + self.describe()
        assert "PanicException" not in self.stderr, "a PanicException: " + self.describe()
        assert self.report is not None, "no report from the child: " + self.describe()


def run_child(body, *, setup="", timeout=300, limit=CHILD_ADDRESS_SPACE):
    """Runs ``setup`` then ``body`` in a fresh interpreter (quatkit imported, address space capped)."""
    code = _CHILD_PRELUDE.format(limit=int(limit)) + textwrap.dedent(setup) + "\n" + textwrap.dedent(body)
    env = dict(os.environ)
    env["RUST_BACKTRACE"] = "0"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout, env=env)
    return ChildResult(proc)


def run_guarded(expr, *, setup="", timeout=300):
    """Evaluates ``expr`` in a child; reports the exception it raised (if any) by type name."""
    return run_child(_GUARDED.format(expr=expr), setup=setup, timeout=timeout)


# ---------------------------------------------------------------------------------------
# Exceptions


def assert_ordinary_exception(e):
    """An ``Exception`` subclass (pyo3's PanicException derives from BaseException) and not a
    SystemError (a C-API misuse: an error return without an exception, say)."""
    assert isinstance(e, Exception), f"{type(e).__module__}.{type(e).__name__} is not an Exception: {e!r}"
    assert type(e).__name__ != "PanicException", f"a Rust panic reached Python: {e!r}"
    assert not isinstance(e, SystemError), f"SystemError (a binding bug): {e!r}"


def call_guarded(f, *args, **kwargs):
    """``(True, value)`` or ``(False, exception)``; anything but an ordinary exception fails."""
    try:
        return True, f(*args, **kwargs)
    except BaseException as e:  # noqa: B036 - the point is to see what escapes
        assert_ordinary_exception(e)
        return False, e


# ---------------------------------------------------------------------------------------
# Unit quaternions


def norm_error_ulps(quats, dtype):
    """max |‖q‖ − 1| over the last axis, in units of eps of ``dtype``, the norm taken in more
    precision than the data (long double where it is wider than float64)."""
    q = np.asarray(quats)
    wide = np.longdouble if np.finfo(np.longdouble).eps < np.finfo(np.float64).eps / 100 else np.float64
    if q.size == 0:
        return 0.0
    qq = q.astype(wide)
    n = np.sqrt(np.sum(qq * qq, axis=-1))
    err = np.abs(n - 1)
    if np.any(np.isnan(err)):
        return float("nan")
    return float(np.max(err) / wide(np.finfo(dtype).eps))


def assert_unit_rotation(r, ulps=2.0, what="rotation"):
    """``r`` is a Rotation of float64/float32 whose quaternions are unit to ``ulps`` of its dtype."""
    assert isinstance(r, Rotation), f"{what}: expected a Rotation, got {type(r).__name__}"
    assert r.dtype in (np.float64, np.float32), f"{what}: dtype {r.dtype}"
    q = r.as_quat()
    assert q.dtype == r.dtype, f"{what}: as_quat dtype {q.dtype} for a {r.dtype} rotation"
    assert q.shape == tuple(r.shape) + (4,), f"{what}: as_quat shape {q.shape} for shape {r.shape}"
    assert not np.any(np.isnan(q)), f"{what}: NaN in the stored quaternions {q.ravel()[:8]}"
    e = norm_error_ulps(q, r.dtype)
    if e > ulps:
        flat = q.reshape(-1, 4)
        qq = flat.astype(np.longdouble)
        worst = int(np.argmax(np.abs(np.sqrt(np.sum(qq * qq, axis=-1)) - 1)))
        raise AssertionError(f"{what}: | |q| - 1 | = {e:.3g} ulp of {r.dtype} > {ulps} (element {worst}: {flat[worst]!r})")


def has_nan(x):
    """NaN anywhere in a returned value (arrays, scalars, Quaternion, Rotation, tuples)."""
    if isinstance(x, Rotation):
        return bool(np.any(np.isnan(x.as_quat())))
    if isinstance(x, Quaternion):
        return bool(np.any(np.isnan(x.components)))
    if isinstance(x, (tuple, list)):
        return any(has_nan(v) for v in x)
    if isinstance(x, (bool, np.bool_)):
        return False
    if isinstance(x, (float, complex, np.floating, np.complexfloating)):
        return bool(np.isnan(x))
    if isinstance(x, np.ndarray) and x.dtype.kind in "fc":
        return bool(np.any(np.isnan(x)))
    return False


# ---------------------------------------------------------------------------------------
# Messages


def long_digit_run(msg, limit=25):
    """The first run of more than ``limit`` digits in ``msg`` (a float printed in full), or None."""
    m = re.search(r"\d{%d,}" % (limit + 1), msg)
    return m.group(0) if m else None


def doubled_prefix(msg):
    """A context said twice: ``"normalized: normalize:"``, ``"lerp: lerp (…"``,
    ``"from_matrix: from_matrix_orthogonalized:"`` — a word before a colon followed by a word
    that extends it or that it extends. Returns the offending text or None."""
    for m in re.finditer(r"([A-Za-z_][\w]*): ([A-Za-z_][\w]*)", msg):
        a, b = m.group(1).lower(), m.group(2).lower()
        if min(len(a), len(b)) >= 3 and (a.startswith(b) or b.startswith(a)):
            return m.group(0)
    return None
