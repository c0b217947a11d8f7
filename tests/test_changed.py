"""A changed experiment end to end: laws learned with a faster drive push with that drive.

The robot's drive is 0.3 m/s instead of 0.15; nothing downstream may assume the
default. The run is made by the pipeline, as ``playpen run`` makes it (seed
301, whose push law ``benchmarks/bench_changed.py`` saw accepted with this
motor set), and one push is planned and carried out in it.
"""

from __future__ import annotations

import pytest

from agent.body import Body
from agent.push import Goal
from planner.lattice import MOVE_LAW, PUSH_LAW
from playpen.config import Config, apply_overrides
from playpen.pipeline import run_pipeline
from playpen.records import accepted_laws
from playpen.rundir import RunDir
from playpen.stages.push import push_in_run
from sim.types import Command

FAST = [0.3, 0.0], [0.0, 0.3], [0.0, -0.3]


@pytest.mark.slow
def test_a_push_with_laws_learned_at_another_speed_sends_their_commands(tmp_path, monkeypatch):
    config = apply_overrides(
        Config(), ["seed=301", f"explore.motor_commands={[list(c) for c in FAST]}"]
    )
    out = tmp_path / "run"
    run_pipeline(out, config, workers=2, stages=("explore", "learn", "evaluate"))
    run = RunDir(out)
    laws = {law.id: law for law in accepted_laws(run)}
    assert PUSH_LAW in laws, "the push law was not accepted on this seed"
    assert dict(laws[MOVE_LAW].command)["drive"] == 0.3  # the self-model learned the new drive
    assert dict(laws[PUSH_LAW].command)["drive"] == 0.3
    sent: list[Command] = []
    act = Body.act

    def recording(body: Body, command: Command) -> None:
        sent.append(command)
        act(body, command)

    monkeypatch.setattr(Body, "act", recording)
    result = push_in_run(run, config, "can", Goal(0.25, 0.0), index=1, start=(-0.1, 0.1))
    learned = {tuple(dict(law.command)[m] for m in ("drive", "turn")) for law in laws.values()}
    allowed = learned | {tuple(c) for c in FAST} | {(0.0, 0.0)}  # and the settling stop
    assert {tuple(c) for c in sent} <= allowed
    assert (0.3, 0.0) in {tuple(c) for c in sent}
    assert all(c.drive != 0.15 for c in sent)  # nothing of the default drive is left
    assert result.steps, "the robot carried out no plan step"
