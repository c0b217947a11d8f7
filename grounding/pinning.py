"""Whether a fit pins an object's pose down, so that the grounder may report it.

A single flat face, sought from scratch, fits anywhere along a model's faces,
so a pose is reported only once an image has pinned it in its track
(:class:`grounding.grounder.Grounder`). Two ways pin it:

- :func:`pins_by_faces`: the image shows surfaces in two directions and fits
  better than its own mirror image does;
- :func:`pins_by_outline`: the image is the object's whole outline, seen near
  enough that a model slid along its face would overhang it where the laser
  passed, which the check against the scan (:mod:`grounding.visibility`)
  catches. A bin pushed face-on shows one face for the whole push.
"""

from __future__ import annotations

import numpy as np

from grounding.icp import Fit
from grounding.library import recognise
from grounding.segment import ObjectImage
from grounding.shapes import ShapeModel
from grounding.specs import GroundingSpec

__all__ = ["pins_by_faces", "pins_by_outline"]


def pins_by_faces(
    image: ObjectImage, model: ShapeModel, fit: Fit, viewpoint: np.ndarray, spec: GroundingSpec
) -> bool:
    """Whether ``fit`` pins the model's pose down: the image shows surfaces in two
    directions, and fits better than its own mirror image does.

    A box corner seen alone fits the mirror-image corner of a box model with
    most points agreeing, at a pose that is wrong by a face's length; its
    mirror image then fits better still. Such a pose is not reported.

    "Two directions" is read from the normals of the class model, which is
    thinned onto its surface, so they are the surface's (``pin_constraint``,
    below ``min_constraint``, which is read against noisy normals).
    """
    if fit.constraint < spec.pin_constraint:
        return False
    mirrored = image.points.copy()
    mirrored[:, 0] = 2 * mirrored[:, 0].mean() - mirrored[:, 0]
    found = recognise(mirrored, [model], spec, viewpoint=viewpoint)
    return found is None or found[1].score >= fit.score


def pins_by_outline(image: ObjectImage, step: float, spec: GroundingSpec) -> bool:
    """Whether the image pins any model checked against its scan (rays ``step`` rad
    apart): it is the object's whole outline, seen near enough that a model slid
    along its face by more than ``whole_slack`` would overhang it where the laser
    passed (on ``see_through_rays`` rays, across ``see_through_width``)."""
    if not image.whole or spec.whole_slack <= 0:
        return False
    span = spec.see_through_rays * step * float(np.median(image.ranges))
    return max(span, spec.see_through_width) <= spec.whole_slack
