"""Exploration speed: `playpen explore` against a bare pybullet loop.

Runs the exploration stage of `playpen explore` (one worker, so on one core)
on the default config, or a shortened one, then a bare loop over the same
world that makes the same number of physics steps and laser ray casts with raw
pybullet calls, replaying the motor commands the exploration recorded, with no
policy, experimenter, noise or recording. The bare loop casts the rays with
pybullet's own ray test, whatever ``laser.cast`` says: with the default
closed-form cast (``exact``) the exploration's laser is cheaper than the
baseline's, and the ratio can fall below 1. Prints both wall times and their
ratio, and the whole `playpen explore` command's time too (start-up, the
exploration, grounding the trace, writing the run; grounding has its own
benchmark, bench_grounding.py). The raw figures are kept in
``benchmarks/results/bench_explore-<time>.json``.

    .venv/bin/python benchmarks/bench_explore.py --episodes 4   # the paper's 4 x 5 minutes
    .venv/bin/python benchmarks/bench_explore.py                # the default 8 x 5 minutes
    .venv/bin/python benchmarks/bench_explore.py --minutes 1

Aims (issue 2): ratio <= 1.3; 20 simulated minutes <= 30 s.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from keep import keep_result

from playpen.config import Config, apply_overrides
from playpen.measure.truth import true_robot_pose
from playpen.stages.explore import run_exploration
from sim.pybullet_quiet import pb
from sim.types import Pose2D
from sim.world import World


def time_playpen_explore(overrides: list[str], out: Path) -> float:
    sets = [arg for item in overrides for arg in ("--set", item)]
    command = [sys.executable, "-m", "playpen", "explore", "--out", str(out), "--workers", "1"]
    start = time.perf_counter()
    subprocess.run([*command, *sets], check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def time_bare_loop(config: Config, trace: dict[str, np.ndarray]) -> float:
    """Same physics steps and ray casts as the exploration, with nothing else."""
    laser = config.laser
    start_time = time.perf_counter()
    for episode in range(config.explore.episodes):
        rows = np.flatnonzero(trace["episode"] == episode)
        with World(
            config.world, config.robot, config.laser, config.objects, np.random.default_rng(0)
        ) as world:
            client = world.client
            steps = world.steps_per_frame(config.rate_hz)
            x, y, yaw = true_robot_pose(trace)[rows[0]]
            world.reset_robot(Pose2D(x, y, yaw))
            oid = int(trace["object_id"][rows[0]])
            if oid >= 0:
                name = str(trace["object_names"][oid])
                world.place_object(name, Pose2D(*trace["truth_object_pose"][rows[0]]))
            body = world.robot_body
            radius = config.robot.radius
            z = np.full(laser.rays, laser.height)
            angles = world.angles
            half_track = config.robot.track / 2
            wheel = config.robot.wheel_radius
            last = None
            for row in rows:
                (px, py, _), quat = pb.getBasePositionAndOrientation(body, physicsClientId=client)
                heading = pb.getEulerFromQuaternion(quat)[2]
                cos, sin = np.cos(angles + heading), np.sin(angles + heading)
                frm = np.column_stack((px + radius * cos, py + radius * sin, z))
                to = np.column_stack((px + laser.max_range * cos, py + laser.max_range * sin, z))
                pb.rayTestBatch(frm, to, numThreads=1, physicsClientId=client)
                drive, turn = trace["motor"][row]
                if (drive, turn) != last:
                    forward, spin = drive / wheel, turn * half_track / wheel
                    pb.setJointMotorControlArray(
                        body,
                        (0, 1),
                        pb.VELOCITY_CONTROL,
                        targetVelocities=(forward - spin, forward + spin),
                        forces=(config.robot.wheel_force,) * 2,
                        physicsClientId=client,
                    )
                    last = (drive, turn)
                for _ in range(steps):
                    pb.stepSimulation(physicsClientId=client)
    return time.perf_counter() - start_time


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, help="simulated minutes per episode")
    parser.add_argument("--episodes", type=int, help="number of episodes")
    args = parser.parse_args()
    overrides = []
    if args.minutes is not None:
        overrides.append(f"explore.minutes={args.minutes}")
    if args.episodes is not None:
        overrides.append(f"explore.episodes={args.episodes}")
    config = apply_overrides(Config(), overrides)
    sim_seconds = config.explore.episodes * config.explore.minutes * 60
    start = time.perf_counter()
    trace = run_exploration(config, workers=1)
    explore = time.perf_counter() - start
    bare = time_bare_loop(config, trace)
    with tempfile.TemporaryDirectory() as tmp:
        command = time_playpen_explore(overrides, Path(tmp) / "run")
    frames = len(trace["t"])
    steps = frames * round(config.world.physics_hz / config.rate_hz)
    print(
        f"simulated: {sim_seconds:.0f} s in {frames} frames, {steps} physics steps, "
        f"{frames} scans of {config.laser.rays} rays"
    )
    print(
        f"exploration stage (1 worker):            {explore:6.2f} s wall "
        f"({sim_seconds / explore:5.1f} x real time)"
    )
    print(f"bare pybullet loop, same steps and rays: {bare:6.2f} s wall")
    print(f"ratio exploration / bare: {explore / bare:.2f}  (aim <= 1.3)")
    if math.isclose(sim_seconds, 1200.0):
        print(f"20 simulated minutes: {explore:.1f} s  (aim <= 30 s)")
    print(f"whole `playpen explore --workers 1`, incl. grounding: {command:6.2f} s wall")
    figures = {
        "episodes": config.explore.episodes,
        "minutes": config.explore.minutes,
        "simulated_seconds": sim_seconds,
        "frames": frames,
        "physics_steps": steps,
        "rays_per_scan": config.laser.rays,
        "explore_seconds": explore,
        "real_time_factor": sim_seconds / explore,
        "bare_seconds": bare,
        "ratio": explore / bare,
        "command_seconds": command,
    }
    path = keep_result("bench_explore", [config.seed], figures)
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
