"""Two-dimensional scan registration: point-to-line ICP against a shape model.

The model is a point set with unit normals, held in a scipy ``cKDTree``. Each
iteration pairs every scan point with its nearest model point, drops pairs
farther apart than a pairing distance, and solves the linearised
point-to-line least squares problem for a small rotation and translation (damped, so a direction
the scan does not constrain, such as sliding along a single flat face, stays
where the initial guess put it). Poses are ``(theta, tx, ty)`` taking model
coordinates to map coordinates: ``p_map = R(theta) p_model + t``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

__all__ = ["Fit", "estimate_normals", "register", "transform"]

_DAMPING = 1e-4


@dataclass(frozen=True)
class Fit:
    """A registration: the pose, and how well the scan fits the model there.

    ``score`` is the mean distance from each scan point to its nearest model
    point, each capped at ``max_pair`` (so points the model cannot explain
    count fully); ``inliers`` is the fraction of scan points within
    ``max_pair`` of the model, and ``rms`` their RMS distance to the nearest
    model point (point to point: a model smeared by bad registrations cannot
    hide a misfit behind its meaningless normals, as point to line could).
    ``constraint`` is the ratio of the smallest to the largest eigenvalue of
    the normals' scatter matrix: near 0 when the scan shows a single flat
    face, so that sliding along it changes nothing; near 1 when faces in two
    directions (or an arc) pin the position down.
    """

    theta: float
    tx: float
    ty: float
    score: float
    inliers: float
    rms: float
    constraint: float = 0.0

    @property
    def pose(self) -> tuple[float, float, float]:
        """``(theta, tx, ty)``."""
        return (self.theta, self.tx, self.ty)


def transform(points: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
    """Apply ``pose`` (model to map) to ``points`` (n x 2)."""
    theta, tx, ty = pose
    c, s = math.cos(theta), math.sin(theta)
    return points @ np.array([[c, s], [-s, c]]) + np.array([tx, ty])


def inverse(pose: tuple[float, float, float]) -> tuple[float, float, float]:
    """The pose that undoes ``pose``."""
    theta, tx, ty = pose
    c, s = math.cos(theta), math.sin(theta)
    return (-theta, -(c * tx + s * ty), -(-s * tx + c * ty))


def estimate_normals(points: np.ndarray, tree: cKDTree, k: int = 6) -> np.ndarray:
    """Unit normals from the principal axes of each point's ``k`` nearest neighbours."""
    k = min(k, len(points))
    _, idx = tree.query(points, k=k)
    idx = np.asarray(idx).reshape(len(points), k)
    nbrs = points[idx]
    centred = nbrs - nbrs.mean(axis=1, keepdims=True)
    cov = np.einsum("nki,nkj->nij", centred, centred)
    _, vecs = np.linalg.eigh(cov)
    return vecs[:, :, 0]  # eigenvector of the smallest eigenvalue


def register(
    scan: np.ndarray,
    model: np.ndarray,
    normals: np.ndarray,
    tree: cKDTree,
    init: tuple[float, float, float],
    iterations: int,
    max_pair: float,
    reach: float | None = None,
) -> Fit:
    """Register ``scan`` (map frame) to ``model`` (model frame), starting from ``init``.

    Pairs are sought within ``reach`` (default ``max_pair``), which sets how far
    off the initial guess may be; the fit is judged within ``max_pair``.
    """
    reach = max_pair if reach is None else reach
    # work with the map-to-model transform g, then report its inverse
    g = inverse(init)
    for _ in range(iterations):
        moved = transform(scan, g)
        dist, idx = tree.query(moved, distance_upper_bound=reach)
        keep = dist < math.inf
        if np.count_nonzero(keep) < 3:
            break
        p = moved[keep]
        sel = idx[keep]
        n = normals[sel]
        n0, n1 = n[:, 0], n[:, 1]
        residual = (p[:, 0] - model[sel, 0]) * n0 + (p[:, 1] - model[sel, 1]) * n1
        turn = n1 * p[:, 0] - n0 * p[:, 1]
        step = _solve3(
            float(turn @ turn),
            float(turn @ n0),
            float(turn @ n1),
            float(n0 @ n0),
            float(n0 @ n1),
            float(n1 @ n1),
            -float(turn @ residual),
            -float(n0 @ residual),
            -float(n1 @ residual),
            _DAMPING * len(p),
        )
        g = _compose(step, g)
        if abs(step[0]) < 1e-4 and math.hypot(step[1], step[2]) < 1e-4:
            break
    moved = transform(scan, g)
    dist, idx = tree.query(moved)
    near = dist < max_pair
    if near.any():
        rms = float(np.sqrt(np.mean(dist[near] ** 2)))
        n = normals[idx[near]]
        eig = np.linalg.eigvalsh(n.T @ n)
        constraint = float(eig[0] / eig[1]) if eig[1] > 0 else 0.0
    else:
        rms, constraint = math.inf, 0.0
    theta, tx, ty = inverse(g)
    return Fit(
        theta=math.remainder(theta, 2 * math.pi),
        tx=tx,
        ty=ty,
        score=float(np.minimum(dist, max_pair).mean()),
        inliers=float(near.mean()),
        rms=rms,
        constraint=constraint,
    )


def _solve3(
    a00: float,
    a01: float,
    a02: float,
    a11: float,
    a12: float,
    a22: float,
    b0: float,
    b1: float,
    b2: float,
    damping: float,
) -> tuple[float, float, float]:
    """Solve the damped symmetric 3 x 3 system by Cramer's rule (no numpy overhead)."""
    a00 += damping
    a11 += damping
    a22 += damping
    c00 = a11 * a22 - a12 * a12
    c01 = a02 * a12 - a01 * a22
    c02 = a01 * a12 - a02 * a11
    det = a00 * c00 + a01 * c01 + a02 * c02
    if det == 0.0:
        return (0.0, 0.0, 0.0)
    c11 = a00 * a22 - a02 * a02
    c12 = a01 * a02 - a00 * a12
    c22 = a00 * a11 - a01 * a01
    return (
        (c00 * b0 + c01 * b1 + c02 * b2) / det,
        (c01 * b0 + c11 * b1 + c12 * b2) / det,
        (c02 * b0 + c12 * b1 + c22 * b2) / det,
    )


def _compose(
    a: tuple[float, float, float], b: tuple[float, float, float]
) -> tuple[float, float, float]:
    """The pose ``a`` after ``b``."""
    ta, xa, ya = a
    tb, xb, yb = b
    c, s = math.cos(ta), math.sin(ta)
    return (ta + tb, c * xb - s * yb + xa, s * xb + c * yb + ya)
