"""How fast the command line answers: ``--help``, ``config`` and a malformed option.

Each command runs ``--repeats`` times in a fresh process, as a user would type
it, beside the baseline ``python -c pass`` of the same interpreter, in the same
run; prints the median wall time of each, and its ratio to the baseline. The
raw figures are kept in ``benchmarks/results/bench_startup-<time>.json``.
Aim (issue 37): each within 0.3 s.

    .venv/bin/python benchmarks/bench_startup.py
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

from keep import keep_result

PLAYPEN = str(Path(sys.executable).with_name("playpen"))
COMMANDS = {
    "python -c pass": [sys.executable, "-c", "pass"],
    "playpen --help": [PLAYPEN, "--help"],
    "playpen config": [PLAYPEN, "config"],
    "playpen run --bogus": [PLAYPEN, "run", "--bogus"],
}
AIM = 0.3


def timed(command: list[str]) -> float:
    """The wall seconds of one run of ``command`` (its output discarded)."""
    began = time.perf_counter()
    subprocess.run(command, capture_output=True, check=False)
    return time.perf_counter() - began


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    for command in COMMANDS.values():
        timed(command)  # warm the file cache
    seconds = {name: [] for name in COMMANDS}
    for _ in range(args.repeats):  # interleaved, so that each meets the same load
        for name, command in COMMANDS.items():
            seconds[name].append(timed(command))
    base = statistics.median(seconds["python -c pass"])
    figures = {}
    print(f"{'command':24s} {'median s':>9s} {'max s':>7s} {'x baseline':>11s}  aim <= {AIM} s")
    for name, times in seconds.items():
        median = statistics.median(times)
        figures[name] = {"median": median, "max": max(times), "ratio": median / base}
        verdict = "" if name.startswith("python") else ("met" if median <= AIM else "NOT MET")
        print(f"{name:24s} {median:9.3f} {max(times):7.3f} {median / base:11.1f}  {verdict}")
    path = keep_result("bench_startup", [], {"repeats": args.repeats, "commands": figures})
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
