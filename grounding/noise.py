"""The laser's range noise, measured from the robot's own scans, and the
thresholds that must follow it.

Several grounding thresholds are distances that only make sense against the
range noise: two adjacent returns of one surface differ by the noise, a
registered point lies off its model by the noise, a noisy wall return lands
in front of the wall by the noise. The configured values were chosen on the
default laser; a noisier laser breaks them (with 3 cm noise, 69 % of the
object's images were split in two at ``range_jump``, and no shape model
grew at ``grow_residual``). So each such threshold is at least its *noise
floor*, a multiple of the measured noise (:func:`follow_noise`); where the
configured value is larger it stands, and on the default laser it is larger
everywhere, so the default experiment is grounded as before.

The noise is measured, not read from the sensor's spec: grounding takes
plain arrays, and a real laser's noise is what its scans show.
:func:`range_noise` takes it from the second differences of adjacent
returns: along any smooth surface, a wall or an object, the range changes
smoothly from ray to ray, so ``r[i-1] - 2 r[i] + r[i+1]`` is the noise
(variance ``6 sigma^2``) plus a little curvature; edges and corners are
outliers, and a median absolute deviation ignores them. On the default
laser (noise 1 cm) it reads 1.03 cm; with 3 cm noise, 3.07 cm.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from grounding.scans import returns_mask
from grounding.specs import GroundingSpec, LocaliseSpec

__all__ = [
    "follow_localise_noise",
    "follow_noise",
    "guard_cells",
    "point_noise",
    "range_noise",
    "surface_radius",
]

_MAD_TO_SD = 1.4826  # a normal variable's standard deviation per median absolute deviation


def range_noise(ranges: np.ndarray, max_range: float) -> float:
    """The standard deviation of the range noise of scans ``ranges`` (frames x rays), m.

    From the median absolute deviation of the second differences of three
    adjacent returns (all three hit something); 0.0 when no such triple exists.
    """
    ranges = np.asarray(ranges, dtype=float)
    hit = returns_mask(ranges, max_range)
    triple = hit[:, :-2] & hit[:, 1:-1] & hit[:, 2:]
    if not triple.any():
        return 0.0
    second = (ranges[:, :-2] - 2 * ranges[:, 1:-1] + ranges[:, 2:])[triple]
    mad = float(np.median(np.abs(second - np.median(second))))
    return _MAD_TO_SD * mad / math.sqrt(6.0)


def point_noise(noise: float, spec: GroundingSpec) -> float:
    """The noise of an image point: its range is a running mean over ``smooth_rays`` rays."""
    return noise / math.sqrt(spec.smooth_rays)


def surface_radius(spec: GroundingSpec, noise: float) -> float:
    """The radius a finished class model is thinned at: ``z p``, the half-width of
    the band a surface's image points scatter over (:func:`point_noise`, ``z =
    spec.noise_z``), or ``spec.thin_radius`` if larger (and alone without noise).

    On the default laser that is 1.96 cm: the band is about 4 cm across, and
    a 1 cm voxel's mean keeps it (:mod:`grounding.shapes`).
    """
    if noise <= 0:
        return spec.thin_radius
    return max(spec.thin_radius, spec.noise_z * point_noise(noise, spec))


def guard_cells(noise: float, cell: float, z: float) -> int:
    """How many cells in front of a static surface its noisy returns reach (at least 1).

    A return lands up to ``z`` standard deviations short of the surface, into
    cells that rays passing by have seen free; the vacancy test keeps that
    many cells around every non-vacant one static.
    """
    return max(1, math.ceil(z * noise / cell))


def follow_noise(spec: GroundingSpec, noise: float) -> GroundingSpec:
    """``spec`` with every noise-bound threshold raised to its floor for range noise ``noise``.

    With ``z = spec.noise_z`` standard deviations and the point noise
    ``p = noise / sqrt(smooth_rays)`` (:func:`point_noise`):

    - ``range_jump`` >= ``z sqrt(2) noise``: two adjacent returns of one
      surface differ by the difference of two noisy ranges.
    - ``free_margin`` >= ``z noise``: a short return must not mark the
      surface's own cell free.
    - ``max_pair`` >= ``z p``: a point of a fitting image lies within it of
      the model; ``track_reach`` and ``seed_reach`` are at least ``max_pair``
      (pairs are sought at least as far as they are judged).
    - ``match_residual`` >= ``p sqrt(chi2 / n)``, the upper ``z`` quantile
      of the RMS of ``n = new_model_rays`` normal residuals (the smallest
      image a model is made from): a genuine fit passes.
    - ``thin_radius`` >= ``z p`` once that exceeds the configured
      ``max_pair``: voxel means cannot average a noise band wider than a
      voxel (a model stays as thick as the band, and a box's centre, read
      from its faces' extents, moves by the band's width), so each model is
      thinned onto its surface (:class:`grounding.shapes.ShapeModel`). A
      thinned model is as precise as the configured thresholds assume, so
      ``circle_tolerance`` then stays as configured, and two models are
      compared at the configured thresholds
      (:func:`grounding.library.build_library`); otherwise
      ``circle_tolerance`` >= the ``match_residual`` floor.
    - ``grow_residual`` >= ``p``: an image is added to a model only when it
      fits as well as the noise allows on average (the stricter test).
    - ``see_through`` >= ``z sqrt(2) noise``: a ray's range against the
      model's surface, itself placed from noisy points, on that ray.
    - ``jump_tolerance`` >= ``z noise``: the image's centroid moves by about
      a point's noise when an edge ray comes or goes.
    - ``voxel`` >= ``p``: a voxel narrower than the noise cannot average it,
      and the model keeps the noise's thickness.
    - ``min_distance_window`` >= ``(z noise / max_pair)^2`` rays (the
      configured ``max_pair``): the running mean ``min-distance`` is read from
      must bring a range's noise within the point precision the configured
      pairing distance stands for, ``max_pair / z``. On the default laser that
      is 2.9, so 3 rays, the configured window; with 3 cm noise, 26.
    """
    if noise <= 0:
        return spec
    z = spec.noise_z
    p = point_noise(noise, spec)
    rms = p * _rms_quantile(spec.new_model_rays, z)
    max_pair = max(spec.max_pair, z * p)
    # a model thinned onto its surface is as precise as the configured thresholds assume
    thin = z * p > spec.max_pair or spec.thin_radius > 0
    window = math.ceil((z * noise / spec.max_pair) ** 2)
    return replace(
        spec,
        range_jump=max(spec.range_jump, z * math.sqrt(2.0) * noise),
        free_margin=max(spec.free_margin, z * noise),
        max_pair=max_pair,
        track_reach=max(spec.track_reach, max_pair),
        seed_reach=max(spec.seed_reach, max_pair),
        match_residual=max(spec.match_residual, rms),
        circle_tolerance=spec.circle_tolerance if thin else max(spec.circle_tolerance, rms),
        grow_residual=max(spec.grow_residual, p),
        see_through=max(spec.see_through, z * math.sqrt(2.0) * noise),
        jump_tolerance=max(spec.jump_tolerance, z * noise),
        voxel=max(spec.voxel, p),
        min_distance_window=max(spec.min_distance_window, window),
        thin_radius=max(spec.thin_radius, z * p) if thin else spec.thin_radius,
    )


def follow_localise_noise(spec: LocaliseSpec, noise: float, z: float) -> LocaliseSpec:
    """``spec`` with the localiser's noise-bound distances raised for range noise ``noise``.

    A return lands up to ``z noise`` off the wall it came from. Once that
    exceeds the configured ``max_pair``, a map of cell means no longer lies
    on the walls: the band of returns across a wall spans two or three cells,
    each cell's mean sits off the wall by a good part of the band, and where
    a wall runs along a cell boundary the map shows it twice, a band's width
    apart (with 3 cm noise the robot's pose was then off by 3 cm, median, and
    lost by a metre in two explorations of five). So then:

    - ``merge_radius`` = ``z noise``: each map point becomes the hit-weighted
      mean of the map points within it, which draws the band's cells back onto
      the wall between them, wherever the cell boundaries fall;
    - ``max_pair`` >= ``z noise``: a return pairs with the wall it came from;
    - ``reach`` >= ``max_pair``: the lookup finds a map point as far as pairs
      are judged.

    On the default laser (``z noise`` 3.4 cm against 5 cm) the spec stands.
    """
    band = z * noise
    if noise <= 0 or band <= spec.max_pair:
        return spec
    return replace(
        spec,
        merge_radius=max(spec.merge_radius, band),
        max_pair=band,
        reach=max(spec.reach, band),
    )


def _rms_quantile(n: int, z: float) -> float:
    """Upper quantile (``z`` standard deviations of a normal) of the RMS of ``n`` unit
    normal values: ``sqrt(chi2_n / n)``, by the Wilson-Hilferty approximation."""
    a = 2.0 / (9.0 * n)
    return math.sqrt((1.0 - a + z * math.sqrt(a)) ** 3)
