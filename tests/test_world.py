"""Physical sanity of the simulated playpen, against its own ground truth."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim.experimenter import Experimenter
from sim.specs import ExperimenterSpec, LaserSpec, ObjectsSpec, RobotSpec, WorldSpec
from sim.types import Command, Pose2D
from sim.world import World
from spec.fields import BadField


def _run(world: World, command: Command, seconds: float) -> None:
    world.command(command)
    world.step(round(seconds * world.world_spec.physics_hz))


def test_driving_015_for_2s_moves_about_03m(world):
    world.reset_robot(Pose2D(-0.3, 0.1, 0.5))
    _run(world, Command(0.15, 0.0), 2.0)
    pose = world.robot_pose()
    moved = math.hypot(pose.x + 0.3, pose.y - 0.1)
    assert moved == pytest.approx(0.3, abs=0.02)
    assert pose.yaw == pytest.approx(0.5, abs=0.02)
    assert math.atan2(pose.y - 0.1, pose.x + 0.3) == pytest.approx(0.5, abs=0.02)


@pytest.mark.parametrize("turn", [0.3, -0.3])
def test_turning_03_for_2s_turns_about_06rad(world, turn):
    world.reset_robot(Pose2D(0.0, 0.0, 0.0))
    _run(world, Command(0.0, turn), 2.0)
    pose = world.robot_pose()
    assert pose.yaw == pytest.approx(2 * turn, abs=0.03)
    assert math.hypot(pose.x, pose.y) < 0.02  # turns in place


def test_robot_moves_only_through_its_wheels():
    slick = RobotSpec(wheel_friction=0.0)
    with World(WorldSpec(), slick, LaserSpec(), ObjectsSpec(), np.random.default_rng(0)) as w:
        w.reset_robot(Pose2D(0.0, 0.0, 0.0))
        _run(w, Command(0.15, 0.0), 2.0)
        assert math.hypot(*w.robot_pose()[:2]) < 0.01


def test_commands_beyond_the_robot_limits_are_refused(world):
    with pytest.raises(BadField, match="command"):
        world.command(Command(2.0, 0.0))


@pytest.mark.parametrize("name", ["bin", "can"])
def test_the_robot_can_push_each_object(world, name):
    world.reset_robot(Pose2D(-0.4, 0.0, 0.0))
    world.place_object(name, Pose2D(0.0, 0.0, 0.0))
    _run(world, Command(0.15, 0.0), 5.0)
    pose = world.object_pose(name)
    assert pose.x > 0.3  # pushed ahead, well past where the robot first touched it
    assert abs(pose.y) < 0.1
    assert world.object_upright(name)


def test_the_laser_sees_the_walls_at_the_right_range(world):
    world.reset_robot(Pose2D(0.0, 0.0, 0.0))
    world.step(1)
    ranges = world.scan()
    half = world.world_spec.room_size / 2
    angles = world.angles
    # the front wall is at x = half: range half / cos(angle) while it is the nearest wall
    front = np.abs(angles) < math.radians(40)
    expected = half / np.cos(angles[front])
    noise = world.laser_spec.noise_std
    assert np.all(np.abs(ranges[front] - expected) < 5 * noise)
    assert np.mean(ranges[front] - expected) == pytest.approx(0.0, abs=noise)
    # sideways rays meet the side walls at y = +-half
    side = np.abs(angles) > math.radians(60)
    assert np.all(np.abs(ranges[side] - half / np.abs(np.sin(angles[side]))) < 5 * noise)


def test_laser_rays_are_spread_over_the_front_half(world):
    angles = np.degrees(world.angles)
    assert len(angles) == 180
    assert np.allclose(np.diff(angles), 1.0)
    assert angles[0] == pytest.approx(-89.5)
    assert angles[-1] == pytest.approx(89.5)


def test_rays_never_hit_the_robot_itself():
    # a laser below the robot's top would see the body if rays started at its centre
    with World(
        WorldSpec(),
        RobotSpec(),
        LaserSpec(noise_std=0.0, max_range=0.5),
        ObjectsSpec(),
        np.random.default_rng(0),
    ) as w:
        w.reset_robot(Pose2D(0.0, 0.0, 1.0))
        assert np.all(w.scan() == 0.5)


def test_no_return_reads_max_range_exactly(world):
    laser = LaserSpec(max_range=1.0)
    with World(WorldSpec(), RobotSpec(), laser, ObjectsSpec(), np.random.default_rng(0)) as w:
        w.reset_robot(Pose2D(0.0, 0.0, 0.0))
        assert np.all(w.scan() == 1.0)


def test_the_laser_sees_an_object_at_its_range(world):
    world.reset_robot(Pose2D(0.0, 0.0, 0.0))
    world.place_object("can", Pose2D(0.6, 0.0, 0.0))
    world.step(1)
    ranges = world.scan()
    centre = np.argmin(np.abs(world.angles))
    assert ranges[centre] == pytest.approx(0.6 - 0.14, abs=0.04)


def test_a_pushed_out_object_comes_back_into_the_playpen(world):
    hand = Experimenter(world, ExperimenterSpec(objects=("bin",)), np.random.default_rng(1))
    world.reset_robot(Pose2D(0.0, 0.0, 0.0))
    world.step(1)
    assert hand.start("bin")
    world.place_object("bin", Pose2D(0.45, 0.0, 0.0))  # just ahead of the robot, by the edge
    world.command(Command(0.15, 0.0))
    moved_at = None
    for frame in range(60):
        world.step(12)
        if hand.tend():
            moved_at = frame
            break
    assert moved_at is not None
    pose = world.object_pose("bin")
    assert math.hypot(pose.x, pose.y) <= world.world_spec.playpen_radius
    robot = world.robot_pose()
    assert math.hypot(pose.x - robot.x, pose.y - robot.y) > 0.2 + 0.22
    assert hand.object_id == 0


def test_the_experimenter_waits_when_no_place_is_free(world):
    spec = ExperimenterSpec(objects=("bin",), place_tries=5, clearance=5.0)
    hand = Experimenter(world, spec, np.random.default_rng(1))
    world.reset_robot(Pose2D(0.0, 0.0, 0.0))
    assert not hand.start("bin")
    assert hand.object_id == -1
    assert not hand.tend()


def test_render_top_gives_an_image(world):
    image = world.render_top(64, 48)
    assert image.shape == (48, 64, 3)
    assert image.dtype == np.uint8
    assert image.std() > 0
