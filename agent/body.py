"""The robot's body: a world to act in, its own senses, and the experimenter.

A :class:`Body` owns one simulated :class:`~sim.world.World` and, when it is
given the robot's learned perception (:class:`Perception`: the background
grid and shape library grounding learned while exploring), grounds every
scan online. With a generator for the experimenter's hand it also has an
:class:`~sim.experimenter.Experimenter`, who set the robot down and tends
the playpen.

Two calls make the robot's loop. :meth:`Body.sense` returns a
:class:`Sensed` frame: the :class:`Percept` (what the robot perceives: its
pose, the scan, the grounded features), which is all a policy may decide
from, and the :class:`Truth` (the simulator's poses and the experimenter's
hand), which is kept for records and for judging. :meth:`Body.act` holds a
command for one frame: it is sent when it differs from the last, the
physics steps one frame, the world's faults (``spec.faults``,
:mod:`sim.faults`; none by default) strike or end, and the experimenter looks
at the playpen. A fault is never told to the robot: it shows only in what the
robot senses (a scan with rays dropped, a wheel that slips, a body that does
not move, an object that is not where it was or not as it was).

The robot's pose in the percept is, with ``pose_source = "estimate"``, its
own: dead-reckoned from its wheel encoders (:mod:`agent.odometry`, also in
the percept) from where it was set down, and localised against the
background (:mod:`grounding.localise`: against the learned grid's surface
when the body is given perception, else mapping as it goes). Where it was set
down it is told, as an operator tells a localiser: exactly when it maps as it
goes (that pose is its map's frame), roughly when it has a map (errors of sd
``localise.start_error`` and ``start_heading_error``, drawn with the
encoders' generator), and it then finds itself on the map. With
``"truth"`` it is the simulator's (the pose noise of grounding's features is
then the only error on it). The truth is in :class:`Truth` either way.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Self

import numpy as np

from agent.errors import AgentError
from agent.odometry import Odometry
from agent.specs import BodySpec
from grounding.grounder import Grounder
from grounding.localise import Localiser, grid_map
from grounding.occupancy import OccupancyGrid
from grounding.shapes import ShapeModel
from grounding.specs import GroundingSpec
from sim.encoders import Encoders
from sim.experimenter import Experimenter
from sim.faults import Faults
from sim.types import Command, Pose2D
from sim.world import World

__all__ = ["FILM_PIXELS", "Body", "Percept", "Perception", "Sensed", "Truth"]

FILM_PIXELS = 240
"""The side of a filmed picture (px): 6 mm a pixel over the 1.5 m the camera sees. pybullet's
software renderer takes time in proportion to the pixels, 13 ms a picture at 240 against
23 ms at 320, and a push demo's film was most of the demo's wall time."""


@dataclass(frozen=True)
class Perception:
    """What the robot perceives with online: the background grid and shape library it
    learned, and how grounding is set up. Without models the object's image is
    still found (its bearing and distance), but not its pose."""

    grid: OccupancyGrid
    models: tuple[ShapeModel, ...]
    spec: GroundingSpec

    @property
    def spreads(self) -> tuple[float, ...]:
        """How far each shape class stands out beyond its nearest face (m), by class
        (:attr:`~grounding.shapes.ShapeModel.spread`)."""
        return tuple(model.spread for model in self.models)


@dataclass(frozen=True, eq=False)
class Percept:
    """One frame as the robot perceives it: the time (s), its pose, the laser's ranges
    and the grounded features by name (empty without :class:`Perception`), its
    pose by dead reckoning from the wheel encoders (:mod:`agent.odometry`), the
    object's track (-1: not seen, or no perception) and whether the robot saw now
    that the object was moved by a hand, ``object_moved_ago`` frames ago (its track
    broke where no motion explains it, :class:`~grounding.grounder.FrameGrounding`), and
    whether the field of view cuts the object's image (``object_cut``), and the shape
    class (the index of its model in the perception's library) it was recognised
    as (``object_class``; -1: not recognised)."""

    time: float
    pose: Pose2D
    ranges: np.ndarray
    features: Mapping[str, tuple[float, ...]]
    odometry: Pose2D | None = None
    object_track: int = -1
    object_moved: bool = False
    object_moved_ago: int = 0
    object_cut: bool = False
    object_class: int = -1

    def __eq__(self, other: object) -> bool:
        """Field by field, arrays and features compared whole (NaN equal to NaN), so that
        two frames sensed alike compare equal (Gymnasium's checks compare infos)."""
        if not isinstance(other, Percept):
            return NotImplemented
        same = (self.time, self.pose, self.odometry, self.object_track) == (
            other.time,
            other.pose,
            other.odometry,
            other.object_track,
        )
        return (
            same
            and (self.object_moved, self.object_moved_ago, self.object_cut, self.object_class)
            == (other.object_moved, other.object_moved_ago, other.object_cut, other.object_class)
            and np.array_equal(self.ranges, other.ranges, equal_nan=True)
            and self.features.keys() == other.features.keys()
            and all(
                np.array_equal(v, other.features[k], equal_nan=True)
                for k, v in self.features.items()
            )
        )

    __hash__ = None  # type: ignore[assignment]  # it holds arrays


@dataclass(frozen=True)
class Truth:
    """The simulator's view of one frame, for records and judging only: the robot's
    pose, the object on the floor (its index among the world's objects, -1 when
    none) and its pose, and whether the experimenter's hand moved it since the
    last frame (or put it down at this one)."""

    robot: Pose2D
    object_id: int
    object_pose: Pose2D | None
    hand_moved: bool


@dataclass(frozen=True)
class Sensed:
    """A frame: what the robot perceives, and apart from it what was true."""

    percept: Percept
    truth: Truth


class Body:
    """The robot in its world (see the module docstring). Use as a context manager.

    ``noise_rng`` draws the laser's noise; ``hand_rng``, when given, the
    experimenter's placements (the robot is set down at once);
    ``grounding_rng`` the noise of grounding's pose features; ``odometry_rng``, when
    given, the wheel encoders' errors (``robot.odometry``) and the error of the
    set-down pose the robot is told when it has a map (without it both are
    exact); ``faults_rng`` the faults the world injects (``spec.faults``; needed
    only when one can strike). ``film_every``:
    keep a picture from above every that many frames (:attr:`film`), of
    :data:`FILM_PIXELS` a side.
    """

    def __init__(
        self,
        spec: BodySpec,
        noise_rng: np.random.Generator,
        hand_rng: np.random.Generator | None = None,
        perception: Perception | None = None,
        grounding_rng: np.random.Generator | None = None,
        film_every: int | None = None,
        odometry_rng: np.random.Generator | None = None,
        faults_rng: np.random.Generator | None = None,
    ) -> None:
        self.spec = spec
        self.world = World(spec.world, spec.robot, spec.laser, spec.objects, noise_rng)
        self._steps = self.world.steps_per_frame(spec.rate_hz)
        self.grounder = None
        if perception is not None:
            if grounding_rng is None:
                raise ValueError("grounding_rng: expected a generator when perceiving online")
            self.grounder = Grounder(
                perception.grid,
                self.world.angles,
                spec.laser.max_range,
                perception.spec,
                list(perception.models),
                grounding_rng,
            )
        self.experimenter = None
        if hand_rng is not None:
            self.experimenter = Experimenter(self.world, spec.experimenter, hand_rng)
            self.experimenter.set_robot_down()
        self.encoders = Encoders(self.world, spec.robot.odometry, odometry_rng)
        self._told_rng = odometry_rng
        self.faults = Faults(self.world, spec.faults, spec.experimenter, spec.rate_hz, faults_rng)
        self._background = None
        self._localise = spec.localise
        if perception is not None and spec.pose_source == "estimate":
            try:
                self._background, self._localise = grid_map(perception.grid, spec.localise)
            except ValueError:  # fewer than three surface points
                raise AgentError(
                    "perception: its grid keeps no surface to localise against (a "
                    "perception.npz from before 2026-12-16); explore again "
                    '(`playpen explore --force`), or set grounding.pose_source = "truth"'
                ) from None
        self.localiser: Localiser | None = None
        self._set_down(self.world.robot_pose())
        self.frame = 0
        self.percept: Percept | None = None
        self.film: list[np.ndarray] = []
        self._film_every = film_every
        self._placed: str | None = None
        self._moved = True
        self._last: Command | None = None

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Close the world's simulator."""
        self.world.close()

    @property
    def seconds(self) -> float:
        """Simulated time since the body was made (s)."""
        return self.frame / self.spec.rate_hz

    # --- setting the scene ------------------------------------------------

    def present(self, name: str) -> None:
        """The experimenter begins a turn with object ``name`` (the others are taken away)."""
        if self.experimenter is None:
            raise ValueError("present: this body has no experimenter (no hand_rng)")
        self.experimenter.start(name)
        self._moved = True

    def stage(self, name: str, pose: Pose2D, robot: Pose2D) -> None:
        """Set a scene by hand: object ``name`` alone on the floor at ``pose``, the robot at
        rest at ``robot`` (a push's start)."""
        for other in self.world.object_names:
            self.world.park_object(other)
        self.world.place_object(name, pose)
        self.world.reset_robot(robot)
        self.faults.restart()
        self._set_down(robot)
        self._placed = name

    def _set_down(self, pose: Pose2D) -> None:
        """The robot was set down at ``pose``: what it knows of where it is starts where
        it is told it is (see the module docstring)."""
        self.encoders.restart()
        error = self._start_error()
        told = pose
        if error is not None and self._told_rng is not None:
            dx, dy = self._told_rng.normal(0.0, error[0], 2)
            turn = float(self._told_rng.normal(0.0, error[1]))
            told = Pose2D(pose.x + float(dx), pose.y + float(dy), pose.yaw + turn)
        self.odometry = Odometry(self.spec.robot, told)
        if self.spec.pose_source == "estimate":
            self.localiser = Localiser(
                self.world.angles,
                self.spec.laser.max_range,
                self._localise,
                told,
                self._background,
                error,
                self.spec.noise_z,
            )

    def _start_error(self) -> tuple[float, float] | None:
        """The sd of the told set-down pose's error (m, rad); None when it is exact (no
        map to find itself on: there is one only with perception and the estimate)."""
        if self._background is None:
            return None
        return self.spec.localise.start_error, self.spec.localise.start_heading_error

    # --- a frame: sensed, then acted on (agent.loop runs them) ---------------

    def sense(self) -> Sensed:
        """Sense the present frame: scan, ground (with perception), and note the truth."""
        world = self.world
        true = world.robot_pose()
        object_id = self._object_id()
        object_pose = world.object_pose(world.object_names[object_id]) if object_id >= 0 else None
        ranges = self.faults.corrupt(world.scan(true))
        odometry = self.odometry.update(self.encoders.read())
        pose = true
        if self.localiser is not None:
            pose = Pose2D(*self.localiser.step(ranges, odometry))
        features: Mapping[str, tuple[float, ...]] = {}
        track, moved, ago, cut, named = -1, False, 0, False, -1
        if self.grounder is not None:
            frame = self.grounder.step(ranges, np.asarray(pose), self.seconds)
            features, track = frame.features, frame.track
            moved, ago, cut, named = frame.moved, frame.moved_ago, frame.cut, frame.object_class
        if self._film_every and self.frame % self._film_every == 0:
            self.film.append(world.render_top(FILM_PIXELS, FILM_PIXELS))
        self.percept = Percept(
            self.seconds, pose, ranges, features, odometry, track, moved, ago, cut, named
        )
        sensed = Sensed(self.percept, Truth(true, object_id, object_pose, self._moved))
        return sensed

    def act(self, command: Command) -> None:
        """Hold ``command`` for one frame: sent when new, physics stepped, playpen tended."""
        if command != self._last:
            self.world.command(command)
            self._last = command
        self.world.step(self._steps)
        self.frame += 1
        struck = self.faults.tick(self._floor_object())
        tended = self.experimenter.tend() if self.experimenter is not None else False
        self._moved = struck or tended

    def inject(self, kind: str) -> None:
        """Strike a fault of ``kind`` now (:class:`~sim.faults.Faults`); it shows from the
        next frame on."""
        self._moved |= self.faults.strike(kind, self._floor_object())

    def _floor_object(self) -> str | None:
        index = self._object_id()
        return None if index < 0 else self.world.object_names[index]

    def _object_id(self) -> int:
        if self.experimenter is not None:
            return self.experimenter.object_id
        if self._placed is None:
            return -1
        return self.world.object_names.index(self._placed)
