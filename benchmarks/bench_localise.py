"""Localisation on seeded explorations: dead reckoning, and scans registered to the background.

For each seed: explore (the default 8 x 5 simulated minutes; the wheel
encoders' errors are the config's ``robot.odometry``), then localise every
episode from where the robot was set down (:mod:`grounding.localise`), the
map built as it goes. Then each episode is localised again against the
static surface of a background grid built from the other seven episodes'
scans at their estimated poses: how a later stage (an evaluation, a push)
is localised against what exploration learned.
Per seed it prints the position error (median, p95, max) and heading error
(p95, max) against the simulator's truth for dead reckoning and for both
localisations, the share of scans registered, and localisation's time per
frame next to the simulation's. The raw figures are kept in
``benchmarks/results/bench_localise-<time>.json``.

    .venv/bin/python benchmarks/bench_localise.py                   # seeds 0-5 and 100-105
    .venv/bin/python benchmarks/bench_localise.py --seeds 0 --minutes 2
    .venv/bin/python benchmarks/bench_localise.py --seeds 310 --set laser.noise_std=0.03

Aims (issue 15): position p95 <= 3 cm and heading p95 <= 2 deg on every
seed, and no divergence (no frame more than 10 cm off). Developed on seed 0
(the near-returns rule: docs/decisions.md, "The robot's own pose");
seeds 1-5 and 100-105 were not looked at before the figures of 2026-12-16.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import asdict

import numpy as np
from keep import keep_result

from grounding.localise import BackgroundMap, grid_map, localise_episode
from grounding.occupancy import OccupancyGrid
from grounding.specs import LocaliseSpec
from playpen.config import Config, apply_overrides
from playpen.measure.pose import PoseError, pose_error
from playpen.measure.truth import true_robot_pose
from playpen.stages.explore import run_exploration

DIVERGED = 0.10  # m: a frame further off than this is a divergence


def _line(name: str, error: PoseError) -> str:
    return (
        f"  {name:<24} position median {error.position_median_m * 100:5.1f} cm, p95 "
        f"{error.position_p95_m * 100:5.1f} cm, max {error.position_max_m * 100:5.1f} cm; "
        f"heading p95 {error.heading_p95_deg:5.2f} deg, max {error.heading_max_deg:5.2f} deg"
    )


Known = dict[int, tuple[BackgroundMap, LocaliseSpec]]


def localise_trace(config: Config, trace: dict, known: Known | None = None):
    """Estimated poses and registered flags of every episode (against ``known[e]`` if
    given: the map and the spec that follows its grid's noise; else building the map
    as exploration does, following the noise of the first scan)."""
    poses = np.empty_like(trace["robot_pose"])
    registered = np.zeros(len(poses), dtype=bool)
    for episode in np.unique(trace["episode"]):
        rows = trace["episode"] == episode
        background, spec = None, config.grounding.localise
        if known is not None:
            background, spec = known[int(episode)]
        poses[rows], registered[rows] = localise_episode(
            trace["ranges"][rows],
            trace["angles"],
            trace["odometry_pose"][rows],
            tuple(true_robot_pose(trace)[rows][0]),  # where the robot was set down
            config.laser.max_range,
            spec,
            background,
            noise_z=config.grounding.noise_z,
        )
    return poses, registered


def held_out_maps(config: Config, trace: dict, poses: np.ndarray) -> Known:
    """Per episode, the map the body localises against, built as exploration builds it
    (the background grid's static surface) from the other episodes' scans at their
    estimated poses, with the spec that follows the grid's noise."""
    spec = config.grounding.localise
    maps = {}
    for episode in np.unique(trace["episode"]):
        others = trace["episode"] != episode
        grid = OccupancyGrid.build(
            trace["ranges"][others],
            trace["angles"],
            poses[others],
            config.laser.max_range,
            config.grounding,
        )
        maps[int(episode)] = grid_map(grid, spec)
    return maps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[*range(6), *range(100, 106)])
    parser.add_argument("--minutes", type=float, help="simulated minutes per episode")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE", help="a config override"
    )
    args = parser.parse_args()
    met = 0
    kept = []
    for seed in args.seeds:
        overrides = [*args.set, f"seed={seed}"]
        if args.minutes is not None:
            overrides.append(f"explore.minutes={args.minutes}")
        config = apply_overrides(Config(), overrides)
        began = time.perf_counter()
        trace = run_exploration(config, workers=args.workers)
        simulated = (time.perf_counter() - began) * args.workers / len(trace["t"])
        truth = true_robot_pose(trace)
        began = time.perf_counter()
        poses, registered = localise_trace(config, trace)
        localised = (time.perf_counter() - began) / len(trace["t"])
        again, again_registered = localise_trace(config, trace, held_out_maps(config, trace, poses))
        slam, known = pose_error(poses, truth), pose_error(again, truth)
        odometry = pose_error(trace["odometry_pose"], truth)
        print(f"seed {seed}: {len(truth)} frames")
        print(_line("dead reckoning", odometry))
        print(_line("mapping as it goes", slam) + f"; registered {registered.mean():.1%}")
        print(
            _line("against the others' map", known) + f"; registered {again_registered.mean():.1%}"
        )
        print(
            f"  time per frame: localisation {localised * 1e3:.2f} ms (map built along), "
            f"simulation {simulated * 1e3:.2f} ms; ratio {localised / simulated:.2f}"
        )
        good = all(
            e.position_p95_m <= 0.03 and e.heading_p95_deg <= 2 and e.position_max_m <= DIVERGED
            for e in (slam, known)
        )
        met += good
        kept.append(
            {
                "seed": seed,
                "frames": len(truth),
                "dead_reckoning": asdict(odometry),
                "mapping": {**asdict(slam), "registered": float(registered.mean())},
                "against_others": {**asdict(known), "registered": float(again_registered.mean())},
                "seconds_per_frame": {
                    "localisation": localised,
                    "simulation": simulated,
                    "ratio": localised / simulated,
                },
                "meets_aims": bool(good),
            }
        )
    aims = "p95 <= 3 cm, <= 2 deg, never > 10 cm off"
    print(f"seeds meeting the aims ({aims}): {met} of {len(args.seeds)}")
    figures = {
        "minutes": args.minutes,
        "workers": args.workers,
        "overrides": args.set,
        "seeds_meeting_aims": met,
        "seeds": kept,
    }
    path = keep_result("bench_localise", args.seeds, figures)
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
