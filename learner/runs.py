"""Counting a law's runs: where it ran, and whether its change came (paper, step 6).

Given the learner's examples over an episode in which a law was run (the
learner's step from each frame, :func:`learner.deltas.examples`) and, per
frame, whether a command was decided there and whether the law's own
context held, :func:`count_runs` gives the law's
:class:`~learner.evidence.Counts` and its :class:`~learner.effects.Effect`
by the rules the learner uses for its examples (a step that crosses a hand
move or a change of command is no example; the change is the law's label
with the law's own eps and eps'), with one rule of its own: a run in which
the law's property stopped being perceived is *lost* and counts as a miss,
not as a step without a measurement. The robot ran the law and did not see
the change it was run for; dropping such runs would judge a law only where
it works. :func:`learner.evidence.judge` then judges the counts, and
:func:`learner.mine.relearn_law` refines a discarded law; what turns a run's
arrays into examples is the application's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learner.deltas import Examples
from learner.effects import Effect
from learner.evidence import Counts
from learner.labels import labelled
from learner.laws import ControlLaw

__all__ = ["Outcomes", "changes_in_context", "count_runs", "law_labels", "outcomes"]


def law_labels(law: ControlLaw, ex: Examples) -> np.ndarray:
    """Where the law's change (its label, with its own eps and eps') happened in ``ex``."""
    delta = ex.deltas[law.property]
    reference = law.reference
    if reference is None:
        return labelled(law.mode, delta, law.epsilon)
    if law.epsilon_prime is None:
        raise ValueError(f"law {law.id!r}: a direction law needs eps'")
    if reference not in ex.features:  # never perceived in this episode: never labelled
        return np.zeros(ex.count, dtype=bool)
    return labelled(law.mode, delta, law.epsilon, law.epsilon_prime, ex.features[reference])


@dataclass(frozen=True)
class Outcomes:
    """A law's evaluation, decision by decision, in time order: where its context held
    (``in_context``), where it was a run (its property perceived at the start: its
    change measured, or ``lost``), and where its change ``happened``."""

    in_context: np.ndarray
    runs: np.ndarray
    lost: np.ndarray
    happened: np.ndarray
    delta: np.ndarray

    @property
    def counts(self) -> Counts:
        return Counts(
            decisions=len(self.runs),
            in_context=int(self.in_context.sum()),
            runs=int(self.runs.sum()),
            lost=int((self.runs & self.lost).sum()),
            hits=int((self.runs & self.happened).sum()),
            changes=int(self.happened.sum()),
        )

    def effect(self, source: str) -> Effect:
        """The size of the property's change per step over the runs in which it happened
        (``source``'s :class:`~learner.effects.Effect`)."""
        return Effect.of(self.delta[self.runs & self.happened], source)


def outcomes(law: ControlLaw, ex: Examples, decided: np.ndarray, ran: np.ndarray) -> Outcomes:
    """The law's :class:`Outcomes` over the examples ``ex`` that start where a command was
    ``decided`` (per frame), its context holding where it ``ran``."""
    at = decided[ex.start]
    delta = ex.deltas[law.property][at]
    defined = np.isfinite(delta).all(axis=1)
    lost = ex.lost[law.property][at]
    happened = law_labels(law, ex)[at] & defined
    in_context = ran[ex.start][at]
    return Outcomes(in_context, in_context & (defined | lost), lost, happened, delta)


def count_runs(
    law: ControlLaw, ex: Examples, decided: np.ndarray, ran: np.ndarray, source: str
) -> tuple[Counts, Effect]:
    """The law's counts over the examples ``ex`` that start where a command was
    ``decided`` (per frame), its runs those where its context held (``ran``), and its
    effect (``source``'s): the size of its property's change per step over the runs in
    which the change happened."""
    found = outcomes(law, ex, decided, ran)
    return found.counts, found.effect(source)


def changes_in_context(law: ControlLaw, ex: Examples, source: str) -> Effect:
    """``law``'s effect over the steps of ``ex`` in which its context held, its command
    lay within its result and its change happened (``source``'s: an exploration's,
    where its evaluation ran it too few times)."""
    held = np.isfinite(ex.deltas[law.property]).all(axis=1) & law_labels(law, ex)
    for atom in law.context:
        held &= atom.holds(ex.features[atom.variable][:, 0])
    for atom in law.result:
        held &= atom.holds(ex.motors[atom.variable])
    return Effect.of(ex.deltas[law.property][held], source)
