"""The planner-and-laws agent of a push, as a policy over the push task's environment.

The robot looks around (its first turning law) until it has recognised the
object, nearing it by the approach law (the law whose role is to move the
object's distance down, :mod:`planner.roles`) while it sees it but cannot yet
tell where it stands; from then on it keeps clear of the object by the spread of
the shape class it recognised (:meth:`~planner.pose.PoseDomain.kept_clear`: a
box's corners), reads
the abstract state off its own percepts (its pose, and where it
believes the object is, :class:`agent.belief.Belief`: the median of its last
few sightings, the last one kept while the object is out of view), plans in
the pose domain (:mod:`planner.pose`, :mod:`planner.replan`) and runs the
plan step by step (:mod:`agent.monitor`): a step runs the law its action came
from through the :class:`~agent.runner.LawRunner`, and ends when its effect
is observed or after its action's step budget (``plan.step_budget`` learner
steps, or more where the law's measured rate needs more: :mod:`planner.sizing`).
After a push step the robot stands still until it believes the object where it
came to rest (at most :data:`SETTLE_FRAMES`): its belief lags an object on
the move, and a push judged on the lagging belief read as one that had not
moved the object (on seed 430's half-speed turning, 131 of the 40 pushes'
replans came from push steps before, 84 after). When the state after a step
is not the one the plan expected, the robot replans from what it observes; a
step also ends at once when the robot sees the object moved (its
track broke where no motion explains it: the old sightings are forgotten) or
has, for ``plan.lost_seconds``, neither recognised it nor seen it where it
believes it is. The push ends when the robot sees the object in the goal
cell (within half a cell's diagonal of the goal: 7 cm for 10 cm cells, a
margin for its perception inside ``plan.tolerance``; or within the
tolerance, if that is tighter; with ``plan.fine_cell``, the robot plans on
in a finer lattice once the object is in the goal cell, and aims at that
lattice's goal cell), when the planner finds no plan, after
``plan.max_replans`` replans, after the time the domain allows (``plan.max_manoeuvres``
of the robot's manoeuvres at its laws' measured rates, or ``plan.max_seconds``),
or when it is lost so (:class:`Ending` names each).

The greedy baseline (``greedy=True``) runs the push law with no planner, as
the paper's robot would, and stops when the robot sees the object within the
same aim as a planned push.

:class:`PushAgent` answers each frame's observation of
:class:`agent.pushenv.PushEnv` with a command, reading its features from the
frame's percept (``info["percepts"]``), and says when it is
:attr:`~PushAgent.done`; the push's logic is a generator of commands, so the
same code that ran a body directly answers one frame at a time.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator, Mapping, Sequence
from typing import Any

import numpy as np

from agent.belief import Belief
from agent.body import Percept
from agent.monitor import StepOutcome, View, execute
from agent.outcome import AgentOutcome, Ending
from agent.pushenv import Goal
from agent.runner import LawRunner
from agent.specs import PlanSpec
from learner.laws import ControlLaw
from planner.executive import PAPER, Chaining, feature_value
from planner.lattice import action_kind
from planner.pose import PoseDomain
from planner.replan import Replanner
from planner.roles import Role, Roles
from planner.solve import Status
from sim.specs import LaserSpec
from sim.types import Command

__all__ = ["FINISH_AROUND", "SETTLE_FRAMES", "PushAgent"]

SETTLE_FRAMES = 10
"""The most frames the robot stands still after a push step, until it believes the object
where it came to rest (:meth:`agent.belief.Belief.settled`)."""
STILL = Command(0.0, 0.0)

FINISH_AROUND = 2
"""How far the finishing lattice's object cells reach from the goal, in coarse cells:
the object is in the coarse goal cell when the finish begins, and a push that
overshoots by a cell stays on the patch."""


def _may_near(law: ControlLaw, roles: Roles, percept: Percept | None) -> bool:
    """Whether ``percept`` shows the object whole and the approach ``law`` (the one
    whose role is :attr:`~planner.roles.Role.APPROACH`: it moves the object's distance
    down) may still bring the robot nearer it: its context's bounds on the object's
    distance hold (those on the bearing its chaining meets by turning). An image the
    field of view cuts is left to the look around, which turns it into view: neared,
    a can at the edge of the view left it, and the robot chased the scraps (fresh
    seed 107)."""
    if percept is None or percept.object_track < 0 or percept.object_cut:
        return False
    distance = feature_value(percept.features, law.property)
    if not math.isfinite(distance):
        return False
    return all(bool(atom.holds(np.asarray(distance))) for atom in roles.distance_atoms(law))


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
    alone, running the push law; ``spreads``: how far each shape class of the
    perception's library stands out beyond its nearest face (m,
    :attr:`grounding.shapes.ShapeModel.spread`, by class): once it has
    recognised the object, the robot keeps that much farther clear of it
    (:meth:`~planner.pose.PoseDomain.kept_clear`). Call it with each observation and info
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
        spreads: Sequence[float] = (),
    ) -> None:
        self.laws = tuple(laws)
        self.spreads = tuple(spreads)
        self.motors = tuple(motors)
        self.chaining = chaining
        self.rng = rng
        self.domain = domain
        self.plan = plan
        self.decide_every = decide_every
        self.rate_hz = rate_hz
        self.laser = laser
        self.greedy = greedy
        self.limit = round(domain.seconds(plan.max_seconds) * rate_hz)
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
            self._start(observation, info)
        self._feed(info)
        try:
            command = self._agent.send(None)  # the first send starts the generator
        except StopIteration as stop:
            self.outcome = stop.value
            return np.zeros(2)
        return np.array([command.drive, command.turn], dtype=float)

    def _start(self, observation: Mapping[str, np.ndarray], info: Mapping[str, Any]) -> None:
        """A new episode: its runner (drawing from the episode's generator), frames,
        belief, and the push toward the observation's goal."""
        goal = observation["desired_goal"]
        self._episode = info.get("episode")
        rng = self.rng if isinstance(self.rng, np.random.Generator) else self.rng(self._episode)
        self.runner = LawRunner(self.laws, self.motors, self.decide_every, rng, self.chaining)
        self._frames = _Frames(self.rate_hz)
        self._belief = Belief(self.rate_hz, self.laser)
        self._agent = self._push(Goal(float(goal[0]), float(goal[1])))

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
        roles = domain.roles
        push = roles.law(Role.PUSH)
        assert push is not None  # the domain was compiled with one
        limit = self.limit
        target = (goal.x, goal.y)
        steps: list[StepOutcome] = []
        first_plan: tuple[str, ...] = ()
        planner_seconds: list[float] = []
        replans = 0
        status, message = Status.SOLVED, ""

        def run_law(
            law: str, done: Callable[[], bool], action: str | None = None
        ) -> Generator[Command, None, bool]:
            # a step ends early when the robot sees the object moved, or cannot
            # recognise it any more: the state is not what its plan expects; it may
            # run for its action's budget (planner.sizing), at least plan.step_budget
            moves = belief.moves

            def over() -> bool:
                return done() or belief.moves != moves or lost()

            steps = plan.step_budget if action is None else domain.budget(action, plan.step_budget)
            got = yield from self.runner.steps(frames, law, over, steps * self.decide_every, limit)
            if action is not None and action_kind(action)[0] == "push":
                yield from hold()
            return got

        def hold() -> Generator[Command, None, None]:
            # after a push the robot stands still until it believes the object where it
            # came to rest: the belief is the median of the last few sightings, which
            # lag an object on the move by half their span (6 cm at 0.3 m/s), and a
            # push judged on them read as one that had not moved the object
            assert frames.percept is not None
            stopped = frames.percept.time
            until = frames.frame + SETTLE_FRAMES
            while frames.frame < min(until, limit) and not belief.settled(stopped):
                yield STILL

        def lost() -> bool:
            return belief.unrecognised >= plan.lost_seconds

        # look around (the first turning law) until the object is in view, for one
        # whole turn and a learner step at most
        turning = roles.of(Role.TURN)[0].law
        turn_rate = abs(dict(turning.command).get("turn", 0.0)) or 0.3
        look_until = (
            frames.frame + math.ceil(2 * math.pi / turn_rate * self.rate_hz) + self.decide_every
        )

        def looked() -> bool:
            # the look is bounded by a whole turn at the turning law's rate, not by
            # plan.lost_seconds: turning at half speed, a robot that saw a bin's one
            # face from afar gave up after 10 s, before it had turned to near it (3 of
            # the 8 misses of fresh seed 480's half-speed turning)
            return belief.object is not None or frames.frame >= look_until

        approach = roles.law(Role.APPROACH)
        while not looked():
            # an object in view but not recognised is neared by the approach law: from
            # afar a bin shows one face, which pins no pose, and the robot turning on
            # the spot never recognised it (fresh seed 107); a learner step at a time
            near = approach is not None and _may_near(approach, roles, frames.percept)
            law = approach.id if near else turning.id
            yield from self.runner.steps(frames, law, looked, self.decide_every, limit)
        # the robot stops when it sees the object in the goal cell of its finest
        # lattice (within half the cell's diagonal of the goal, inside the tolerance
        # by the margin of its perception), or within the tolerance when that is the
        # tighter; a finishing lattice takes over once the object is in the coarse
        # lattice's goal cell
        if 0 <= belief.object_class < len(self.spreads):
            domain = domain.kept_clear(self.spreads[belief.object_class])
        finish = domain.finishing(plan.fine_cell, FINISH_AROUND)
        finest = domain if finish is None else finish
        aim = min(plan.tolerance, finest.geometry.cell * math.sqrt(0.5))
        # each lattice's planner (its tasks kept) and view of the state
        coarse = (
            Replanner(domain, plan.planner, plan.timeout),
            View(domain, frames, belief, target, push),
        )
        fine = coarse
        if finish is not None:
            fine = (
                Replanner(finish, plan.planner, plan.timeout),
                View(finish, frames, belief, target, push),
            )
        (planner, view), finishing = coarse, False
        back_at = -1  # the frame at which the finish last handed back: no plan from there

        def reached() -> bool:
            return belief.within(target, aim)

        ending: Ending | None = None
        if self.greedy:
            while frames.frame < limit and not reached() and not lost():
                yield from run_law(push.id, reached)
        else:
            while frames.frame < limit and not reached() and not lost():
                if belief.object is None:
                    status, message = Status.ERROR, "the robot has not seen the object"
                    ending = Ending.UNSEEN
                    break
                state = view.state()
                result = planner.plan(state, target)
                planner_seconds.append(result.seconds)
                if not result.solved and finishing and result.status is not Status.TIMEOUT:
                    # pushed off the finishing patch: back to the coarse lattice
                    (planner, view), finishing = coarse, False
                    back_at = frames.frame
                    replans += 1
                    continue
                if not result.solved:
                    status, message, ending = result.status, result.message, Ending.NO_PLAN
                    break
                if (
                    not result.steps
                    and fine is not coarse
                    and not finishing
                    and back_at != frames.frame
                ):
                    # in the coarse goal cell: plan on in the finishing lattice
                    (planner, view), finishing = fine, True
                    continue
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
