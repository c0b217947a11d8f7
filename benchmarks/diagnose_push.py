"""One push of the push benchmark, traced frame by frame and drawn: where it went wrong.

Replays push ``--index`` (its position among an object's goals, as in
``bench_push.py --out``'s records) of ``benchmarks/bench_push.py`` on an
evaluated run, with the same streams, start and goal, and records each
frame's truth (robot and object poses from the simulator) beside what the
robot perceived (its pose estimate, the object's position when recognised,
its belief). Prints the push's steps (action, law, outcome, simulated time)
and the frames where the belief and the truth part by more than 5 cm, and
draws the paths from above (``--out``, a PNG).

    .venv/bin/python benchmarks/diagnose_push.py --run runs/default --object bin --index 3
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
from bench_push import tasks

from playpen.config import apply_overrides
from playpen.envs import make_push_env, planner_agent
from playpen.records import learned_config
from playpen.report.figures import pyplot
from playpen.rundir import RunDir

OBJECTS = ["bin", "can"]  # bench_push's default --objects, whose order numbers the pushes


def trace(run: RunDir, name: str, index: int, overrides: list[str]) -> dict:
    """The push's frames (truth and percepts) and the agent's outcome."""
    config = apply_overrides(learned_config(run), overrides)
    found = [t for t in tasks(config, OBJECTS, index + 1) if t[0] == name]
    _, _, start, goal = found[index]
    # bench_push numbers an object's pushes 1000 * (its place in --objects + 1) + i
    episode = 1000 * (OBJECTS.index(name) + 1) + index
    env = make_push_env(
        run.path,
        name,
        tolerance=config.plan.tolerance,
        overrides=overrides,
    )
    agent = planner_agent(env)
    rows = []
    observation, info = env.reset(seed=episode, options={"goal": goal, "start": start})
    try:
        while True:
            action = agent(observation, info)
            world = env.body.world
            robot, thing = world.robot_pose(), world.object_pose(name)
            percept = info["percepts"][-1]
            seen = percept.features.get("object-position", (math.nan, math.nan))
            believed = agent._belief.object or (math.nan, math.nan)
            rows.append(
                (
                    info["frame"] / config.rate_hz,
                    robot.x,
                    robot.y,
                    robot.yaw,
                    percept.pose.x,
                    percept.pose.y,
                    thing.x,
                    thing.y,
                    thing.yaw,
                    seen[0],
                    seen[1],
                    believed[0],
                    believed[1],
                    agent._belief.unrecognised,
                    action[0],
                    action[1],
                )
            )
            if agent.done:
                break
            observation, _, _, truncated, info = env.step(action)
            if truncated:
                agent(observation, info)
                break
        error = env.judge()
    finally:
        env.close()
    return {
        "rows": np.array(rows),
        "outcome": agent.outcome,
        "goal": goal,
        "start": start,
        "error": error,
        "radius": config.world.playpen_radius,
    }


def report(found: dict) -> None:
    outcome, rows = found["outcome"], found["rows"]
    print(f"ending {outcome.ending.value}: {outcome.message}; error {found['error']:.3f} m")
    print(f"first plan: {' '.join(outcome.plan)}")
    clock = 0.0
    for step in outcome.steps:
        clock += step.sim_seconds
        args = ",".join(step.arguments)
        print(f"  {clock:6.1f} s  {step.action}({args})  {step.law}  {step.outcome}")
    gap = np.hypot(rows[:, 11] - rows[:, 6], rows[:, 12] - rows[:, 7])
    bad = np.flatnonzero(gap > 0.05)
    if bad.size:
        print(f"belief off the truth by > 5 cm in {bad.size} of {len(rows)} frames; first at")
        for i in bad[:: max(1, bad.size // 8)][:8]:
            print(f"  {rows[i, 0]:6.1f} s  off {gap[i]:.3f} m")


def draw(found: dict, out: Path) -> None:
    plt = pyplot()
    rows, goal = found["rows"], found["goal"]
    figure, axes = plt.subplots(1, 2, figsize=(12, 6))
    ax = axes[0]
    ax.add_patch(plt.Circle((0, 0), found["radius"], fill=False, color="grey"))
    ax.plot(rows[:, 1], rows[:, 2], color="tab:blue", lw=0.8, label="robot (truth)")
    ax.plot(rows[:, 4], rows[:, 5], color="tab:blue", lw=0.5, ls=":", label="robot (estimate)")
    ax.plot(rows[:, 6], rows[:, 7], color="tab:red", lw=1.5, label="object (truth)")
    ax.scatter(rows[:, 9], rows[:, 10], s=2, color="tab:orange", label="object (recognised)")
    ax.plot(rows[:, 11], rows[:, 12], color="tab:green", lw=0.8, label="object (belief)")
    ax.scatter(*goal, marker="*", s=200, color="k", label="goal")
    ax.add_patch(plt.Circle(goal, 0.05, fill=False, color="k", ls="--"))
    ax.set_aspect("equal")
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(f"{found['outcome'].ending.value}, error {found['error']:.3f} m")
    ax = axes[1]
    time = rows[:, 0]
    ax.plot(time, np.hypot(rows[:, 6] - goal[0], rows[:, 7] - goal[1]), label="object to goal")
    gap = np.hypot(rows[:, 11] - rows[:, 6], rows[:, 12] - rows[:, 7])
    ax.plot(time, gap, label="belief off truth")
    ax.plot(time, rows[:, 13] / 10, label="unrecognised s / 10")
    ax.set_xlabel("simulated s")
    ax.set_ylabel("m")
    ax.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    plt.close(figure)
    print(f"wrote {out}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, required=True)
    parser.add_argument("--object", default="bin")
    parser.add_argument("--index", type=int, required=True, help="the push among the object's")
    parser.add_argument("--out", type=Path, help="draw it here (PNG)")
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    args = parser.parse_args()
    found = trace(RunDir(args.run), args.object, args.index, args.overrides)
    report(found)
    if args.out:
        draw(found, args.out)


if __name__ == "__main__":
    main()
