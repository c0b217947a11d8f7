"""Counting a law's runs in its evaluation episode.

:func:`measure` turns an episode's arrays into :class:`learner.evidence.Counts`
(and the law's :class:`learner.effects.Effect`: how far its change went per step),
by the rules the learner uses for its examples (a step that crosses a hand
move or a change of command is no example; the change is the law's label
with the law's own eps and eps'), with one rule of its own: a run in which
the law's property stopped being perceived (the object slid out of view, its
image was cut to too few rays) is *lost* and counts as a miss, not as a step
without a measurement. The robot ran the law and did not see the change it
was run for; dropping such runs would judge a law only where it works.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from grounding.features import FEATURES
from learner.deltas import Examples, examples
from learner.effects import SOURCES, Effect
from learner.evidence import Counts
from learner.labels import labelled
from learner.laws import ControlLaw
from playpen.config import Config
from playpen.stages.learn import learner_trace

EVALUATION, EXPLORATION = SOURCES

__all__ = ["explored_effect", "law_labels", "measure"]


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


def _perceived(law: ControlLaw, arrays: Mapping[str, np.ndarray]) -> tuple[str, ...]:
    """``law``'s property and reference among the features ``arrays`` perceived at all
    (not NaN throughout), in the features' order."""
    names = (law.property, law.reference)
    return tuple(n for n in FEATURES if n in names and not np.isnan(arrays[n]).all())


def measure(
    config: Config, law: ControlLaw, episode: Mapping[str, np.ndarray]
) -> tuple[Counts, Effect]:
    """The law's counts over the decisions of ``episode`` (see the module docstring), and
    its effect: the size of its property's change per step over the runs in which the
    change happened (:class:`learner.effects.Effect`).

    ``episode`` holds each feature by name, ``motor``, ``hand_moved``,
    ``episode``, ``decided`` (a command was chosen at this frame) and ``ran``
    (the law's context held and its command was sent).
    """
    n = len(episode["motor"])
    step, _ = config.learn.frames(config.rate_hz)
    present = _perceived(law, episode)
    if law.property not in present or n <= step:
        decisions = int(episode["decided"][: max(n - step, 0)].sum())
        in_context = int((episode["decided"] & episode["ran"])[: max(n - step, 0)].sum())
        return Counts(decisions, in_context, 0, 0, 0, 0), Effect.of(np.empty(0), EVALUATION)
    ex = examples(learner_trace(config, dict(episode), present), step, stride=1)
    at = episode["decided"][ex.start]
    delta = ex.deltas[law.property][at]
    defined = np.isfinite(delta).all(axis=1)
    lost = ex.lost[law.property][at]
    happened = law_labels(law, ex)[at] & defined
    in_context = episode["ran"][ex.start][at]
    runs = in_context & (defined | lost)
    counts = Counts(
        decisions=int(at.sum()),
        in_context=int(in_context.sum()),
        runs=int(runs.sum()),
        lost=int((runs & lost).sum()),
        hits=int((runs & happened).sum()),
        changes=int(happened.sum()),
    )
    return counts, Effect.of(delta[runs & happened], EVALUATION)


def explored_effect(
    config: Config, law: ControlLaw, exploration: Mapping[str, np.ndarray]
) -> Effect:
    """``law``'s effect over the exploration's steps (the learner's examples, one starting
    every frame) in which its context held, its command lay within its result and its
    change happened: the fallback where its evaluation ran it too few times."""
    present = _perceived(law, exploration)
    if law.property not in present:
        return Effect.of(np.empty(0), EXPLORATION)
    context = {atom.variable for atom in law.context} - set(present)
    present = (*present, *(n for n in FEATURES if n in context))
    step, _ = config.learn.frames(config.rate_hz)
    ex = examples(learner_trace(config, dict(exploration), present), step, stride=1)
    held = np.isfinite(ex.deltas[law.property]).all(axis=1) & law_labels(law, ex)
    for atom in law.context:
        held &= atom.holds(ex.features[atom.variable][:, 0])
    for atom in law.result:
        held &= atom.holds(ex.motors[atom.variable])
    return Effect.of(ex.deltas[law.property][held], EXPLORATION)
