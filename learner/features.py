"""What each mined feature is: its dimension, what it is of and its kind of quantity.

The learner mines any named arrays; whoever gives it a trace may also say
what each array measures (:class:`Feature`), and the learner's output
(``laws.json``) carries that table beside the laws. The planning bridge
reads a law's role from it (:mod:`planner.roles`): a law on the robot's
position whose change follows the robot's heading is a drive, whatever the
feature is called.

``of`` is ``"robot"`` or ``"object"``, ``kind`` one of :data:`spec.kinds.KINDS`
(the words every layer shares).

>>> f = Feature("robot-position", 2, "robot", "position")
>>> Feature.from_json(f.as_json()) == f
True
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from spec.kinds import KINDS, OWNERS

__all__ = ["Feature", "features_from_json", "features_json"]


@dataclass(frozen=True)
class Feature:
    """One feature: its ``name``, dimension ``dim``, what it is ``of`` and its ``kind``."""

    name: str
    dim: int
    of: str
    kind: str

    def __post_init__(self) -> None:
        if self.of not in OWNERS:
            raise ValueError(f"feature {self.name!r}: of must be one of {OWNERS}, got {self.of!r}")
        if self.kind not in KINDS:
            raise ValueError(
                f"feature {self.name!r}: kind must be one of {KINDS}, got {self.kind!r}"
            )
        if self.dim < 1:
            raise ValueError(f"feature {self.name!r}: dim must be positive, got {self.dim}")

    def as_json(self) -> dict[str, Any]:
        return {"name": self.name, "dim": self.dim, "of": self.of, "kind": self.kind}

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Feature:
        """The feature :meth:`as_json` wrote (KeyError/ValueError on a malformed one)."""
        return cls(str(data["name"]), int(data["dim"]), str(data["of"]), str(data["kind"]))


def features_json(features: Mapping[str, Feature]) -> list[dict[str, Any]]:
    """The table as plain data, in the given order."""
    return [feature.as_json() for feature in features.values()]


def features_from_json(data: list[Any]) -> dict[str, Feature]:
    """The table :func:`features_json` wrote, by name."""
    table = [Feature.from_json(item) for item in data]
    return {feature.name: feature for feature in table}
