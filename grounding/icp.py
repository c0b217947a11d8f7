"""Two-dimensional scan registration: point-to-line ICP against a shape model.

The model is a point set with unit normals, held in a scipy ``cKDTree``. Each
iteration pairs every scan point with its nearest model point, drops pairs
farther apart than ``max_pair``, and solves the linearised point-to-line least
squares problem for a small rotation and translation (damped, so a direction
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
    hide a misfit behind its meaningless normals, as point to line could). ``constraint`` is the ratio of the smallest to the
    largest eigenvalue of the translational normal matrix: near 0 when the scan
    shows a single flat face, so that sliding along it changes nothing; near
    1 when faces in two directions (or an arc) pin the position down.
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
    return np.column_stack(
        (c * points[:, 0] - s * points[:, 1] + tx, s * points[:, 0] + c * points[:, 1] + ty)
    )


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
) -> Fit:
    """Register ``scan`` (map frame) to ``model`` (model frame), starting from ``init``."""
    # work with the map-to-model transform g, then report its inverse
    g = inverse(init)
    for _ in range(iterations):
        moved = transform(scan, g)
        dist, idx = tree.query(moved, distance_upper_bound=max_pair)
        keep = np.isfinite(dist)
        if keep.sum() < 3:
            break
        p = moved[keep]
        q = model[idx[keep]]
        n = normals[idx[keep]]
        residual = np.einsum("ij,ij->i", p - q, n)
        jac = np.column_stack((n[:, 1] * p[:, 0] - n[:, 0] * p[:, 1], n[:, 0], n[:, 1]))
        lhs = jac.T @ jac + _DAMPING * np.eye(3) * len(p)
        step = np.linalg.solve(lhs, -jac.T @ residual)
        g = _compose((float(step[0]), float(step[1]), float(step[2])), g)
        if abs(step[0]) < 1e-5 and math.hypot(step[1], step[2]) < 1e-5:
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


def _compose(
    a: tuple[float, float, float], b: tuple[float, float, float]
) -> tuple[float, float, float]:
    """The pose ``a`` after ``b``."""
    ta, xa, ya = a
    tb, xb, yb = b
    c, s = math.cos(ta), math.sin(ta)
    return (ta + tb, c * xb - s * yb + xa, s * xb + c * yb + ya)
