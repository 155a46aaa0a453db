#!/usr/bin/env python3
"""Deterministic generator of high-precision test vectors for quatkit.

Writes ``testdata/vectors.json`` (see ``testdata/README.md`` for the format).

Conventions (must match the library):

* quaternions are scalar first ``[w, x, y, z]`` with Hamilton algebra
  (``i*j = k``);
* rotations are active, ``p' = q p q*``;
* the rotation matrix of a unit quaternion is stored row-major (9 numbers);
* a rotation vector ``v = theta * k`` maps to ``q = [cos(theta/2), sin(theta/2) k]``.

Precision model: every *input* stored in the file is an IEEE double.  Every
*reference output* is computed with mpmath at ``mp.dps = 60`` from those exact
double inputs (``mpf(float)`` is exact), rounded to the nearest double for
field ``X``, and the rounding residual is stored as
``X_lo = double(exact - X)``, so that a consumer can compute its error as
``(computed - X) - X_lo`` with sub-ulp accuracy.

Only mpmath and the Python standard library are used.  All randomness comes
from a ``random.Random(SEED)`` stream; every non-trivial transformation of the
random numbers (logarithms, cosines, ...) is done in mpmath, which is pure
Python, so the output is byte-for-byte reproducible (it does not depend on
the platform libm).

Usage::

    python3 tools/gen_testdata.py            # generate + self-check
    python3 tools/gen_testdata.py --check    # only validate the existing file
"""

import argparse
import hashlib
import json
import os
import random
import sys
import time

import mpmath
from mpmath import mp, mpf

DPS = 60
SEED = 20250917
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_OUT = os.path.join(os.path.dirname(HERE), "testdata", "vectors.json")

mp.dps = DPS

ZERO = mpf(0)
ONE = mpf(1)
PI_D = None  # float nearest to pi, set in _init_constants()


# ---------------------------------------------------------------------------
# Exact double rounding
# ---------------------------------------------------------------------------

def to_double(x):
    """Round an mpf to the nearest IEEE double (ties to even), correctly.

    ``float(mpf)`` in mpmath rounds to 53 bits first and then calls
    ``math.ldexp``, which double-rounds in the subnormal range.  Instead we
    use Python's ``int / int`` true division (and ``float(int)``), which are
    correctly rounded over the whole double range including subnormals.
    Raises ``OverflowError`` instead of producing infinities.
    """
    if not isinstance(x, mpf):
        x = mpf(x)        # (an mpf is used as is: no rounding to mp.prec)
    sign, man, exp, _bc = x._mpf_
    if not man:
        if x == 0:
            return 0.0
        raise ValueError("non-finite value %r" % (x,))
    if exp >= 0:
        f = float(man << exp)
    else:
        f = man / (1 << -exp)
    return -f if sign else f


def split(x):
    """Return ``(hi, lo)``: hi = nearest double of x, lo = double(x - hi)."""
    if not isinstance(x, mpf):
        x = mpf(x)
    hi = to_double(x)
    lo = to_double(x - mpf(hi))  # exact subtraction at 60 digits
    return hi, lo


def put(entry, name, value):
    """Store a reference output (scalar or vector) as ``name`` and ``name_lo``."""
    if isinstance(value, (list, tuple)):
        pairs = [split(c) for c in value]
        entry[name] = [p[0] for p in pairs]
        entry[name + "_lo"] = [p[1] for p in pairs]
    else:
        entry[name], entry[name + "_lo"] = split(value)


def dbl(vec):
    """Round a sequence of mpf to a list of doubles."""
    return [to_double(c) for c in vec]


def mpv(vec):
    """Convert a sequence of doubles to mpf exactly."""
    return tuple(mpf(float(c)) for c in vec)


def _init_constants():
    global PI_D
    PI_D = to_double(mp.pi)
    assert PI_D == 3.141592653589793


# ---------------------------------------------------------------------------
# Quaternion / rotation helpers (all in mpmath at the working precision)
# ---------------------------------------------------------------------------

def qmul(a, b):
    """Hamilton product a*b of quaternions [w, x, y, z] (i*j = k)."""
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return (a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0)


def qconj(q):
    """Conjugate [w, -x, -y, -z]."""
    return (q[0], -q[1], -q[2], -q[3])


def qneg(q):
    """Negation -q (the same rotation)."""
    return tuple(-c for c in q)


def vnorm(v):
    """Euclidean norm of a vector of any length (no overflow in mpmath)."""
    return mp.sqrt(mp.fsum(c * c for c in v))


def qnormalize(q):
    """q / |q|."""
    n = vnorm(q)
    if n == 0:
        raise ZeroDivisionError("zero quaternion")
    return tuple(c / n for c in q)


def qdot(a, b):
    """4D dot product."""
    return mp.fsum(x * y for x, y in zip(a, b))


def qexp(q):
    """Quaternion exponential e^q = e^w [cos|v|, sin|v| v/|v|]."""
    w, v = q[0], q[1:]
    ew = mp.exp(w)
    n = vnorm(v)
    if n == 0:
        return (ew, ZERO, ZERO, ZERO)
    s = ew * mp.sin(n) / n
    return (ew * mp.cos(n), s * v[0], s * v[1], s * v[2])


def qlog(q):
    """Principal quaternion logarithm [ln|q|, atan2(|v|, w) v/|v|].

    Undefined (branch ambiguity) for negative real q, which is rejected."""
    w, v = q[0], q[1:]
    n = vnorm(v)
    r = vnorm(q)
    if n == 0:
        if w <= 0:
            raise ValueError("log of a non-positive real quaternion")
        return (mp.log(w), ZERO, ZERO, ZERO)
    s = mp.atan2(n, w) / n
    return (mp.log(r), s * v[0], s * v[1], s * v[2])


def rotmat(q):
    """Row-major 3x3 rotation matrix (9 entries) of a UNIT quaternion q."""
    s, x, y, z = q
    return (1 - 2 * (y * y + z * z), 2 * (x * y - s * z), 2 * (x * z + s * y),
            2 * (x * y + s * z), 1 - 2 * (x * x + z * z), 2 * (y * z - s * x),
            2 * (x * z - s * y), 2 * (y * z + s * x), 1 - 2 * (x * x + y * y))


def matvec(m, p):
    """Row-major 3x3 matrix times 3-vector."""
    return tuple(m[3 * i] * p[0] + m[3 * i + 1] * p[1] + m[3 * i + 2] * p[2]
                 for i in range(3))


def rotate(q, p):
    """Active rotation of point p by the rotation of q (normalised first)."""
    return matvec(rotmat(qnormalize(q)), p)


def quat_axis_angle(axis, theta):
    """q = [cos(theta/2), sin(theta/2) axis/|axis|] (axis need not be unit)."""
    n = vnorm(axis)
    h = theta / 2
    s = mp.sin(h) / n
    return (mp.cos(h), s * axis[0], s * axis[1], s * axis[2])


def rotvec_to_quat(v):
    """Unit quaternion of rotation vector v: [cos(t/2), sin(t/2) v/t], t=|v|."""
    t = vnorm(v)
    if t == 0:
        return (ONE, ZERO, ZERO, ZERO)
    s = mp.sin(t / 2) / t
    return (mp.cos(t / 2), s * v[0], s * v[1], s * v[2])


def quat_to_rotvec(q):
    """Shortest rotation vector (|v| <= pi) of the rotation of q.

    q is normalised and flipped to w >= 0 (q and -q are the same rotation),
    then v = 2 atan2(|u|, w) u/|u|."""
    q = qnormalize(q)
    if q[0] < 0:
        q = qneg(q)
    w, u = q[0], q[1:]
    n = vnorm(u)
    if n == 0:
        return (ZERO, ZERO, ZERO)
    s = 2 * mp.atan2(n, w) / n
    return (s * u[0], s * u[1], s * u[2])


def canonical_sign(q, zero_tol=None):
    """Flip q so that w >= 0; if w == 0 make the first nonzero component > 0.

    With ``zero_tol``, components with |c| < zero_tol (numerical noise of an
    iterative eigen-solver for components that are exactly zero) are set to 0
    first."""
    if zero_tol is not None:
        q = tuple(ZERO if abs(c) < zero_tol else c for c in q)
    for c in q:
        if c != 0:
            return qneg(q) if c < 0 else q
    raise ZeroDivisionError("zero quaternion")


def bar_itzhack_K(m):
    """Symmetric 4x4 K with q^T K q = trace(R(q)^T M) for unit q = [w,x,y,z].

    (4x Bar-Itzhack's matrix.)  Its eigenvector of the largest eigenvalue is
    the quaternion of the rotation maximising trace(R^T M), i.e. the rotation
    nearest to M in the Frobenius norm = the orthogonal polar factor of M
    whenever det M > 0."""
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = m
    rows = [[m00 + m11 + m22, m21 - m12, m02 - m20, m10 - m01],
            [m21 - m12, m00 - m11 - m22, m01 + m10, m02 + m20],
            [m02 - m20, m01 + m10, -m00 + m11 - m22, m12 + m21],
            [m10 - m01, m02 + m20, m12 + m21, -m00 - m11 + m22]]
    return mp.matrix(rows)


def matrix_to_quat_polar(m):
    """Quaternion (w >= 0) of the orthogonal polar factor of a near-rotation m.

    Top eigenvector of ``bar_itzhack_K(m)`` via ``mp.eigsy``; the eigen
    residual and the spectral gap are verified."""
    K = bar_itzhack_K(m)
    E, Q = mp.eigsy(K)
    i = max(range(4), key=lambda j: E[j])
    lam = E[i]
    q = qnormalize([Q[r, i] for r in range(4)])
    others = sorted(E[j] for j in range(4) if j != i)
    if not lam - others[-1] > 1:
        raise ArithmeticError("eigenvalue gap too small: not a near-rotation")
    res = max(abs(mp.fsum(K[r, c] * q[c] for c in range(4)) - lam * q[r])
              for r in range(4))
    if res > mpf(10) ** (-(DPS - 8)):
        raise ArithmeticError("eigen residual too large: %s" % res)
    return canonical_sign(q, zero_tol=mpf(10) ** (-45))


def polar_factor_svd(m):
    """Orthogonal polar factor U V^T of a 3x3 row-major m via mp.svd_r
    (independent cross-check of ``matrix_to_quat_polar``)."""
    A = mp.matrix([[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]])
    U, _S, V = mp.svd_r(A)  # A = U diag(S) V  (V is already V^T)
    P = U * V
    return tuple(P[i, j] for i in range(3) for j in range(3))


def slerp_ref(q0, q1, h):
    """Short-path slerp: normalise q0, q1; flip q1 if dot < 0;
    q = (q1 q0*)^h q0 evaluated as exp(h log(q1 q0*)) q0."""
    q0 = qnormalize(q0)
    q1 = qnormalize(q1)
    if qdot(q0, q1) < 0:
        q1 = qneg(q1)
    r = qmul(q1, qconj(q0))
    # r is unit with w_r = dot(q0, q1) >= 0; log r is pure (ln|r| = 0).
    n = vnorm(r[1:])
    if n == 0:
        return q0
    s = h * mp.atan2(n, r[0]) / n
    lr = (ZERO, s * r[1], s * r[2], s * r[3])
    return qmul(qexp(lr), q0)


def angle_between_ref(q0, q1):
    """Geodesic rotation angle in [0, pi] between the rotations of q0 and q1:
    2 atan2(|v_r|, |w_r|) with r = q1 q0* (both normalised)."""
    r = qmul(qnormalize(q1), qconj(qnormalize(q0)))
    return 2 * mp.atan2(vnorm(r[1:]), abs(r[0]))


# ---------------------------------------------------------------------------
# Deterministic random sampling (random.Random + mpmath only)
# ---------------------------------------------------------------------------

class Sampler:
    """Random numbers from random.Random(seed), transformed in mpmath."""

    def __init__(self, seed):
        self.rng = random.Random(seed)

    def random(self):
        """Uniform double in [0, 1)."""
        return self.rng.random()

    def uniform(self, a, b):
        """Uniform mpf in [a, b)."""
        a = mpf(a)
        return a + (mpf(b) - a) * mpf(self.rng.random())

    def choice(self, seq):
        return seq[self.rng.randrange(len(seq))]

    def sign(self):
        return ONE if self.rng.random() < 0.5 else -ONE

    def gauss(self):
        """Standard normal deviate (Box-Muller, evaluated in mpmath)."""
        u1 = mpf(1.0 - self.rng.random())  # in (0, 1]
        u2 = mpf(self.rng.random())
        return mp.sqrt(-2 * mp.log(u1)) * mp.cos(2 * mp.pi * u2)

    def log_uniform(self, lo, hi):
        """Log-uniform mpf in [lo, hi]."""
        return mp.exp(self.uniform(mp.log(mpf(lo)), mp.log(mpf(hi))))

    def pow10(self, lo, hi):
        """10**U(lo, hi)."""
        return mpf(10) ** self.uniform(lo, hi)

    def direction(self, n=3):
        """Uniformly distributed unit vector in R^n (normalised Gaussians)."""
        while True:
            g = [self.gauss() for _ in range(n)]
            r = vnorm(g)
            if r > mpf("1e-6"):
                return tuple(c / r for c in g)

    def unit_quat(self):
        """Uniform random unit quaternion (normalised 4 Gaussians), in mp."""
        return self.direction(4)

    def near_pi(self, dlo=1e-12, dhi=1e-2):
        """pi - delta with delta log-uniform in [dlo, dhi]."""
        return mp.pi - self.log_uniform(dlo, dhi)


def rounded_unit_quat(S):
    """A random unit quaternion rounded to doubles: (double list, exact mp)."""
    qd = dbl(S.unit_quat())
    return qd, mpv(qd)


def rel_rotation(S, theta):
    """Unit quaternion of a rotation by theta about a random axis (in mp)."""
    return quat_axis_angle(S.direction(), theta)


HURWITZ = ([(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)] +
           [(a * 0.5, b * 0.5, c * 0.5, d * 0.5)
            for a in (1, -1) for b in (1, -1) for c in (1, -1) for d in (1, -1)])
BASIS = [(1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0),
         (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0)]


# ---------------------------------------------------------------------------
# Reference functions: inputs (doubles) -> dict of exact mp outputs.
# Used both for generation and for re-verification in --check.
# ---------------------------------------------------------------------------

REFERENCE = {
    "hamilton": (("a", "b"), lambda e: {"ab": ham_exact(e["a"], e["b"])}),
    "norm": (("q",), lambda e: {"norm": vnorm(mpv(e["q"]))}),
    "exp": (("q",), lambda e: {"exp": qexp(mpv(e["q"]))}),
    "ln": (("q",), lambda e: {"ln": qlog(mpv(e["q"]))}),
    "axis_angle": (("axis", "angle"), lambda e: {
        "q": quat_axis_angle(mpv(e["axis"]), mpf(e["angle"]))}),
    "quat_to_matrix": (("q",), lambda e: {
        "m": rotmat(qnormalize(mpv(e["q"])))}),
    "matrix_to_quat": (("m",), lambda e: {
        "q": matrix_to_quat_polar(mpv(e["m"]))}),
    "rotvec_exp": (("v",), lambda e: {"q": rotvec_to_quat(mpv(e["v"]))}),
    "rotvec_log": (("q",), lambda e: {"v": quat_to_rotvec(mpv(e["q"]))}),
    "slerp": (("q0", "q1", "h"), lambda e: {
        "q": slerp_ref(mpv(e["q0"]), mpv(e["q1"]), mpf(e["h"]))}),
    "angle_between": (("q0", "q1"), lambda e: {
        "angle": angle_between_ref(mpv(e["q0"]), mpv(e["q1"]))}),
    "apply": (("q", "p"), lambda e: {
        "p_rot": rotate(mpv(e["q"]), mpv(e["p"]))}),
}


def ham_exact(a, b):
    """Hamilton product of double quaternions, computed exactly (the four
    106-bit products are summed at 2400 bits, enough for any exponent spread
    that occurs here) and then returned as mpf."""
    with mp.workprec(2400):
        return qmul(mpv(a), mpv(b))


GUARD_DPS = DPS + 30


def reconcile(x60, x90):
    """Validate a 60-digit reference value against a 90-digit recomputation.

    Each component must agree to 30 significant digits, except components
    that are zero in exact arithmetic: at 60 digits those come out as
    cancellation noise (|x| ~ 1e-62 relative to the output's scale) which
    shrinks to ~1e-92 at 90 digits; they are stored as exact 0.  Anything
    else is a precision failure and aborts the generation."""
    vec = isinstance(x60, (list, tuple))
    a = list(x60) if vec else [x60]
    b = list(x90) if vec else [x90]
    scale = max([abs(c) for c in b] + [ONE if not vec else ZERO])
    out = []
    for c60, c90 in zip(a, b):
        d = abs(c60 - c90)
        if d <= mpf("1e-30") * abs(c90):
            out.append(c60)
        elif abs(c60) < mpf("1e-45") * scale and abs(c90) < mpf("1e-75") * scale:
            out.append(ZERO)
        else:
            raise ArithmeticError("60-digit result not confirmed at 90 digits: "
                                  "%s vs %s" % (c60, c90))
    return tuple(out) if vec else out[0]


def make_entry(section, inputs):
    """Build one JSON entry: the double inputs followed by X / X_lo outputs.

    The reference is evaluated at ``DPS`` digits and confirmed at
    ``GUARD_DPS`` digits (see ``reconcile``)."""
    names, fn = REFERENCE[section]
    entry = {}
    for k in names:
        v = inputs[k]
        entry[k] = [float(c) for c in v] if isinstance(v, (list, tuple)) else float(v)
    with mp.workdps(DPS):
        ref = fn(entry)
    with mp.workdps(GUARD_DPS):
        guard = fn(entry)
    for k, val in ref.items():
        put(entry, k, reconcile(val, guard[k]))
    return entry


# ---------------------------------------------------------------------------
# Section generators.  Each returns (entries, subsets) where subsets is a list
# of [label, start, stop) index ranges documenting how the cases were drawn.
# ---------------------------------------------------------------------------

class Section:
    """Accumulates entries of one section with labelled index ranges."""

    def __init__(self, name):
        self.name = name
        self.entries = []
        self.subsets = []

    def add(self, label, inputs_iter):
        start = len(self.entries)
        for inputs in inputs_iter:
            self.entries.append(make_entry(self.name, inputs))
        self.subsets.append([label, start, len(self.entries)])


def gen_hamilton(S, n=500):
    sec = Section("hamilton")
    sec.add("basis_products", ({"a": a, "b": b} for a in BASIS for b in BASIS))

    def mixed():
        kind = S.rng.randrange(4)
        if kind == 0:   # unit
            return dbl(S.unit_quat())
        if kind == 1:   # common scale
            s = S.pow10(-50, 50)
            return dbl([S.gauss() * s for _ in range(4)])
        if kind == 2:   # independent per-component magnitudes
            return dbl([S.sign() * S.pow10(-20, 20) for _ in range(4)])
        q = [S.gauss() * S.pow10(-3, 3) for _ in range(4)]   # with zeros
        for i in range(4):
            if S.random() < 0.4:
                q[i] = ZERO
        return dbl(q)

    rest = n - len(sec.entries)
    sec.add("random_mixed_magnitude", ({"a": mixed(), "b": mixed()} for _ in range(rest)))
    return sec


def gen_norm(S, n_random=200):
    sec = Section("norm")
    edge = [(1e200, 1e200, 0.0, 0.0), (1e-200, 0.0, 0.0, 0.0),
            (1e-310, 0.0, 0.0, 0.0), (1e300, 1e300, 1e300, 1e300),
            (3.0, 4.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1e-320),
            (0.0, 0.0, 0.0, 0.0), (1.0, 1.0, 1.0, 1.0), (-1.0, 2.0, -2.0, 4.0),
            (5e-324, 5e-324, 5e-324, 5e-324), (1e-160, 1e-160, 1e-160, 1e-160),
            (1e-300, -1e-300, 1e-300, -1e-300), (1.7e308, 0.0, 0.0, 0.0),
            (1e308, 1e308, 0.0, 0.0), (8e307, -8e307, 8e307, -8e307),
            (1e300, 1.0, 1e-300, 0.0), (1e154, 1e154, 1e154, 1e154),
            (2.2250738585072014e-308, 0.0, 2.2250738585072014e-308, 0.0)]
    sec.add("edge_cases", ({"q": list(q)} for q in edge))
    half = n_random // 2

    def common_scale():
        s = S.pow10(-300, 300)
        return dbl([S.gauss() * s for _ in range(4)])

    def independent():
        return dbl([S.sign() * S.pow10(-300, 300) for _ in range(4)])

    sec.add("random_common_scale_1e-300_1e300", ({"q": common_scale()} for _ in range(half)))
    sec.add("random_independent_exponents", ({"q": independent()} for _ in range(n_random - half)))
    return sec


def gen_exp(S, n=400):
    sec = Section("exp")
    real = [[2.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0, 0.0], [-5.0, 0.0, 0.0, 0.0], [5.0, 0.0, 0.0, 0.0]]
    real += [[to_double(S.uniform(-5, 5)), 0.0, 0.0, 0.0] for _ in range(14)]
    sec.add("real", ({"q": q} for q in real))

    def with_vnorm(t):
        w = S.uniform(-5, 5)
        d = S.direction()
        return {"q": [to_double(w)] + dbl([t * c for c in d])}

    sec.add("tiny_vector_1e-300_1e-5",
            (with_vnorm(S.log_uniform(1e-300, 1e-5)) for _ in range(100)))
    sec.add("vnorm_near_pi",
            (with_vnorm(mp.pi + S.sign() * S.log_uniform(1e-15, 1e-2)) for _ in range(60)))
    sec.add("pure_vector", ({"q": [0.0] + dbl([S.uniform(0, 4) * c for c in S.direction()])}
                            for _ in range(10)))
    rest = n - len(sec.entries)
    sec.add("general_w_-5_5_vnorm_0_12",
            (with_vnorm(S.uniform(0, 12)) for _ in range(rest)))
    return sec


def gen_ln(S, n=400):
    sec = Section("ln")
    pos = [[2.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.5, 0.0, 0.0, 0.0],
           [10.0, 0.0, 0.0, 0.0], [1e-300, 0.0, 0.0, 0.0], [1e300, 0.0, 0.0, 0.0]]
    pos += [[to_double(S.pow10(-300, 300)), 0.0, 0.0, 0.0] for _ in range(14)]
    sec.add("positive_real", ({"q": q} for q in pos))

    def make(w, t):
        return {"q": [to_double(w)] + dbl([t * c for c in S.direction()])}

    sec.add("tiny_vector_w_positive",
            (make(S.pow10(-3, 3), S.log_uniform(1e-300, 1e-5)) for _ in range(50)))
    sec.add("tiny_vector_w_negative",
            (make(-S.pow10(-3, 3), S.log_uniform(1e-300, 1e-5)) for _ in range(30)))
    sec.add("unit_rounded", ({"q": rounded_unit_quat(S)[0]} for _ in range(50)))
    sec.add("pure_vector_w_0",
            ({"q": [0.0] + dbl([S.pow10(-3, 3) * c for c in S.direction()])} for _ in range(10)))

    def w_negative():
        q = S.unit_quat()
        s = S.pow10(-5, 5)
        return {"q": dbl([-abs(q[0]) * s] + [c * s for c in q[1:]])}

    sec.add("w_negative_nonunit", (w_negative() for _ in range(60)))

    def general():
        s = S.pow10(-10, 10)
        return {"q": dbl([c * s for c in S.unit_quat()])}

    rest = n - len(sec.entries)
    sec.add("general_nonunit", (general() for _ in range(rest)))
    return sec


def gen_axis_angle(S, n=300):
    sec = Section("axis_angle")
    two_pi = to_double(2 * mp.pi)
    specials = [0.0, PI_D, -PI_D, two_pi, -two_pi, to_double(mp.pi / 2),
                to_double(-mp.pi / 2), 1e-300, -1e-300, 5e-324]
    axes = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, -3.0], [1.0, 1.0, 1.0]]
    sec.add("special_angles_coordinate_axes",
            ({"axis": a, "angle": t} for t in specials for a in axes))

    def axis(lo=-3, hi=3):
        s = S.pow10(lo, hi)
        return dbl([s * c for c in S.direction()])

    sec.add("special_angles_random_axes",
            ({"axis": axis(), "angle": t} for t in specials for _ in range(2)))
    sec.add("tiny_angles", ({"axis": axis(), "angle": to_double(S.sign() * S.log_uniform(1e-300, 1e-5))}
                            for _ in range(40)))
    sec.add("extreme_axis_length_1e-150_1e150",
            ({"axis": axis(-150, 150), "angle": to_double(S.uniform(-2 * mp.pi, 2 * mp.pi))}
             for _ in range(20)))
    rest = n - len(sec.entries)
    sec.add("uniform_-2pi_2pi",
            ({"axis": axis(), "angle": to_double(S.uniform(-2 * mp.pi, 2 * mp.pi))}
             for _ in range(rest)))
    return sec


def gen_quat_to_matrix(S, n=1000):
    sec = Section("quat_to_matrix")
    r2 = to_double(1 / mp.sqrt(2))
    edge = [list(q) for q in HURWITZ] + [[-1.0, 0.0, 0.0, 0.0],
                                         [r2, r2, 0.0, 0.0], [r2, 0.0, -r2, 0.0],
                                         [0.0, 0.0, r2, r2], [-0.0, 1.0, -0.0, 0.0]]
    sec.add("edge_cases", ({"q": [float(c) for c in q]} for q in edge))
    sec.add("small_angle_1e-12_1e-2",
            ({"q": dbl(rel_rotation(S, S.log_uniform(1e-12, 1e-2)))} for _ in range(100)))
    sec.add("near_pi", ({"q": dbl(rel_rotation(S, S.near_pi()))} for _ in range(100)))
    rest = n - len(sec.entries)
    sec.add("uniform", ({"q": rounded_unit_quat(S)[0]} for _ in range(rest)))
    return sec


def gen_matrix_to_quat(S, n=4000):
    """Matrices = doubles of R(q) for exact mp unit q; reference from the
    double matrix (orthogonal polar factor)."""
    sec = Section("matrix_to_quat")
    n_uniform = n // 2
    n_near_pi = n // 4
    n_180 = n // 20
    n_small = n // 10
    n_tied = n - n_uniform - n_near_pi - n_180 - n_small

    def from_q(q):
        # Entries that are exactly zero in exact arithmetic (e.g. cos(pi/2)
        # terms of a pi/2 rotation about a coordinate axis) come out as
        # ~1e-61 noise at 60 digits; store those inputs as 0.0.
        return {"m": [0.0 if abs(c) < 1e-40 else c for c in dbl(rotmat(q))]}

    sec.add("uniform", (from_q(S.unit_quat()) for _ in range(n_uniform)))
    sec.add("near_pi_delta_1e-12_1e-2",
            (from_q(rel_rotation(S, S.near_pi())) for _ in range(n_near_pi)))

    # exactly 180 degrees: exact matrices first, then random axes
    exact = [[1, 0, 0, 0, -1, 0, 0, 0, -1], [-1, 0, 0, 0, 1, 0, 0, 0, -1],
             [-1, 0, 0, 0, -1, 0, 0, 0, 1]]
    for i, j, k in ((0, 1, 2), (0, 2, 1), (1, 2, 0)):   # axes (e_i +- e_j)/sqrt2
        for s in (1, -1):
            m = [0] * 9
            m[3 * i + j] = m[3 * j + i] = s
            m[3 * k + k] = -1
            exact.append(m)
    sec.add("exact_180_representable",
            ({"m": [float(c) for c in m]} for m in exact))
    n_rest180 = n_180 - len(exact)
    sec.add("exact_180_random_axis",
            (from_q((ZERO,) + S.direction()) for _ in range(n_rest180)))
    sec.add("small_angle_1e-12_1e-2",
            (from_q(rel_rotation(S, S.log_uniform(1e-12, 1e-2))) for _ in range(n_small)))

    # near pi/2 about (nearly) coordinate axes: w ~ |q_i|, trace ~ M_ii
    def near_half_pi():
        i = S.rng.randrange(3)
        axis = [ZERO, ZERO, ZERO]
        axis[i] = S.sign()
        if S.random() < 0.75:
            eps = S.log_uniform(1e-16, 1e-3)
            axis = [a + eps * d for a, d in zip(axis, S.direction())]
        eta = ZERO if S.random() < 0.2 else S.sign() * S.log_uniform(1e-16, 1e-3)
        return quat_axis_angle(axis, mp.pi / 2 + eta)

    # two or more largest |components| nearly tied (any of w, x, y, z)
    def tied():
        k = S.choice([2, 2, 2, 3, 4])
        idx = list(range(4))
        S.rng.shuffle(idx)
        a = S.uniform(0.5, 1)
        q = [ZERO] * 4
        for t in range(4):
            if t < k:
                rel = ZERO if S.random() < 0.15 else S.sign() * S.log_uniform(1e-16, 1e-3)
                q[idx[t]] = S.sign() * a * (1 + rel)
            else:
                q[idx[t]] = S.sign() * a * S.uniform(0, 0.9)
        return qnormalize(q)

    n_half = n_tied // 2
    sec.add("near_half_pi_trace_vs_diag_tie",
            (from_q(near_half_pi()) for _ in range(n_half)))
    sec.add("largest_components_nearly_tied",
            (from_q(tied()) for _ in range(n_tied - n_half)))
    return sec


def gen_rotvec_exp(S, n=3000):
    sec = Section("rotvec_exp")
    below = [PI_D]
    x = PI_D
    for _ in range(5):   # the doubles just below pi
        x = to_double(mpf(x) - mpf(2.0) ** -51)
        below.append(x)
    edge = [[0.0, 0.0, 0.0], [1e-300, 0.0, 0.0], [0.0, -1e-300, 0.0], [0.0, 0.0, 1e-300],
            [5e-324, 0.0, 0.0]]
    for t in below:
        edge += [[t, 0.0, 0.0], [0.0, -t, 0.0], [0.0, 0.0, t]]
    sec.add("edge_cases", ({"v": v} for v in edge))

    def vec(t):
        return {"v": dbl([t * c for c in S.direction()])}

    sec.add("norm_pi_random_direction", (vec(mp.pi) for _ in range(20)))
    sec.add("just_below_pi", (vec(mp.pi - S.log_uniform(1e-15, 1e-3)) for _ in range(80)))
    n_log = (n - len(sec.entries)) * 2 // 3
    sec.add("log_uniform_1e-300_pi", (vec(S.log_uniform(1e-300, mp.pi)) for _ in range(n_log)))
    rest = n - len(sec.entries)
    sec.add("uniform_0_pi", (vec(S.uniform(0, mp.pi)) for _ in range(rest)))
    return sec


def gen_rotvec_log(S, n=3000):
    sec = Section("rotvec_log")
    edge = [[1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0],
            [1.0, 1e-300, 0.0, 0.0], [-1.0, 0.0, 0.0, 1e-300]]
    c = to_double(mp.cos(mpf(PI_D) / 2))
    edge += [[c, 1.0, 0.0, 0.0], [c, 0.0, -1.0, 0.0], [-c, 0.0, 0.0, 1.0]]
    sec.add("edge_cases", ({"q": q} for q in edge))

    def quat(t, flip_prob=0.3):
        q = rel_rotation(S, t)
        if S.random() < flip_prob:
            q = qneg(q)
        return {"q": dbl(q)}

    sec.add("theta_slightly_above_pi_w_negative",
            (quat(mp.pi + S.log_uniform(1e-15, 1e-1), 0.0) for _ in range(300)))
    sec.add("theta_pi_to_2pi", (quat(S.uniform(mp.pi, 2 * mp.pi), 0.0) for _ in range(100)))
    sec.add("theta_just_below_pi", (quat(mp.pi - S.log_uniform(1e-15, 1e-1)) for _ in range(100)))
    n_log = (n - len(sec.entries)) * 2 // 3
    sec.add("log_uniform_1e-300_pi_random_sign",
            (quat(S.log_uniform(1e-300, mp.pi)) for _ in range(n_log)))
    rest = n - len(sec.entries)
    sec.add("uniform_0_pi_random_sign", (quat(S.uniform(0, mp.pi)) for _ in range(rest)))
    return sec


def _h(S):
    u = S.random()
    if u < 0.1:
        return 0.0
    if u < 0.2:
        return 1.0
    if u < 0.3:
        return 0.5
    return S.random()


def _pair(S, theta, negate_q1=False, flip_prob=0.0):
    """q0 random unit (rounded); q1 = q0 * rotation(theta), rounded (the
    relative rotation about a random axis), optionally negated."""
    q0d, q0 = rounded_unit_quat(S)
    q1 = qmul(q0, rel_rotation(S, theta))
    if negate_q1 or S.random() < flip_prob:
        q1 = qneg(q1)
    return q0d, dbl(q1)


def gen_slerp(S, n=2000):
    sec = Section("slerp")

    def exact_pi():
        # Hurwitz-unit q0 (exactly unit in doubles), q1 = q0 * (i|j|k):
        # dot(q0, q1) == 0 exactly, rotations exactly pi apart.
        q0 = S.choice(HURWITZ)
        e = S.choice(BASIS[1:])
        q1 = qmul(mpv(q0), mpv(e))
        return {"q0": list(q0), "q1": dbl(q1),
                "h": S.choice([0.0, 0.25, 0.5, 1.0, S.random()])}

    def pair(theta, **kw):
        q0, q1 = _pair(S, theta, **kw)
        return {"q0": q0, "q1": q1, "h": _h(S)}

    sec.add("exactly_pi_apart_dot_zero", (exact_pi() for _ in range(30)))
    sec.add("identical_endpoints", ({"q0": q, "q1": q, "h": _h(S)}
                                    for q in (rounded_unit_quat(S)[0] for _ in range(10))))
    sec.add("q1_near_minus_q0",
            (pair(S.log_uniform(1e-12, 1), negate_q1=True) for _ in range(200)))
    sec.add("near_pi_apart",
            (pair(S.near_pi(1e-12, 1e-2), flip_prob=0.25) for _ in range(150)))
    rest = n - len(sec.entries)
    sec.add("log_uniform_1e-12_pi-1e-12",
            (pair(S.log_uniform(1e-12, mp.pi - mpf("1e-12")), flip_prob=0.25)
             for _ in range(rest)))
    return sec


def gen_angle_between(S, n=2000):
    sec = Section("angle_between")

    def pair(theta, **kw):
        q0, q1 = _pair(S, theta, **kw)
        return {"q0": q0, "q1": q1}

    sec.add("identical", ({"q0": q, "q1": q} for q in (rounded_unit_quat(S)[0] for _ in range(5))))
    sec.add("exactly_pi_hurwitz",
            ({"q0": list(q0), "q1": dbl(qmul(mpv(q0), mpv(S.choice(BASIS[1:]))))}
             for q0 in (S.choice(HURWITZ) for _ in range(15))))
    sec.add("about_1e-8",
            (pair(mpf("1e-8") * S.log_uniform(0.5, 2), flip_prob=0.25) for _ in range(500)))
    sec.add("near_pi", (pair(S.near_pi(1e-12, 1e-2), flip_prob=0.25) for _ in range(300)))
    sec.add("q1_near_minus_q0",
            (pair(S.log_uniform(1e-12, mp.pi), negate_q1=True) for _ in range(200)))
    rest = n - len(sec.entries)
    sec.add("log_uniform_1e-12_pi",
            (pair(S.log_uniform(1e-12, mp.pi), flip_prob=0.25) for _ in range(rest)))
    return sec


def gen_apply(S, n=500):
    sec = Section("apply")
    r2 = to_double(1 / mp.sqrt(2))
    edge_q = [list(q) for q in HURWITZ[:4]] + [[r2, 0.0, 0.0, r2], [0.5, 0.5, 0.5, 0.5]]
    edge_p = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 2.0, 3.0]]
    sec.add("edge_cases", ({"q": q, "p": p} for q in edge_q for p in edge_p))

    def p_moderate():
        s = S.pow10(-3, 3)
        return dbl([S.gauss() * s for _ in range(3)])

    def p_independent():
        return dbl([S.sign() * S.pow10(-8, 8) for _ in range(3)])

    def p_extreme():
        s = S.pow10(-300, 300)
        return dbl([S.gauss() * s for _ in range(3)])

    rest = n - len(sec.entries)
    a, b = rest // 2, rest * 3 // 10
    sec.add("p_moderate_scale", ({"q": rounded_unit_quat(S)[0], "p": p_moderate()} for _ in range(a)))
    sec.add("p_independent_magnitudes_1e-8_1e8",
            ({"q": rounded_unit_quat(S)[0], "p": p_independent()} for _ in range(b)))
    sec.add("p_scale_1e-300_1e300",
            ({"q": rounded_unit_quat(S)[0], "p": p_extreme()} for _ in range(rest - a - b)))
    return sec


GENERATORS = [
    ("hamilton", gen_hamilton), ("norm", gen_norm), ("exp", gen_exp),
    ("ln", gen_ln), ("axis_angle", gen_axis_angle),
    ("quat_to_matrix", gen_quat_to_matrix), ("matrix_to_quat", gen_matrix_to_quat),
    ("rotvec_exp", gen_rotvec_exp), ("rotvec_log", gen_rotvec_log),
    ("slerp", gen_slerp), ("angle_between", gen_angle_between), ("apply", gen_apply),
]


# ---------------------------------------------------------------------------
# Self-checks
# ---------------------------------------------------------------------------

def _close(a, b, tol):
    return all(abs(x - y) < tol for x, y in zip(a, b))


def identity_checks():
    """Verify basic identities of the helpers in mp (independent of the file)."""
    tol = mpf(10) ** -50
    S = Sampler(12345)
    i, j, k = mpv(BASIS[1]), mpv(BASIS[2]), mpv(BASIS[3])
    assert qmul(i, j) == k and qmul(j, k) == i and qmul(k, i) == j
    assert qmul(j, i) == qneg(k) and qmul(i, i) == (-ONE, ZERO, ZERO, ZERO)
    assert to_double(mpf(2) ** -1075) == 0.0 and to_double(mpf(3) * mpf(2) ** -1076) == 5e-324
    for _ in range(20):
        q = S.unit_quat()
        R = rotmat(q)
        for a in range(3):       # orthogonality R R^T = I
            for b in range(3):
                d = mp.fsum(R[3 * a + t] * R[3 * b + t] for t in range(3))
                assert abs(d - (1 if a == b else 0)) < tol
        det = mp.det(mp.matrix([R[0:3], R[3:6], R[6:9]]))
        assert abs(det - 1) < tol
        p = tuple(S.gauss() for _ in range(3))
        qp = qmul(qmul(q, (ZERO,) + p), qconj(q))
        assert abs(qp[0]) < tol and _close(qp[1:], matvec(R, p), tol)
        assert _close(qexp(qlog(q)), q, tol)                    # exp(ln q) = q
        g = tuple(S.gauss() for _ in range(4))
        assert _close(qexp(qlog(g)), g, tol)
        v = tuple(S.uniform(0, 1) * c for c in S.direction())  # |v| < pi
        assert _close(quat_to_rotvec(rotvec_to_quat(v)), v, tol)
        assert _close(rotmat(matrix_to_quat_polar(R)), R, tol)   # exact rotation
        q1 = S.unit_quat()
        s1 = q1 if qdot(q, q1) >= 0 else qneg(q1)
        assert _close(slerp_ref(q, q1, ZERO), q, tol)            # endpoints
        assert _close(slerp_ref(q, q1, ONE), s1, tol)
        mid = slerp_ref(q, q1, mpf(0.5))
        th = angle_between_ref(q, q1)
        assert abs(angle_between_ref(q, mid) - th / 2) < tol
        assert abs(angle_between_ref(q, qneg(q1)) - th) < tol
    print("identity checks: OK")


def check_file(path, sample_every=10, polar_samples=40):
    """Validate an existing vectors.json.

    * structure, counts and finiteness (no NaN/Infinity);
    * every X_lo is at most half an ulp of X;
    * every ``sample_every``-th entry of every section is recomputed from its
      inputs and must reproduce X and X_lo bit for bit;
    * for ``polar_samples`` matrix_to_quat entries (incl. all near-pi and
      exact-180 ones sampled) R(q) is compared with an independent polar
      factor from mp.svd_r (agreement to 1e-45)."""
    import math

    def no_const(c):
        raise ValueError("non-finite constant %s in file" % c)

    with open(path, "rb") as f:
        raw = f.read()
    data = json.loads(raw, parse_constant=no_const)
    meta = data["meta"]
    assert meta["dps"] == DPS and meta["generator"] == "tools/gen_testdata.py"
    sections = [name for name, _ in GENERATORS]
    assert set(data) == set(sections) | {"meta"}, sorted(data)
    bad = 0
    for name in sections:
        entries = data[name]
        assert meta["counts"][name] == len(entries)
        names, _fn = REFERENCE[name]
        for idx, e in enumerate(entries):
            for key, val in e.items():
                if key.endswith("_lo"):
                    hi = e[key[:-3]]
                    his = hi if isinstance(hi, list) else [hi]
                    los = val if isinstance(val, list) else [val]
                    for h, l in zip(his, los):
                        assert isinstance(h, float) and isinstance(l, float)
                        if h != 0 and abs(l) > math.ulp(h) / 2:
                            raise AssertionError("%s[%d].%s: |lo| > ulp/2" % (name, idx, key))
            if idx % sample_every == 0:
                redo = make_entry(name, {k: e[k] for k in names})
                if redo != e:
                    bad += 1
                    print("MISMATCH %s[%d]" % (name, idx))
    assert bad == 0, "%d recomputed entries differ" % bad
    # independent cross-check of the polar decomposition with mp.svd_r
    m2q = data["matrix_to_quat"]
    subsets = {lab: (a, b) for lab, a, b in meta["subsets"]["matrix_to_quat"]}
    picks = []
    for lab, (a, b) in subsets.items():
        step = max(1, (b - a) // max(1, polar_samples // len(subsets)))
        picks += list(range(a, b, step))[: max(1, polar_samples // len(subsets))]
    worst = ZERO
    for idx in picks:
        e = m2q[idx]
        q = tuple(mpf(h) + mpf(l) for h, l in zip(e["q"], e["q_lo"]))
        P = polar_factor_svd(mpv(e["m"]))
        Rq = rotmat(qnormalize(q))
        worst = max(worst, max(abs(x - y) for x, y in zip(P, Rq)))
    # q is stored as double-double (~106 bits), so agreement is ~1e-32
    assert worst < mpf("1e-30"), worst
    print("file check: OK (%d sections, every %d-th entry recomputed, "
          "%d polar factors cross-checked with svd_r, max dev %s)"
          % (len(sections), sample_every, len(picks), mp.nstr(worst, 3)))
    for name in sections:
        print("  %-16s %5d" % (name, len(data[name])))
    print("size: %d bytes   sha256: %s" % (len(raw), hashlib.sha256(raw).hexdigest()))


# ---------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------

def generate(path):
    """Generate all sections and write the JSON file deterministically."""
    _init_constants()
    S = Sampler(SEED)
    out = {"meta": None}
    counts = {}
    subsets = {}
    for name, gen in GENERATORS:
        t0 = time.time()
        sec = gen(S)
        out[name] = sec.entries
        counts[name] = len(sec.entries)
        subsets[name] = sec.subsets
        print("  %-16s %5d  (%.1f s)" % (name, counts[name], time.time() - t0), flush=True)
    out["meta"] = {
        "generator": "tools/gen_testdata.py",
        "mpmath_version": mpmath.__version__,
        "dps": DPS,
        "seed": SEED,
        "description": ("quatkit reference vectors. Quaternions [w,x,y,z], Hamilton "
                        "(ij=k), active rotations p'=q p q*, matrices row-major. "
                        "Inputs are exact doubles; each output X was computed at "
                        "60 digits from those inputs and rounded to nearest; "
                        "X_lo = double(exact - X). subsets lists [label, start, "
                        "stop) index ranges per section."),
        "counts": counts,
        "subsets": subsets,
    }
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="ascii") as f:
        json.dump(out, f, separators=(",", ":"), allow_nan=False)
        f.write("\n")
    os.replace(tmp, path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=DEFAULT_OUT, help="output path")
    ap.add_argument("--check", action="store_true",
                    help="only validate the existing file (no regeneration)")
    ap.add_argument("--sample-every", type=int, default=10,
                    help="recompute every N-th entry when checking (1 = all)")
    args = ap.parse_args(argv)
    _init_constants()
    t0 = time.time()
    if not args.check:
        print("generating %s (seed %d, dps %d)" % (args.out, SEED, DPS))
        generate(args.out)
        print("generated in %.1f s" % (time.time() - t0))
    identity_checks()
    check_file(args.out, sample_every=args.sample_every)
    print("total %.1f s" % (time.time() - t0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
