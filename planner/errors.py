"""Errors raised by the planner.

:class:`UnknownLaw` is raised when asked to run or draw a law that is not
among those given; it also is a ``ValueError``, and its message names the
law.
"""

from __future__ import annotations

__all__ = ["PlannerError", "UnknownLaw"]


class PlannerError(Exception):
    """Root of every error the planner raises on purpose."""


class UnknownLaw(PlannerError, ValueError):
    """A law id that is not among the laws given."""
