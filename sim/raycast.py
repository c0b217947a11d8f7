"""The laser's plane cast in closed form: rays against the outlines where solids cut it.

A planar laser sees, of every solid, only where the solid cuts the laser's
horizontal plane. For the playpen's solids that cut has a closed form: a box
in any orientation cuts a convex polygon (:func:`box_section`), an upright
cylinder a circle. :func:`cast` then meets a fan of rays with those outlines
in a few array operations, where pybullet's ray test runs a convex cast per
ray and body (about a millisecond for 180 rays of 4 m, more than the physics
of a frame). :class:`sim.world.World` uses it when ``laser.cast`` is
``"exact"``; a cylinder tilted beyond :data:`UPRIGHT_COS` has no such outline
here, and the world casts that scan with pybullet's ray test instead.

The two casts agree on flat faces and differ at edges: pybullet rounds every
convex shape's edges by its collision margin (4 cm by default), this cast
keeps them sharp, as the solids are specified. Only rays that enter a
solid count (a ray starting inside one passes out of it unseen), as in
pybullet.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["UPRIGHT_COS", "box_section", "cast", "circle_hits", "edges_of", "polygon_hits"]

UPRIGHT_COS = math.cos(math.radians(2.0))
"""A cylinder whose axis is within 2 degrees of vertical cuts the plane as a circle (its
true cut, an ellipse, is then at most 0.06 % longer across)."""

_CORNERS = np.array([(sx, sy, sz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
_EDGES = np.array(
    [(i, j) for i in range(8) for j in range(i + 1, 8) if np.sum(_CORNERS[i] != _CORNERS[j]) == 1]
)


def box_section(
    centre: np.ndarray, rotation: np.ndarray, half: np.ndarray, z: float
) -> np.ndarray | None:
    """Where a box cuts the plane at height ``z``: its corners (k x 2, counter-clockwise),
    or None when it does not reach the plane (or only touches it).

    ``rotation`` is the box's 3 x 3 rotation matrix, ``half`` its half extents."""
    corners = centre + (_CORNERS * half) @ rotation.T
    heights = corners[:, 2] - z
    a, b = heights[_EDGES[:, 0]], heights[_EDGES[:, 1]]
    crossing = (a < 0) != (b < 0)
    if np.count_nonzero(crossing) < 3:
        return None
    i, j = _EDGES[crossing, 0], _EDGES[crossing, 1]
    share = (heights[i] / (heights[i] - heights[j]))[:, None]
    points = corners[i, :2] + share * (corners[j, :2] - corners[i, :2])
    middle = points.mean(axis=0)
    order = np.argsort(np.arctan2(points[:, 1] - middle[1], points[:, 0] - middle[0]))
    return points[order]


def edges_of(polygons: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The edges of convex polygons (counter-clockwise corners) as (first corners,
    corner-to-corner vectors), each m x 2, all polygons' edges together."""
    if not polygons:
        return np.empty((0, 2)), np.empty((0, 2))
    firsts = np.concatenate(polygons)
    return firsts, np.concatenate([np.roll(p, -1, axis=0) - p for p in polygons])


def polygon_hits(
    origin: np.ndarray,
    directions: np.ndarray,
    firsts: np.ndarray,
    edges: np.ndarray,
    start: float,
) -> np.ndarray:
    """Distance along each ray (unit ``directions``, n x 2) from ``origin`` to where it
    first enters a convex polygon through one of the ``edges`` (:func:`edges_of`), inf
    where it enters none, or only nearer than ``start``."""
    if len(edges) == 0:
        return np.full(len(directions), np.inf)
    w = firsts - origin  # m x 2
    ex, ey = edges[:, 0], edges[:, 1]
    dx, dy = directions[:, :1], directions[:, 1:]
    # cross(d, e), n x m: also d . n for the edge's outward normal n = (ey, -ex), so a ray
    # enters through the edges where it is negative
    denom = dx * ey - dy * ex
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[:, 0] * ey - w[:, 1] * ex) / denom  # cross(w, e) / cross(d, e)
        s = (w[:, 0] * dy - w[:, 1] * dx) / denom
    ok = (denom < 0) & (s >= 0) & (s <= 1) & (t >= start)
    return np.where(ok, t, np.inf).min(axis=1)


def circle_hits(
    origin: np.ndarray, directions: np.ndarray, centre: np.ndarray, radius: float, start: float
) -> np.ndarray:
    """Distance along each ray to where it enters the circle, inf where it does not (or
    enters nearer than ``start``; a ray from inside the circle never enters it)."""
    f = origin - centre
    b = directions @ f
    c = f @ f - radius * radius
    disc = b * b - c
    with np.errstate(invalid="ignore"):
        t = -b - np.sqrt(disc)
    ok = (disc >= 0) & (t >= start) & (c > 0)
    return np.where(ok, t, np.inf)


def cast(
    origin: np.ndarray,
    directions: np.ndarray,
    edges: tuple[np.ndarray, np.ndarray],
    circles: list[tuple[np.ndarray, float]],
    start: float,
) -> np.ndarray:
    """The nearest entry of each ray into any of the outlines (polygons as their
    :func:`edges_of`, circles as (centre, radius)), inf where none."""
    nearest = polygon_hits(origin, directions, *edges, start)
    for centre, radius in circles:
        np.minimum(nearest, circle_hits(origin, directions, centre, radius, start), out=nearest)
    return nearest
