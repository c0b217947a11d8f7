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

The robot's side of a push is :class:`PushAgent`, a policy over the push
task's Gymnasium environment (:class:`agent.pushenv.PushEnv`): it answers each
frame's observation with a command, reading its features from the frame's
percept (``info["percepts"]``), and says when it is :attr:`~PushAgent.done`.
:func:`push_episode` is that agent run on that environment
(:func:`run_episode`, the loop any other policy runs in too), judged at the
end on the simulator's truth.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable, Generator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from agent.body import Percept, Perception
from agent.monitor import StepOutcome, View, execute
from agent.pushenv import JUDGED_AT, Belief, Goal, PushEnv, check_request
from agent.runner import LawRunner
from agent.specs import BodySpec, PlanSpec
from learner.laws import ControlLaw
from planner.executive import PAPER, Chaining
from planner.lattice import PUSH_LAW, TURN_LAWS, PoseGeometry
from planner.pose import PoseDomain
from planner.replan import Replanner
from planner.solve import Status
from sim.faults import FaultEvent
from sim.specs import LaserSpec
from sim.types import Command, Pose2D

__all__ = [
    "JUDGED_AT",
    "AgentOutcome",
    "Ending",
    "Goal",
    "Policy",
    "PushAgent",
    "PushResult",
    "check_request",
    "pose_geometry",
    "push_episode",
    "run_episode",
]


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


@dataclass(frozen=True)
class AgentOutcome:
    """What :class:`PushAgent` did in an episode: its first plan, every step's outcome,
    its replans, the planner's seconds per plan, how its last planning ended
    (``status``, ``message``) and how the push ended (:class:`Ending`)."""

    plan: tuple[str, ...]
    steps: tuple[StepOutcome, ...]
    replans: int
    planner_seconds: tuple[float, ...]
    status: str
    message: str
    ending: Ending


def pose_geometry(plan: PlanSpec, playpen_radius: float, contact: float) -> PoseGeometry:
    """The pose domain's sizes: the config's cell, the run's contact, the playpen's floor."""
    return PoseGeometry(
        cell=plan.cell, contact=contact, reach=contact + 3 * plan.cell, floor=playpen_radius
    )


class Policy(Protocol):
    """Anything that answers a :class:`PushEnv` observation (and its info) with an action."""

    def __call__(self, observation: Mapping[str, np.ndarray], info: Mapping[str, Any]) -> Any: ...


class _Frames:
    """The agent's view of the frames it was shown: the last one's number and percept,
    and the simulated time (what :class:`~agent.runner.Senses` asks for)."""

    def __init__(self, rate_hz: float) -> None:
        self.rate_hz = rate_hz
        self.frame = -1
        self.percept: Percept | None = None

    @property
    def seconds(self) -> float:
        return self.frame / self.rate_hz


class PushAgent:
    """The planner-and-laws agent (module docstring) as a policy over :class:`PushEnv`.

    ``laws``: the accepted laws; ``domain``: the pose domain compiled from
    them; ``motors``, ``decide_every``: the motor set and the learner's step in
    frames; ``rng``: the executive's random commands, a generator or, for an
    agent that runs many episodes, a function from the episode's number
    (``info["episode"]``) to its generator (a push stream's third:
    :func:`agent.pushenv.push_streams`); ``greedy``: the paper's executive
    alone, running the push law. Call it with each observation and info
    (:func:`run_episode`); it feeds each frame's percepts to its own
    :class:`~agent.pushenv.Belief`, and is :attr:`done` once the push ended its
    way (:attr:`outcome`). A new episode starts at the first call after
    :meth:`reset`, or when ``info["episode"]`` changes.
    """

    def __init__(
        self,
        laws: Sequence[ControlLaw],
        domain: PoseDomain,
        plan: PlanSpec,
        motors: Sequence[tuple[float, float]],
        decide_every: int,
        rate_hz: float,
        laser: LaserSpec,
        rng: np.random.Generator | Callable[[int], np.random.Generator],
        chaining: Chaining = PAPER,
        greedy: bool = False,
    ) -> None:
        self.laws = tuple(laws)
        self.motors = tuple(motors)
        self.chaining = chaining
        self.rng = rng
        self.domain = domain
        self.plan = plan
        self.decide_every = decide_every
        self.rate_hz = rate_hz
        self.laser = laser
        self.greedy = greedy
        self.limit = round(plan.max_seconds * rate_hz)
        self.outcome: AgentOutcome | None = None
        self._agent: Generator[Command, None, AgentOutcome] | None = None
        self._episode: int | None = None

    @property
    def done(self) -> bool:
        """Whether the push ended (the agent sends nothing more)."""
        return self.outcome is not None

    def reset(self) -> None:
        """Forget the episode: the next call starts a new one."""
        self._agent = None
        self.outcome = None

    def __call__(
        self, observation: Mapping[str, np.ndarray], info: Mapping[str, Any]
    ) -> np.ndarray:
        """The command (drive, turn) for the frame ``observation`` and ``info`` show."""
        if self._agent is not None and info.get("episode") != self._episode:
            self.reset()  # a new episode
        if self.outcome is not None:
            return np.zeros(2)
        if self._agent is None:
            goal = observation["desired_goal"]
            self._episode = info.get("episode")
            rng = self.rng if isinstance(self.rng, np.random.Generator) else None
            if rng is None:
                rng = self.rng(int(info["episode"]))  # type: ignore[operator]
            self.runner = LawRunner(self.laws, self.motors, self.decide_every, rng, self.chaining)
            self._frames = _Frames(self.rate_hz)
            self._belief = Belief(self.rate_hz, self.laser)
            self._agent = self._push(Goal(float(goal[0]), float(goal[1])))
            self._feed(info)
            step = lambda: next(self._agent)  # noqa: E731
        else:
            self._feed(info)
            step = lambda: self._agent.send(None)  # noqa: E731
        try:
            command = step()
        except StopIteration as stop:
            self.outcome = stop.value
            return np.zeros(2)
        return np.array([command.drive, command.turn], dtype=float)

    def _feed(self, info: Mapping[str, Any]) -> None:
        if info["frame"] == self._frames.frame:
            return  # the frame was fed already
        for percept in info["percepts"]:
            self._belief.see(percept)
        self._frames.frame = int(info["frame"])
        self._frames.percept = info["percepts"][-1]

    def _push(self, goal: Goal) -> Generator[Command, None, AgentOutcome]:
        """The push, one frame's command at a time (module docstring)."""
        plan, frames, belief, domain = self.plan, self._frames, self._belief, self.domain
        by_id = {law.id: law for law in self.laws}
        budget = plan.step_budget * self.decide_every
        limit = self.limit
        target = (goal.x, goal.y)
        steps: list[StepOutcome] = []
        first_plan: tuple[str, ...] = ()
        planner_seconds: list[float] = []
        planner = Replanner(domain, plan.planner, plan.timeout)
        replans = 0
        status, message = Status.SOLVED, ""

        def run_law(law: str, done: Callable[[], bool]) -> Generator[Command, None, bool]:
            # a step ends early when the robot sees the object moved, or cannot
            # recognise it any more: the state is not what its plan expects
            moves = belief.moves

            def over() -> bool:
                return done() or belief.moves != moves or lost()

            return self.runner.steps(frames, law, over, budget, limit)

        def lost() -> bool:
            return belief.unrecognised >= plan.lost_seconds

        # look around (the first turning law) until the object is in view, for one
        # whole turn and a learner step at most
        turning = next(law for law in self.laws if law.id in TURN_LAWS.values())
        turn_rate = abs(dict(turning.command).get("turn", 0.0)) or 0.3
        look_until = (
            frames.frame + math.ceil(2 * math.pi / turn_rate * self.rate_hz) + self.decide_every
        )

        def looked() -> bool:
            # lost() too: a step ends at once when the robot has seen the object and
            # not recognised it for plan.lost_seconds, so looking on would never end
            return belief.object is not None or frames.frame >= look_until or lost()

        while not looked():
            yield from run_law(turning.id, looked)
        view = View(domain, frames, belief, target, by_id[PUSH_LAW])

        # the robot stops when it sees the object in the goal cell (within half the
        # cell's diagonal of the goal, inside the tolerance by the margin of its
        # perception), or within the tolerance when that is the tighter
        aim = min(plan.tolerance, domain.geometry.cell * math.sqrt(0.5))

        def reached() -> bool:
            return belief.within(goal, aim)

        ending: Ending | None = None
        if self.greedy:
            while frames.frame < limit and not reached() and not lost():
                yield from run_law(PUSH_LAW, reached)
        else:
            while frames.frame < limit and not reached() and not lost():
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
                deviated = yield from execute(view, result.steps, state, run_law, steps, reached)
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
        return AgentOutcome(
            plan=first_plan,
            steps=tuple(steps),
            replans=replans,
            planner_seconds=tuple(planner_seconds),
            status=status.value,
            message=message,
            ending=ending,
        )


def run_episode(
    env: PushEnv,
    policy: Policy,
    observation: Mapping[str, np.ndarray],
    info: Mapping[str, Any],
) -> Mapping[str, Any]:
    """Run ``policy`` on ``env`` from a reset's ``observation`` and ``info`` until the
    episode is truncated, or the policy says it is ``done`` (an attribute a policy may
    have: :class:`PushAgent` has); the last info. A policy that is not done when the
    episode is truncated is shown the last frame once more, so that it can finish."""
    while True:
        action = policy(observation, info)
        if getattr(policy, "done", False):
            return info
        observation, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            policy(observation, info)
            return info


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
    compiled from them (see the module docstring): :class:`PushAgent` on
    :class:`~agent.pushenv.PushEnv`.

    ``rngs``: placements, laser noise, the executive's random commands,
    grounding, the wheel encoders' errors, the faults. ``start``: the
    object's (else a seeded free place in the playpen,
    ``experimenter.place_margin`` inside its edge); ``robot_start``: the
    robot's (else a seeded free place clear of the object).
    """
    check_request(spec, object_name, goal)
    env = PushEnv(
        spec,
        perception,
        object_name,
        lambda _: rngs,
        plan.max_seconds,
        tolerance=plan.tolerance,
        film_every=film_every,
    )
    agent = PushAgent(
        laws,
        domain,
        plan,
        motors,
        decide_every,
        spec.rate_hz,
        spec.laser,
        rngs[2],
        chaining,
        greedy,
    )
    robot = None if robot_start is None else (robot_start.x, robot_start.y, robot_start.yaw)
    try:
        observation, info = env.reset(
            seed=0, options={"goal": goal, "start": start, "robot": robot}
        )
        run_episode(env, agent, observation, info)
        final_error = env.judge()
        sim_seconds = env.frame / spec.rate_hz
        film, faults, started = env.film, env.faults, env.start
    finally:
        env.close()
    outcome = agent.outcome
    assert outcome is not None
    success = final_error <= plan.tolerance
    within = {f"{t:.2f}": final_error <= t for t in JUDGED_AT}
    message = outcome.message
    if not success and not message and outcome.ending is Ending.OUT_OF_TIME:
        message = f"out of time after {plan.max_seconds:g} s"
    return PushResult(
        object=object_name,
        goal=(goal.x, goal.y),
        start=started,
        plan=outcome.plan,
        steps=outcome.steps,
        replans=outcome.replans,
        final_error=final_error,
        sim_seconds=sim_seconds,
        success=success,
        planner_seconds=outcome.planner_seconds,
        status=outcome.status,
        message=message,
        ending=outcome.ending.value,
        faults=faults,
        within=within,
        frames=film,
    )
