"""A shape model's pose against what the laser saw around it (grounding.visibility)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from grounding.icp import Fit, register, transform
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


def _face_on(truth: tuple[float, float, float], distance: float) -> np.ndarray:
    """The robot's pose ``distance`` (m) off the bin's long face (+y), facing its centre."""
    heading, x, y = truth
    normal = heading + math.pi / 2
    return np.array(
        [x + distance * math.cos(normal), y + distance * math.sin(normal), normal + math.pi]
    )


def _image(ranges: np.ndarray, robot: np.ndarray) -> np.ndarray:
    on = ranges < WALL
    return np.c_[
        robot[0] + ranges[on] * np.cos(ANGLES[on] + robot[2]),
        robot[1] + ranges[on] * np.sin(ANGLES[on] + robot[2]),
    ]


def test_a_model_a_little_long_at_both_ends_is_not_seen_through():
    # a class model built from noisy views stands out about a centimetre beyond each end
    # of the bin's face: face-on at 0.4 m the laser passes it on 2 rays at each end,
    # which is no stretch of surface the laser saw through; slid 3 cm along the face,
    # the model overhangs one end on a stretch of 4 rays and more, and is
    spec = GroundingSpec()
    model = ShapeModel(_rectangle(0.384, 0.304, 0.005), voxel=0.01, circle_tolerance=0.01)
    truth = (0.3, 1.0, 0.5)
    robot = _face_on(truth, 0.4 + 0.14)
    outline = transform(_rectangle(0.36, 0.28, 0.001), truth)
    sight = Sight(robot, _scan(outline, robot), ANGLES, MAX_RANGE)
    right = Fit(theta=truth[0], tx=truth[1], ty=truth[2], score=0.0, inliers=1.0, rms=0.0)
    stretches = sight.stretches(transform(model.points, right.pose), spec.see_through)
    assert len(stretches) == 2
    assert all(len(s) < spec.see_through_rays for s in stretches)
    assert sum(len(s) for s in stretches) >= spec.see_through_rays  # together they would count
    assert not seen_through(sight, model, right, spec)
    along = (math.cos(truth[0]), math.sin(truth[0]))
    slid = Fit(
        theta=truth[0],
        tx=truth[1] + 0.03 * along[0],
        ty=truth[2] + 0.03 * along[1],
        score=0.0,
        inliers=1.0,
        rms=0.0,
    )
    assert seen_through(sight, model, slid, spec)


def test_a_box_model_followed_a_quarter_turn_off_is_found_right_again():
    # a bin model whose short face was laid on the image of the long face: followed from
    # frame to frame it would keep that pose, the centre 4 cm too far; sought afresh
    # every reseed_frames frames, it takes the right pose, which fits clearly better
    from grounding.following import ModelFollower
    from grounding.segment import ObjectImage

    spec = GroundingSpec()
    box = _rectangle(0.372, 0.292, 0.005)  # a class model, a little large
    model = ShapeModel(box[(box[:, 1] > 0.145) | (box[:, 0] > 0.185)], 0.01, 0.01)
    truth = (0.3, 1.0, 0.5)
    robot = _face_on(truth, 0.3 + 0.14)
    ranges = _scan(transform(_rectangle(0.36, 0.28, 0.001), truth), robot)
    on = np.flatnonzero(ranges < WALL)
    image = ObjectImage(
        first=int(on[0]),
        last=int(on[-1]),
        ranges=ranges[on],
        points=_image(ranges, robot),
        scan=ranges,
        whole=True,
    )
    follower = ModelFollower([model], spec, ANGLES, MAX_RANGE)

    def centre_error() -> float:
        pose = follower._poses[0]
        assert pose is not None
        return math.dist(transform(model.centre[None, :], pose)[0], truth[1:])

    follower.fit(image, robot, new_track=True, cut=False)
    # the short face laid on the long one: the model turned a quarter about the face's
    # middle, its centre pushed back by the difference of the half lengths
    normal = (math.cos(truth[0] + math.pi / 2), math.sin(truth[0] + math.pi / 2))
    back = 0.186 - 0.146
    wrong = register(
        image.points,
        model.points,
        model.normals,
        (truth[0] + math.pi / 2, truth[1] - back * normal[0], truth[2] - back * normal[1]),
        spec.track_iterations,
        spec.max_pair,
    )
    assert wrong.inliers >= spec.match_inliers  # it fits the image, so it would be followed
    follower._poses[0] = wrong.pose
    follower._since_seed[0] = 0
    assert centre_error() > 0.03
    errors = []
    for _ in range(spec.reseed_frames + 1):
        follower.fit(image, robot, new_track=False, cut=False)
        errors.append(centre_error())
    assert errors[0] > 0.03  # followed, it stays wrong until it is sought afresh
    assert errors[-1] < 0.015
