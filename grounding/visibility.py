"""Whether a shape model, placed at a pose, agrees with what the laser saw around it.

Registration (:mod:`grounding.icp`) asks only that the image's points lie on
the model; it does not ask that the model's surface lie where the laser
looked. An image of a box's short face (0.28 m) fits anywhere along the
model's long face (0.36 m) just as well, with the centre 4 cm too near and
up to 4 cm along the face; on seed 0's exploration, 16 % of the bin's
positions were 3 to 7 cm off so, nearly all seen from the short face's side.
Such a pose is contradicted by the scan: where the misplaced model puts the
rest of its long face, the rays beside the image passed on to the wall.

:class:`Sight` is one scan as the robot took it (its pose, ranges and ray
angles), and :meth:`Sight.seen_through` counts the rays along which the
laser measured farther than the model's nearest surface on that ray, by more
than a margin: the laser passed through where the model says something
stands. A pose the laser saw through on ``see_through_rays`` or more rays is
not the object's (:class:`grounding.specs.GroundingSpec`). On seed 0's
exploration, a margin of 8 cm and 4 rays flagged 88 % of the bin's positions
that were more than 3 cm off, and 2.6 % of the others. Those rays now have to
be one stretch (:meth:`Sight.stretches`): a class model a centimetre longer
than the bin at each end, at the right pose, is passed on a few rays beside
each end, and counted together they rejected it (the change and its
measurements: ``docs/decisions.md``, "Seen through on one stretch").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from grounding.scans import returns_mask

__all__ = ["Sight"]


@dataclass(frozen=True, eq=False)
class Sight:
    """One scan as the robot took it: from ``pose`` (x, y, yaw in the map), its
    ``ranges`` along rays at ``angles`` (rad from the heading, evenly spaced),
    returns no farther than ``max_range``."""

    pose: np.ndarray
    ranges: np.ndarray
    angles: np.ndarray
    max_range: float

    @property
    def step(self) -> float:
        """The angle between neighbouring rays (rad)."""
        count = len(self.angles)
        return float(self.angles[-1] - self.angles[0]) / (count - 1) if count > 1 else 0.0

    def seen_through(self, points: np.ndarray, margin: float) -> int:
        """How many rays passed more than ``margin`` beyond the nearest of ``points``
        (map frame, n x 2) on them: the laser saw through where they stand.

        A point belongs to the ray nearest its bearing; a ray with no point is not
        counted, nor a point beyond the laser's reach. A ray with no return
        passed through everything in reach.
        """
        return sum(len(stretch) for stretch in self.stretches(points, margin))

    def stretches(self, points: np.ndarray, margin: float) -> list[np.ndarray]:
        """The rays that passed more than ``margin`` beyond the nearest of ``points``
        (:meth:`seen_through`), cut into stretches: runs of them that no ray meeting a point
        the laser did not pass parts (a ray meeting no point parts nothing). For each
        stretch, the range of the nearest point on each of its rays (times :attr:`step`,
        the width of the surface the laser saw through on that ray). A model a little
        longer than its object, at the right pose, is passed beside each end: two
        short stretches, not one long one."""
        if len(self.angles) < 2 or len(points) == 0:
            return []
        nearest = self._nearest(points)
        held = np.flatnonzero(np.isfinite(nearest))  # the rays that meet a point
        through = self._through(nearest, margin)[held]
        # number the runs of passed rays among the rays that meet a point
        run = np.cumsum(np.r_[True, through[1:] != through[:-1]])
        return [nearest[held[through & (run == k)]] for k in np.unique(run[through])]

    def _nearest(self, points: np.ndarray) -> np.ndarray:
        """Per ray, the distance of the nearest of ``points`` on it (inf: none)."""
        angles = self.angles
        count = len(angles)
        x, y, yaw = (float(v) for v in self.pose[:3])
        dx, dy = points[:, 0] - x, points[:, 1] - y
        distance = np.hypot(dx, dy)
        bearing = np.remainder(np.arctan2(dy, dx) - yaw + np.pi, 2 * np.pi) - np.pi
        ray = np.rint((bearing - angles[0]) / self.step).astype(np.int64)
        keep = (ray >= 0) & (ray < count) & (distance < self.max_range)
        nearest = np.full(count, np.inf)
        np.minimum.at(nearest, ray[keep], distance[keep])
        return nearest

    def _through(self, nearest: np.ndarray, margin: float) -> np.ndarray:
        """Per ray, whether it passed more than ``margin`` beyond ``nearest``."""
        measured = np.where(returns_mask(self.ranges, self.max_range), self.ranges, np.inf)
        return np.isfinite(nearest) & (measured > nearest + margin)
