"""The words of a headline: a :class:`Headline`, and how its figures are written
(whole percentages, ranges, seed ranges), for ``benchmarks/figure_lines.py``."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

__all__ = ["TIMES", "Headline", "pct", "pct_span", "seeds_text", "short_of", "span"]

TIMES = "\N{MULTIPLICATION SIGN}"


@dataclass(frozen=True)
class Headline:
    """One benchmark's figures in words, its aim, and whether the figures meet it."""

    figures: str
    aim: str
    misses: tuple[str, ...] = ()
    """What falls short of the aim, in words; none: the aim is met."""
    brief: str = ""
    """The figures as the README gives them, where they are shorter than ``figures``."""

    @property
    def met(self) -> bool:
        return not self.misses


# -- how figures are written -------------------------------------------------------------


def pct(share: float) -> str:
    """A share as a whole percentage."""
    return f"{100 * share:.0f} %"


def span(values: Iterable[float], digits: int, scale: float = 1.0) -> str:
    """The least and the most of ``values`` (scaled), or the one value when they agree."""
    low, high = (f"{scale * v:.{digits}f}" for v in (min(values), max(values)))
    return low if low == high else f"{low}-{high}"


def pct_span(values: Sequence[float]) -> str:
    return f"{span(values, 0, 100)} %"


def seeds_text(seeds: Sequence[int]) -> str:
    """Seeds as ranges: ``0, 489-491``."""
    ordered, parts = sorted(seeds), []
    start = prev = ordered[0]
    for seed in [*ordered[1:], None]:
        if seed is not None and seed == prev + 1:
            prev = seed
            continue
        parts.append(str(start) if start == prev else f"{start}-{prev}")
        if seed is not None:
            start = prev = seed
    return ", ".join(parts)


def short_of(checks: Iterable[tuple[bool, str]]) -> tuple[str, ...]:
    """The words of each check that failed."""
    return tuple(words for held, words in checks if not held)
