"""The run's JSON records: its laws, their evaluation, and its pushes, read and written.

Typed input and output only; what the laws in them are (accepted, refined,
why a run cannot push) is :mod:`playpen.run_laws`'s.

``laws.json`` holds ``{"schema": 1, "features": [...], "laws": [...]}``: what
each feature is (:class:`learner.features.Feature`: its dimension, owner and
kind) and the laws in the layout of :meth:`learner.laws.ControlLaw.as_json`;
``step.json`` the learner's step those laws were mined over
(:meth:`learner.step.StepChoice.as_json`, schema-stamped), which every later
stage takes through :func:`learned_config`, so a run decides, counts and
pushes over the step its laws were learned at, whatever the
config's ``learn`` keys say; ``evaluation.json`` the
:class:`~playpen.verdicts.LawEvaluation` of each law by id; a push record
(``push-<n>.json``, ``demo-<object>.json``) the figures of an
:class:`agent.push.PushResult`. Every reader checks every field it hands on,
so a damaged file or one of another schema raises
:class:`~playpen.errors.DamagedRunFile` naming the file, never a KeyError
later.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from agent.push import PushResult
from grounding.features import FEATURES, KINDS
from learner.features import Feature, features_from_json, features_json
from learner.laws import ControlLaw
from learner.step import StepChoice
from playpen.averaging import NOT_AVERAGED, Averaging
from playpen.config import Config, replace
from playpen.errors import BadInput, DamagedRunFile
from playpen.rundir import RunDir
from playpen.verdicts import EVALUATION_SCHEMA, LawEvaluation, from_json
from spec.fields import BadField, NonNegativeFloat, NonNegativeInt, build_known, check_fields

__all__ = [
    "LAWS_SCHEMA",
    "PUSH_SCHEMA",
    "STEP_SCHEMA",
    "grounded_features",
    "learned_config",
    "push_record",
    "read_averaging",
    "read_evaluation",
    "read_features",
    "read_laws",
    "read_push",
    "read_step",
    "write_evaluation",
    "write_laws",
    "write_push",
    "write_step",
]

LAWS_SCHEMA = 1
PUSH_SCHEMA = 1
"""The schema of push records (``push-<n>.json``, ``demo-<object>.json``)."""
STEP_SCHEMA = 1
"""The schema of ``step.json``."""


def grounded_features() -> dict[str, Feature]:
    """The grounding's features (:data:`grounding.features.KINDS`) as the learner's
    :class:`~learner.features.Feature` table: each one's dimension, owner and kind."""
    return {name: Feature(name, dim, *KINDS[name]) for name, dim in FEATURES.items()}


def write_laws(
    run: RunDir, laws: Sequence[ControlLaw], features: Mapping[str, Feature] | None = None
) -> None:
    """Write ``laws.json``: the laws, and the table of what each feature is (default
    :func:`grounded_features`), from which the planning bridge reads their roles."""
    table = features_json(grounded_features() if features is None else features)
    data = {"schema": LAWS_SCHEMA, "features": table, "laws": [law.as_json() for law in laws]}
    run.write_text(RunDir.LAWS, json.dumps(data, indent=2) + "\n")


def read_laws(run: RunDir) -> list[ControlLaw]:
    """The laws of ``laws.json``; a damaged file or another schema raises DamagedRunFile."""
    data = run.read_json(RunDir.LAWS, "laws", LAWS_SCHEMA)
    try:
        return [ControlLaw.from_json(item) for item in data["laws"]]
    except (KeyError, TypeError, ValueError) as err:
        raise DamagedRunFile(f"{run.file(RunDir.LAWS)}: a law is malformed ({err!r})") from err


def read_features(run: RunDir) -> dict[str, Feature]:
    """What each feature of ``laws.json`` is (its ``features`` table); a file written
    before laws carried the table gives the grounding's (:func:`grounded_features`),
    which grounded it."""
    data = run.read_json(RunDir.LAWS, "laws", LAWS_SCHEMA)
    if "features" not in data:
        return grounded_features()
    try:
        return features_from_json(data["features"])
    except (KeyError, TypeError, ValueError) as err:
        raise DamagedRunFile(
            f"{run.file(RunDir.LAWS)}: its features table is malformed ({err!r})"
        ) from err


def write_step(run: RunDir, choice: StepChoice, averaging: Averaging) -> None:
    """Write ``step.json``: the learner's step and the evidence it was chosen from, and
    how the object's readings were averaged (``"average"``)."""
    data = {"schema": STEP_SCHEMA, **choice.as_json(), "average": averaging.as_json()}
    text = json.dumps(data, indent=2)
    run.write_text(RunDir.STEP, text + "\n")


def read_step(run: RunDir) -> StepChoice:
    """The step of ``step.json``; a missing file is BadInput (learn first), a damaged
    one or another schema DamagedRunFile."""
    if not run.has(RunDir.STEP):
        raise BadInput(
            f"{run.path}: expected {RunDir.STEP}, the step the laws were learned at; "
            f"run `playpen learn {run.path}` first"
        )
    data = run.read_json(RunDir.STEP, "learner step", STEP_SCHEMA)
    try:
        return StepChoice.from_json(data)
    except BadField as err:
        raise DamagedRunFile(f"{run.file(RunDir.STEP)}: the step is malformed: {err}") from err


def read_averaging(run: RunDir) -> Averaging:
    """How ``step.json`` says the object's readings were averaged: a file written before
    averaging (no ``"average"``) stands for none (:data:`playpen.averaging.NOT_AVERAGED`);
    missing or damaged as :func:`read_step`."""
    read_step(run)
    data = run.read_json(RunDir.STEP, "learner step", STEP_SCHEMA)
    if "average" not in data:
        return NOT_AVERAGED
    try:
        return Averaging.from_json(data["average"])
    except BadField as err:
        raise DamagedRunFile(f"{run.file(RunDir.STEP)}: average.{err}") from err


def learned_config(run: RunDir, config: Config | None = None) -> Config:
    """``config`` (default the run's) with the learner's step and the averaging of the
    object's readings fixed at what the run recorded (``step.json``): what evaluation,
    pushes and the report must use, so they decide and measure as the laws were
    learned."""
    config = run.read_config() if config is None else config
    learn = config.learn.at(read_step(run).seconds).averaged_over(read_averaging(run).frames)
    return replace(config, learn=learn)


def write_evaluation(run: RunDir, results: Sequence[LawEvaluation]) -> None:
    """Write ``evaluation.json``: each law's figures by its id, in the order given."""
    data = {
        "schema": EVALUATION_SCHEMA,
        "laws": {result.law: result.as_json() for result in results},
    }
    run.write_text(RunDir.EVALUATION, json.dumps(data, indent=2) + "\n")


def read_evaluation(run: RunDir) -> dict[str, LawEvaluation]:
    """The figures of ``evaluation.json`` by law id; damaged or another schema: an error."""
    data = run.read_json(RunDir.EVALUATION, "evaluation", EVALUATION_SCHEMA)
    laws = data.get("laws")
    if not isinstance(laws, dict):
        path = run.file(RunDir.EVALUATION)
        raise DamagedRunFile(f"{path}: expected its laws by id, got {laws!r}")
    found = {}
    for law, figures in laws.items():
        try:
            found[law] = from_json(law, figures)
        except BadField as err:
            raise DamagedRunFile(f"{run.file(RunDir.EVALUATION)}: {law}: {err}") from err
        except (KeyError, TypeError, AttributeError, ValueError) as err:
            raise DamagedRunFile(
                f"{run.file(RunDir.EVALUATION)}: an evaluation is malformed ({err!r})"
            ) from err
    return found


def push_record(result: PushResult) -> dict[str, Any]:
    """A push's record as plain data (without the film), schema-stamped."""
    data = {"schema": PUSH_SCHEMA, **asdict(result)}
    del data["frames"]
    data["steps"] = [asdict(s) for s in result.steps]
    return data


def write_push(run: RunDir, name: str, result: PushResult) -> Path:
    """Write a push record as ``name``; its path."""
    return run.write_text(name, json.dumps(push_record(result), indent=2) + "\n")


def read_push(run: RunDir, name: str) -> dict[str, Any]:
    """A push record of ``run`` (``push-<n>.json``, ``demo-<object>.json``) as plain data;
    a damaged one, or one of another schema, raises DamagedRunFile naming it and the
    field (:class:`PushRecordHead`, :class:`PushStepHead`: the fields its readers use)."""
    data = run.read_json(name, "push record", PUSH_SCHEMA)
    try:
        build_known(PushRecordHead, data)
        steps = data.get("steps")
        if not isinstance(steps, list):
            raise BadField("steps", f"expected a list, got {steps!r}")
        for n, step in enumerate(steps):
            build_known(PushStepHead, step, f"steps[{n}].")
    except BadField as err:
        raise DamagedRunFile(f"{run.file(name)}: a malformed push record: {err}") from err
    return data


@dataclass(frozen=True)
class PushRecordHead:
    """The fields of a push record that its readers (the report, the summary) use, in
    the config's vocabulary (:mod:`spec.fields`), beside its ``steps`` (a list of
    :class:`PushStepHead`); the record holds more."""

    object: str
    goal: tuple[float, ...]
    plan: tuple[str, ...]
    success: bool
    final_error: NonNegativeFloat
    sim_seconds: NonNegativeFloat
    replans: NonNegativeInt

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class PushStepHead:
    """The fields of a push record's step that its readers use."""

    action: str
    law: str | None = None

    def __post_init__(self) -> None:
        check_fields(self)
