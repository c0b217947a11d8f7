"""Fingerprints of a run's result files, to show that two runs gave the same results.

:func:`fingerprints` hashes (SHA-256) ``trace.npz``, ``laws.json``,
``evaluation.json``, the four PDDL files and each push demo's record; a demo
record is hashed without ``planner_seconds``, the planner's wall-clock times,
the one field that differs between two runs of the same experiment. The
report and the timings are left out: they record wall-clock time.
``benchmarks/run_hashes.py`` prints them; the tests compare a sweep's run
with ``playpen run``'s by them.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

__all__ = ["RESULT_FILES", "fingerprints"]

RESULT_FILES = (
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
    for name in RESULT_FILES:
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
