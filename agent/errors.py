"""Errors raised by the agent layer.

:class:`BadRequest` is a task the robot cannot be asked to do as given: a goal
outside the floor, an object the world does not have, a start no robot fits
beside. It also is a ``ValueError``; the message names the argument and says
what was expected.
"""

from __future__ import annotations

__all__ = ["AgentError", "BadRequest"]


class AgentError(Exception):
    """Root of every error the agent layer raises on purpose."""


class BadRequest(AgentError, ValueError):
    """A task that cannot be asked for; the message names what was wrong."""
