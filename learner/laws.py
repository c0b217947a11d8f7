"""Control laws: what the learner finds, as frozen data (paper, eq. 8).

A law says that ``property`` changes as ``description`` says (``up``,
``down``, ``direction[<feature>]`` or ``against[<feature>]``) when the robot
is in ``context`` (atoms over perceptual features) and sends a command within
``result`` (atoms over motors); ``command`` is the transfer function's output, the most common
command within the result among the training positives in the context.
``train`` holds the training figures; evaluation by running the law comes
later.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from learner.conjunction import Atom
from learner.conjunction import Figures as TrainFigures

__all__ = ["DIRECTED", "ControlLaw", "TrainFigures"]

DIRECTED = ("direction", "against")
"""The descriptions of a vector's change relative to another feature: ``direction[p]``
(along p, the paper's) and ``against[p]`` (opposite to p)."""


@dataclass(frozen=True)
class ControlLaw:
    """One candidate control law."""

    id: str
    property: str
    description: str
    epsilon: float
    epsilon_prime: float | None
    context: tuple[Atom, ...]
    result: tuple[Atom, ...]
    command: tuple[tuple[str, float], ...]
    train: TrainFigures

    @property
    def mode(self) -> str:
        """The kind of change: ``up``, ``down``, ``direction`` (along another feature)
        or ``against`` (opposite to another feature)."""
        return self.description.split("[", 1)[0]

    @property
    def reference(self) -> str | None:
        """The feature a direction law's change follows (``direction[p]``: p) or opposes
        (``against[p]``: p), else None."""
        if self.mode not in DIRECTED:
            return None
        return self.description.split("[", 1)[1].removesuffix("]")

    def as_json(self) -> dict[str, Any]:
        """The law as plain data, in the laws.json layout."""
        return {
            "id": self.id,
            "property": self.property,
            "description": self.description,
            "epsilon": self.epsilon,
            "epsilon_prime": self.epsilon_prime,
            "context": [_atom_json(a, "feature") for a in self.context],
            "result": [_atom_json(a, "motor") for a in self.result],
            "command": dict(self.command),
            "train": {
                "precision": self.train.precision,
                "recall": self.train.recall,
                "f_measure": self.train.f_measure,
                "support": self.train.support,
            },
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> ControlLaw:
        """The law written by :meth:`as_json` (KeyError/ValueError on a malformed one)."""
        train = data["train"]
        return cls(
            id=str(data["id"]),
            property=str(data["property"]),
            description=str(data["description"]),
            epsilon=float(data["epsilon"]),
            epsilon_prime=None if data["epsilon_prime"] is None else float(data["epsilon_prime"]),
            context=tuple(_atom_from(a, "feature") for a in data["context"]),
            result=tuple(_atom_from(a, "motor") for a in data["result"]),
            command=tuple((str(k), float(v)) for k, v in data["command"].items()),
            train=TrainFigures(
                precision=float(train["precision"]),
                recall=float(train["recall"]),
                support=int(train["support"]),
            ),
        )


def _atom_json(atom: Atom, kind: str) -> dict[str, Any]:
    return {kind: atom.variable, "op": atom.op, "threshold": atom.threshold}


def _atom_from(data: dict[str, Any], kind: str) -> Atom:
    return Atom(variable=str(data[kind]), op=str(data["op"]), threshold=float(data["threshold"]))
