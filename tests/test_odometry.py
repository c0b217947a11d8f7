"""Wheel encoders and dead reckoning: ticks counted, and the pose they integrate to."""

from __future__ import annotations

import math

import numpy as np
import pytest

from agent.body import Body
from agent.odometry import Odometry
from playpen.config import Config
from sim.encoders import Encoders
from sim.specs import OdometrySpec, RobotSpec
from sim.types import Command, Pose2D
from spec.fields import BadField

ROBOT = RobotSpec()
TICKS = ROBOT.odometry.ticks_per_rev
PER_TICK = 2 * math.pi * ROBOT.wheel_radius / TICKS


def test_equal_ticks_drive_straight_along_the_heading():
    odometry = Odometry(ROBOT, Pose2D(1.0, 2.0, math.pi / 2))
    pose = odometry.update((1000, 1000))
    assert pose.x == pytest.approx(1.0)
    assert pose.y == pytest.approx(2.0 + 1000 * PER_TICK)
    assert pose.yaw == pytest.approx(math.pi / 2)


def test_opposite_ticks_turn_in_place_by_the_track():
    odometry = Odometry(ROBOT, Pose2D(0.0, 0.0, 0.0))
    pose = odometry.update((-500, 500))
    assert (pose.x, pose.y) == pytest.approx((0.0, 0.0))
    assert pose.yaw == pytest.approx(2 * 500 * PER_TICK / ROBOT.track)


def test_small_steps_along_an_arc_end_on_the_circle():
    # the right wheel on a circle of radius R + track/2, the left on R - track/2
    odometry, radius, angle = Odometry(ROBOT, Pose2D(0.0, 0.0, 0.0)), 0.5, math.pi / 2
    half = ROBOT.track / 2
    for k in range(1, 201):
        turned = angle * k / 200
        odometry.update(
            (round((radius - half) * turned / PER_TICK), round((radius + half) * turned / PER_TICK))
        )
    assert (odometry.pose.x, odometry.pose.y) == pytest.approx((radius, radius), abs=2e-3)
    assert odometry.pose.yaw == pytest.approx(angle, abs=1e-3)


def test_restarting_integrates_on_from_the_new_pose():
    odometry = Odometry(ROBOT, Pose2D(0.0, 0.0, 0.0))
    odometry.update((300, 300))
    odometry.restart(Pose2D(-1.0, 0.5, 0.0))
    assert odometry.update((0, 0)) == Pose2D(-1.0, 0.5, 0.0)


def test_exact_encoders_count_the_wheels_turn_to_the_tick(world):
    encoders = Encoders(world, OdometrySpec())
    world.command(Command(0.15, 0.0))
    world.step(240)
    left, right = world.wheel_angles()
    ticks = encoders.read()
    assert ticks == (
        math.floor(left / (2 * math.pi) * TICKS),
        math.floor(right / (2 * math.pi) * TICKS),
    )
    assert ticks[0] > 0
    world.reset_robot(Pose2D(0.0, 0.0, 0.0))
    encoders.restart()
    assert encoders.read() == (0, 0)


def test_encoder_errors_come_from_the_generator_given(world):
    spec = OdometrySpec(scale_error=0.05, slip=0.05)
    counts = []
    for seed in (1, 1, 2):
        world.reset_robot(Pose2D(0.0, 0.0, 0.0))
        encoders = Encoders(world, spec, np.random.default_rng(seed))
        exact = Encoders(world, OdometrySpec())
        world.command(Command(0.15, 0.0))
        for _ in range(20):
            world.step(24)
            noisy, true = encoders.read(), exact.read()
        counts.append(noisy)
        assert noisy != true
    assert counts[0] == counts[1] != counts[2]


def test_odometry_settings_are_checked():
    with pytest.raises(BadField, match="ticks_per_rev"):
        OdometrySpec(ticks_per_rev=0)
    with pytest.raises(BadField, match="slip"):
        OdometrySpec(slip=-0.1)


def test_the_body_dead_reckons_a_straight_drive_within_a_centimetre():
    spec = Config().body
    with Body(spec, np.random.default_rng(0)) as body:
        body.stage("can", Pose2D(1.2, 1.2, 0.0), Pose2D(-0.3, 0.1, 0.4))
        start = body.sense().percept
        assert start.odometry == pytest.approx(start.pose, abs=1e-9)  # where it was set
        for _ in range(30):
            body.act(Command(0.15, 0.0))
        percept = body.sense().percept
    travelled = math.hypot(percept.pose.x - start.pose.x, percept.pose.y - start.pose.y)
    assert travelled > 0.3
    assert percept.odometry.x == pytest.approx(percept.pose.x, abs=0.01)
    assert percept.odometry.y == pytest.approx(percept.pose.y, abs=0.01)
    assert percept.odometry.yaw == pytest.approx(percept.pose.yaw, abs=math.radians(1))
