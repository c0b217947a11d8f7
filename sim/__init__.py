"""The simulated playpen: a pybullet room, a differential-drive robot with a
laser rangefinder, two pushable objects, the experimenter who tends them and
the exploration policy.

Layer rule: imports nothing of Playpen's but ``spec`` (the field vocabulary
its specs are checked in); the robot that lives in it (its body, its law
runner, the Gymnasium environment) is the ``agent`` layer above, and the
application imports it too.
"""

from sim.experimenter import Experimenter
from sim.policies import ExplorationPolicy
from sim.specs import (
    BoxSpec,
    CylinderSpec,
    ExperimenterSpec,
    LaserSpec,
    ObjectsSpec,
    RobotSpec,
    WorldSpec,
    check_scene,
)
from sim.types import Command, Pose2D, wrap_angle
from sim.world import World

__all__ = [
    "BoxSpec",
    "Command",
    "CylinderSpec",
    "Experimenter",
    "ExperimenterSpec",
    "ExplorationPolicy",
    "LaserSpec",
    "ObjectsSpec",
    "Pose2D",
    "RobotSpec",
    "World",
    "WorldSpec",
    "check_scene",
    "wrap_angle",
]
