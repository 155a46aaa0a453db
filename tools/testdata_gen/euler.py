"""Section ``euler``: the quaternion of Euler angles, 24 sequences.

Reference: products of elementary rotations ``q_e(t) = [cos t/2, sin t/2 e]``
about the coordinate axes (``oracle.euler_to_quat``), canonical sign.  Lower
case sequences are extrinsic (fixed axes): ``"abc"(a0, a1, a2) ->
q_c(a2) q_b(a1) q_a(a0)``; upper case are intrinsic (moving axes):
``"ABC"(a0, a1, a2) -> q_A(a0) q_B(a1) q_C(a2)``, the same as scipy's
``from_euler``.  Per sequence: 20 random triples (middle angle in [0, pi]
for proper sequences, [-pi/2, pi/2] for Tait-Bryan ones), the middle angle at
each gimbal lock -/+ 10^-k, k = 1..15, approached from inside that range, and
5 at each lock as a double.
Checks: ``R(q)`` equals the product of elementary matrices about the fixed
axes (extrinsic) or the composition of rotations about the literally moved
axes (intrinsic), and ``"ABC"(a0, a1, a2) = "cba"(a2, a1, a0)``; on exact data
also the textbook yaw-pitch-roll formula.
"""

from mpmath import mp, mpf

from .oracle import (PI_D, ZERO, canonical_sign, euler_is_proper, euler_semantic, euler_to_quat, mpv, rotmat,
                     to_double)
from .section import Deviation, Spec, assert_unit_canonical, close, dist_pm, maxdiff, stored

TOL = mpf(10) ** -50

SEQUENCES = (["xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
              "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"] +
             ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
              "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"])


def reference(e):
    return {"q": euler_to_quat(e["seq"], mpv(e["angles"]))}


def _angle_pm_pi(S):
    """Uniform double in (-pi, pi]."""
    return to_double(mp.pi - 2 * mp.pi * mpf(S.random()))


def generate(sec, S, n_random=20):
    """Per sequence: random (20), near gimbal lock from inside the canonical
    range of the middle angle (lock -/+ 10^-k, k = 1..15, for both locks) and
    exactly at the lock as a double (5 + 5)."""
    half_pi_d = to_double(mp.pi / 2)
    for seq in SEQUENCES:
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


def identities(S):
    for seq in SEQUENCES:
        for _ in range(3):
            ang = (S.uniform(-4, 4), S.uniform(-4, 4), S.uniform(-4, 4))
            q = euler_to_quat(seq, ang)
            assert close(rotmat(q), euler_semantic(seq, ang), TOL), seq
            other = seq.swapcase()[::-1]            # ABC(a,b,c) == cba(c,b,a)
            assert close(euler_to_quat(other, ang[::-1]), q, TOL), seq
    # textbook yaw-pitch-roll (intrinsic ZYX) formula
    y, p, r = S.uniform(-3, 3), S.uniform(-1.5, 1.5), S.uniform(-3, 3)
    cy, sy, cp, sp = mp.cos(y / 2), mp.sin(y / 2), mp.cos(p / 2), mp.sin(p / 2)
    cr, sr = mp.cos(r / 2), mp.sin(r / 2)
    ypr = canonical_sign((cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr,
                          cy * sp * cr + sy * cp * sr, sy * cp * cr - cy * sp * sr))
    assert close(euler_to_quat("ZYX", (y, p, r)), ypr, TOL)


def check(entries, labels, sample_every):
    assert_unit_canonical(entries)
    dev = Deviation("R(q) vs the semantic construction, ABC = cba")
    for e in entries:
        q = stored(e, "q")
        ang = mpv(e["angles"])
        dev.see(maxdiff(rotmat(q), euler_semantic(e["seq"], ang)))
        other = e["seq"].swapcase()[::-1]
        dev.see(dist_pm(euler_to_quat(other, ang[::-1]), q))
    return dev.verify()


SECTIONS = [Spec("euler", ("seq", "angles"), reference, generate, identities, check)]
