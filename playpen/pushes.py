"""The pushes a run makes: one push (``playpen push``) and the push demos of
``playpen run``, each with its record and animation in the run folder.

What they have to say goes through a :class:`~playpen.display.Display`, as
the pipeline's stages do (:mod:`playpen.pipeline`).
"""

from __future__ import annotations

from collections.abc import Sequence
from concurrent.futures import Executor
from dataclasses import dataclass
from pathlib import Path

from agent.push import Goal, PushResult
from playpen.config import Config
from playpen.display import QUIET, Display
from playpen.errors import BadInput
from playpen.pool import worker_pool
from playpen.report.animation import GIF_EVERY, write_gif
from playpen.run_laws import no_pose_reason
from playpen.rundir import RunDir
from playpen.stages.demos import run_demo
from playpen.stages.push import check_planned, push_run

__all__ = ["Demo", "push", "push_demos"]


def push(
    run: RunDir,
    object_name: str,
    goal: Goal,
    start: tuple[float, float] | None = None,
    config: Config | None = None,
    gif: Path | None = None,
) -> tuple[PushResult, Path]:
    """One push in ``run`` (``playpen push``): ``push-<n>.json``, and the animation at
    ``gif`` when given. A ``gif`` that cannot be written is refused before anything
    is simulated; a push that found no first plan is PlanningFailed, after its
    record (and animation) are written."""
    if gif is not None and (gif.is_dir() or (gif.parent.exists() and not gif.parent.is_dir())):
        raise BadInput(f"--gif {gif}: expected a file in a folder")
    result, record = push_run(
        run, object_name, goal, start, config, None if gif is None else GIF_EVERY
    )
    if gif is not None:
        try:
            write_gif(gif, result, config or run.read_config())
        except OSError as err:
            raise BadInput(
                f"--gif {gif}: cannot be written ({err.strerror}); the record is in {record}"
            ) from err
    check_planned(result, goal, record)
    return result, record


@dataclass(frozen=True)
class Demo:
    """What a push demo did, and where its files are."""

    object: str
    success: bool
    final_error: float
    sim_seconds: float
    replans: int
    record: Path
    gif: Path


def _demo(folder: Path, config: Config, object_name: str) -> Demo:
    run = RunDir(folder)
    result, record = run_demo(run, config, object_name, film_every=GIF_EVERY)
    gif = write_gif(run.file(RunDir.demo(object_name, ".gif")), result, config)
    return Demo(
        object_name,
        result.success,
        result.final_error,
        result.sim_seconds,
        result.replans,
        record,
        gif,
    )


def push_demos(
    run: RunDir,
    workers: int = 1,
    names: Sequence[str] | None = None,
    pool: Executor | None = None,
    display: Display = QUIET,
) -> list[Demo]:
    """The push demos of ``names`` (default every object), side by side in ``workers``
    processes (or ``pool``); BadInput when the run has nothing to push with."""
    reason = no_pose_reason(run)
    if reason:
        raise BadInput(reason)
    config = run.read_config()
    names = list(config.objects.names if names is None else names)
    with worker_pool(min(workers, len(names)), pool) as executor:
        if executor is None:
            demos = [_demo(run.path, config, name) for name in names]
        else:
            futures = [executor.submit(_demo, run.path, config, name) for name in names]
            demos = [future.result() for future in futures]
    for demo in demos:
        verdict = "reached" if demo.success else "did not reach"
        display.say(
            f"demo: the {demo.object} {verdict} its goal (error {demo.final_error:.3f} m, "
            f"{demo.sim_seconds:.0f} simulated s, {demo.replans} replans); "
            f"wrote {demo.record} and {demo.gif}"
        )
    return demos
