"""Every shape model followed along one track: which the object is, and its pose.

Within a track each model of the library is registered to each image from
its own previous pose (:func:`grounding.icp.register`), and sought afresh
(:func:`grounding.library.recognise`) when that fails, and every
``reseed_frames`` frames while it holds, in case a fresh seek fits clearly
better (a box model followed a quarter turn off, its short face laid on the
long one). The evidence against a model is the sum, over the track's frames,
of each image point's distance to it (capped at ``max_pair``), each frame's
fading by half over ``_EVIDENCE_HALF_LIFE`` frames, and the track's class is
the model with the least. A pose is reported only once the model has been pinned down in the
track (:mod:`grounding.pinning`), and never one the laser saw through
(:mod:`grounding.visibility`). :class:`ModelFollower` keeps this per-model
bookkeeping for :class:`grounding.grounder.Grounder`, which keeps the track,
the image features and whether the object was moved.
"""

from __future__ import annotations

import numpy as np

from grounding.icp import Fit, register
from grounding.library import recognise, seen_through
from grounding.pinning import pins_by_faces, pins_by_outline
from grounding.segment import ObjectImage
from grounding.shapes import ShapeModel
from grounding.specs import GroundingSpec
from grounding.visibility import Sight

__all__ = ["ModelFollower"]

# Once a track has _SETTLE_FRAMES frames, a model with _TRAILING_RATIO times the
# leader's evidence against it is registered only every _TRAILING_EVERY frames.
_SETTLE_FRAMES = 10
_TRAILING_RATIO = 2.0
_TRAILING_EVERY = 5
# A model whose seek failed is sought again, before reseed_frames, once the image has
# _RESEEK_GROWTH times the points it was last sought on (ModelFollower._may_seek).
_RESEEK_GROWTH = 2.0
# A followed model is sought afresh every reseed_frames frames, and takes the fresh fit
# when its score is below _AFRESH_RATIO of the followed one's (ModelFollower._checked_afresh).
_AFRESH_RATIO = 0.8
# The evidence against a model fades by half every _EVIDENCE_HALF_LIFE frames of its track.
_EVIDENCE_HALF_LIFE = 20
_EVIDENCE_DECAY = 0.5 ** (1 / _EVIDENCE_HALF_LIFE)


class ModelFollower:
    """The library's models followed along the current track (module docstring).

    ``leader``: the index of the model with least evidence against it (the
    track's class; -1 before any image); ``held``: the leader and the pose it
    was last reported at, while the track lasts; ``widest``: the rays of the
    track's largest image.
    """

    def __init__(
        self,
        models: list[ShapeModel],
        spec: GroundingSpec,
        angles: np.ndarray,
        max_range: float,
    ) -> None:
        self.models = models
        self.spec = spec
        self.angles = angles
        self.max_range = max_range
        self.leader = -1
        self.held: tuple[int, tuple[float, float, float]] | None = None
        self.widest = 0
        self._poses: list[tuple[float, float, float] | None] = []
        self._evidence = np.zeros(0)
        self._since_seed = np.zeros(0, dtype=int)
        self._last_score = np.zeros(0)  # per model: its last registration's score
        self._sought = np.zeros(0)  # per model: the points of the image it was last sought on
        self._pinned: list[bool] = []  # per model: its pose has been pinned down in this track
        self._checked: tuple[int, tuple[float, float, float] | None, Fit] | None = None
        self._frames = 0  # frames of the current track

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

    def lost(self, image: ObjectImage) -> bool:
        """Whether the track's own model no longer fits where it was: the object was moved.

        A push moves an object a little between frames, and the model follows;
        a hand lifting it to a new place, or turning it, leaves the model's
        previous pose explaining little of the new image.
        """
        if self.held is None:
            return False
        # from where a model was followed to at the last frame: the last reported pose
        # may be frames old (a pushed bin unpinned or seen through for a few frames
        # has moved on, and registering there split its track as if a hand had moved
        # it); else the last reported pose, with its own model: another model's pose
        # is read in another frame
        index, start = self.held
        for i in (index, self.leader, *range(len(self._poses))):
            if 0 <= i < len(self._poses) and self._poses[i] is not None:
                index, start = i, self._poses[i]
                break
        fit = self.register_at(image, index, start)
        self._checked = (index, start, fit)
        return fit.inliers < self.spec.match_inliers

    def register_at(self, image: ObjectImage, index: int, pose: tuple[float, float, float]) -> Fit:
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

    def _checked_afresh(
        self, image: ObjectImage, index: int, fit: Fit, pose: np.ndarray, sight: Sight | None
    ) -> Fit:
        """The followed ``fit`` of model ``index``, or the fit a fresh seek finds if that
        one fits the image clearly better (its score below ``_AFRESH_RATIO`` of the
        followed one's).

        Followed from its previous pose, a model keeps the pose it was first found
        at; one face of a box, found first, fits a box model turned a quarter, its
        short face laid on the long one, with the centre 4-5 cm too far (the ends of
        the image hang beyond the model's face, which the scan does not contradict).
        The robot pushing it face-on then saw the bin 5 cm from where it stood to
        the end of the push (fresh seeds 443, 445; 3 of the 7 pushes of seed 443's
        bin that missed their goal)."""
        self._since_seed[index] = 0
        self._sought[index] = len(image.points)
        found = recognise(
            image.points, [self.models[index]], self.spec, viewpoint=pose[:2], sight=sight
        )
        if found is not None and found[1].score < _AFRESH_RATIO * fit.score:
            return found[1]
        return fit

    def fit(self, image: ObjectImage, pose: np.ndarray, new_track: bool, cut: bool) -> Fit | None:
        """Register every model; the track's class is the one with least evidence against it.

        Evidence against a model is the sum, over the track's frames, of each
        image point's distance to the model (capped at ``max_pair``), fading by
        half every ``_EVIDENCE_HALF_LIFE`` frames: a model charged in full while
        its seek failed, or while it followed a wrong pose, is overtaken by
        nothing worse than how it fits now (on fresh seed 443 a bin model
        followed a quarter turn off led for the rest of a push on the evidence
        of the frames before its rival was found right). Each model
        is registered from its own previous pose; a model whose fit fails is
        sought afresh (from a ring of headings) at most every
        ``reseed_frames`` frames, or sooner once the image has grown
        (:meth:`_may_seek`), and a model that fits is sought afresh every
        ``reseed_frames`` frames too, taking the fresh fit if it is clearly
        better (:meth:`_checked_afresh`); a model far behind the leader of a settled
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
            self.held = None
            self._poses = [None] * count
            self._pinned = [False] * count
            self._evidence = np.zeros(count)
            self._since_seed = np.full(count, spec.reseed_frames)
            self._last_score = np.full(count, spec.max_pair)
            self._sought = np.zeros(count)
            self._frames = 0
            self.widest = 0
        fits: list[Fit | None] = [None] * count
        self._evidence *= _EVIDENCE_DECAY  # the evidence of older frames fades
        checked, self._checked = self._checked, None
        sight = None if image.scan is None else Sight(pose, image.scan, self.angles, self.max_range)
        leader = self.leader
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
                fit = checked[2]  # registered already, by lost
                if fit.inliers < spec.match_inliers:
                    fit = None
            elif start is not None:
                fit = self.register_at(image, index, start)
                if fit.inliers < spec.match_inliers:
                    fit = None
            resought = False
            if fit is not None and sight is not None and seen_through(sight, model, fit, spec):
                # followed onto a pose the laser saw through: sought afresh at once
                fit, resought = None, True
                self._since_seed[index] = spec.reseed_frames
            if (
                fit is not None
                and not sliver
                and self._since_seed[index] >= spec.reseed_frames
                and len(image.points) >= spec.class_min_rays
            ):
                fit = self._checked_afresh(image, index, fit, pose, sight)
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
        self.widest = max(self.widest, image.rays)
        if count == 0:
            self.leader = -1
            return None
        self.leader = int(np.argmin(self._evidence))
        fit = fits[self.leader]
        if fit is None or fit.rms > spec.match_residual or not self._pinned[self.leader]:
            return None
        self.held = (self.leader, fit.pose)
        return fit
