"""The whole chain over seeds: explore, learn, evaluate; which of the paper's findings hold.

For each seed of each set: explore the default config, ground it, mine the
candidate laws, evaluate every candidate, then check the paper's findings
(``playpen.report.findings``) against the accepted laws and their dependency
graph. Three sets by default, side by side:

- ``dev``: seeds 0-9, on which the method was developed;
- ``fresh``: seeds 100-109, first tried as a new user would, and the seeds
  the diagnosis of issue 12 was made on;
- ``paper``: seeds 100-109 with the paper's budget and protocol (4 x 5
  simulated minutes of babbling, one 5-minute evaluation episode per law,
  judged by its point estimates, no refinement);
- ``protocol`` (not run unless named): seeds 100-109 with the default
  exploration and the paper's protocol, which tells the budget's share from
  the protocol's.

More sets: ``--set-seeds NAME=FIRST-LAST``, e.g. ``unseen=200-209``, or
``--paper-set-seeds NAME=FIRST-LAST`` with the paper's budget and protocol
(``--sets`` with no name runs only these). Prints
one line per seed (findings that failed, undecided and marginal laws, stage
times), then per set the rate of seeds where all findings held and the push
law was accepted, and per finding the rate in each set. The baseline, from
the same runs, is the exploration stage: evaluation's time is reported as a
multiple of exploring (stage times summed over runs, each run on one
worker process), beside each set's wall time. The raw figures are kept in
``benchmarks/results/bench_evaluate-<time>.json``.

Each set is one ``playpen sweep`` (``playpen.sweep.run_sweep``: a Dask
local cluster, a whole run per worker) into ``OUT/<set>``, so its figures
come from the code users run, and ``OUT/<set>/sweep.html`` draws them. With
``--out DIR`` the runs are kept, and a later call does not redo a finished
run (the sweep's own resumption: every run is a pure function of its config
and seed).

    .venv/bin/python benchmarks/bench_evaluate.py                      # ~40 min
    .venv/bin/python benchmarks/bench_evaluate.py --sets fresh --out runs/bench
    .venv/bin/python benchmarks/bench_evaluate.py --sets dev --set-seeds unseen=200-209

Aims (issue 12): default config, all findings and the push law in at least 9
of 10 fresh seeds; the paper's protocol reported (aim 7 of 10).
"""

from __future__ import annotations

import argparse
import os
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from keep import keep_result

from playpen.config import Config, apply_overrides
from playpen.report.findings import FINDINGS, PUSH
from playpen.sweep import RunResult, SweepSpec, Variant, parse_seeds, run_sweep

PAPER = ("explore.episodes=4", "evaluate.protocol=paper")
SETS = {
    "dev": (range(10), ()),
    "fresh": (range(100, 110), ()),
    "paper": (range(100, 110), PAPER),
    "protocol": (range(100, 110), ("evaluate.protocol=paper",)),
}
DEFAULT_SETS = ("dev", "fresh", "paper")
STAGES = ("explore", "learn", "evaluate")


@dataclass(frozen=True)
class Outcome:
    """One seed's findings, its push law's verdict, and its open verdicts."""

    found: dict[str, bool]
    push: str
    open: list[str]
    times: dict[str, float]

    @classmethod
    def of(cls, result: RunResult) -> Outcome:
        """A sweep's result of one run as the benchmark counts it (a failed run: no
        finding held)."""
        if not result.ok:
            return cls(dict.fromkeys(FINDINGS, False), f"failed ({result.error})", [], {})
        laws = {law.id: law for law in result.laws}
        push = laws[PUSH].verdict if PUSH in laws else "not learned"
        opened = [
            f"{law.id} {'marginal' if law.marginal else law.verdict}"
            for law in result.laws
            if law.marginal or law.verdict == "undecided"
        ]
        return cls(dict(result.findings), push, opened, dict(result.times))


def run_set(
    name: str,
    seeds: Sequence[int],
    overrides: tuple[str, ...],
    base: Config,
    out: Path,
    workers: int,
) -> tuple[list[tuple[int, Outcome]], float]:
    """One set as a sweep into ``out``: each seed's outcome, in seed order, and the
    sweep's wall time."""
    spec = SweepSpec(
        apply_overrides(base, overrides), (Variant(name, overrides),), tuple(seeds), STAGES
    )
    outcome = run_sweep(spec, out, workers=workers)
    return [(result.seed, Outcome.of(result)) for result in outcome.results], outcome.seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", nargs="*", default=list(DEFAULT_SETS), choices=list(SETS))
    parser.add_argument(
        "--set-seeds",
        action="append",
        default=[],
        metavar="NAME=FIRST-LAST",
        help="another set of seeds with the default config",
    )
    parser.add_argument(
        "--paper-set-seeds",
        action="append",
        default=[],
        metavar="NAME=FIRST-LAST",
        help="another set of seeds with the paper's budget and protocol (as the paper set)",
    )
    parser.add_argument("--out", type=Path, help="keep the runs here (default: a temp folder)")
    parser.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        help="config override for every set, e.g. evaluate.max_minutes=10",
    )
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    sets = {name: SETS[name] for name in args.sets}
    for item, extra in [(i, ()) for i in args.set_seeds] + [
        (i, PAPER) for i in args.paper_set_seeds
    ]:
        name, _, seeds = item.partition("=")
        sets[name] = (parse_seeds(seeds), extra)
    root = args.out or Path(tempfile.mkdtemp(prefix="playpen-bench-"))
    summary: dict[str, dict[str, int]] = {}
    totals: dict[str, float] = {}
    wall: dict[str, float] = {}
    kept: dict[str, dict] = {}
    base = apply_overrides(Config(), args.overrides)
    for name, (seeds, extra) in sets.items():
        counts = {"seeds": 0, "all": 0, "push": 0, **dict.fromkeys(FINDINGS, 0)}
        outcomes, wall[name] = run_set(name, seeds, extra, base, root / name, args.workers)
        per_seed = []
        for seed, outcome in outcomes:
            failed = [f for f, ok in outcome.found.items() if not ok]
            counts["seeds"] += 1
            counts["all"] += not failed
            counts["push"] += outcome.push == "accepted"
            for finding, ok in outcome.found.items():
                counts[finding] += ok
            for stage, seconds in outcome.times.items():
                totals[stage] = totals.get(stage, 0.0) + seconds
            stages = ", ".join(f"{k} {v:.0f} s" for k, v in outcome.times.items())
            verdict = "all findings hold" if not failed else "failed: " + "; ".join(failed)
            extra_text = f"; open: {', '.join(outcome.open)}" if outcome.open else ""
            print(
                f"{name} seed {seed}: {verdict}; push law {outcome.push}{extra_text}  ({stages})",
                flush=True,
            )
            per_seed.append(
                {
                    "seed": seed,
                    "findings": dict(outcome.found),
                    "failed": failed,
                    "push": outcome.push,
                    "open": list(outcome.open),
                    "times": dict(outcome.times),
                }
            )
        summary[name] = counts
        kept[name] = {
            "seeds": [int(seed) for seed in seeds],
            "overrides": list(extra),
            "counts": dict(counts),
            "wall_seconds": wall[name],
            "runs": per_seed,
        }
    names = list(summary)
    print()
    print(f"{'':52s}" + "".join(f"{n:>12s}" for n in names))
    rows = [("all findings held", "all"), ("push law accepted", "push")]
    rows += [(finding, finding) for finding in FINDINGS]
    for label, key in rows:
        cells = "".join(f"{summary[n][key]:>6d} / {summary[n]['seeds']:<3d}" for n in names)
        print(f"{label:52s}{cells}")
    figures = {
        "sets": kept,
        "overrides": args.overrides,
        "workers": args.workers,
        "out": str(root),
        "stage_seconds": totals,
    }
    if totals.get("explore") and "evaluate" in totals:
        ratio = totals["evaluate"] / totals["explore"]
        figures["evaluate_over_explore"] = ratio
        print(
            f"stage times over runs: explore {totals['explore']:.0f} s, "
            f"ground {totals['ground']:.0f} s, "
            f"learn {totals['learn']:.1f} s, evaluate {totals['evaluate']:.0f} s "
            f"({ratio:.2f} x exploring)"
        )
    print("wall time: " + ", ".join(f"{name} {seconds:.0f} s" for name, seconds in wall.items()))
    print(f"runs in {root} (each set's sweep.html draws its figures)")
    seeds = list(dict.fromkeys(seed for set_ in kept.values() for seed in set_["seeds"]))
    path = keep_result("bench_evaluate", seeds, figures)
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
