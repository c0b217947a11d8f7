"""The static background: an occupancy grid of space seen vacant.

Each ray is evidence that the space along it is free, up to ``free_margin``
short of its return, and that the cell of its return is occupied. A cell is
*seen vacant* once it has at least ``min_free`` free observations and at
least ``vacancy_ratio`` times as many free as occupied ones. Walls are hit
every time they are seen and never seen through, so they are never vacant;
the floor of the playpen is seen through whenever the object stands
elsewhere. A return landing in a cell seen vacant is therefore non-static:
something moved into space that was empty (paper, Figure 1b).

The grid is built from the robot's own scans (every ``map_stride``-th frame of
a trace); its extent is the bounding box of what those scans reached. The
same scans give the laser's range noise (:func:`grounding.noise.range_noise`),
which the grid keeps: the free margin and the guard around static cells
follow it, and so do the grounder's noise-bound thresholds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numba import njit
from scipy import ndimage

from grounding.noise import follow_noise, guard_cells, range_noise
from grounding.scans import check_scans, returns_mask
from grounding.specs import GroundingSpec

__all__ = ["OccupancyGrid"]


@dataclass(frozen=True, eq=False)
class OccupancyGrid:
    """Free and hit counts per cell; ``origin`` is the map position of cell (0, 0)'s corner.

    ``range_noise`` is the range noise (m) measured from the scans the grid was
    built from (0: unknown, the configured thresholds stand); ``noise_z`` how
    many of its standard deviations a noisy return may land off its surface.
    ``hit_sums`` (rows x columns x 2) sums the map positions of the returns in
    each cell, so that :meth:`surface` can say where in a cell its surface
    lies (None for a grid stored before it was kept).
    """

    origin: tuple[float, float]
    cell: float
    free: np.ndarray
    hits: np.ndarray
    min_free: int
    vacancy_ratio: float
    range_noise: float = 0.0
    noise_z: float = 3.29
    hit_sums: np.ndarray | None = None

    @cached_property
    def vacant_cells(self) -> np.ndarray:
        """Boolean grid (rows = y, columns = x): cells seen vacant, with all neighbours
        within the guard (:func:`grounding.noise.guard_cells`; one cell on the default laser).

        The neighbours guard the edge of static surfaces: a noisy return from a
        wall can land in the cell just in front of it, which rays passing by
        have seen free; requiring the whole block (3 x 3 for a guard of one
        cell) keeps it static.
        """
        seen = (self.free >= self.min_free) & (self.free >= self.vacancy_ratio * self.hits)
        side = 2 * guard_cells(self.range_noise, self.cell, self.noise_z) + 1
        return ndimage.binary_erosion(seen, structure=np.ones((side, side), dtype=bool))

    def surface(self, min_hits: int) -> np.ndarray:
        """The static background's surface (n x 2): the mean return of each cell hit at
        least ``min_hits`` times and not seen vacant (empty without ``hit_sums``).

        Along a wall that mean lies on the wall to within the noise over the
        hits, far finer than the cell: what the robot localises against
        (:mod:`grounding.localise`).
        """
        return self.surface_hits(min_hits)[0]

    def surface_hits(self, min_hits: int) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`surface`, and the hits of each of its cells (the weight of its mean)."""
        if self.hit_sums is None:
            return np.empty((0, 2)), np.empty(0)
        keep = (self.hits >= min_hits) & ~self.vacant_cells
        hits = self.hits[keep]
        return self.hit_sums[keep] / hits[:, None], hits.astype(float)

    def cells_of(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(row, column, inside) of each map point; ``inside`` is False off the grid."""
        col = np.floor((points[:, 0] - self.origin[0]) / self.cell).astype(np.int64)
        row = np.floor((points[:, 1] - self.origin[1]) / self.cell).astype(np.int64)
        rows, cols = self.free.shape
        inside = (row >= 0) & (row < rows) & (col >= 0) & (col < cols)
        return np.where(inside, row, 0), np.where(inside, col, 0), inside

    def blocks(self, start: np.ndarray, heading: float, reach: float) -> bool:
        """Whether a ray from map point ``start`` along ``heading`` meets, within ``reach``,
        a cell the background was hit in and never seen vacant: a ray there that
        returned nothing was dropped, not sent into empty space."""
        steps = np.arange(0.5 * self.cell, reach, 0.5 * self.cell)
        points = start[None, :2] + steps[:, None] * np.array([np.cos(heading), np.sin(heading)])
        row, col, inside = self.cells_of(points)
        static = (self.hits[row, col] > 0) & ~self.vacant_cells[row, col]
        return bool((inside & static).any())

    def vacant(self, points: np.ndarray) -> np.ndarray:
        """True for each map point that lies in space seen vacant (off the grid: False)."""
        row, col, inside = self.cells_of(points)
        return inside & self.vacant_cells[row, col]

    @classmethod
    def build(
        cls,
        ranges: np.ndarray,
        angles: np.ndarray,
        poses: np.ndarray,
        max_range: float,
        spec: GroundingSpec,
    ) -> OccupancyGrid:
        """Accumulate the evidence of every ``spec.map_stride``-th scan, and measure
        the range noise on them; the free margin follows the noise."""
        ranges = np.asarray(ranges, dtype=float)
        angles = np.asarray(angles, dtype=float)
        poses = np.asarray(poses, dtype=float)
        check_scans(ranges, angles, poses)
        ranges = ranges[:: spec.map_stride]
        poses = poses[:: spec.map_stride]
        noise = range_noise(ranges, max_range)
        spec = follow_noise(spec, noise)
        hit = returns_mask(ranges, max_range)
        reach = np.where(
            np.isnan(ranges), 0.0, np.minimum(np.nan_to_num(ranges, posinf=max_range), max_range)
        )
        heading = angles[None, :] + poses[:, 2:3]
        cos, sin = np.cos(heading), np.sin(heading)
        ends_x = poses[:, 0:1] + reach * cos
        ends_y = poses[:, 1:2] + reach * sin
        cell = spec.cell
        low = np.array([min(ends_x.min(), poses[:, 0].min()), min(ends_y.min(), poses[:, 1].min())])
        high = np.array(
            [max(ends_x.max(), poses[:, 0].max()), max(ends_y.max(), poses[:, 1].max())]
        )
        origin = low - 2 * cell
        shape = (
            int(np.ceil((high[1] - origin[1]) / cell)) + 3,
            int(np.ceil((high[0] - origin[0]) / cell)) + 3,
        )
        free = np.zeros(shape[0] * shape[1], dtype=np.int64)
        hits = np.zeros_like(free)
        samples = np.arange(0.0, max_range, cell / 2)
        _carve_free(
            np.ascontiguousarray(poses[:, :2]),
            np.ascontiguousarray(cos),
            np.ascontiguousarray(sin),
            np.ascontiguousarray(reach - spec.free_margin),
            samples,
            float(origin[0]),
            float(origin[1]),
            float(cell),
            shape[1],
            free,
        )
        col = np.floor((ends_x[hit] - origin[0]) / cell).astype(np.int64)
        row = np.floor((ends_y[hit] - origin[1]) / cell).astype(np.int64)
        index = row * shape[1] + col
        hits += np.bincount(index, minlength=hits.size)
        sums = np.stack(
            [
                np.bincount(index, weights=ends[hit], minlength=hits.size)
                for ends in (ends_x, ends_y)
            ],
            axis=-1,
        )
        return cls(
            origin=(float(origin[0]), float(origin[1])),
            cell=cell,
            free=free.reshape(shape),
            hits=hits.reshape(shape),
            min_free=spec.min_free,
            vacancy_ratio=spec.vacancy_ratio,
            range_noise=noise,
            noise_z=spec.noise_z,
            hit_sums=sums.reshape(*shape, 2),
        )


@njit(cache=True)
def _carve_free(start, cos, sin, limit, samples, ox, oy, cell, columns, free):
    """Count a free observation in the cell of every sample along every ray (``samples``
    from the robot, half a cell apart) that lies short of the ray's ``limit``: its
    return less the free margin. ``free`` (rows * columns) is added to in place.

    Compiled code checks no bounds: every sample lies between its ray's start and its
    return (or its reach), and the grid spans all of those with two cells to spare
    (:meth:`OccupancyGrid.build`; the poses are checked finite first)."""
    for i in range(start.shape[0]):
        x0, y0 = start[i, 0], start[i, 1]
        for j in range(cos.shape[1]):
            c, s, reach = cos[i, j], sin[i, j], limit[i, j]
            for along in samples:
                if not along < reach:
                    break
                col = math.floor(((x0 + along * c) - ox) / cell)
                row = math.floor(((y0 + along * s) - oy) / cell)
                free[row * columns + col] += 1
