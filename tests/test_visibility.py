"""A shape model's pose against what the laser saw around it (grounding.visibility)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from grounding.icp import Fit, transform
from grounding.library import recognise, seen_through
from grounding.shapes import ShapeModel
from grounding.specs import GroundingSpec
from grounding.visibility import Sight

ANGLES = np.radians(np.linspace(-90.0, 90.0, 181))
WALL = 2.0
MAX_RANGE = 4.0


def _rectangle(length: float, width: float, step: float) -> np.ndarray:
    xs = np.arange(-length / 2, length / 2 + step / 2, step)
    ys = np.arange(-width / 2, width / 2 + step / 2, step)
    return np.vstack(
        [
            np.c_[xs, np.full_like(xs, -width / 2)],
            np.c_[xs, np.full_like(xs, width / 2)],
            np.c_[np.full_like(ys, -length / 2), ys],
            np.c_[np.full_like(ys, length / 2), ys],
        ]
    )


def _scan(outline: np.ndarray, robot: np.ndarray) -> np.ndarray:
    """Each ray's range to the nearest outline point within half a ray's width, else the wall."""
    d = outline - robot[:2]
    bearing = np.remainder(np.arctan2(d[:, 1], d[:, 0]) - robot[2] + np.pi, 2 * np.pi) - np.pi
    distance = np.hypot(d[:, 0], d[:, 1])
    half = (ANGLES[1] - ANGLES[0]) / 2
    ranges = np.full(len(ANGLES), WALL)
    for k, angle in enumerate(ANGLES):
        on = np.abs(bearing - angle) <= half
        if on.any():
            ranges[k] = distance[on].min()
    return ranges


def test_the_rays_that_pass_where_points_stand_are_counted():
    sight = Sight(np.zeros(3), np.full(len(ANGLES), WALL), ANGLES, MAX_RANGE)
    face = np.c_[np.full(41, 0.5), np.linspace(-0.1, 0.1, 41)]  # 0.2 m across at 0.5 m
    through = sight.seen_through(face, 0.08)
    assert through == pytest.approx(2 * math.degrees(math.atan(0.1 / 0.5)), abs=1.5)
    seen = Sight(np.zeros(3), _scan(face, np.zeros(3)), ANGLES, MAX_RANGE)
    assert seen.seen_through(face, 0.08) == 0
    beyond = face + np.array([MAX_RANGE, 0.0])  # past the laser's reach: not judged
    assert sight.seen_through(beyond, 0.08) == 0
    blind = Sight(np.zeros(3), np.full(len(ANGLES), np.inf), ANGLES, MAX_RANGE)
    assert blind.seen_through(face, 0.08) == through  # no return: it passed everything


def test_a_short_face_is_not_read_along_the_long_one():
    spec = GroundingSpec()
    box = _rectangle(0.36, 0.28, 0.005)
    # a class model as exploration builds one: the two faces it saw, long (+y) and short (+x)
    corner = box[(box[:, 1] > 0.139) | (box[:, 0] > 0.179)]
    model = ShapeModel(corner, voxel=0.01, circle_tolerance=0.01)
    truth = (5.0, 0.2, -0.1)  # heading, centre
    outline = transform(_rectangle(0.36, 0.28, 0.001), truth)
    # the robot faces the short face (0.28 m) from 0.6 m, 0.2 rad off the long axis
    view = truth[0] + 0.2
    robot = np.array(
        [truth[1] + 0.6 * math.cos(view), truth[2] + 0.6 * math.sin(view), view + math.pi]
    )
    ranges = _scan(outline, robot)
    sight = Sight(robot, ranges, ANGLES, MAX_RANGE)
    on = ranges < WALL
    image = np.c_[
        robot[0] + ranges[on] * np.cos(ANGLES[on] + robot[2]),
        robot[1] + ranges[on] * np.sin(ANGLES[on] + robot[2]),
    ]
    right = Fit(theta=truth[0], tx=truth[1], ty=truth[2], score=0.0, inliers=1.0, rms=0.0)
    assert not seen_through(sight, model, right, spec)

    def centre_error(fit: Fit) -> float:
        return math.dist(transform(model.centre[None, :], fit.pose)[0], truth[1:])

    # registration alone lays the short face along the long one, 6 cm off
    blind = recognise(image, [model], spec, viewpoint=robot[:2])
    assert blind is not None
    assert centre_error(blind[1]) > 0.04
    assert seen_through(sight, model, blind[1], spec)
    found = recognise(image, [model], spec, viewpoint=robot[:2], sight=sight)
    assert found is not None
    assert centre_error(found[1]) < 0.015
    assert not seen_through(sight, model, found[1], spec)
