"""Mining a run's laws: the grounded trace becomes a learner trace, then laws.

The application's wiring of ``learner``: features are the trace's arrays
named as the design names them, motors are ``drive`` and ``turn``, frames the
experimenter moved the object into are skipped, episodes are sessions, and
``robot-heading-angle`` changes wrap. ``laws.json`` holds
``{"schema": 1, "laws": [...]}`` in the layout of ``ControlLaw.as_json``.
"""

from __future__ import annotations

import json

import numpy as np

from grounding.features import ANGULAR, FEATURES
from learner.laws import ControlLaw
from learner.mine import mine_laws
from learner.trace import FeatureTrace
from playpen.config import Config
from playpen.errors import DamagedRunFile
from playpen.rundir import RunDir

__all__ = ["LAWS_SCHEMA", "learn_run", "learner_trace", "read_laws"]

LAWS_SCHEMA = 1
LAWS = "laws.json"


def learner_trace(config: Config, trace: dict[str, np.ndarray]) -> FeatureTrace:
    """The learner's view of a grounded exploration trace."""
    return FeatureTrace(
        features={name: trace[name] for name in FEATURES},
        motors={"drive": trace["motor"][:, 0], "turn": trace["motor"][:, 1]},
        rate_hz=config.rate_hz,
        skip=trace["hand_moved"],
        session=trace["episode"],
        angular=ANGULAR,
    )


def learn_run(run: RunDir) -> list[ControlLaw]:
    """Mine the run's candidate laws and write ``laws.json``."""
    config = run.read_config()
    laws = mine_laws(learner_trace(config, run.read_trace()), config.learn)
    text = json.dumps({"schema": LAWS_SCHEMA, "laws": [law.as_json() for law in laws]}, indent=2)
    run.write_text(LAWS, text + "\n")
    return laws


def read_laws(run: RunDir) -> list[ControlLaw]:
    """The laws of ``laws.json``; a damaged file or another schema raises DamagedRunFile."""
    path = run.file(LAWS)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise DamagedRunFile(f"{path}: cannot be read as playpen laws ({err})") from err
    if not isinstance(data, dict) or data.get("schema") != LAWS_SCHEMA:
        schema = data.get("schema") if isinstance(data, dict) else None
        raise DamagedRunFile(f"{path}: expected laws schema {LAWS_SCHEMA}, got {schema}")
    try:
        return [ControlLaw.from_json(item) for item in data["laws"]]
    except (KeyError, TypeError, ValueError) as err:
        raise DamagedRunFile(f"{path}: a law is malformed ({err!r})") from err
