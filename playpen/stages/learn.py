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

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import TypeVar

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

T = TypeVar("T")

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
    """The learner's view of a grounded trace (of ``features``, default all), its
    object readings averaged as ``config.learn`` says (:mod:`playpen.averaging`).

    ``trace`` needs each feature by name, ``motor``, ``episode`` and the frames
    to skip (:func:`disturbed`), and ``object_track`` to average over more than
    one frame: an exploration's trace or an evaluation episode's arrays. With
    ``learn.average = "data"`` the frames are chosen from ``trace`` itself (at
    most the fixed step's); what reads a run's laws passes
    :func:`playpen.records.learned_config`, which fixes them as the run was learned.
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
    """Choose the learner's step, then how the object's readings are averaged (at most
    a step's frames), and mine the run's candidate laws; write ``step.json`` and
    ``laws.json``.

    The step is chosen on the readings as grounded, frame by frame: its evidence
    (each feature's noise over one frame, the share of changes the motors make)
    assumes readings whose noise is independent from frame to frame, which a
    mean over frames is not."""
    config = run.read_config()
    arrays = run.read_trace()
    present = perceived_features(arrays)
    absent = tuple(name for name in FEATURES if name not in present)
    raw = replace(config, learn=config.learn.averaged_over(1))
    trace = _reading(run, lambda: learner_trace(raw, arrays, present))
    step = _learning(run, lambda: choose_step(trace, config.learn))
    skip = disturbed(config, arrays)
    averaging = _reading(run, lambda: choose_averaging(config, arrays, skip, step.frames))
    if averaging.frames > 1:
        config = replace(config, learn=config.learn.averaged_over(averaging.frames))
        trace = _reading(run, lambda: learner_trace(config, arrays, present))
    laws = _learning(run, lambda: mine_laws(trace, config.learn.at(step.seconds)))
    write_step(run, step, averaging)
    write_laws(run, laws)
    return Learned(laws=tuple(laws), absent=absent, step=step, averaging=averaging)


def _reading(run: RunDir, make: Callable[[], T]) -> T:
    """``make()``, with a trace's faults said as the run's: a missing array is bad input,
    arrays that do not hold together a damaged run file."""
    try:
        return make()
    except KeyError as err:
        raise BadInput(f"{run.file(run.TRACE)}: no {err.args[0]}") from None
    except LearnerError as err:
        raise DamagedRunFile(f"{run.file(run.TRACE)}: {err}") from err


def _learning(run: RunDir, make: Callable[[], T]) -> T:
    """``make()``, a learner's refusal said as the config's: the trace holds together,
    but the learner cannot work on it as configured."""
    try:
        return make()
    except LearnerError as err:
        raise BadInput(f"{run.file(run.TRACE)}: cannot learn from it as configured: {err}") from err
