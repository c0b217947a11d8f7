"""Fingerprints of a run's result files, to show a change kept the results.

Prints the SHA-256 of ``trace.npz``, ``laws.json``, ``evaluation.json``, the
four PDDL files and each demo record (``playpen.fingerprints``: a demo record
is hashed without the planner's wall-clock times). With ``--against OTHER``
it compares two runs file by file and exits 1 when any differs.

    .venv/bin/python benchmarks/run_hashes.py runs/default
    .venv/bin/python benchmarks/run_hashes.py runs/after --against runs/before
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from playpen.fingerprints import fingerprints


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--against", type=Path, help="another run to compare with")
    args = parser.parse_args()
    mine = fingerprints(args.run)
    other = fingerprints(args.against) if args.against else {}
    differ = 0
    for name in sorted(set(mine) | set(other)):
        here = mine.get(name, "(missing)")
        line = f"{name:22} {here[:16]}"
        if args.against:
            there = other.get(name, "(missing)")
            same = here == there
            differ += not same
            line += "  same" if same else f"  DIFFERS from {there[:16]}"
        print(line)
    if args.against:
        print(f"{len(mine)} files, {differ} differ")
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
