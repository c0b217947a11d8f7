"""A goal-directed push: the planner-and-laws agent on the push task's environment.

:func:`push_episode` runs :class:`agent.pushagent.PushAgent` (plan in the pose
domain, carry the plan out with the laws, replan) on
:class:`agent.pushenv.PushEnv` through :func:`run_episode`, the loop any other
policy runs in too, and judges the push at the end on the simulator's truth:
the object's final distance from the goal within ``plan.tolerance``, and
within each of :data:`JUDGED_AT`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from agent.body import Perception
from agent.monitor import StepOutcome
from agent.outcome import Ending
from agent.pushagent import PushAgent
from agent.pushenv import JUDGED_AT, Goal, PushEnv, check_request
from agent.specs import BodySpec, PlanSpec
from agent.streams import PushStreams
from learner.laws import ControlLaw
from planner.executive import PAPER, Chaining
from planner.lattice import PoseGeometry, action_kind
from planner.pose import PoseDomain
from sim.faults import FaultEvent
from sim.types import Pose2D

__all__ = [
    "JUDGED_AT",
    "Ending",
    "Goal",
    "Policy",
    "PushResult",
    "check_request",
    "fidelity",
    "pose_geometry",
    "push_episode",
    "run_episode",
]


@dataclass(frozen=True)
class PushResult:
    """What a push did: the figures of its record (``push-<n>.json``, ``demo-<object>.json``)
    and, when filmed, the pictures from above (not part of the record). ``ending``
    (:class:`Ending`) says how it ended, ``status`` how its last planning ended;
    ``faults``: what the world's faults did during it (none unless configured);
    ``within``: whether the object ended within each of :data:`JUDGED_AT` of the goal
    (keys in metres, as text: ``"0.05"``, ``"0.10"``), whatever ``plan.tolerance`` the
    push stopped at; ``fidelity``: per action kind, how often the domain's predicted
    effect came true (:func:`fidelity`)."""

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
    fidelity: dict[str, dict[str, float]] = field(default_factory=dict, hash=False)
    frames: tuple[np.ndarray, ...] = field(default=(), repr=False, compare=False)


def fidelity(steps: Sequence[StepOutcome]) -> dict[str, dict[str, float]]:
    """The model's fidelity per action kind (move, back, turn-up, turn-down, push) over a
    push's ``steps``: how many steps it took, how many of their predicted effects came
    true (:attr:`StepOutcome.came_true`) and that share, how many ended in exactly the
    predicted abstract state, and how many replans the kind's steps caused."""
    found: dict[str, dict[str, float]] = {}
    for step in steps:
        kind, _ = action_kind(step.action)
        row = found.setdefault(kind, {"steps": 0, "came_true": 0, "exact": 0, "replans": 0})
        row["steps"] += 1
        row["came_true"] += step.came_true
        row["exact"] += step.predicted == step.perceived
        row["replans"] += step.replanned
    for row in found.values():
        row["share"] = row["came_true"] / row["steps"]
    return dict(sorted(found.items()))


def pose_geometry(cell: float, playpen_radius: float, contact: float) -> PoseGeometry:
    """The pose domain's sizes: the ``cell`` chosen (:mod:`planner.sizing`), the run's
    contact, the playpen's floor."""
    return PoseGeometry(cell=cell, contact=contact, reach=contact + 3 * cell, floor=playpen_radius)


class Policy(Protocol):
    """Anything that answers a :class:`PushEnv` observation (and its info) with an action."""

    def __call__(self, observation: Mapping[str, np.ndarray], info: Mapping[str, Any]) -> Any: ...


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
    streams: PushStreams,
    start: tuple[float, float] | None = None,
    robot_start: Pose2D | None = None,
    greedy: bool = False,
    film_every: int | None = None,
    chaining: Chaining = PAPER,
) -> PushResult:
    """Push ``object_name`` to ``goal`` with the accepted ``laws`` and the pose ``domain``
    compiled from them (see the module docstring): :class:`PushAgent` on
    :class:`~agent.pushenv.PushEnv`.

    ``streams``: the push's generators (:class:`agent.streams.PushStreams`). ``start``: the
    object's (else a seeded free place in the playpen,
    ``experimenter.place_margin`` inside its edge); ``robot_start``: the
    robot's (else a seeded free place clear of the object).
    """
    check_request(spec, object_name, goal)
    env = PushEnv(
        spec,
        perception,
        object_name,
        lambda _: streams,
        domain.seconds(plan.max_seconds),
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
        streams.choice,
        chaining,
        greedy,
        perception.spreads,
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
        message = f"out of time after {domain.seconds(plan.max_seconds):g} s"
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
        fidelity=fidelity(outcome.steps),
        frames=film,
    )
