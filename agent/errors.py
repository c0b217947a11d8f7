"""Errors raised by the agent layer.

:class:`BadRequest` is a task the robot cannot be asked to do as given: a goal
outside the floor, an object the world does not have, a start no robot fits
beside. It also is a ``ValueError``; it names the request's part that was
wrong (``field``: ``object``, ``goal``, ``start``, ...) and says what was
expected (``message``), in words for any caller: the command line puts its
own flag before the message (``--goal: ...``), a Gymnasium user reads
``goal: ...``.
"""

from __future__ import annotations

from spec.fields import BadField

__all__ = ["AgentError", "BadRequest"]


class AgentError(Exception):
    """Root of every error the agent layer raises on purpose."""


class BadRequest(AgentError, BadField):
    """A task that cannot be asked for: ``field`` names the part that was wrong,
    ``message`` says what was expected and what came (as a config's
    :class:`spec.fields.BadField` does, which it is)."""
