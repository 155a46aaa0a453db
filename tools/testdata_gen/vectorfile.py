"""Writing ``testdata/vectors.json`` and validating an existing one.

The file is one JSON object: ``meta`` (generator, mpmath version, precision,
seed, description, ``counts`` and ``subsets`` per section) followed by one
list of entries per section, in the order of ``SPECS``.  It is written with
fixed separators and no NaN/Infinity, so the same mpmath version gives the
same bytes on every platform.
"""

import hashlib
import json
import math
import os
import time

import mpmath

from . import SPECS
from .oracle import DPS, check_rounding
from .sampling import SEED
from .section import make_entry

GENERATOR = "tools/gen_testdata.py"
DESCRIPTION = ("quatkit reference vectors. Quaternions [w,x,y,z], Hamilton "
               "(ij=k), active rotations p'=q p q*, matrices row-major. "
               "Inputs are exact doubles; each output X was computed at "
               "60 digits from those inputs and rounded to nearest; "
               "X_lo = double(exact - X). subsets lists [label, start, "
               "stop) index ranges per section.")


def generate(path, log=print):
    """Generate every section from its own stream and write the file."""
    out = {"meta": None}
    counts = {}
    subsets = {}
    for spec in SPECS:
        t0 = time.time()
        sec = spec.build()
        out[spec.name] = sec.entries
        counts[spec.name] = len(sec.entries)
        subsets[spec.name] = sec.subsets
        log("  %-16s %5d  (%.1f s)" % (spec.name, counts[spec.name], time.time() - t0))
    out["meta"] = {
        "generator": GENERATOR,
        "mpmath_version": mpmath.__version__,
        "dps": DPS,
        "seed": SEED,
        "description": DESCRIPTION,
        "counts": counts,
        "subsets": subsets,
    }
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="ascii") as f:
        json.dump(out, f, separators=(",", ":"), allow_nan=False)
        f.write("\n")
    os.replace(tmp, path)


def check_identities(log=print):
    """Identities of the reference maps on exact data (independent of the file)."""
    check_rounding()
    n = 0
    for spec in SPECS:
        if spec.identities is not None:
            spec.run_identities()
            n += 1
    log("identities: OK (%d sections)" % n)


def _labels(subsets, n):
    labels = [None] * n
    for lab, a, b in subsets:
        for i in range(a, b):
            labels[i] = lab
    assert None not in labels, "entries outside every subset"
    return labels


def check_file(path, sample_every=10, log=print):
    """Validate an existing vectors.json.

    * structure, counts and finiteness (no NaN/Infinity);
    * every X_lo is at most half an ulp of X;
    * every ``sample_every``-th entry of every section is recomputed from its
      inputs and must reproduce X and X_lo bit for bit;
    * each section's own independent checks (``Spec.check``)."""

    def no_const(c):
        raise ValueError("non-finite constant %s in file" % c)

    with open(path, "rb") as f:
        raw = f.read()
    data = json.loads(raw, parse_constant=no_const)
    meta = data["meta"]
    assert meta["dps"] == DPS and meta["generator"] == GENERATOR
    names = [spec.name for spec in SPECS]
    assert list(data) == ["meta"] + names, list(data)
    bad = 0
    for spec in SPECS:
        entries = data[spec.name]
        assert meta["counts"][spec.name] == len(entries)
        for idx, e in enumerate(entries):
            for key, val in e.items():
                if key.endswith("_lo"):
                    hi = e[key[:-3]]
                    his = hi if isinstance(hi, list) else [hi]
                    los = val if isinstance(val, list) else [val]
                    for h, l in zip(his, los):
                        assert isinstance(h, float) and isinstance(l, float)
                        if h != 0 and abs(l) > math.ulp(h) / 2:
                            raise AssertionError("%s[%d].%s: |lo| > ulp/2" % (spec.name, idx, key))
            if idx % sample_every == 0:
                redo = make_entry(spec, {k: e[k] for k in spec.inputs})
                if redo != e:
                    bad += 1
                    log("MISMATCH %s[%d]" % (spec.name, idx))
    assert bad == 0, "%d recomputed entries differ" % bad
    log("file check: OK (%d sections, every %d-th entry recomputed bit for bit)"
        % (len(SPECS), sample_every))
    for spec in SPECS:
        entries = data[spec.name]
        labels = _labels(meta["subsets"][spec.name], len(entries))
        summary = spec.check(entries, labels, sample_every) if spec.check else "-"
        log("  %-16s %5d  %s" % (spec.name, len(entries), summary))
    log("size: %d bytes   sha256: %s" % (len(raw), hashlib.sha256(raw).hexdigest()))
