"""One law's evaluation episode, judged as it runs, and the law's refinement.

:func:`law_episode` runs :func:`agent.evaluation.evaluation_episode` for law
``i`` of the run's candidates with the config's protocol (``evaluate.protocol``).
Under ``sequential`` the robot's loop asks, every :data:`CHECK_EVERY`
decisions once every object has had its turn, whether the evidence decides
(:func:`learner.evidence.judge` on the intervals of ``evaluate.rule``: at
least ``evaluate.min_runs`` runs and the interval of F clear of
``evaluate.min_f_measure``), and the episode ends
at the first yes, else at ``evaluate.max_minutes``. ``paper`` is one episode
of ``evaluate.minutes``, judged by its point estimates; its objects share it
equally.

Law ``i`` draws from the evaluation stream (:class:`agent.streams.Stream`),
``SeedSequence(seed, spawn_key=(2, i))``, its ``r``-th refinement from
``(2, i, r)``: laser noise, the experimenter, the executive, grounding.

:func:`refine` learns a discarded law again from the exploration and its own
evaluation episodes; :func:`is_new_law` and :func:`left_out_share` say whether
that gave another law.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from agent.body import Perception
from agent.evaluation import EvaluationSchedule, evaluation_episode
from agent.streams import EvaluateStreams
from grounding.occupancy import OccupancyGrid
from grounding.shapes import ShapeModel
from learner.deltas import Examples, examples, join_examples, select
from learner.effects import Effect
from learner.evidence import Counts, Judgement
from learner.laws import ControlLaw
from learner.mine import change_thresholds, relearn_law
from playpen.config import Config
from playpen.stages.judgement import measure
from playpen.stages.learn import learner_trace, perceived_features
from playpen.verdicts import LawEvaluation

__all__ = ["CHECK_EVERY", "is_new_law", "law_episode", "left_out_share", "refine"]

CHECK_EVERY = 5
"""Decisions between two looks at the evidence (3.5 simulated seconds at the default step)."""
_POSE_FEATURES = frozenset({"object-position", "object-heading", "object-heading-angle"})
"""The features read off the fitted shape model (the others need only the image)."""


def law_episode(
    config: Config,
    laws: Sequence[ControlLaw],
    index: int,
    grid: OccupancyGrid,
    models: Sequence[ShapeModel],
    available: Sequence[int] | None = None,
    attempt: int = 0,
) -> tuple[dict[str, np.ndarray], LawEvaluation]:
    """Run law ``laws[index]`` for one evaluation episode: its per-frame arrays and figures.

    The executive back-chains over the laws ``available`` (indices into
    ``laws``, default all; the target is always among them). The arrays are
    :func:`agent.evaluation.evaluation_episode`'s.
    """
    spec = config.evaluate
    target = laws[index]
    n = round(spec.episode_minutes * 60.0 * config.rate_hz)
    decide_every, _ = config.learn.frames(config.rate_hz)
    chosen = set(range(len(laws)) if available is None else available) | {index}
    usable = [law for i, law in enumerate(laws) if i in chosen]
    if not _reads_object_pose(usable):
        models = []  # nothing in play reads the object's pose: do not fit shape models
    names = config.experimenter.objects
    # the objects take turns; the paper's single episode gives each an equal share
    turn = round(spec.turn_seconds * config.rate_hz) if spec.sequential else n // len(names)
    turn = max(turn, 1)
    found: list[tuple[Counts, Effect, Judgement | None]] = []

    def decides(episode: dict[str, np.ndarray]) -> bool:
        found.append(_judge(config, target, episode, False, attempt))
        return found[-1][2] is not None

    schedule = EvaluationSchedule(
        frames=n,
        turn=turn,
        decide_every=decide_every,
        look=decides if spec.sequential else None,
        earliest=turn * len(names),  # no verdict before every object has had its turn
        look_every=CHECK_EVERY,
    )
    episode = evaluation_episode(
        config.body,
        Perception(grid, tuple(models), config.grounding),
        usable,
        target.id,
        config.explore.motor_commands,
        config.hold_frames,
        schedule,
        EvaluateStreams.of(config.seed, index, attempt),
        spec.chaining,
    )
    frames = len(episode["motor"])
    if found and found[-1][2] is not None:
        counts, effect, judgement = found[-1]
    else:
        counts, effect, judgement = _judge(config, target, episode, True, attempt)
    assert judgement is not None
    result = LawEvaluation.of(
        target.id, counts, judgement, frames, spec.protocol, effect, spec.rule
    )
    return episode, result


def _judge(
    config: Config, law: ControlLaw, episode: dict[str, np.ndarray], at_cap: bool, attempt: int
) -> tuple[Counts, Effect, Judgement | None]:
    """The law's counts and effect over ``episode`` and what they decide (None: go on).
    A refined law (``attempt`` > 0) is judged at the cap by its point estimates only
    if ``evaluate.refined_by_estimate``."""
    spec = config.evaluate
    min_runs = spec.min_runs if spec.sequential else 0
    counts, effect = measure(config, law, episode)
    by_estimate = attempt == 0 or spec.refined_by_estimate
    judgement = spec.rule.judge(
        counts, spec.min_f_measure, spec.min_applicability, min_runs, at_cap, by_estimate
    )
    return counts, effect, judgement


def _reads_object_pose(laws: Sequence[ControlLaw]) -> bool:
    """Whether any of ``laws`` reads the object's pose: as its property, as the
    reference of its direction, or in its context.

    An episode whose laws read none has no use for the pose features, the
    only ones that need the shape models (point-to-line ICP, most of
    grounding's time); without models the grounder still finds the object's
    image, and its ``mean-index`` and ``min-distance`` are the same.
    """
    for law in laws:
        read = {law.property, law.reference} | {atom.variable for atom in law.context}
        if read & _POSE_FEATURES:
            return True
    return False


def refine(
    config: Config,
    exploration: dict[str, np.ndarray],
    episodes: Sequence[dict[str, np.ndarray]],
    law: ControlLaw,
) -> ControlLaw | None:
    """``law`` learned again from the exploration and ``episodes`` (its own evaluation
    episodes), for the same change measured the same way (its eps and eps':
    :func:`learner.mine.relearn_law`), or None when that yields no law or no new law.

    The law learned again is new when :func:`is_new_law` says so (an atom added
    or dropped, a threshold moved by more than its feature's eps, another
    command), or when it would not have run on at least
    ``evaluate.refine_share`` of the runs ``law`` was judged on
    (:func:`left_out_share`): a bound moved by less than eps matters when the
    law's runs crowd at it, as they do where back-chaining brings the robot
    into the context (the turning laws stop as soon as the context holds).

    The exploration's steps start every frame, so ``step / stride`` of its
    examples make one step; an episode's examples are its decisions, each a
    whole step, and each is weighed as ``step / stride`` examples: without
    that, a hundred runs of the law would count as fourteen exploration steps.
    """
    step, stride = config.learn.frames(config.rate_hz)
    trace = learner_trace(config, exploration, perceived_features(exploration))
    parts = [(examples(trace, step, stride), 1)]
    runs = []
    for episode in episodes:
        seen = perceived_features(episode)
        if law.property not in seen:
            continue
        ex = examples(learner_trace(config, episode, seen), step, stride=1)
        decided = select(ex, episode["decided"][ex.start])
        parts.append((decided, step // stride))
        runs.append(select(decided, episode["ran"][decided.start]))
    found = relearn_law(join_examples(parts), law, step / stride, config.learn)
    if found is None:
        return None
    scale = {name: t.value for name, t in change_thresholds(trace, config.learn).items()}
    if is_new_law(law, found, scale):
        return found
    share = left_out_share(found, runs)
    return found if share >= config.evaluate.refine_share else None


def left_out_share(law: ControlLaw, runs: Sequence[Examples]) -> float:
    """The share of ``runs`` (the examples at which the law judged before ``law`` ran)
    outside ``law``'s context: where it would not have run (0 with no runs). A
    context variable not perceived at a run (absent, or NaN) leaves the run out,
    as it would keep the law from running."""
    total = sum(part.count for part in runs)
    if total == 0:
        return 0.0
    inside = 0
    for part in runs:
        held = np.ones(part.count, dtype=bool)
        for atom in law.context:
            values = part.features.get(atom.variable)
            held &= False if values is None else atom.holds(values[:, 0])
        inside += int(held.sum())
    return 1.0 - inside / total


def is_new_law(old: ControlLaw, new: ControlLaw, epsilon: Mapping[str, float]) -> bool:
    """Whether ``new`` is another law than ``old``, not the same one measured again.

    It is when it adds or drops an atom (a variable or a side), moves a
    context threshold by more than that feature's ``epsilon`` (its threshold
    of significant change: a smaller move is within what one step of the
    robot can change anyway), or sends another command.
    """
    if old.command != new.command:
        return True
    for mine, theirs in ((old.context, new.context), (old.result, new.result)):
        if sorted((a.variable, a.op) for a in mine) != sorted((a.variable, a.op) for a in theirs):
            return True
    for atom in old.context:
        match = next(a for a in new.context if (a.variable, a.op) == (atom.variable, atom.op))
        if abs(match.threshold - atom.threshold) > epsilon.get(atom.variable, 0.0):
            return True
    return False
