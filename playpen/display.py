"""How the pipeline speaks: log lines, notes, progress bars and spinners.

A :class:`Display` bundles the four; the command line's prints and draws on
the terminal (:mod:`playpen.progress`), :data:`QUIET` (the tests', the
benchmarks') says nothing.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager, contextmanager
from dataclasses import dataclass

__all__ = ["QUIET", "Display"]


@contextmanager
def _quiet_bar(label: str, total: float, unit: str) -> Iterator[Callable[[float], None]]:
    yield lambda amount: None


@contextmanager
def _quiet_work(label: str) -> Iterator[None]:
    yield


def _silent(text: str) -> None:
    return None


@dataclass(frozen=True)
class Display:
    """Where the pipeline's words go: ``say`` a line of the log, ``warn`` a note on
    stderr, ``bar(label, total, unit)`` a progress bar yielding ``advance(amount)``,
    ``working(label)`` a spinner for a stage with no measure of its work."""

    say: Callable[[str], None] = _silent
    warn: Callable[[str], None] = _silent
    bar: Callable[[str, float, str], AbstractContextManager[Callable[[float], None]]] = _quiet_bar
    working: Callable[[str], AbstractContextManager[None]] = _quiet_work


QUIET = Display()
