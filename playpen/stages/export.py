"""Exporting a run's accepted laws as PDDL: the law domain and the pose domain.

``playpen export RUN`` writes four files into the run folder:

- ``domain-laws.pddl`` and ``problem-laws.pddl``: the law domain of the
  accepted laws on the object's features (:func:`planner.compile.law_domain`),
  with the problem of bringing about the context of the law at the top of
  their dependency graph (the push law, when it was accepted), and running
  it, from the object far away and to the side: ``min-distance`` above, and
  ``mean-index`` beyond, every threshold the laws use.
- ``domain-pose.pddl`` and ``problem-pose.pddl``: the pose domain
  (:func:`planner.pose.pose_domain`) with the problem of pushing the object
  from ``start`` to ``goal`` (defaults :data:`DEFAULT_START`,
  :data:`DEFAULT_ROBOT`, :data:`DEFAULT_GOAL`). Only when the laws it needs
  (the push law, the drive law, a turning law) were accepted and read what it
  can translate: else :func:`playpen.run_laws.no_pose_reason` says which law
  and why, for the summary and the report.

The text is deterministic: the same run gives the same bytes, in any
process. Each file starts with a comment naming the run's seed and, for
each action, the law it came from; the pose domain's also names each
accepted law it has no action for, and why (:mod:`planner.roles`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import networkx as nx

from agent.push import Goal
from learner.conjunction import Atom
from learner.features import Feature
from learner.laws import ControlLaw
from planner.compile import LawDomain, law_domain
from planner.dependency import dependency_graph
from planner.errors import PlannerError
from planner.pose_laws import untranslated
from planner.roles import Role, Untranslated, read_roles
from planner.writing import pddl_texts
from playpen.errors import BadInput
from playpen.records import read_features
from playpen.run_laws import accepted_laws, no_pose_reason, yaw_refusal
from playpen.rundir import RunDir
from playpen.stages.push import run_pose_domain
from spec.kinds import ROBOT

__all__ = [
    "DEFAULT_GOAL",
    "DEFAULT_ROBOT",
    "DEFAULT_START",
    "EXAMPLES",
    "EXPORTS",
    "PddlFiles",
    "example_files",
    "export_run",
    "law_problem_start",
    "object_laws",
    "pddl_files",
    "untranslated_laws",
]

EXPORTS = (*RunDir.LAW_EXPORTS, *RunDir.POSE_EXPORTS)
DEFAULT_START = (-0.2, 0.1)
"""The exported pose problem's object start (m)."""
DEFAULT_ROBOT = (-0.7, -0.3, 0.0)
"""The exported pose problem's robot start: x, y (m), heading (rad)."""
DEFAULT_GOAL = Goal(0.3, -0.1)
"""The exported pose problem's goal (m)."""


@dataclass(frozen=True)
class PddlFiles:
    """The four texts of an export, by file name."""

    texts: dict[str, str]


def object_laws(laws: Sequence[ControlLaw], features: Mapping[str, Feature]) -> list[ControlLaw]:
    """The laws on the object's features (the law domain's): the self-model's (laws on
    features of the robot, by the features table) are left out."""
    return [
        law for law in laws if law.property not in features or features[law.property].of != ROBOT
    ]


def law_problem_start(domain: LawDomain) -> dict[str, float]:
    """The object far away and to the side: each feature in the highest of its regions
    in which a law that moves it still applies (by its atoms on that feature), so
    that the laws have something to do; at the middle of the region, or just above
    the last landmark when that region is the open top one."""
    start = {}
    for feature, marks in sorted(domain.landmarks.items()):
        bounds = (-math.inf, *marks, math.inf)
        movers = [
            law
            for law in domain.laws
            if law.property == feature and law.description in ("up", "down")
        ]
        usable = [
            i
            for i in range(len(marks) + 1)
            if any(
                all(i in domain.holds_in(a) for a in law.context if a.variable == feature)
                for law in movers
            )
        ]
        top = max(usable, default=len(marks))
        low, high = bounds[top], bounds[top + 1]
        if not marks:
            start[feature] = 0.0
        elif math.isinf(high):
            start[feature] = low + 0.05
        elif math.isinf(low):
            start[feature] = high - 0.05
        else:
            start[feature] = (low + high) / 2
    return start


def _top_law(laws: Sequence[ControlLaw], features: Mapping[str, Feature]) -> ControlLaw:
    """The law that pushes the object (:mod:`planner.roles`) if it is among ``laws``,
    else the law that calls the most others (the top of their dependency graph; the
    first such in ``laws`` on a tie)."""
    graph = dependency_graph(laws)
    push = read_roles(laws, features).law(Role.PUSH)
    if push is not None:
        return push
    return max(laws, key=lambda law: len(nx.descendants(graph, law.id)))


def _law_goal(domain: LawDomain, law: ControlLaw) -> tuple[tuple[Atom, ...], tuple[str, ...]]:
    """The law problem's goal for ``law``: that it ran (a law that moves no feature
    between regions, as the push law), else that its change is done (its feature in
    the last region it moves towards), else that its context holds."""
    if law.description not in ("up", "down"):
        return (), (law.id,)
    marks = domain.landmarks.get(law.property, ())
    if marks:
        low = law.description == "down"
        return (Atom(law.property, "<=" if low else ">=", marks[0] if low else marks[-1]),), ()
    return tuple(law.context), ()


def _header(seed: int, law_of: dict[str, str], untranslated: Sequence[Untranslated] = ()) -> str:
    lines = [f"; exported by playpen from a run with seed {seed}"]
    by_law: dict[str, list[str]] = {}
    for action, law in sorted(law_of.items()):
        by_law.setdefault(law, []).append(action)
    for law, actions in sorted(by_law.items(), key=lambda item: item[1][0]):
        word = "action" if len(actions) == 1 else "actions"
        lines.append(f"; {word} {' '.join(actions)}: law {law}")
    for item in untranslated:
        lines.append(f"; no action: law {item.law}: {item.reason}")
    return "\n".join(lines) + "\n"


def pddl_files(
    run: RunDir,
    goal: Goal = DEFAULT_GOAL,
    start: tuple[float, float] = DEFAULT_START,
    robot: tuple[float, float, float] = DEFAULT_ROBOT,
) -> PddlFiles:
    """The PDDL texts of the run's accepted laws (nothing is written): the law domain's
    two, and the pose domain's two when the laws it needs were accepted
    (:func:`playpen.run_laws.no_pose_reason` says why not)."""
    if not run.has(RunDir.EVALUATION):
        raise BadInput(f"{run.path}: expected {RunDir.EVALUATION}; run `playpen evaluate` first")
    config = run.read_config()
    laws = accepted_laws(run)
    features = read_features(run)
    texts: dict[str, str] = {}
    on_object = object_laws(laws, features)
    if not on_object:
        raise BadInput(f"{run.path}: no accepted law on the object's features to export")
    domain = law_domain(on_object, name="playpen-laws")
    context, ran = _law_goal(domain, _top_law(on_object, features))
    problem = domain.problem(law_problem_start(domain), context, ran, name="playpen-laws")
    domain_text, problem_text = pddl_texts(problem)
    header = _header(config.seed, domain.law_of)
    domain_file, problem_file = RunDir.LAW_EXPORTS
    texts[domain_file] = header + domain_text
    texts[problem_file] = header + problem_text
    if no_pose_reason(run) is not None:  # the law domain alone, and the reason said
        return PddlFiles(texts)
    pose = run_pose_domain(run, config, laws)
    if goal.yaw is not None:
        raise BadInput(f"--goal: a yaw was given, but {yaw_refusal(run)}; give X,Y")
    target = (goal.x, goal.y)
    state = pose.state_of(robot[:2], robot[2], start, target)
    try:
        problem = pose.problem(state, target, name="playpen-pose")
    except PlannerError as err:
        raise BadInput(f"--goal: {str(err).removeprefix('goal: ')}") from err
    domain_text, problem_text = pddl_texts(problem)
    geometry = pose.geometry
    sizes = (f"cells of {geometry.cell:g} m",) if pose.sizing is None else pose.sizing.notes
    header = _header(config.seed, pose.law_of, pose.untranslated) + "".join(
        f"; {note}\n" for note in sizes
    )
    header += (
        f"; contact at {geometry.contact:.3f} m (the push law's context, measured); "
        f"floor radius {geometry.floor:g} m\n"
    )
    domain_file, problem_file = RunDir.POSE_EXPORTS
    texts[domain_file] = header + domain_text
    texts[problem_file] = header + problem_text
    return PddlFiles(texts)


EXAMPLES: tuple[tuple[str, tuple[float, float], tuple[float, float, float], Goal], ...] = (
    ("problem-pose-across.pddl", (0.35, 0.0), (0.8, 0.3, math.pi), Goal(-0.35, 0.0)),
    ("problem-pose-behind.pddl", (0.0, -0.3), (0.0, 0.2, -math.pi / 2), Goal(0.2, 0.3)),
)
"""More pose problems for ``domains/`` (name, object start, robot start, goal): a push
across the playpen, and one where the robot starts on the wrong side of the object."""


def example_files(run: RunDir) -> dict[str, str]:
    """The exported files and the :data:`EXAMPLES` problems, by file name."""
    texts = dict(pddl_files(run).texts)
    if RunDir.POSE_EXPORTS[0] not in texts:
        return dict(sorted(texts.items()))
    for name, start, robot, goal in EXAMPLES:
        texts[name] = pddl_files(run, goal, start, robot).texts[RunDir.POSE_EXPORTS[1]]
    return dict(sorted(texts.items()))


def untranslated_laws(run: RunDir) -> tuple[Untranslated, ...]:
    """The run's accepted laws that the pose domain has no action for, each with why
    (:func:`planner.pose_laws.untranslated`); the pose domain's header lists them."""
    roles = read_roles(accepted_laws(run), read_features(run))
    return untranslated(roles)


def export_run(
    run: RunDir, goal: Goal = DEFAULT_GOAL, out: Path | None = None, examples: bool = False
) -> list[Path]:
    """Write the run's four PDDL files (into ``out``, default the run folder; with
    ``examples``, the :data:`EXAMPLES` problems too); the paths written."""
    texts = example_files(run) if examples else pddl_files(run, goal).texts
    if examples and goal != DEFAULT_GOAL:
        texts.update(pddl_files(run, goal).texts)
    target = run if out is None else RunDir(out)
    if out is not None:
        if out.exists() and not out.is_dir():
            raise BadInput(f"--out {out}: expected a folder, found a file")
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise BadInput(f"--out {out}: cannot create the folder: {err.strerror}") from err
    return [target.write_text(name, text) for name, text in texts.items()]
