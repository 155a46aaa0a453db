"""Command line: ``python -m quatkit demo`` (or the ``quatkit`` console script)."""

from __future__ import annotations

import argparse
import sys


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="quatkit", description="quatkit: quaternions and 3-D rotations")
    sub = parser.add_subparsers(dest="command")
    demo = sub.add_parser("demo", help="the lecture 'Introduction to quaternions', slide by slide, computed with quatkit, "
                                       "with trajectories and the lecture's figures")
    demo.add_argument("--out", metavar="DIR", default="quatkit-figures",
                      help="where to write the figures (PNG; default ./quatkit-figures)")
    demo.add_argument("--no-figures", action="store_true", help="do not draw the figures")
    sub.add_parser("version", help="print the version")
    args = parser.parse_args(argv)
    if args.command == "demo":
        from .demo import run

        return 1 if run(figures_dir=None if args.no_figures else args.out) else 0
    if args.command == "version":
        from . import __version__

        print(__version__)
        return 0
    parser.print_help()
    return 2


if __name__ == "__main__":
    sys.exit(main())
