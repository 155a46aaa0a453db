"""quatkit.so3: the SO(3) Jacobians through the bindings, against central finite differences
of the exponential and logarithm maps (quatkit.Rotation), and against the closed forms
evaluated in 80-digit decimal arithmetic (scipy has no public Jacobians to compare with)."""

from decimal import Decimal, getcontext

import numpy as np
import pytest

import quatkit as qk
from quatkit import Rotation, so3

EPS = np.finfo(np.float64).eps
FUNCS = [so3.left_jacobian, so3.right_jacobian, so3.left_jacobian_inv, so3.right_jacobian_inv]


# ---------------------------------------------------------------------------------------
# high precision closed forms

def _sin_cos(x: Decimal):
    """Taylor series, at the context's precision (|x| ≤ 4)."""
    s, c = Decimal(0), Decimal(0)
    term = Decimal(1)  # x^k / k!
    k = 0
    tiny = Decimal(10) ** (-getcontext().prec - 5)
    while True:
        if k % 4 == 0:
            c += term
        elif k % 4 == 1:
            s += term
        elif k % 4 == 2:
            c -= term
        else:
            s -= term
        k += 1
        term = term * x / k
        if abs(term) < tiny and k > 4:
            return s, c


def closed_form(phi, which):
    """I + s Φ + t Φ² in 80 digits for the Jacobian `which` (0: J_l, 1: J_r, 2: J_l⁻¹, 3: J_r⁻¹)."""
    getcontext().prec = 80
    p = [Decimal(float(x)) for x in phi]
    th2 = sum(x * x for x in p)
    th = th2.sqrt()
    sn, cs = _sin_cos(th)
    a = (1 - cs) / th2
    b = (th - sn) / (th2 * th)
    c = 1 / th2 - (1 + cs) / (2 * th * sn)
    s, t = {0: (a, b), 1: (-a, b), 2: (Decimal("-0.5"), c), 3: (Decimal("0.5"), c)}[which]
    hat = [[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]]
    hat = [[Decimal(v) for v in row] for row in hat]
    hat2 = [[sum(hat[i][k] * hat[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return np.array([[float((1 if i == j else 0) + s * hat[i][j] + t * hat2[i][j]) for j in range(3)] for i in range(3)])


ANGLES = [1e-12, 1e-8, 1e-5, 1e-3, 0.1, 0.5, 1.0, 2.0, 3.0, 3.1, np.pi - 1e-6, np.pi]


@pytest.mark.parametrize("which", range(4))
def test_against_high_precision(which, rng):
    worst = 0.0
    for theta in ANGLES:
        for _ in range(3):
            axis = rng.normal(size=3)
            phi = axis / np.linalg.norm(axis) * theta
            if which >= 2 and theta == np.pi:
                continue  # c(θ) needs sin θ ≠ 0 in the closed form; tested separately below
            ref = closed_form(phi, which)
            got = FUNCS[which](phi)
            worst = max(worst, float(np.max(np.abs(got - ref))))
    assert worst <= 8 * EPS, worst


def test_inverse_at_pi():
    # at θ = π: J_l⁻¹ = I − ½ Φ + Φ²/π² (the Φ² coefficient is 1/π²)
    phi = np.array([0.0, 0.0, np.pi])
    got = so3.left_jacobian_inv(phi)
    hat = np.array([[0, -np.pi, 0], [np.pi, 0, 0], [0, 0, 0]])
    np.testing.assert_allclose(got, np.eye(3) - 0.5 * hat + hat @ hat / np.pi**2, atol=4 * EPS)
    np.testing.assert_allclose(got @ so3.left_jacobian(phi), np.eye(3), atol=1e-15)


# ---------------------------------------------------------------------------------------
# finite differences through the Rotation API


def exp(v):
    return Rotation.from_rotvec(v)


def fd_columns(f, h=1e-6):
    """∂f/∂δ at δ = 0 by central differences; f maps (3,) → (3,)."""
    return np.stack([(f(h * e) - f(-h * e)) / (2 * h) for e in np.eye(3)], axis=-1)


def test_against_finite_differences(rng):
    for _ in range(20):
        phi = rng.normal(size=3)
        phi *= rng.uniform(0.01, 3.0) / np.linalg.norm(phi)
        # Exp(φ + δ) ≈ Exp(J_l δ) Exp(φ) ≈ Exp(φ) Exp(J_r δ)
        jl = fd_columns(lambda d: (exp(phi + d) * exp(phi).inv()).as_rotvec())
        jr = fd_columns(lambda d: (exp(phi).inv() * exp(phi + d)).as_rotvec())
        # Log(Exp(ε) Exp(φ)) ≈ φ + J_l⁻¹ ε;  Log(Exp(φ) Exp(ε)) ≈ φ + J_r⁻¹ ε
        jli = fd_columns(lambda e: (exp(e) * exp(phi)).as_rotvec())
        jri = fd_columns(lambda e: (exp(phi) * exp(e)).as_rotvec())
        for fd, f in [(jl, so3.left_jacobian), (jr, so3.right_jacobian), (jli, so3.left_jacobian_inv),
                      (jri, so3.right_jacobian_inv)]:
            got = f(phi)
            assert np.max(np.abs(got - fd)) <= 1e-8 * max(1.0, np.abs(got).max()), (phi, f.__name__)


def test_identities(rng):
    phi = rng.normal(size=(50, 3)) * 1.5
    jl, jr = so3.left_jacobian(phi), so3.right_jacobian(phi)
    np.testing.assert_allclose(jr, np.swapaxes(jl, -1, -2), atol=4 * EPS)
    np.testing.assert_allclose(so3.right_jacobian(-phi), jl, atol=0)
    eye = np.broadcast_to(np.eye(3), jl.shape)
    np.testing.assert_allclose(jl @ so3.left_jacobian_inv(phi), eye, atol=1e-14)
    np.testing.assert_allclose(jr @ so3.right_jacobian_inv(phi), eye, atol=1e-14)
    # J_l(φ) φ = φ
    np.testing.assert_allclose(np.einsum("nij,nj->ni", jl, phi), phi, atol=1e-14)
    np.testing.assert_array_equal(so3.left_jacobian([0.0, 0.0, 0.0]), np.eye(3))


def test_rate_of_an_exponential_curve():
    # q(t) = Exp(φ(t)) q0 has world-frame angular velocity J_l(φ) φ̇: check with angular_velocity
    q0 = Rotation.from_rotvec([0.3, -0.2, 0.1])
    t = np.linspace(0.0, 1.0, 2001)
    phi = np.stack([np.sin(t), t**2, 0.5 * t], axis=-1)
    dphi = np.stack([np.cos(t), 2 * t, 0.5 * np.ones_like(t)], axis=-1)
    w = qk.angular_velocity(Rotation.from_rotvec(phi) * q0, t)
    expected = np.einsum("nij,nj->ni", so3.left_jacobian(phi), dphi)
    assert np.max(np.abs(w - expected)) <= 1e-6


@pytest.mark.parametrize("f", FUNCS)
def test_shapes_dtypes_errors(f):
    assert f([0.1, 0.2, 0.3]).shape == (3, 3)
    assert f(np.zeros((2, 4, 3))).shape == (2, 4, 3, 3)
    assert f(np.zeros((0, 3))).shape == (0, 3, 3)
    v32 = np.array([[0.1, 0.2, 0.3]], dtype=np.float32)
    got32 = f(v32)
    assert got32.dtype == np.float32
    np.testing.assert_allclose(got32, f(v32.astype(np.float64)), atol=1e-6)
    with pytest.raises(ValueError, match=r"\(\.\.\., 3\)"):
        f(np.zeros((2, 4)))
    with pytest.raises(ValueError, match="element 1"):
        f([[0.0, 0.0, 0.0], [np.nan, 0.0, 0.0]])
    with pytest.raises(TypeError):
        f(["a", "b", "c"])
    assert f.__doc__ and "(..., 3, 3)" in f.__doc__
