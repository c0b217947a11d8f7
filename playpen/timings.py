"""How long each stage of ``playpen run`` took: ``RUN/timings.json``.

``{"schema": 1, "stages": {stage: seconds}}`` in the order the stages ran.
A stage that was up to date keeps the time it took when it last ran, so the
file always describes the run folder as it is, not only the last command.
"""

from __future__ import annotations

import json
from collections.abc import Mapping

from playpen.errors import DamagedRunFile
from playpen.rundir import RunDir

__all__ = ["TIMINGS_SCHEMA", "read_timings", "record_timings"]

TIMINGS = RunDir.TIMINGS
TIMINGS_SCHEMA = 1


def read_timings(run: RunDir) -> dict[str, float]:
    """The stage times of ``run`` (empty when it has none); a damaged file raises."""
    if not run.has(TIMINGS):
        return {}
    stages = run.read_json(TIMINGS, "timings", TIMINGS_SCHEMA).get("stages")
    if not isinstance(stages, dict) or not all(isinstance(v, int | float) for v in stages.values()):
        raise DamagedRunFile(f"{run.file(TIMINGS)}: expected stage names and seconds")
    return {str(k): float(v) for k, v in stages.items()}


def record_timings(run: RunDir, times: Mapping[str, float]) -> dict[str, float]:
    """Merge ``times`` into ``run``'s timings (new figures replace old) and write them."""
    stages = read_timings(run)
    stages.update({name: round(float(seconds), 3) for name, seconds in times.items()})
    text = json.dumps({"schema": TIMINGS_SCHEMA, "stages": stages}, indent=2)
    run.write_text(TIMINGS, text + "\n")
    return stages
