"""Localisation: the robot's pose from its wheel odometry, corrected against the background.

Dead reckoning alone drifts: over a 5-minute exploration episode the pose the
wheel encoders give is off by tens of centimetres and tens of degrees (the
wheels slip on the floor, most of all when the robot pushes or turns). So
each scan is registered to a map of the static background, from the pose
odometry predicts, and the registered pose is the estimate.

**The map** (:class:`BackgroundMap`) is the mean point of the returns that
fell in each ``cell``-sized square, for squares hit at least ``min_hits``
times: along a wall, that mean lies on the wall to within the noise over the
hits, far finer than the cell. Each point gets a normal from its
neighbours; a lookup table of ``resolution`` gives each place its nearest
map point within ``reach``, so that pairing a scan point costs one lookup.

**Registration** is point-to-line ICP (``iterations`` of them) over the
lookup, pairs farther apart than ``max_pair`` left out. A registration
counts when at least ``min_inliers`` of the scan's points pair, and they pin
the position down in both directions (the smaller over the larger eigenvalue
of their normals' scatter at least ``min_constraint``: one flat wall alone
lets the robot slide along it); otherwise the prediction stands.

**What is near is left out.** Returns nearer the laser than ``near`` play no
part, neither in registration nor in the map: an object the robot pushes
moves with it, and registering to that object's own earlier returns holds
the estimate back by as much as the push moved it. On the default
exploration (seed 0) that was the whole of the error: with the near returns
in, 3 of 8 episodes drifted to 18-40 cm (p95), almost all of it while in
contact; with them out, 0.6 cm.

**Mapping and localising at once** (:func:`localise_episode` without a
map): the map is built as the robot goes, from the scans it has registered
(every scan at first, then every ``add_every``-th), and rebuilt at growing
intervals. Such a map is not only the static background: an object further
than ``near`` enters it too, and is not taken out when it moves (the
registration's ``max_pair`` and inlier share carry it). With a map learned
before (the grid's static surface), the pose is only registered.

**Where it starts.** The robot is told where it was set down, as an
operator gives a localiser its initial pose: a square room looks the same
from four sides, so a scan alone could not tell which wall is which. Without
a map that pose is the frame the map is built in, and is taken as told. With
a map the word may be rough (``start_error`` and ``start_heading_error``, the
sd of its error, set by the body): until a scan registers, each frame's
prediction is searched around, ICP run from a grid of poses two sd either
way of it (``_SEARCH_STEPS`` a side, in position and in heading), and the
registration that pairs the most points, and pins the pose down, is taken.

**A noisy laser.** Once a return may land further off its wall than
``max_pair`` (``noise_z`` standard deviations of the range noise measured
from the scans), the map's points are each merged with their neighbours and
the pairing distance widened (:func:`grounding.noise.follow_localise_noise`):
a map being built measures the noise from the first scan it sees, a map
learned before (:func:`grid_map`) takes the noise its grid measured. On the
default laser nothing changes.

Everything here takes plain arrays, like the rest of grounding.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.spatial import cKDTree

from grounding.icp import estimate_normals, transform
from grounding.neighbours import neighbourhoods, weighted_means
from grounding.noise import follow_localise_noise, range_noise
from grounding.occupancy import OccupancyGrid
from grounding.scans import returns_mask
from grounding.specs import LocaliseSpec

__all__ = ["BackgroundMap", "Localiser", "grid_map", "localise_episode", "map_points"]

Pose = tuple[float, float, float]

_FIRST_FRAMES = 100  # the young map: every scan is added, and it is rebuilt often
_SEARCH_STEPS = 5  # poses tried a side (per axis and in heading) around a rough start
_SEARCH_SD = 2.0  # how far either way the search reaches, in sd of the start's error
_KEY = 1_000_003


@dataclass(frozen=True, eq=False)
class BackgroundMap:
    """Map points with unit normals, and the lookup of each place's nearest point."""

    points: np.ndarray
    normals: np.ndarray
    lookup: np.ndarray
    origin: tuple[float, float]
    resolution: float

    @classmethod
    def build(
        cls, points: np.ndarray, spec: LocaliseSpec, weights: np.ndarray | None = None
    ) -> BackgroundMap:
        """The map of ``points`` (n x 2, at least 3); with ``spec.merge_radius`` > 0 each is
        the mean of its neighbours within it, weighted by ``weights`` (each cell's hits;
        default equal): the cells a noisy wall's band of returns spans are drawn back
        onto the wall between them."""
        points = np.ascontiguousarray(points, dtype=float)
        if points.ndim != 2 or points.shape[1] != 2 or len(points) < 3:
            raise ValueError(f"points: expected at least 3 map points (n x 2), got {points.shape}")
        if spec.merge_radius > 0:
            weights = np.ones(len(points)) if weights is None else np.asarray(weights, float)
            points = weighted_means(points, weights, *neighbourhoods(points, spec.merge_radius))
        low = points.min(axis=0) - spec.reach
        high = points.max(axis=0) + spec.reach
        shape = np.ceil((high - low) / spec.resolution).astype(np.int64) + 1
        lookup = _nearest(points, low[0], low[1], spec.resolution, shape[0], shape[1], spec.reach)
        return cls(
            points=points,
            normals=estimate_normals(points, cKDTree(points)),
            lookup=lookup,
            origin=(float(low[0]), float(low[1])),
            resolution=spec.resolution,
        )


class _Cells:
    """Sums and counts of the returns that fell in each cell."""

    def __init__(self, cell: float) -> None:
        self.cell = cell
        self.keys = np.empty(0, dtype=np.int64)
        self.sums = np.empty((0, 2))
        self.counts = np.empty(0)

    def add(self, points: np.ndarray) -> None:
        cells = np.floor(points / self.cell).astype(np.int64)
        keys = np.concatenate((self.keys, cells[:, 0] * _KEY + cells[:, 1]))
        unique, inverse = np.unique(keys, return_inverse=True)
        sums = np.zeros((len(unique), 2))
        np.add.at(sums, inverse, np.concatenate((self.sums, points)))
        counts = np.concatenate((self.counts, np.ones(len(points))))
        self.keys, self.sums = unique, sums
        self.counts = np.bincount(inverse, weights=counts, minlength=len(unique))

    def means(self, min_hits: int) -> tuple[np.ndarray, np.ndarray]:
        """The mean return of each cell hit at least ``min_hits`` times, and its hits."""
        keep = self.counts >= min_hits
        return self.sums[keep] / self.counts[keep, None], self.counts[keep]


def grid_map(grid: OccupancyGrid, spec: LocaliseSpec) -> tuple[BackgroundMap, LocaliseSpec]:
    """The map of a background grid's static surface (its cells hit at least
    ``spec.min_hits`` times), and ``spec`` as it follows the range noise the grid
    measured (:func:`grounding.noise.follow_localise_noise`): what a robot that explored
    before localises against. ValueError when the surface has fewer than 3 points."""
    spec = follow_localise_noise(spec, grid.range_noise, grid.noise_z)
    points, hits = grid.surface_hits(spec.min_hits)
    return BackgroundMap.build(points, spec, hits), spec


def map_points(
    ranges: np.ndarray, angles: np.ndarray, poses: np.ndarray, max_range: float, spec: LocaliseSpec
) -> np.ndarray:
    """The background map's points from scans ``ranges`` taken at ``poses`` (frames x 3)."""
    cells = _Cells(spec.cell)
    for scan, pose in zip(np.asarray(ranges, dtype=float), np.asarray(poses), strict=True):
        cells.add(_to_map(_local(scan, angles, max_range, spec.near), pose))
    return cells.means(spec.min_hits)[0]


class Localiser:
    """Localises one episode frame by frame (see the module docstring).

    ``start``: the pose of the first frame (where the robot was told it was set
    down); ``known``: a map learned before, or None to build one along the way;
    ``start_error``: with a map, the sd of the told pose's error (m, rad), to
    search around until a scan registers (None: the told pose is right).
    ``noise_z`` > 0: a map built along the way follows the range noise measured
    from the first scan, at that many standard deviations
    (:func:`grounding.noise.follow_localise_noise`; a known map was built with its
    own spec, which ``spec`` should then be).
    """

    def __init__(
        self,
        angles: np.ndarray,
        max_range: float,
        spec: LocaliseSpec,
        start: Pose,
        known: BackgroundMap | None = None,
        start_error: tuple[float, float] | None = None,
        noise_z: float = 0.0,
    ) -> None:
        self.angles = np.asarray(angles, dtype=float)
        self._noise_z = noise_z if known is None else 0.0
        self.max_range = max_range
        self.spec = spec
        self.pose: Pose = tuple(float(v) for v in start)
        self.registered = False
        self._map = known
        self._cells = None if known is not None else _Cells(spec.cell)
        self._odometry: np.ndarray | None = None
        self._frame = 0
        self._search = _search_offsets(start_error) if known is not None else None
        self.found = self._search is None  # whether the robot has found itself on the map

    def step(self, ranges: np.ndarray, odometry) -> Pose:
        """The pose at this frame: the scan ``ranges``, the dead-reckoned ``odometry``."""
        spec = self.spec
        odometry = np.asarray(odometry, dtype=float)
        if self._noise_z > 0:  # the first scan: how noisy the laser is
            noise = range_noise(np.asarray(ranges, dtype=float)[None, :], self.max_range)
            self.spec = spec = follow_localise_noise(spec, noise, self._noise_z)
            self._noise_z = 0.0
        if self._odometry is not None:
            self.pose = _moved(self.pose, self._odometry, odometry)
        self._odometry = odometry
        local = _local(np.asarray(ranges, dtype=float), self.angles, self.max_range, spec.near)
        self.registered = False
        if self._map is not None and len(local):
            if self.found:
                fitted, inliers, constraint = _register(local, self.pose, self._map, spec)
            else:
                fitted, inliers, constraint = self._searched(local)
            if inliers >= spec.min_inliers * len(local) and constraint >= spec.min_constraint:
                self.pose, self.registered, self.found = fitted, True, True
        k, self._frame = self._frame, self._frame + 1
        if self._cells is not None:
            young = k < _FIRST_FRAMES
            if (self.registered or self._map is None) and (young or k % spec.add_every == 0):
                self._cells.add(_to_map(local, self.pose))
            if k % _rebuild_every(k) == 0:
                points, hits = self._cells.means(1 if young else spec.min_hits)
                if len(points) >= 3:
                    self._map = BackgroundMap.build(points, spec, hits)
        return self.pose

    def _searched(self, local: np.ndarray) -> tuple[Pose, int, float]:
        """The best registration from the search's poses around the prediction: the most
        points paired among those that pin the pose down (else among all)."""
        best: tuple[tuple[bool, int], tuple[Pose, int, float]] | None = None
        x, y, yaw = self.pose
        for dx, dy, dyaw in self._search:
            fit = _register(local, (x + dx, y + dy, yaw + dyaw), self._map, self.spec)
            key = (fit[2] >= self.spec.min_constraint, fit[1])
            if best is None or key > best[0]:
                best = (key, fit)
        return best[1]


def _search_offsets(start_error: tuple[float, float] | None) -> np.ndarray | None:
    """The offsets (dx, dy, dyaw) searched around a rough start, the nearest first
    (so that of equal registrations the one nearest the word wins); None when the
    start is told exactly."""
    if start_error is None or (start_error[0] <= 0 and start_error[1] <= 0):
        return None
    steps = np.linspace(-_SEARCH_SD, _SEARCH_SD, _SEARCH_STEPS)  # in sd
    position = steps if start_error[0] > 0 else np.zeros(1)
    heading = steps if start_error[1] > 0 else np.zeros(1)
    grid = np.array([(dx, dy, dh) for dx in position for dy in position for dh in heading])
    nearest_first = grid[np.argsort((grid**2).sum(axis=1), kind="stable")]
    return nearest_first * (start_error[0], start_error[0], start_error[1])


def localise_episode(
    ranges: np.ndarray,
    angles: np.ndarray,
    odometry: np.ndarray,
    start: Pose,
    max_range: float,
    spec: LocaliseSpec,
    known: BackgroundMap | None = None,
    start_error: tuple[float, float] | None = None,
    noise_z: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """The pose of every frame of one recorded episode, and whether its scan was
    registered (:class:`Localiser` over its frames). ``odometry``: the
    dead-reckoned poses (frames x 3)."""
    localiser = Localiser(angles, max_range, spec, start, known, start_error, noise_z)
    poses = np.empty((len(ranges), 3))
    registered = np.zeros(len(ranges), dtype=bool)
    for k, (scan, odo) in enumerate(zip(ranges, odometry, strict=True)):
        poses[k] = localiser.step(scan, odo)
        registered[k] = localiser.registered
    return poses, registered


def _rebuild_every(frame: int) -> int:
    """Frames between rebuilds of a map being built: often while it is young."""
    if frame < _FIRST_FRAMES:
        return 5
    if frame < 6 * _FIRST_FRAMES:
        return 25
    return 100 if frame < 30 * _FIRST_FRAMES else 500


def _local(scan: np.ndarray, angles: np.ndarray, max_range: float, near: float) -> np.ndarray:
    """The scan's returns beyond ``near``, in the robot's frame (n x 2)."""
    hit = returns_mask(scan[None, :], max_range)[0] & (scan > near)
    return np.column_stack((scan[hit] * np.cos(angles[hit]), scan[hit] * np.sin(angles[hit])))


def _to_map(local: np.ndarray, pose) -> np.ndarray:
    return transform(local, (pose[2], pose[0], pose[1]))


def _moved(pose: Pose, before: np.ndarray, after: np.ndarray) -> Pose:
    """``pose`` moved as odometry moved from ``before`` to ``after`` (in the robot's frame)."""
    dx, dy = after[0] - before[0], after[1] - before[1]
    c, s = math.cos(before[2]), math.sin(before[2])
    ahead, left = c * dx + s * dy, -s * dx + c * dy
    c, s = math.cos(pose[2]), math.sin(pose[2])
    turn = math.remainder(after[2] - before[2], 2 * math.pi)
    yaw = math.remainder(pose[2] + turn, 2 * math.pi)
    return (pose[0] + c * ahead - s * left, pose[1] + s * ahead + c * left, yaw)


def _register(
    local: np.ndarray, pose: Pose, known: BackgroundMap, spec: LocaliseSpec
) -> tuple[Pose, int, float]:
    x, y, yaw, inliers, constraint = _icp(
        np.ascontiguousarray(local),
        pose[0],
        pose[1],
        pose[2],
        known.points,
        known.normals,
        known.lookup,
        known.origin[0],
        known.origin[1],
        known.resolution,
        spec.iterations,
        spec.max_pair,
    )
    return (x, y, math.remainder(yaw, 2 * math.pi)), inliers, constraint


@njit(cache=True)
def _nearest(points, ox, oy, resolution, nx, ny, reach):
    """Per lookup cell, the index of the nearest of ``points`` to its centre within
    ``reach`` (-1: none); each point marks only the cells within its reach."""
    lookup = np.full((nx, ny), -1, dtype=np.int64)
    best = np.full((nx, ny), np.inf)
    span = math.ceil(reach / resolution)
    for k in range(points.shape[0]):
        ci = int((points[k, 0] - ox) / resolution)
        cj = int((points[k, 1] - oy) / resolution)
        for i in range(max(ci - span, 0), min(ci + span + 1, nx)):
            for j in range(max(cj - span, 0), min(cj + span + 1, ny)):
                dx = ox + (i + 0.5) * resolution - points[k, 0]
                dy = oy + (j + 0.5) * resolution - points[k, 1]
                d = dx * dx + dy * dy
                if d <= reach * reach and d < best[i, j]:
                    best[i, j] = d
                    lookup[i, j] = k
    return lookup


@njit(cache=True)
def _icp(local, x, y, yaw, points, normals, lookup, ox, oy, resolution, iterations, max_pair):
    """Point-to-line ICP of ``local`` (robot frame) from the pose ``(x, y, yaw)``.

    Returns the pose, how many points paired at the last iteration, and the
    constraint of their normals' scatter (0 with fewer than 10 pairs).
    """
    inliers = 0
    normal = np.zeros((3, 3))
    for _ in range(iterations):
        c, s = math.cos(yaw), math.sin(yaw)
        normal = np.zeros((3, 3))
        rhs = np.zeros(3)
        inliers = 0
        for i in range(local.shape[0]):
            mx = c * local[i, 0] - s * local[i, 1] + x
            my = s * local[i, 0] + c * local[i, 1] + y
            gi = int((mx - ox) / resolution)
            gj = int((my - oy) / resolution)
            if gi < 0 or gj < 0 or gi >= lookup.shape[0] or gj >= lookup.shape[1]:
                continue
            k = lookup[gi, gj]
            if k < 0:
                continue
            ex, ey = mx - points[k, 0], my - points[k, 1]
            if ex * ex + ey * ey > max_pair * max_pair:
                continue
            inliers += 1
            nx, ny = normals[k, 0], normals[k, 1]
            error = ex * nx + ey * ny
            row = (-(my - y) * nx + (mx - x) * ny, nx, ny)
            for a in range(3):
                rhs[a] -= row[a] * error
                for b in range(3):
                    normal[a, b] += row[a] * row[b]
        if inliers < 10:
            return x, y, yaw, inliers, 0.0
        damped = normal + 1e-6 * inliers * np.eye(3)
        step = np.linalg.solve(damped, rhs)
        yaw += step[0]
        x += step[1]
        y += step[2]
    spread = np.linalg.eigvalsh(normal[1:, 1:])
    return x, y, yaw, inliers, spread[0] / max(spread[1], 1e-12)
