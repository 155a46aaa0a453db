"""Section ``axis_angle``: the quaternion of a rotation given by axis and angle.

Reference: ``q = [cos(theta/2), sin(theta/2) axis/|axis|]`` for an axis of any
length and theta in [-2pi, 2pi], with no sign normalisation
(``oracle.quat_axis_angle``).  Cases: special angles (0, +-pi, +-2pi, +-pi/2,
1e-300, the smallest subnormal) about coordinate and random axes, tiny angles
(1e-300..1e-5), axes of length 1e-150..1e150, and uniform angles.
Checks: q is unit, ``R(q)`` fixes the axis, and the rotation angle of q is
the distance of theta to the nearest multiple of 2pi.
"""

from mpmath import mp, mpf

from .oracle import PI_D, dbl, matvec, mpv, quat_axis_angle, rotation_angle, rotmat, to_double, vnorm
from .section import Deviation, Spec, maxdiff, stored, unit


def reference(e):
    return {"q": quat_axis_angle(mpv(e["axis"]), mpf(e["angle"]))}


def generate(sec, S, n=300):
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
    rest = n - len(sec)
    sec.add("uniform_-2pi_2pi",
            ({"axis": axis(), "angle": to_double(S.uniform(-2 * mp.pi, 2 * mp.pi))}
             for _ in range(rest)))


def check(entries, labels, sample_every):
    norm = Deviation("| |q| - 1 |")
    fixed = Deviation("|R(q) k - k|")
    angle = Deviation("angle(q) vs |theta| mod 2pi")
    for e in entries:
        q = stored(e, "q")
        k = unit(mpv(e["axis"]))
        theta = mpf(e["angle"])
        norm.see(abs(vnorm(q) - 1))
        fixed.see(maxdiff(matvec(rotmat(q), k), k))
        angle.see(abs(rotation_angle(q) - abs(theta - 2 * mp.pi * mp.nint(theta / (2 * mp.pi)))))
    return ", ".join(d.verify() for d in (norm, fixed, angle))


SECTIONS = [Spec("axis_angle", ("axis", "angle"), reference, generate, check=check)]
