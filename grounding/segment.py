"""The object image: non-static returns grouped into objects.

Returns that land in space seen vacant (``OccupancyGrid.vacant``) are grouped
into runs of adjacent rays whose ranges differ by at most ``range_jump``: one
object's surface is continuous in range, while two objects, or an object and
the wall behind it, are not. A run shorter than ``min_rays`` is dropped as
noise.

The object of interest is the run with the most rays (ties: the nearer one by
its closest range). With one object in the playpen that is the object; with
more, the largest image is the one best measured. No run is no object: the
frame's object features are failures, not an error.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from grounding.occupancy import OccupancyGrid
from grounding.scans import returns_mask, to_map

__all__ = ["ObjectImage", "find_objects", "object_of_interest"]


@dataclass(frozen=True, eq=False)
class ObjectImage:
    """The rays ``first .. last`` (inclusive) of one scan that see one object.

    ``scan``: the ranges of every ray of the scan the image is part of (what
    the laser saw around it, :mod:`grounding.visibility`).

    ``blanked``: a ray beside the image returned nothing (or is missing) where
    the background grid has a wall within the laser's reach
    (:meth:`OccupancyGrid.blocks`). That is a laser dropout, and the image may
    be cut short by it: grounding takes such a frame as a failure rather than
    measure a part of the object as the whole.

    ``whole``: on both sides of the image the laser passed behind it (the ray
    beside each end measured farther, by more than the range jump, or
    nothing, and is no dropout), so the image is the object's whole outline
    from where the robot stands: neither cut by the field of view nor hidden
    in part behind something nearer.
    """

    first: int
    last: int
    ranges: np.ndarray  # of the rays first..last, as measured
    points: np.ndarray  # their returns in the map frame, n x 2, from ranges smoothed
    blanked: bool = False
    scan: np.ndarray | None = None  # the whole scan's ranges, as measured
    whole: bool = False

    @property
    def rays(self) -> int:
        """Number of rays in the image."""
        return self.last - self.first + 1


def find_objects(
    ranges: np.ndarray,
    angles: np.ndarray,
    pose: np.ndarray,
    grid: OccupancyGrid,
    max_range: float,
    range_jump: float,
    min_rays: int,
    smooth: int = 1,
) -> list[ObjectImage]:
    """Every object image in one scan, in ray order.

    An image's ``points`` come from its ranges after a running mean over
    ``smooth`` adjacent rays (the end rays keep their own), which takes the
    edge off the range noise before shapes are registered.
    """
    hit = returns_mask(ranges, max_range)
    moving = np.zeros(ranges.shape, dtype=bool)
    index = np.flatnonzero(hit)
    points = to_map(ranges[index], angles[index], pose)
    moving[index] = grid.vacant(points)
    if moving.sum() < min_rays:
        return []
    # a run continues from ray i-1 to ray i when both are moving and close in range
    with np.errstate(invalid="ignore"):
        joined = moving[1:] & moving[:-1] & (np.abs(np.diff(ranges)) <= range_jump)
    starts = np.flatnonzero(moving & ~np.concatenate(([False], joined)))
    ends = np.flatnonzero(moving & ~np.concatenate((joined, [False])))
    images = []
    for first, last in zip(starts, ends, strict=True):
        if last - first + 1 < min_rays:
            continue
        r = ranges[first : last + 1]
        beside = [i for i in (first - 1, last + 1) if 0 <= i < len(hit) and not hit[i]]
        blanked = any(grid.blocks(pose, pose[2] + angles[i], max_range) for i in beside)
        whole = not blanked and all(
            0 <= i < len(hit) and (not hit[i] or ranges[i] > end + range_jump)
            for i, end in ((first - 1, r[0]), (last + 1, r[-1]))
        )
        images.append(
            ObjectImage(
                first=int(first),
                last=int(last),
                ranges=r,
                points=to_map(_running_mean(r, smooth), angles[first : last + 1], pose),
                blanked=bool(blanked),
                scan=ranges,
                whole=bool(whole),
            )
        )
    return images


def object_of_interest(images: list[ObjectImage]) -> ObjectImage | None:
    """The image with the most rays (the nearer on ties), or None."""
    if not images:
        return None
    return max(images, key=lambda im: (im.rays, -float(np.min(im.ranges))))


def _running_mean(values: np.ndarray, window: int) -> np.ndarray:
    """Centred running mean over ``window`` values; the ends keep their own values."""
    if window <= 1 or len(values) < window:
        return values
    out = values.astype(float, copy=True)
    half = window // 2
    out[half : len(values) - half] = np.convolve(values, np.full(window, 1.0 / window), "valid")
    return out
