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
from grounding.icp import Fit, register, transform
from grounding.library import recognise, seen_through
from grounding.noise import follow_noise
from grounding.occupancy import OccupancyGrid
from grounding.pinning import pins_by_faces, pins_by_outline
from grounding.segment import ObjectImage, find_objects, object_of_interest
from grounding.shapes import ShapeModel
from grounding.specs import GroundingSpec
from grounding.tracking import Tracker
from grounding.visibility import Sight

__all__ = ["FrameGrounding", "Grounder"]

# Once a track has _SETTLE_FRAMES frames, a model with _TRAILING_RATIO times the
# leader's evidence against it is registered only every _TRAILING_EVERY frames.
_SETTLE_FRAMES = 10
_TRAILING_RATIO = 2.0
_TRAILING_EVERY = 5
# A model whose seek failed is sought again, before reseed_frames, once the image has
# _RESEEK_GROWTH times the points it was last sought on (Grounder._may_seek).
_RESEEK_GROWTH = 2.0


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
        self._class = -1
        self._poses: list[tuple[float, float, float] | None] = []
        self._evidence = np.zeros(0)
        self._since_seed = np.zeros(0, dtype=int)
        self._last_score = np.zeros(0)  # per model: its last registration's score
        self._sought = np.zeros(0)  # per model: the points of the image it was last sought on
        # the track's last reported pose, and the model (index) it is the pose of
        self._held: tuple[int, tuple[float, float, float]] | None = None
        self._pinned: list[bool] = []  # per model: its pose has been pinned down in this track
        self._checked: tuple[int, tuple[float, float, float] | None, Fit] | None = None
        self._frames = 0  # frames of the current track
        self._session = 0
        self._count = 0  # frames interpreted
        # after a jump: the model and pose the object was last recognised by, and the
        # frame of the jump, until an image large enough says whether it is still there
        self._pending: tuple[int, tuple[float, float, float], int] | None = None
        self._points = 0  # image points of the current track
        self._widest = 0  # rays of the current track's largest image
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
        if self._tracker.jumped and self._pending is None and self._held is not None:
            self._pending = (*self._held, self._count)
        moved, ago = False, 0
        if self._pending is not None and image.rays >= self.spec.move_min_rays:
            (index, held, jumped), self._pending = self._pending, None
            moved = self._register_at(image, index, held).inliers < self.spec.match_inliers
            ago = self._count - jumped if moved else 0
        if not new_track and self._lost(image):
            track = self._tracker.split()
            new_track = True
        cut = image.first == 0 or image.last == len(self.angles) - 1
        fit = self._fit(image, pose, new_track, cut)
        self._track = track
        named = self._class if self._widest >= self.spec.class_min_rays else -1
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
            model = self.models[self._class]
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

    def _trailing(self, index: int, leader: int) -> bool:
        """Whether model ``index`` may skip this frame: the track has settled on another."""
        if leader < 0 or index == leader or self._frames < _SETTLE_FRAMES:
            return False
        if self._frames % _TRAILING_EVERY == 0:
            return False
        return bool(self._evidence[index] > _TRAILING_RATIO * self._evidence[leader])

    def _may_seek(self, index: int, points: int) -> bool:
        """Whether model ``index``, whose fit failed, may be sought afresh on an image of
        ``points`` points: ``reseed_frames`` frames after it last was, or sooner once the
        image has ``_RESEEK_GROWTH`` times the points it was last sought on.

        A seek that failed on a sliver at a track's start says little (a few
        points fit any model, or none), yet until the model is sought again it
        is charged ``max_pair`` per point. On seed 0 the can's round model,
        missed on a 3-ray image, was charged so for ten frames, and then took
        25 frames of better fits to overtake a box corner's model. An image
        grows from a sliver to its full size in a few doublings, so this adds
        a few seeks per track; a model lost on a full image waits as before.
        """
        if self._since_seed[index] >= self.spec.reseed_frames:
            return True
        return bool(points >= _RESEEK_GROWTH * self._sought[index])

    def _lost(self, image: ObjectImage) -> bool:
        """Whether the track's own model no longer fits where it was: the object was moved.

        A push moves an object a little between frames, and the model follows;
        a hand lifting it to a new place, or turning it, leaves the model's
        previous pose explaining little of the new image.
        """
        if self._held is None:
            return False
        # from where a model was followed to at the last frame: the last reported pose
        # may be frames old (a pushed bin unpinned or seen through for a few frames
        # has moved on, and registering there split its track as if a hand had moved
        # it); else the last reported pose, with its own model: another model's pose
        # is read in another frame
        index, start = self._held
        for i in (index, self._class, *range(len(self._poses))):
            if 0 <= i < len(self._poses) and self._poses[i] is not None:
                index, start = i, self._poses[i]
                break
        fit = self._register_at(image, index, start)
        self._checked = (index, start, fit)
        return fit.inliers < self.spec.match_inliers

    def _register_at(self, image: ObjectImage, index: int, pose: tuple[float, float, float]) -> Fit:
        """Model ``index`` registered to the image from ``pose``, within the track's reach."""
        model = self.models[index]
        return register(
            image.points,
            model.points,
            model.normals,
            pose,
            self.spec.track_iterations,
            self.spec.max_pair,
            reach=self.spec.track_reach,
            hold=self.spec.pin_constraint,
        )

    def _fit(self, image: ObjectImage, pose: np.ndarray, new_track: bool, cut: bool) -> Fit | None:
        """Register every model; the track's class is the one with least evidence against it.

        Evidence against a model is the sum, over the track's frames, of each
        image point's distance to the model (capped at ``max_pair``). Each model
        is registered from its own previous pose; a model whose fit fails is
        sought afresh (from a ring of headings) at most every
        ``reseed_frames`` frames, or sooner once the image has grown
        (:meth:`_may_seek`); a model far behind the leader of a settled
        track is registered only every few frames. A pose is reported only once it has been pinned
        down in the track, by an image showing surfaces in two directions
        (``pin_constraint``) or by a round model: a single flat face, sought
        from scratch, fits anywhere along the model's faces. No model keeps a
        pose the laser saw through (:mod:`grounding.visibility`): a short face
        fitted along a long one, which the track would follow from frame to
        frame; the model is sought afresh against the scan at once, and a model
        pinned in the track stays pinned when found so (against the scan a face
        seen whole cannot slide along the model). An image the field of view
        cuts to a sliver (fewer than ``min_cut_rays`` rays) is too little to seek
        a model from: a model that does not fit it keeps its pose and its pin for
        the next whole image, as the robot turns back to the object.
        """
        spec = self.spec
        count = len(self.models)
        if new_track or len(self._poses) != count:
            self._held = None
            self._poses = [None] * count
            self._pinned = [False] * count
            self._evidence = np.zeros(count)
            self._since_seed = np.full(count, spec.reseed_frames)
            self._last_score = np.full(count, spec.max_pair)
            self._sought = np.zeros(count)
            self._frames = 0
            self._points = 0
            self._widest = 0
        fits: list[Fit | None] = [None] * count
        checked, self._checked = self._checked, None
        sight = None if image.scan is None else Sight(pose, image.scan, self.angles, self.max_range)
        leader = self._class
        sliver = cut and image.rays < spec.min_cut_rays  # cut: the field of view cuts the image
        outlined = sight is not None and pins_by_outline(image, sight.step, spec)
        for index, model in enumerate(self.models):
            fit = None
            start = self._poses[index]
            if self._trailing(index, leader):
                # far behind the leader: registered only every few frames, charged as it
                # last fitted (not its mean, which would keep an early miss for good)
                self._evidence[index] += self._last_score[index] * len(image.points)
                continue
            if checked is not None and checked[0] == index and checked[1] == start:
                fit = checked[2]  # registered already, by _lost
                if fit.inliers < spec.match_inliers:
                    fit = None
            elif start is not None:
                fit = self._register_at(image, index, start)
                if fit.inliers < spec.match_inliers:
                    fit = None
            resought = False
            if fit is not None and sight is not None and seen_through(sight, model, fit, spec):
                # followed onto a pose the laser saw through: sought afresh at once
                fit, resought = None, True
                self._since_seed[index] = spec.reseed_frames
            if fit is None and sliver and start is not None:
                # the field of view cuts the image to a sliver, too little to seek the
                # model from: it keeps its pose, and its pin, for the next whole image
                self._since_seed[index] += 1
                self._last_score[index] = spec.max_pair
                self._evidence[index] += spec.max_pair * len(image.points)
                continue
            if fit is None and self._may_seek(index, len(image.points)):
                self._since_seed[index] = 0
                self._sought[index] = len(image.points)
                found = recognise(image.points, [model], spec, viewpoint=pose[:2], sight=sight)
                fit = None if found is None else found[1]
                # one flat face sought from scratch fits anywhere along the model's faces;
                # against the scan, a face seen whole cannot slide (a bin pushed face-on
                # shows one face), so a model pinned in the track stays pinned
                self._pinned[index] = fit is not None and (
                    model.symmetric
                    or outlined
                    or (resought and self._pinned[index])
                    or pins_by_faces(image, model, fit, pose[:2], spec)
                )
            elif fit is not None and not self._pinned[index]:
                self._pinned[index] = outlined or pins_by_faces(image, model, fit, pose[:2], spec)
            self._since_seed[index] += 1
            self._poses[index] = None if fit is None else fit.pose
            fits[index] = fit
            score = spec.max_pair if fit is None else fit.score
            self._last_score[index] = score
            self._evidence[index] += score * len(image.points)
        self._frames += 1
        self._points += len(image.points)
        self._widest = max(self._widest, image.rays)
        if count == 0:
            self._class = -1
            return None
        self._class = int(np.argmin(self._evidence))
        fit = fits[self._class]
        if fit is None or fit.rms > spec.match_residual or not self._pinned[self._class]:
            return None
        self._held = (self._class, fit.pose)
        return fit
