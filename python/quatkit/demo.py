"""The lecture "Introduction to quaternions", slide by slide, computed with quatkit.

Run with ``python -m quatkit demo`` (or the ``quatkit demo`` console script). Every claim of
the lecture is computed with quatkit and printed with the size of its error; NumPy appears
only to write the lecture's formulas out literally, for comparison. The process exits with
status 1 if a claim fails its tolerance.
"""

from __future__ import annotations

import math
import sys

import numpy as np

from . import Quaternion, Rotation, RotationSpline, Slerp, Squad, angular_velocity, integrate_angular_velocity, lerp, slerp
from . import DualQuaternion, RigidTransform, TransformSlerp, sclerp
from . import so3

EPS = np.finfo(np.float64).eps


class Report:
    def __init__(self, out=sys.stdout):
        self.out = out
        self.failed: list[str] = []

    def section(self, title: str) -> None:
        print(f"\n== {title} " + "=" * max(0, 74 - len(title)), file=self.out)

    def say(self, text: str = "") -> None:
        print(f"   {text}", file=self.out)

    def check(self, claim: str, ok: bool, detail: str = "") -> None:
        mark = "ok " if ok else "FAIL"
        print(f"  [{mark}] {claim}" + (f"   ({detail})" if detail else ""), file=self.out)
        if not ok:
            self.failed.append(claim)

    def close(self, claim: str, err: float, tol: float) -> None:
        self.check(claim, bool(err <= tol), f"error {err:.1e}")


def _vec(q: Quaternion) -> np.ndarray:
    return np.asarray(q.vector, dtype=np.float64)


def run(out=sys.stdout, figures_dir=None) -> int:
    """Prints the walk-through; returns the number of failed claims. With ``figures_dir``,
    also writes the lecture's figures there (``quatkit.plot``; skipped with a note when
    matplotlib is not installed)."""
    rep = Report(out)
    one = Quaternion(1.0, 0.0, 0.0, 0.0)
    i, j, k = Quaternion(0.0, 1.0, 0.0, 0.0), Quaternion(0.0, 0.0, 1.0, 0.0), Quaternion(0.0, 0.0, 0.0, 1.0)

    rep.section("Definition: q = [s, v] = s + ix + jy + kz,  i² = j² = k² = -1,  ij = k,  ji = -k")
    rep.check("i² = j² = k² = -1", bool(i * i == -one and j * j == -one and k * k == -one))
    rep.check("ij = k", bool(i * j == k), f"i*j = {i * j!r}")
    rep.check("ji = -k", bool(j * i == -k), f"j*i = {j * i!r}")
    rep.check("ik = -j, jk = i, ki = j, kj = -i (the derivation's table)",
              bool(i * k == -j and j * k == i and k * i == j and k * j == -i))
    rep.check("ijk = -1", bool(i * j * k == -one))

    rep.section("Addition is associative and commutative")
    rng = np.random.default_rng(2024)
    a, b, c = (Quaternion(rng.standard_normal(4)) for _ in range(3))
    rep.check("q + q' = q' + q (exactly)", bool(a + b == b + a))
    rep.close("(q + q') + q'' = q + (q' + q'')", float(abs((a + b) + c - (a + (b + c)))), 4 * EPS)

    rep.section("Multiplication: qq' = [ss' - v.v', v x v' + s v' + s' v]")
    s, v, s2, v2 = a.w, _vec(a), b.w, _vec(b)
    formula = Quaternion(s * s2 - v @ v2, *(np.cross(v, v2) + s * v2 + s2 * v))
    rep.say(f"q  = {a!r}")
    rep.say(f"q' = {b!r}")
    rep.say(f"qq' (Hamilton product)   = {a * b!r}")
    rep.close("qq' equals the [s, v] formula", float(abs(a * b - formula)), 8 * EPS * abs(a) * abs(b))
    rep.check("multiplication does not commute: qq' != q'q", bool(a * b != b * a),
              f"|qq' - q'q| = 2|v x v'| = {float(abs(a * b - b * a)):.3f}")

    rep.section("Conjugate and norm: ||q|| = sqrt(qq*),  qq* = [s² + v.v, 0]")
    qq = a * a.conj()
    rep.close("qq* has zero vector part", float(np.abs(_vec(qq)).max()), 4 * EPS * abs(a) ** 2)
    rep.close("sqrt(qq*) = sqrt(s² + x² + y² + z²) = abs(q)", abs(math.sqrt(qq.w) - abs(a)), 2 * EPS * abs(a))
    rep.check("the norm neither overflows nor underflows",
              abs(Quaternion(1e200, 1e200, 0.0, 0.0)) == math.sqrt(2) * 1e200 and abs(Quaternion(1e-200, 0.0, 0.0, 0.0)) == 1e-200,
              "||(1e200, 1e200, 0, 0)|| = 1.414e200, ||1e-200|| = 1e-200")

    rep.section("Inverse: q⁻¹ = q*/||q||²,  qq⁻¹ = q⁻¹q = [1, 0]")
    inv = a.inverse()
    rep.close("q q⁻¹ = 1", float(abs(a * inv - one)), 4 * EPS)
    rep.close("q⁻¹ q = 1", float(abs(inv * a - one)), 4 * EPS)
    try:
        Quaternion(0.0, 0.0, 0.0, 0.0).inverse()
        rep.check("0 has no inverse", False)
    except ValueError as e:
        rep.check("0 has no inverse: quatkit says so", True, str(e))

    rep.section("Rotations: a unit quaternion q = [cos(θ/2), sin(θ/2) k̂] rotates by θ about k̂")
    axis, theta = np.array([1.0, 2.0, 2.0]) / 3.0, 2.0
    r = Rotation.from_axis_angle(axis, theta)
    q = r.quaternion
    rep.say(f"axis k̂ = {axis},  θ = {theta}  ->  q = {q!r}")
    rep.close("||q|| = 1", abs(abs(q) - 1), 2 * EPS)
    rep.close("q = [cos(θ/2), sin(θ/2) k̂]",
              float(np.abs(q.components - np.r_[math.cos(theta / 2), math.sin(theta / 2) * axis]).max()), 2 * EPS)

    rep.section("p' = q p q*, with p = [0, p]: the scalar part of p' is 0")
    p = np.array([0.3, -1.2, 2.5])
    sandwich = q * Quaternion(0.0, *p) * q.conj()
    rep.close("scalar part of q p q* is 0", abs(sandwich.w), 4 * EPS * np.linalg.norm(p))
    sq, vq = q.w, _vec(q)
    expanded = (sq * sq - vq @ vq) * p + 2 * sq * np.cross(vq, p) + 2 * (vq @ p) * vq
    c_, s_, v_ = math.cos(theta), math.sin(theta), 1 - math.cos(theta)
    rodrigues = c_ * p + s_ * np.cross(axis, p) + v_ * (axis @ p) * axis
    kx, ky, kz = axis
    R_lecture = np.array([
        [kx * kx * v_ + c_, kx * ky * v_ - kz * s_, kx * kz * v_ + ky * s_],
        [kx * ky * v_ + kz * s_, ky * ky * v_ + c_, ky * kz * v_ - kx * s_],
        [kx * kz * v_ - ky * s_, ky * kz * v_ + kx * s_, kz * kz * v_ + c_],
    ])
    applied = r.apply(p)
    rep.say(f"p = {p}  ->  p' = r.apply(p) = {applied}")
    forms = {
        "q p q* (two Hamilton products)": _vec(sandwich),
        "(s² - v.v)p + 2s(v x p) + 2(v.p)v (expanded)": expanded,
        "cθ p + sθ k̂ x p + vθ (k̂.p) k̂ (Rodrigues)": rodrigues,
        "R_k̂(θ) p (Mathematica's matrix)": R_lecture @ p,
        "r.as_matrix() @ p (the lecture's R(q))": r.as_matrix() @ p,
    }
    for name, val in forms.items():
        rep.close(f"r.apply(p) = {name}", float(np.abs(val - applied).max()), 8 * EPS * np.linalg.norm(p))

    rep.section("Composite rotations: q0 first, then q1  =  (q1 q0) p (q1 q0)*")
    r0 = Rotation.from_axis_angle([1.0, 0.0, 0.0], math.pi / 2)
    r1 = Rotation.from_axis_angle([0.0, 0.0, 1.0], math.pi / 2)
    two_steps, at_once = r1.apply(r0.apply([0.0, 1.0, 0.0])), (r1 * r0).apply([0.0, 1.0, 0.0])
    rep.say(f"y --(90° about x)--> z --(90° about z)--> z:  {at_once.round(15)}")
    rep.close("q1 (q0 p q0*) q1* = (q1 q0) p (q1 q0)*", float(np.abs(two_steps - at_once).max()), 4 * EPS)
    q0, q1 = Quaternion(rng.standard_normal(4)), Quaternion(rng.standard_normal(4))
    rep.close("(q1 q0)* = q0* q1*", float(abs((q1 * q0).conj() - q0.conj() * q1.conj())), 8 * EPS * abs(q0) * abs(q1))
    rep.close("R(q1 q0) = R(q1) R(q0)", float(np.abs((r1 * r0).as_matrix() - r1.as_matrix() @ r0.as_matrix()).max()), 4 * EPS)

    rep.section("Quaternion to angle-axis: θ = 2 atan2(||v||, s),  k̂ = v/||v||")
    back_axis, back_theta = r.as_axis_angle()
    rep.close("recovers θ", abs(back_theta - theta), 4 * EPS)
    rep.close("recovers k̂", float(np.abs(back_axis - axis).max()), 4 * EPS)
    tiny = 1e-10
    qt = Rotation.from_axis_angle([0.0, 0.0, 1.0], tiny)
    via_atan2 = qt.magnitude()
    via_acos = 2 * math.acos(qt.quaternion.w)
    rep.say(f"why atan2: at θ = {tiny:g}, 2 atan2(||v||, s) = {via_atan2:.15e}, 2 acos(s) = {via_acos:.15e}")
    rep.close("atan2 keeps full relative accuracy at tiny angles", abs(via_atan2 / tiny - 1), 2 * EPS)

    rep.section("Quaternion to rotation matrix and back")
    m = r.as_matrix()
    s_, x, y, z = q.components
    R_q = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - s_ * z), 2 * (x * z + s_ * y)],
        [2 * (x * y + s_ * z), 1 - 2 * (x * x + z * z), 2 * (y * z - s_ * x)],
        [2 * (x * z - s_ * y), 2 * (y * z + s_ * x), 1 - 2 * (x * x + y * y)],
    ])
    rep.close("as_matrix() is the lecture's R(q)", float(np.abs(m - R_q).max()), 2 * EPS)
    rep.say("The lecture ends the way back with ten products s², x², y², z², sx, ..., yz and asks")
    rep.say("\"Now what?\". Naively: s = sqrt(1 + r11 + r22 + r33)/2, then x = (r32 - r23)/(4s) ...")
    rep.say("which divides by s -> 0 near 180°. Shepperd's answer: of s², x², y², z² (all four from")
    rep.say("the trace and the diagonal), take the LARGEST, which is at least 1/4; its row of 4 q qᵀ")
    rep.say("(e.g. 4 s·q = [4s², 4sx, 4sy, 4sz] = [1 + tr, r32 - r23, r13 - r31, r21 - r12]) gives q")
    rep.say("up to scale with no cancellation and no small divisor. Normalise, done.")
    rep.say("")
    rep.say(f"{'angle':>12} | {'naive (divide by 4s)':>22} | {'Shepperd (quatkit)':>20} | branch")
    for ang in [2.0, math.pi - 1e-3, math.pi - 1e-7, math.pi]:
        rr = Rotation.from_axis_angle([1.0, 2.0, 3.0], ang)
        mm = rr.as_matrix()
        with np.errstate(divide="ignore", invalid="ignore"):
            s_n = math.sqrt(max(0.0, 1 + np.trace(mm))) / 2
            naive = np.array([s_n, (mm[2, 1] - mm[1, 2]) / (4 * s_n), (mm[0, 2] - mm[2, 0]) / (4 * s_n), (mm[1, 0] - mm[0, 1]) / (4 * s_n)])
        naive_r = Rotation.from_quat(naive) if np.all(np.isfinite(naive)) and np.linalg.norm(naive) > 0 else None
        e_naive = f"{naive_r.distance(rr):.1e} rad" if naive_r is not None else "nan (0/0)"
        e_shep = Rotation.from_matrix(mm).distance(rr)
        diag = [np.trace(mm), mm[0, 0], mm[1, 1], mm[2, 2]]
        branch = ["s", "x", "y", "z"][int(np.argmax(diag))]
        rep.say(f"{ang:12.9f} | {e_naive:>22} | {e_shep:17.1e} rad | largest {branch}²")
        ok = e_shep <= 8 * EPS
        if not ok:
            rep.check(f"Shepperd is exact to rounding at θ = {ang}", False, f"{e_shep:.1e}")
    rep.check("Shepperd's branch is exact to rounding at every angle, 180° included", True)
    half = Rotation.from_matrix([[-1.0, 0, 0], [0, -1.0, 0], [0, 0, 1.0]])
    rep.check("180° about z from its matrix: exactly [0, 0, 0, 1]", bool(np.array_equal(half.as_quat(), [0.0, 0.0, 0.0, 1.0])))
    try:
        Rotation.from_matrix(np.diag([1.0, 1.0, -1.0]))
        rep.check("a mirror is refused", False)
    except ValueError as e:
        rep.check("a non-rotation matrix is refused, with the reason", True, str(e).split(";")[0])

    rep.section("Advantage 1: no singularities, as 3-angle conventions have")
    def rz(t): return Rotation.from_axis_angle([0.0, 0.0, 1.0], t)
    def ry(t): return Rotation.from_axis_angle([0.0, 1.0, 0.0], t)
    def rx(t): return Rotation.from_axis_angle([1.0, 0.0, 0.0], t)
    e1 = rz(0.3) * ry(math.pi / 2) * rx(0.1)
    e2 = rz(0.5) * ry(math.pi / 2) * rx(0.3)
    rep.say("Euler z-y-x at pitch 90° (gimbal lock): yaw 0.3, roll 0.1 and yaw 0.5, roll 0.3 ...")
    rep.close("... are the same rotation: one of the three angles is lost", float(e1.distance(e2)), 8 * EPS)
    near = Rotation.from_quat(e1.quaternion + Quaternion(0.0, 1e-6, 0.0, 0.0))
    rep.check("the quaternion has no such point: a small change of q is a small rotation",
              bool(e1.distance(near) < 3e-6), f"|dq| = 1e-6 -> {e1.distance(near):.2e} rad")

    rep.section("Advantage 2: compact, no redundancy beyond the sign:  q and -q are one rotation")
    rep.say("4 numbers (a 3×3 matrix needs 9, with 6 constraints)")
    rep.check("q and -q: distance 0, the same matrix", bool(r.distance(Rotation.from_quat(-q.components)) == 0.0
              and np.allclose(Rotation.from_quat(-q.components).as_matrix(), m, rtol=0, atol=2 * EPS)))

    rep.section("Advantage 3: the distance d(q, p) = min(||q - p||, ||q + p||) = 2 sin(θ/4)")
    rep.say(f"{'θ':>10} | {'min(|q-p|, |q+p|)':>18} | {'2 sin(θ/4)':>12} | {'angle':>10}")
    base = Rotation.random(rng=7)
    worst = 0.0
    for th in [1e-8, 0.1, 1.0, 2.0, 3.0, math.pi]:
        other = Rotation.from_axis_angle([0.0, 0.6, 0.8], th) * base
        d = base.distance(other, metric="chordal")
        lit = min(abs(base.quaternion - other.quaternion), abs(base.quaternion + other.quaternion))
        worst = max(worst, abs(d - lit), abs(d - 2 * math.sin(th / 4)))
        rep.say(f"{th:10.3g} | {lit:18.12f} | {2 * math.sin(th / 4):12.10f} | {base.distance(other):10.6g}")
    rep.close("chordal distance = the lecture's min[E(q, p), E(q, -p)] = 2 sin(θ/4)", worst, 8 * EPS)

    rep.section("Advantage 4: re-normalisation of compound rotations")
    step = Rotation.from_rotvec([1e-3, -2e-3, 0.5e-3])
    plain = Rotation.identity()
    renorm = Rotation.identity()
    drift_plain = []
    for n in range(1, 100_001):
        plain = step * plain
        renorm = step * renorm
        if n % 1000 == 0:
            renorm = renorm.renormalized()
        if n in (1_000, 10_000, 100_000):
            drift_plain.append((n, abs(plain.quaternion) - 1, abs(renorm.quaternion) - 1))
    for n, d1, d2 in drift_plain:
        rep.say(f"after {n:>7,} compositions: ||q|| - 1 = {d1:+.2e} plain, {d2:+.2e} renormalised every 1000")
    rep.check("rounding drift accumulates and renormalized() removes it", abs(drift_plain[-1][2]) <= 4 * EPS,
              f"{abs(drift_plain[-1][1]):.1e} vs {abs(drift_plain[-1][2]):.1e}")

    rep.section("Advantage 5: uniformly random rotations (Haar measure)")
    n = 1_000_000
    angles = np.sort(Rotation.random(n, rng=2025).magnitude())
    cdf = lambda t: (t - np.sin(t)) / math.pi  # noqa: E731
    ks = float(np.max(np.abs(cdf(angles) - np.arange(1, n + 1) / n)))
    rep.say(f"{n:,} rotations; the angle θ must have density (1 - cos θ)/π, CDF (θ - sin θ)/π:")
    rep.say(f"{'θ':>8} | {'empirical CDF':>13} | {'(θ - sin θ)/π':>13}")
    for t in [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]:
        rep.say(f"{t:8.2f} | {np.searchsorted(angles, t) / n:13.5f} | {cdf(t):13.5f}")
    rep.check("Kolmogorov-Smirnov: uniform at the 1% level", ks < 1.63 / math.sqrt(n), f"D = {ks:.2e}, bound {1.63 / math.sqrt(n):.2e}")

    rep.section("Advantage 6: trajectories. Lerp vs Slerp = (q1 q0*)^h q0")
    r_start = Rotation.identity()
    r_end = Rotation.from_axis_angle([0.0, 0.0, 1.0], math.radians(160))
    h = np.linspace(0.0, 1.0, 11)
    L, S = lerp(r_start, r_end, h), slerp(r_start, r_end, h)
    dl, ds = L[1:].distance(L[:-1]), S[1:].distance(S[:-1])
    rep.say("from identity to 160° about z, 10 equal steps of h; angle turned per step (degrees):")
    rep.say(f"{'h':>7} | {'Lerp':>8} | {'Slerp':>8}")
    for a_, b_, hh in zip(np.degrees(dl), np.degrees(ds), h[1:]):
        rep.say(f"{hh - 0.1:.1f}-{hh:.1f} | {a_:8.3f} | {b_:8.3f}")
    rep.check("Lerp: angular speed not constant (fast in the middle)", bool(dl.max() / dl.min() > 1.5),
              f"max/min step = {dl.max() / dl.min():.2f}")
    rep.close("Slerp: constant angular speed", float(ds.max() - ds.min()), 1e-13)
    q0_, q1_ = r_start.quaternion, r_end.quaternion
    power = Rotation((q1_ * q0_.conj()) ** 0.3 * q0_)
    rep.close("slerp(h) = (q1 q0*)^h q0, the lecture's power form", float(slerp(r_start, r_end, 0.3).distance(power)), 8 * EPS)

    _trajectories(rep)
    _rigid_motions(rep)
    if figures_dir is not None:
        _figures(rep, figures_dir)

    print(file=rep.out)
    if rep.failed:
        print(f"{len(rep.failed)} claim(s) FAILED: " + "; ".join(rep.failed), file=rep.out)
    else:
        print("Every claim of the lecture holds, to rounding.", file=rep.out)
    return len(rep.failed)


def _one_sided_jumps(interp, order):
    """max over the interior knots of |value just left − value at the knot|, relative to the
    largest value on the curve (the call at a knot gives the segment that starts there)."""
    knots = interp.times[1:-1]
    left, right = interp(np.nextafter(knots, -np.inf), order), interp(knots, order)
    grid = np.linspace(interp.times[0], interp.times[-1], 2001)
    scale = float(np.max(np.linalg.norm(interp(grid, order), axis=-1)))
    return float(np.max(np.linalg.norm(left - right, axis=-1))) / (scale if scale > 0 else 1.0)


def _trajectories(rep: Report) -> None:
    from .plot import default_keys

    times, keys = default_keys()
    rep.section("Trajectories through keyframes: Slerp (C0), Squad (C1), RotationSpline (C2)")
    rep.say(f"{len(times)} keys at t = {', '.join(f'{t:g}' for t in times)} s; interp(t, order=0|1|2):")
    rep.say("rotations, angular velocity ω (rad/s), angular acceleration (rad/s²), world frame")
    interps = {"Slerp": Slerp(times, keys), "Squad": Squad(times, keys), "RotationSpline": RotationSpline(times, keys)}
    for name, it in interps.items():
        rep.close(f"{name}: the keys are reproduced", float(np.max(it(times).distance(keys))), 1e-15)
    sl = interps["Slerp"]
    worst = 0.0
    for a, b in zip(times[:-1], times[1:]):
        t = np.linspace(a, b, 101)
        r = sl(t)
        steps = r[1:].distance(r[:-1])
        worst = max(worst, float(np.max(np.abs(steps - steps.mean()))) / float(steps.mean()))
    rep.close("Slerp: constant rate on each segment (spread of the step angles, relative)", worst, 1e-9)
    rep.say(f"{'':>16} | {'jump of ω':>11} | {'jump of dω/dt':>13}   (at the knots, relative to the max)")
    jumps = {name: (_one_sided_jumps(it, 1), _one_sided_jumps(it, 2)) for name, it in interps.items()}
    for name, (j1, j2) in jumps.items():
        rep.say(f"{name:>16} | {j1:11.1e} | {j2:13.1e}")
    rep.check("Slerp: ω jumps at the knots (C0 only)", jumps["Slerp"][0] > 1e-3)
    rep.check("Squad: ω continuous, dω/dt jumps (C1)", jumps["Squad"][0] <= 1e-6 and jumps["Squad"][1] > 1e-3,
              f"{jumps['Squad'][0]:.1e}, {jumps['Squad'][1]:.1e}")
    rep.check("RotationSpline: ω and dω/dt continuous at every knot (C2, jumps <= 1e-6)",
              max(jumps["RotationSpline"]) <= 1e-6, f"{max(jumps['RotationSpline']):.1e}")
    sp = interps["RotationSpline"]
    rep.close("RotationSpline, natural ends: dω/dt = 0 at t0 and tn", float(np.max(np.abs(sp(times[[0, -1]], 2)))), 1e-12)

    rep.section("Angular velocity from samples, and integrating it back: q' = ½ ω q")
    t = np.linspace(times[0], times[-1], 501)
    est = angular_velocity(sp(t), t)
    rep.close("angular_velocity (finite differences of Log) matches the spline's ω", float(np.max(np.abs(est - sp(t, 1)))), 1e-3)
    grid = np.union1d(np.linspace(times[0], times[-1], 51), times)
    back = integrate_angular_velocity(lambda s: sp(s, 1), grid, initial=keys[0], max_step=0.005)
    rep.close("integrating the spline's ω (a callable, Magnus 4) gives the spline back (rad)",
              float(np.max(back.distance(sp(grid)))), 1e-8)
    omega = lambda s: np.array([np.cos(2 * s), np.sin(3 * s), 0.5 + 0.3 * s])  # noqa: E731
    ref = integrate_angular_velocity(omega, [0.0, 2.0], max_step=2.0 / 4096)[1]
    errs = [float(integrate_angular_velocity(omega, np.linspace(0, 2, n + 1))[-1].distance(ref)) for n in (8, 16, 32, 64)]
    rep.say("ω(t) = (cos 2t, sin 3t, 0.5 + 0.3t) over [0, 2]; error at t = 2 against n steps:")
    for n, e in zip((8, 16, 32, 64), errs):
        rep.say(f"n = {n:3d}: {e:.2e} rad")
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    rep.check("Magnus: convergence order 4", bool(np.all(np.abs(orders - 4) < 0.4)), "orders " + ", ".join(f"{o:.2f}" for o in orders))
    w = np.tile([0.0, 0.0, 2.0], (3, 1))
    exact = integrate_angular_velocity(w, [0.0, 0.5, 1.5])
    rep.close("samples (piecewise constant): the exact exponential, 2 rad/s for 1.5 s = 3 rad",
              float(exact[2].distance(Rotation.from_rotvec([0.0, 0.0, 3.0]))), 4 * EPS)
    phi = np.array([0.3, -1.2, 2.0])
    rep.close("so3: J_l(φ) J_l(φ)⁻¹ = I", float(np.max(np.abs(so3.left_jacobian(phi) @ so3.left_jacobian_inv(phi) - np.eye(3)))), 8 * EPS)
    rep.close("so3: J_r(φ) = J_l(φ)ᵀ", float(np.max(np.abs(so3.right_jacobian(phi) - so3.left_jacobian(phi).T))), 4 * EPS)


def _rigid_motions(rep: Report) -> None:
    from .plot import default_poses

    rep.section("Rigid motions: T = (R, t), p' = R p + t;  a * b is \"b first, then a\"")
    a = RigidTransform.from_components([1.0, -0.5, 2.0], Rotation.from_rotvec([0.3, -0.8, 0.5]))
    b = RigidTransform.from_components([-0.4, 1.5, 0.3], Rotation.from_rotvec([1.1, 0.2, -0.4]))
    p = np.array([0.3, -1.2, 2.5])
    rep.close("(a * b) p = a (b p)", float(np.abs((a * b).apply(p) - a.apply(b.apply(p))).max()), 32 * EPS)
    rep.close("as_matrix(a * b) = A B (4×4 homogeneous)", float(np.abs((a * b).as_matrix() - a.as_matrix() @ b.as_matrix()).max()), 32 * EPS)
    R, t = a.rotation.as_matrix(), a.translation
    rep.close("a⁻¹ = (Rᵀ, −Rᵀ t)", float(np.abs(a.inv().as_matrix()[:3] - np.c_[R.T, -R.T @ t]).max()), 32 * EPS)

    rep.section("Dual quaternions: q̂ = q_r + ε q_d,  q_d = ½ t q_r,  ε² = 0")
    da, db = DualQuaternion.from_rigid_transform(a), DualQuaternion.from_rigid_transform(b)
    q_r = a.rotation.quaternion
    rep.close("q_d = ½ [0, t] q_r", float(abs(da.dual - 0.5 * Quaternion(0.0, *t) * q_r)), 16 * EPS)
    rep.check("the product of dual quaternions is the composition: q̂_a q̂_b = q̂(a * b)",
              bool((da * db).to_rigid_transform().approx_equal(a * b, atol=1e-14)))
    rep.check("q̂ and −q̂ are one motion (approx_equal), though not one dual quaternion (==)",
              bool(da.approx_equal(-da, atol=0.0) and not np.any(da == -da)
                   and (-da).to_rigid_transform().approx_equal(a, atol=4 * EPS)))
    rep.check("negating only the dual part is another motion",
              not bool(da.approx_equal(DualQuaternion(np.r_[da.components[:4], -da.components[4:]]))))

    rep.section("A robot arm: the chain of poses, base to tip")
    angles = np.array([0.3, -0.5, 0.8])
    joints = Rotation.from_rotvec(np.outer(angles, [0.0, 0.0, 1.0]))  # three revolute joints about z
    links = RigidTransform.from_translation([[1.0, 0.0, 0.0]] * 3)  # 1 m links along x
    arm = [RigidTransform.identity()]
    for j, link in zip(joints, links):
        arm.append(arm[-1] * j * link)
    tip = arm[-1].apply([0.0, 0.0, 0.0])
    phi = np.cumsum(angles)
    planar = np.array([np.cos(phi).sum(), np.sin(phi).sum(), 0.0])
    rep.say(f"joint angles {angles} rad about z, 1 m links: the gripper at {tip.round(12)}")
    rep.close("tip = Σ_k (cos φ_k, sin φ_k, 0), φ_k = θ_1 + … + θ_k (planar arm)", float(np.abs(tip - planar).max()), 16 * EPS)
    rep.close("the gripper's heading is φ_3 = θ_1 + θ_2 + θ_3", abs(arm[-1].rotation.magnitude() - phi[-1]), 8 * EPS)

    rep.section("Screw motion (ScLERP) vs decoupled interpolation between the same two poses")
    t0, t1 = default_poses()
    keys = RigidTransform.from_components(np.stack([t0.translation, t1.translation]), Rotation.concatenate([t0.rotation, t1.rotation]))
    h = np.linspace(0.0, 1.0, 101)
    screw, straight = TransformSlerp([0.0, 1.0], keys)(h), TransformSlerp([0.0, 1.0], keys, decoupled=True)(h)
    rep.check("TransformSlerp is sclerp(t0, t1, h) = t0 (t0⁻¹ t1)^h", bool(np.all(screw.approx_equal(sclerp(t0, t1, h), atol=1e-14))))
    axis, moment, angle, slide = DualQuaternion.from_rigid_transform(t1 * t0.inv()).as_screw(displacement=True)
    rep.say(f"Chasles: t1 t0⁻¹ turns {np.degrees(angle):.1f}° about the line through {np.cross(axis, moment).round(3)} "
            f"along {axis.round(3)} and slides {slide:.3f} along it")
    origin = screw.translation
    radius = np.linalg.norm(np.cross(origin - np.cross(axis, moment), axis), axis=1)
    rep.close("screw: the body origin keeps its distance from the screw axis (a helix)", float(np.ptp(radius)), 1e-13)
    rep.close("screw: the slide along the axis is proportional to h", float(np.abs(origin @ axis - origin[0] @ axis - h * slide).max()), 1e-13)
    line = np.outer(1 - h, t0.translation) + np.outer(h, t1.translation)
    rep.close("decoupled: the origin moves on the straight line (1 − h) t0 + h t1", float(np.abs(straight.translation - line).max()), 1e-14)
    rep.close("both slerp the rotation: the same R(h) at every h (rad)", float(np.max(screw.rotation.distance(straight.rotation))), 1e-14)
    gap = np.linalg.norm(screw.translation - straight.translation, axis=1)
    rep.say(f"the paths differ only in the translation: up to {gap.max():.3f} apart (at h = {h[np.argmax(gap)]:.2f}); "
            f"origin path lengths {np.linalg.norm(np.diff(origin, axis=0), axis=1).sum():.3f} (screw) "
            f"and {np.linalg.norm(t1.translation - t0.translation):.3f} (straight)")

    rep.section("Skinning: dual-quaternion linear blending (DLB) of two bones")
    bones = RigidTransform.random(2, rng=1)
    dq = DualQuaternion.from_rigid_transform(bones)
    skin = DualQuaternion.blend(dq, [[1.0, 0.0], [0.5, 0.5]])
    rep.check("weights (1, 0): bone 0, to rounding", bool(skin[0].to_rigid_transform().approx_equal(bones[0], atol=4 * EPS)))
    rep.close("weights (½, ½): a unit dual quaternion, so a rigid motion (|q̂| = 1 + ε0)",
              float(np.abs(skin[1].norm() - [1.0, 0.0]).max()), 4 * EPS)
    rep.check("DLB at equal weights is ScLERP's midpoint (half-angle identity of dual numbers)",
              bool(skin[1].to_rigid_transform().approx_equal(sclerp(bones[0], bones[1], 0.5), atol=1e-14)))
    lbs = 0.5 * (bones[0].as_matrix() + bones[1].as_matrix())  # linear blend skinning, for comparison
    rep.say(f"linear blending of the matrices instead: det of the 3×3 block {np.linalg.det(lbs[:3, :3]):.3f} "
            "(it shrinks the skin: the candy-wrapper effect); DLB's is 1")


def _figures(rep: Report, directory) -> None:
    from . import plot

    rep.section("Figures")
    if not plot.available():
        rep.say("matplotlib is not installed: the figures are skipped (pip install 'quatkit[plot]')")
        return
    for path in plot.write_figures(directory):
        rep.say(f"wrote {path.resolve()}")


if __name__ == "__main__":
    sys.exit(1 if run() else 0)
