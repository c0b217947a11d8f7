"""The whole chain over seeds: explore, learn, evaluate; which of the paper's findings hold.

For each seed: explore the default config (all cores), ground it, mine the
candidate laws, run every candidate for one evaluation episode, then check
the paper's findings (``playpen.findings``) against the accepted laws and
their dependency graph. Prints one line per seed with the findings that
failed, the rate of seeds where all held, per finding the rate, and the wall
time of each stage. The baseline, from the same runs, is the exploration
stage: evaluation runs one episode per law, so its time is reported as a
multiple of exploring.

    .venv/bin/python benchmarks/bench_evaluate.py                    # seeds 0-9 (~45 min)
    .venv/bin/python benchmarks/bench_evaluate.py --seeds 0 1 --out runs/bench

Aim (issue 5): all findings in at least 9 of 10 seeds.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from playpen.config import Config, apply_overrides, replace
from playpen.evaluate import evaluate_run, final_laws
from playpen.explore import run_exploration
from playpen.findings import FINDINGS, paper_findings
from playpen.learn import learn_run
from playpen.perceive import ground_exploration, grounding_arrays
from playpen.rundir import RunDir


def run_seed(config: Config, out: Path, workers: int) -> tuple[dict[str, bool], dict[str, float]]:
    run = RunDir(out)
    run.prepare()
    run.write_config(config)
    times = {}
    start = time.perf_counter()
    trace = run_exploration(config, workers=workers)
    times["explore"] = time.perf_counter() - start
    start = time.perf_counter()
    grounded = ground_exploration(config, trace, workers=workers)
    trace.update(grounding_arrays(grounded))
    run.write_trace(trace)
    run.write_perception(grounded.grid, grounded.models)
    times["ground"] = time.perf_counter() - start
    start = time.perf_counter()
    learned = learn_run(run)
    times["learn"] = time.perf_counter() - start
    start = time.perf_counter()
    results = evaluate_run(run, workers=workers)
    times["evaluate"] = time.perf_counter() - start
    accepted = {r.law: r.accepted for r in results}
    laws = final_laws(learned.laws, {r.law: r for r in results})
    return paper_findings(laws, accepted), times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=list(range(10)))
    parser.add_argument("--out", type=Path, help="keep the runs here (default: a temp folder)")
    parser.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        help="config override, e.g. evaluate.minutes=2",
    )
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    base = apply_overrides(Config(), args.overrides)
    root = args.out or Path(tempfile.mkdtemp(prefix="playpen-bench-"))
    held_all = 0
    per_finding = dict.fromkeys(FINDINGS, 0)
    totals: dict[str, float] = {}
    for seed in args.seeds:
        found, times = run_seed(replace(base, seed=seed), root / f"seed-{seed}", args.workers)
        failed = [name for name, ok in found.items() if not ok]
        held_all += not failed
        for name, ok in found.items():
            per_finding[name] += ok
        for stage, seconds in times.items():
            totals[stage] = totals.get(stage, 0.0) + seconds
        stages = ", ".join(f"{k} {v:.0f} s" for k, v in times.items())
        verdict = "all findings hold" if not failed else "failed: " + "; ".join(failed)
        print(f"seed {seed}: {verdict}  ({stages})", flush=True)
    n = len(args.seeds)
    print(f"all findings held in {held_all} of {n} seeds  (aim: at least 9 of 10)")
    for name, count in per_finding.items():
        print(f"  {count:>2} / {n}  {name}")
    ratio = totals["evaluate"] / totals["explore"]
    print(
        f"mean wall time per seed: explore {totals['explore'] / n:.0f} s, ground "
        f"{totals['ground'] / n:.0f} s, learn {totals['learn'] / n:.1f} s, evaluate "
        f"{totals['evaluate'] / n:.0f} s ({ratio:.2f} x exploring)"
    )
    print(f"runs in {root}")


if __name__ == "__main__":
    main()
