"""Deterministic sampling: the random streams and the input sets shared by sections.

Every section draws from its own ``Sampler`` seeded by ``section_seed(name)``
(SHA-256 of the generator seed and the section name), so adding, removing or
resizing a section changes no other section's vectors.  A ``Sampler`` takes
uniform doubles from ``random.Random`` (Mersenne Twister, specified by
Python) and does every non-trivial transformation of them (logarithms,
cosines, Box-Muller) in mpmath, which is pure Python: the output is
byte-for-byte reproducible and does not depend on the platform libm.
"""

import hashlib
import random

from mpmath import mp, mpf

from .oracle import ONE, dbl, mpv, qmul, qneg, quat_axis_angle, vnorm

SEED = 20250917


def section_seed(name):
    """Seed of the private random stream of the section (or other consumer)
    ``name``: the first 64 bits of sha256("<SEED>:<name>")."""
    h = hashlib.sha256(("%d:%s" % (SEED, name)).encode("ascii")).hexdigest()
    return int(h[:16], 16)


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


def section_sampler(name):
    """The private ``Sampler`` of the section ``name``."""
    return Sampler(section_seed(name))


# ---------------------------------------------------------------------------
# Random rotations
# ---------------------------------------------------------------------------

def rounded_unit_quat(S):
    """A random unit quaternion rounded to doubles: (double list, exact mp)."""
    qd = dbl(S.unit_quat())
    return qd, mpv(qd)


def rel_rotation(S, theta):
    """Unit quaternion of a rotation by theta about a random axis (in mp)."""
    return quat_axis_angle(S.direction(), theta)


def quat_input(S, theta, flip_prob=0.3, scale=None):
    """The input ``{"q": q}``: the double quaternion of a rotation by theta
    about a random axis, negated with probability ``flip_prob`` and
    optionally multiplied by ``scale``."""
    q = rel_rotation(S, theta)
    if S.random() < flip_prob:
        q = qneg(q)
    if scale is not None:
        q = tuple(scale * c for c in q)
    return {"q": dbl(q)}


def rotated_pair(S, theta, negate_q1=False, flip_prob=0.0):
    """(q0, q1) as doubles: q0 a random unit quaternion (rounded), q1 = q0 *
    rotation(theta) about a random axis, rounded, negated if ``negate_q1``
    or with probability ``flip_prob``."""
    q0d, q0 = rounded_unit_quat(S)
    q1 = qmul(q0, rel_rotation(S, theta))
    if negate_q1 or S.random() < flip_prob:
        q1 = qneg(q1)
    return q0d, dbl(q1)


def weights_or_null(S, n, prob=0.5):
    """``None`` (all weights 1) with probability ``prob``, else n doubles
    log-uniform in [0.1, 10]."""
    if S.random() < prob:
        return None
    return dbl([S.log_uniform(0.1, 10) for _ in range(n)])


# ---------------------------------------------------------------------------
# Fixed input sets
# ---------------------------------------------------------------------------

BASIS = [(1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0),
         (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0)]

# The 24 Hurwitz units: exactly unit in doubles.
HURWITZ = ([(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)] +
           [(a * 0.5, b * 0.5, c * 0.5, d * 0.5)
            for a in (1, -1) for b in (1, -1) for c in (1, -1) for d in (1, -1)])


def half_turn_matrices():
    """The 9 half-turn matrices with entries 0/+-1 (row-major int tuples):
    about the coordinate axes and about (e_i +- e_j)/sqrt(2)."""
    ms = [(1, 0, 0, 0, -1, 0, 0, 0, -1), (-1, 0, 0, 0, 1, 0, 0, 0, -1),
          (-1, 0, 0, 0, -1, 0, 0, 0, 1)]
    for i, j, k in ((0, 1, 2), (0, 2, 1), (1, 2, 0)):
        for s in (1, -1):
            m = [0] * 9
            m[3 * i + j] = m[3 * j + i] = s
            m[3 * k + k] = -1
            ms.append(tuple(m))
    return ms

