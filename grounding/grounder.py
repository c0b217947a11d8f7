"""The grounder: one scan and robot pose in, the perceptual features out.

Per frame: find the object of interest against the background grid
(:mod:`grounding.segment`), compute its image features (``mean-index``,
``min-distance``), keep its track (:mod:`grounding.tracking`) and fit its
shape model to read its pose (``object-position``, ``object-heading``). At a
track's first frame the image is *recognised* against every model of the
shape library (:func:`grounding.library.recognise`); within a track the
recognised model is registered from the previous pose, and recognised afresh
when that fit fails. An image no model explains still has its image
features; its pose features are failures. So has an image the field of view
cuts (it reaches the first or the last ray) to fewer than ``min_cut_rays``
rays: the part in view no longer pins the object's centre, which then jumps
by tens of centimetres. And so has a pose the laser saw through (it
measured past where the placed model has a surface, on a few rays:
:mod:`grounding.visibility`): a box's short face registered along its long
face, 4 to 7 cm off, on 16 to 23 % of the bin's positions on seeds 0-2.
And so has every image of a track until the track
has shown one of at least ``class_min_rays`` rays, and it names no class
till then: every model fits a few points about as well (on seed 3, 21 of
the 204 frames of a small round class were slivers of the box at its
tracks' starts). And so has the frame at which a track's class changes: each
class model has its own centre, so across the change the pose moves by the
two models' difference, which the learner would read as the object moving
(with 3 cm range noise, seed 300: 200 of the 296 changes of a standing
object over a learner step that were larger than its threshold came so).

The thresholds bound to the range noise follow the noise the grid measured
(:func:`grounding.noise.follow_noise`; on the default laser they are as
configured).

:class:`Grounder` works frame by frame against a fixed library, so the same
code grounds a recorded trace (:mod:`grounding.batch`) and a robot acting
live.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from grounding.features import OBJECT_FEATURES
from grounding.following import ModelFollower
from grounding.icp import transform
from grounding.noise import follow_noise
from grounding.occupancy import OccupancyGrid
from grounding.segment import ObjectImage, find_objects, object_of_interest
from grounding.shapes import ShapeModel
from grounding.specs import GroundingSpec
from grounding.tracking import Tracker

__all__ = ["FrameGrounding", "Grounder"]


@dataclass(frozen=True)
class FrameGrounding:
    """One frame's features (name to tuple), its track and recognised class (-1: none, or
    not named yet: see ``class_min_rays``),
    and whether the object was *seen moved*, ``moved_ago`` frames before this one (0:
    now). A move is seen when the object's track broke because it turned up where no
    motion could have taken it, and the model it was last recognised by no longer
    fits where it was (an experimenter's hand, as the robot perceives it). A jump
    the old model still explains is the same object seen from another side; an
    object never recognised has no place to be moved from; and an image of fewer
    than ``move_min_rays`` rays is too little to tell, so the move is decided at the
    first image after the jump that has them, and dated back to the jump. A track
    split because the shape model stopped fitting is not counted: on seed 0 that
    added 58 moves and caught no hand move the jumps missed. ``cut``: the image
    reaches the first or the last ray of the field of view, which cuts the object."""

    features: dict[str, tuple[float, ...]]
    track: int = -1
    object_class: int = -1
    rays: int = 0
    moved: bool = False
    moved_ago: int = 0
    cut: bool = False


class Grounder:
    """Grounds frames one at a time against a background grid and a shape library."""

    def __init__(
        self,
        grid: OccupancyGrid,
        angles: np.ndarray,
        max_range: float,
        spec: GroundingSpec,
        models: list[ShapeModel],
        rng: np.random.Generator,
    ) -> None:
        self.grid = grid
        self.angles = np.asarray(angles, dtype=float)
        self.max_range = max_range
        self.spec = follow_noise(spec, grid.range_noise)
        self.models = models
        self._rng = rng
        self._tracker = Tracker(self.spec.max_speed, self.spec.jump_tolerance, self.spec.max_gap)
        self._track = -1
        self._follow = ModelFollower(models, self.spec, self.angles, max_range)
        self._session = 0
        self._count = 0  # frames interpreted
        # after a jump: the model and pose the object was last recognised by, and the
        # frame of the jump, until an image large enough says whether it is still there
        self._pending: tuple[int, tuple[float, float, float], int] | None = None
        self._named = -1  # the class the track was named by at its last frame

    def step(
        self, ranges: np.ndarray, pose: np.ndarray, t: float, session: int = 0
    ) -> FrameGrounding:
        """Ground one frame: the scan's ``ranges``, the robot ``pose`` (x, y, yaw), time ``t``."""
        return self.interpret(self.perceive(ranges, pose), pose, t, session)

    def perceive(self, ranges: np.ndarray, pose: np.ndarray) -> ObjectImage | None:
        """The object of interest in one scan, or None."""
        spec = self.spec
        images = find_objects(
            ranges,
            self.angles,
            pose,
            self.grid,
            self.max_range,
            spec.range_jump,
            spec.min_rays,
            spec.smooth_rays,
        )
        return object_of_interest(images)

    def interpret(
        self, image: ObjectImage | None, pose: np.ndarray, t: float, session: int = 0
    ) -> FrameGrounding:
        """The features of a frame whose object image (or None) is already found.

        An image beside a ray that returned nothing where the background has a
        wall within reach (``blanked``: a laser dropout) is a failure: the
        frame's object features are NaN and the tracker does not see it, rather
        than a part be measured as the whole.
        """
        features = self._robot_features(pose)
        self._count += 1
        if image is not None and image.blanked:
            image = None
        track = self._tracker.update(t, session, None if image is None else image.points.mean(0))
        if image is None:
            features.update({name: (math.nan,) * dim for name, dim in OBJECT_FEATURES.items()})
            self._track = -1  # the next image opens a track: its name starts afresh
            return FrameGrounding(features=features)
        features["mean-index"] = (float(self.angles[image.first : image.last + 1].mean()),)
        features["min-distance"] = (self._min_distance(image.ranges),)
        new_track = track != self._track
        # a jump may be the same object seen from another side: it was moved only if
        # the model it was recognised by no longer fits where it was, decided at the
        # first image with move_min_rays rays (see FrameGrounding)
        if session != self._session:
            self._session, self._pending = session, None
        if self._tracker.jumped and self._pending is None and self._follow.held is not None:
            self._pending = (*self._follow.held, self._count)
        moved, ago = False, 0
        if self._pending is not None and image.rays >= self.spec.move_min_rays:
            (index, held, jumped), self._pending = self._pending, None
            moved = self._follow.register_at(image, index, held).inliers < self.spec.match_inliers
            ago = self._count - jumped if moved else 0
        if not new_track and self._follow.lost(image):
            track = self._tracker.split()
            new_track = True
        cut = image.first == 0 or image.last == len(self.angles) - 1
        fit = self._follow.fit(image, pose, new_track, cut)
        self._track = track
        named = self._follow.leader if self._follow.widest >= self.spec.class_min_rays else -1
        # the track renamed: this frame's pose is read in another model's frame, so a
        # change across it would be the two models' difference, not the object's motion
        renamed = not new_track and named >= 0 and self._named >= 0 and named != self._named
        self._named = named
        # the field of view cuts the image: the little seen no longer pins the centre
        if fit is None or named < 0 or renamed or (cut and image.rays < self.spec.min_cut_rays):
            features["object-position"] = (math.nan, math.nan)
            features["object-heading"] = (math.nan, math.nan)
            features["object-heading-angle"] = (math.nan,)
        else:
            model = self.models[self._follow.leader]
            centre = transform(model.centre[None, :], fit.pose)[0]
            features["object-position"] = (float(centre[0]), float(centre[1]))
            if model.symmetric:
                features["object-heading"] = (math.nan, math.nan)
                features["object-heading-angle"] = (math.nan,)
            else:
                features["object-heading"] = (math.cos(fit.theta), math.sin(fit.theta))
                features["object-heading-angle"] = (math.remainder(fit.theta, 2 * math.pi),)
        return FrameGrounding(
            features=features,
            track=track,
            object_class=named,
            rays=image.rays,
            moved=moved,
            moved_ago=ago,
            cut=cut,
        )

    def _robot_features(self, pose: np.ndarray) -> dict[str, tuple[float, ...]]:
        spec = self.spec
        x, y, yaw = (float(v) for v in pose)
        if spec.position_noise > 0:
            dx, dy = self._rng.normal(0.0, spec.position_noise, 2)
            x, y = x + float(dx), y + float(dy)
        if spec.heading_noise > 0:
            yaw += float(self._rng.normal(0.0, spec.heading_noise))
        return {
            "robot-position": (x, y),
            "robot-heading": (math.cos(yaw), math.sin(yaw)),
            "robot-heading-angle": (math.remainder(yaw, 2 * math.pi),),
        }

    def _min_distance(self, ranges: np.ndarray) -> float:
        window = min(self.spec.min_distance_window, len(ranges))
        if window <= 1:
            return float(ranges.min())
        return float(np.convolve(ranges, np.full(window, 1.0 / window), "valid").min())
