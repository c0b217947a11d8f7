"""Registration and shape models on hand-made data: ICP, track models, classes, thinning."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial import cKDTree

from grounding.icp import _by_x, _nearest, estimate_normals, register, transform
from grounding.library import build_library, track_models
from grounding.shapes import ShapeModel
from grounding.specs import GroundingSpec


def _rectangle(length: float, width: float, step: float = 0.005) -> np.ndarray:
    xs = np.arange(-length / 2, length / 2, step)
    ys = np.arange(-width / 2, width / 2, step)
    return np.vstack(
        [
            np.c_[xs, np.full_like(xs, -width / 2)],
            np.c_[xs, np.full_like(xs, width / 2)],
            np.c_[np.full_like(ys, -length / 2), ys],
            np.c_[np.full_like(ys, length / 2), ys],
        ]
    )


def test_icp_recovers_a_known_pose_from_a_partial_noisy_view():
    model = _rectangle(0.36, 0.28)
    tree = cKDTree(model)
    normals = estimate_normals(model, tree)
    seen = model[(model[:, 1] < -0.13) | (model[:, 0] > 0.17)]  # two faces
    truth = (0.4, 1.0, -0.5)
    scan = transform(seen, truth) + np.random.default_rng(1).normal(0, 0.004, seen.shape)
    fit = register(scan, model, normals, (0.3, 0.96, -0.46), 30, 0.02, reach=0.1)
    assert fit.theta == pytest.approx(truth[0], abs=0.01)
    assert (fit.tx, fit.ty) == pytest.approx(truth[1:], abs=0.005)
    assert fit.inliers > 0.95
    assert fit.constraint > 0.15


def test_the_nearest_model_point_is_the_one_a_visit_of_every_point_finds():
    """Registration's pairing visits the model outwards in x and stops early; it must
    give what checking every point gives: the nearest within the bound, and of points
    equally near (a lattice has many) the lowest index; none past the bound."""
    rng = np.random.default_rng(3)
    for trial in range(60):
        if trial % 2:
            model = rng.uniform(-0.2, 0.2, (int(rng.integers(1, 250)), 2))
        else:  # a lattice: ties everywhere
            model = np.round(rng.uniform(-0.2, 0.2, (200, 2)) / 0.01) * 0.01
        order, xs = _by_x(model)
        for x, y in rng.uniform(-0.3, 0.3, (40, 2)):
            x, y = (
                (round(x / 0.005) * 0.005, round(y / 0.005) * 0.005) if trial % 4 == 0 else (x, y)
            )
            d2 = (x - model[:, 0]) ** 2 + (y - model[:, 1]) ** 2
            for bound in (0.0004, 0.01, np.inf):
                below = np.flatnonzero(d2 < bound)
                want = (-1, bound) if not len(below) else (int(below[np.argmin(d2[below])]), 0.0)
                found, best = _nearest(x, y, model, order, xs, bound)
                assert found == want[0]
                assert best == (bound if found < 0 else d2[found])


def test_a_single_face_does_not_constrain_the_position():
    model = _rectangle(0.36, 0.28)
    tree = cKDTree(model)
    face = model[model[:, 1] < -0.13]
    fit = register(face, model, estimate_normals(model, tree), (0, 0, 0), 5, 0.02)
    assert fit.constraint < 0.05


def test_points_on_a_circle_make_a_round_model_with_its_centre():
    angle = np.linspace(-2.0, 1.0, 60)  # an arc, as a scan shows it
    arc = np.c_[0.1 + 0.14 * np.cos(angle), -0.2 + 0.14 * np.sin(angle)]
    model = ShapeModel(arc, voxel=0.01, circle_tolerance=0.01)
    assert model.symmetric
    assert model.centre == pytest.approx([0.1, -0.2], abs=0.005)


def test_two_faces_of_a_box_give_the_box_centre_and_no_symmetry():
    corner = _rectangle(0.36, 0.28)
    corner = corner[(corner[:, 1] > 0.13) | (corner[:, 0] > 0.17)]
    c, s = math.cos(0.5), math.sin(0.5)
    placed = corner @ np.array([[c, s], [-s, c]]) + [0.3, 0.2]
    model = ShapeModel(placed, voxel=0.01, circle_tolerance=0.01)
    assert not model.symmetric
    assert model.centre == pytest.approx([0.3, 0.2], abs=0.01)


def test_a_class_model_keeps_what_two_of_its_views_agree_on():
    face = np.c_[np.linspace(-0.18, 0.18, 37), np.zeros(37)]
    stretched = np.c_[np.linspace(-0.18, 0.30, 49), np.zeros(49)]  # one view slid along
    model = ShapeModel(face, voxel=0.01, circle_tolerance=0.01)
    model.add(face + np.array([0.0, 0.001]))
    model.add(stretched)
    assert model.points[:, 0].max() > 0.29
    model.require_support(2)
    assert model.points[:, 0].max() < 0.19


def _noisy_views(outline: np.ndarray, noise: float, views: int, seed: int) -> np.ndarray:
    """``views`` copies of ``outline`` with Gaussian noise ``noise`` on every point."""
    rng = np.random.default_rng(seed)
    return np.vstack([outline + rng.normal(0, noise, outline.shape) for _ in range(views)])


def test_a_thinned_model_draws_a_noisy_arc_back_onto_its_circle():
    angle = np.linspace(-2.0, 1.0, 60)
    arc = np.c_[0.14 * np.cos(angle), 0.14 * np.sin(angle)]
    points = _noisy_views(arc, 0.017, 30, seed=1)  # an image point's noise at 3 cm laser noise
    thick = ShapeModel(points, voxel=0.018, circle_tolerance=0.01)
    thin = ShapeModel(points, voxel=0.018, circle_tolerance=0.01, thin=0.058)

    def off_circle(model: ShapeModel) -> float:
        return float(np.sqrt(np.mean((np.hypot(*model.points.T) - 0.14) ** 2)))

    assert off_circle(thick) > 0.02  # voxel means keep the noise band's width
    assert off_circle(thin) < 0.006
    assert not thick.symmetric
    assert thin.symmetric
    assert thin.circle[2] == pytest.approx(0.14, abs=0.005)
    assert thin.centre == pytest.approx([0.0, 0.0], abs=0.005)


def test_a_thinned_box_keeps_its_faces_and_drops_a_stray_return():
    corner = _rectangle(0.36, 0.28, step=0.01)
    corner = corner[(corner[:, 1] > 0.13) | (corner[:, 0] > 0.17)]
    points = np.vstack((_noisy_views(corner, 0.017, 30, seed=2), [[0.6, 0.6]]))
    thick = ShapeModel(points, voxel=0.018, circle_tolerance=0.01)
    model = ShapeModel(points, voxel=0.018, circle_tolerance=0.01, thin=0.058)
    assert not model.symmetric
    # the box's centre, from the faces' extents: a thick band moves it by the band's width
    assert np.hypot(*thick.centre) > 0.04
    assert np.hypot(*model.centre) < 0.025
    assert np.hypot(*model.points.T).max() < 0.4  # the stray point has no surface
    sparse = ShapeModel(points[::400], voxel=0.018, circle_tolerance=0.01, thin=0.02)
    assert len(sparse.points) >= 3  # too sparse to thin: kept, not emptied
    again = ShapeModel.from_state(model.state())
    assert again.thin == model.thin
    assert again.points == pytest.approx(model.points)


def _corner_views(count: int, seed: int) -> list[tuple[np.ndarray, int]]:
    """Images of a 0.36 x 0.28 m box's corner from an eye wandering in front of it."""
    rng = np.random.default_rng(seed)
    outline = _rectangle(0.36, 0.28, 0.01)
    on_end = np.isclose(np.abs(outline[:, 0]), 0.18, atol=0.006)
    normals = np.where(
        on_end[:, None],
        np.c_[np.sign(outline[:, 0]), np.zeros(len(outline))],
        np.c_[np.zeros(len(outline)), np.sign(outline[:, 1])],
    )
    c, s = math.cos(0.3), math.sin(0.3)
    frames = []
    for k in range(count):
        phi = 0.75 + 0.5 * math.sin(0.4 * k)  # always between the two faces' normals
        eye = 1.2 * np.array([math.cos(phi), math.sin(phi)])
        seen = outline[((eye - outline) * normals).sum(axis=1) > 0]
        points = seen @ np.array([[c, s], [-s, c]]) + [1.0, 0.5]
        points = points + rng.normal(0.0, 0.002, points.shape)
        frames.append((points, len(points)))
    return frames


def test_a_long_track_gives_a_model_per_stretch_and_the_class_joins_the_complete_ones():
    spec = GroundingSpec()
    models = track_models(_corner_views(50, seed=0), spec)
    assert [m.views for m in models] == [20, 20, 10]
    library = build_library(models, spec)
    assert len(library) == 1
    assert library[0].views == 2  # the two complete stretches; the last is too short


def test_a_face_seen_alone_does_not_slide_along_the_model_with_a_few_corner_returns():
    xs, ys = np.arange(0.0, 0.36, 0.005), np.arange(0.005, 0.28, 0.005)
    model = np.vstack([np.c_[xs, np.zeros_like(xs)], np.c_[np.zeros_like(ys), ys]])
    normals = np.vstack([np.tile([0.0, 1.0], (len(xs), 1)), np.tile([1.0, 0.0], (len(ys), 1))])
    rng = np.random.default_rng(0)
    face = np.c_[np.linspace(0.04, 0.30, 40), rng.normal(0.0, 0.002, 40)]
    corner = np.array([[0.012, 0.012], [0.013, 0.02]])  # two returns off the other face
    scan = np.vstack([face, corner])
    free = register(scan, model, normals, (0.0, 0.0, 0.0), 20, 0.02)
    held = register(scan, model, normals, (0.0, 0.0, 0.0), 20, 0.02, hold=0.05)
    assert abs(free.tx) > 0.01  # the two returns drag the whole face along
    assert abs(held.tx) < 1e-3
    assert abs(held.ty) < 0.003
