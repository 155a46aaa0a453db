"""Command line: ``python -m quatkit demo`` (or the ``quatkit`` console script)."""

from __future__ import annotations

import argparse
import sys


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="quatkit", description="quatkit: quaternions and 3-D rotations")
    sub = parser.add_subparsers(dest="command")
    sub.add_parser("demo", help="the lecture 'Introduction to quaternions', slide by slide, computed with quatkit")
    sub.add_parser("version", help="print the version")
    args = parser.parse_args(argv)
    if args.command == "demo":
        from .demo import run

        return 1 if run() else 0
    if args.command == "version":
        from . import __version__

        print(__version__)
        return 0
    parser.print_help()
    return 2


if __name__ == "__main__":
    sys.exit(main())
