"""Grounding measured against the simulator's ground truth on the default exploration.

One default run (8 x 5 simulated minutes, seed 0) is explored and grounded
once for the module; the thresholds are the issue's. ``benchmarks/bench_grounding.py``
prints the same figures for several seeds.
"""

from __future__ import annotations

import numpy as np
import pytest

from playpen.measure.accuracy import grounding_accuracy
from playpen.stages.ground import exploration_poses


@pytest.fixture(scope="module")
def grounded(default_run):
    config, trace, run = default_run
    _, models = run.read_perception()
    return config, trace, models, grounding_accuracy(config, trace)


def test_mean_index_is_within_2_degrees_of_the_visible_parts_centre(grounded):
    *_, acc = grounded
    assert acc.frames_in_view > 5000
    assert acc.mean_index_within_2deg >= 0.99
    assert acc.mean_index_median_deg <= 0.5


def test_min_distance_is_within_2cm_of_the_true_closest_range(grounded):
    *_, acc = grounded
    assert acc.min_distance_p95_m <= 0.02
    assert acc.min_distance_median_m <= 0.01


def test_object_position_median_error_is_at_most_3cm(grounded):
    *_, acc = grounded
    assert acc.position_median_m["bin"] <= 0.03
    assert acc.position_median_m["can"] <= 0.03


def test_a_standing_object_is_read_steadily_from_frame_to_frame(grounded):
    *_, acc = grounded
    # a box read sliding along its face moved 4-8 cm (p99) between frames while it stood
    assert acc.still_jump_p99_m["bin"] <= 0.03
    assert acc.still_jump_p99_m["can"] <= 0.03


def test_the_bins_heading_is_within_10_degrees(grounded):
    *_, acc = grounded
    assert acc.heading_median_deg["bin"] <= 10.0


def test_the_heading_angle_is_the_heading_as_an_angle_and_fails_with_it(grounded):
    _, trace, _, _ = grounded
    heading, angle = trace["object-heading"], trace["object-heading-angle"][:, 0]
    read = np.isfinite(heading[:, 0])
    assert read.any()
    assert (~read).any()
    assert np.array_equal(np.isfinite(angle), read)
    assert np.allclose(angle[read], np.arctan2(heading[read, 1], heading[read, 0]))
    assert np.all(np.abs(angle[read]) <= np.pi)
    # the can's round model has no heading to read
    assert np.isnan(angle[trace["object_id"] == 1]).mean() > 0.9


def test_the_can_is_learned_as_round_and_so_has_no_heading(grounded):
    _, trace, models, _ = grounded
    oid, cls = trace["object_id"], trace["object_class"]
    round_classes = [i for i, m in enumerate(models) if m.symmetric]
    boxy_classes = [i for i, m in enumerate(models) if not m.symmetric]
    assert round_classes
    assert boxy_classes
    can = list(trace["object_names"]).index("can")
    for c in round_classes:  # each round model is mostly the can
        assert np.mean(oid[cls == c] == can) > 0.9
    for c in boxy_classes:
        assert np.mean(oid[cls == c] == can) < 0.1
    on_round = np.isin(cls, round_classes)
    assert np.isnan(trace["object-heading"][on_round]).all()
    # a position in most frames: not where the field of view cuts the image to a sliver
    assert np.isfinite(trace["object-position"][on_round, 0]).mean() > 0.7


def test_recognition_is_right_on_95_percent_of_well_seen_frames(grounded):
    *_, acc = grounded
    assert acc.recognition >= 0.95


def test_no_feature_is_reported_when_the_object_is_out_of_view(grounded):
    *_, acc = grounded
    assert acc.features_out_of_view == 0


def test_hand_moved_frames_never_join_the_track_before_them(grounded):
    *_, acc = grounded
    assert acc.hand_moves_joined == 0


def test_failures_are_nan_in_every_component(grounded):
    _, trace, _, _ = grounded
    for name in ("mean-index", "min-distance", "object-position", "object-heading"):
        values = trace[name]
        nan = np.isnan(values)
        assert (nan.all(axis=1) | ~nan.any(axis=1)).all(), name


def test_robot_features_follow_the_pose(grounded):
    """The robot's features are the pose grounding read: the trace's own poses,
    smoothed over each episode (``exploration_poses``), not the simulator's."""
    config, trace, _, _ = grounded
    pose = exploration_poses(config, trace)
    assert np.allclose(trace["robot-position"], pose[:, :2])
    heading = trace["robot-heading"]
    assert np.allclose(np.hypot(heading[:, 0], heading[:, 1]), 1.0)
    assert np.allclose(np.arctan2(heading[:, 1], heading[:, 0]), pose[:, 2])
    assert not np.allclose(pose, trace["truth_robot_pose"])


def test_the_stored_grid_and_library_ground_online_as_the_batch_did(default_run):
    from grounding.grounder import Grounder

    config, trace, run = default_run
    grid, models = run.read_perception()  # as the explore stage stored them
    rng = np.random.default_rng(np.random.SeedSequence(config.seed, spawn_key=(1,)))
    grounder = Grounder(
        grid, trace["angles"], config.laser.max_range, config.grounding, models, rng
    )
    pose = exploration_poses(config, trace)  # the poses the batch read
    frames = range(600)  # the first minute of the first episode, frame by frame
    for k in frames:
        frame = grounder.step(trace["ranges"][k], pose[k], float(trace["t"][k]))
        for name, value in frame.features.items():
            np.testing.assert_array_equal(
                np.asarray(value), trace[name][k], err_msg=f"{name} @ {k}"
            )


def test_no_pose_is_read_at_the_frame_a_track_changes_its_class(default_run):
    # each class model has its own centre: across a change of class the pose would move
    # by the two models' difference, a change of object-position the object never made
    _, trace, _ = default_run
    cls, track = trace["object_class"], trace["object_track"]
    renamed = np.zeros(len(cls), dtype=bool)
    renamed[1:] = (
        (cls[1:] != cls[:-1]) & (track[1:] == track[:-1]) & (cls[1:] >= 0) & (cls[:-1] >= 0)
    )
    assert renamed.any()  # the default run has such frames (95 on seed 0)
    assert np.isnan(trace["object-position"][renamed]).all()
    assert np.isnan(trace["object-heading"][renamed]).all()


def test_a_box_models_corners_stand_out_beyond_its_faces_and_a_cans_do_not(grounded):
    # the robot keeps clear of a pushed object by its model's spread (agent.pushagent)
    from sim.specs import BoxSpec

    _, _, models, _ = grounded
    box = BoxSpec()
    corners = np.hypot(box.length, box.width) / 2 - min(box.length, box.width) / 2
    for model in models:
        if model.symmetric:
            assert model.spread < 0.02
        else:
            assert model.spread == pytest.approx(corners, abs=0.02)
