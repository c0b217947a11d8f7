"""Progress display: rich on a terminal, the commands' plain log lines otherwise.

:func:`progress_bar` draws a bar for a stage whose amount of work is known
(simulated seconds to explore, laws to evaluate); :func:`working` shows a
spinner with the stage's name for one that has no such measure (grounding,
the push demos, the report). Both draw on stderr, and only when it is a
terminal: piped or logged, a run prints its log lines and nothing else.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

__all__ = ["progress_bar", "working"]


@contextmanager
def progress_bar(label: str, total: float, unit: str) -> Iterator[Callable[[float], None]]:
    """Yield ``advance(amount)``; draws a bar on stderr when it is a terminal."""
    if not sys.stderr.isatty():
        yield lambda amount: None
        return
    columns = (
        TextColumn(f"[bold]{label}"),
        BarColumn(),
        TextColumn(f"{{task.completed:.0f}}/{{task.total:.0f}} {unit}"),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
    )
    with Progress(*columns, console=Console(stderr=True)) as progress:
        task = progress.add_task(label, total=total)
        yield lambda amount: progress.advance(task, amount)


@contextmanager
def working(label: str) -> Iterator[None]:
    """A spinner naming the stage on stderr while it works, when stderr is a terminal."""
    if not sys.stderr.isatty():
        yield
        return
    with Console(stderr=True).status(f"[bold]{label}[/bold] …"):
        yield
