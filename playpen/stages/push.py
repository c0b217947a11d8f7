"""Goal-directed pushes in a run: its laws, its geometry and its perception, one push.

The robot's loop is :func:`agent.push.push_episode`; this stage gives it the
run's accepted laws, the pose domain's geometry and the perception learned
while exploring, and writes the record (``push-<n>.json``). The geometry is
the run's: the contact distance of the push law is the median robot-to-object
centre distance over the exploration frames in which its context held
(:func:`contact_distance`), so "in contact" in the pose domain is what the
law's ``min-distance`` threshold meant in the data.

Push ``n`` of a run draws from the push stream (:class:`agent.streams.Stream`),
``SeedSequence(seed, spawn_key=(3, n))``: placements, laser noise, the
executive's random commands and grounding.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from agent.body import Perception
from agent.errors import BadRequest
from agent.push import Goal, PushResult, pose_geometry, push_episode
from agent.streams import PushStreams
from grounding.features import named
from learner.effects import Effect
from learner.laws import ControlLaw
from planner.errors import PlannerError
from planner.pose import PoseDomain, pose_domain
from planner.pose_laws import action_laws, pose_roles
from planner.sizing import size_lattice
from planner.solve import Status
from playpen.config import Config
from playpen.errors import BadInput, PlanningFailed
from playpen.records import learned_config, read_evaluation, read_features, write_push
from playpen.run_laws import accepted_laws, yaw_refusal
from playpen.rundir import RunDir
from playpen.stages.judgement import explored_effect
from playpen.stages.learn import disturbed
from spec.kinds import OBJECT, POSITION, ROBOT

__all__ = [
    "check_planned",
    "contact_distance",
    "parse_point",
    "push_in_run",
    "push_run",
    "run_pose_domain",
]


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


def contact_distance(config: Config, trace: dict[str, np.ndarray], law: ControlLaw) -> float:
    """Median robot-to-object centre distance in the trace's frames where ``law``'s context
    held, but those the experimenter's hand disturbed (:func:`disturbed`)."""
    robot, obj = named(ROBOT, POSITION), named(OBJECT, POSITION)
    held = np.ones(len(trace[robot]), dtype=bool)
    for atom in law.context:
        held &= atom.holds(np.asarray(trace[atom.variable])[:, 0])
    gap = np.linalg.norm(trace[obj] - trace[robot], axis=1)
    held &= np.isfinite(gap) & ~disturbed(config, trace)
    if not held.any():
        raise BadInput(f"law {law.id!r}: its context never held in the exploration trace")
    return float(np.median(gap[held]))


def run_effects(
    run: RunDir, config: Config, laws: Mapping[str, ControlLaw], trace: dict[str, np.ndarray]
) -> dict[str, Effect]:
    """The measured effect of each law in ``laws`` (by action kind): the one
    ``evaluation.json`` records, or, for a run evaluated before effects were recorded,
    the exploration's (:func:`playpen.stages.judgement.explored_effect`)."""
    evaluation = read_evaluation(run)
    found = {}
    for kind, law in laws.items():
        figures = evaluation.get(law.id)
        effect = None if figures is None else figures.effect
        found[kind] = explored_effect(config, law, trace) if effect is None else effect
    return found


def run_pose_domain(run: RunDir, config: Config, laws: Sequence[ControlLaw]) -> PoseDomain:
    """The run's pose domain: its accepted laws by their roles (read from the features
    table of ``laws.json``), its contact distance, and its cell and step budgets chosen
    from the laws' measured effects (:mod:`planner.sizing`) unless ``plan.cell`` fixes
    the cell, and so the time a push may last unless ``plan.max_seconds`` fixes it;
    ``config`` as the run learned (:func:`playpen.records.learned_config`), whose
    learner step times the manoeuvres."""
    features = read_features(run)
    try:
        roles = pose_roles(laws, features)
    except PlannerError as err:
        raise BadInput(f"{run.path}: {err}; so nothing can push") from err
    by_kind = action_laws(roles)
    arrays = run.read_trace()
    contact = contact_distance(config, arrays, by_kind["push"])
    effects = run_effects(run, config, by_kind, arrays)
    plan = config.plan
    decide_every, _ = config.learn.frames(config.rate_hz)
    ids = {kind: law.id for kind, law in by_kind.items()}
    try:
        sizing = size_lattice(
            effects,
            ids,
            plan.cell if plan.cell > 0 else None,
            plan.step_budget,
            tolerance=plan.tolerance,
            step_seconds=decide_every / config.rate_hz,
            seconds=plan.max_seconds if plan.max_seconds > 0 else None,
            manoeuvres=plan.max_manoeuvres,
        )
        geometry = pose_geometry(sizing.cell, config.world.playpen_radius, contact)
        return pose_domain(laws, geometry, features, sizing)
    except PlannerError as err:
        raise BadInput(f"{run.path}: {err}") from err


def push_in_run(
    run: RunDir,
    config: Config,
    object_name: str,
    goal: Goal,
    index: int,
    start: tuple[float, float] | None = None,
    greedy: bool = False,
    film_every: int | None = None,
) -> PushResult:
    """:func:`agent.push.push_episode` with the run's accepted laws, geometry and
    perception, drawing from push stream ``index``, deciding every learner step as the
    run recorded it (whatever ``config.learn`` says); a request that cannot be
    carried out is BadInput."""
    if goal.yaw is not None:
        raise BadInput(f"--goal: a yaw was given, but {yaw_refusal(run)}; give X,Y")
    config = learned_config(run, config)
    laws = accepted_laws(run)
    domain = run_pose_domain(run, config, laws)
    grid, models = run.read_perception()
    decide_every, _ = config.learn.frames(config.rate_hz)
    try:
        return push_episode(
            config.body,
            config.plan,
            Perception(grid, tuple(models), config.grounding),
            laws,
            domain,
            config.explore.motor_commands,
            decide_every,
            object_name,
            goal,
            PushStreams.of(config.seed, index),
            start=start,
            greedy=greedy,
            film_every=film_every,
            chaining=config.plan.chaining,
        )
    except BadRequest as err:
        raise BadInput(f"--{err.field}: {err.message}") from err


def push_run(
    run: RunDir,
    object_name: str,
    goal: Goal,
    start: tuple[float, float] | None = None,
    config: Config | None = None,
    film_every: int | None = None,
) -> tuple[PushResult, Path]:
    """One push in ``run`` (with ``config``, default the run's); writes ``push-<n>.json``
    and returns the result and the record's path. Bad goals are refused before
    anything is simulated (BadInput); see :func:`check_planned` for a push that
    found no first plan."""
    config = run.read_config() if config is None else config
    index = run.next_push()
    result = push_in_run(run, config, object_name, goal, index, start=start, film_every=film_every)
    return result, write_push(run, RunDir.push(index), result)


def check_planned(result: PushResult, goal: Goal, record: Path) -> None:
    """Raise PlanningFailed when the push found no first plan (its record is written)."""
    if not result.plan and result.status != Status.SOLVED.value:
        raise PlanningFailed(
            f"no plan to push the {result.object} to ({goal.x:g}, {goal.y:g}): "
            f"the planner said {result.status}"
            + (f" ({result.message})" if result.message else "")
            + f"; the record is in {record}"
        )
