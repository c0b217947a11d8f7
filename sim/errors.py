"""Errors raised by the simulator layer.

One root, :class:`SimError`, and :class:`BadSpec` for a world description that
cannot be built. ``BadSpec`` also is a ``ValueError`` and carries the name of the
offending field, so the application can name the config key in its message.
"""

from __future__ import annotations

__all__ = ["BadSpec", "SimError"]


class SimError(Exception):
    """Root of every error the simulator raises on purpose."""


class BadSpec(SimError, ValueError):
    """A spec field holds a value the simulator cannot use.

    ``field`` is the field's name within its spec (``"radius"``), ``message``
    says what was expected and what came.
    """

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field
        self.message = message
