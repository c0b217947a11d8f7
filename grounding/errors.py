"""Errors raised by the grounding layer.

:class:`BadScan` is raised for input that cannot be grounded as given: a scan
whose length does not match its angles, negative ranges, a pose of the wrong
shape. It also is a ``ValueError``. An object not in view is not an error: its
features are NaN. A bad parameter (a field of ``GroundingSpec``) is a
:class:`spec.fields.BadField`, the one error every layer raises for a bad field.
"""

from __future__ import annotations

__all__ = ["BadScan", "GroundingError"]


class GroundingError(Exception):
    """Root of every error the grounding layer raises on purpose."""


class BadScan(GroundingError, ValueError):
    """Scans, angles or poses that do not fit together; the message says how."""
