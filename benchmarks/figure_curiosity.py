"""Curious babbling's headline, from ``bench_curiosity.py``'s kept result
(``benchmarks/figure_lines.py`` names it in ``HEADLINES``): the seeds on which all the
paper's findings held under the paper's protocol, by policy and minutes of babbling, and
the aims of issue 38 (curious: 9 of 10 at the paper's 20 minutes, 7 of 10 at 10)."""

from __future__ import annotations

from collections.abc import Sequence

from figure_words import Headline, seeds_text

__all__ = ["curiosity"]

AIMS = ((20.0, 9, "the paper's budget"), (10.0, 7, "half of it"))
"""Curious babbling's aims: (minutes of babbling, seeds of 10, in words)."""


def curiosity(results: Sequence[dict]) -> Headline:
    result = results[0]
    curve = result["figures"]["curve"]
    seeds = seeds_text(result["seeds"])

    def held(policy: str) -> str:
        points = sorted(curve.get(policy, []), key=lambda p: p["babbling_minutes"])
        return ", ".join(
            f"{p['babbling_minutes']:g} min {p['all']} of {p['seeds']}" for p in points
        )

    misses = []
    for minutes, need, words in AIMS:
        points = [p for p in curve.get("curious", []) if p["babbling_minutes"] == minutes]
        if not points:
            misses.append(f"curious at {words} not run")
        elif points[0]["all"] * 10 < need * points[0]["seeds"]:
            misses.append(f"curious at {words}: {points[0]['all']} of {points[0]['seeds']}")
    return Headline(
        figures=(
            f"the paper's protocol on seeds {seeds}, all the paper's findings held, by "
            f"minutes of babbling: random {held('random')}; curious {held('curious')}"
        ),
        aim="curious babbling: 9 of 10 at 20 minutes, 7 of 10 at 10",
        misses=tuple(misses),
    )
