"""Mining a run's laws: the grounded trace becomes a learner trace, then laws.

The application's wiring of ``learner``: features are the trace's arrays
named as the design names them, motors are ``drive`` and ``turn``, frames the
experimenter moved the object into are skipped, episodes are sessions, and
``robot-heading-angle`` changes wrap. A feature the run never perceived (the
heading of a symmetric object, say, when only the can was placed) is left out
and named in :attr:`Learned.absent`, since the learner refuses a feature that
is NaN in every frame; a trace whose arrays do not hold together is a damaged
run file. The object's position is read as :mod:`playpen.averaging` says
(frame by frame unless its measured noise asks for a few frames' mean, by
``learn.average``), the same way for mining and for every later count of a
law's changes. The learner's step is chosen first (:func:`learner.step.choose_step`,
by ``learn.step``) and the laws mined over it; the laws are written to
``laws.json``, the step and its evidence (and the averaging) to ``step.json``
(:mod:`playpen.records`), for every later stage to use.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from agent.specs import MOTORS
from grounding.features import ANGULAR, FEATURES
from grounding.tracking import moved_spans
from learner.errors import LearnerError
from learner.laws import ControlLaw
from learner.mine import mine_laws
from learner.step import StepChoice, choose_step
from learner.trace import FeatureTrace
from playpen.averaging import AVERAGED, Averaging, averaged, choose_averaging
from playpen.config import Config
from playpen.errors import BadInput, DamagedRunFile
from playpen.records import write_laws, write_step
from playpen.rundir import RunDir

__all__ = ["Learned", "disturbed", "learn_run", "learner_trace", "perceived_features"]


@dataclass(frozen=True)
class Learned:
    """A run's mined laws, the step they were mined over, and the features left out
    because they never had a value."""

    laws: tuple[ControlLaw, ...]
    absent: tuple[str, ...]
    step: StepChoice
    averaging: Averaging


def perceived_features(trace: dict[str, np.ndarray]) -> tuple[str, ...]:
    """The features of ``trace`` but those NaN in every one of its frames, or missing (a trace
    grounded before ``object-heading-angle`` was a feature), in the design's order."""
    never = {
        name
        for name in FEATURES
        if name not in trace or (trace[name].size and np.isnan(trace[name]).all())
    }
    return tuple(name for name in FEATURES if name not in never)


def disturbed(config: Config, trace: dict[str, np.ndarray]) -> np.ndarray:
    """The frames of ``trace`` the experimenter's hand disturbed, by ``learn.interventions``:
    as the robot saw it (each ``perceived_move`` and the frames since the object was
    last seen, :func:`grounding.tracking.moved_spans`) or as the experimenter told
    (``hand_moved``).

    A trace grounded before the robot saw moves has no ``perceived_move``: a
    :class:`KeyError` naming the key and the way out.
    """
    if config.learn.interventions == "told":
        return np.asarray(trace["hand_moved"], dtype=bool)
    for key in ("perceived_move", "object_track"):
        if key not in trace:
            raise KeyError(
                f'{key} (learn.interventions = "seen" needs the moves the robot saw; '
                'ground the run again, or set learn.interventions = "told")'
            )
    return moved_spans(trace["perceived_move"], trace["object_track"] >= 0, trace["episode"])


def learner_trace(
    config: Config, trace: dict[str, np.ndarray], features: tuple[str, ...] | None = None
) -> FeatureTrace:
    """The learner's view of a grounded trace (of ``features``, default all).

    ``trace`` needs each feature by name, ``motor``, ``episode`` and the frames
    to skip (:func:`disturbed`): an exploration's trace or an evaluation
    episode's arrays.
    """
    names = tuple(FEATURES) if features is None else features
    skip = disturbed(config, trace)
    if any(name in names for name in AVERAGED):
        trace = averaged(trace, skip, choose_averaging(config, trace, skip).frames)
    return FeatureTrace(
        features={name: trace[name] for name in names},
        motors={name: trace["motor"][:, i] for i, name in enumerate(MOTORS)},
        rate_hz=config.rate_hz,
        skip=skip,
        session=trace["episode"],
        angular=ANGULAR & set(names),
    )


def learn_run(run: RunDir) -> Learned:
    """Choose the learner's step, mine the run's candidate laws over it; write
    ``step.json`` and ``laws.json``."""
    config = run.read_config()
    arrays = run.read_trace()
    present = perceived_features(arrays)
    absent = tuple(name for name in FEATURES if name not in present)
    try:
        averaging = choose_averaging(config, arrays, disturbed(config, arrays))
        config = replace(config, learn=config.learn.averaged_over(averaging.frames))
        trace = learner_trace(config, arrays, present)
    except KeyError as err:
        raise BadInput(f"{run.file(run.TRACE)}: no {err.args[0]}") from None
    except LearnerError as err:
        raise DamagedRunFile(f"{run.file(run.TRACE)}: {err}") from err
    try:
        step = choose_step(trace, config.learn)
        laws = mine_laws(trace, config.learn.at(step.seconds))
    except LearnerError as err:
        raise BadInput(f"{run.file(run.TRACE)}: cannot learn from it as configured: {err}") from err
    write_step(run, step, averaging)
    write_laws(run, laws)
    return Learned(laws=tuple(laws), absent=absent, step=step, averaging=averaging)
