"""The planning engines Playpen can call, by the names the config uses (``plan.planner``).

Kept apart from :mod:`planner.solve`, which imports unified-planning, so that
checking a config does not load the planners.
"""

from __future__ import annotations

__all__ = ["PLANNERS"]

PLANNERS = ("fast-downward", "pyperplan")
"""``fast-downward`` (the default) and ``pyperplan`` (fit only for small problems)."""
