"""Goal-directed pushes: plan in the pose domain, carry the plan out with the laws.

``playpen push`` puts the robot and one object down (at ``--start``, else at
a seeded free place), reads the abstract state off the robot's own percepts
(its pose, and the object's grounded position, the last one seen while the
object is out of view), plans in the pose domain (:mod:`planner.pose`) and
runs the plan step by step. A step runs the law its action came from
through the back-chaining executive, deciding every learner step, and
watching every frame for the step's effect (the robot in the next offset,
the heading in the next sector, the object in the next cell); it ends when
the effect is observed or after ``plan.step_budget`` learner steps. When
the state after a step is not the one the plan expected, the robot replans
from what it observes. The push ends when the robot sees the object in
the goal cell (within half a cell's diagonal of the goal: 7 cm for 10 cm
cells, which leaves its perception a margin inside ``plan.tolerance``; or
within the tolerance, if that is tighter), when the planner finds no plan,
after ``plan.max_replans`` replans, or after ``plan.max_seconds`` of
simulated time. Success is judged on the simulator's truth: the object's
final distance from the goal within ``plan.tolerance``.

The geometry is the run's: the contact distance of the push law is the
median robot-to-object centre distance over the exploration frames in which
its context held (:func:`contact_distance`), so "in contact" in the pose
domain is what the law's ``min-distance`` threshold meant in the data.

The greedy baseline (``greedy=True``) runs the push law through the
executive with no planner, as the paper's robot would, and stops when the
object happens to be within the tolerance.

Push ``n`` of a run draws from ``SeedSequence(seed, spawn_key=(3, n))``:
placements, laser noise, the executive's random commands and grounding.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from grounding.grounder import Grounder
from grounding.occupancy import OccupancyGrid
from grounding.shapes import ShapeModel
from learner.laws import ControlLaw
from planner.errors import PlannerError
from planner.executive import Executive
from planner.pose import (
    DIRECTIONS,
    PUSH_LAW,
    SECTORS,
    TURN_LAWS,
    PoseDomain,
    PoseGeometry,
    PoseState,
    pose_domain,
)
from planner.solve import PlanResult, PlanStep, Status, solve
from playpen.animation import GIF_EVERY, write_gif
from playpen.config import Config
from playpen.errors import BadInput, DamagedRunFile, PlanningFailed
from playpen.evaluate import accepted_laws
from playpen.rundir import RunDir
from sim.types import Command, Pose2D, wrap_angle
from sim.world import World

__all__ = [
    "PUSH_SCHEMA",
    "PUSH_STREAM",
    "Goal",
    "PushResult",
    "StepOutcome",
    "check_request",
    "contact_distance",
    "parse_point",
    "pose_geometry",
    "push_episode",
    "push_in_run",
    "push_run",
    "read_push",
    "run_pose_domain",
]

PUSH_SCHEMA = 1
"""The schema of push records (``push-<n>.json``, ``demo-<object>.json``)."""
PUSH_STREAM = 3
MOTORS = ("drive", "turn")
_SETTLE_FRAMES = 5
_SIGHTINGS = 5  # object sightings the estimate is the median of
_SLACK = 0.75  # cells (or sectors) off the plan's state before a step counts as deviated
_CENTRED = 0.3  # a turn ends this near (in sectors) its sector's centre
_PLACE_TRIES = 200


@dataclass(frozen=True)
class Goal:
    """Where the object should end: ``x``, ``y`` (m), optionally ``yaw`` (rad)."""

    x: float
    y: float
    yaw: float | None = None


def parse_point(text: str, what: str, allow_yaw: bool = False) -> Goal:
    """``X,Y`` (or ``X,Y,YAW_DEG`` when ``allow_yaw``) as a :class:`Goal`; BadInput otherwise."""
    parts = [p.strip() for p in text.split(",")]
    shape = "X,Y[,YAW_DEG]" if allow_yaw else "X,Y"
    if len(parts) not in ((2, 3) if allow_yaw else (2,)):
        raise BadInput(f"{what}: expected {shape} in metres (yaw in degrees), got {text!r}")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise BadInput(f"{what}: expected {shape} as numbers, got {text!r}") from None
    if not all(math.isfinite(v) for v in values):
        raise BadInput(f"{what}: expected finite numbers, got {text!r}")
    yaw = math.radians(values[2]) if len(values) == 3 else None
    return Goal(values[0], values[1], yaw)


def contact_distance(trace: dict[str, np.ndarray], law: ControlLaw) -> float:
    """Median robot-to-object centre distance in the trace's frames where ``law``'s context held."""
    held = np.ones(len(trace["robot-position"]), dtype=bool)
    for atom in law.context:
        held &= atom.holds(np.asarray(trace[atom.variable])[:, 0])
    gap = np.linalg.norm(trace["object-position"] - trace["robot-position"], axis=1)
    held &= np.isfinite(gap) & ~np.asarray(trace["hand_moved"], dtype=bool)
    if not held.any():
        raise BadInput(f"law {law.id!r}: its context never held in the exploration trace")
    return float(np.median(gap[held]))


def pose_geometry(config: Config, contact: float) -> PoseGeometry:
    """The pose domain's sizes: the config's cell, the run's contact, the playpen's floor."""
    cell = config.plan.cell
    return PoseGeometry(
        cell=cell,
        contact=contact,
        reach=contact + 3 * cell,
        floor=config.world.playpen_radius,
    )


@dataclass(frozen=True)
class StepOutcome:
    """One plan step as it went: ``outcome`` is ``done`` (its effect was observed),
    ``deviated`` (it ended in a state the plan did not expect) or ``budget``."""

    action: str
    arguments: tuple[str, ...]
    law: str
    outcome: str
    sim_seconds: float


@dataclass(frozen=True)
class PushResult:
    """A push demo's record: the figures of ``push-<n>.json``."""

    object: str
    goal: tuple[float, float]
    start: dict[str, list[float]]
    plan: tuple[str, ...]
    steps: tuple[StepOutcome, ...]
    replans: int
    final_error: float
    sim_seconds: float
    success: bool
    planner_seconds: tuple[float, ...]
    status: str
    message: str = ""
    frames: tuple[np.ndarray, ...] = field(default=(), repr=False, compare=False)

    def as_json(self) -> dict[str, Any]:
        """The record as plain data (without the animation's frames), schema-stamped."""
        data = {"schema": PUSH_SCHEMA, **asdict(self)}
        del data["frames"]
        data["steps"] = [asdict(s) for s in self.steps]
        return data


def read_push(run: RunDir, name: str) -> dict[str, Any]:
    """A push record of ``run`` (``push-<n>.json``, ``demo-<object>.json``) as plain data;
    a damaged one, or one of another schema, raises DamagedRunFile naming it."""
    data = run.read_json(name, "push record", PUSH_SCHEMA)
    missing = [key for key in _RECORD_FIELDS if key not in data]
    if missing:
        raise DamagedRunFile(f"{run.file(name)}: a push record without {', '.join(missing)}")
    wrong = [key for key, ok in _RECORD_FIELDS.items() if not ok(data[key])]
    steps = data["steps"]
    if isinstance(steps, list) and not all(
        isinstance(step, dict)
        and isinstance(step.get("action"), str)
        and isinstance(step.get("law"), str | None)
        for step in steps
    ):
        wrong.append("steps")
    if wrong:
        raise DamagedRunFile(f"{run.file(name)}: a push record with malformed {', '.join(wrong)}")
    return data


def _number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


_RECORD_FIELDS = {
    "object": lambda v: isinstance(v, str),
    "goal": lambda v: isinstance(v, list) and all(_number(x) for x in v),
    "plan": lambda v: isinstance(v, list) and all(isinstance(x, str) for x in v),
    "steps": lambda v: isinstance(v, list),
    "success": lambda v: isinstance(v, bool),
    "final_error": _number,
    "sim_seconds": _number,
    "replans": lambda v: isinstance(v, int) and not isinstance(v, bool),
}
"""The fields of a push record that its readers (the report, the summary) use, each
with the check of its type."""


class _Body:
    """The robot in the world: commands, frames, percepts, and what it believes."""

    def __init__(
        self, config: Config, world: World, grounder: Grounder, record: int | None
    ) -> None:
        self.config = config
        self.world = world
        self.grounder = grounder
        self.steps = world.steps_per_frame(config.rate_hz)
        self.frame = 0
        self.features: dict[str, tuple[float, ...]] = {}
        self.object: tuple[float, float] | None = None
        self.record = record
        self.images: list[np.ndarray] = []
        self._last: Command | None = None
        self._sightings: list[tuple[float, ...]] = []

    @property
    def seconds(self) -> float:
        return self.frame / self.config.rate_hz

    def tick(self, command: Command) -> None:
        """Send ``command`` (when new), step one frame, perceive."""
        if command != self._last:
            self.world.command(command)
            self._last = command
        self.world.step(self.steps)
        self.frame += 1
        self.sense()

    def sense(self) -> None:
        pose = self.world.robot_pose()
        scan = self.world.scan(pose)
        grounded = self.grounder.step(scan, np.asarray(pose), self.seconds)
        self.features = grounded.features
        position = grounded.features.get("object-position")
        if position is not None and all(math.isfinite(v) for v in position):
            # the object stands still unless pushed: the median of the last few
            # sightings rides out a misrecognised frame
            self._sightings = [*self._sightings[-(_SIGHTINGS - 1) :], position[:2]]
            x, y = np.median(np.asarray(self._sightings, dtype=float), axis=0)
            self.object = (float(x), float(y))
        if self.record and self.frame % self.record == 0:
            self.images.append(self.world.render_top())

    def robot(self) -> tuple[tuple[float, float], float]:
        """The robot's position and heading, as it perceives them."""
        x, y = self.features["robot-position"]
        hx, hy = self.features["robot-heading"]
        return (float(x), float(y)), math.atan2(hy, hx)


def _free_place(
    rng: np.random.Generator, radius: float, keep_off: tuple[float, float] | None, gap: float
) -> tuple[float, float]:
    for _ in range(_PLACE_TRIES):
        r = radius * math.sqrt(rng.random())
        theta = rng.uniform(-math.pi, math.pi)
        x, y = r * math.cos(theta), r * math.sin(theta)
        if keep_off is None or math.hypot(x - keep_off[0], y - keep_off[1]) >= gap:
            return (x, y)
    raise BadInput(f"found no free place within {radius} m in {_PLACE_TRIES} draws")


def _rngs(seed: int, index: int) -> tuple[np.random.Generator, ...]:
    """(placement, laser noise, executive, grounding) generators of push ``index``."""
    root = np.random.SeedSequence(seed, spawn_key=(PUSH_STREAM, index))
    return tuple(np.random.default_rng(s) for s in root.spawn(4))


def _reached(body: _Body, goal: Goal, tolerance: float) -> bool:
    return body.object is not None and math.dist(body.object, (goal.x, goal.y)) <= tolerance


def push_episode(
    config: Config,
    laws: Sequence[ControlLaw],
    geometry: PoseGeometry,
    grid: OccupancyGrid,
    models: list[ShapeModel],
    object_name: str,
    goal: Goal,
    index: int = 0,
    start: tuple[float, float] | None = None,
    robot_start: Pose2D | None = None,
    greedy: bool = False,
    record_every: int | None = None,
) -> PushResult:
    """Push ``object_name`` to ``goal`` with the accepted ``laws`` (see the module docstring)."""
    plan_config = config.plan
    floor = geometry.floor
    check_request(config, object_name, goal, floor)
    domain = pose_domain(laws, geometry)
    place_rng, noise_rng, choice_rng, grounding_rng = _rngs(config.seed, index)
    spec = config.objects.get(object_name)
    margin = config.experimenter.place_margin
    if start is None:
        start = _free_place(place_rng, floor - margin, None, 0.0)
    elif math.hypot(*start) > floor:
        raise BadInput(
            f"--start: ({start[0]:g}, {start[1]:g}) is outside the playpen "
            f"(radius {floor} m around (0, 0))"
        )
    yaw = place_rng.uniform(-math.pi, math.pi)
    if robot_start is None:
        gap = config.robot.radius + spec.footprint_radius + config.experimenter.clearance
        xy = _free_place(place_rng, floor, start, gap)
        robot_start = Pose2D(xy[0], xy[1], place_rng.uniform(-math.pi, math.pi))
    by_id = {law.id: law for law in laws}
    executive = Executive(list(laws), config.explore.motor_commands, MOTORS, choice_rng)
    decide_every, _ = config.learn.frames(config.rate_hz)
    budget = plan_config.step_budget * decide_every
    limit = round(plan_config.max_seconds * config.rate_hz)
    target = (goal.x, goal.y)
    steps: list[StepOutcome] = []
    first_plan: tuple[str, ...] = ()
    planner_seconds: list[float] = []
    replans = 0
    status, message = Status.SOLVED, ""
    with World(config.world, config.robot, config.laser, config.objects, noise_rng) as world:
        for other in world.object_names:
            world.park_object(other)
        world.place_object(object_name, Pose2D(start[0], start[1], yaw))
        world.reset_robot(robot_start)
        grounder = Grounder(
            grid, world.angles, config.laser.max_range, config.grounding, models, grounding_rng
        )
        body = _Body(config, world, grounder, record_every)
        body.sense()
        for _ in range(_SETTLE_FRAMES):
            body.tick(Command(0.0, 0.0))

        def run_law(law_id: str, done: Callable[[], bool]) -> bool:
            held, left, used = Command(0.0, 0.0), 0, 0
            while used < budget and body.frame < limit:
                if done():
                    return True
                if left == 0:
                    held = Command(*executive.decide(law_id, body.features).command)
                    left = decide_every
                body.tick(held)
                left -= 1
                used += 1
            return done()

        # look around (the first turning law) until the object is in view
        turning = next(law for law in laws if law.id in TURN_LAWS.values())
        turn_rate = abs(dict(turning.command).get("turn", 0.0)) or 0.3
        look = math.ceil(2 * math.pi / turn_rate * config.rate_hz / decide_every) + 1
        for _ in range(look):
            if body.object is not None:
                break
            run_law(turning.id, lambda: body.object is not None)
        view = _View(domain, body, target, by_id[PUSH_LAW])

        # the robot stops when it sees the object in the goal cell (within half the
        # cell's diagonal of the goal, inside the tolerance by the margin of its
        # perception), or within the tolerance when that is the tighter
        aim = min(plan_config.tolerance, geometry.cell * math.sqrt(0.5))

        def reached() -> bool:
            return _reached(body, goal, aim)

        if greedy:
            while body.frame < limit and not reached():
                run_law(PUSH_LAW, reached)
        else:
            while body.frame < limit and not reached():
                if body.object is None:
                    status, message = Status.ERROR, "the robot has not seen the object"
                    break
                state = view.state()
                result = _plan(domain, state, target, plan_config)
                planner_seconds.append(result.seconds)
                if not result.solved:
                    status, message = result.status, result.message
                    break
                if not result.steps:
                    message = "the object is in the goal cell but not within the tolerance"
                    break
                if not first_plan:
                    first_plan = tuple(str(s) for s in result.steps)
                deviated = _execute(view, result.steps, state, run_law, steps, reached)
                if not deviated:
                    continue
                replans += 1
                if replans > plan_config.max_replans:
                    message = f"gave up after {plan_config.max_replans} replans"
                    break
        truth = world.object_pose(object_name)
        final_error = math.dist((truth.x, truth.y), target)
        sim_seconds = body.seconds
        images = tuple(body.images)
    success = final_error <= plan_config.tolerance
    if not success and not message and body.frame >= limit:
        message = f"out of time after {plan_config.max_seconds:g} s"
    return PushResult(
        object=object_name,
        goal=target,
        start={
            "object": [start[0], start[1], yaw],
            "robot": [robot_start.x, robot_start.y, robot_start.yaw],
        },
        plan=first_plan,
        steps=tuple(steps),
        replans=replans,
        final_error=final_error,
        sim_seconds=sim_seconds,
        success=success,
        planner_seconds=tuple(planner_seconds),
        status=status.value,
        message=message,
        frames=images,
    )


@dataclass(frozen=True, eq=False)
class _View:
    """The abstract state as the robot reads it off its percepts."""

    domain: PoseDomain
    body: _Body
    target: tuple[float, float]
    push: ControlLaw

    def _continuous(self) -> tuple[tuple[float, float], tuple[float, float], float]:
        robot, heading = self.body.robot()
        assert self.body.object is not None
        obj, c = self.body.object, self.domain.geometry.cell
        offset = ((robot[0] - obj[0]) / c, (robot[1] - obj[1]) / c)
        cell = ((obj[0] - self.target[0]) / c, (obj[1] - self.target[1]) / c)
        return offset, cell, heading

    def in_contact(self) -> bool:
        """Whether the push law's context holds now."""
        features = self.body.features
        return all(
            bool(atom.holds(np.asarray(features[atom.variable][0], dtype=float)))
            for atom in self.push.context
        )

    def state(self) -> PoseState:
        """The observed state; in contact (the push law's context holds) near the
        contact offset of the robot's sector, the robot *is* at that offset."""
        robot, heading = self.body.robot()
        assert self.body.object is not None
        state = self.domain.state_of(robot, heading, self.body.object, self.target)
        offset, _, _ = self._continuous()
        contact = self.domain.geometry.contact_offset(state.sector)
        if self.in_contact() and _gap(offset, contact) <= 1.0:
            state = PoseState(state.cell, contact, state.sector)
        return state

    def centred(self, sector: int) -> bool:
        """Whether the heading is within :data:`_CENTRED` of ``sector``'s centre."""
        _, heading = self.body.robot()
        width = 2 * math.pi / SECTORS
        turn = wrap_angle(heading - sector * width)
        return abs(turn) <= _CENTRED * width

    def near(self, expected: PoseState) -> bool:
        """Whether the percepts are within slack of ``expected`` (no deviation): the
        observed state is ``expected``, or each of its parts is near it."""
        if self.state() == expected:
            return True
        offset, cell, heading = self._continuous()
        sector = 2 * math.pi / SECTORS
        turn = wrap_angle(heading - expected.sector * sector)
        if abs(turn) > _SLACK * sector or _gap(cell, expected.cell) > _SLACK:
            return False
        contact = self.domain.geometry.contact_offset(expected.sector)
        if expected.offset == contact and self.in_contact() and _gap(offset, contact) <= 1.0:
            return True
        rounded = (round(offset[0]), round(offset[1]))
        if not self.domain.geometry.allowed(rounded):
            # too near the object to be a state of its own: it is the expected
            # offset when that is a neighbour (else every turn in place, shifting
            # the robot's centre a little, would flip it between two offsets)
            return _gap(offset, expected.offset) <= 1.0
        return _gap(offset, expected.offset) <= _SLACK


def _gap(a: Sequence[float], b: Sequence[float]) -> float:
    return max(abs(a[0] - b[0]), abs(a[1] - b[1]))


def _plan(
    domain: PoseDomain, state: PoseState, target: tuple[float, float], plan_config
) -> PlanResult:
    try:
        problem = domain.problem(state, target)
    except PlannerError as err:
        return PlanResult(Status.UNSOLVABLE, plan_config.planner, message=str(err))
    return solve(problem, plan_config.planner, plan_config.timeout)


def _execute(
    view: _View,
    plan: Sequence[PlanStep],
    state: PoseState,
    run_law: Callable[[str, Callable[[], bool]], bool],
    steps: list[StepOutcome],
    reached: Callable[[], bool],
) -> bool:
    """Run ``plan`` from ``state``; whether it deviated (and needs a new plan)."""
    body = view.body
    for step in plan:
        expected = state.after(step.action)
        law_id = view.domain.law_of[step.action]
        began = body.seconds
        robot_from, _ = body.robot()

        def arrived(
            expected: PoseState = expected,
            action: str = step.action,
            robot_from: tuple[float, float] = robot_from,
        ) -> bool:
            now = view.state()
            if action == "push":
                return now.cell == expected.cell or reached()
            if action == "move":
                # there, or as far along the sector as the step goes (a heading a
                # little off the sector's centre passes beside the cell)
                robot, _ = body.robot()
                dx, dy = DIRECTIONS[expected.sector]
                length = math.hypot(dx, dy)
                cell = view.domain.geometry.cell
                along = ((robot[0] - robot_from[0]) * dx + (robot[1] - robot_from[1]) * dy) / length
                return now.offset == expected.offset or along >= (length - 0.25) * cell
            return view.centred(expected.sector)

        done = run_law(law_id, arrived)
        fine = view.near(expected)
        outcome = "done" if done and fine else ("deviated" if done else "budget")
        steps.append(
            StepOutcome(
                step.action, step.arguments, law_id, outcome, round(body.seconds - began, 3)
            )
        )
        if reached():
            return False
        if not (done and fine):
            return True
        state = expected
    return False


def run_pose_domain(run: RunDir, config: Config, laws: Sequence[ControlLaw]) -> PoseDomain:
    """The run's pose domain: its accepted laws, its contact distance, the config's cell."""
    push = next((law for law in laws if law.id == PUSH_LAW), None)
    if push is None:
        raise BadInput(
            f"{run.path}: no accepted law {PUSH_LAW!r}, so nothing can push "
            "(see the run's evaluation.json)"
        )
    arrays = run.read_trace()
    contact = contact_distance(arrays, push)
    try:
        return pose_domain(laws, pose_geometry(config, contact))
    except PlannerError as err:
        raise BadInput(f"{run.path}: {err}") from err


def check_request(config: Config, object_name: str, goal: Goal, floor: float) -> None:
    """Refuse, with BadInput naming why, a push that cannot be asked for."""
    if object_name not in config.objects.names:
        raise BadInput(
            f"--object: expected one of {', '.join(config.objects.names)}, got {object_name!r}"
        )
    if goal.yaw is not None:
        raise BadInput(
            "--goal: a yaw was given, but no accepted law controls object-heading "
            "(the pose domain moves the object's position only); give X,Y"
        )
    if math.hypot(goal.x, goal.y) > floor:
        raise BadInput(
            f"--goal: ({goal.x:g}, {goal.y:g}) is outside the reachable floor, "
            f"the playpen of radius {floor} m around (0, 0)"
        )


def push_in_run(
    run: RunDir,
    config: Config,
    object_name: str,
    goal: Goal,
    index: int,
    start: tuple[float, float] | None = None,
    greedy: bool = False,
    record_every: int | None = None,
) -> PushResult:
    """:func:`push_episode` with the run's accepted laws, geometry and perception (the
    request is checked there, once)."""
    laws = accepted_laws(run)
    domain = run_pose_domain(run, config, laws)
    grid, models = run.read_perception()
    return push_episode(
        config,
        laws,
        domain.geometry,
        grid,
        models,
        object_name,
        goal,
        index=index,
        start=start,
        greedy=greedy,
        record_every=record_every,
    )


def _next_name(run: RunDir) -> str:
    n = 1
    while run.has(f"push-{n}.json"):
        n += 1
    return f"push-{n}.json"


def push_run(
    run: RunDir,
    object_name: str,
    goal: Goal,
    start: tuple[float, float] | None = None,
    gif: Path | None = None,
    config: Config | None = None,
) -> tuple[PushResult, Path]:
    """One push demo in ``run`` (with ``config``, default the run's); writes ``push-<n>.json``.

    Bad goals are refused before anything is simulated (BadInput); a first
    plan that cannot be found is PlanningFailed, after the record is written.
    """
    config = run.read_config() if config is None else config
    name = _next_name(run)
    index = int(name.removeprefix("push-").removesuffix(".json"))
    result = push_in_run(
        run,
        config,
        object_name,
        goal,
        index,
        start=start,
        record_every=GIF_EVERY if gif is not None else None,
    )
    path = run.write_text(name, json.dumps(result.as_json(), indent=2) + "\n")
    if gif is not None:
        write_gif(gif, result, config)
    if not result.plan and result.status != Status.SOLVED.value:
        raise PlanningFailed(
            f"no plan to push the {object_name} to ({goal.x:g}, {goal.y:g}): "
            f"the planner said {result.status}"
            + (f" ({result.message})" if result.message else "")
            + f"; the record is in {path}"
        )
    return result, path
