"""Errors raised by the simulator layer.

One root, :class:`SimError`, for the errors the simulator raises on purpose.
A spec field or argument the simulator cannot use is a
:class:`spec.fields.BadField` (a ``ValueError`` naming the field), the one error
every layer raises for a bad field, so the application can name the config key
in its message.
"""

from __future__ import annotations

__all__ = ["SimError"]


class SimError(Exception):
    """Root of every error the simulator raises on purpose."""
