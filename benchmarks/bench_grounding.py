"""Grounding accuracy and speed on seeded explorations.

For each seed: explore (the default 8 x 5 simulated minutes, one worker, timed
per frame: the simulation baseline), ground the trace, and print each
feature's error against the simulator's ground truth, the failure rates,
recognition accuracy, and grounding's time per frame next to the
simulation's. The per-frame figure that matters in the loop is the *online*
step (find the object, track it, fit the learned shape models), timed frame by
frame against the finished library; building the background grid and the
library is a one-off per run, reported separately.

    .venv/bin/python benchmarks/bench_grounding.py                # seeds 0 1 2
    .venv/bin/python benchmarks/bench_grounding.py --seeds 0 --minutes 2

Aims (issue 3): mean-index within 2 deg, min-distance within 2 cm,
object-position median <= 3 cm, bin heading median <= 10 deg, recognition
>= 95 %; online grounding <= 1 ms per frame median. It also prints the error
of the robot's dead-reckoned pose (wheel odometry, ``robot.odometry``) against
the truth: the figure localisation (issue 15) has to bring to a position p95
of 3 cm and a heading p95 of 2 deg. The raw figures are kept in
``benchmarks/results/bench_grounding-<time>.json``.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
from keep import keep_result

from grounding.grounder import Grounder
from playpen.config import Config, apply_overrides
from playpen.measure.accuracy import grounding_accuracy
from playpen.measure.interventions import intervention_agreement
from playpen.measure.pose import pose_error
from playpen.measure.truth import true_robot_pose
from playpen.pipeline import run_pipeline
from playpen.rundir import RunDir
from playpen.stages.ground import exploration_poses


def online_step_times(config: Config, trace: dict, run: RunDir) -> np.ndarray:
    """Seconds per frame of Grounder.step against the run's grid and library."""
    grid, models = run.read_perception()
    grounder = Grounder(
        grid,
        trace["angles"],
        config.laser.max_range,
        config.grounding,
        models,
        np.random.default_rng(0),
    )
    ranges = trace["ranges"].astype(float)
    times = np.empty(len(ranges))
    for k in range(len(ranges)):
        start = time.perf_counter()
        grounder.step(
            ranges[k], trace["robot_pose"][k], float(trace["t"][k]), int(trace["episode"][k])
        )
        times[k] = time.perf_counter() - start
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--minutes", type=float, help="simulated minutes per episode")
    parser.add_argument("--set", action="append", default=[], help="a config override")
    args = parser.parse_args()
    rows, kept = [], []
    for seed in args.seeds:
        overrides = [f"seed={seed}", *args.set]
        if args.minutes is not None:
            overrides.append(f"explore.minutes={args.minutes}")
        config = apply_overrides(Config(), overrides)
        with tempfile.TemporaryDirectory(prefix="bench-grounding-") as scratch:
            run = RunDir(Path(scratch) / "run")
            times = run_pipeline(run.path, config, workers=1, stages=("explore",))
            trace = run.read_trace()
            sim = times["explore"] / len(trace["t"])
            batch = times["ground"] / len(trace["t"])
            acc = grounding_accuracy(config, trace)
            online = online_step_times(config, trace, run)
        rows.append((seed, acc, sim, batch, online))
        figures: dict = {
            "seed": seed,
            "episodes": config.explore.episodes,
            "minutes": config.explore.minutes,
            "accuracy": asdict(acc),
        }
        print(
            f"seed {seed}: {acc.frames} frames, object in view (>= 5 rays) on {acc.frames_in_view}"
        )
        print(
            f"  mean-index    error median {acc.mean_index_median_deg:.2f} deg, p95 "
            f"{acc.mean_index_p95_deg:.2f} deg, within 2 deg {acc.mean_index_within_2deg:.1%}"
        )
        print(
            f"  min-distance  error median {acc.min_distance_median_m * 100:.2f} cm, p95 "
            f"{acc.min_distance_p95_m * 100:.2f} cm, within 2 cm {acc.min_distance_within_2cm:.1%}"
        )
        for name in acc.position_median_m:
            print(
                f"  object-position {name}: median {acc.position_median_m[name] * 100:.1f} cm, "
                f"p90 {acc.position_p90_m[name] * 100:.1f} cm; standing still, frame to "
                f"frame p99 {acc.still_jump_p99_m[name] * 100:.1f} cm; object-heading median "
                f"{acc.heading_median_deg[name]:.1f} deg"
            )
        print(
            "  failure rate (object in view): "
            + ", ".join(f"{k} {v:.1%}" for k, v in acc.failure_rate.items())
        )
        print(
            f"  recognition (>= 10 rays) {acc.recognition:.1%} with {acc.classes} learned "
            f"shape models; features out of view {acc.features_out_of_view}; hand moves "
            f"joined to a track {acc.hand_moves_joined}"
        )
        if "perceived_move" in trace:
            seen = intervention_agreement(trace)
            figures["interventions"] = {
                "hand_moves": seen.hand_moves,
                "seen": seen.seen,
                "perceived": seen.perceived,
                "explained": seen.explained,
            }
            print(
                f"  the experimenter's moves seen by the robot (a track broken where no motion "
                f"explains it): {seen.seen} of {seen.hand_moves}; of its {seen.perceived} seen "
                f"moves, {seen.explained} were the experimenter's"
            )
        truth = true_robot_pose(trace)
        if config.grounding.pose_source == "estimate":
            own = pose_error(trace["robot_pose"], truth)
            figures["pose_localised"] = asdict(own)
            print(
                f"  robot pose as the robot localised it: position median "
                f"{own.position_median_m * 100:.1f} cm, p95 {own.position_p95_m * 100:.1f} cm, "
                f"max {own.position_max_m * 100:.1f} cm; heading p95 {own.heading_p95_deg:.2f} "
                f"deg, max {own.heading_max_deg:.2f} deg; jitter {own.jitter_median_m * 1e3:.1f} mm"
            )
            if config.grounding.localise.smooth:
                smooth = pose_error(exploration_poses(config, trace), truth)
                figures["pose_smoothed"] = asdict(smooth)
                print(
                    f"  robot pose smoothed for learning: position median "
                    f"{smooth.position_median_m * 100:.1f} cm, p95 "
                    f"{smooth.position_p95_m * 100:.1f} cm, max "
                    f"{smooth.position_max_m * 100:.1f} cm; heading p95 "
                    f"{smooth.heading_p95_deg:.2f} deg; jitter "
                    f"{smooth.jitter_median_m * 1e3:.1f} mm"
                )
        if "odometry_pose" in trace:
            odo = pose_error(trace["odometry_pose"], truth)
            figures["pose_odometry"] = asdict(odo)
            print(
                f"  robot pose by dead reckoning (wheel odometry from where the robot was set "
                f"down): position median {odo.position_median_m * 100:.1f} cm, p95 "
                f"{odo.position_p95_m * 100:.1f} cm, max {odo.position_max_m * 100:.1f} cm; "
                f"heading p95 {odo.heading_p95_deg:.1f} deg, max {odo.heading_max_deg:.1f} deg"
            )
        print(
            f"  time per frame: simulation {sim * 1e3:.2f} ms; grounding online step median "
            f"{np.median(online) * 1e3:.2f} ms (p90 {np.quantile(online, 0.9) * 1e3:.2f} ms), "
            f"ratio {np.median(online) / sim:.2f}; whole batch incl. grid and library "
            f"{batch * 1e3:.2f} ms"
        )
        figures["seconds_per_frame"] = {
            "simulation": sim,
            "online_median": float(np.median(online)),
            "online_p90": float(np.quantile(online, 0.9)),
            "online_ratio": float(np.median(online) / sim),
            "batch": batch,
        }
        kept.append(figures)
    met = [
        acc.mean_index_within_2deg >= 0.99
        and acc.min_distance_p95_m <= 0.02
        and max(acc.position_median_m.values()) <= 0.03
        and acc.heading_median_deg["bin"] <= 10
        and acc.recognition >= 0.95
        and acc.features_out_of_view == 0
        and acc.hand_moves_joined == 0
        for _, acc, *_ in rows
    ]
    print(f"seeds meeting every accuracy aim: {sum(met)} of {len(met)}")
    for figures, ok in zip(kept, met, strict=True):
        figures["meets_aims"] = bool(ok)
    path = keep_result(
        "bench_grounding",
        args.seeds,
        {
            "minutes": args.minutes,
            "overrides": args.set,
            "seeds_meeting_aims": sum(met),
            "seeds": kept,
        },
    )
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
