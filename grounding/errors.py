"""Errors raised by the grounding layer.

:class:`BadScan` is raised for input that cannot be grounded as given: a scan
whose length does not match its angles, negative ranges, a pose of the wrong
shape. It also is a ``ValueError``. An object not in view is not an error: its
features are NaN.
"""

from __future__ import annotations

__all__ = ["BadParameter", "BadScan", "GroundingError"]


class GroundingError(Exception):
    """Root of every error the grounding layer raises on purpose."""


class BadScan(GroundingError, ValueError):
    """Scans, angles or poses that do not fit together; the message says how."""


class BadParameter(GroundingError, ValueError):
    """A grounding parameter is out of range; ``field`` names it."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field
        self.message = message
