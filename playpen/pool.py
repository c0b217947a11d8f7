"""The process pool the stages run their episodes in.

Every stage that runs independent pieces of work (exploration episodes,
grounding's episodes and tracks, evaluation episodes, push demos) takes them
to a ``spawn`` process pool through :func:`worker_pool`. The pipeline
(``playpen run``) opens one pool for the whole experiment and hands it to
every stage: a spawned worker spends a second or two importing pybullet,
numba's compiled registration and unified-planning, and one pool pays that
once rather than once per stage. The pool imports nothing of the stages
itself: the pipeline names the modules its workers import as they start.
Called on their own, the stages open a pool of their own.
"""

from __future__ import annotations

import importlib
import multiprocessing
from collections.abc import Iterator, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor
from contextlib import contextmanager

__all__ = ["worker_pool"]


def _warm(modules: Sequence[str]) -> None:
    """A worker's start: import ``modules`` (what its work will need), once."""
    for name in modules:
        importlib.import_module(name)


@contextmanager
def worker_pool(
    workers: int, shared: Executor | None = None, warm: Sequence[str] = ()
) -> Iterator[Executor | None]:
    """``shared`` when given (left open), else a new pool of ``workers`` processes
    (closed at the end), or None for one worker: the work runs in this process.
    Each worker imports the modules named in ``warm`` as it starts (for a pool
    that every stage will use: the pipeline names the stages' modules)."""
    if shared is not None:
        yield shared
        return
    if workers <= 1:
        yield None
        return
    context = multiprocessing.get_context("spawn")
    start = _warm if warm else None
    with ProcessPoolExecutor(
        max_workers=workers, mp_context=context, initializer=start, initargs=(tuple(warm),)
    ) as pool:
        yield pool
