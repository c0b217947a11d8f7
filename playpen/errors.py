"""Errors a user can cause, each with the exit code the CLI returns for it.

=====  =====================================================
code   meaning
=====  =====================================================
0      done
1      a push demo ran but did not get the object to its goal
2      bad input: config key, value, option or folder
3      planning failed (unsolvable, timeout, planner error)
4      a damaged run file, or one of another schema version
5      a sweep finished, but some of its runs failed (``sweep.json`` lists them)
130    interrupted (Ctrl-C)
=====  =====================================================
"""

from __future__ import annotations

__all__ = [
    "BadInput",
    "ConfigError",
    "DamagedRunFile",
    "PlanningFailed",
    "PlaypenError",
    "RunsFailed",
]


class PlaypenError(Exception):
    """Root of the errors the application reports as one line and an exit code."""

    exit_code = 1


class BadInput(PlaypenError, ValueError):
    """The user asked for something that cannot be done as asked."""

    exit_code = 2


class ConfigError(BadInput):
    """A config key, value or file is wrong."""


class PlanningFailed(PlaypenError):
    """The planner found no plan (unsolvable, timed out or failed)."""

    exit_code = 3


class DamagedRunFile(PlaypenError):
    """A run file cannot be read, or has another schema version. Names the file."""

    exit_code = 4


class RunsFailed(PlaypenError):
    """A sweep ran to its end, but some of its runs failed; their errors are recorded."""

    exit_code = 5
