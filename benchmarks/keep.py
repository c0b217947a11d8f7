"""Keeping a benchmark's raw result: its figures, with the command, seeds and commit.

Every figure a benchmark prints can be traced: :func:`keep_result` writes
``benchmarks/results/<name>-<UTC time>.json`` holding the command line, the
seeds, the commit the code was at (and whether the tree had changes not yet
committed), the machine, the date, and the figures themselves, as strict JSON
(a figure with no data, NaN, is null). A benchmark script imports it as a
sibling module (``from keep import keep_result``).
"""

from __future__ import annotations

import json
import math
import os
import platform
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from playpen.atomic import write_text

__all__ = ["RESULTS", "commit", "keep_result", "machine"]

RESULTS = Path(__file__).resolve().parent / "results"
"""Where the raw results are kept."""


def commit() -> dict[str, Any]:
    """The commit the code is at, and whether the tree has changes not committed."""
    root = Path(__file__).resolve().parent.parent

    def git(*args: str) -> str:
        done = subprocess.run(["git", *args], cwd=root, capture_output=True, text=True)
        return done.stdout.strip() if done.returncode == 0 else ""

    return {"commit": git("rev-parse", "HEAD") or None, "dirty": bool(git("status", "--porcelain"))}


def machine() -> dict[str, Any]:
    """What the figures were measured on: the system, the processor's kind, its cores and
    the Python."""
    return {
        "system": platform.platform(),
        "processor": platform.machine(),
        "cores": os.cpu_count(),
        "python": platform.python_version(),
    }


def keep_result(name: str, seeds: Sequence[int], figures: dict[str, Any]) -> Path:
    """Write the raw result of benchmark ``name`` on ``seeds``; the path written."""
    RESULTS.mkdir(parents=True, exist_ok=True)
    stamp = time.strftime("%Y%m%dT%H%M%SZ", time.gmtime())
    path = RESULTS / f"{name}-{stamp}.json"
    data = {
        "benchmark": name,
        "command": [Path(sys.executable).name, *sys.argv],
        "seeds": list(seeds),
        **commit(),
        "machine": machine(),
        "date": stamp,
        "figures": figures,
    }
    return write_text(path, json.dumps(_strict(data), indent=1, allow_nan=False) + "\n")


def _strict(value: Any) -> Any:
    """``value`` with every float that is not finite (NaN: a figure with no data) as null,
    so that the file is strict JSON."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {key: _strict(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [_strict(item) for item in value]
    return value
