"""What a sweep's worker does with one :class:`~playpen.sweep.spec.RunTask`.

:func:`run_task` runs the pipeline of ``playpen run`` into the task's folder
in the worker's own process (``workers=1``: a worker is one core, and builds
its own pybullet client for each episode), then reads the run's result off
the folder it made (:func:`~playpen.sweep.results.summarise`). A run folder
that is complete already is only read: the pipeline skips every stage that
is up to date, so a run interrupted in mid-stage continues where it stopped.
A :class:`~playpen.errors.PlaypenError` (a config the pipeline refuses, a
damaged file) fails the same way every time, so it is returned as a failed
result rather than retried; anything else is raised, and the sweep's engine
retries it.
"""

from __future__ import annotations

import time

from playpen.errors import PlaypenError
from playpen.pipeline import run_pipeline
from playpen.rundir import RunDir
from playpen.sweep.results import RunResult, summarise
from playpen.sweep.spec import RunTask

__all__ = ["error_line", "run_task"]


def run_task(task: RunTask) -> RunResult:
    """Run ``task`` (or continue it) and return its result."""
    began = time.perf_counter()
    try:
        run_pipeline(task.folder, task.config, workers=1, stages=task.stages)
        return summarise(RunDir(task.folder), task.variant, task.seed, time.perf_counter() - began)
    except PlaypenError as err:
        return RunResult.failed(task.variant, task.seed, task.folder, error_line(err))


def error_line(err: BaseException) -> str:
    """An error as one line: its type and its message's first line."""
    text = str(err).strip().splitlines()
    return f"{type(err).__name__}: {text[0] if text else ''}".rstrip(": ")
