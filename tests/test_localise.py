"""Localisation against the background, on scans of a square room made by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from grounding.localise import BackgroundMap, localise_episode, map_points
from grounding.noise import follow_localise_noise
from grounding.specs import LocaliseSpec
from playpen.measure.pose import pose_error
from tests.support import ANGLES, room_scan


def _drive(frames: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """A robot wandering inside a 4 m room: its true poses, and odometry that drifts
    (each frame's motion off by a few per cent, as slipping wheels make it)."""
    rng = np.random.default_rng(seed)
    truth = np.empty((frames, 3))
    odometry = np.empty((frames, 3))
    truth[0] = odometry[0] = (-0.3, 0.2, 0.4)
    for k in range(1, frames):
        ahead, turn = (0.015, 0.0) if (k // 40) % 3 else (0.0, 0.03)
        x, y, yaw = truth[k - 1]
        truth[k] = (x + ahead * math.cos(yaw), y + ahead * math.sin(yaw), yaw + turn)
        if abs(truth[k, 0]) > 1.2 or abs(truth[k, 1]) > 1.2:  # turn back towards the middle
            truth[k, :2] = truth[k - 1, :2]
            truth[k, 2] += 0.1
        step = truth[k] - truth[k - 1]
        x, y, yaw = odometry[k - 1]
        gone = math.hypot(*step[:2]) * (1 + rng.normal(0, 0.05))
        turned = step[2] * (1 + rng.normal(0, 0.05)) + rng.normal(0, 0.002)
        odometry[k] = (x + gone * math.cos(yaw), y + gone * math.sin(yaw), yaw + turned)
    return truth, odometry


def _scans(
    truth: np.ndarray, rng: np.random.Generator, disc_ahead: bool, noise: float = 0.01
) -> np.ndarray:
    scans = []
    for pose in truth:
        disc = None
        if disc_ahead:  # an object pushed along just in front of the robot
            disc = (pose[0] + 0.3 * math.cos(pose[2]), pose[1] + 0.3 * math.sin(pose[2]), 0.1)
        scans.append(room_scan(pose, disc=disc) + rng.normal(0, noise, len(ANGLES)))
    return np.array(scans)


def test_scans_registered_to_the_map_they_build_undo_the_odometry_drift():
    truth, odometry = _drive(1500, seed=3)
    scans = _scans(truth, np.random.default_rng(4), disc_ahead=False)
    poses, registered = localise_episode(
        scans, ANGLES, odometry, tuple(truth[0]), 4.0, LocaliseSpec()
    )
    drift, localised = pose_error(odometry, truth), pose_error(poses, truth)
    assert drift.position_p95_m > 0.1  # the odometry alone drifts
    assert localised.position_p95_m < 0.01
    assert localised.heading_p95_deg < 0.5
    assert registered.mean() > 0.95


def test_with_a_noisy_laser_the_map_and_the_pairing_follow_the_noise():
    # 3 cm range noise, the room's walls on cell boundaries: the configured map
    # shows each wall twice, a band apart; followed, it is merged back onto the wall
    truth, odometry = _drive(1500, seed=3)
    scans = _scans(truth, np.random.default_rng(4), disc_ahead=False, noise=0.03)
    start = tuple(truth[0])
    followed, _ = localise_episode(
        scans, ANGLES, odometry, start, 4.0, LocaliseSpec(), noise_z=3.29
    )
    configured, _ = localise_episode(scans, ANGLES, odometry, start, 4.0, LocaliseSpec())
    followed, configured = pose_error(followed, truth), pose_error(configured, truth)
    assert followed.position_median_m < 0.01
    assert followed.position_p95_m < 0.015
    assert configured.position_median_m > 2 * followed.position_median_m


def test_a_known_map_follows_the_noise_its_grid_measured():
    spec = LocaliseSpec()
    assert follow_localise_noise(spec, 0.0103, 3.29) == spec  # the default laser: as configured
    noisy = follow_localise_noise(spec, 0.03, 3.29)
    assert noisy.merge_radius == pytest.approx(0.0987)
    assert noisy.max_pair == pytest.approx(0.0987)
    assert noisy.reach >= noisy.max_pair
    # merged, a wall whose returns fell in two rows of cells lies on the wall again
    along = np.arange(-1.0, 1.0, 0.05)
    rows = np.concatenate([np.column_stack((along, np.full_like(along, y))) for y in (1.98, 2.02)])
    hits = np.concatenate([np.full(len(along), 9.0), np.full(len(along), 11.0)])
    merged = BackgroundMap.build(rows, noisy, hits).points
    inner = np.abs(merged[:, 0]) < 0.8
    assert np.abs(merged[inner, 1] - 2.002).max() < 1e-9
    assert len(np.unique(BackgroundMap.build(rows, spec, hits).points[:, 1])) == 2


def test_an_object_pushed_along_in_front_is_left_out_of_the_registration():
    truth, odometry = _drive(1500, seed=5)
    scans = _scans(truth, np.random.default_rng(6), disc_ahead=True)
    start = tuple(truth[0])
    kept, _ = localise_episode(scans, ANGLES, odometry, start, 4.0, LocaliseSpec(near=0.0))
    left_out, _ = localise_episode(scans, ANGLES, odometry, start, 4.0, LocaliseSpec())
    # registered to itself, the object moving with the robot holds the estimate back
    assert pose_error(kept, truth).position_p95_m > 0.03
    assert pose_error(left_out, truth).position_p95_m < 0.01


def _known_map(spec: LocaliseSpec) -> BackgroundMap:
    """The room's map, from every fifth scan of an earlier wander at its true poses."""
    truth, _ = _drive(800, seed=7)
    scans = _scans(truth, np.random.default_rng(8), disc_ahead=False)
    return BackgroundMap.build(map_points(scans[::5], ANGLES, truth[::5], 4.0, spec), spec)


def test_a_known_map_localises_a_new_episode_from_where_it_starts():
    spec = LocaliseSpec()
    known = _known_map(spec)
    later, later_odometry = _drive(600, seed=9)
    later_scans = _scans(later, np.random.default_rng(10), disc_ahead=False)
    poses, _ = localise_episode(
        later_scans, ANGLES, later_odometry, tuple(later[0]), 4.0, spec, known
    )
    assert pose_error(poses, later).position_p95_m < 0.01


def test_localisation_settings_are_checked():
    from spec.fields import BadField

    with pytest.raises(BadField, match="max_pair"):
        LocaliseSpec(max_pair=0.0)


def test_told_roughly_where_it_starts_the_robot_finds_itself_on_a_known_map():
    spec = LocaliseSpec()
    known = _known_map(spec)
    later, later_odometry = _drive(2, seed=9)
    first = _scans(later, np.random.default_rng(10), disc_ahead=False)[:1]
    error = (spec.start_error, spec.start_heading_error)
    rng = np.random.default_rng(11)
    found = {"searched": 0, "trusted": 0}
    for _ in range(20):  # told twice the default word's error off, in random directions
        told = later[0] + 2 * rng.normal(0.0, 1.0, 3) * (error[0], error[0], error[1])
        odometry = later_odometry[:1] - later_odometry[0] + told
        for way, sd in (("searched", error), ("trusted", None)):
            pose, _ = localise_episode(first, ANGLES, odometry, tuple(told), 4.0, spec, known, sd)
            found[way] += pose_error(pose, later[:1]).position_max_m < 0.01
    assert found["searched"] >= 18
    assert found["trusted"] <= 15  # ICP from the word alone often settles short of it
