"""The push demos of ``playpen run``: one per object, to a goal drawn from the run's seed.

Demo ``i`` (the object's index) draws its start and goal from
``SeedSequence(seed, spawn_key=(5, i))``, both in the playpen within its
placing margin and at least 0.3 m apart, and pushes as ``playpen push`` does
(push stream index ``5000 + i``), writing ``demo-<object>.json`` and
``demo-<object>.gif``. :func:`run_demos` runs them side by side in a process
pool; each demo depends only on the run and its object, so the files are the
same however many workers there are.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from concurrent.futures import Executor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from playpen.animation import GIF_EVERY, write_gif
from playpen.config import Config
from playpen.pool import worker_pool
from playpen.push import Goal, PushResult, push_in_run
from playpen.rundir import RunDir

__all__ = ["DEMO_STREAM", "Demo", "demo_task", "run_demo", "run_demos"]

DEMO_STREAM = 5
_DEMO_TRAVEL = 0.3


def demo_task(config: Config, object_index: int) -> tuple[tuple[float, float], Goal]:
    """The seeded (start, goal) of ``playpen run``'s push demo for object ``object_index``:
    both in the playpen, within its placing margin, at least 0.3 m apart."""
    rng = np.random.default_rng(
        np.random.SeedSequence(config.seed, spawn_key=(DEMO_STREAM, object_index))
    )
    radius = config.world.playpen_radius - config.experimenter.place_margin
    while True:
        points = []
        for _ in range(2):
            r, theta = radius * math.sqrt(rng.random()), rng.uniform(-math.pi, math.pi)
            points.append((r * math.cos(theta), r * math.sin(theta)))
        if math.dist(*points) >= _DEMO_TRAVEL:
            return points[0], Goal(*points[1])


def run_demo(run: RunDir, config: Config, object_name: str) -> tuple[PushResult, Path, Path]:
    """``playpen run``'s push demo of ``object_name``: ``demo-<object>.json`` and ``.gif``."""
    index = config.objects.names.index(object_name)
    start, goal = demo_task(config, index)
    result = push_in_run(
        run, config, object_name, goal, DEMO_STREAM * 1000 + index, start, record_every=GIF_EVERY
    )
    record = run.write_text(
        f"demo-{object_name}.json", json.dumps(result.as_json(), indent=2) + "\n"
    )
    gif = write_gif(run.file(f"demo-{object_name}.gif"), result, config)
    return result, record, gif


@dataclass(frozen=True)
class Demo:
    """What a demo did, and where its files are."""

    object: str
    success: bool
    final_error: float
    sim_seconds: float
    replans: int
    record: Path
    gif: Path


def _demo(folder: Path, config: Config, object_name: str) -> Demo:
    result, record, gif = run_demo(RunDir(folder), config, object_name)
    return Demo(
        object_name,
        result.success,
        result.final_error,
        result.sim_seconds,
        result.replans,
        record,
        gif,
    )


def run_demos(
    run: RunDir,
    config: Config,
    workers: int = 1,
    names: Sequence[str] | None = None,
    pool: Executor | None = None,
) -> list[Demo]:
    """The demos of ``names`` (default every object), in ``workers`` processes (or
    ``pool``), in order."""
    names = list(config.objects.names if names is None else names)
    with worker_pool(min(workers, len(names)), pool) as executor:
        if executor is None:
            return [_demo(run.path, config, name) for name in names]
        futures = [executor.submit(_demo, run.path, config, name) for name in names]
        return [future.result() for future in futures]
