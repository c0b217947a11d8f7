"""Two-dimensional scan registration: point-to-line ICP against a shape model.

The model is a point set with unit normals. Each iteration pairs every scan
point with its nearest model point, drops pairs farther apart than a pairing
distance, and solves the linearised point-to-line least squares problem for
a small rotation and translation (damped; and, when asked to ``hold``, with
the translation kept across the faces when the pairs pin nothing along
them, so that sliding along a single flat face stays where the initial
guess put it, see :func:`register`). Poses are ``(theta, tx, ty)`` taking
model coordinates to map coordinates: ``p_map = R(theta) p_model + t``.

The iterations run in one function compiled by numba (:func:`_iterate`):
registration is most of grounding's time, and with ~50 scan points and a
few hundred model points the cost of numpy's calls on small arrays, not the
arithmetic, was most of it. The nearest model point is found by visiting
the model's points outwards in x from the scan point and stopping on each
side where the x distance alone is past the nearest found (:func:`_nearest`:
exact, as the k-d tree was, and the same point a visit of every point
finds), and the normal equations are accumulated point by point. Four times faster
than the numpy version; the poses agree with it to rounding (the sums are
taken in another order), which is not bit for bit (see
``docs/decisions.md``, "Where the time of a run goes").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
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
    init: tuple[float, float, float],
    iterations: int,
    max_pair: float,
    reach: float | None = None,
    hold: float = 0.0,
) -> Fit:
    """Register ``scan`` (map frame) to ``model`` (model frame), starting from ``init``.

    Pairs are sought within ``reach`` (default ``max_pair``), which sets how far
    off the initial guess may be; the fit is judged within ``max_pair``.

    ``hold``: in an iteration whose pairs' normals pin the position less than
    this (their scatter's eigenvalue ratio, as :attr:`Fit.constraint`), the
    translation moves only across the faces, along the normals' main
    direction, and keeps its component along them from the initial guess.
    Damping alone does not hold it there: a face seen alone with the corner
    of the next face in reach pairs one or two points with that face, and
    those few pairs, not the face, then set the position along the face
    (the box read 3-7 cm off from one frame to the next while it stood
    still). 0: no hold.
    """
    reach = max_pair if reach is None else reach
    points = np.ascontiguousarray(scan, dtype=float)
    if len(points) == 0:
        raise ValueError("scan: expected at least one point to register")
    # work with the map-to-model transform g, then report its inverse
    g = inverse(init)
    out = _iterate(
        points,
        np.ascontiguousarray(model, dtype=float),
        np.ascontiguousarray(normals, dtype=float),
        g[0],
        g[1],
        g[2],
        int(iterations),
        float(max_pair),
        float(reach),
        _DAMPING,
        float(hold),
    )
    g0, g1, g2, score, near, squares, e00, e01, e11 = out
    if near > 0:
        rms = math.sqrt(squares / near)
        low, high = _eigenvalues(e00, e01, e11)  # of the inliers' normal scatter
        constraint = max(low, 0.0) / high if high > 0 else 0.0
    else:
        rms, constraint = math.inf, 0.0
    theta, tx, ty = inverse((g0, g1, g2))
    return Fit(
        theta=math.remainder(theta, 2 * math.pi),
        tx=tx,
        ty=ty,
        score=score,
        inliers=near / len(points),
        rms=rms,
        constraint=constraint,
    )


@njit(cache=True)
def _by_x(model: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The model's point indices in order of x, and their x's (for :func:`_nearest`)."""
    order = np.argsort(model[:, 0])
    xs = np.empty(order.shape[0])
    for k in range(order.shape[0]):
        xs[k] = model[order[k], 0]
    return order, xs


@njit(cache=True)
def _nearest(
    x: float, y: float, model: np.ndarray, order: np.ndarray, xs: np.ndarray, bound: float
) -> tuple[int, float]:
    """The model point nearest (x, y) with squared distance below ``bound``: (index, d2);
    (-1, bound) when there is none. Of equally near points, the lowest index.

    The points are visited outwards in x from ``x`` (``order``, ``xs``:
    :func:`_by_x`), and each side stops where the x distance alone is past the
    nearest found so far, so the answer is the one a visit of every point gives."""
    best = bound
    found = -1
    start = np.searchsorted(xs, x)
    for side in range(2):
        k = start if side == 0 else start - 1
        while 0 <= k < xs.shape[0]:
            j = order[k]
            dx = x - model[j, 0]
            dxx = dx * dx
            if dxx > best:
                break
            dy = y - model[j, 1]
            d2 = dxx + dy * dy
            if d2 < best or (d2 == best and found >= 0 and j < found):
                best = d2
                found = j
            k += 1 if side == 0 else -1
    return found, best


@njit(cache=True)
def _iterate(scan, model, normals, g0, g1, g2, iterations, max_pair, reach, damping, hold):
    """The ICP iterations from the map-to-model transform (g0, g1, g2), then the fit's
    figures: (g0, g1, g2, score, inliers, sum of inliers' squared distances, and the
    inliers' normal scatter e00, e01, e11). ``hold``: see :func:`register`."""
    n = scan.shape[0]
    reach2 = reach * reach
    order, xs = _by_x(model)
    for _ in range(iterations):
        c, s = math.cos(g0), math.sin(g0)
        a00 = a01 = a02 = a11 = a12 = a22 = 0.0
        b0 = b1 = b2 = 0.0
        k = 0
        for i in range(n):
            x = scan[i, 0] * c - scan[i, 1] * s + g1
            y = scan[i, 0] * s + scan[i, 1] * c + g2
            j, _ = _nearest(x, y, model, order, xs, reach2)
            if j < 0:
                continue
            k += 1
            n0, n1 = normals[j, 0], normals[j, 1]
            residual = (x - model[j, 0]) * n0 + (y - model[j, 1]) * n1
            turn = n1 * x - n0 * y
            a00 += turn * turn
            a01 += turn * n0
            a02 += turn * n1
            a11 += n0 * n0
            a12 += n0 * n1
            a22 += n1 * n1
            b0 -= turn * residual
            b1 -= n0 * residual
            b2 -= n1 * residual
        if k < 3:
            break
        low, high = _eigenvalues(a11, a12, a22)  # of the pairs' normal scatter
        if hold > 0.0 and low < high and low < hold * high:
            # the pairs pin the position only across the faces: move along their main normal
            v0, v1 = _main_axis(a11, a12, a22, high)
            s0, u = _solve2(a00, a01 * v0 + a02 * v1, high, b0, b1 * v0 + b2 * v1, damping * k)
            s1, s2 = u * v0, u * v1
        else:
            s0, s1, s2 = _solve3(a00, a01, a02, a11, a12, a22, b0, b1, b2, damping * k)
        g0, g1, g2 = _compose((s0, s1, s2), (g0, g1, g2))
        if abs(s0) < 1e-4 and math.hypot(s1, s2) < 1e-4:
            break
    c, s = math.cos(g0), math.sin(g0)
    score = 0.0
    near = 0
    squares = 0.0
    e00 = e01 = e11 = 0.0
    for i in range(n):
        x = scan[i, 0] * c - scan[i, 1] * s + g1
        y = scan[i, 0] * s + scan[i, 1] * c + g2
        j, d2 = _nearest(x, y, model, order, xs, np.inf)
        d = math.sqrt(d2)
        score += min(d, max_pair)
        if d < max_pair:
            near += 1
            squares += d2
            n0, n1 = normals[j, 0], normals[j, 1]
            e00 += n0 * n0
            e01 += n0 * n1
            e11 += n1 * n1
    return g0, g1, g2, score / n, near, squares, e00, e01, e11


@njit(cache=True)
def _eigenvalues(a: float, b: float, c: float) -> tuple[float, float]:
    """The eigenvalues (low, high) of the symmetric matrix [[a, b], [b, c]]."""
    mean, spread = (a + c) / 2, math.hypot((a - c) / 2, b)
    return mean - spread, mean + spread


@njit(cache=True)
def _main_axis(a11: float, a12: float, a22: float, high: float) -> tuple[float, float]:
    """The unit eigenvector of [[a11, a12], [a12, a22]] for its eigenvalue ``high``."""
    if abs(a12) > 1e-12:
        v0, v1 = a12, high - a11
    elif a11 >= a22:
        v0, v1 = 1.0, 0.0
    else:
        v0, v1 = 0.0, 1.0
    norm = math.hypot(v0, v1)
    return v0 / norm, v1 / norm


@njit(cache=True)
def _solve2(
    a00: float, a01: float, a11: float, b0: float, b1: float, damping: float
) -> tuple[float, float]:
    """Solve the damped symmetric 2 x 2 system."""
    a00 += damping
    a11 += damping
    det = a00 * a11 - a01 * a01
    if det == 0.0:
        return (0.0, 0.0)
    return ((a11 * b0 - a01 * b1) / det, (a00 * b1 - a01 * b0) / det)


@njit(cache=True)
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
    """Solve the damped symmetric 3 x 3 system by Cramer's rule."""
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


@njit(cache=True)
def _compose(
    a: tuple[float, float, float], b: tuple[float, float, float]
) -> tuple[float, float, float]:
    """The pose ``a`` after ``b``."""
    ta, xa, ya = a
    tb, xb, yb = b
    c, s = math.cos(ta), math.sin(ta)
    return (ta + tb, c * xb - s * yb + xa, s * xb + c * yb + ya)
