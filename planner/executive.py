"""The executive: from the features of one moment to a motor command, by back-chaining.

To run a target law (paper, "Evaluation"): when every atom of its context
holds, send its command (the transfer function's output). Otherwise take the
first atom that fails, in the order the learner chose them, and call the law
that reduces the difference: an atom ``p <= theta`` is met by the law that
moves ``p`` ``down``, ``p >= theta`` by the one that moves it ``up``. That law
is run the same way, recursively. The chain ends in a random command from the
motor set when no law meets the atom, when the feature has no value (the
object is out of sight: no law says which way to move it), or when the law
that would be called is already in the chain (a cycle).

Two ways past the paper's random command, each one switch of
:class:`Chaining` (both off: the paper's executive):

- ``last_stretch``: a law called to meet an atom on feature ``p`` is run
  even where ``p`` has gone past its own bound in the direction it was
  called to move it (:func:`_beyond`); its atoms on other features, and its
  bound on the far side, still hold it. The learner bounds a law's context on
  its own property where one step no longer makes a *significant* change:
  the approach law holds only from ``min-distance`` about 0.25-0.30 m, since
  from nearer one step ends in contact (0.20 m) before it has closed a whole
  eps. Called to close that last stretch, its change is smaller than
  significant but it is the change asked for; the paper's executive sends a
  random command there, so whether the robot reaches contact depends on the
  motor set's odds.
- ``memory``: a feature out of sight now is read, below the target, as it was
  last seen (``seen``, kept by the caller): the object that slid out of view
  on the left is turned back to, rather than searched for at random. A law
  called to move an unseen feature is run without its own bounds on it,
  which cannot be checked blind; the target's own context is read only from
  what is seen, so the target is never said to run on a memory.

The executive sees only laws, feature values and a random generator: it knows
nothing of pybullet or of how the features were computed.

>>> from learner.conjunction import Atom, Figures
>>> from learner.laws import ControlLaw
>>> def law(prop, desc, context, drive, turn):
...     return ControlLaw(f"{prop}:{desc}", prop, desc, 0.1, None, context, (),
...                       (("drive", drive), ("turn", turn)), Figures(1.0, 1.0, 1))
>>> push = law("x", "up", (Atom("d", "<=", 0.2),), 0.15, 0.0)
>>> approach = law("d", "down", (), 0.15, 0.0)
>>> executive = Executive([push, approach], [(0.15, 0.0), (0.0, 0.3)], ("drive", "turn"),
...                       np.random.default_rng(0))
>>> executive.decide("x:up", {"d": 0.5}).chain
('x:up', 'd:down')
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from learner.conjunction import Atom
from learner.laws import ControlLaw
from planner.errors import UnknownLaw

__all__ = ["PAPER", "Chaining", "Decision", "Executive", "feature_value", "fixing_description"]


@dataclass(frozen=True)
class Chaining:
    """How the executive back-chains where the paper's falls back on a random command
    (module docstring); both off is the paper's executive."""

    last_stretch: bool = False
    memory: bool = False


PAPER = Chaining()
"""The paper's executive: an unmet chain ends in a random command."""


@dataclass(frozen=True)
class Decision:
    """A command, the law that sent it (None: a random one), and the chain that led there.

    ``chain`` starts with the target law; each next law was called to meet
    an unmet atom of the one before. ``unmet`` is the atom the last law of
    the chain could not meet (None when its context held).
    """

    command: tuple[float, ...]
    law: str | None
    chain: tuple[str, ...]
    unmet: Atom | None = None


def fixing_description(atom: Atom) -> str:
    """The change that meets an unmet ``atom``: ``down`` for ``<=``, ``up`` for ``>=``."""
    return "down" if atom.op == "<=" else "up"


def feature_value(features: Mapping[str, object], name: str) -> float:
    """A scalar feature's value from a frame's features (NaN when missing or a vector)."""
    value = features.get(name)
    if value is None:
        return math.nan
    if isinstance(value, (tuple, list, np.ndarray)):
        return float(value[0]) if len(value) == 1 else math.nan
    return float(value)  # type: ignore[arg-type]


class Executive:
    """Back-chains over ``laws``; commands are tuples in the order of ``motors``."""

    def __init__(
        self,
        laws: Sequence[ControlLaw],
        motor_set: Sequence[Sequence[float]],
        motors: Sequence[str],
        rng: np.random.Generator,
        chaining: Chaining = PAPER,
    ) -> None:
        if not motor_set:
            raise ValueError("motor_set: expected at least one command, got none")
        self.motors = tuple(motors)
        self.motor_set = tuple(tuple(float(v) for v in c) for c in motor_set)
        for command in self.motor_set:
            if len(command) != len(self.motors):
                raise ValueError(
                    f"motor_set: expected commands of {len(self.motors)} values, got {command}"
                )
        self.laws = {law.id: law for law in laws}
        self._fixers: dict[tuple[str, str], ControlLaw] = {}
        for law in laws:  # the first law of a change wins, in the order given
            self._fixers.setdefault((law.property, law.description), law)
        self._rng = rng
        self.chaining = chaining

    def fixer(self, atom: Atom) -> ControlLaw | None:
        """The law that meets ``atom`` when it fails, if there is one."""
        return self._fixers.get((atom.variable, fixing_description(atom)))

    def command_of(self, law: ControlLaw) -> tuple[float, ...]:
        """The law's command in motor order (0 for a motor the law does not name)."""
        command = dict(law.command)
        return tuple(float(command.get(name, 0.0)) for name in self.motors)

    def random_command(self) -> tuple[float, ...]:
        """A command drawn from the motor set."""
        return self.motor_set[int(self._rng.integers(len(self.motor_set)))]

    def decide(
        self,
        target: str,
        features: Mapping[str, object],
        seen: Mapping[str, float] | None = None,
    ) -> Decision:
        """What to send now to run law ``target`` (``UnknownLaw`` if there is no such law);
        ``seen``: each scalar feature's last seen value (read only with ``memory``)."""
        if target not in self.laws:
            raise UnknownLaw(f"law {target!r}: not among the executive's {len(self.laws)} laws")
        memory = seen if self.chaining.memory and seen else {}
        law = self.laws[target]
        chain: list[str] = []
        fixing: Atom | None = None  # the atom the present law was called to meet
        while True:
            chain.append(law.id)
            unmet = self._unmet(law, features, memory if len(chain) > 1 else {}, fixing)
            if unmet is None:
                return Decision(self.command_of(law), law.id, tuple(chain))
            value = feature_value(features, unmet.variable)
            if not math.isfinite(value):
                value = memory.get(unmet.variable, math.nan)
            called = self.fixer(unmet) if math.isfinite(value) else None
            if called is None or called.id in chain:
                return Decision(self.random_command(), None, tuple(chain), unmet)
            law, fixing = called, unmet

    def _unmet(
        self,
        law: ControlLaw,
        features: Mapping[str, object],
        memory: Mapping[str, float],
        fixing: Atom | None,
    ) -> Atom | None:
        """The first atom of ``law``'s context that fails, read from ``features`` and,
        for what is out of sight, ``memory`` (module docstring)."""
        moving = fixing.variable if fixing is not None else None
        for atom in law.context:
            if self.chaining.last_stretch and _beyond(atom, fixing):
                continue  # gone past its own bound the way it was called: the last stretch
            value = feature_value(features, atom.variable)
            if not math.isfinite(value) and atom.variable in memory:
                if atom.variable == moving:
                    continue  # called to bring it back: its bounds cannot be checked blind
                value = memory[atom.variable]
            if atom.holds(np.array(value)):
                continue
            return atom
        return None


def _beyond(atom: Atom, fixing: Atom | None) -> bool:
    """Whether ``atom`` of a law called to meet ``fixing`` is the law's own bound on the
    same feature on the side it was called to move it past: the law moves ``p`` down to
    meet ``p <= theta`` and its own context says ``p >= theta'``. Below ``theta'`` the
    law's change is smaller than a significant one, but it is still the change asked
    for (the last stretch). Its bound on the other side (``p <= theta''``: a turning law
    at the edge of the view) is not passed."""
    if fixing is None or atom.variable != fixing.variable:
        return False
    return atom.op == (">=" if fixing.op == "<=" else "<=")
