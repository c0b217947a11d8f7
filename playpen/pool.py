"""The process pool the stages run their episodes in.

Every stage that runs independent pieces of work (exploration episodes,
grounding's episodes and tracks, evaluation episodes, push demos) takes them
to a process pool through :func:`worker_pool`. The pipeline (``playpen
run``) opens one pool for the whole experiment and hands it to every stage:
a fresh worker spends a second or two importing pybullet, numba's compiled
registration and unified-planning, and one pool pays that once rather than
once per stage. The pool imports nothing of the stages itself: the pipeline
names the modules its workers import (:data:`STAGE_MODULES`).

The workers are forked from a *fork server*: a fresh process that imports
those modules once, holds no thread of this one (the progress display), and
forks each worker ready to work. A command that opens the pool starts it
before it imports the stages (:func:`start_server`, from :mod:`playpen.cli`),
so that its imports run on the other core beside this process's own, and the pool's workers start
at once when the first stage asks for them. Called on their own, the stages
open a pool of their own from the same server.
"""

from __future__ import annotations

import importlib
import multiprocessing
from collections.abc import Iterator, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor
from contextlib import contextmanager

__all__ = ["STAGE_MODULES", "start_server", "worker_pool"]

STAGE_MODULES = ("playpen.stages.demos", "playpen.stages.evaluate", "playpen.stages.ground")
"""What a pool's workers import before they work (grounding: numba's registration)."""


def _warm(modules: Sequence[str]) -> None:
    """A worker's start: import ``modules`` (what its work will need), once."""
    for name in modules:
        importlib.import_module(name)


def _forks() -> bool:
    """Whether this platform has a fork server (not on Windows: there each worker is
    spawned and imports its modules as it starts)."""
    return "forkserver" in multiprocessing.get_all_start_methods()


def start_server(modules: Sequence[str] = STAGE_MODULES) -> None:
    """Start the fork server now, importing ``modules`` (a later :func:`worker_pool`
    forks its workers from it); nothing if it is running already, or if the platform
    has none."""
    if not _forks():
        return
    from multiprocessing import forkserver  # where there is one

    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(list(modules))
    forkserver.ensure_running()


@contextmanager
def worker_pool(
    workers: int, shared: Executor | None = None, warm: Sequence[str] = ()
) -> Iterator[Executor | None]:
    """``shared`` when given (left open), else a new pool of ``workers`` processes
    (closed at the end), or None for one worker: the work runs in this process.
    Each worker has the modules named in ``warm`` imported before it works (for a
    pool that every stage will use: the pipeline names :data:`STAGE_MODULES`): the
    fork server imports them when this starts it, else each worker as it starts."""
    if shared is not None:
        yield shared
        return
    if workers <= 1:
        yield None
        return
    start_server(warm)
    context = multiprocessing.get_context("forkserver" if _forks() else "spawn")
    start = _warm if warm else None
    with ProcessPoolExecutor(
        max_workers=workers, mp_context=context, initializer=start, initargs=(tuple(warm),)
    ) as pool:
        yield pool
