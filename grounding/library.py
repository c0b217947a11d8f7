"""The shape library: the objects the robot has learned to tell apart.

Built from a recorded trace in two steps (Modayil & Kuipers 2006, in outline):

1. A *track model* per track: the track's first well-constrained image (at
   least ``new_model_rays`` rays showing surfaces in two directions, so the
   pose is pinned down) starts it; each later image is registered to it from
   the previous pose, and images that fit closely (at least ``grow_inliers``
   of their points within ``max_pair``, inlier RMS within ``grow_residual``)
   and are themselves well constrained are added. Images of a single flat
   face are registered but never added: along such a face nothing fixes the
   position, and adding them would smear the model. A track is cut into
   stretches of ``model_min_views`` added images, each a track model of its
   own (:func:`track_models`): each image is registered to the model built
   so far, so a small misfit is built into the model and the next image
   fits the misfit; along a long track (a box pushed for a minute, seen at
   close range) this creeps, and one model of the whole track came to be
   larger than the box. A stretch is as long as the shortest track model
   trusted, and the class keeps what two stretches agree on (step 2), as it
   does for two tracks.
2. *Classes*: track models, largest first, are registered into the classes
   found so far that share their symmetry (round or not, see
   :class:`ShapeModel`), from a ring of initial headings; one that fits a
   class is merged into it, any other starts a new class. "Fits": inlier RMS
   within ``match_residual``, and at least ``merge_inliers`` of the points of
   one of the two within ``max_pair`` of the other, so that a model which saw
   more of the object than the class (or less) still joins it; and the model
   must fit at least as well as its mirror image does (a round model is its
   own mirror image, and is spared the test). Two corners of a box seen
   alone are mirror images of each other, and one can be laid over the other
   with most points agreeing; such a match says nothing, and merging it
   would stretch the short face to the long one's length.
3. The finished classes are *thinned*, drawn onto the surface their points
   scatter about, so that no model fits images better for being thick with
   the noise (:func:`build_library`, ``surface``).

A class is one object's shape model; how many there are comes from the data.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from scipy.spatial import cKDTree

from grounding.icp import Fit, estimate_normals, register, transform
from grounding.shapes import ShapeModel
from grounding.specs import GroundingSpec
from grounding.visibility import Sight

__all__ = [
    "build_library",
    "constraint_of",
    "recognise",
    "seen_through",
    "to_model_frame",
    "track_models",
]

SEEDS = 12  # initial headings tried when matching without a prior pose
SIGHT_TRIES = 3  # seeds refined, best first, until one the laser did not see through
_CONSENSUS_FROM = 3  # a class merged from this many track models keeps what two agree on


def constraint_of(points: np.ndarray) -> float:
    """How well a point set alone pins down a position (see :class:`Fit`), 0..1."""
    if len(points) < 3:
        return 0.0
    normals = estimate_normals(points, cKDTree(points))
    eig = np.linalg.eigvalsh(normals.T @ normals)
    return float(eig[0] / eig[1]) if eig[1] > 0 else 0.0


def to_model_frame(points: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
    """Map points into the frame of a model seen at ``pose`` (the inverse of ``transform``)."""
    theta, tx, ty = pose
    c, s = math.cos(theta), math.sin(theta)
    local = points - np.array([tx, ty])
    return np.column_stack((c * local[:, 0] + s * local[:, 1], -s * local[:, 0] + c * local[:, 1]))


def recognise(
    points: np.ndarray,
    models: Sequence[ShapeModel],
    spec: GroundingSpec,
    viewpoint: np.ndarray | None = None,
    anchor: np.ndarray | None = None,
    inliers: float | None = None,
    sight: Sight | None = None,
) -> tuple[int, Fit] | None:
    """The model (index) and pose that best explain ``points``, or None if none fits.

    Tries ``SEEDS`` headings per model, each placing the model's centre at
    ``anchor`` if given, else a little behind the points as seen from
    ``viewpoint`` (a scan shows an object's near side), for ``seed_iterations``
    iterations; the best is refined for ``icp_iterations``. It counts
    when at least ``match_inliers`` of the points lie within ``max_pair`` of
    the model at an inlier RMS within ``match_residual``. With the ``sight``
    the points were seen in, a pose the laser saw through
    (:mod:`grounding.visibility`) does not count, and the next best of
    :data:`SIGHT_TRIES` seeds is refined instead.
    """
    centroid = points.mean(axis=0)
    away = np.zeros(2) if viewpoint is None else centroid - viewpoint
    away = away / max(float(np.linalg.norm(away)), 1e-9)
    seeded: list[tuple[float, int, Fit]] = []
    for index, model in enumerate(models):
        behind = anchor if anchor is not None else centroid + 0.5 * model.radius * away
        centre = model.centre
        for k in range(SEEDS):
            theta = -math.pi + 2 * math.pi * k / SEEDS
            c, s = math.cos(theta), math.sin(theta)
            init = (
                theta,
                behind[0] - (c * centre[0] - s * centre[1]),
                behind[1] - (s * centre[0] + c * centre[1]),
            )
            fit = register(
                points,
                model.points,
                model.normals,
                init,
                spec.seed_iterations,
                spec.max_pair,
                reach=spec.seed_reach,
            )
            seeded.append((fit.score, index, fit))
    if not seeded:
        return None
    seeded.sort(key=lambda found: found[0])  # stable: the first seed of equal scores
    least = spec.match_inliers if inliers is None else inliers
    for _, index, seed in seeded[: 1 if sight is None else SIGHT_TRIES]:
        model = models[index]
        fit = register(
            points,
            model.points,
            model.normals,
            seed.pose,
            spec.icp_iterations,
            spec.max_pair,
            reach=spec.seed_reach,
        )
        if fit.inliers < least or fit.rms > spec.match_residual:
            continue
        if sight is None or not seen_through(sight, model, fit, spec):
            return index, fit
    return None


def seen_through(sight: Sight, model: ShapeModel, fit: Fit, spec: GroundingSpec) -> bool:
    """Whether the laser, in ``sight``, saw through ``model`` at ``fit``'s pose on a
    stretch of at least ``spec.see_through_rays`` rays, across at least
    ``spec.see_through_width`` of the model's surface (:meth:`Sight.stretches`).

    The width matters up close: in contact, 4 rays span 1.4 cm of a face, about
    what a class model built from noisy views overhangs the object's true end,
    and the bin's right pose was seen through on 1 to 4 rays frame by frame
    while it was pushed. The stretch matters farther off: a model that overhangs
    both ends of a face by a centimetre is passed on 2 or 3 rays beside each,
    and counted together they rejected the bin's right pose, while a box model
    turned a quarter, its short face inside the image of the long one, was never
    seen through (fresh seed 443: 3 of the 7 bin pushes that missed their goal).
    A model slid along a face overhangs one end, on one stretch.
    """
    for passed in sight.stretches(transform(model.points, fit.pose), spec.see_through):
        wide = float(passed.sum()) * sight.step >= spec.see_through_width
        if wide and len(passed) >= spec.see_through_rays:
            return True
    return False


def track_models(frames: Sequence[tuple[np.ndarray, int]], spec: GroundingSpec) -> list[ShapeModel]:
    """The shape models of one track from its images ``(points, rays)`` in time order.

    One model per stretch of ``model_min_views`` added images; a stretch the
    track ends in before it is complete is returned as it is (and
    :func:`build_library` leaves it out). Images go on being registered to
    the stretch's model from the previous pose; when a stretch is complete the
    next well-constrained image starts the next one.
    """
    models: list[ShapeModel] = []
    model: ShapeModel | None = None
    pose: tuple[float, float, float] | None = None
    for points, rays in frames:
        if model is None or pose is None:
            if rays >= spec.new_model_rays and constraint_of(points) >= spec.min_constraint:
                origin = points.mean(axis=0)
                model = ShapeModel(
                    points - origin, spec.voxel, spec.circle_tolerance, spec.thin_radius
                )
                pose = (0.0, float(origin[0]), float(origin[1]))
                models.append(model)
            continue
        fit = register(
            points,
            model.points,
            model.normals,
            pose,
            spec.icp_iterations,
            spec.max_pair,
        )
        if fit.inliers < spec.match_inliers:
            break  # lost it: keep what was built
        pose = fit.pose
        if (
            rays >= spec.new_model_rays
            and fit.rms <= spec.grow_residual
            and fit.inliers >= spec.grow_inliers
            and fit.constraint >= spec.min_constraint
        ):
            model.add(to_model_frame(points, pose))
            if model.views >= spec.model_min_views:
                model, pose = None, None  # this stretch is complete
    return models


def _overlap(model: ShapeModel, known: ShapeModel, spec: GroundingSpec) -> tuple[float, Fit] | None:
    """How much two models agree once registered: the larger of the two inlier shares."""
    found = recognise(model.points, [known], spec, anchor=model.centre, inliers=0.0)
    if found is None:
        return None
    fit = found[1]
    back, _ = model.tree.query(transform(known.points, fit.pose))
    return max(fit.inliers, float((back < spec.max_pair).mean())), fit


def build_library(
    built: Sequence[ShapeModel],
    spec: GroundingSpec,
    compare: GroundingSpec | None = None,
    surface: float = 0.0,
) -> list[ShapeModel]:
    """Shape models of the objects seen, one per class, from each track's model
    (:func:`track_models`, a track's stretches one after another), in track order.

    ``compare``: the thresholds two models are compared at (default ``spec``).
    Models thinned onto their surfaces (``spec.thin_radius``) are as precise
    as images of the default laser, so they are compared at the configured
    thresholds rather than at the noise's floors, which would merge a can
    with a box.

    ``surface``: the radius the finished classes are thinned at
    (:func:`grounding.noise.surface_radius`; 0: as built). The grounder
    tells classes apart by each image point's distance to the nearest model
    point, and a model that keeps its noise band (the default laser's, about
    4 cm across) has a point near almost any point within it: a box corner
    made thicker by a slipped registration fitted a short arc of the can
    better than the can's own model (mean 4.3 against 4.9 mm on seed 0), and
    whole classes of corners came to hold the can. Drawn onto their
    surfaces, every model is a curve, an image's distance to it is its noise
    plus its misfit, and the can fits its own model at 3-4 mm against 7-10
    mm for the box's. Track models are compared with one another as built,
    bands both."""
    compare = spec if compare is None else compare
    models = [m for m in built if m.views >= spec.model_min_views]
    models.sort(key=lambda m: -len(m.points))
    classes: list[ShapeModel] = []
    for model in models:
        mirrored = ShapeModel(model.points * [-1.0, 1.0], spec.voxel, spec.circle_tolerance)
        best: tuple[float, int, Fit] | None = None
        for index, known in enumerate(classes):
            if known.symmetric != model.symmetric:
                continue
            direct = _overlap(model, known, compare)
            if direct is None or direct[0] < spec.merge_inliers:
                continue
            mirror = None if model.symmetric else _overlap(mirrored, known, compare)
            if mirror is not None and mirror[0] > direct[0]:
                continue  # its mirror image fits better: the match proves nothing
            if best is None or direct[0] > best[0]:
                best = (direct[0], index, direct[1])
        if best is None:
            classes.append(
                ShapeModel(
                    model.points - model.centre, spec.voxel, spec.circle_tolerance, spec.thin_radius
                )
            )
        else:
            _, index, fit = best
            classes[index].add(to_model_frame(model.points, fit.pose))
    for known in classes:
        if known.views >= _CONSENSUS_FROM:
            known.require_support(2)
        known.thin_onto_surface(surface)
    return classes
