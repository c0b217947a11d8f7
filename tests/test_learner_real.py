"""Mining the default exploration: the paper's laws must come out of the data."""

from __future__ import annotations

import pytest

from learner.mine import mine_laws
from playpen.stages.learn import learner_trace


@pytest.fixture(scope="module")
def laws(default_run):
    config, trace, _ = default_run
    return {law.id: law for law in mine_laws(learner_trace(config, trace), config.learn)}


def _result(law, motor):
    return [a for a in law.result if a.variable == motor]


def test_mean_index_goes_up_by_turning_right_and_down_by_turning_left(laws):
    up, down = laws["mean-index:up"], laws["mean-index:down"]
    (turn_up,) = _result(up, "turn")
    (turn_down,) = _result(down, "turn")
    assert turn_up.op == "<="
    assert turn_up.threshold < 0
    assert dict(up.command)["turn"] < 0
    assert turn_down.op == ">="
    assert turn_down.threshold > 0
    assert dict(down.command)["turn"] > 0
    # both only where the object is not already at that edge of the view
    assert any(a.variable == "mean-index" and a.op == "<=" for a in up.context)
    assert any(a.variable == "mean-index" and a.op == ">=" for a in down.context)


def test_min_distance_goes_down_by_driving_towards_the_object(laws):
    law = laws["min-distance:down"]
    (drive,) = _result(law, "drive")
    assert drive.op == ">="
    assert drive.threshold > 0
    assert dict(law.command)["drive"] > 0
    # only when the object is ahead: the image's mean bearing bounded on both sides
    bounds = {a.op: a.threshold for a in law.context if a.variable == "mean-index"}
    assert bounds["<="] > 0 > bounds[">="]


def test_the_object_moves_along_the_heading_when_pushed(laws, default_run):
    config = default_run[0]
    law = laws["object-position:direction[robot-heading]"]
    (drive,) = _result(law, "drive")
    assert drive.op == ">="
    assert drive.threshold > 0
    assert dict(law.command) == {"drive": 0.15, "turn": 0.0}
    # only near contact: where one learner step's drive reaches the object (the laser's
    # centre is the robot's, a radius from its rim) and carries it on by the law's eps
    (near,) = [a for a in law.context if a.variable == "min-distance"]
    travel = dict(law.command)["drive"] * config.learn.step_seconds
    assert near.op == "<="
    assert near.threshold < config.robot.radius + travel - law.epsilon
    assert law.train.precision > 0.7


def test_the_self_model_comes_out_of_the_same_babbling(laws):
    assert dict(laws["robot-heading-angle:up"].command)["turn"] > 0
    assert dict(laws["robot-heading-angle:down"].command)["turn"] < 0
    assert dict(laws["robot-position:direction[robot-heading]"].command)["drive"] > 0
    assert laws["robot-position:direction[robot-heading]"].train.f_measure > 0.9


def test_another_motor_set_gives_laws_in_its_own_commands(tmp_path):
    # nothing of the default motor set is written into the learner: change it, and the
    # self-model's thresholds and commands follow the new set
    from playpen.config import Config, apply_overrides
    from playpen.pipeline import run_pipeline
    from playpen.records import read_laws
    from playpen.rundir import RunDir

    config = apply_overrides(
        Config(),
        [
            "explore.episodes=2",
            "explore.minutes=1.5",
            "explore.motor_commands=[[0.25, 0.0], [0.0, 0.5], [0.0, -0.5]]",
            "learn.step=fixed",  # the 0.7 s step, so eps compares with the default set's
        ],
    )
    run_pipeline(tmp_path / "run", config, workers=2, stages=("explore", "learn"))
    laws = {law.id: law for law in read_laws(RunDir(tmp_path / "run"))}
    turn_up = laws["robot-heading-angle:up"]
    assert dict(turn_up.command) == {"drive": 0.0, "turn": 0.5}
    (atom,) = turn_up.result
    assert atom.variable == "turn"
    assert 0.0 < atom.threshold < 0.5
    assert dict(laws["robot-heading-angle:down"].command)["turn"] == -0.5
    drive = laws["robot-position:direction[robot-heading]"]
    assert dict(drive.command) == {"drive": 0.25, "turn": 0.0}
    # a 0.7 s step now turns 0.35 rad (0.21 with the default set, where eps is 0.10):
    # the threshold of significant change moves with it
    assert 0.12 < turn_up.epsilon < 0.35
