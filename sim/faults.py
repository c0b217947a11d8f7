"""Faults injected into the world: the laser drops out, a wheel slips, the robot is
wedged, the object is knocked over or moved (:class:`~sim.specs.FaultSpec`).

A :class:`Faults` is ticked once a frame. Each kind of fault strikes at
random, at its configured rate, and the ones that last (dropout, slip, wedge)
end after their time; its generator draws every strike, its start and its
particulars, and nothing else, so a run without faults draws nothing from it.
:attr:`Faults.events` records what struck when, for the run's records: the
robot itself is told nothing and must notice what a fault does from its own
senses.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sim.placements import point_in_disc
from sim.specs import FAULT_KINDS, ExperimenterSpec, FaultSpec
from sim.types import Pose2D
from sim.world import World

__all__ = ["FaultEvent", "Faults"]

_PLACE_TRIES = 100


@dataclass(frozen=True)
class FaultEvent:
    """A fault of ``kind`` struck at ``seconds`` (since the body was made), with what it did."""

    seconds: float
    kind: str
    detail: str = ""


class Faults:
    """The faults of ``spec`` in ``world``, ticked at ``rate_hz``; ``rng`` draws them all."""

    def __init__(
        self,
        world: World,
        spec: FaultSpec,
        experimenter: ExperimenterSpec,
        rate_hz: float,
        rng: np.random.Generator | None,
    ) -> None:
        if spec.any and rng is None:
            raise ValueError("faults: expected a generator when a fault can strike")
        self._world = world
        self._spec = spec
        self._striking = spec.any  # whether any kind strikes at random (read every frame)
        self._experimenter = experimenter
        self._rate = rate_hz
        self._rng = rng
        self._frame = 0
        self._until = dict.fromkeys(FAULT_KINDS, -1)  # the frame a lasting fault ends at
        self._strikes = dict.fromkeys(FAULT_KINDS, 0)
        self._rays: slice | None = None
        self._wheel = 0
        self.events: list[FaultEvent] = []

    def restart(self) -> None:
        """A new episode: every lasting fault ends, and the strikes count from zero."""
        self._end("slip")
        self._end("wedge")
        self._until = dict.fromkeys(FAULT_KINDS, -1)
        self._strikes = dict.fromkeys(FAULT_KINDS, 0)

    def tick(self, object_name: str | None) -> bool:
        """One frame passed: end faults whose time is up, strike new ones. ``object_name``:
        the object on the floor (None: none). Whether the object was moved or knocked
        over (a hand's doing, as the experimenter's flag counts it)."""
        self._frame += 1
        for kind in ("dropout", "slip", "wedge"):
            if self._until[kind] == self._frame:
                self._end(kind)
        if not self._striking:
            return False
        moved = False
        for kind in FAULT_KINDS:
            if self._strikes_now(kind, object_name):
                moved |= self._strike(kind, object_name)
        return moved

    def corrupt(self, ranges: np.ndarray) -> np.ndarray:
        """The scan as the laser reports it: a dropout's rays read ``max_range``."""
        if self._until["dropout"] <= self._frame or self._rays is None:
            return ranges
        out = ranges.copy()
        out[self._rays] = self._world.laser_spec.max_range
        return out

    # --- striking ----------------------------------------------------------

    def _strikes_now(self, kind: str, object_name: str | None) -> bool:
        rate = getattr(self._spec, f"{kind}_per_minute")
        if rate <= 0 or self._until[kind] > self._frame:
            return False
        if self._spec.max_strikes and self._strikes[kind] >= self._spec.max_strikes:
            return False
        if kind in ("knock", "move") and object_name is None:
            return False
        assert self._rng is not None
        chance = -math.expm1(-rate / 60.0 / self._rate)  # of a strike within one frame
        return bool(self._rng.random() < chance)

    def strike(self, kind: str, object_name: str | None) -> bool:
        """Strike a fault of ``kind`` now (as :meth:`tick` would at random); whether the
        object was moved or knocked over. A kind already on, or one of the object's
        with no object on the floor, does nothing."""
        if kind not in FAULT_KINDS:
            raise ValueError(f"fault: expected one of {', '.join(FAULT_KINDS)}, got {kind!r}")
        if self._until[kind] > self._frame or (kind in ("knock", "move") and object_name is None):
            return False
        if self._rng is None:
            raise ValueError("faults: expected a generator to strike a fault")
        return self._strike(kind, object_name)

    def _strike(self, kind: str, object_name: str | None) -> bool:
        assert self._rng is not None
        spec, rng, world = self._spec, self._rng, self._world
        self._strikes[kind] += 1
        seconds = self._frame / self._rate
        detail = ""
        if kind in ("dropout", "slip", "wedge"):
            lasting = getattr(spec, f"{kind}_seconds")
            self._until[kind] = self._frame + max(1, round(lasting * self._rate))
        if kind == "dropout":
            rays = world.laser_spec.rays
            width = max(1, round(spec.dropout_share * rays))
            first = int(rng.integers(0, rays - width + 1))
            self._rays = slice(first, first + width)
            detail = f"rays {first}-{first + width - 1}"
        elif kind == "slip":
            self._wheel = int(rng.integers(0, 2))
            world.set_wheel_grip(self._wheel, spec.slip_friction)
            detail = ("left", "right")[self._wheel] + " wheel"
        elif kind == "wedge":
            world.hold_robot(True)
        elif kind == "knock":
            assert object_name is not None
            world.knock_over(object_name)
            detail = object_name
        elif kind == "move":
            assert object_name is not None
            place = self._free_place(object_name)
            if place is None:
                self._strikes[kind] -= 1
                return False
            world.place_object(object_name, place)
            detail = f"{object_name} to ({place.x:.2f}, {place.y:.2f})"
        self.events.append(FaultEvent(round(seconds, 3), kind, detail))
        return kind in ("knock", "move")

    def _end(self, kind: str) -> None:
        if kind == "slip":
            self._world.set_wheel_grip(self._wheel, None)
        elif kind == "wedge":
            self._world.hold_robot(False)
        elif kind == "dropout":
            self._rays = None
        self._until[kind] = -1

    def _free_place(self, name: str) -> Pose2D | None:
        """A place in the playpen clear of the robot, as the experimenter would choose."""
        assert self._rng is not None
        world, rng = self._world, self._rng
        spec = world.objects_spec.get(name)
        robot = world.robot_pose()
        keep_off = world.robot_spec.radius + spec.footprint_radius + self._experimenter.clearance
        reach = world.world_spec.playpen_radius - self._experimenter.place_margin
        for _ in range(_PLACE_TRIES):
            x, y = point_in_disc(rng, reach)
            if math.hypot(x - robot.x, y - robot.y) >= keep_off:
                return Pose2D(x, y, rng.uniform(-math.pi, math.pi))
        return None
