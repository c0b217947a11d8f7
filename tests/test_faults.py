"""Faults the world injects (sim/faults.py), as the body and the env see them."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from agent.body import Body
from agent.env import PlaypenEnv
from playpen.config import Config, ConfigError, apply_overrides
from sim.faults import Faults
from sim.specs import FAULT_KINDS, FaultSpec
from sim.types import Command, Pose2D

NO_FAULTS = FaultSpec()
DRIVE = Command(0.15, 0.0)


def _body(faults: FaultSpec = NO_FAULTS, seed: int = 2, rng=None) -> Body:
    spec = dataclasses.replace(Config().body, faults=faults)
    rng = np.random.default_rng(seed) if rng is None else rng
    return Body(spec, np.random.default_rng(0), faults_rng=rng)


def _drive(body: Body, frames: int, command: Command = DRIVE) -> list:
    sensed = []
    for _ in range(frames):
        body.act(command)
        sensed.append(body.sense())
    return sensed


def test_no_fault_is_on_by_default_and_none_draws():
    assert not FaultSpec().any
    rng = np.random.default_rng(5)
    before = rng.bit_generator.state
    with _body(rng=rng) as body:
        body.stage("can", Pose2D(0.3, 0.0, 0.0), Pose2D(-0.3, 0.0, 0.0))
        _drive(body, 30)
        assert body.faults.events == []
    assert rng.bit_generator.state == before


def test_a_fault_that_can_strike_needs_a_generator(world):
    spec = FaultSpec(slip_per_minute=1.0)
    with pytest.raises(ValueError, match="expected a generator"):
        Faults(world, spec, Config().experimenter, 10.0, None)


def test_bad_fault_keys_name_the_key():
    with pytest.raises(ConfigError, match=r"faults\.dropout_share"):
        apply_overrides(Config(), ["faults.dropout_share=1.5"])
    with pytest.raises(ConfigError, match=r"faults\.slip_per_minute"):
        apply_overrides(Config(), ["faults.slip_per_minute=-1"])


@pytest.mark.parametrize(("share", "rays"), [(0.25, 45), (1.0, 180)])
def test_a_dropout_blanks_a_block_of_rays_for_its_time(share, rays):
    with _body(FaultSpec(dropout_share=share, dropout_seconds=0.5)) as body:
        body.stage("can", Pose2D(0.3, 0.0, 0.0), Pose2D(-0.3, 0.0, 0.0))
        assert not (body.sense().percept.ranges >= 4.0).any()  # a closed room answers every ray
        body.inject("dropout")
        during = [int((s.percept.ranges >= 4.0).sum()) for s in _drive(body, 8, Command(0, 0))]
    assert during[:4] == [rays] * 4
    assert during[-1] == 0  # over after half a second


def test_a_slipping_wheel_turns_the_robot_off_a_straight_drive():
    def heading_change(slip: bool) -> float:
        with _body() as body:
            body.stage("can", Pose2D(0.5, 0.5, 0.0), Pose2D(-0.3, 0.0, 0.0))
            if slip:
                body.inject("slip")
            _drive(body, 15)
            return abs(body.world.robot_pose().yaw)

    assert heading_change(False) < 0.01
    assert heading_change(True) > 0.1


def test_a_wedged_robot_goes_nowhere_until_let_go():
    with _body(FaultSpec(wedge_seconds=1.0)) as body:
        body.stage("can", Pose2D(0.5, 0.5, 0.0), Pose2D(-0.3, 0.0, 0.0))
        body.inject("wedge")
        _drive(body, 9)
        held = body.world.robot_pose()
        assert math.hypot(held.x + 0.3, held.y) < 0.01
        ticks = body.encoders.read()
        assert min(ticks) > 100  # its wheels turned all the same
        _drive(body, 10)
        assert body.world.robot_pose().x > held.x + 0.1


def test_a_knocked_object_lies_down_and_a_moved_one_is_elsewhere_with_the_flag_set():
    with _body() as body:
        body.stage("bin", Pose2D(0.3, 0.0, 0.0), Pose2D(-0.3, 0.0, 0.0))
        body.inject("knock")
        _drive(body, 10, Command(0, 0))
        assert not body.world.object_upright("bin")
        body.stage("can", Pose2D(0.3, 0.0, 0.0), Pose2D(-0.3, 0.0, 0.0))
        body.inject("move")
        after = body.sense()
        assert after.truth.hand_moved
        moved = body.world.object_pose("can")
        assert math.hypot(moved.x - 0.3, moved.y) > 0.05
        assert [e.kind for e in body.faults.events] == ["knock", "move"]


def test_faults_strike_at_their_rate_once_each_when_capped_and_the_same_for_a_seed():
    spec = FaultSpec(
        dropout_per_minute=30.0,
        slip_per_minute=30.0,
        wedge_per_minute=30.0,
        move_per_minute=30.0,
        max_strikes=1,
    )

    def events(seed: int) -> list:
        with _body(spec, seed) as body:
            body.stage("can", Pose2D(0.3, 0.0, 0.0), Pose2D(-0.3, 0.0, 0.0))
            _drive(body, 300, Command(0.0, 0.3))
            return [(e.seconds, e.kind) for e in body.faults.events]

    first = events(3)
    assert sorted(kind for _, kind in first) == ["dropout", "move", "slip", "wedge"]
    assert all(seconds < 25 for seconds, _ in first)  # 2 s apart on average
    assert events(3) == first
    assert events(4) != first


def test_the_env_injects_faults_and_reports_them():
    env = PlaypenEnv(faults=FaultSpec(dropout_share=1.0), max_seconds=5.0)
    try:
        env.reset(seed=0)
        env.inject("dropout")
        observation, _, _, _, info = env.step(np.zeros(2, dtype=np.float32))
        assert (observation["ranges"] >= env.unwrapped._specs[2].max_range).all()
        assert [kind for _, kind, _ in info["faults"]] == ["dropout"]
        with pytest.raises(ValueError, match="expected one of dropout"):
            env.inject("meteor")
    finally:
        env.close()


def _faulty_push(default_evaluated, faults: FaultSpec):
    from agent.push import Goal
    from playpen.records import push_record
    from playpen.stages.push import push_in_run

    run, config, *_ = default_evaluated
    config = dataclasses.replace(config, faults=faults)
    result = push_in_run(run, config, "can", Goal(0.25, 0.2), index=11, start=(-0.2, -0.1))
    return result, push_record(result)


def test_the_robot_sees_a_hand_move_the_object_and_a_push_records_it(default_evaluated):
    from agent.body import Perception

    run, config, *_ = default_evaluated
    grid, models = run.read_perception()
    perception = Perception(grid, tuple(models), config.grounding)
    with Body(
        config.body,
        np.random.default_rng(0),
        perception=perception,
        grounding_rng=np.random.default_rng(1),
        faults_rng=np.random.default_rng(2),
    ) as body:
        body.stage("can", Pose2D(0.3, 0.0, 0.0), Pose2D(-0.3, 0.0, 0.0))
        before = _drive(body, 20, Command(0, 0))
        assert not any(s.percept.object_moved for s in before)
        body.inject("move")
        # turn until the robot has seen the can where the hand put it
        after = _drive(body, 220, Command(0.0, 0.3))
        assert any(s.percept.object_moved for s in after)
    result, record = _faulty_push(default_evaluated, FaultSpec(move_per_minute=6.0, max_strikes=1))
    assert [e.kind for e in result.faults] == ["move"]
    assert record["faults"][0]["kind"] == "move"


def test_a_push_whose_object_is_knocked_over_ends_lost_not_out_of_time(default_evaluated):
    result, _ = _faulty_push(default_evaluated, FaultSpec(knock_per_minute=6.0, max_strikes=1))
    (event,) = result.faults
    assert event.kind == "knock"
    assert result.ending in {"lost", "unseen"}
    assert result.sim_seconds < event.seconds + 40  # it gives up soon, not at 240 s
    assert "neither recognised" in result.message or "not seen" in result.message


def test_a_push_whose_object_is_seen_and_never_recognised_ends_lost(default_evaluated, monkeypatch):
    # with no shape model the can is seen (tracked) but never recognised: looking around
    # for it must end when the robot gives it up (after one whole turn at its turning
    # rate), not spin on without a frame
    import math

    from agent.push import Goal
    from playpen.stages.push import push_in_run

    run, config, *_ = default_evaluated
    grid, _ = run.read_perception()
    monkeypatch.setattr(run, "read_perception", lambda: (grid, []))
    result = push_in_run(run, config, "can", Goal(0.25, 0.2), index=11, start=(-0.2, -0.1))
    assert result.ending == "lost"
    turn = max(abs(t) for _, t in config.explore.motor_commands)
    assert result.sim_seconds < 2 * math.pi / turn + config.plan.lost_seconds
    assert "neither recognised" in result.message


def test_a_short_run_with_every_fault_striking_often_runs_through(tmp_path):
    from playpen.pipeline import run_pipeline
    from playpen.records import read_evaluation, read_laws
    from playpen.rundir import RunDir

    often = [f"faults.{kind}_per_minute=20.0" for kind in ("dropout", "slip", "wedge", "knock")]
    config = apply_overrides(
        Config(),
        [
            "explore.episodes=2",
            "explore.minutes=1.0",
            "evaluate.max_minutes=0.5",
            "evaluate.turn_seconds=15.0",
            *often,
            "faults.move_per_minute=20.0",
        ],
    )
    out = tmp_path / "run"
    run_pipeline(out, config, workers=2, stages=("explore", "learn", "evaluate", "export"))
    run = RunDir(out)
    trace = run.read_trace()
    assert trace["hand_moved"].sum() > 2  # the knocks and moves, put right by the experimenter
    struck = trace["fault_struck"]
    assert set(np.unique(struck[struck > 0])) <= set(range(1, len(FAULT_KINDS) + 1))
    knocks = np.flatnonzero(struck[:-1] == 1 + FAULT_KINDS.index("knock"))
    assert len(knocks)
    assert trace["hand_moved"][knocks + 1].all()  # the experimenter sets it upright at once
    assert np.isfinite(trace["robot-position"]).all()
    laws = read_laws(run)
    assert laws  # the robot's turning laws, at least, come through the faults
    assert set(read_evaluation(run)) == {law.id for law in laws}
