"""Pushes under faults: what the robot does when its laser drops out, a wheel slips, it
is wedged, or the object is knocked over or moved mid-push.

For each fault (``sim.faults``; none, for the baseline), the same seeded
pushes as ``bench_push.py`` (``--goals`` per object), planned and carried out
with the run's laws while the fault strikes at random, ``--rate`` times a
simulated minute on average, once per push at most (``faults.max_strikes =
1``). Each push's record is written to a scratch copy of the run and read
back, so a fault that corrupts a record shows. Prints per fault: how many
pushes it struck, push success (the object within ``plan.tolerance`` of the
goal, by the simulator's truth), median replans, and how the pushes ended
(``agent.outcome.Ending``: reached, gave up, lost, out of time, ...), then the
success of each fault as a ratio to the baseline's, measured in the same run.
The raw figures are kept in ``benchmarks/results/bench_faults-<time>.json``.

    .venv/bin/python benchmarks/bench_faults.py --run runs/default
    .venv/bin/python benchmarks/bench_faults.py --run runs/default \\
        --set 'grounding.pose_source="estimate"'

Aim (issue 15): no fault crashes a push or corrupts its record; each ends
with a clear ending.
"""

from __future__ import annotations

import argparse
import collections
import json
import multiprocessing
import os
import shutil
import statistics
import tempfile
import time
import traceback
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path

from bench_push import make_default_run, tasks
from keep import keep_result

from agent.push import Goal
from playpen.config import Config, apply_overrides
from playpen.records import read_push, write_push
from playpen.rundir import RunDir
from playpen.stages.push import push_in_run
from sim.specs import FaultSpec

FAULTS: dict[str, dict[str, float]] = {
    "none": {},
    "dropout: a quarter of the rays, 1 s": {"dropout_per_minute": 1.0, "dropout_share": 0.25},
    "dropout: whole scans, 1 s": {"dropout_per_minute": 1.0, "dropout_share": 1.0},
    "a wheel slips, 3 s": {"slip_per_minute": 1.0},
    "wedged, 3 s": {"wedge_per_minute": 1.0},
    "object knocked over": {"knock_per_minute": 1.0},
    "object moved by a hand": {"move_per_minute": 1.0},
}
"""Each fault's ``faults.*`` keys (their rate is scaled by ``--rate``)."""


def fault_spec(keys: dict[str, float], rate: float) -> FaultSpec:
    """The faults of ``keys``, each rate scaled to ``rate`` a minute, striking once at most."""
    scaled = {k: (v * rate if k.endswith("_per_minute") else v) for k, v in keys.items()}
    return FaultSpec(**scaled, max_strikes=1)


def one(args: tuple[str, str, str, int, tuple, tuple]) -> dict:
    """One push under a fault: its record as written and read back, or the crash."""
    path, fault, name, index, start, goal = args
    run = RunDir(Path(path))
    config: Config = run.read_config()
    began = time.perf_counter()
    try:
        result = push_in_run(run, config, name, Goal(*goal), index, start=start)
        record_name = f"push-{index}.json"
        write_push(run, record_name, result)
        record = read_push(run, record_name)
    except Exception:  # a crash is what this benchmark looks for: keep it, go on
        return {"fault": fault, "object": name, "crash": traceback.format_exc(limit=3)}
    record["fault"] = fault
    record["wall_seconds"] = time.perf_counter() - began
    return record


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, help="an evaluated run (default: make one)")
    parser.add_argument("--goals", type=int, default=10, help="goals per object, per fault")
    parser.add_argument("--objects", nargs="+", default=["bin", "can"])
    parser.add_argument("--rate", type=float, default=3.0, help="strikes per minute")
    parser.add_argument("--faults", nargs="+", choices=list(FAULTS), default=list(FAULTS))
    parser.add_argument(
        "--set", dest="overrides", action="append", default=[], help="config override"
    )
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", type=Path, help="write every push record here (JSON)")
    args = parser.parse_args()
    scratch = Path(tempfile.mkdtemp(prefix="bench-faults-"))
    if args.run is None:
        print(f"making the default run in {scratch / 'run'} ...", flush=True)
        source = make_default_run(scratch / "run", args.workers).path
    else:
        source = args.run
    base = apply_overrides(RunDir(source).read_config(), args.overrides)
    jobs = []
    for f, fault in enumerate(args.faults):
        copy = scratch / f"fault-{f}"
        shutil.copytree(source, copy, ignore=shutil.ignore_patterns("push-*.json", "*.gif"))
        RunDir(copy).write_config(replace(base, faults=fault_spec(FAULTS[fault], args.rate)))
        for name, index, start, goal in tasks(base, args.objects, args.goals):
            jobs.append((str(copy), fault, name, index, start, goal))
    began = time.perf_counter()
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=args.workers, mp_context=context) as pool:
        records = list(pool.map(one, jobs))
    wall = time.perf_counter() - began
    if args.out:
        args.out.write_text(json.dumps(records, indent=1) + "\n")
    print(
        f"run {source} (seed {base.seed}, pose {base.grounding.pose_source}), "
        f"{args.goals} goals per object per fault, {args.rate:g} strikes/min at most once, "
        f"wall {wall:.0f} s"
    )
    print(f"{'fault':38s} struck  success  replans  crashes  endings")
    rates = {}
    figures: dict = {
        "run": str(source),
        "seed": base.seed,
        "pose_source": base.grounding.pose_source,
        "goals": args.goals,
        "objects": args.objects,
        "rate": args.rate,
        "overrides": args.overrides,
        "workers": args.workers,
        "wall_seconds": wall,
        "faults": {},
    }
    for fault in args.faults:
        mine = [r for r in records if r["fault"] == fault]
        crashes = [r for r in mine if "crash" in r]
        done = [r for r in mine if "crash" not in r]
        struck = sum(bool(r["faults"]) for r in done)
        rate = sum(r["success"] for r in done) / len(mine) if mine else float("nan")
        rates[fault] = rate
        replans = statistics.median(r["replans"] for r in done) if done else float("nan")
        endings = collections.Counter(r.get("ending", "?") for r in done)
        ended = ", ".join(f"{k} {v}" for k, v in endings.most_common())
        print(
            f"{fault:38s} {struck:3d}/{len(mine):<3d} {rate:6.0%}  {replans:7.0f}  "
            f"{len(crashes):7d}  {ended}"
        )
        for crash in crashes[:1]:
            print("  crash:", crash["crash"].strip().splitlines()[-1])
        figures["faults"][fault] = {
            "pushes": len(mine),
            "struck": struck,
            "success": rate,
            "median_replans": float(replans),
            "crashes": len(crashes),
            "endings": dict(endings.most_common()),
            "first_crash": crashes[0]["crash"].strip().splitlines()[-1] if crashes else None,
        }
    if rates.get("none"):
        ratios = ", ".join(
            f"{fault} {rates[fault] / rates['none']:.2f}"
            for fault in args.faults
            if fault != "none"
        )
        print(f"success as a ratio to no fault ({rates['none']:.0%}): {ratios}")
        figures["success_ratio_to_none"] = {
            fault: rates[fault] / rates["none"] for fault in args.faults if fault != "none"
        }
    shutil.rmtree(scratch, ignore_errors=True)
    path = keep_result("bench_faults", [base.seed], figures)
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
