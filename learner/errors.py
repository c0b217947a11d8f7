"""Errors raised by the learner.

:class:`BadTrace` is raised for a trace that cannot be learned from as given:
no frames, arrays of different lengths, a feature that never has a value. It
also is a ``ValueError``; the message names the array and says what was
expected and what came. A bad parameter (a field of ``LearnSpec``) is a
:class:`spec.fields.BadField`, the one error every layer raises for a bad field.
"""

from __future__ import annotations

__all__ = ["BadTrace", "LearnerError"]


class LearnerError(Exception):
    """Root of every error the learner raises on purpose."""


class BadTrace(LearnerError, ValueError):
    """A trace of features and motors that does not hold together."""
