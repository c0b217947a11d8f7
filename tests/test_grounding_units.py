"""Grounding's pieces on hand-made data: scans, grid, images, tracks, noise.

Registration and shape models: ``tests/test_shape_models.py``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from grounding.errors import BadScan
from grounding.noise import follow_noise, guard_cells, range_noise
from grounding.occupancy import OccupancyGrid
from grounding.scans import check_scans, returns_mask, to_map
from grounding.segment import find_objects, object_of_interest
from grounding.specs import GroundingSpec
from grounding.tracking import Tracker, moved_spans
from spec.fields import BadField
from tests.support import ANGLES, room_scan

# --- scans ----------------------------------------------------------------


def test_a_scan_that_does_not_match_its_angles_is_refused():
    with pytest.raises(BadScan, match="expected frames x 180"):
        check_scans(np.ones((2, 179)), ANGLES, np.zeros((2, 3)))


def test_negative_ranges_and_bad_poses_are_refused():
    ranges = np.ones((2, 180))
    ranges[1, 7] = -0.5
    with pytest.raises(BadScan, match="frame 1, ray 7"):
        check_scans(ranges, ANGLES, np.zeros((2, 3)))
    with pytest.raises(BadScan, match="x, y, yaw"):
        check_scans(np.ones((2, 180)), ANGLES, np.zeros((2, 2)))


def test_nan_inf_and_max_range_rays_are_not_returns():
    ranges = np.array([1.0, np.nan, np.inf, 4.0, 3.99])
    assert returns_mask(ranges, 4.0).tolist() == [True, False, False, False, True]


# --- background -----------------------------------------------------------


@pytest.fixture(scope="module")
def room_grid() -> OccupancyGrid:
    rng = np.random.default_rng(0)
    poses = np.column_stack(
        (rng.uniform(-0.5, 0.5, 200), rng.uniform(-0.5, 0.5, 200), rng.uniform(-3, 3, 200))
    )
    ranges = np.array([room_scan(p) for p in poses]) + rng.normal(0, 0.01, (200, 180))
    return OccupancyGrid.build(ranges, ANGLES, poses, 4.0, GroundingSpec(map_stride=1))


def test_walls_are_static_and_the_open_floor_is_vacant(room_grid):
    wall = np.array([[2.0, 0.3], [-1.99, 1.0], [0.5, 2.01], [1.0, -2.0]])
    floor = np.array([[0.0, 0.0], [0.7, -0.4], [-1.2, 1.1]])
    assert not room_grid.vacant(wall).any()
    assert room_grid.vacant(floor).all()
    assert not room_grid.vacant(np.array([[9.0, 9.0]])).any()  # off the grid


def test_an_object_in_seen_vacant_space_is_its_own_image(room_grid):
    pose = np.array([-0.5, 0.0, 0.0])
    scan = room_scan(pose, disc=(0.3, 0.1, 0.14))
    images = find_objects(scan, ANGLES, pose, room_grid, 4.0, 0.08, 3)
    assert len(images) == 1
    image = images[0]
    assert np.allclose(np.hypot(*(image.points - [0.3, 0.1]).T), 0.14, atol=1e-6)
    assert object_of_interest(images) is image
    # the same scan without the disc shows nothing
    assert find_objects(room_scan(pose), ANGLES, pose, room_grid, 4.0, 0.08, 3) == []


def test_missing_rays_never_join_an_object(room_grid):
    pose = np.array([-0.5, 0.0, 0.0])
    scan = room_scan(pose, disc=(0.3, 0.1, 0.14))
    full = find_objects(scan, ANGLES, pose, room_grid, 4.0, 0.08, 3)[0]
    middle = (full.first + full.last) // 2
    scan[middle] = np.nan
    parts = find_objects(scan, ANGLES, pose, room_grid, 4.0, 0.08, 3)
    assert all(not (p.first <= middle <= p.last) for p in parts)


def test_an_image_beside_a_dropped_ray_is_blanked_only_where_a_wall_should_answer(room_grid):
    pose = np.array([-0.5, 0.0, 0.0])
    scan = room_scan(pose, disc=(0.3, 0.1, 0.14))
    whole = find_objects(scan, ANGLES, pose, room_grid, 4.0, 0.08, 3)[0]
    assert not whole.blanked
    dropped = scan.copy()
    dropped[whole.last + 1 : whole.last + 20] = 4.0  # the laser's dropout: no return
    assert find_objects(dropped, ANGLES, pose, room_grid, 4.0, 0.08, 3)[0].blanked
    # the wall there lies beyond a laser of 1.5 m: no return beside the image is expected
    short = np.where(scan > 1.5, 1.5, scan)
    assert not find_objects(short, ANGLES, pose, room_grid, 1.5, 0.08, 3)[0].blanked


def test_a_seen_move_marks_where_the_object_vanished_and_where_it_turned_up():
    seen = np.array([1, 1, 0, 0, 1, 1, 0, 1, 1, 1], dtype=bool)
    moved = np.zeros(10, dtype=bool)
    moved[4] = True  # seen again elsewhere after two frames out of view
    session = np.zeros(10, dtype=int)
    assert moved_spans(moved, seen, session).tolist() == [0, 0, 1, 0, 1, 0, 0, 0, 0, 0]
    moved[8] = True  # a jump between two frames in view marks that frame alone
    assert np.flatnonzero(moved_spans(moved, seen, session)).tolist() == [2, 4, 8]
    session[7:] = 1  # a new session starts afresh
    moved[:] = False
    moved[7] = True
    assert np.flatnonzero(moved_spans(moved, seen, session)).tolist() == [7]


def test_two_objects_apart_in_range_are_two_images(room_grid):
    pose = np.array([-0.6, 0.0, 0.0])
    near = room_scan(pose, disc=(-0.1, 0.0, 0.12))
    far = room_scan(pose, disc=(0.6, 0.25, 0.12))
    scan = np.minimum(near, far)
    images = find_objects(scan, ANGLES, pose, room_grid, 4.0, 0.08, 3)
    assert len(images) == 2
    assert object_of_interest(images).rays == max(im.rays for im in images)


# --- tracking -------------------------------------------------------------


def test_tracks_continue_with_motion_and_split_on_jumps_gaps_and_sessions():
    tracker = Tracker(max_speed=0.3, jump_tolerance=0.04, max_gap=0.5)
    a = tracker.update(0.0, 0, np.array([0.0, 0.0]))
    assert tracker.update(0.1, 0, np.array([0.02, 0.0])) == a  # a push
    b = tracker.update(0.2, 0, np.array([0.3, 0.0]))  # lifted by hand
    assert b != a
    assert tracker.update(0.3, 0, None) == -1
    c = tracker.update(1.0, 0, np.array([0.3, 0.0]))  # unseen too long
    assert c != b
    d = tracker.update(1.1, 1, np.array([0.3, 0.0]))  # another episode
    assert d != c


def test_a_track_that_breaks_where_no_motion_could_take_it_is_a_seen_move():
    tracker = Tracker(max_speed=0.3, jump_tolerance=0.04, max_gap=0.5)
    tracker.update(0.0, 0, np.array([0.0, 0.0]))
    tracker.update(0.1, 0, np.array([0.02, 0.0]))
    assert not tracker.jumped  # moved as a push moves it
    tracker.update(5.0, 0, np.array([0.03, 0.0]))
    assert not tracker.jumped  # a new track after a while unseen, but where it was
    tracker.update(5.1, 0, np.array([0.6, 0.4]))
    assert tracker.jumped  # lifted elsewhere
    tracker.update(9.0, 0, np.array([-0.5, 0.4]))
    assert tracker.jumped  # unseen, it did not move by itself that far
    tracker.update(9.0, 1, np.array([0.0, 0.0]))
    assert not tracker.jumped  # another session: nothing to compare with


def test_seen_moves_are_scored_against_the_experimenters_flag():
    from playpen.measure.interventions import intervention_agreement

    trace = {
        "episode": np.zeros(8, dtype=int),
        "object_track": np.array([0, 0, -1, 1, 1, 2, -1, 3]),
        "hand_moved": np.array([1, 0, 1, 0, 0, 0, 0, 0], dtype=bool),
        "perceived_move": np.array([0, 0, 0, 1, 0, 1, 0, 0], dtype=bool),
    }
    found = intervention_agreement(trace)
    # the first placement is not judged; the move at frame 2 is seen at frame 3;
    # the move perceived at frame 5 had no hand behind it
    assert (found.hand_moves, found.seen, found.perceived, found.explained) == (1, 1, 2, 1)
    assert found.recall == 1.0
    assert found.precision == 0.5


# --- parameters and the robot's features ---------------------------------


def test_grounding_parameters_are_checked():
    with pytest.raises(BadField, match="cell"):
        GroundingSpec(cell=0.0)
    with pytest.raises(BadField, match="min_rays"):
        GroundingSpec(min_rays=0)


def test_robot_pose_features_get_the_configured_noise(room_grid):
    from grounding.grounder import Grounder

    pose = np.array([0.2, -0.1, 0.7])
    scan = room_scan(pose)
    quiet = Grounder(room_grid, ANGLES, 4.0, GroundingSpec(), [], np.random.default_rng(0))
    frame = quiet.step(scan, pose, 0.0)
    assert frame.features["robot-position"] == pytest.approx((0.2, -0.1))
    assert math.atan2(*frame.features["robot-heading"][::-1]) == pytest.approx(0.7)
    assert np.isnan(frame.features["mean-index"]).all()  # nothing in the room
    spec = GroundingSpec(position_noise=0.01, heading_noise=0.02)
    noisy = Grounder(room_grid, ANGLES, 4.0, spec, [], np.random.default_rng(0))
    offsets = np.array(
        [noisy.step(scan, pose, 0.1 * k).features["robot-position"] for k in range(400)]
    )
    assert np.std(offsets[:, 0]) == pytest.approx(0.01, rel=0.2)
    assert np.mean(offsets[:, 0]) == pytest.approx(0.2, abs=0.003)


# --- range noise ------------------------------------------------------------


@pytest.mark.parametrize("sigma", [0.01, 0.03])
def test_the_range_noise_is_measured_from_the_scans(sigma):
    rng = np.random.default_rng(1)
    poses = np.column_stack(
        (rng.uniform(-0.5, 0.5, 100), rng.uniform(-0.5, 0.5, 100), rng.uniform(-3, 3, 100))
    )
    clean = np.array([room_scan(p, disc=(0.2, 0.1, 0.14)) for p in poses])
    assert range_noise(clean, 4.0) < 0.002  # only the surfaces' curvature and corners
    noisy = clean + rng.normal(0, sigma, clean.shape)
    assert range_noise(noisy, 4.0) == pytest.approx(sigma, rel=0.05)


def test_thresholds_follow_the_noise_only_above_their_configured_values():
    spec = GroundingSpec()
    assert follow_noise(spec, 0.0) is spec
    assert follow_noise(spec, 0.0105) == spec  # the default laser: every value as configured
    assert follow_noise(spec, 0.0105).thin_radius == 0.0  # and its models are not thinned
    noisy = follow_noise(spec, 0.03)
    assert noisy.range_jump == pytest.approx(3.29 * math.sqrt(2) * 0.03)
    assert noisy.max_pair == pytest.approx(3.29 * 0.03 / math.sqrt(3))
    assert noisy.track_reach >= noisy.max_pair
    assert noisy.seed_reach >= noisy.max_pair
    assert noisy.min_distance_window == 25
    # its models are thinned onto their surfaces, and judged round at the configured tolerance
    assert noisy.thin_radius == pytest.approx(noisy.max_pair)
    assert noisy.circle_tolerance == spec.circle_tolerance
    assert follow_noise(noisy, 0.03) == noisy
    assert guard_cells(0.0105, 0.05, 3.29) == 1
    assert guard_cells(0.03, 0.05, 3.29) == 2


def test_a_noisier_laser_keeps_a_wider_guard_before_the_walls(room_grid):
    rng = np.random.default_rng(2)
    poses = np.column_stack(
        (rng.uniform(-0.5, 0.5, 200), rng.uniform(-0.5, 0.5, 200), rng.uniform(-3, 3, 200))
    )
    ranges = np.array([room_scan(p) for p in poses]) + rng.normal(0, 0.03, (200, 180))
    grid = OccupancyGrid.build(ranges, ANGLES, poses, 4.0, GroundingSpec(map_stride=1))
    assert grid.range_noise == pytest.approx(0.03, rel=0.05)
    assert room_grid.range_noise == pytest.approx(0.01, rel=0.05)
    # no noisy wall return is read as an object
    hit = returns_mask(ranges, 4.0)
    views = zip(ranges, hit, poses, strict=True)
    points = np.vstack([to_map(r[h], ANGLES[h], p) for r, h, p in views])
    assert not grid.vacant(points).any()


# --- a face seen whole ------------------------------------------------------


def _box_ranges(pose: np.ndarray, centre: tuple, length: float, width: float) -> np.ndarray:
    """Ranges from ``pose`` to an axis-aligned box's outline (inf where a ray misses it)."""
    heading = ANGLES + pose[2]
    dx, dy = np.cos(heading), np.sin(heading)
    low = np.array([centre[0] - length / 2, centre[1] - width / 2])
    high = np.array([centre[0] + length / 2, centre[1] + width / 2])
    with np.errstate(divide="ignore", invalid="ignore"):
        near, far = [], []
        for axis, d in ((0, dx), (1, dy)):
            a = (low[axis] - pose[axis]) / d
            b = (high[axis] - pose[axis]) / d
            near.append(np.minimum(a, b))
            far.append(np.maximum(a, b))
    enter, leave = np.maximum(*near), np.minimum(*far)
    return np.where((enter <= leave) & (enter > 0), enter, np.inf)


@pytest.mark.parametrize("pins", [True, False])
def test_a_box_face_seen_whole_pins_its_pose_and_a_face_half_hidden_does_not(room_grid, pins):
    from grounding.grounder import Grounder
    from grounding.shapes import ShapeModel

    spec = GroundingSpec(whole_slack=0.03 if pins else 0.0)
    centre, length, width = (0.3, 0.1), 0.36, 0.28
    # a class model as exploration builds one: a corner of the box, a long and a short face
    xs, ys = np.arange(-0.18, 0.181, 0.005), np.arange(-0.14, 0.141, 0.005)
    corner = np.vstack([np.c_[xs, np.full_like(xs, 0.14)], np.c_[np.full_like(ys, 0.18), ys]])
    model = ShapeModel(corner, voxel=0.01, circle_tolerance=0.01)
    # the robot faces the long face squarely, 0.35 m off: one face is seen, whole, near
    # enough that 4 rays span 2.5 cm of it (a push's contact is nearer still)
    robot = np.array([0.3, -0.39, math.pi / 2])
    scan = np.minimum(room_scan(robot), _box_ranges(robot, centre, length, width))
    grounder = Grounder(room_grid, ANGLES, 4.0, spec, [model], np.random.default_rng(0))
    images = [grounder.perceive(scan, robot) for _ in range(2)]
    assert images[0] is not None
    assert images[0].whole
    read = [grounder.interpret(image, robot, 0.1 * k) for k, image in enumerate(images)]
    position = np.array(read[-1].features["object-position"])
    if pins:
        assert math.dist(position, centre) < 0.02
    else:  # one face sought from scratch could lie anywhere along the model's faces
        assert np.isnan(position).all()
    # from 0.8 m, 4 rays span 5.6 cm of the face: a slide that large would go unseen
    far = np.array([0.3, -0.84, math.pi / 2])
    scan_far = np.minimum(room_scan(far), _box_ranges(far, centre, length, width))
    distant = Grounder(room_grid, ANGLES, 4.0, spec, [model], np.random.default_rng(0))
    for k in range(2):
        frame = distant.step(scan_far, far, 0.1 * k)
    assert frame.rays >= spec.class_min_rays
    assert np.isnan(frame.features["object-position"]).all()
    # a post nearer the robot hides the face's left end: the image is not the whole outline
    hidden = np.minimum(scan, room_scan(robot, disc=(0.23, -0.23, 0.02)))
    other = Grounder(room_grid, ANGLES, 4.0, spec, [model], np.random.default_rng(0))
    image = other.perceive(hidden, robot)
    assert image is not None
    assert not image.whole
    assert image.rays >= spec.class_min_rays
    assert np.isnan(other.interpret(image, robot, 0.0).features["object-position"]).all()
