"""The whole experiment: `playpen run` on the default config, timed stage by stage.

Runs `playpen run --out <fresh folder>` as a user would (a subprocess, so
start-up counts), then reads the stage times it recorded (RUN/timings.json)
and prints them with the whole command's wall time. The baseline, measured in
the same run: a bare pybullet loop (bench_explore.py's, replaying the run's
own exploration, its rays cast by pybullet's ray test) gives the cost of one
simulated second of physics and laser alone; times every simulated second
the experiment made (exploration, evaluation episodes, push demos), split
over the workers, it is the wall time the simulation alone would need. The
ratio says how much the rest costs.

    .venv/bin/python benchmarks/bench_run.py                 # default config, 2 workers
    .venv/bin/python benchmarks/bench_run.py --keep runs/bench --set explore.episodes=4

Each stage's share is of the command's wall time. The raw figures are kept in
``benchmarks/results/bench_run-<time>.json``. Aim: the whole default
experiment in at most 60 s of wall time on this 2-core machine (issue 16;
issue 7's was 90 s).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from bench_explore import time_bare_loop
from keep import keep_result

from playpen.rundir import RunDir

AIM_SECONDS = 60.0


def simulated_seconds(run: RunDir, rate_hz: float) -> dict[str, float]:
    """Simulated seconds per part of the experiment, from the run's own files."""
    trace = run.read_trace()
    evaluation = json.loads(run.file(RunDir.EVALUATION).read_text())["laws"]
    evaluated = sum(law["frames"] for law in evaluation.values())
    # a refined law ran a first episode too, of the same length, before the one recorded
    evaluated += sum(law["frames"] for law in evaluation.values() if law["refined"])
    demos = [json.loads(run.file(name).read_text()) for name in run.demos()]
    return {
        "explore": len(trace["t"]) / rate_hz,
        "evaluate": evaluated / rate_hz,
        "push demos": sum(d["sim_seconds"] for d in demos),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--set", action="append", default=[], help="a config override")
    parser.add_argument("--keep", type=Path, help="run into this (new) folder and keep it")
    args = parser.parse_args()
    scratch = None
    if args.keep is None:
        scratch = Path(tempfile.mkdtemp(prefix="playpen-bench-run-"))
        out = scratch / "run"
    else:
        out = args.keep
    command = [sys.executable, "-m", "playpen", "run", "--out", str(out)]
    command += ["--workers", str(args.workers)]
    command += [arg for item in args.set for arg in ("--set", item)]
    try:
        start = time.perf_counter()
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
        wall = time.perf_counter() - start
        run = RunDir(out)
        config = run.read_config()
        stages = json.loads(run.file(RunDir.TIMINGS).read_text())["stages"]
        simulated = simulated_seconds(run, config.rate_hz)
        sample = min(2, config.explore.episodes)  # two episodes give the rate
        bare = time_bare_loop(
            replace(config, explore=replace(config.explore, episodes=sample)), run.read_trace()
        )
        per_second = bare / (sample * config.explore.minutes * 60)
    finally:
        if scratch is not None:
            shutil.rmtree(scratch, ignore_errors=True)

    print(
        f"playpen run, default config{' + ' + ', '.join(args.set) if args.set else ''}, "
        f"{args.workers} workers"
    )
    print(f"{'stage':<12} {'wall s':>8} {'share':>6} {'simulated s':>12}")
    rows = {}
    for name, seconds in stages.items():
        sim = simulated.get(name)
        share = seconds / wall
        rows[name] = {"seconds": seconds, "share": share, "simulated_seconds": sim}
        print(f"{name:<12} {seconds:>8.1f} {share:>6.0%} {'' if sim is None else f'{sim:>12.0f}'}")
    print(f"{'stages':<12} {sum(stages.values()):>8.1f} {'':>6} {sum(simulated.values()):>12.0f}")
    print(f"{'command':<12} {wall:>8.1f}   (with start-up and the summary)")
    floor = per_second * sum(simulated.values()) / args.workers
    print(
        f"baseline: bare pybullet physics + laser, {per_second * 1000:.2f} ms per simulated s "
        f"on one core; for all {sum(simulated.values()):.0f} simulated s over {args.workers} "
        f"workers: {floor:.1f} s"
    )
    print(f"ratio to baseline: {wall / floor:.2f}")
    demos = stages.get("push demos", 0.0)
    print(f"push demos: {demos:.1f} s, {demos / wall:.0%} of the command's wall time")
    print(f"aim: <= {AIM_SECONDS:.0f} s: {'met' if wall <= AIM_SECONDS else 'not met'}")
    figures = {
        "workers": args.workers,
        "overrides": args.set,
        "stages": rows,
        "stages_seconds": sum(stages.values()),
        "simulated_seconds": sum(simulated.values()),
        "command_seconds": wall,
        "baseline_seconds_per_simulated_second": per_second,
        "baseline_seconds": floor,
        "ratio": wall / floor,
        "push_demos_seconds": demos,
        "push_demos_share": demos / wall,
        "aim_met": wall <= AIM_SECONDS,
    }
    path = keep_result("bench_run", [config.seed], figures)
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
