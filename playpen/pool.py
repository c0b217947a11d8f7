"""The process pool the stages run their episodes in.

Every stage that runs independent pieces of work (exploration episodes,
grounding's episodes and tracks, evaluation episodes, push demos) takes them
to a ``spawn`` process pool through :func:`worker_pool`. ``playpen run``
opens one pool for the whole experiment and hands it to every stage: a
spawned worker spends a second or two importing pybullet, numba's compiled
registration and unified-planning, and one pool pays that once rather than
once per stage. Called on their own, the stages open a pool of their own.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Iterator
from concurrent.futures import Executor, ProcessPoolExecutor
from contextlib import contextmanager

__all__ = ["worker_pool"]


def _warm() -> None:
    """A worker's start: import what the stages' work needs, once."""
    import playpen.demos
    import playpen.evaluate
    import playpen.perceive  # noqa: F401  (grounding, numba's registration)


@contextmanager
def worker_pool(
    workers: int, shared: Executor | None = None, warm: bool = False
) -> Iterator[Executor | None]:
    """``shared`` when given (left open), else a new pool of ``workers`` processes
    (closed at the end), or None for one worker: the work runs in this process.
    ``warm`` workers import every stage's modules as they start (for a pool
    that every stage will use)."""
    if shared is not None:
        yield shared
        return
    if workers <= 1:
        yield None
        return
    context = multiprocessing.get_context("spawn")
    start = _warm if warm else None
    with ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=start) as pool:
        yield pool
