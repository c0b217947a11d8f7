"""Mining a run's laws: the grounded trace becomes a learner trace, then laws.

The application's wiring of ``learner``: features are the trace's arrays
named as the design names them, motors are ``drive`` and ``turn``, frames the
experimenter moved the object into are skipped, episodes are sessions, and
``robot-heading-angle`` changes wrap. A feature the run never perceived (the
heading of a symmetric object, say, when only the can was placed) is left out
and named in :attr:`Learned.absent`, since the learner refuses a feature that
is NaN in every frame; a trace whose arrays do not hold together is a damaged
run file. ``laws.json`` holds
``{"schema": 1, "laws": [...]}`` in the layout of ``ControlLaw.as_json``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np

from grounding.features import ANGULAR, FEATURES
from learner.errors import LearnerError
from learner.laws import ControlLaw
from learner.mine import mine_laws
from learner.trace import FeatureTrace
from playpen.config import Config
from playpen.errors import BadInput, DamagedRunFile
from playpen.rundir import RunDir

__all__ = [
    "LAWS",
    "LAWS_SCHEMA",
    "Learned",
    "learn_run",
    "learner_trace",
    "perceived_features",
    "read_laws",
]

LAWS_SCHEMA = 1
LAWS = "laws.json"


@dataclass(frozen=True)
class Learned:
    """A run's mined laws, and the features left out because they never had a value."""

    laws: tuple[ControlLaw, ...]
    absent: tuple[str, ...]


def perceived_features(trace: dict[str, np.ndarray]) -> tuple[str, ...]:
    """The features of ``trace`` but those NaN in every one of its frames, in the design's order."""
    never = {name for name in FEATURES if trace[name].size and np.isnan(trace[name]).all()}
    return tuple(name for name in FEATURES if name not in never)


def learner_trace(
    config: Config, trace: dict[str, np.ndarray], features: tuple[str, ...] | None = None
) -> FeatureTrace:
    """The learner's view of a grounded trace (of ``features``, default all).

    ``trace`` needs each feature by name, ``motor``, ``hand_moved`` and
    ``episode``: an exploration's trace or an evaluation episode's arrays.
    """
    names = tuple(FEATURES) if features is None else features
    return FeatureTrace(
        features={name: trace[name] for name in names},
        motors={"drive": trace["motor"][:, 0], "turn": trace["motor"][:, 1]},
        rate_hz=config.rate_hz,
        skip=trace["hand_moved"],
        session=trace["episode"],
        angular=ANGULAR & set(names),
    )


def learn_run(run: RunDir) -> Learned:
    """Mine the run's candidate laws and write ``laws.json``."""
    config = run.read_config()
    arrays = run.read_trace()
    present = perceived_features(arrays)
    absent = tuple(name for name in FEATURES if name not in present)
    try:
        trace = learner_trace(config, arrays, present)
    except LearnerError as err:
        raise DamagedRunFile(f"{run.file(run.TRACE)}: {err}") from err
    try:
        laws = mine_laws(trace, config.learn)
    except LearnerError as err:
        raise BadInput(f"{run.file(run.TRACE)}: cannot learn from it as configured: {err}") from err
    text = json.dumps({"schema": LAWS_SCHEMA, "laws": [law.as_json() for law in laws]}, indent=2)
    run.write_text(LAWS, text + "\n")
    return Learned(laws=tuple(laws), absent=absent)


def read_laws(run: RunDir) -> list[ControlLaw]:
    """The laws of ``laws.json``; a damaged file or another schema raises DamagedRunFile."""
    data = run.read_json(LAWS, "laws", LAWS_SCHEMA)
    try:
        return [ControlLaw.from_json(item) for item in data["laws"]]
    except (KeyError, TypeError, ValueError) as err:
        raise DamagedRunFile(f"{run.file(LAWS)}: a law is malformed ({err!r})") from err
