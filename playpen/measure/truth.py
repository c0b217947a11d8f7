"""Ground truth from the simulator's own record, for tests and accuracy reports only.

Nothing that learns or acts reads this module: it tells, for a trace, which
laser rays truly hit the object in the playpen and at what range, by
intersecting each ray with the object's true footprint (a rectangle or a
circle at the laser's height). Grounding is measured against it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from playpen.config import Config
from playpen.rundir import true_robot_pose
from sim.specs import BoxSpec

__all__ = ["ObjectTruth", "object_truth", "true_robot_pose"]


@dataclass(frozen=True, eq=False)
class ObjectTruth:
    """Per frame: true ranges to the object per ray (inf where a ray misses it)."""

    ranges: np.ndarray  # frames x rays
    angles: np.ndarray

    @property
    def visible(self) -> np.ndarray:
        """Frames x rays: the ray's first hit is the object."""
        return np.isfinite(self.ranges)

    @property
    def rays(self) -> np.ndarray:
        """Rays per frame that hit the object."""
        return self.visible.sum(axis=1)

    @property
    def min_distance(self) -> np.ndarray:
        """True closest range among the object's rays (NaN when out of view)."""
        with np.errstate(invalid="ignore"):
            out = self.ranges.min(axis=1)
        return np.where(np.isfinite(out), out, np.nan)

    @property
    def mean_bearing(self) -> np.ndarray:
        """Mean angle of the rays that hit the object (NaN when out of view)."""
        count = self.rays
        total = (self.visible * self.angles[None, :]).sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(count > 0, total / count, np.nan)


def _ray_box(ox, oy, dx, dy, hx, hy):
    """Entry distance of rays (in the box frame) into an axis-aligned box, inf if none."""
    with np.errstate(divide="ignore", invalid="ignore"):
        tx1, tx2 = (-hx - ox) / dx, (hx - ox) / dx
        ty1, ty2 = (-hy - oy) / dy, (hy - oy) / dy
    near = np.maximum(np.minimum(tx1, tx2), np.minimum(ty1, ty2))
    far = np.minimum(np.maximum(tx1, tx2), np.maximum(ty1, ty2))
    hit = (far >= near) & (far > 0)
    return np.where(hit, np.maximum(near, 0.0), np.inf)


def _ray_circle(ox, oy, dx, dy, radius):
    b = ox * dx + oy * dy
    c = ox * ox + oy * oy - radius * radius
    disc = b * b - c
    with np.errstate(invalid="ignore"):
        t = -b - np.sqrt(disc)
    return np.where((disc >= 0) & (t > 0), t, np.inf)


def object_truth(config: Config, trace: dict[str, np.ndarray]) -> ObjectTruth:
    """Which rays of each frame hit the object in the playpen, and at what range."""
    angles = trace["angles"]
    pose = true_robot_pose(trace)
    obj = trace["truth_object_pose"]
    heading = angles[None, :] + pose[:, 2:3]
    out = np.full((len(pose), len(angles)), np.inf)
    for oid, name in enumerate(trace["object_names"]):
        rows = np.flatnonzero(trace["object_id"] == oid)
        if rows.size == 0:
            continue
        spec = config.objects.get(str(name))
        # ray origin and direction in the object's frame
        c, s = np.cos(obj[rows, 2])[:, None], np.sin(obj[rows, 2])[:, None]
        rx = (pose[rows, 0] - obj[rows, 0])[:, None]
        ry = (pose[rows, 1] - obj[rows, 1])[:, None]
        ox, oy = c * rx + s * ry, -s * rx + c * ry
        wx, wy = np.cos(heading[rows]), np.sin(heading[rows])
        dx, dy = c * wx + s * wy, -s * wx + c * wy
        if isinstance(spec, BoxSpec):
            t = _ray_box(ox, oy, dx, dy, spec.length / 2, spec.width / 2)
        else:
            t = _ray_circle(ox, oy, dx, dy, spec.radius)
        out[rows] = np.where(t <= config.laser.max_range, t, np.inf)
    return ObjectTruth(ranges=out, angles=angles)
