"""The laser's closed-form cast (sim.raycast) against geometry and against pybullet's ray test."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from playpen.config import Config
from sim import raycast
from sim.pybullet_quiet import pb
from sim.types import Pose2D
from sim.world import World


def _rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    quat = pb.getQuaternionFromEuler((roll, pitch, yaw))
    return np.asarray(pb.getMatrixFromQuaternion(quat)).reshape(3, 3)


def _area(polygon: np.ndarray) -> float:
    x, y = polygon[:, 0], polygon[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def test_an_upright_box_cuts_the_plane_in_its_footprint():
    half = np.array((0.18, 0.14, 0.225))
    section = raycast.box_section(np.array((1.0, 2.0, 0.225)), _rotation(0, 0, 0.5), half, 0.3)
    assert section is not None
    assert len(section) == 4
    assert _area(section) == pytest.approx(4 * 0.18 * 0.14)  # positive: counter-clockwise
    assert np.allclose(section.mean(axis=0), (1.0, 2.0))


def test_a_tilted_box_cuts_a_longer_polygon_and_a_low_one_none():
    half = np.array((0.18, 0.14, 0.225))
    pitch = math.radians(20)
    section = raycast.box_section(np.array((0.0, 0.0, 0.25)), _rotation(0, pitch, 0), half, 0.3)
    assert section is not None
    # cut across the box's sides: the footprint stretched along the tilt
    assert _area(section) == pytest.approx(4 * 0.18 * 0.14 / math.cos(pitch), rel=1e-9)
    lying = raycast.box_section(np.array((0.0, 0.0, 0.14)), _rotation(math.pi / 2, 0, 0), half, 0.3)
    assert lying is None


def test_rays_enter_polygons_and_circles_only_from_outside():
    square = np.array(((1.0, -0.5), (2.0, -0.5), (2.0, 0.5), (1.0, 0.5)))
    directions = np.array(((1.0, 0.0), (-1.0, 0.0), (0.0, 1.0)))
    outside = raycast.cast(np.zeros(2), directions, raycast.edges_of([square]), [], 0.01)
    assert outside[0] == pytest.approx(1.0)
    assert np.isinf(outside[1:]).all()
    inside = raycast.cast(np.array((1.5, 0.0)), directions, raycast.edges_of([square]), [], 0.01)
    assert np.isinf(inside).all()  # from inside a solid nothing is seen of it
    circle = [(np.array((0.0, 1.0)), 0.25)]
    hits = raycast.cast(np.zeros(2), directions, raycast.edges_of([]), circle, 0.01)
    assert hits[2] == pytest.approx(0.75)
    assert np.isinf(hits[:2]).all()


def _scenes(rng: np.random.Generator, count: int):
    for k in range(count):
        robot = Pose2D(*rng.uniform(-1.2, 1.2, 2), rng.uniform(-math.pi, math.pi))
        offset = rng.uniform(-1.0, 1.0, 2)
        if np.hypot(*offset) < 0.45:
            continue
        yaw = rng.uniform(-math.pi, math.pi)
        yield ("bin", "can")[k % 2], robot, Pose2D(robot.x + offset[0], robot.y + offset[1], yaw)


def test_the_exact_cast_agrees_with_pybullets_ray_test_but_at_edges():
    config = Config()
    laser = replace(config.laser, noise_std=0.0)
    worlds = {
        cast: World(
            config.world,
            config.robot,
            replace(laser, cast=cast),
            config.objects,
            np.random.default_rng(0),
        )
        for cast in ("exact", "pybullet")
    }
    differences = []
    try:
        for name, robot, pose in _scenes(np.random.default_rng(11), 60):
            scans = {}
            for cast, world in worlds.items():
                world.reset_robot(robot)
                world.place_object(name, pose)
                world.step(1)
                scans[cast] = world.scan()
            differences.append(np.abs(scans["exact"] - scans["pybullet"]))
    finally:
        for world in worlds.values():
            world.close()
    d = np.concatenate(differences)
    assert len(d) > 5000
    # pybullet rounds edges by its collision margin: only rays grazing an edge differ
    assert np.median(d) < 1e-9
    assert np.quantile(d, 0.99) < 1e-3
    assert np.mean(d < 0.01) > 0.998


def test_a_tilted_can_is_cast_by_pybullet_and_a_fallen_one_is_below_the_laser():
    config = Config()
    laser = replace(config.laser, noise_std=0.0)
    with (
        World(config.world, config.robot, laser, config.objects, np.random.default_rng(0)) as w,
        World(
            config.world,
            config.robot,
            replace(laser, cast="pybullet"),
            config.objects,
            np.random.default_rng(0),
        ) as reference,
    ):
        for world in (w, reference):
            world.reset_robot(Pose2D(0.0, 0.0, 0.0))
            world.place_object("can", Pose2D(0.6, 0.0, 0.0))
            body = world._objects["can"]
            quat = pb.getQuaternionFromEuler((0.0, math.radians(10), 0.0))
            pb.resetBasePositionAndOrientation(body, (0.6, 0.0, 0.25), quat, world.client)
        assert w._cast_exact(np.zeros(2), np.array(((1.0, 0.0),))) is None
        assert np.array_equal(w.scan(), reference.scan())
        w.knock_over("can")
        ahead = np.abs(w.angles) < math.radians(5)
        assert np.all(w.scan()[ahead] > 1.0)  # it lies below the laser: the wall is seen
