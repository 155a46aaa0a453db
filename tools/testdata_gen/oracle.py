"""The mpmath reference math: every exact map the vectors are computed with.

All functions work on tuples of ``mpf`` at the current mpmath precision
(``DPS`` = 60 significant digits unless a caller raises it with
``mp.workdps``).  Conventions, the same as the library's:

* quaternions are scalar first ``[w, x, y, z]``, Hamilton algebra ``i*j = k``;
* rotations are active, ``p' = q p q*``; rotation matrices are row-major
  tuples of 9 entries, ``R(q)`` of a unit quaternion;
* a rotation vector ``v = theta k`` maps to ``q = [cos(theta/2), sin(theta/2) k]``.

Exact double rounding (``to_double``, ``split``): a reference output ``X`` is
the double nearest to the exact value and ``X_lo = double(exact - X)`` the
rounding residual, so ``X + X_lo`` is the exact value to about 106 bits.

Formulas and sources:

* exp / log: ``e^q = e^w [cos|v|, sin|v| v/|v|]``,
  ``ln q = [ln|q|, atan2(|v|, w) v/|v|]`` (principal branch);
* matrix -> quaternion: the quaternion of the orthogonal polar factor of a
  near-rotation ``M`` is the top eigenvector of Bar-Itzhack's symmetric
  ``K(M)`` (Bar-Itzhack 2000, "New method for extracting the quaternion from a
  rotation matrix"), cross-checked with the SVD polar factor ``U V``;
* slerp: short path, ``(q1 q0*)^h q0`` evaluated as ``exp(h log(q1 q0*)) q0``
  (Shoemake 1985); geodesic angle ``2 atan2(|v_r|, |w_r|)``, ``r = q1 q0*``;
* Euler angles: products of elementary rotations about the coordinate axes,
  extrinsic ``"abc"(a0, a1, a2) -> q_c(a2) q_b(a1) q_a(a0)``, intrinsic
  ``"ABC"(a0, a1, a2) -> q_A(a0) q_B(a1) q_C(a2)`` (as scipy's ``from_euler``);
* shortest arc: ``q ~ [|a||b| + a.b, a x b]``, the scalar evaluated as
  ``|a x b|^2 / (|a||b| - a.b)`` (Lagrange's identity) when ``a.b < 0``;
* modified Rodrigues parameters ``p = v/(1 + w) = tan(theta/4) k`` and their
  inverse ``[1 - |p|^2, 2p]/(1 + |p|^2)`` (Shuster 1993, "A survey of attitude
  representations"); Gibbs vector ``g = v/w = tan(theta/2) k`` and
  ``[1, g]/sqrt(1 + |g|^2)``;
* Wahba's problem (scipy's ``align_vectors``): Davenport's q-method, the top
  eigenvector of ``K(B)``, ``B = sum w a b^T``; cross-checked with the SVD
  solution ``U diag(1, 1, det U det V) V`` (Markley 1988);
* chordal L2 mean: the top eigenvector of ``sum w q q^T`` (Markley, Cheng,
  Crassidis, Oshman 2007, "Averaging quaternions").
"""

from mpmath import mp, mpf

DPS = 60            # working precision of every reference value
GUARD_DPS = DPS + 30  # each reference is recomputed at this precision too

mp.dps = DPS

ZERO = mpf(0)
ONE = mpf(1)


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


def dbl(vec):
    """Round a sequence of mpf to a list of doubles."""
    return [to_double(c) for c in vec]


def mpv(vec):
    """Convert a sequence of doubles to mpf exactly."""
    return tuple(mpf(float(c)) for c in vec)


PI_D = to_double(mp.pi)   # the double nearest to pi
assert PI_D == 3.141592653589793


def check_rounding():
    """Spot checks of ``to_double`` in the subnormal range."""
    assert to_double(mpf(2) ** -1075) == 0.0                  # tie to even: 0
    assert to_double(mpf(3) * mpf(2) ** -1076) == 5e-324      # above the tie


# ---------------------------------------------------------------------------
# Quaternion and vector algebra
# ---------------------------------------------------------------------------

def qmul(a, b):
    """Hamilton product a*b of quaternions [w, x, y, z] (i*j = k)."""
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return (a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0)


def ham_exact(a, b):
    """Hamilton product of double quaternions, computed exactly (the four
    106-bit products are summed at 2400 bits, enough for any exponent spread
    that occurs here) and then returned as mpf."""
    with mp.workprec(2400):
        return qmul(mpv(a), mpv(b))


def qconj(q):
    """Conjugate [w, -x, -y, -z]."""
    return (q[0], -q[1], -q[2], -q[3])


def qneg(q):
    """Negation -q (the same rotation)."""
    return tuple(-c for c in q)


def vnorm(v):
    """Euclidean norm of a vector of any length (no overflow in mpmath)."""
    return mp.sqrt(mp.fsum(c * c for c in v))


def vdot(a, b):
    """Dot product of two vectors of the same length (3D or 4D)."""
    return mp.fsum(x * y for x, y in zip(a, b))


qdot = vdot   # the 4D dot product of quaternions


def vcross(a, b):
    """3D cross product a x b."""
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def qnormalize(q):
    """q / |q|."""
    n = vnorm(q)
    if n == 0:
        raise ZeroDivisionError("zero quaternion")
    return tuple(c / n for c in q)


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


EIGEN_ZERO = mpf(10) ** (-45)   # eigen-solver noise on components that are 0


# ---------------------------------------------------------------------------
# Exponential and logarithm
# ---------------------------------------------------------------------------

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


# ---------------------------------------------------------------------------
# Rotations: matrices, axis-angle, rotation vectors
# ---------------------------------------------------------------------------

IDENTITY3 = (ONE, ZERO, ZERO, ZERO, ONE, ZERO, ZERO, ZERO, ONE)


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


def matmul3(a, b):
    """Product of row-major 3x3 matrices."""
    return tuple(mp.fsum(a[3 * i + t] * b[3 * t + j] for t in range(3))
                 for i in range(3) for j in range(3))


def mat3(m):
    """A row-major 9-tuple as an ``mp.matrix``."""
    return mp.matrix([list(m[0:3]), list(m[3:6]), list(m[6:9])])


def rotate(q, p):
    """Active rotation of point p by the rotation of q (normalised first)."""
    return matvec(rotmat(qnormalize(q)), p)


def rotate_sandwich(q, p):
    """The vector part of q [0, p] q* / |q|^2 (independent of ``rotmat``)."""
    q = qnormalize(q)
    return qmul(qmul(q, (ZERO,) + tuple(p)), qconj(q))[1:]


def quat_axis_angle(axis, theta):
    """q = [cos(theta/2), sin(theta/2) axis/|axis|] (axis need not be unit)."""
    n = vnorm(axis)
    h = theta / 2
    s = mp.sin(h) / n
    return (mp.cos(h), s * axis[0], s * axis[1], s * axis[2])


def rotation_angle(q):
    """Rotation angle in [0, pi] of a quaternion (any norm, any sign)."""
    return 2 * mp.atan2(vnorm(q[1:]), abs(q[0]))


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


# ---------------------------------------------------------------------------
# Symmetric 4x4 eigenproblems: matrix -> quaternion, Wahba, mean
# ---------------------------------------------------------------------------

class DegenerateError(ArithmeticError):
    """The top eigenvalue of a q-method matrix is (nearly) degenerate."""


def bar_itzhack_K(m):
    """Symmetric 4x4 K with q^T K q = trace(R(q)^T M) for unit q = [w,x,y,z].

    (4x Bar-Itzhack's matrix.)  Its eigenvector of the largest eigenvalue is
    the quaternion of the rotation maximising trace(R^T M), i.e. the rotation
    nearest to M in the Frobenius norm = the orthogonal polar factor of M
    whenever det M > 0.  With M = B = sum w a b^T it is Davenport's
    K = [[tr B, z^T], [z, B + B^T - tr(B) I]], z = (B21 - B12, B02 - B20,
    B10 - B01)."""
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = m
    rows = [[m00 + m11 + m22, m21 - m12, m02 - m20, m10 - m01],
            [m21 - m12, m00 - m11 - m22, m01 + m10, m02 + m20],
            [m02 - m20, m01 + m10, -m00 + m11 - m22, m12 + m21],
            [m10 - m01, m02 + m20, m12 + m21, -m00 - m11 + m22]]
    return mp.matrix(rows)


def top_eigenpair(K, min_gap, res_scale, what):
    """Top eigenvector (unit) and eigenvalue of the symmetric 4x4 mp matrix K
    via mp.eigsy.  The gap to the second eigenvalue must exceed ``min_gap``
    (else ``DegenerateError``) and the eigen residual must be below
    ``1e-52 res_scale``.  Returns (q, lam)."""
    E, Q = mp.eigsy(K)
    i = max(range(4), key=lambda j: E[j])
    lam = E[i]
    gap = lam - max(E[j] for j in range(4) if j != i)
    if not gap > min_gap:
        raise DegenerateError("%s: eigenvalue gap %s too small (need %s)"
                              % (what, mp.nstr(gap, 5), mp.nstr(min_gap, 5)))
    q = qnormalize([Q[r, i] for r in range(4)])
    res = max(abs(mp.fsum(K[r, c] * q[c] for c in range(4)) - lam * q[r])
              for r in range(4))
    if res > mpf(10) ** (-(DPS - 8)) * res_scale:
        raise ArithmeticError("%s: eigen residual too large: %s" % (what, res))
    return q, lam


def matrix_to_quat_polar(m):
    """Quaternion (canonical sign) of the orthogonal polar factor of a
    near-rotation m: the top eigenvector of ``bar_itzhack_K(m)``, whose
    eigenvalue is about 3 above the others for a rotation."""
    q, _lam = top_eigenpair(bar_itzhack_K(m), ONE, ONE, "not a near-rotation")
    return canonical_sign(q, zero_tol=EIGEN_ZERO)


def polar_factor_svd(m):
    """Orthogonal polar factor U V^T of a 3x3 row-major m via mp.svd_r
    (independent cross-check of ``matrix_to_quat_polar``)."""
    U, _S, V = mp.svd_r(mat3(m))  # m = U diag(S) V  (V is already V^T)
    P = U * V
    return tuple(P[i, j] for i in range(3) for j in range(3))


def weights_or_ones(ws, n):
    """The weights as a list, all 1 for ``None``."""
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

    Davenport's q-method: q is the top eigenvector of ``bar_itzhack_K(B)``
    (q^T K q = tr(R(q)^T B) = sum w a.(R b)); the gap must exceed
    1e-6 sum w |a||b|.  Returns (q canonical, rssd) with
    rssd = sqrt(sum w |a - R(q) b|^2)."""
    ws = weights_or_ones(weights, len(a_list))
    B = wahba_B(a_list, b_list, ws)
    scale = mp.fsum(w * vnorm(a) * vnorm(b) for a, b, w in zip(a_list, b_list, ws))
    q, _lam = top_eigenpair(bar_itzhack_K(B), mpf("1e-6") * scale, scale, "align")
    q = qnormalize(canonical_sign(q, zero_tol=EIGEN_ZERO))
    R = rotmat(q)
    ss = mp.fsum(w * mp.fsum((x - y) ** 2 for x, y in zip(a, matvec(R, b)))
                 for a, b, w in zip(a_list, b_list, ws))
    return q, mp.sqrt(ss)


def align_svd(a_list, b_list, weights):
    """Independent solution of Wahba's problem by the SVD method (for the
    self-checks): B = U S V, R = U diag(1, 1, det(U) det(V)) V."""
    B = wahba_B(a_list, b_list, weights_or_ones(weights, len(a_list)))
    U, _S, V = mp.svd_r(mat3(B))
    d = mp.sign(mp.det(U) * mp.det(V))
    P = U * mp.diag([1, 1, d]) * V
    return tuple(P[i, j] for i in range(3) for j in range(3))


def chordal_mean(quats, weights):
    """Chordal L2 mean (Markley et al. 2007): top eigenvector of
    M = sum w_i qh_i qh_i^T, qh_i = q_i/|q_i|, canonical sign; the gap must
    exceed 1e-6 sum w."""
    ws = weights_or_ones(weights, len(quats))
    M = [[ZERO] * 4 for _ in range(4)]
    for q, w in zip(quats, ws):
        qh = qnormalize(q)
        for r in range(4):
            for c in range(4):
                M[r][c] += w * qh[r] * qh[c]
    total = mp.fsum(ws)
    q, _lam = top_eigenpair(mp.matrix(M), mpf("1e-6") * total, total, "mean")
    return qnormalize(canonical_sign(q, zero_tol=EIGEN_ZERO))


# ---------------------------------------------------------------------------
# Interpolation and distance
# ---------------------------------------------------------------------------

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
    return rotation_angle(qmul(qnormalize(q1), qconj(qnormalize(q0))))


# ---------------------------------------------------------------------------
# Euler angles
# ---------------------------------------------------------------------------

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


def euler_semantic(seq, angles):
    """Independent construction of an Euler rotation (for the self-checks).

    Extrinsic: product of the elementary *matrices* about the fixed axes.
    Intrinsic: literally rotate about the moved axes: after the first
    rotation Q, the second axis is Q e_B, and so on (axis-angle quaternions
    about the moved axes, composed left-multiplicatively).  Returns the
    rotation matrix."""
    if seq.islower():
        m = IDENTITY3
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


# ---------------------------------------------------------------------------
# Shortest arc, MRP, Gibbs vectors
# ---------------------------------------------------------------------------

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
