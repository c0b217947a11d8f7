"""Shape models: each object's points accumulated in its own frame.

A :class:`ShapeModel` keeps the points registered to it on a ``voxel`` grid,
averaging the points that fall in one voxel, so the model stays small and its
noise shrinks as views accumulate. Its *centre* is what ``object-position``
reports: the centre of the circle through the points when they lie on one
(a round object: any arc of it gives the same centre), else the centre of the
bounding box aligned with the surface's dominant directions (two faces of a
box already give the whole box). A model whose points lie on a circle is rotationally symmetric,
so no heading can be read from it: it reports ``symmetric``, and the object's
heading is a failure.

A noisy laser's points scatter across a band wider than a voxel, and voxel
means keep the band: such a model is *thinned* (``thin`` > 0, set from the
measured noise by :func:`grounding.noise.follow_noise`), each voxel mean
moved onto a parabola fitted to its neighbours, where the points are
densest, so a can's arc is a circle again and a box's faces lines. The
default laser's band (about 4 cm across, against 1 cm voxels) is kept in
the track models, which grow by tests tuned to it, but a finished class
model is thinned all the same (:meth:`ShapeModel.thin_onto_surface`): the
grounder tells classes apart by how near an image's points lie to each
model's points, and a model thick with its band has a point near almost
anything within it (see :func:`grounding.library.build_library`).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from grounding.icp import estimate_normals
from grounding.neighbours import neighbourhoods, weighted_means

__all__ = ["ShapeModel"]

_MIN_POINTS_FOR_SHAPE = 12
_THIN_PASSES = 2


class ShapeModel:
    """A growing point model of one object, in the object's own frame."""

    def __init__(
        self, points: np.ndarray, voxel: float, circle_tolerance: float, thin: float = 0.0
    ) -> None:
        self.voxel = voxel
        self.circle_tolerance = circle_tolerance
        self.thin = thin
        self._keys = np.empty(0, dtype=np.int64)
        self._sums = np.empty((0, 2))
        self._counts = np.empty(0)
        self._support = np.empty(0)
        self.views = 0
        self.consensus = 1
        self.add(points)

    # --- growing ---------------------------------------------------------

    def add(self, points: np.ndarray) -> None:
        """Merge ``points`` (model frame, n x 2) into the model."""
        cells = np.floor(points / self.voxel).astype(np.int64)
        keys = cells[:, 0] * 1_000_003 + cells[:, 1]
        all_keys = np.concatenate((self._keys, keys))
        all_sums = np.concatenate((self._sums, points))
        all_counts = np.concatenate((self._counts, np.ones(len(points))))
        unique, inverse = np.unique(all_keys, return_inverse=True)
        sums = np.zeros((len(unique), 2))
        np.add.at(sums, inverse, all_sums)
        support = np.zeros(len(unique))
        support[np.searchsorted(unique, self._keys)] += self._support
        support[np.searchsorted(unique, np.unique(keys))] += 1
        self._keys = unique
        self._sums = sums
        self._counts = np.bincount(inverse, weights=all_counts, minlength=len(unique))
        self._support = support
        self.views += 1
        self._cache: dict[str, object] = {}

    def require_support(self, views: int) -> None:
        """Keep only the voxels that at least ``views`` of the merged views touched.

        A class model is the union of its track models; one track whose
        registration slid along a face would stretch that face on its own.
        Asking for two tracks' agreement drops such lone excursions.
        """
        self.consensus = views
        self._cache = {}

    def thin_onto_surface(self, radius: float) -> None:
        """From now on draw the points onto the surface they scatter about, within
        ``radius`` (see :func:`_thinned`); a model thinned already keeps the larger.

        What the model has gathered is unchanged; only the points it reports
        (and its normals, circle and centre) are those of the surface.
        """
        if radius > self.thin:
            self.thin = radius
            self._cache = {}

    # --- its state, for storing ----------------------------------------

    def state(self) -> dict[str, np.ndarray]:
        """The arrays that make up the model (see :meth:`from_state`)."""
        scalars = [self.voxel, self.circle_tolerance, self.views, self.consensus]
        if self.thin > 0:
            scalars.append(self.thin)  # absent: not thinned (the default laser's models)
        return {
            "keys": self._keys.copy(),
            "sums": self._sums.copy(),
            "counts": self._counts.copy(),
            "support": self._support.copy(),
            "scalars": np.array(scalars, dtype=float),
        }

    @classmethod
    def from_state(cls, state: dict[str, np.ndarray]) -> ShapeModel:
        """The model whose :meth:`state` this is."""
        scalars = [float(v) for v in state["scalars"]]
        voxel, tolerance, views, consensus = scalars[:4]
        model = cls.__new__(cls)
        model.voxel = voxel
        model.circle_tolerance = tolerance
        model.thin = scalars[4] if len(scalars) > 4 else 0.0
        model._keys = np.asarray(state["keys"], dtype=np.int64)
        model._sums = np.asarray(state["sums"], dtype=float).reshape(-1, 2)
        model._counts = np.asarray(state["counts"], dtype=float)
        model._support = np.asarray(state["support"], dtype=float)
        model.views = int(views)
        model.consensus = int(consensus)
        model._cache = {}
        return model

    # --- what the model says --------------------------------------------

    @property
    def points(self) -> np.ndarray:
        """The model's points (voxel means), n x 2, in the model frame."""
        if "points" not in self._cache:
            keep = self._support >= self.consensus
            if keep.sum() < _MIN_POINTS_FOR_SHAPE:
                keep = np.ones(len(self._support), dtype=bool)
            points = self._sums[keep] / self._counts[keep, None]
            if self.thin > 0:
                points = _thinned(points, self._counts[keep], self.thin)
            self._cache["points"] = points
        return self._cache["points"]  # type: ignore[return-value]

    @property
    def tree(self) -> cKDTree:
        """A KD-tree over :attr:`points`."""
        if "tree" not in self._cache:
            self._cache["tree"] = cKDTree(self.points)
        return self._cache["tree"]  # type: ignore[return-value]

    @property
    def normals(self) -> np.ndarray:
        """Unit normals of :attr:`points`."""
        if "normals" not in self._cache:
            self._cache["normals"] = estimate_normals(self.points, self.tree)
        return self._cache["normals"]  # type: ignore[return-value]

    @property
    def circle(self) -> tuple[float, float, float] | None:
        """``(cx, cy, radius)`` when the points lie on a circle within tolerance, else None."""
        if "circle" not in self._cache:
            self._cache["circle"] = _fit_circle(self.points, self.circle_tolerance)
        return self._cache["circle"]  # type: ignore[return-value]

    @property
    def symmetric(self) -> bool:
        """Whether the model is round, so that it has no heading."""
        return self.circle is not None

    @property
    def centre(self) -> np.ndarray:
        """The object's centre in the model frame (see the module docstring)."""
        if "centre" not in self._cache:
            circle = self.circle
            if circle is not None:
                centre = np.array(circle[:2])
            else:
                centre = _aligned_box_centre(self.points, self.normals)
            self._cache["centre"] = centre
        return self._cache["centre"]  # type: ignore[return-value]

    @property
    def radius(self) -> float:
        """Mean distance of the points from the centre."""
        return float(np.linalg.norm(self.points - self.centre, axis=1).mean())

    @property
    def spread(self) -> float:
        """How far the model's farthest point from the centre stands out beyond its
        nearest (m): a box's corners beyond the middle of its near faces, about
        nothing for a round object."""
        reach = np.linalg.norm(self.points - self.centre, axis=1)
        return float(reach.max() - reach.min())


def _thinned(points: np.ndarray, weights: np.ndarray, radius: float) -> np.ndarray:
    """``points`` moved onto the surface they scatter about (moving least squares).

    Around each point, the ``weights``-weighted neighbours within ``radius``
    give a local frame (their centroid, and the direction of most spread as
    the tangent); a parabola across that frame, fitted to them by weighted
    least squares, is the surface there, and the point is moved onto it along
    the normal. Across a noisy surface points are densest on the surface
    itself, so a band of noisy voxel means is drawn back to a curve; the
    parabola keeps a curved surface (a can) from being flattened as a line
    would. Done twice, since the first pass starts from the band's edge. A
    point with fewer than two neighbours has no surface to be moved onto
    (a stray return), and is dropped.
    """
    if len(points) < 3:
        return points
    for _ in range(_THIN_PASSES):
        n = len(points)
        i, j = neighbourhoods(points, radius)
        w = weights[j]
        mean = weighted_means(points, weights, i, j)
        d = points[j] - mean[i]
        sxx = np.bincount(i, w * d[:, 0] * d[:, 0], n)
        sxy = np.bincount(i, w * d[:, 0] * d[:, 1], n)
        syy = np.bincount(i, w * d[:, 1] * d[:, 1], n)
        along = 0.5 * np.arctan2(2 * sxy, sxx - syy)
        tangent = np.column_stack((np.cos(along), np.sin(along)))
        normal = np.column_stack((-tangent[:, 1], tangent[:, 0]))
        s = np.einsum("ij,ij->i", d, tangent[i])  # neighbours in each point's frame
        u = np.einsum("ij,ij->i", d, normal[i])
        powers = np.stack([s**k for k in range(5)])
        moments = np.stack([np.bincount(i, w * powers[k], n) for k in range(5)], axis=1)
        gram = np.stack([moments[:, k : k + 3] for k in range(3)], axis=1)
        rhs = np.stack([np.bincount(i, w * powers[k] * u, n) for k in range(3)], axis=1)
        gram += 1e-12 * np.eye(3)
        coef = np.linalg.solve(gram, rhs[..., None])[..., 0]
        here = points - mean
        at = np.einsum("ij,ij->i", here, tangent)
        surface = coef[:, 0] + coef[:, 1] * at + coef[:, 2] * at * at
        points = mean + at[:, None] * tangent + surface[:, None] * normal
        held = np.bincount(i, minlength=n) >= 3  # fewer: no surface to move onto
        if held.sum() < 3:
            break  # too few points left for any surface: keep this pass's points
        points, weights = points[held], weights[held]
    return points


def _fit_circle(points: np.ndarray, tolerance: float) -> tuple[float, float, float] | None:
    """Algebraic (Kasa) circle fit; None unless the points lie on a circle.

    "Lie on a circle": the RMS radial residual is within ``tolerance`` and the
    radius is no larger than the points' own extent, which rules out a straight
    face (an almost flat arc of huge radius fits it just as well).
    """
    if len(points) < _MIN_POINTS_FOR_SHAPE:
        return None
    x, y = points[:, 0], points[:, 1]
    a = np.column_stack((x, y, np.ones_like(x)))
    b = -(x * x + y * y)
    (d, e, f), *_ = np.linalg.lstsq(a, b, rcond=None)
    cx, cy = -d / 2, -e / 2
    r2 = cx * cx + cy * cy - f
    if r2 <= 0:
        return None
    r = math.sqrt(r2)
    rms = float(np.sqrt(np.mean((np.hypot(x - cx, y - cy) - r) ** 2)))
    extent = float(np.ptp(points, axis=0).max())
    if rms > tolerance or r > extent:
        return None
    return (float(cx), float(cy), r)


def _aligned_box_centre(points: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Centre of the bounding box aligned with the surface's dominant directions.

    The directions are the mean of the normals' angles taken modulo 90 degrees
    (a box's faces all agree there), so two faces of a box already give the
    box's axes and the box that completes them.
    """
    angle = np.arctan2(normals[:, 1], normals[:, 0])
    axis = math.atan2(np.sin(4 * angle).sum(), np.cos(4 * angle).sum()) / 4
    c, s = math.cos(axis), math.sin(axis)
    rot = np.array([[c, s], [-s, c]])
    local = points @ rot.T
    mid = (local.min(axis=0) + local.max(axis=0)) / 2
    return mid @ rot
