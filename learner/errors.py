"""Errors raised by the learner.

:class:`BadTrace` is raised for a trace that cannot be learned from as given:
no frames, arrays of different lengths, a feature that never has a value. It
also is a ``ValueError``; the message names the array and says what was
expected and what came.
"""

from __future__ import annotations

__all__ = ["BadParameter", "BadTrace", "LearnerError"]


class LearnerError(Exception):
    """Root of every error the learner raises on purpose."""


class BadTrace(LearnerError, ValueError):
    """A trace of features and motors that does not hold together."""


class BadParameter(LearnerError, ValueError):
    """A learning parameter is out of range; ``field`` names it."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field
        self.message = message
