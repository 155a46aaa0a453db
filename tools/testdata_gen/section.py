"""What a section of vectors.json is, how its entries are built and read back.

A ``Spec`` names a section and holds its four parts: the input field names,
the reference map (double inputs -> exact mp outputs), the generator (fills a
``Section`` from the section's own ``Sampler``) and the checks (identities of
the reference map on exact data, and independent checks of the stored file).

Entries follow the X / X_lo convention: inputs are stored as the doubles they
are; each output is evaluated at ``DPS`` (60) digits from those exact
doubles, confirmed at ``GUARD_DPS`` (90) digits (``reconcile``), and stored
as ``X`` (nearest double) and ``X_lo`` (the rounding residual).
"""

from mpmath import mp, mpf

from .oracle import DPS, GUARD_DPS, ONE, ZERO, split, vnorm
from .sampling import section_sampler, section_seed


class Spec:
    """One section: name, input fields, reference map, generator, checks.

    * ``reference(entry) -> {output name: mp value or tuple}``;
    * ``generate(sec, S)`` adds the cases to the ``Section`` sec, drawing only
      from ``S`` (the section's own sampler);
    * ``identities(S)`` (optional) asserts identities of the reference map on
      exact data drawn from ``S``, independent of the file;
    * ``check(entries, labels, sample_every)`` (optional) checks the stored
      entries (``labels[i]`` is the subset label of entry i) against an
      independent construction, asserts its bounds and returns a short
      summary of the worst deviations."""

    def __init__(self, name, inputs, reference, generate, identities=None, check=None):
        self.name = name
        self.inputs = tuple(inputs)
        self.reference = reference
        self.generate = generate
        self.identities = identities
        self.check = check

    @property
    def seed(self):
        """The seed of the section's random stream, derived from its name."""
        return section_seed(self.name)

    def build(self):
        """Generate the section from its own stream: a filled ``Section``."""
        sec = Section(self)
        self.generate(sec, section_sampler(self.name))
        return sec

    def run_identities(self):
        if self.identities is not None:
            self.identities(section_sampler("identities:" + self.name))


class Section:
    """Accumulates entries of one section with labelled index ranges."""

    def __init__(self, spec):
        self.spec = spec
        self.entries = []
        self.subsets = []

    def __len__(self):
        return len(self.entries)

    def add(self, label, inputs_iter):
        start = len(self.entries)
        for inputs in inputs_iter:
            self.entries.append(make_entry(self.spec, inputs))
        self.subsets.append([label, start, len(self.entries)])


# ---------------------------------------------------------------------------
# Building entries
# ---------------------------------------------------------------------------

def put(entry, name, value):
    """Store a reference output (scalar or vector) as ``name`` and ``name_lo``."""
    if isinstance(value, (list, tuple)):
        pairs = [split(c) for c in value]
        entry[name] = [p[0] for p in pairs]
        entry[name + "_lo"] = [p[1] for p in pairs]
    else:
        entry[name], entry[name + "_lo"] = split(value)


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


def as_input(v):
    """An input as stored in JSON: doubles (nested lists of doubles allowed),
    strings (Euler sequences) and None (``weights: null``) are kept as is."""
    if v is None or isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        return [as_input(c) for c in v]
    return float(v)


def make_entry(spec, inputs):
    """Build one JSON entry: the double inputs followed by X / X_lo outputs.

    The reference is evaluated at ``DPS`` digits and confirmed at
    ``GUARD_DPS`` digits (see ``reconcile``)."""
    entry = {}
    for k in spec.inputs:
        entry[k] = as_input(inputs[k])
    with mp.workdps(DPS):
        ref = spec.reference(entry)
    with mp.workdps(GUARD_DPS):
        guard = spec.reference(entry)
    for k, val in ref.items():
        put(entry, k, reconcile(val, guard[k]))
    return entry


# ---------------------------------------------------------------------------
# Reading entries back (for the checks)
# ---------------------------------------------------------------------------

# Below about 1e-290 a stored X_lo is subnormal and X + X_lo has only an
# absolute accuracy of about 5e-324: relative checks use this floor.
TINY = mpf("1e-290")


def stored(e, key):
    """hi + lo of a stored output as mpf (vector or scalar)."""
    hi, lo = e[key], e[key + "_lo"]
    if isinstance(hi, list):
        return tuple(mpf(h) + mpf(l) for h, l in zip(hi, lo))
    return mpf(hi) + mpf(lo)


def maxdiff(x, y):
    """max |x_i - y_i|."""
    return max(abs(a - b) for a, b in zip(x, y))


def dist_pm(x, y):
    """min(|x - y|, |x + y|) (max norm): distance up to sign."""
    return min(maxdiff(x, y), max(abs(a + b) for a, b in zip(x, y)))


def unit(v):
    """v / |v|."""
    n = vnorm(v)
    return tuple(c / n for c in v)


def close(a, b, tol):
    """All components of a and b within tol."""
    return all(abs(x - y) < tol for x, y in zip(a, b))


def assert_unit_canonical(entries, key="q", tol=mpf("1e-30")):
    """Every stored quaternion ``key`` is unit (to ``tol``) and has canonical
    sign (w >= 0, and the first nonzero component > 0)."""
    for idx, e in enumerate(entries):
        assert abs(vnorm(stored(e, key)) - 1) < tol, (key, idx)
        first = next(c for c in e[key] if c != 0)
        assert e[key][0] >= 0 and first > 0, (key, idx, e[key])


class Deviation:
    """The worst deviation of a check, asserted against a bound."""

    def __init__(self, what, bound=mpf("1e-28")):
        self.what = what
        self.bound = bound
        self.value = ZERO

    def see(self, value):
        self.value = max(self.value, value)

    def verify(self):
        """Assert the bound; return ``"<what> <worst>"``."""
        assert self.value < self.bound, (self.what, self.value, self.bound)
        return "%s %s" % (self.what, mp.nstr(self.value, 2))
