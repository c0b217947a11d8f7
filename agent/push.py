"""A goal-directed push: plan in the pose domain, carry the plan out with the laws.

The body puts the robot and one object down, the robot looks around (its
first turning law) until it has seen the object, reads the abstract state off
its own percepts (its pose, and the object's grounded position: the median of
its last few sightings, the last one kept while the object is out of view),
plans in the pose domain (:mod:`planner.pose`) and runs the plan step by step
(:mod:`agent.monitor`): a step runs the law its action came from through the
:class:`~agent.runner.LawRunner`, and ends when its effect is observed or
after ``plan.step_budget`` learner steps. When the state after a step is not
the one the plan expected, the robot replans from what it observes; a step
also ends at once when the robot sees the object moved (its track broke
where no motion explains it: the old sightings are forgotten) or has, for
``plan.lost_seconds``, neither recognised it nor seen it where it believes it
is. The push ends when the robot sees
the object in the goal cell (within half a cell's diagonal of the goal: 7 cm
for 10 cm cells, a margin for its perception inside ``plan.tolerance``; or
within the tolerance, if that is tighter), when the planner finds no plan,
after ``plan.max_replans`` replans, after ``plan.max_seconds`` of simulated
time, or when it is lost so (:class:`Ending` names each). Success is judged on
the simulator's truth: the object's final distance from the goal within
``plan.tolerance``.

The greedy baseline (``greedy=True``) runs the push law with no planner, as
the paper's robot would, and stops when the robot sees the object within the
same aim as a planned push.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from agent.body import Body, Perception, Sensed
from agent.errors import BadRequest
from agent.monitor import StepOutcome, View, execute
from agent.runner import LawRunner
from agent.specs import BodySpec, PlanSpec
from learner.laws import ControlLaw
from planner.executive import PAPER, Chaining
from planner.lattice import PUSH_LAW, TURN_LAWS, PoseGeometry
from planner.pose import PoseDomain
from planner.replan import Replanner
from planner.solve import Status
from sim.faults import FaultEvent
from sim.placements import point_in_disc
from sim.specs import LaserSpec
from sim.types import Command, Pose2D, wrap_angle

__all__ = [
    "JUDGED_AT",
    "Ending",
    "Goal",
    "PushResult",
    "check_request",
    "pose_geometry",
    "push_episode",
]

_SETTLE_FRAMES = 5
_SIGHTINGS = 5  # object sightings the estimate is the median of
_VIEW_MARGIN = math.radians(15)  # the believed object is looked at this far inside the view
_PLACE_TRIES = 200


@dataclass(frozen=True)
class Goal:
    """Where the object should end: ``x``, ``y`` (m), optionally ``yaw`` (rad)."""

    x: float
    y: float
    yaw: float | None = None


class Ending(enum.Enum):
    """How a push ended (its record's ``ending``)."""

    REACHED = "reached"
    """The robot saw the object within its aim of the goal."""
    IN_CELL = "in cell"
    """The object is in the goal cell, so no plan has a step, but not within the aim."""
    NO_PLAN = "no plan"
    """The planner found no plan from the state the robot observed (``status`` says why)."""
    REPLANS = "gave up"
    """More than ``plan.max_replans`` replans."""
    LOST = "lost"
    """For ``plan.lost_seconds`` the robot neither recognised the object nor saw it
    where it believed it was."""
    UNSEEN = "unseen"
    """The robot looked around and never saw the object."""
    OUT_OF_TIME = "out of time"
    """``plan.max_seconds`` of simulated time passed."""


@dataclass(frozen=True)
class PushResult:
    """What a push did: the figures of its record (``push-<n>.json``, ``demo-<object>.json``)
    and, when filmed, the pictures from above (not part of the record). ``ending``
    (:class:`Ending`) says how it ended, ``status`` how its last planning ended;
    ``faults``: what the world's faults did during it (none unless configured);
    ``within``: whether the object ended within each of :data:`JUDGED_AT` of the goal
    (keys in metres, as text: ``"0.05"``, ``"0.10"``), whatever ``plan.tolerance`` the
    push stopped at."""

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
    ending: str = ""
    faults: tuple[FaultEvent, ...] = ()
    within: dict[str, bool] = field(default_factory=dict, hash=False)
    frames: tuple[np.ndarray, ...] = field(default=(), repr=False, compare=False)


JUDGED_AT = (0.05, 0.10)
"""The tolerances (m) every push is judged at besides its own: 5 cm, as the Fetch push
task of Gymnasium-Robotics judges success, and 10 cm, ``plan.tolerance``'s default."""


def pose_geometry(plan: PlanSpec, playpen_radius: float, contact: float) -> PoseGeometry:
    """The pose domain's sizes: the config's cell, the run's contact, the playpen's floor."""
    return PoseGeometry(
        cell=plan.cell, contact=contact, reach=contact + 3 * plan.cell, floor=playpen_radius
    )


def check_request(spec: BodySpec, object_name: str, goal: Goal) -> None:
    """Refuse, with BadRequest naming why, a push that cannot be asked for."""
    names = spec.objects.names
    if object_name not in names:
        raise BadRequest(f"--object: expected one of {', '.join(names)}, got {object_name!r}")
    if goal.yaw is not None:
        raise BadRequest(
            "--goal: a yaw was given, but no accepted law controls object-heading "
            "(the pose domain moves the object's position only); give X,Y"
        )
    floor = spec.world.playpen_radius
    if math.hypot(goal.x, goal.y) > floor:
        raise BadRequest(
            f"--goal: ({goal.x:g}, {goal.y:g}) is outside the reachable floor, "
            f"the playpen of radius {floor} m around (0, 0)"
        )


def _free_place(
    rng: np.random.Generator, radius: float, keep_off: tuple[float, float] | None, gap: float
) -> tuple[float, float]:
    for _ in range(_PLACE_TRIES):
        x, y = point_in_disc(rng, radius)
        if keep_off is None or math.hypot(x - keep_off[0], y - keep_off[1]) >= gap:
            return (x, y)
    raise BadRequest(f"found no free place within {radius} m in {_PLACE_TRIES} draws")


class _Belief:
    """Where the robot believes the object is: the median of its last few sightings
    (the object stands still unless pushed; the median rides out a misrecognised
    frame), kept while the object is out of view. When the robot sees the object
    moved (its track broke where no motion explains it) the old sightings are
    forgotten and ``moves`` counts one more. ``unrecognised`` is how long (s),
    since the robot last recognised the object (gave it a position), it has seen
    the object without recognising it, or has looked where it believes the object
    is (well inside the laser's field of view and reach) and seen nothing."""

    def __init__(self, rate_hz: float, laser: LaserSpec) -> None:
        self.object: tuple[float, float] | None = None
        self.moves = 0
        self.unrecognised = 0.0
        self._frame = 1.0 / rate_hz
        self._half_view = math.radians(laser.fov_deg) / 2 - _VIEW_MARGIN
        self._reach = laser.max_range
        self._sightings: list[tuple[float, ...]] = []

    def _in_view(self, pose: Pose2D) -> bool:
        """Whether the believed object lies well inside the laser's view from ``pose``."""
        if self.object is None:
            return False
        dx, dy = self.object[0] - pose.x, self.object[1] - pose.y
        bearing = wrap_angle(math.atan2(dy, dx) - pose.yaw)
        return abs(bearing) <= self._half_view and math.hypot(dx, dy) < self._reach

    def __call__(self, sensed: Sensed) -> None:
        percept = sensed.percept
        if percept.object_moved:
            self.moves += 1
            self._sightings = []
        position = percept.features.get("object-position")
        if position is not None and all(math.isfinite(v) for v in position):
            self._sightings = [*self._sightings[-(_SIGHTINGS - 1) :], position[:2]]
            x, y = np.median(np.asarray(self._sightings, dtype=float), axis=0)
            self.object = (float(x), float(y))
            self.unrecognised = 0.0
        elif percept.object_track >= 0 or self._in_view(percept.pose):
            self.unrecognised += self._frame

    def within(self, goal: Goal, tolerance: float) -> bool:
        """Whether the object is believed within ``tolerance`` of ``goal``."""
        return self.object is not None and math.dist(self.object, (goal.x, goal.y)) <= tolerance


def push_episode(
    spec: BodySpec,
    plan: PlanSpec,
    perception: Perception,
    laws: Sequence[ControlLaw],
    domain: PoseDomain,
    motors: Sequence[tuple[float, float]],
    decide_every: int,
    object_name: str,
    goal: Goal,
    rngs: tuple[np.random.Generator, ...],
    start: tuple[float, float] | None = None,
    robot_start: Pose2D | None = None,
    greedy: bool = False,
    film_every: int | None = None,
    chaining: Chaining = PAPER,
) -> PushResult:
    """Push ``object_name`` to ``goal`` with the accepted ``laws`` and the pose ``domain``
    compiled from them (see the module docstring).

    ``rngs``: placements, laser noise, the executive's random commands,
    grounding, the wheel encoders' errors, the faults. ``start``: the
    object's (else a seeded free place in the playpen,
    ``experimenter.place_margin`` inside its edge); ``robot_start``: the
    robot's (else a seeded free place clear of the object).
    """
    check_request(spec, object_name, goal)
    geometry = domain.geometry
    floor = geometry.floor
    place_rng, noise_rng, choice_rng, grounding_rng, odometry_rng, faults_rng = rngs
    if start is None:
        start = _free_place(place_rng, floor - spec.experimenter.place_margin, None, 0.0)
    elif math.hypot(*start) > floor:
        raise BadRequest(
            f"--start: ({start[0]:g}, {start[1]:g}) is outside the playpen "
            f"(radius {floor} m around (0, 0))"
        )
    yaw = place_rng.uniform(-math.pi, math.pi)
    if robot_start is None:
        footprint = spec.objects.get(object_name).footprint_radius
        gap = spec.robot.radius + footprint + spec.experimenter.clearance
        xy = _free_place(place_rng, floor, start, gap)
        robot_start = Pose2D(xy[0], xy[1], place_rng.uniform(-math.pi, math.pi))
    by_id = {law.id: law for law in laws}
    runner = LawRunner(laws, motors, decide_every, choice_rng, chaining)
    budget = plan.step_budget * decide_every
    limit = round(plan.max_seconds * spec.rate_hz)
    target = (goal.x, goal.y)
    steps: list[StepOutcome] = []
    first_plan: tuple[str, ...] = ()
    planner_seconds: list[float] = []
    planner = Replanner(domain, plan.planner, plan.timeout)
    replans = 0
    status, message = Status.SOLVED, ""
    belief = _Belief(spec.rate_hz, spec.laser)
    with Body(
        spec,
        noise_rng,
        perception=perception,
        grounding_rng=grounding_rng,
        film_every=film_every,
        odometry_rng=odometry_rng,
        faults_rng=faults_rng,
    ) as body:
        body.stage(object_name, Pose2D(start[0], start[1], yaw), robot_start)
        body.watch(belief)
        body.sense()
        for _ in range(_SETTLE_FRAMES):
            body.act(Command(0.0, 0.0))
            body.sense()

        def run_law(law: str, done: Callable[[], bool]) -> bool:
            # a step ends early when the robot sees the object moved, or cannot
            # recognise it any more: the state is not what its plan expects
            moves = belief.moves

            def over() -> bool:
                return done() or belief.moves != moves or lost()

            return runner.run(body, law, over, budget, limit)

        def lost() -> bool:
            return belief.unrecognised >= plan.lost_seconds

        # look around (the first turning law) until the object is in view, for one
        # whole turn and a learner step at most
        turning = next(law for law in laws if law.id in TURN_LAWS.values())
        turn_rate = abs(dict(turning.command).get("turn", 0.0)) or 0.3
        look_until = body.frame + math.ceil(2 * math.pi / turn_rate * spec.rate_hz) + decide_every

        def looked() -> bool:
            # lost() too: a step ends at once when the robot has seen the object and
            # not recognised it for plan.lost_seconds, so looking on would never end
            return belief.object is not None or body.frame >= look_until or lost()

        while not looked():
            run_law(turning.id, looked)
        view = View(domain, body, belief, target, by_id[PUSH_LAW])

        # the robot stops when it sees the object in the goal cell (within half the
        # cell's diagonal of the goal, inside the tolerance by the margin of its
        # perception), or within the tolerance when that is the tighter
        aim = min(plan.tolerance, geometry.cell * math.sqrt(0.5))

        def reached() -> bool:
            return belief.within(goal, aim)

        ending: Ending | None = None
        if greedy:
            while body.frame < limit and not reached() and not lost():
                run_law(PUSH_LAW, reached)
        else:
            while body.frame < limit and not reached() and not lost():
                if belief.object is None:
                    status, message = Status.ERROR, "the robot has not seen the object"
                    ending = Ending.UNSEEN
                    break
                state = view.state()
                result = planner.plan(state, target)
                planner_seconds.append(result.seconds)
                if not result.solved:
                    status, message, ending = result.status, result.message, Ending.NO_PLAN
                    break
                if not result.steps:
                    message = "the object is in the goal cell but not within the tolerance"
                    ending = Ending.IN_CELL
                    break
                if not first_plan:
                    first_plan = tuple(str(s) for s in result.steps)
                deviated = execute(view, result.steps, state, run_law, steps, reached)
                if not deviated:
                    continue
                replans += 1
                if replans > plan.max_replans:
                    message = f"gave up after {plan.max_replans} replans"
                    ending = Ending.REPLANS
                    break
        if ending is None:
            if reached():
                ending = Ending.REACHED
            elif lost():
                ending = Ending.LOST
                message = (
                    f"for {belief.unrecognised:.0f} s the object was neither recognised "
                    "nor where the robot believed it (knocked over, or moved out of view?)"
                )
            else:
                ending = Ending.OUT_OF_TIME
        truth = body.world.object_pose(object_name)
        final_error = math.dist((truth.x, truth.y), target)
        sim_seconds = body.seconds
        film = tuple(body.film)
        faults = tuple(body.faults.events)
    success = final_error <= plan.tolerance
    within = {f"{t:.2f}": final_error <= t for t in JUDGED_AT}
    if not success and not message and ending is Ending.OUT_OF_TIME:
        message = f"out of time after {plan.max_seconds:g} s"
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
        ending=ending.value,
        faults=faults,
        within=within,
        frames=film,
    )
