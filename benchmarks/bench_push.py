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
    .venv/bin/python benchmarks/bench_push.py          # makes the default run of seed 0 first
    .venv/bin/python benchmarks/bench_push.py --seeds 0,400-402 --no-greedy
    .venv/bin/python benchmarks/bench_push.py --run runs/default --set grounding.pose_source=truth

``--set`` changes the run's config for the pushes only (the laws stay the
run's): the same laws pushed with the simulator's pose, say, as an ablation.
``--policy`` puts another policy on the same goals, through the push task's
Gymnasium environment (``playpen/Push-v0``, :mod:`playpen.envs`): ``random``
(uniform commands within the body's limits), or ``module:function``, a
function from the environment to a policy (observation, info -> action).
Every push, the planner's too, runs on that environment: the planner and the
greedy executive are :class:`agent.pushagent.PushAgent` on it.

    .venv/bin/python benchmarks/bench_push.py --run runs/default --policy random

With ``--seeds`` it makes the default run of each seed and pushes in each.
Per run it also prints the model's fidelity: for each action kind, the share
of plan steps whose predicted abstract successor came true
(:func:`agent.push.fidelity`), and the replans each kind caused. The raw
figures are kept in ``benchmarks/results/bench_push-<time>.json`` with the
command, the seeds and the commit (``keep.py``).

Aims: at least 90 % success with the planner (issue 6); planner time per plan
(build, solve, check) median <= 0.1 s and max <= 0.5 s (issue 16), printed
for all plans, for the first plan of each push (which translates the task)
and for the replans (which reuse it: :mod:`planner.replan`).
"""

from __future__ import annotations

import argparse
import importlib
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
from keep import keep_result

from agent.push import JUDGED_AT, Goal, run_episode
from playpen.config import Config, apply_overrides
from playpen.envs import make_push_env
from playpen.pipeline import run_pipeline
from playpen.records import push_record
from playpen.rundir import RunDir
from playpen.stages.push import push_in_run
from playpen.sweep import parse_seeds
from sim.placements import point_in_disc

BENCH_STREAM = 4
MIN_TRAVEL = 0.25


def make_default_run(path: Path, workers: int, seed: int = 0) -> RunDir:
    """The default run of ``seed``, explored, learned and evaluated by the pipeline of
    ``playpen run``."""
    run_pipeline(path, Config(seed=seed), workers, stages=("explore", "learn", "evaluate"))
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


def one(args: tuple[str, str, int, tuple, tuple, str, tuple[str, ...]]) -> dict:
    path, name, index, start, goal, policy, overrides = args
    run = RunDir(path)
    config = apply_overrides(run.read_config(), list(overrides))
    began = time.perf_counter()
    if policy in ("planner", "greedy"):
        result = push_in_run(
            run, config, name, Goal(*goal), index, start=start, greedy=policy == "greedy"
        )
        record = push_record(result)
    else:
        record = other_policy(run, config, name, index, start, goal, policy, overrides)
    record["wall_seconds"] = time.perf_counter() - began
    record["greedy"] = policy == "greedy"
    record["policy"] = policy
    return record


def random_policy(env):
    """Uniform random commands within the body's limits, seeded by the episode."""
    rng = np.random.default_rng(env.unwrapped.episode)
    space = env.action_space
    return lambda observation, info: rng.uniform(space.low, space.high)


def load_policy(spec: str):
    """``random``, or a ``module:function`` that makes a policy from an environment."""
    if spec == "random":
        return random_policy
    module, _, attribute = spec.partition(":")
    if not attribute:
        raise SystemExit(f"--policy: expected random or module:function, got {spec!r}")
    return getattr(importlib.import_module(module), attribute)


def other_policy(run, config, name, index, start, goal, policy, overrides) -> dict:
    """One push of ``policy`` on the push task's environment (playpen/Push-v0): the
    same episode (streams, start, goal) as the planner's push ``index``, judged the same."""
    env = make_push_env(
        run.path,
        name,
        tolerance=config.plan.tolerance,
        overrides=overrides,
    )
    try:
        observation, info = env.reset(seed=index, options={"start": start, "goal": goal})
        last = run_episode(env, load_policy(policy)(env), observation, info)
        record = {
            "object": name,
            "goal": list(goal),
            "start": env.start,
            "final_error": last["error"],
            "success": bool(last["error"] <= config.plan.tolerance),
            "within": last["within"],
            "sim_seconds": env.frame / config.rate_hz,
            "replans": 0,
            "planner_seconds": [],
        }
    finally:
        env.close()
    return record


def _within(records: list[dict], tolerance: float) -> float:
    """The share of push ``records`` that ended within ``tolerance`` (m) of their goal."""
    return sum(r["final_error"] <= tolerance for r in records) / len(records)


def fidelity_table(records: list[dict]) -> dict[str, dict[str, float]]:
    """The model's fidelity per action kind over the planner's push ``records``: steps,
    how many of their predicted effects came true, that share, and the replans the
    kind's steps caused (each record's ``fidelity``, summed)."""
    total: dict[str, dict[str, float]] = {}
    for record in records:
        for kind, row in record.get("fidelity", {}).items():
            into = total.setdefault(kind, {"steps": 0, "came_true": 0, "exact": 0, "replans": 0})
            for key in into:
                into[key] += row[key]
    for row in total.values():
        row["share"] = row["came_true"] / row["steps"] if row["steps"] else float("nan")
    return dict(sorted(total.items()))


def backs_up(record: dict) -> bool:
    """Whether a push's plans ever moved the robot back (a ``back`` step)."""
    return any(step["action"].startswith("back-") for step in record.get("steps", []))


def summary(
    run: RunDir, config: Config, records: list[dict], policies: list[str], args, wall: float
) -> dict:
    """Print one run's table and figures; the figures, for the kept result."""
    print(
        f"\nrun {run.path} (seed {config.seed}), {args.goals} goals per object, "
        f"pose {config.grounding.pose_source}, wall {wall:.0f} s"
    )
    header = (
        "policy   object  success  within 5 / 10 cm  median sim s (reached)  median replans  "
        "plan s median / max"
    )
    print(header)
    figures: dict = {"seed": config.seed, "run": str(run.path), "wall_seconds": wall}
    for policy in policies:
        for name in args.objects:
            mine = [r for r in records if r["policy"] == policy and r["object"] == name]
            if not mine:
                continue
            ok = [r for r in mine if r["success"]]
            rate = len(ok) / len(mine)
            sim = statistics.median(r["sim_seconds"] for r in ok) if ok else float("nan")
            replans = statistics.median(r["replans"] for r in mine)
            plans = [s for r in mine for s in r["planner_seconds"]]
            plan = f"{statistics.median(plans):.2f} / {max(plans):.2f}" if plans else "-"
            near = [_within(mine, t) for t in JUDGED_AT]
            print(
                f"{policy[:8]:8s} {name:6s}  {rate:6.0%}   {near[0]:6.0%} / {near[1]:4.0%}   "
                f"{sim:10.1f}              {replans:6.0f}          {plan}"
            )
    rates = {}
    for policy in policies:
        mine = [r for r in records if r["policy"] == policy]
        rates[policy] = sum(r["success"] for r in mine) / len(mine)
        judged = ", ".join(f"{_within(mine, t):.0%} within {t * 100:g} cm" for t in JUDGED_AT)
        print(f"{policy}: {judged}")
        figures[policy] = {
            "pushes": len(mine),
            "success": rates[policy],
            **{f"within_{t:.2f}": _within(mine, t) for t in JUDGED_AT},
        }
    planner_rate = rates["planner"]
    greedy_rate = rates.get("greedy", float("nan"))
    greedy_text = "not run" if math.isnan(greedy_rate) else f"{greedy_rate:.0%}"
    print(f"success: planner {planner_rate:.0%} (aim >= 90 %), greedy executive {greedy_text}")
    if greedy_rate > 0:
        print(f"ratio planner / greedy success: {planner_rate / greedy_rate:.1f}x")
    elif greedy_rate == 0:
        print("ratio planner / greedy success: greedy reached no goal")
    planner = [r for r in records if r["policy"] == "planner"]
    planned = [r["planner_seconds"] for r in planner]
    plans = [s for seconds in planned for s in seconds]
    if plans:
        print(
            f"planner time per plan (build, solve, check): {_spread(plans)}, {len(plans)} plans "
            "(aim: median <= 0.1 s, max <= 0.5 s)"
        )
        print(f"  first plans of a push: {_spread([s[0] for s in planned if s])}")
        print(f"  replans: {_spread([x for s in planned for x in s[1:]])}")
        figures["plan_seconds"] = {
            "median": statistics.median(plans),
            "max": max(plans),
            "plans": len(plans),
        }
    table = fidelity_table(planner)
    if table:
        print("model fidelity (share of plan steps whose predicted effect came true):")
        for kind, row in table.items():
            print(
                f"  {kind:9s} {row['share']:5.0%} of {row['steps']:.0f} steps "
                f"({row['exact']:.0f} in exactly the predicted state), "
                f"{row['replans']:.0f} replans caused"
            )
    figures["fidelity"] = table
    back = sum(backs_up(r) for r in planner)
    if any(kind == "back" for kind in table):
        print(f"pushes whose plans backed the robot up: {back} of {len(planner)}")
    figures["backed_up"] = back
    return figures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, help="an evaluated run (default: make one)")
    parser.add_argument(
        "--seeds", help="make a run of each of these seeds (0-2,7) instead of --run"
    )
    parser.add_argument("--goals", type=int, default=20, help="goals per object")
    parser.add_argument("--objects", nargs="+", default=["bin", "can"])
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--no-greedy", action="store_true", help="skip the greedy baseline")
    parser.add_argument(
        "--policy",
        action="append",
        default=[],
        help="another policy on the same goals: random, or module:function (env -> policy)",
    )
    parser.add_argument("--out", type=Path, help="write every push record here (JSON)")
    parser.add_argument(
        "--set", dest="overrides", action="append", default=[], help="a config override"
    )
    args = parser.parse_args()
    if args.run is not None and args.seeds:
        raise SystemExit("--run and --seeds: give one of them")
    policies = ["planner", *([] if args.no_greedy else ["greedy"]), *args.policy]
    for spec in args.policy:
        load_policy(spec)  # a bad name is refused before anything runs
    if args.run is not None:
        runs = [RunDir(args.run)]
    else:
        seeds = parse_seeds(args.seeds) if args.seeds else (0,)
        root = Path(tempfile.mkdtemp(prefix="bench-push-"))
        runs = []
        for seed in seeds:
            folder = root / f"seed-{seed}"
            print(f"making the default run of seed {seed} in {folder} ...", flush=True)
            runs.append(make_default_run(folder, args.workers, seed))
    kept, everything = [], []
    for run in runs:
        config = apply_overrides(run.read_config(), args.overrides)
        jobs = [
            (str(run.path), name, index, start, goal, policy, tuple(args.overrides))
            for policy in policies
            for name, index, start, goal in tasks(config, args.objects, args.goals)
        ]
        began = time.perf_counter()
        context = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(max_workers=args.workers, mp_context=context) as pool:
            records = list(pool.map(one, jobs))
        wall = time.perf_counter() - began
        for record in records:
            record["seed"] = config.seed
        everything.extend(records)
        kept.append(summary(run, config, records, policies, args, wall))
    if args.out:
        args.out.write_text(json.dumps(everything, indent=1) + "\n")
    seeds = [figures["seed"] for figures in kept]
    path = keep_result("bench_push", seeds, {"runs": kept, "overrides": args.overrides})
    print(f"\nkept {path}")


def _spread(seconds: list[float]) -> str:
    """Median, 90th percentile and maximum of ``seconds``, for a line of the summary."""
    if not seconds:
        return "none"
    p90 = float(np.quantile(seconds, 0.9))
    return f"median {statistics.median(seconds):.3f} s, p90 {p90:.3f} s, max {max(seconds):.3f} s"


if __name__ == "__main__":
    main()
