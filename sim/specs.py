"""Frozen descriptions of the world the simulator builds.

Each field declares its constraints in its annotation (``spec.fields``) and
each spec checks them when it is made, raising :class:`~spec.fields.BadField`
with the field's name, so a bad value is caught where it is written, not deep
inside pybullet. The application's config composes these specs as its sections; the
simulator never reads a config file itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import Annotated

from spec.fields import (
    BadField,
    Interval,
    NonEmpty,
    NonNegativeFloat,
    NonNegativeInt,
    OneOf,
    PositiveFloat,
    PositiveInt,
    check_fields,
)

__all__ = [
    "FAULT_KINDS",
    "LASER_CASTS",
    "BoxSpec",
    "CylinderSpec",
    "ExperimenterSpec",
    "FaultSpec",
    "LaserSpec",
    "ObjectsSpec",
    "OdometrySpec",
    "RobotSpec",
    "WorldSpec",
    "check_scene",
]


@dataclass(frozen=True)
class WorldSpec:
    """The room, the virtual playpen in its middle, and the physics rate.

    The room is a square of side ``room_size`` with static walls; the playpen is
    a circle of ``playpen_radius`` around the room's centre with no walls.
    ``physics_hz`` and ``solver_iterations`` trade accuracy for speed: 120 Hz
    with 20 iterations moves the robot within 1 % of 240 Hz with 50 (the
    default of pybullet) at a third of the cost (docs/decisions.md).
    """

    room_size: PositiveFloat = 4.0
    wall_height: PositiveFloat = 0.6
    wall_thickness: PositiveFloat = 0.1
    playpen_radius: PositiveFloat = 0.6
    physics_hz: PositiveFloat = 120.0
    solver_iterations: PositiveInt = 20
    gravity: PositiveFloat = 9.81
    floor_friction: NonNegativeFloat = 1.0

    def __post_init__(self) -> None:
        check_fields(self)
        if self.playpen_radius >= self.room_size / 2:
            raise BadField(
                "playpen_radius",
                f"expected less than half the room ({self.room_size / 2} m), "
                f"got {self.playpen_radius}",
            )


@dataclass(frozen=True)
class OdometrySpec:
    """The wheel encoders, and how far what they count is from how the robot moved.

    Each wheel's encoder counts ``ticks_per_rev`` ticks a turn. The wheel's
    effective radius differs from the nominal by ``scale_error`` of it (sd,
    drawn once per body: tyre wear, load), and each frame the travel the
    encoder counted differs from the wheel's by ``slip`` of it (sd: slip on
    the floor, a bump). Defaults from a small differential-drive robot on a
    hard floor: a 12-bit magnetic encoder on the wheel shaft, as on the
    TurtleBot 3's Dynamixel XL430 motors (4096 ticks a turn); wheel odometry
    calibrated to about 1 %, and a few per cent of slip per step.
    """

    ticks_per_rev: PositiveInt = 4096
    scale_error: NonNegativeFloat = 0.01
    slip: NonNegativeFloat = 0.02

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class RobotSpec:
    """A round differential-drive robot, driven through its two wheels.

    ``max_drive`` and ``max_turn`` bound the commands it accepts; ``wheel_force``
    is the motors' maximum torque (N m); ``odometry`` its wheel encoders.
    """

    radius: PositiveFloat = 0.2
    height: PositiveFloat = 0.25
    clearance: NonNegativeFloat = 0.02
    mass: PositiveFloat = 10.0
    wheel_radius: PositiveFloat = 0.05
    wheel_width: PositiveFloat = 0.03
    wheel_friction: NonNegativeFloat = 1.0
    wheel_force: PositiveFloat = 20.0
    body_friction: NonNegativeFloat = 0.3
    max_drive: PositiveFloat = 0.5
    max_turn: PositiveFloat = 1.5
    odometry: OdometrySpec = field(default_factory=OdometrySpec)

    def __post_init__(self) -> None:
        check_fields(self)
        if self.wheel_radius >= self.radius / 2:
            raise BadField(
                "wheel_radius",
                f"expected less than half the robot radius ({self.radius / 2} m), "
                f"got {self.wheel_radius}",
            )
        if self.wheel_width >= self.radius / 2:
            raise BadField(
                "wheel_width",
                f"expected less than half the robot radius ({self.radius / 2} m), "
                f"got {self.wheel_width}",
            )

    @property
    def top(self) -> float:
        """Height of the top of the robot's body above the floor, m."""
        return self.clearance + self.height

    @property
    def track(self) -> float:
        """Distance between the two wheels' contact points, m."""
        return 2.0 * (self.radius - self.wheel_width)


LASER_CASTS = ("exact", "pybullet")
"""How :class:`LaserSpec` rays find their returns (its ``cast``)."""


@dataclass(frozen=True)
class LaserSpec:
    """A planar laser rangefinder on top of the robot.

    ``rays`` rays evenly spaced over ``fov_deg`` centred straight ahead, each at
    the middle of its sector (180 rays over 180 degrees lie at -89.5 ... 89.5
    degrees). A ray with no return reads ``max_range``; a return gets Gaussian
    noise of ``noise_std`` metres.

    ``cast``: how a ray finds its return. ``"exact"`` meets the rays with the
    outlines where the solids cut the laser's plane, in closed form
    (:mod:`sim.raycast`); ``"pybullet"`` casts them with pybullet's ray test,
    which rounds the solids' edges by its collision margin and costs about ten
    times more.
    """

    rays: PositiveInt = 180
    fov_deg: Annotated[float, Interval(gt=0, le=360)] = 180.0
    max_range: PositiveFloat = 4.0
    noise_std: NonNegativeFloat = 0.01
    height: PositiveFloat = 0.3
    cast: Annotated[str, OneOf(LASER_CASTS)] = "exact"

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class BoxSpec:
    """A box-shaped object (the recycling bin): footprint ``length`` x ``width``."""

    length: PositiveFloat = 0.36
    width: PositiveFloat = 0.28
    height: PositiveFloat = 0.45
    mass: PositiveFloat = 1.5
    friction: NonNegativeFloat = 0.4

    def __post_init__(self) -> None:
        check_fields(self)

    @property
    def footprint_radius(self) -> float:
        """Radius of the smallest circle around the footprint, m."""
        return math.hypot(self.length, self.width) / 2.0


@dataclass(frozen=True)
class CylinderSpec:
    """An upright cylinder (the trash can)."""

    radius: PositiveFloat = 0.14
    height: PositiveFloat = 0.5
    mass: PositiveFloat = 1.5
    friction: NonNegativeFloat = 0.4

    def __post_init__(self) -> None:
        check_fields(self)

    @property
    def footprint_radius(self) -> float:
        """Radius of the smallest circle around the footprint, m."""
        return self.radius


@dataclass(frozen=True)
class ObjectsSpec:
    """The two pushable objects. Their order here is their ``object_id``."""

    bin: BoxSpec = field(default_factory=BoxSpec)
    can: CylinderSpec = field(default_factory=CylinderSpec)

    def __post_init__(self) -> None:
        check_fields(self)

    @property
    def names(self) -> tuple[str, ...]:
        """Object names in id order: ``("bin", "can")``."""
        return tuple(f.name for f in fields(self))

    def get(self, name: str) -> BoxSpec | CylinderSpec:
        """The spec of the object called ``name``."""
        if name not in self.names:
            raise BadField("objects", f"expected one of {list(self.names)}, got {name!r}")
        return getattr(self, name)


@dataclass(frozen=True)
class ExperimenterSpec:
    """How the experimenter tends the playpen.

    Episode ``i`` uses ``objects[i % len(objects)]``. A placed object's centre
    lies within ``playpen_radius - place_margin`` of the centre, with at least
    ``clearance`` metres between its footprint circle and the robot.
    """

    objects: Annotated[tuple[str, ...], NonEmpty] = ("bin", "can")
    place_margin: NonNegativeFloat = 0.1
    clearance: NonNegativeFloat = 0.03
    place_tries: PositiveInt = 100

    def __post_init__(self) -> None:
        check_fields(self)


_Share = Annotated[float, Interval(gt=0, le=1)]


@dataclass(frozen=True)
class FaultSpec:
    """Faults the world injects (the config's ``faults`` section); all off by default.

    Each kind strikes at random, ``*_per_minute`` times a simulated minute on
    average (a Poisson process over frames), and never while it is already on;
    ``max_strikes`` > 0 caps the strikes of each kind per episode.

    - *dropout*: for ``dropout_seconds`` a block of ``dropout_share`` of the
      laser's rays (1: the whole scan) reads ``max_range``, no return.
    - *slip*: for ``slip_seconds`` one wheel (either, at random) grips the
      floor with friction ``slip_friction`` only, so it spins and slides.
    - *wedge*: for ``wedge_seconds`` the robot is held fast where it stands, as
      if wedged against a wall: its wheels turn, it goes nowhere.
    - *knock*: the object on the floor is knocked over onto its side.
    - *move*: the object on the floor is lifted to another free place, as by a
      hand, mid-task.
    """

    dropout_per_minute: NonNegativeFloat = 0.0
    dropout_seconds: PositiveFloat = 1.0
    dropout_share: _Share = 0.25
    slip_per_minute: NonNegativeFloat = 0.0
    slip_seconds: PositiveFloat = 3.0
    slip_friction: NonNegativeFloat = 0.02
    wedge_per_minute: NonNegativeFloat = 0.0
    wedge_seconds: PositiveFloat = 3.0
    knock_per_minute: NonNegativeFloat = 0.0
    move_per_minute: NonNegativeFloat = 0.0
    max_strikes: NonNegativeInt = 0

    def __post_init__(self) -> None:
        check_fields(self)

    @property
    def any(self) -> bool:
        """Whether any fault can strike."""
        return any(getattr(self, f"{kind}_per_minute") > 0 for kind in FAULT_KINDS)


FAULT_KINDS = ("dropout", "slip", "wedge", "knock", "move")
"""The kinds of fault :class:`FaultSpec` can inject, in the order they are drawn."""


def check_scene(
    world: WorldSpec,
    robot: RobotSpec,
    laser: LaserSpec,
    objects: ObjectsSpec,
    experimenter: ExperimenterSpec,
) -> None:
    """Check that the specs fit together; raise :class:`BadField` naming the field.

    The laser must sit above the robot's body (so no ray can hit the robot) and
    below the top of every object (or it would never see them), and every
    object the experimenter uses must exist and fit in the playpen.
    """
    if laser.height <= robot.top:
        raise BadField(
            "laser.height",
            f"expected above the top of the robot's body ({robot.top} m), got {laser.height}",
        )
    for name in objects.names:
        spec = objects.get(name)
        if laser.height >= spec.height:
            raise BadField(
                "laser.height",
                f"expected below the top of the {name} ({spec.height} m), got {laser.height}",
            )
    if laser.max_range <= robot.radius:
        raise BadField(
            "laser.max_range",
            f"expected more than the robot radius ({robot.radius} m), got {laser.max_range}",
        )
    for name in experimenter.objects:
        if name not in objects.names:
            raise BadField(
                "experimenter.objects",
                f"expected names from {list(objects.names)}, got {name!r}",
            )
    if experimenter.place_margin >= world.playpen_radius:
        raise BadField(
            "experimenter.place_margin",
            f"expected less than the playpen radius ({world.playpen_radius} m), "
            f"got {experimenter.place_margin}",
        )
