"""Fingerprints of a run's result files, to show a change kept the results.

Prints the SHA-256 of ``trace.npz``, ``laws.json``, ``evaluation.json``, the
four PDDL files and each demo record; a demo record is hashed without its
``planner_seconds`` (the planner's wall-clock times, the one field that
differs between two runs of the same experiment). With ``--against OTHER``
it compares two runs file by file and exits 1 when any differs.

    .venv/bin/python benchmarks/run_hashes.py runs/default
    .venv/bin/python benchmarks/run_hashes.py runs/after --against runs/before
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

FILES = (
    "trace.npz",
    "laws.json",
    "evaluation.json",
    "domain-laws.pddl",
    "problem-laws.pddl",
    "domain-pose.pddl",
    "problem-pose.pddl",
)
WALL_CLOCK = ("planner_seconds",)


def fingerprints(run: Path) -> dict[str, str]:
    """File name -> SHA-256 (hex) of each result file of ``run`` that exists."""
    found = {}
    for name in FILES:
        path = run / name
        if path.exists():
            found[name] = hashlib.sha256(path.read_bytes()).hexdigest()
    for path in sorted(run.glob("demo-*.json")):
        record = json.loads(path.read_text())
        for key in WALL_CLOCK:
            record.pop(key, None)
        text = json.dumps(record, sort_keys=True)
        found[path.name] = hashlib.sha256(text.encode()).hexdigest()
    return found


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
