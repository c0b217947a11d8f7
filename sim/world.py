"""The playpen world: one pybullet client holding the room, robot and objects.

:class:`World` owns its client (``pybullet.DIRECT``) and closes it; every call
passes that client id. The robot moves only by its wheel motors: a command
(drive, turn) becomes two wheel speeds, and :meth:`World.step` advances the
physics. :meth:`World.scan` casts the laser's rays in one batch: in closed form
against where the solids cut the laser's plane (:mod:`sim.raycast`), or with
pybullet's ray test (``laser.cast``).
"""

from __future__ import annotations

import math

import numpy as np

import sim.raycast as raycast
from sim.bodies import GREEN, ORANGE, build_floor_and_walls, build_object, build_robot
from sim.pybullet_quiet import pb
from sim.specs import BoxSpec, LaserSpec, ObjectsSpec, RobotSpec, WorldSpec
from sim.types import Command, Pose2D
from spec.fields import BadField

__all__ = ["World"]

_COLORS = (GREEN, ORANGE)
_RAY_START = 0.01  # rays start this far from the laser's centre, m


class World:
    """A pybullet playpen. Use as a context manager, or call :meth:`close`.

    ``rng`` draws the laser's range noise and nothing else.
    """

    def __init__(
        self,
        world: WorldSpec,
        robot: RobotSpec,
        laser: LaserSpec,
        objects: ObjectsSpec,
        rng: np.random.Generator,
    ) -> None:
        self.world_spec = world
        self.robot_spec = robot
        self.laser_spec = laser
        self.objects_spec = objects
        self._rng = rng
        if laser.height <= robot.top:
            raise BadField(
                "laser.height",
                f"expected above the top of the robot's body ({robot.top} m), got {laser.height}",
            )
        self._client = pb.connect(pb.DIRECT)
        try:
            self._build()
        except Exception:
            pb.disconnect(physicsClientId=self._client)
            raise
        fov = math.radians(laser.fov_deg)
        spacing = fov / laser.rays
        self.angles = -fov / 2 + spacing * (np.arange(laser.rays) + 0.5)
        self._cos = np.cos(self.angles)
        self._sin = np.sin(self.angles)
        self._ray_start = _RAY_START
        self._half_track_over_r = robot.track / 2 / robot.wheel_radius
        self._command = Command(0.0, 0.0)
        self._hold: int | None = None

    # --- life cycle -------------------------------------------------------

    def _build(self) -> None:
        c = self._client
        pb.setGravity(0, 0, -self.world_spec.gravity, physicsClientId=c)
        pb.setTimeStep(1.0 / self.world_spec.physics_hz, physicsClientId=c)
        pb.setPhysicsEngineParameter(
            numSolverIterations=self.world_spec.solver_iterations,
            deterministicOverlappingPairs=1,
            physicsClientId=c,
        )
        self._static = build_floor_and_walls(self.world_spec, c)
        self._robot = build_robot(self.robot_spec, c)
        self._objects = {
            name: build_object(self.objects_spec.get(name), _COLORS[i % len(_COLORS)], c)
            for i, name in enumerate(self.objects_spec.names)
        }
        for name in self._objects:
            self.park_object(name)
        self._walls = raycast.edges_of(self._wall_sections())
        # per object, what the closed-form cast reads of it every scan: its body, its
        # spec, how far from its centre it may reach, and a box's half extents
        self._solids = []
        for name, body in self._objects.items():
            spec = self.objects_spec.get(name)
            half = None
            if isinstance(spec, BoxSpec):
                half = np.array((spec.length, spec.width, spec.height)) / 2.0
            self._solids.append((body, spec, math.hypot(spec.footprint_radius, spec.height), half))

    def _wall_sections(self) -> list[np.ndarray]:
        """Where the walls cut the laser's plane (they never move)."""
        sections = []
        for body in self._static[1:]:
            (shape,) = pb.getCollisionShapeData(body, -1, physicsClientId=self._client)
            half = np.asarray(shape[3]) / 2.0
            centre, _ = pb.getBasePositionAndOrientation(body, physicsClientId=self._client)
            section = raycast.box_section(
                np.asarray(centre), np.eye(3), half, self.laser_spec.height
            )
            if section is not None:
                sections.append(section)
        return sections

    def close(self) -> None:
        """Disconnect the pybullet client. Safe to call twice."""
        if self._client >= 0:
            pb.disconnect(physicsClientId=self._client)
            self._client = -1

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def client(self) -> int:
        """The pybullet client id (for renderers and bare benchmark loops)."""
        return self._client

    @property
    def robot_body(self) -> int:
        """The robot's pybullet body id (its wheel joints are 0 and 1)."""
        return self._robot.body

    def steps_per_frame(self, rate_hz: float) -> int:
        """Physics steps in one sensing frame at ``rate_hz``; must divide evenly."""
        steps = self.world_spec.physics_hz / rate_hz
        if rate_hz <= 0 or steps < 1 or abs(steps - round(steps)) > 1e-9:
            raise BadField(
                "rate_hz",
                f"expected a rate that divides physics_hz ({self.world_spec.physics_hz}) "
                f"into whole steps, got {rate_hz}",
            )
        return round(steps)

    # --- robot ------------------------------------------------------------

    def reset_robot(self, pose: Pose2D) -> None:
        """Put the robot, at rest, at ``pose`` (a set-up step, not a motion); a hold on it
        is let go."""
        self.hold_robot(False)
        quat = pb.getQuaternionFromEuler((0, 0, pose.yaw))
        c = self._client
        body = self._robot.body
        pb.resetBasePositionAndOrientation(
            body, (pose.x, pose.y, self.robot_spec.wheel_radius), quat, physicsClientId=c
        )
        pb.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=c)
        for joint in (self._robot.left_wheel, self._robot.right_wheel):
            pb.resetJointState(body, joint, 0.0, 0.0, physicsClientId=c)
        self.command(Command(0.0, 0.0))

    def command(self, command: Command) -> None:
        """Set the wheel motors so the robot drives and turns as commanded."""
        spec = self.robot_spec
        if abs(command.drive) > spec.max_drive or abs(command.turn) > spec.max_turn:
            raise BadField(
                "command",
                f"expected |drive| <= {spec.max_drive} and |turn| <= {spec.max_turn}, "
                f"got {tuple(command)}",
            )
        self._command = command
        forward = command.drive / spec.wheel_radius
        spin = command.turn * self._half_track_over_r
        pb.setJointMotorControlArray(
            self._robot.body,
            (self._robot.left_wheel, self._robot.right_wheel),
            pb.VELOCITY_CONTROL,
            targetVelocities=(forward - spin, forward + spin),
            forces=(spec.wheel_force, spec.wheel_force),
            physicsClientId=self._client,
        )

    def wheel_angles(self) -> tuple[float, float]:
        """How far the left and right wheels have turned since the robot was last
        set down (rad, forward positive): what their encoders measure."""
        states = pb.getJointStates(
            self._robot.body,
            (self._robot.left_wheel, self._robot.right_wheel),
            physicsClientId=self._client,
        )
        return (float(states[0][0]), float(states[1][0]))

    def robot_pose(self) -> Pose2D:
        """The robot's true planar pose."""
        return self._pose_of(self._robot.body)

    def set_wheel_grip(self, wheel: int, friction: float | None) -> None:
        """Wheel ``wheel``'s (0 left, 1 right) friction with the floor: ``friction``, or the
        robot's own (``robot.wheel_friction``) with None (a slipping wheel, and after)."""
        grip = self.robot_spec.wheel_friction if friction is None else friction
        joint = (self._robot.left_wheel, self._robot.right_wheel)[wheel]
        pb.changeDynamics(
            self._robot.body, joint, lateralFriction=grip, physicsClientId=self._client
        )

    def hold_robot(self, held: bool) -> None:
        """Hold the robot's body fast where it stands (wedged), or let it go."""
        c = self._client
        if held and self._hold is None:
            (x, y, z), quat = pb.getBasePositionAndOrientation(self._robot.body, physicsClientId=c)
            self._hold = pb.createConstraint(
                self._robot.body,
                -1,
                -1,
                -1,
                pb.JOINT_FIXED,
                (0, 0, 0),
                (0, 0, 0),
                (x, y, z),
                childFrameOrientation=quat,
                physicsClientId=c,
            )
        elif not held and self._hold is not None:
            pb.removeConstraint(self._hold, physicsClientId=c)
            self._hold = None

    # --- objects ----------------------------------------------------------

    @property
    def object_names(self) -> tuple[str, ...]:
        """Names of the objects, in id order."""
        return self.objects_spec.names

    def place_object(self, name: str, pose: Pose2D) -> None:
        """Put object ``name`` upright and at rest at ``pose`` (the experimenter's hand)."""
        spec = self.objects_spec.get(name)
        body = self._objects[name]
        quat = pb.getQuaternionFromEuler((0, 0, pose.yaw))
        c = self._client
        pb.resetBasePositionAndOrientation(
            body, (pose.x, pose.y, spec.height / 2), quat, physicsClientId=c
        )
        pb.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=c)

    def knock_over(self, name: str) -> None:
        """Lay object ``name`` on its side where it stands (its own x axis stays level)."""
        spec = self.objects_spec.get(name)
        pose = self.object_pose(name)
        rest = getattr(spec, "radius", None) or spec.width / 2  # the side it comes to lie on
        quat = pb.getQuaternionFromEuler((math.pi / 2, 0, pose.yaw))
        c = self._client
        body = self._objects[name]
        pb.resetBasePositionAndOrientation(body, (pose.x, pose.y, rest), quat, physicsClientId=c)
        pb.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=c)

    def park_object(self, name: str) -> None:
        """Take object ``name`` out of the room, far beyond the walls."""
        index = self.object_names.index(name)
        far = 10.0 * self.world_spec.room_size
        self.place_object(name, Pose2D(far, far + 3.0 * index, 0.0))

    def object_pose(self, name: str) -> Pose2D:
        """The true planar pose of object ``name``."""
        return self._pose_of(self._objects[name])

    def object_upright(self, name: str, max_tilt: float = math.radians(30)) -> bool:
        """Whether object ``name`` stands within ``max_tilt`` of upright."""
        _, quat = pb.getBasePositionAndOrientation(
            self._objects[name], physicsClientId=self._client
        )
        x, y, _, _ = quat
        # z component of the body's up axis in the world frame
        up_z = 1.0 - 2.0 * (x * x + y * y)
        return up_z >= math.cos(max_tilt)

    # --- time and sensing ------------------------------------------------

    def step(self, steps: int = 1) -> None:
        """Advance the physics by ``steps`` fixed time steps."""
        c = self._client
        for _ in range(steps):
            pb.stepSimulation(physicsClientId=c)

    def scan(self, pose: Pose2D | None = None) -> np.ndarray:
        """One laser scan: ranges in m (float64), one per ray of :attr:`angles`.

        ``pose`` is the robot's current pose if the caller has it already.

        The laser sits on top of the robot, above its body (``check_scene``
        insists), so no ray can hit the robot; ranges are measured from the
        laser's centre, over the robot's centre. A ray with no return reads
        ``max_range`` exactly; returns get Gaussian noise and are clipped to
        the sensor's span.
        """
        laser = self.laser_spec
        if pose is None:
            pose = self.robot_pose()
        cos = np.cos(pose.yaw) * self._cos - np.sin(pose.yaw) * self._sin
        sin = np.sin(pose.yaw) * self._cos + np.cos(pose.yaw) * self._sin
        ranges = None
        if laser.cast == "exact":
            origin = np.array((pose.x, pose.y))
            ranges = self._cast_exact(origin, np.column_stack((cos, sin)))
        if ranges is None:
            ranges = self._cast_pybullet(pose, cos, sin)
        hit = ranges <= laser.max_range
        if laser.noise_std > 0:
            ranges = ranges + hit * self._rng.normal(0.0, laser.noise_std, laser.rays)
        np.clip(ranges, self._ray_start, laser.max_range, out=ranges)
        ranges[~hit] = laser.max_range
        return ranges

    def _cast_pybullet(self, pose: Pose2D, cos: np.ndarray, sin: np.ndarray) -> np.ndarray:
        """Ranges along the rays by pybullet's ray test, inf where a ray meets nothing."""
        laser = self.laser_spec
        start = self._ray_start
        level = np.full(laser.rays, laser.height)
        reach = laser.max_range
        frm = np.column_stack((pose.x + start * cos, pose.y + start * sin, level))
        to = np.column_stack((pose.x + reach * cos, pose.y + reach * sin, level))
        hits = pb.rayTestBatch(frm, to, numThreads=1, physicsClientId=self._client)
        fraction = np.fromiter((h[2] for h in hits), dtype=float, count=laser.rays)
        hit = np.fromiter((h[0] >= 0 for h in hits), dtype=bool, count=laser.rays)
        return np.where(hit, start + fraction * (reach - start), np.inf)

    def _cast_exact(self, origin: np.ndarray, directions: np.ndarray) -> np.ndarray | None:
        """Ranges along the rays to the first solid each enters (inf for none), or None
        when an object stands so that its cut has no closed form here (a tilted
        cylinder across the plane)."""
        z = self.laser_spec.height
        reach = self.laser_spec.max_range
        polygons = []
        circles = []
        for body, spec, size, half in self._solids:
            position, quat = pb.getBasePositionAndOrientation(body, physicsClientId=self._client)
            centre = np.asarray(position)
            if math.hypot(*(centre[:2] - origin)) - size > reach:
                continue  # parked, or out of range
            rotation = np.asarray(pb.getMatrixFromQuaternion(quat)).reshape(3, 3)
            if half is not None:  # a box
                section = raycast.box_section(centre, rotation, half, z)
                if section is not None:
                    polygons.append(section)
                continue
            up = rotation[2, 2]  # the axis's vertical component
            span = spec.height / 2 * abs(up) + spec.radius * math.sqrt(max(0.0, 1 - up * up))
            if abs(z - centre[2]) >= span:
                continue  # wholly above or below the plane
            if abs(up) < raycast.UPRIGHT_COS:
                return None
            along = (z - centre[2]) / up
            if abs(along) > spec.height / 2:
                continue
            circles.append((centre[:2] + rotation[:2, 2] * along, spec.radius))
        edges = self._walls
        if polygons:
            more = raycast.edges_of(polygons)
            edges = (np.concatenate((edges[0], more[0])), np.concatenate((edges[1], more[1])))
        return raycast.cast(origin, directions, edges, circles, self._ray_start)

    def render_top(self, width: int = 320, height: int = 320) -> np.ndarray:
        """A top-down RGB image (height x width x 3, uint8) of the room's middle."""
        c = self._client
        span = self.world_spec.playpen_radius * 2.5
        view = pb.computeViewMatrix(
            cameraEyePosition=(0, 0, 6.0),
            cameraTargetPosition=(0, 0, 0),
            cameraUpVector=(0, 1, 0),
            physicsClientId=c,
        )
        fov = math.degrees(2 * math.atan(span / 2 / 6.0))
        proj = pb.computeProjectionMatrixFOV(fov, width / height, 0.1, 10.0, physicsClientId=c)
        _, _, rgba, _, _ = pb.getCameraImage(
            width,
            height,
            view,
            proj,
            renderer=pb.ER_TINY_RENDERER,
            physicsClientId=c,
        )
        return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3].copy()

    def _pose_of(self, body: int) -> Pose2D:
        (x, y, _), quat = pb.getBasePositionAndOrientation(body, physicsClientId=self._client)
        qx, qy, qz, qw = quat
        yaw = math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
        return Pose2D(x, y, yaw)
