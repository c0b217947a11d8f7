"""Changed experiments end to end: the laws, their evaluation and a push follow the change.

A reverse drive added to the motor set makes a new law possible (drive away
from the object: ``min-distance`` up); a short exploration finds it and its
evaluation episode runs it at least ``evaluate.min_runs`` times, though its
action leads out of the playpen. With a 0.3 m/s drive instead of 0.15,
nothing downstream may assume the default: the run is made by the pipeline,
as ``playpen run`` makes it (seed 300, a development seed of
``benchmarks/bench_changed.py`` whose push law is accepted with this motor
set: F 0.88; since the grounding fix of issue 15, seed 301's falls just short,
F 0.76), and one push is planned and carried out in it.
"""

from __future__ import annotations

import pytest

from agent.body import Body
from agent.push import Goal
from playpen.config import Config, apply_overrides
from playpen.pipeline import run_pipeline
from playpen.records import read_laws
from playpen.report.findings import PUSH as PUSH_LAW
from playpen.run_laws import accepted_laws
from playpen.rundir import RunDir
from playpen.stages.episode import law_episode
from playpen.stages.push import push_in_run
from sim.types import Command

MOVE_LAW = "robot-position:direction[robot-heading]"
FAST = [0.3, 0.0], [0.0, 0.3], [0.0, -0.3]
REVERSE_TOO = [0.15, 0.0], [0.0, 0.3], [0.0, -0.3], [-0.15, 0.0]


def test_a_new_motor_gives_a_new_law_that_its_evaluation_runs_enough(tmp_path):
    config = apply_overrides(
        Config(),
        [
            "seed=7",
            f"explore.motor_commands={[list(c) for c in REVERSE_TOO]}",
            "explore.episodes=2",
            "explore.minutes=2",
        ],
    )
    out = tmp_path / "run"
    run_pipeline(out, config, workers=2, stages=("explore", "learn"))
    run = RunDir(out)
    laws = read_laws(run)
    index = next((i for i, law in enumerate(laws) if law.id == "min-distance:up"), None)
    assert index is not None, f"no law drives away from the object among {[law.id for law in laws]}"
    assert dict(laws[index].command)["drive"] < 0  # the new motor: the reverse drive
    # and the robot's position moves against its heading when it reverses: a law of its
    # own, which the pose domain makes a move back (planner.roles)
    by_id = {law.id: law for law in laws}
    back = by_id.get("robot-position:against[robot-heading]")
    assert back is not None, f"no law moves the robot back among {sorted(by_id)}"
    assert dict(back.command)["drive"] < 0
    assert "robot-position:direction[robot-heading]" in by_id  # the forward drive still
    grid, models = run.read_perception()
    _, figures = law_episode(config, laws, index, grid, models)
    assert figures.counts.runs >= config.evaluate.min_runs
    assert figures.decided  # the evidence decided, before the episode's cap


@pytest.mark.slow
def test_a_push_with_laws_learned_at_another_speed_sends_their_commands(tmp_path, monkeypatch):
    config = apply_overrides(
        Config(), ["seed=300", f"explore.motor_commands={[list(c) for c in FAST]}"]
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
