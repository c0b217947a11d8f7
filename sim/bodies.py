"""Building the playpen's bodies in a pybullet client.

Every function takes the client id explicitly and returns body ids; nothing is
kept at module level. The robot is one multibody: a chassis cylinder with two
driven wheels (revolute joints about the body's y axis) and two frictionless
casters fore and aft (fixed joints), so it can only move by turning its wheels.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from sim.pybullet_quiet import pb
from sim.specs import BoxSpec, CylinderSpec, RobotSpec, WorldSpec

__all__ = ["RobotBody", "build_floor_and_walls", "build_object", "build_robot"]

_CASTER_RADIUS = 0.02
_WHEEL_MASS = 0.3
_CASTER_MASS = 0.05

GREY = (0.6, 0.6, 0.6, 1.0)
DARK = (0.15, 0.15, 0.15, 1.0)
BLUE = (0.2, 0.4, 0.85, 1.0)
GREEN = (0.2, 0.65, 0.3, 1.0)
ORANGE = (0.9, 0.5, 0.15, 1.0)


class RobotBody(NamedTuple):
    """Ids of the robot's multibody and of its two wheel joints."""

    body: int
    left_wheel: int
    right_wheel: int


def build_floor_and_walls(world: WorldSpec, client: int) -> tuple[int, ...]:
    """A floor plane and four static walls enclosing a square room."""
    plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=client)
    floor = pb.createMultiBody(0, plane, physicsClientId=client)
    pb.changeDynamics(floor, -1, lateralFriction=world.floor_friction, physicsClientId=client)
    half = world.room_size / 2.0
    t = world.wall_thickness
    h = world.wall_height
    bodies = [floor]
    for cx, cy, hx, hy in (
        (half + t / 2, 0.0, t / 2, half + t),
        (-half - t / 2, 0.0, t / 2, half + t),
        (0.0, half + t / 2, half + t, t / 2),
        (0.0, -half - t / 2, half + t, t / 2),
    ):
        shape = pb.createCollisionShape(
            pb.GEOM_BOX, halfExtents=(hx, hy, h / 2), physicsClientId=client
        )
        visual = pb.createVisualShape(
            pb.GEOM_BOX, halfExtents=(hx, hy, h / 2), rgbaColor=GREY, physicsClientId=client
        )
        bodies.append(
            pb.createMultiBody(
                0, shape, visual, basePosition=(cx, cy, h / 2), physicsClientId=client
            )
        )
    return tuple(bodies)


def build_robot(robot: RobotSpec, client: int) -> RobotBody:
    """The differential-drive robot, standing at the origin facing +x.

    The base frame sits at axle height; the centre of mass is on the axle so
    the wheels carry the weight and the casters only keep the body level.
    """
    rw = robot.wheel_radius
    chassis_z = robot.clearance + robot.height / 2 - rw
    chassis = pb.createCollisionShape(
        pb.GEOM_CYLINDER,
        radius=robot.radius,
        height=robot.height,
        collisionFramePosition=(0, 0, chassis_z),
        physicsClientId=client,
    )
    chassis_vis = pb.createVisualShape(
        pb.GEOM_CYLINDER,
        radius=robot.radius,
        length=robot.height,
        visualFramePosition=(0, 0, chassis_z),
        rgbaColor=BLUE,
        physicsClientId=client,
    )
    axle = pb.getQuaternionFromEuler((math.pi / 2, 0, 0))
    wheel = pb.createCollisionShape(
        pb.GEOM_CYLINDER,
        radius=rw,
        height=robot.wheel_width,
        collisionFrameOrientation=axle,
        physicsClientId=client,
    )
    wheel_vis = pb.createVisualShape(
        pb.GEOM_CYLINDER,
        radius=rw,
        length=robot.wheel_width,
        visualFrameOrientation=axle,
        rgbaColor=DARK,
        physicsClientId=client,
    )
    caster = pb.createCollisionShape(pb.GEOM_SPHERE, radius=_CASTER_RADIUS, physicsClientId=client)
    wheel_y = robot.radius - robot.wheel_width
    caster_x = robot.radius - 2 * _CASTER_RADIUS
    caster_z = _CASTER_RADIUS - rw
    body = pb.createMultiBody(
        baseMass=robot.mass,
        baseCollisionShapeIndex=chassis,
        baseVisualShapeIndex=chassis_vis,
        basePosition=(0, 0, rw),
        linkMasses=(_WHEEL_MASS, _WHEEL_MASS, _CASTER_MASS, _CASTER_MASS),
        linkCollisionShapeIndices=(wheel, wheel, caster, caster),
        linkVisualShapeIndices=(wheel_vis, wheel_vis, -1, -1),
        linkPositions=(
            (0, wheel_y, 0),
            (0, -wheel_y, 0),
            (caster_x, 0, caster_z),
            (-caster_x, 0, caster_z),
        ),
        linkOrientations=((0, 0, 0, 1),) * 4,
        linkInertialFramePositions=((0, 0, 0),) * 4,
        linkInertialFrameOrientations=((0, 0, 0, 1),) * 4,
        linkParentIndices=(0, 0, 0, 0),
        linkJointTypes=(pb.JOINT_REVOLUTE, pb.JOINT_REVOLUTE, pb.JOINT_FIXED, pb.JOINT_FIXED),
        linkJointAxis=((0, 1, 0), (0, 1, 0), (0, 0, 1), (0, 0, 1)),
        physicsClientId=client,
    )
    pb.changeDynamics(body, -1, lateralFriction=robot.body_friction, physicsClientId=client)
    for link in (0, 1):
        pb.changeDynamics(body, link, lateralFriction=robot.wheel_friction, physicsClientId=client)
    for link in (2, 3):
        pb.changeDynamics(
            body,
            link,
            lateralFriction=0.0,
            rollingFriction=0.0,
            spinningFriction=0.0,
            physicsClientId=client,
        )
    return RobotBody(body=body, left_wheel=0, right_wheel=1)


def build_object(spec: BoxSpec | CylinderSpec, color: tuple[float, ...], client: int) -> int:
    """A free-standing pushable object resting on the floor at the origin."""
    if isinstance(spec, BoxSpec):
        half = (spec.length / 2, spec.width / 2, spec.height / 2)
        shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=client)
        visual = pb.createVisualShape(
            pb.GEOM_BOX, halfExtents=half, rgbaColor=color, physicsClientId=client
        )
    else:
        shape = pb.createCollisionShape(
            pb.GEOM_CYLINDER, radius=spec.radius, height=spec.height, physicsClientId=client
        )
        visual = pb.createVisualShape(
            pb.GEOM_CYLINDER,
            radius=spec.radius,
            length=spec.height,
            rgbaColor=color,
            physicsClientId=client,
        )
    body = pb.createMultiBody(
        spec.mass, shape, visual, basePosition=(0, 0, spec.height / 2), physicsClientId=client
    )
    pb.changeDynamics(body, -1, lateralFriction=spec.friction, physicsClientId=client)
    return body
