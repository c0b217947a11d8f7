"""The push demos of ``playpen run``: one per object, to a goal drawn from the run's seed.

Demo ``i`` (the object's index) draws its start and goal from the demo stream
(:class:`agent.streams.Stream`), ``SeedSequence(seed, spawn_key=(5, i))``,
both in the playpen within its placing margin and at least 0.3 m apart, and
pushes as ``playpen push`` does (push stream index ``5000 + i``), writing
``demo-<object>.json``. Each demo depends only on the run and its object, so
the pipeline runs them side by side and the files are the same however many
workers there are.
"""

from __future__ import annotations

import math
from pathlib import Path

from agent.push import Goal, PushResult
from agent.streams import Stream, generator
from playpen.config import Config
from playpen.records import write_push
from playpen.rundir import RunDir
from playpen.stages.push import push_in_run
from sim.placements import point_in_disc

__all__ = ["demo_task", "run_demo"]

_DEMO_TRAVEL = 0.3


def demo_task(config: Config, object_index: int) -> tuple[tuple[float, float], Goal]:
    """The seeded (start, goal) of ``playpen run``'s push demo for object ``object_index``:
    both in the playpen, within its placing margin, at least 0.3 m apart."""
    rng = generator(config.seed, Stream.DEMO, object_index)
    radius = config.world.playpen_radius - config.experimenter.place_margin
    while True:
        points = [point_in_disc(rng, radius) for _ in range(2)]
        if math.dist(*points) >= _DEMO_TRAVEL:
            return points[0], Goal(*points[1])


def run_demo(
    run: RunDir, config: Config, object_name: str, film_every: int | None = None
) -> tuple[PushResult, Path]:
    """``playpen run``'s push demo of ``object_name``; writes ``demo-<object>.json``."""
    index = config.objects.names.index(object_name)
    start, goal = demo_task(config, index)
    push_index = int(Stream.DEMO) * 1000 + index
    result = push_in_run(run, config, object_name, goal, push_index, start, film_every=film_every)
    return result, write_push(run, RunDir.demo(object_name), result)
