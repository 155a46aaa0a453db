"""Coefficients of the polynomial in quatkit's vectorised atan (crates/quatkit/src/simd/math.rs).

atan(u) = u + u^3 R(u^2) on |u| <= tan(pi/16): R is the Chebyshev interpolant (near-minimax)
of (atan(sqrt z) - sqrt z) / z^(3/2) on z in [0, tan(pi/16)^2], computed at 60 digits with
mpmath and printed as f64 literals in the order Horner's scheme uses them (z^0 first), with the
worst relative error of u + u^3 R(u^2) (exact arithmetic) over 20,000 points. Also prints the
two-part (hi + lo) constants the range reduction needs: atan(c) for the rounded centre
c = tan(pi/8), pi/4 and pi/2, and the three-part split of pi/2 for sin/cos (Cody-Waite).

    python3 tools/simd_polynomials.py [degree]
"""
import sys

import struct

import mpmath as mp

mp.mp.dps = 60


def cheb_fit(f, a, b, n):
    """Coefficients (power basis, z^0 first) of the degree-n Chebyshev interpolant of f on [a, b]."""
    nodes = [(a + b) / 2 + (b - a) / 2 * mp.cos(mp.pi * (k + mp.mpf(1) / 2) / (n + 1)) for k in range(n + 1)]
    # solve the Vandermonde system at the Chebyshev nodes (well conditioned at 60 digits)
    A = mp.matrix([[x**j for j in range(n + 1)] for x in nodes])
    y = mp.matrix([f(x) for x in nodes])
    return list(mp.lu_solve(A, y))


def main():
    deg = int(sys.argv[1]) if len(sys.argv) > 1 else 9
    umax = mp.tan(mp.pi / 16)
    zmax = umax**2

    def R(z):
        if z == 0:
            return mp.mpf(-1) / 3
        s = mp.sqrt(z)
        return (mp.atan(s) - s) / (z * s)

    c = cheb_fit(R, mp.mpf(0), zmax, deg)
    c64 = [float(x) for x in c]
    worst = mp.mpf(0)
    for k in range(1, 20001):
        u = umax * k / 20000
        z = u * u
        r = mp.mpf(0)
        for x in reversed(c64):
            r = r * z + mp.mpf(x)
        approx = u + u**3 * r
        worst = max(worst, abs(approx / mp.atan(u) - 1))
    print(f"// R(z), degree {deg}, worst relative error {mp.nstr(worst, 3)} (exact arithmetic, f64 coefficients)")
    print("const ATAN_R: [f64; %d] = [%s];" % (len(c64), ", ".join(repr(x) for x in c64)))
    centre = float(mp.tan(mp.pi / 8))
    # the f32 lanes reduce about the centre rounded to f32: their base angle is atan of that
    centre32 = float(struct.unpack("f", struct.pack("f", centre))[0])
    for name, v in [("ATAN_C1 (atan of the rounded centre tan(pi/8))", mp.atan(mp.mpf(centre))),
                    ("ATAN_C1_F32 (atan of the centre rounded to f32)", mp.atan(mp.mpf(centre32))),
                    ("PI_4", mp.pi / 4), ("PI_2", mp.pi / 2)]:
        hi = float(v)
        lo = float(v - mp.mpf(hi))
        print(f"// {name}: hi {hi!r}, lo {lo!r}")
    print(f"// centre tan(pi/8) = {centre!r}")
    for ty, bits in [("f64", 53), ("f32", 24)]:
        rest = mp.pi / 2
        parts = []
        for _ in range(3):
            with mp.workprec(bits):
                p = +rest
            parts.append(p)
            rest -= p
        print(f"// pi/2 in three {ty} parts: " + ", ".join(repr(float(p)) for p in parts))


if __name__ == "__main__":
    main()
