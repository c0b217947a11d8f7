"""A law's runs in its evaluation episode, counted from the episode's arrays.

:func:`measure` turns an episode's arrays into the learner's examples (the
learner's view of the arrays, :func:`playpen.stages.learn.learner_trace`, at
the run's step) and counts the law's runs over them by the learner's own
rules (:func:`learner.runs.outcomes`: a run in which the law's property
stopped being perceived is lost, and counts as a miss);
:func:`explored_effect` measures a law's effect over the exploration
instead, where its evaluation ran it too few times.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from grounding.features import FEATURES
from learner.deltas import examples
from learner.effects import SOURCES, Effect
from learner.evidence import Counts
from learner.laws import ControlLaw
from learner.runs import Outcomes, changes_in_context, outcomes
from playpen.config import Config
from playpen.stages.learn import learner_trace

EVALUATION, EXPLORATION = SOURCES

__all__ = ["explored_effect", "measure", "run_outcomes"]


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
    found = run_outcomes(config, law, episode)
    if found is None:  # no run could be measured: the decisions alone are counted
        n = len(episode["motor"])
        step, _ = config.learn.frames(config.rate_hz)
        decisions = int(episode["decided"][: max(n - step, 0)].sum())
        in_context = int((episode["decided"] & episode["ran"])[: max(n - step, 0)].sum())
        return Counts(decisions, in_context, 0, 0, 0, 0), Effect.of(np.empty(0), EVALUATION)
    return found.counts, found.effect(EVALUATION)


def run_outcomes(
    config: Config, law: ControlLaw, episode: Mapping[str, np.ndarray]
) -> Outcomes | None:
    """The law's outcomes decision by decision over ``episode``, which :func:`measure`
    counts (None: its property was never perceived there, or the episode is shorter
    than a step)."""
    step, _ = config.learn.frames(config.rate_hz)
    present = _perceived(law, episode)
    if law.property not in present or len(episode["motor"]) <= step:
        return None
    ex = examples(learner_trace(config, dict(episode), present), step, stride=1)
    return outcomes(law, ex, episode["decided"], episode["ran"])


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
    return changes_in_context(law, ex, EXPLORATION)
