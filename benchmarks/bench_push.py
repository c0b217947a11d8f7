"""Goal-directed pushes: the planner and the laws against the executive's greedy chaining.

For each object, ``--goals`` seeded random goals in the playpen (each at
least 0.25 m from the object's seeded start): the push with the pose-domain
planner (``playpen push``), and, on the same start and goal, the paper's
executive alone (the push law run by back-chaining until the object happens
to be within the tolerance, with the same time budget). Prints the success
rate (final error within ``plan.tolerance``, 0.10 m), the share within 5 cm
and 10 cm (``agent.push.JUDGED_AT``: the Fetch push task's 5 cm), the median simulated
time to the goal, replans, planner time per plan, and the ratio of the two
success rates. Pushes run in a process pool.

    .venv/bin/python benchmarks/bench_push.py --run runs/default
    .venv/bin/python benchmarks/bench_push.py          # makes the default run first (~4 min)
    .venv/bin/python benchmarks/bench_push.py --run runs/default --set grounding.pose_source=truth

``--set`` changes the run's config for the pushes only (the laws stay the
run's): the same laws pushed with the simulator's pose, say, as an ablation.

Aims: at least 90 % success with the planner (issue 6); planner time per plan
(build, solve, check) median <= 0.1 s and max <= 0.5 s (issue 16), printed
for all plans, for the first plan of each push (which translates the task)
and for the replans (which reuse it: :mod:`planner.replan`).
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
import os
import statistics
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from agent.push import JUDGED_AT, Goal
from playpen.config import Config, apply_overrides
from playpen.pipeline import run_pipeline
from playpen.records import push_record
from playpen.rundir import RunDir
from playpen.stages.push import push_in_run
from sim.placements import point_in_disc

BENCH_STREAM = 4
MIN_TRAVEL = 0.25


def make_default_run(path: Path, workers: int) -> RunDir:
    """The default run, explored, learned and evaluated by the pipeline of ``playpen run``."""
    run_pipeline(path, Config(), workers, stages=("explore", "learn", "evaluate"))
    return RunDir(path)


def tasks(config: Config, objects: list[str], count: int) -> list[tuple[str, int, tuple, tuple]]:
    """(object, index, start, goal) per push: seeded, the goal MIN_TRAVEL from the start."""
    radius = config.world.playpen_radius - config.experimenter.place_margin
    found = []
    for o, name in enumerate(objects):
        rng = np.random.default_rng(
            np.random.SeedSequence(config.seed, spawn_key=(BENCH_STREAM, o))
        )
        while len([t for t in found if t[0] == name]) < count:
            points = [point_in_disc(rng, radius) for _ in range(2)]
            if math.dist(*points) >= MIN_TRAVEL:
                index = 1000 * (o + 1) + len([t for t in found if t[0] == name])
                found.append((name, index, points[0], points[1]))
    return found


def one(args: tuple[str, str, int, tuple, tuple, bool, tuple[str, ...]]) -> dict:
    path, name, index, start, goal, greedy, overrides = args
    run = RunDir(path)
    config = apply_overrides(run.read_config(), list(overrides))
    began = time.perf_counter()
    result = push_in_run(run, config, name, Goal(*goal), index, start=start, greedy=greedy)
    record = push_record(result)
    record["wall_seconds"] = time.perf_counter() - began
    record["greedy"] = greedy
    return record


def _within(records: list[dict], tolerance: float) -> float:
    """The share of push ``records`` that ended within ``tolerance`` (m) of their goal."""
    return sum(r["final_error"] <= tolerance for r in records) / len(records)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, help="an evaluated run (default: make one)")
    parser.add_argument("--goals", type=int, default=20, help="goals per object")
    parser.add_argument("--objects", nargs="+", default=["bin", "can"])
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--no-greedy", action="store_true", help="skip the greedy baseline")
    parser.add_argument("--out", type=Path, help="write every push record here (JSON)")
    parser.add_argument(
        "--set", dest="overrides", action="append", default=[], help="a config override"
    )
    args = parser.parse_args()
    if args.run is None:
        folder = Path(tempfile.mkdtemp(prefix="bench-push-")) / "run"
        print(f"making the default run in {folder} ...", flush=True)
        run = make_default_run(folder, args.workers)
    else:
        run = RunDir(args.run)
    config = apply_overrides(run.read_config(), args.overrides)
    jobs = [
        (str(run.path), name, index, start, goal, greedy, tuple(args.overrides))
        for greedy in ((False,) if args.no_greedy else (False, True))
        for name, index, start, goal in tasks(config, args.objects, args.goals)
    ]
    began = time.perf_counter()
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=args.workers, mp_context=context) as pool:
        records = list(pool.map(one, jobs))
    wall = time.perf_counter() - began
    if args.out:
        args.out.write_text(json.dumps(records, indent=1) + "\n")
    rates = {}
    print(
        f"run {run.path} (seed {config.seed}), {args.goals} goals per object, "
        f"pose {config.grounding.pose_source}, wall {wall:.0f} s"
    )
    header = (
        "policy   object  success  within 5 / 10 cm  median sim s (reached)  median replans  "
        "plan s median / max"
    )
    print(header)
    for greedy in (False, True):
        for name in args.objects:
            mine = [r for r in records if r["greedy"] == greedy and r["object"] == name]
            if not mine:
                continue
            ok = [r for r in mine if r["success"]]
            rate = len(ok) / len(mine)
            rates[(greedy, name)] = rate
            sim = statistics.median(r["sim_seconds"] for r in ok) if ok else float("nan")
            replans = statistics.median(r["replans"] for r in mine)
            plans = [s for r in mine for s in r["planner_seconds"]]
            plan = f"{statistics.median(plans):.2f} / {max(plans):.2f}" if plans else "-"
            policy = "greedy" if greedy else "planner"
            near = [_within(mine, t) for t in JUDGED_AT]
            print(
                f"{policy:8s} {name:6s}  {rate:6.0%}   {near[0]:6.0%} / {near[1]:4.0%}   "
                f"{sim:10.1f}              {replans:6.0f}          {plan}"
            )
    for greedy in (False, True):
        mine = [r for r in records if r["greedy"] == greedy]
        if mine:
            rates[(greedy, "all")] = sum(r["success"] for r in mine) / len(mine)
            judged = ", ".join(f"{_within(mine, t):.0%} within {t * 100:g} cm" for t in JUDGED_AT)
            print(f"{'greedy' if greedy else 'planner'}: {judged}")
    planner_rate = rates.get((False, "all"), float("nan"))
    greedy_rate = rates.get((True, "all"), float("nan"))
    greedy_text = "not run" if math.isnan(greedy_rate) else f"{greedy_rate:.0%}"
    print(f"success: planner {planner_rate:.0%} (aim >= 90 %), greedy executive {greedy_text}")
    if greedy_rate > 0:
        print(f"ratio planner / greedy success: {planner_rate / greedy_rate:.1f}x")
    elif greedy_rate == 0:
        print("ratio planner / greedy success: greedy reached no goal")
    planned = [r["planner_seconds"] for r in records if not r["greedy"]]
    plans = [s for seconds in planned for s in seconds]
    if plans:
        print(
            f"planner time per plan (build, solve, check): {_spread(plans)}, {len(plans)} plans "
            "(aim: median <= 0.1 s, max <= 0.5 s)"
        )
        print(f"  first plans of a push: {_spread([s[0] for s in planned if s])}")
        print(f"  replans: {_spread([x for s in planned for x in s[1:]])}")


def _spread(seconds: list[float]) -> str:
    """Median, 90th percentile and maximum of ``seconds``, for a line of the summary."""
    if not seconds:
        return "none"
    p90 = float(np.quantile(seconds, 0.9))
    return f"median {statistics.median(seconds):.3f} s, p90 {p90:.3f} s, max {max(seconds):.3f} s"


if __name__ == "__main__":
    main()
