#!/usr/bin/env python3
"""Deterministic generator of high-precision test vectors for quatkit.

Writes ``testdata/vectors.json`` (format: ``testdata/README.md``) with the
package ``tools/testdata_gen`` (the reference math in ``oracle``, one module
per section).  Every input is an IEEE double; every reference output is
computed with mpmath at 60 digits from those exact inputs, confirmed at 90,
and stored as ``X`` (nearest double) and ``X_lo = double(exact - X)``.
Each section draws from its own random stream seeded from its name.
Only mpmath and the Python standard library are used.

Usage::

    python3 tools/gen_testdata.py            # generate + self-check
    python3 tools/gen_testdata.py --check    # only validate the existing file
"""

import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from testdata_gen import vectorfile  # noqa: E402
from testdata_gen.oracle import DPS  # noqa: E402
from testdata_gen.sampling import SEED  # noqa: E402

DEFAULT_OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                           "testdata", "vectors.json")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=DEFAULT_OUT, help="output path")
    ap.add_argument("--check", action="store_true",
                    help="only validate the existing file (no regeneration)")
    ap.add_argument("--sample-every", type=int, default=10,
                    help="recompute every N-th entry when checking (1 = all)")
    args = ap.parse_args(argv)

    def log(line):
        print(line, flush=True)

    t0 = time.time()
    if not args.check:
        log("generating %s (seed %d, dps %d)" % (args.out, SEED, DPS))
        vectorfile.generate(args.out, log)
        log("generated in %.1f s" % (time.time() - t0))
    vectorfile.check_identities(log)
    vectorfile.check_file(args.out, sample_every=args.sample_every, log=log)
    log("total %.1f s" % (time.time() - t0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
