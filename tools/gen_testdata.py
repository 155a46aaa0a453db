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

Sections: hamilton, norm, exp, ln, axis_angle, quat_to_matrix,
matrix_to_quat, rotvec_exp, rotvec_log, slerp, angle_between, apply (first
batch) and euler, two_vectors, mrp, mrp_to_quat, gibbs, gibbs_to_quat, align,
mean (second batch).  Euler sequences: lower case = extrinsic (fixed axes,
"abc"(a0, a1, a2) -> q = q_c(a2) q_b(a1) q_a(a0)), upper case = intrinsic
(moving axes, "ABC"(a0, a1, a2) -> q = q_A(a0) q_B(a1) q_C(a2)).  align is
Wahba's problem as in scipy's ``align_vectors(a, b, weights)``: the active R
with a_i ~ R b_i minimising sum w_i |a_i - R b_i|^2.

Only mpmath and the Python standard library are used.  All randomness comes
from ``random.Random`` streams (the first batch shares ``random.Random(SEED)``,
each section of the second batch has its own stream seeded from SEED and its
name, see ``section_seed``); every non-trivial transformation of the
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
# Helpers of the second batch of sections (euler, two_vectors, mrp, gibbs,
# align, mean).  All in mpmath at the working precision.
# ---------------------------------------------------------------------------

class DegenerateError(ArithmeticError):
    """The top eigenvalue of a q-method matrix is (nearly) degenerate."""


EULER_SEQS = (["xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
               "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"] +
              ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
               "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"])


def vdot(a, b):
    """3D (or nD) dot product."""
    return mp.fsum(x * y for x, y in zip(a, b))


def vcross(a, b):
    """3D cross product a x b."""
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def q_axis(axis, theta):
    """Elementary rotation [cos(theta/2), sin(theta/2) e_axis], axis in 'xyz'."""
    h = theta / 2
    q = [mp.cos(h), ZERO, ZERO, ZERO]
    q[1 + "xyz".index(axis.lower())] = mp.sin(h)
    return tuple(q)


def euler_is_proper(seq):
    """True for proper Euler sequences (first axis == last axis)."""
    return seq[0].lower() == seq[2].lower()


def euler_to_quat(seq, angles):
    """Quaternion (canonical sign) of an Euler-angle triple.

    Lower case ``seq`` = extrinsic (fixed axes): "abc"(al, be, ga) rotates about
    a by al, then about the fixed b by be, then about the fixed c by ga:
    q = q_c(ga) q_b(be) q_a(al).  Upper case = intrinsic (moving axes):
    "ABC"(al, be, ga): q = q_A(al) q_B(be) q_C(ga)."""
    if len(seq) != 3 or not (seq.islower() or seq.isupper()):
        raise ValueError("bad Euler sequence %r" % (seq,))
    q = (ONE, ZERO, ZERO, ZERO)
    for ax, ang in zip(seq, angles):
        e = q_axis(ax, ang)
        q = qmul(e, q) if seq.islower() else qmul(q, e)
    return canonical_sign(q)


def elementary_matrix(axis, theta):
    """Active 3x3 rotation matrix (row-major) about a coordinate axis."""
    c, s = mp.cos(theta), mp.sin(theta)
    if axis == "x":
        return (ONE, ZERO, ZERO, ZERO, c, -s, ZERO, s, c)
    if axis == "y":
        return (c, ZERO, s, ZERO, ONE, ZERO, -s, ZERO, c)
    return (c, -s, ZERO, s, c, ZERO, ZERO, ZERO, ONE)


def matmul3(a, b):
    """Product of row-major 3x3 matrices."""
    return tuple(mp.fsum(a[3 * i + t] * b[3 * t + j] for t in range(3))
                 for i in range(3) for j in range(3))


def euler_semantic(seq, angles):
    """Independent construction of an Euler rotation (for the self-checks).

    Extrinsic: product of the elementary *matrices* about the fixed axes.
    Intrinsic: literally rotate about the moved axes: after the first
    rotation Q, the second axis is Q e_B, and so on (axis-angle quaternions
    about the moved axes, composed left-multiplicatively).  Returns the
    rotation matrix."""
    if seq.islower():
        m = (ONE, ZERO, ZERO, ZERO, ONE, ZERO, ZERO, ZERO, ONE)
        for ax, ang in zip(seq, angles):
            m = matmul3(elementary_matrix(ax, ang), m)
        return m
    q = (ONE, ZERO, ZERO, ZERO)
    for ax, ang in zip(seq.lower(), angles):
        e = [ZERO, ZERO, ZERO]
        e["xyz".index(ax)] = ONE
        moved = matvec(rotmat(q), e)       # the body axis in its current place
        q = qmul(quat_axis_angle(moved, ang), q)
    return rotmat(q)


def two_vectors_quat(a, b):
    """Smallest rotation taking the direction of a to that of b:
    q ~ [|a||b| + a.b, a x b], normalised (w >= 0).

    For a.b < 0 the scalar is evaluated as |a x b|^2 / (|a||b| - a.b) (the
    same number, Lagrange's identity) so that it keeps full relative
    precision near antiparallel.  Exactly antiparallel pairs are rejected."""
    na, nb = vnorm(a), vnorm(b)
    if na == 0 or nb == 0:
        raise ZeroDivisionError("zero vector")
    d = vdot(a, b)
    c = vcross(a, b)
    if d >= 0:
        w = na * nb + d
    else:
        cc = mp.fsum(t * t for t in c)
        if cc == 0:
            raise ValueError("exactly antiparallel vectors")
        w = cc / (na * nb - d)
    return qnormalize((w,) + c)


def quat_to_mrp(q):
    """Modified Rodrigues parameters v/(1 + w) of q normalised and flipped to
    w >= 0 (no flip when w == 0: then |p| = 1 and -p is equally valid)."""
    q = qnormalize(q)
    if q[0] < 0:
        q = qneg(q)
    d = 1 + q[0]
    return tuple(c / d for c in q[1:])


def mrp_to_quat(p):
    """q = [1 - |p|^2, 2p] / (1 + |p|^2), canonical sign."""
    s = mp.fsum(c * c for c in p)
    d = 1 + s
    return canonical_sign(((1 - s) / d,) + tuple(2 * c / d for c in p))


def mrp_shadow(p):
    """The shadow set -p/|p|^2 (the same rotation)."""
    s = mp.fsum(c * c for c in p)
    return tuple(-c / s for c in p)


def quat_to_gibbs(q):
    """Gibbs vector v / w of the normalised q (sign-invariant)."""
    q = qnormalize(q)
    if q[0] == 0:
        raise ZeroDivisionError("Gibbs vector of a half turn")
    return tuple(c / q[0] for c in q[1:])


def gibbs_to_quat(g):
    """q = [1, g] / sqrt(1 + |g|^2) (w > 0)."""
    s = 1 / mp.sqrt(1 + mp.fsum(c * c for c in g))
    return (s,) + tuple(c * s for c in g)


def top_eigenpair(K, scale, what):
    """Top eigenvector (unit) and eigenvalue of the symmetric 4x4 mp matrix K
    via mp.eigsy, with the gap (> 1e-6 scale) and the residual verified.
    Returns (q, lam, gap)."""
    E, Q = mp.eigsy(K)
    i = max(range(4), key=lambda j: E[j])
    lam = E[i]
    second = max(E[j] for j in range(4) if j != i)
    gap = lam - second
    if not gap > mpf("1e-6") * scale:
        raise DegenerateError("%s: eigenvalue gap %s too small (scale %s)"
                              % (what, mp.nstr(gap, 5), mp.nstr(scale, 5)))
    q = qnormalize([Q[r, i] for r in range(4)])
    res = max(abs(mp.fsum(K[r, c] * q[c] for c in range(4)) - lam * q[r])
              for r in range(4))
    if res > mpf(10) ** (-(DPS - 8)) * scale:
        raise ArithmeticError("%s: eigen residual too large: %s" % (what, res))
    return q, lam, gap


def _weights(ws, n):
    return [ONE] * n if ws is None else list(ws)


def wahba_B(a_list, b_list, ws):
    """B = sum_i w_i a_i b_i^T (row-major 3x3)."""
    B = [ZERO] * 9
    for a, b, w in zip(a_list, b_list, ws):
        for r in range(3):
            for c in range(3):
                B[3 * r + c] += w * a[r] * b[c]
    return tuple(B)


def align_ref(a_list, b_list, weights):
    """Wahba / scipy align_vectors: the rotation R (active, a ~ R b)
    minimising sum w_i |a_i - R b_i|^2.

    Davenport's q-method: q is the top eigenvector of
    K = [[tr B, z^T], [z, B + B^T - tr(B) I]], B = sum w a b^T,
    z = (B21 - B12, B02 - B20, B10 - B01), which is ``bar_itzhack_K(B)``
    (q^T K q = tr(R(q)^T B) = sum w a.(R b)).  Returns (q canonical, rssd)
    with rssd = sqrt(sum w |a - R(q) b|^2)."""
    ws = _weights(weights, len(a_list))
    B = wahba_B(a_list, b_list, ws)
    scale = mp.fsum(w * vnorm(a) * vnorm(b) for a, b, w in zip(a_list, b_list, ws))
    q, _lam, _gap = top_eigenpair(bar_itzhack_K(B), scale, "align")
    q = qnormalize(canonical_sign(q, zero_tol=mpf(10) ** (-45)))
    R = rotmat(q)
    ss = mp.fsum(w * mp.fsum((x - y) ** 2 for x, y in zip(a, matvec(R, b)))
                 for a, b, w in zip(a_list, b_list, ws))
    return q, mp.sqrt(ss)


def align_svd(a_list, b_list, weights):
    """Independent solution of Wahba's problem by the SVD method (for the
    self-checks): B = U S V, R = U diag(1, 1, det(U) det(V)) V."""
    ws = _weights(weights, len(a_list))
    B = wahba_B(a_list, b_list, ws)
    A = mp.matrix([[B[0], B[1], B[2]], [B[3], B[4], B[5]], [B[6], B[7], B[8]]])
    U, _S, V = mp.svd_r(A)
    d = mp.sign(mp.det(U) * mp.det(V))
    D = mp.diag([1, 1, d])
    P = U * D * V
    return tuple(P[i, j] for i in range(3) for j in range(3))


def chordal_mean(quats, weights):
    """Chordal L2 mean (Markley et al. 2007): top eigenvector of
    M = sum w_i qh_i qh_i^T, qh_i = q_i/|q_i|, canonical sign."""
    ws = _weights(weights, len(quats))
    M = [[ZERO] * 4 for _ in range(4)]
    for q, w in zip(quats, ws):
        qh = qnormalize(q)
        for r in range(4):
            for c in range(4):
                M[r][c] += w * qh[r] * qh[c]
    q, _lam, _gap = top_eigenpair(mp.matrix(M), mp.fsum(ws), "mean")
    return qnormalize(canonical_sign(q, zero_tol=mpf(10) ** (-45)))


def section_seed(name):
    """Seed of the private random stream of a section of the second batch
    (each new section has its own stream so that sections can be added or
    resized without changing any other one)."""
    h = hashlib.sha256(("%d:%s" % (SEED, name)).encode("ascii")).hexdigest()
    return int(h[:16], 16)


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


REFERENCE.update({
    "euler": (("seq", "angles"), lambda e: {
        "q": euler_to_quat(e["seq"], mpv(e["angles"]))}),
    "two_vectors": (("a", "b"), lambda e: {
        "q": two_vectors_quat(mpv(e["a"]), mpv(e["b"]))}),
    "mrp": (("q",), lambda e: {"p": quat_to_mrp(mpv(e["q"]))}),
    "mrp_to_quat": (("p",), lambda e: {"q": mrp_to_quat(mpv(e["p"]))}),
    "gibbs": (("q",), lambda e: {"g": quat_to_gibbs(mpv(e["q"]))}),
    "gibbs_to_quat": (("g",), lambda e: {"q": gibbs_to_quat(mpv(e["g"]))}),
    "align": (("a", "b", "weights"), lambda e: dict(zip(("q", "rssd"), align_ref(
        [mpv(v) for v in e["a"]], [mpv(v) for v in e["b"]],
        None if e["weights"] is None else mpv(e["weights"]))))),
    "mean": (("quats", "weights"), lambda e: {"q": chordal_mean(
        [mpv(v) for v in e["quats"]],
        None if e["weights"] is None else mpv(e["weights"]))}),
})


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


def _as_input(v):
    """An input as stored in JSON: doubles (nested lists of doubles allowed),
    strings (Euler sequences) and None (``weights: null``) are kept as is."""
    if v is None or isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        return [_as_input(c) for c in v]
    return float(v)


def make_entry(section, inputs):
    """Build one JSON entry: the double inputs followed by X / X_lo outputs.

    The reference is evaluated at ``DPS`` digits and confirmed at
    ``GUARD_DPS`` digits (see ``reconcile``)."""
    names, fn = REFERENCE[section]
    entry = {}
    for k in names:
        entry[k] = _as_input(inputs[k])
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
# Section generators of the second batch.  Each gets its own Sampler
# (seed ``section_seed(name)``).
# ---------------------------------------------------------------------------

def _angle_pm_pi(S):
    """Uniform double in (-pi, pi]."""
    return to_double(mp.pi - 2 * mp.pi * mpf(S.random()))


def gen_euler(S, n_random=20):
    """Per sequence: random (20), near gimbal lock from inside the canonical
    range of the middle angle (lock -/+ 10^-k, k = 1..15, for both locks) and
    exactly at the lock as a double (5 + 5)."""
    sec = Section("euler")
    half_pi_d = to_double(mp.pi / 2)
    for seq in EULER_SEQS:
        def case(mid, seq=seq):
            a0 = _angle_pm_pi(S)
            a2 = _angle_pm_pi(S)
            return {"seq": seq, "angles": [a0, to_double(mid), a2]}

        if euler_is_proper(seq):
            lo, hi = ZERO, mp.pi
            locks = [("0", ZERO, 1), ("pi", mp.pi, -1)]
            at_lock = [("0", 0.0), ("pi", PI_D)]
        else:
            lo, hi = -mp.pi / 2, mp.pi / 2
            locks = [("+pi/2", mp.pi / 2, -1), ("-pi/2", -mp.pi / 2, 1)]
            at_lock = [("+pi/2", half_pi_d), ("-pi/2", -half_pi_d)]
        sec.add("%s:random" % seq, (case(S.uniform(lo, hi)) for _ in range(n_random)))
        for name, lock, side in locks:
            sec.add("%s:near_lock_%s_1e-1..1e-15" % (seq, name),
                    (case(lock + side * mpf(10) ** -k) for k in range(1, 16)))
        for name, val in at_lock:
            sec.add("%s:at_lock_%s_double" % (seq, name), (case(val) for _ in range(5)))
    return sec


def _perp_unit(S, u):
    """Random unit vector perpendicular to the unit vector u."""
    while True:
        r = S.direction()
        p = tuple(x - vdot(r, u) * y for x, y in zip(r, u))
        n = vnorm(p)
        if n > mpf("0.1"):
            return tuple(c / n for c in p)


def _magnitude(S):
    """Vector length: mostly 1e-3..1e3, sometimes 1e-100..1e100."""
    if S.random() < 0.2:
        return S.log_uniform(1e-100, 1e100)
    return S.log_uniform(1e-3, 1e3)


def _pair_at_angle(S, theta):
    """(a, b) as doubles with angle(a, b) = theta before rounding: b is the
    direction of a rotated by theta about a random axis perpendicular to a."""
    u = S.direction()
    n = _perp_unit(S, u)
    nu = vcross(n, u)
    c, s = mp.cos(theta), mp.sin(theta)
    v = tuple(c * x + s * y for x, y in zip(u, nu))
    ma, mb = _magnitude(S), _magnitude(S)
    return dbl([ma * x for x in u]), dbl([mb * x for x in v])


def _not_antiparallel(a, b):
    a, b = mpv(a), mpv(b)
    return not (vdot(a, b) < 0 and all(c == 0 for c in vcross(a, b)))


def gen_two_vectors(S, n=1500):
    sec = Section("two_vectors")
    edge = [([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), ([1.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
            ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]), ([0.0, 2.0, 0.0], [0.0, 0.0, -3.0]),
            ([1.0, 1.0, 0.0], [1.0, 0.0, 0.0]), ([1.0, 1.0, 1.0], [-1.0, 1.0, 1.0]),
            ([1e100, 0.0, 0.0], [0.0, 1e-100, 0.0]), ([0.0, 0.0, 1e-300], [5.0, 0.0, 5.0]),
            ([1.0, 0.0, 0.0], [-1.0, 1e-160, 0.0]), ([1.0, 0.0, 0.0], [-1.0, 0.0, 1e-300]),
            ([0.0, 3.0, 0.0], [1e-8, -3.0, 0.0]), ([1.0, 2.0, 3.0], [-1.0, -2.0, -3.0000000000000004])]
    sec.add("edge_cases", ({"a": a, "b": b} for a, b in edge))

    def parallel():
        a = dbl([_magnitude(S) * c for c in S.direction()])
        f = 2.0 ** S.rng.randrange(-20, 21) if S.random() < 0.7 else 1.0
        return {"a": a, "b": [f * c for c in a]}   # exact scaling by 2^j

    sec.add("exactly_parallel", (parallel() for _ in range(20)))

    def at_angle(theta):
        while True:
            a, b = _pair_at_angle(S, theta)
            if _not_antiparallel(a, b):
                return {"a": a, "b": b}

    for k in range(1, 16):
        sec.add("near_parallel_1e-%d" % k,
                (at_angle(mpf(10) ** -k) for _ in range(20)))
    for k in range(1, 16):
        sec.add("near_antiparallel_pi-1e-%d" % k,
                (at_angle(mp.pi - mpf(10) ** -k) for _ in range(36)))
    rest = n - len(sec.entries)
    sec.add("uniform_angle_0_pi", (at_angle(S.uniform(0, mp.pi)) for _ in range(rest)))
    return sec


def _rot_quat_d(S, theta, flip_prob=0.3, scale=None):
    """Double quaternion of a rotation by theta about a random axis, with a
    random sign flip and an optional scale factor."""
    q = rel_rotation(S, theta)
    if S.random() < flip_prob:
        q = qneg(q)
    if scale is not None:
        q = tuple(scale * c for c in q)
    return {"q": dbl(q)}


def gen_mrp(S, n=500):
    sec = Section("mrp")
    c = to_double(mp.cos(mpf(PI_D) / 2))
    edge = [[1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.5, 0.5, 0.5, 0.5],
            [-0.5, 0.5, -0.5, 0.5], [c, 1.0, 0.0, 0.0], [-c, 0.0, 1.0, 0.0],
            [1.0, 1e-300, 0.0, 0.0], [2.0, 0.0, 0.0, 0.0]]
    sec.add("edge_cases", ({"q": q} for q in edge))
    exact_pi = [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 0.0, 0.0, 3.0]]
    exact_pi += [[0.0] + dbl(S.direction()) for _ in range(27)]
    sec.add("exactly_pi_w0_either_shadow", ({"q": q} for q in exact_pi))
    sec.add("tiny_theta_1e-300_1e-5",
            (_rot_quat_d(S, S.log_uniform(1e-300, 1e-5)) for _ in range(60)))
    sec.add("theta_near_pi_1e-15_1e-1",
            (_rot_quat_d(S, mp.pi - S.log_uniform(1e-15, 1e-1)) for _ in range(60)))
    sec.add("theta_above_pi_w_negative",
            (_rot_quat_d(S, mp.pi + S.log_uniform(1e-15, 1e-1), 0.0) for _ in range(40)))
    sec.add("non_unit_scale_1e-5_1e5",
            (_rot_quat_d(S, S.uniform(0, 2 * mp.pi), 0.3, S.pow10(-5, 5)) for _ in range(50)))
    rest = n - len(sec.entries)
    sec.add("uniform_random_sign", (_rot_quat_d(S, S.uniform(0, 2 * mp.pi)) for _ in range(rest)))
    return sec


def gen_mrp_to_quat(S, n=500):
    sec = Section("mrp_to_quat")
    edge = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0],
            [-1.0, 0.0, 0.0], [3.0, 0.0, 0.0], [0.0, 0.0, -3.0], [0.5, 0.5, 0.5],
            [1e-300, 0.0, 0.0], [0.0, 5e-324, 0.0]]
    sec.add("edge_cases", ({"p": p} for p in edge))

    def vec(r):
        return {"p": dbl([r * c for c in S.direction()])}

    sec.add("norm_1_rounded_either_sign", (vec(ONE) for _ in range(40)))
    sec.add("tiny_norm_1e-300_1e-5", (vec(S.log_uniform(1e-300, 1e-5)) for _ in range(60)))
    sec.add("norm_1_minus_1e-15_1e-1", (vec(1 - S.log_uniform(1e-15, 1e-1)) for _ in range(40)))
    sec.add("norm_1_plus_1e-15_1e-1_shadow", (vec(1 + S.log_uniform(1e-15, 1e-1)) for _ in range(40)))
    sec.add("shadow_norm_1_3", (vec(S.uniform(1, 3)) for _ in range(130)))
    rest = n - len(sec.entries)
    sec.add("uniform_norm_0_1", (vec(S.uniform(0, 1)) for _ in range(rest)))
    return sec


def gen_gibbs(S, n=400):
    sec = Section("gibbs")
    r2 = to_double(1 / mp.sqrt(2))
    edge = [[1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [r2, r2, 0.0, 0.0],
            [r2, 0.0, 0.0, -r2], [0.5, 0.5, 0.5, 0.5], [-0.5, 0.5, -0.5, 0.5],
            [1.0, 1e-300, 0.0, 0.0], [3.0, 0.0, 4.0, 0.0]]
    sec.add("edge_cases", ({"q": q} for q in edge))
    sec.add("tiny_theta_1e-300_1e-5",
            (_rot_quat_d(S, S.log_uniform(1e-300, 1e-5)) for _ in range(60)))
    sec.add("near_pi_pi-1e-8_pi-1e-1_large_g",
            (_rot_quat_d(S, mp.pi - S.log_uniform(1e-8, 1e-1)) for _ in range(80)))
    sec.add("non_unit_scale_1e-5_1e5",
            (_rot_quat_d(S, S.uniform(0, mp.pi - mpf("1e-8")), 0.3, S.pow10(-5, 5))
             for _ in range(30)))
    rest = n - len(sec.entries)
    sec.add("uniform_theta_0_pi-1e-8",
            (_rot_quat_d(S, S.uniform(0, mp.pi - mpf("1e-8"))) for _ in range(rest)))
    return sec


def gen_gibbs_to_quat(S, n=400):
    sec = Section("gibbs_to_quat")
    edge = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [1e8, 0.0, 0.0],
            [0.0, 0.0, -1e-300], [1.0, 1.0, 1.0], [5e-324, 0.0, 0.0], [0.0, 1e8, -1e8]]
    sec.add("edge_cases", ({"g": g} for g in edge))

    def vec(r):
        return {"g": dbl([r * c for c in S.direction()])}

    sec.add("large_norm_1e3_1e8", (vec(S.log_uniform(1e3, 1e8)) for _ in range(60)))
    sec.add("tiny_norm_1e-300_1e-5", (vec(S.log_uniform(1e-300, 1e-5)) for _ in range(60)))
    sec.add("independent_components_1e-8_1e8",
            ({"g": dbl([S.sign() * S.pow10(-8, 8) for _ in range(3)])} for _ in range(30)))
    sec.add("uniform_norm_0_10", (vec(S.uniform(0, 10)) for _ in range(80)))
    rest = n - len(sec.entries)
    sec.add("log_uniform_norm_1e-300_1e8", (vec(S.log_uniform(1e-300, 1e8)) for _ in range(rest)))
    return sec


def _exact_180_matrices():
    """The 9 half-turn matrices with entries 0/+-1: about the coordinate axes
    and about (e_i +- e_j)/sqrt(2)."""
    ms = [(1, 0, 0, 0, -1, 0, 0, 0, -1), (-1, 0, 0, 0, 1, 0, 0, 0, -1),
          (-1, 0, 0, 0, -1, 0, 0, 0, 1)]
    for i, j, k in ((0, 1, 2), (0, 2, 1), (1, 2, 0)):
        for s in (1, -1):
            m = [0] * 9
            m[3 * i + j] = m[3 * j + i] = s
            m[3 * k + k] = -1
            ms.append(tuple(m))
    return [tuple(mpf(c) for c in m) for m in ms]


def _weights_or_null(S, n, prob=0.5):
    if S.random() < prob:
        return None
    return dbl([S.log_uniform(0.1, 10) for _ in range(n)])


def gen_align(S, n=300):
    """a_i ~ T b_i for a true map T (rotation, half turn or reflection), b_i
    random with a common scale 1e-3..1e3; each case is re-drawn until the
    eigen-gap of Davenport's K exceeds 1e-6 of sum w |a||b|."""
    sec = Section("align")

    def draw(T, noise=None, N=None, scale=None, mirrored=False):
        while True:
            # (2 vectors, or coplanar ones, can always be matched exactly by a
            # rotation, also when mirrored: mirrored cases use N >= 3 and
            # must leave a residual, rssd > 1e-3 sqrt(sum w (|a|^2+|b|^2)))
            k = N if N is not None else S.rng.randrange(3 if mirrored else 2, 13)
            sc = S.pow10(-3, 3) if scale is None else scale
            bs = [dbl([sc * S.uniform(0.5, 2) * c for c in S.direction()]) for _ in range(k)]
            as_ = []
            for b in bs:
                a = matvec(T, mpv(b))
                if noise is not None:
                    nb = vnorm(mpv(b))
                    a = tuple(x + noise * nb * S.gauss() for x in a)
                as_.append(dbl(a))
            ws = _weights_or_null(S, k)
            try:
                with mp.workdps(DPS):
                    am, bm = [mpv(v) for v in as_], [mpv(v) for v in bs]
                    wm = _weights(None if ws is None else mpv(ws), k)
                    _q, rssd = align_ref(am, bm, wm)
                    tot = mp.fsum(w * (vdot(a, a) + vdot(b, b)) for a, b, w in zip(am, bm, wm))
            except DegenerateError:
                continue
            if mirrored and not rssd > mpf("1e-3") * mp.sqrt(tot):
                continue
            return {"a": as_, "b": bs, "weights": ws}

    def rand_rot():
        return rotmat(S.unit_quat())

    def noise():
        return S.log_uniform(1e-3, 1e-1)

    sec.add("noise_free", (draw(rand_rot()) for _ in range(80)))
    sec.add("noise_free_N2", (draw(rand_rot(), N=2) for _ in range(15)))
    sec.add("noisy_1e-3_1e-1", (draw(rand_rot(), noise()) for _ in range(90)))
    exact = _exact_180_matrices()
    sec.add("true_180_exact_matrix_noise_free",
            (draw(m, scale=S.pow10(-1, 1)) for m in exact + exact[:6]))
    sec.add("true_180_random_axis_noise_free",
            (draw(rotmat((ZERO,) + S.direction())) for _ in range(20)))
    sec.add("true_180_random_axis_noisy",
            (draw(rotmat((ZERO,) + S.direction()), noise()) for _ in range(15)))

    def mirror():
        kind = S.rng.randrange(4)
        if kind == 0:     # Householder reflection I - 2 n n^T
            nv = S.direction()
            return tuple((1 if i == j else 0) - 2 * nv[i] * nv[j]
                         for i in range(3) for j in range(3))
        if kind == 1:     # point reflection -I
            return tuple(mpf(-1 if i == j else 0) for i in range(3) for j in range(3))
        if kind == 2:     # improper rotation -R
            return tuple(-c for c in rand_rot())
        i = S.rng.randrange(3)   # coordinate reflection diag(.., -1, ..)
        return tuple(mpf(0 if r != c else (-1 if r == i else 1))
                     for r in range(3) for c in range(3))

    sec.add("mirrored_det_-1_noise_free", (draw(mirror(), mirrored=True) for _ in range(25)))
    sec.add("mirrored_det_-1_noisy", (draw(mirror(), noise(), mirrored=True) for _ in range(20)))
    rest = n - len(sec.entries)
    sec.add("noisy_1e-3_1e-1_more", (draw(rand_rot(), noise()) for _ in range(rest)))
    return sec


def gen_mean(S, n=200):
    """Quaternions clustered about a random centre (rotation vectors with
    per-axis standard deviation ``spread``), each sign flipped at random;
    re-drawn until the top eigen-gap of M exceeds 1e-6 sum w."""
    sec = Section("mean")

    def draw(N, spread, center=None, nonunit=False):
        while True:
            c = S.unit_quat() if center is None else center
            k = N if N is not None else S.rng.randrange(1, 51)
            qs = []
            for _ in range(k):
                q = qmul(c, rotvec_to_quat(tuple(spread * S.gauss() for _ in range(3))))
                if S.random() < 0.5:
                    q = qneg(q)
                if nonunit:
                    q = tuple(S.pow10(-3, 3) * x for x in q)
                qs.append(dbl(q))
            ws = _weights_or_null(S, k)
            try:
                with mp.workdps(DPS):
                    chordal_mean([mpv(v) for v in qs], None if ws is None else mpv(ws))
            except DegenerateError:
                continue
            return {"quats": qs, "weights": ws}

    def spread():
        return S.log_uniform(1e-6, 1)

    sec.add("single_N1", (draw(1, spread()) for _ in range(10)))
    sec.add("pair_N2", (draw(2, spread()) for _ in range(10)))
    sec.add("all_same_rotation_random_signs", (draw(None, ZERO) for _ in range(10)))
    sec.add("center_near_pi",
            (draw(None, S.log_uniform(1e-6, 1e-2), center=rel_rotation(S, S.near_pi(1e-9, 1e-3)))
             for _ in range(15)))
    sec.add("non_unit_inputs_1e-3_1e3", (draw(None, spread(), nonunit=True) for _ in range(15)))
    rest = n - len(sec.entries)
    sec.add("clustered_spread_1e-6_1", (draw(None, spread()) for _ in range(rest)))
    return sec


NEW_GENERATORS = [
    ("euler", gen_euler), ("two_vectors", gen_two_vectors),
    ("mrp", gen_mrp), ("mrp_to_quat", gen_mrp_to_quat),
    ("gibbs", gen_gibbs), ("gibbs_to_quat", gen_gibbs_to_quat),
    ("align", gen_align), ("mean", gen_mean),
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
    identity_checks_new()


def identity_checks_new():
    """Identities of the second-batch helpers, in mp on exact (unrounded)
    data (independent of the file)."""
    tol = mpf(10) ** -50
    S = Sampler(54321)
    for seq in EULER_SEQS:
        for _ in range(3):
            ang = (S.uniform(-4, 4), S.uniform(-4, 4), S.uniform(-4, 4))
            q = euler_to_quat(seq, ang)
            assert _close(rotmat(q), euler_semantic(seq, ang), tol), seq
            other = seq.swapcase()[::-1]            # ABC(a,b,c) == cba(c,b,a)
            assert _close(euler_to_quat(other, ang[::-1]), q, tol), seq
    # textbook yaw-pitch-roll (intrinsic ZYX) formula
    y, p, r = S.uniform(-3, 3), S.uniform(-1.5, 1.5), S.uniform(-3, 3)
    cy, sy, cp, sp = mp.cos(y / 2), mp.sin(y / 2), mp.cos(p / 2), mp.sin(p / 2)
    cr, sr = mp.cos(r / 2), mp.sin(r / 2)
    ypr = canonical_sign((cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr,
                          cy * sp * cr + sy * cp * sr, sy * cp * cr - cy * sp * sr))
    assert _close(euler_to_quat("ZYX", (y, p, r)), ypr, tol)
    for _ in range(20):
        a = tuple(S.gauss() for _ in range(3))
        b = tuple(S.pow10(-5, 5) * S.gauss() for _ in range(3))
        q = two_vectors_quat(a, b)
        ah, bh = tuple(c / vnorm(a) for c in a), tuple(c / vnorm(b) for c in b)
        assert _close(matvec(rotmat(q), ah), bh, tol) and q[0] >= 0
        ang = 2 * mp.atan2(vnorm(q[1:]), q[0])
        assert abs(ang - mp.acos(vdot(ah, bh))) < mpf(10) ** -45
        # near antiparallel (double inputs): stable scalar vs the naive one
        # evaluated at 3x precision
        a = mpv(dbl(a))
        bb = mpv(dbl([-x + mpf("1e-12") * y for x, y in zip(a, S.direction())]))
        with mp.workdps(3 * DPS):
            naive = qnormalize((vnorm(a) * vnorm(bb) + vdot(a, bb),) + vcross(a, bb))
        assert _close(two_vectors_quat(a, bb), naive, tol)
        # MRP and Gibbs: tan(theta/4) k and tan(theta/2) k; round trips
        k = S.direction()
        th = S.uniform(0, mp.pi)
        qk = quat_axis_angle(k, th)
        assert _close(quat_to_mrp(qk), [mp.tan(th / 4) * c for c in k], tol)
        assert _close(quat_to_mrp(qneg(qk)), quat_to_mrp(qk), tol)
        assert _close(mrp_to_quat(quat_to_mrp(qk)), qk, tol)
        pm = quat_to_mrp(qk)
        assert _close(mrp_to_quat(mrp_shadow(pm)), qk, tol)
        assert _close(quat_to_gibbs(qk), [mp.tan(th / 2) * c for c in k], mpf(10) ** -45)
        assert _close(gibbs_to_quat(quat_to_gibbs(qneg(qk))), qk, tol)
    # Wahba: the brief's K equals bar_itzhack_K(B); exact data is recovered
    for trial in range(12):
        qt = S.unit_quat() if trial % 3 else (ZERO,) + S.direction()   # incl. half turns
        R = rotmat(qt)
        nvec = 2 + trial % 5
        bs = [tuple(S.gauss() for _ in range(3)) for _ in range(nvec)]
        as_ = [matvec(R, b) for b in bs]
        ws = None if trial % 2 else [S.uniform(0.1, 3) for _ in range(nvec)]
        B = wahba_B(as_, bs, _weights(ws, nvec))
        tr = B[0] + B[4] + B[8]
        z = (B[7] - B[5], B[2] - B[6], B[3] - B[1])
        Kb = [[tr] + list(z)] + [[z[r]] + [B[3 * r + c] + B[3 * c + r] - (tr if r == c else 0)
                                            for c in range(3)] for r in range(3)]
        K = bar_itzhack_K(B)
        assert all(abs(K[r, c] - Kb[r][c]) < tol for r in range(4) for c in range(4))
        q, rssd = align_ref(as_, bs, ws)
        s1 = qt if qdot(q, qt) >= 0 else qneg(qt)
        assert _close(q, s1, mpf(10) ** -45) and rssd < mpf(10) ** -45, (q, qt, rssd)
        for a, b in zip(as_, bs):                    # R(q) b == a
            assert _close(matvec(rotmat(q), b), a, mpf(10) ** -45)
        noisy = [tuple(x + mpf("0.05") * S.gauss() for x in a) for a in as_]
        qn, _ = align_ref(noisy, bs, ws)
        assert _close(rotmat(qn), align_svd(noisy, bs, ws), mpf(10) ** -40)
        M = tuple(-c for c in R)                     # improper: -R
        mir = [matvec(M, b) for b in bs]
        try:
            qm, _ = align_ref(mir, bs, ws)
        except DegenerateError:
            continue
        assert _close(rotmat(qm), align_svd(mir, bs, ws), mpf(10) ** -40)
    # chordal mean: sign invariance, identical inputs
    for _ in range(5):
        c = S.unit_quat()
        qs = [qmul(c, rotvec_to_quat([mpf("0.1") * S.gauss() for _ in range(3)]))
              for _ in range(7)]
        m1 = chordal_mean(qs, None)
        m2 = chordal_mean([qneg(q) if S.random() < 0.5 else q for q in qs], None)
        assert _close(m1, m2, tol)
        assert _close(chordal_mean([c, qneg(c), c], [1, 2, 3]), canonical_sign(c), tol)
    print("identity checks (second batch): OK")


def _hl(e, key):
    """hi + lo of a stored output as mpf (vector or scalar)."""
    hi, lo = e[key], e[key + "_lo"]
    if isinstance(hi, list):
        return tuple(mpf(h) + mpf(l) for h, l in zip(hi, lo))
    return mpf(hi) + mpf(lo)


def _dist_pm(x, y):
    """min(|x - y|, |x + y|) (max norm): distance up to sign."""
    return min(max(abs(a - b) for a, b in zip(x, y)),
               max(abs(a + b) for a, b in zip(x, y)))


def check_new_sections(data, sample_every=10):
    """Independent checks of the second-batch sections (in addition to the
    bit-exact recomputation of every ``sample_every``-th entry):

    * stored quaternions are unit (to 1e-30) and canonical (w >= 0; if
      w == 0 the first nonzero component > 0);
    * euler: R(q) equals the product of elementary matrices about the fixed
      axes (extrinsic) / the rotation about the moved axes (intrinsic), and
      ABC(a, b, c) == cba(c, b, a);
    * two_vectors: R(q) a/|a| = b/|b|, rotation angle = angle(a, b);
    * mrp / gibbs: the inverse map of the stored output gives the input
      rotation back; mrp_to_quat / gibbs_to_quat: vice versa;
    * align: R(q) equals the SVD solution (mp.svd_r), rssd^2 equals
      sum w (|a|^2 + |b|^2) - 2 q^T K q, noise-free subsets have R b ~ a;
    * mean: q equals the top left singular vector of [sqrt(w_i) qh_i]."""
    meta = data["meta"]
    tol = mpf("1e-30")
    worst = {}

    def see(name, value):
        worst[name] = max(worst.get(name, ZERO), value)

    def label_of(section):
        labs = [None] * len(data[section])
        for lab, a, b in meta["subsets"][section]:
            for i in range(a, b):
                labs[i] = lab
        return labs

    for sec in ("euler", "two_vectors", "mrp_to_quat", "gibbs_to_quat", "align", "mean"):
        for idx, e in enumerate(data[sec]):
            q = _hl(e, "q")
            assert abs(vnorm(q) - 1) < tol, (sec, idx)
            first = next(c for c in e["q"] if c != 0)
            assert e["q"][0] >= 0 and first > 0, (sec, idx, e["q"])

    for e in data["euler"]:
        q = _hl(e, "q")
        ang = mpv(e["angles"])
        see("euler", max(abs(x - y) for x, y in zip(rotmat(q), euler_semantic(e["seq"], ang))))
        other = e["seq"].swapcase()[::-1]
        see("euler", _dist_pm(euler_to_quat(other, ang[::-1]), q))

    for e in data["two_vectors"]:
        q = _hl(e, "q")
        a, b = mpv(e["a"]), mpv(e["b"])
        ah = tuple(c / vnorm(a) for c in a)
        bh = tuple(c / vnorm(b) for c in b)
        see("two_vectors", max(abs(x - y) for x, y in zip(matvec(rotmat(q), ah), bh)))
        ang = 2 * mp.atan2(vnorm(q[1:]), q[0])
        see("two_vectors", abs(ang - mp.atan2(vnorm(vcross(ah, bh)), vdot(ah, bh))))

    labs = label_of("mrp")
    for e, lab in zip(data["mrp"], labs):
        p = _hl(e, "p")
        q = qnormalize(mpv(e["q"]))
        see("mrp", _dist_pm(mrp_to_quat(p), q))
        np_ = vnorm(p)
        assert np_ <= 1 + tol
        if lab.startswith("exactly_pi"):
            assert abs(np_ - 1) < tol and e["q"][0] == 0
    labs = label_of("mrp_to_quat")
    for e, lab in zip(data["mrp_to_quat"], labs):
        p = mpv(e["p"])
        x = quat_to_mrp(_hl(e, "q"))
        s = vnorm(p)
        err_p = max(abs(a - b) for a, b in zip(x, p)) / max(s, mpf("1e-300"))
        if s == 0:
            err = max(abs(c) for c in x)
        elif s > 1 + mpf("1e-10"):
            sh = mrp_shadow(p)
            err = max(abs(a - b) for a, b in zip(x, sh)) / vnorm(sh)
        elif s < 1 - mpf("1e-10"):
            err = err_p
        else:                         # |p| ~ 1: p or its shadow (~ -p)
            sh = mrp_shadow(p)
            err = min(err_p, max(abs(a - b) for a, b in zip(x, sh)) / vnorm(sh))
        if s < mpf("1e-290"):
            err = err * s / mpf("1e-290")     # subnormal outputs: absolute floor
        see("mrp_to_quat", err)

    for e in data["gibbs"]:
        g = _hl(e, "g")
        see("gibbs", _dist_pm(gibbs_to_quat(g), qnormalize(mpv(e["q"]))))
    for e in data["gibbs_to_quat"]:
        g = mpv(e["g"])
        x = quat_to_gibbs(_hl(e, "q"))
        s = vnorm(g)
        err = max(abs(a - b) for a, b in zip(x, g)) / max(s, mpf("1e-290"))
        see("gibbs_to_quat", err)

    labs = label_of("align")
    for e, lab in zip(data["align"], labs):
        as_ = [mpv(v) for v in e["a"]]
        bs = [mpv(v) for v in e["b"]]
        ws = _weights(None if e["weights"] is None else mpv(e["weights"]), len(as_))
        q, rssd = qnormalize(_hl(e, "q")), _hl(e, "rssd")
        R = rotmat(q)
        see("align", max(abs(x - y) for x, y in zip(R, align_svd(as_, bs, ws))))
        tot = mp.fsum(w * (vdot(a, a) + vdot(b, b)) for a, b, w in zip(as_, bs, ws))
        K = bar_itzhack_K(wahba_B(as_, bs, ws))
        lam = mp.fsum(q[r] * K[r, c] * q[c] for r in range(4) for c in range(4))
        # (rssd is stored to ~1e-32 relative, q to ~1e-32: lam to second order)
        assert abs(rssd ** 2 - (tot - 2 * lam)) < tol * rssd ** 2 + mpf("1e-45") * tot, (lab, rssd)
        if "noise_free" in lab and not lab.startswith("mirrored"):
            rel = rssd / mp.sqrt(mp.fsum(w * vdot(a, a) for a, w in zip(as_, ws)))
            assert rel < mpf("1e-15"), (lab, rel)
            for a, b in zip(as_, bs):
                assert vnorm([x - y for x, y in zip(matvec(R, b), a)]) < mpf("1e-15") * vnorm(a)
        if lab.startswith("mirrored"):
            assert rssd > mpf("1e-3") * mp.sqrt(tot)

    n_mean = 0
    for idx, e in enumerate(data["mean"]):
        if idx % max(1, sample_every // 5):
            continue
        n_mean += 1
        ws = _weights(None if e["weights"] is None else mpv(e["weights"]), len(e["quats"]))
        cols = [tuple(mp.sqrt(w) * c for c in qnormalize(mpv(v))) for v, w in zip(e["quats"], ws)]
        A = mp.matrix([[col[r] for col in cols] for r in range(4)])
        U, Sv, _V = mp.svd_r(A, compute_uv=True)
        top = max(range(len(Sv)), key=lambda j: Sv[j])
        see("mean", _dist_pm([U[r, top] for r in range(4)], _hl(e, "q")))
    for name, v in worst.items():
        assert v < mpf("1e-28"), (name, v)
    print("second-batch checks: OK (max deviations: %s; %d means via svd_r)"
          % (", ".join("%s %s" % (k, mp.nstr(v, 2)) for k, v in worst.items()), n_mean))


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
    sections = [name for name, _ in GENERATORS + NEW_GENERATORS]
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
    check_new_sections(data, sample_every)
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
    for name, gen in GENERATORS + NEW_GENERATORS:
        t0 = time.time()
        # The first batch shares one stream (kept as it was, so that those
        # sections are unchanged); each later section has its own stream.
        sec = gen(S if (name, gen) in GENERATORS else Sampler(section_seed(name)))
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
