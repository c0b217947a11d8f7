"""Evaluating candidate laws by running them (paper, "Evaluation").

Each candidate law gets one evaluation episode, set up as exploration is:
the experimenter tends the playpen, and outside it the robot homes. Inside,
where it would babble, it runs the law through the back-chaining
:class:`~planner.executive.Executive` over all the candidates, choosing a
command every learner step (``learn.step_seconds``) and holding it for that
step. It perceives online: every scan is grounded against the background
grid and shape library learned while exploring (``perception.npz``).

Laws are evaluated in rounds, those that call no other law first
(:func:`evaluation_order`): a law may back-chain through the laws it is on a
cycle with and through those already accepted, never through a candidate
that failed. Without that, the approach law (whose context says
``min-distance >= 0.29``: from nearer, one step cannot close a full eps)
handed the push law's robot to the weak ``min-distance up`` candidate, which
turned it away from every object it was about to touch.

From the episode, at each decision whose step has a measurable change (the
same rules as for learning: no hand move, no episode end, a feature that
failed leaves its change undefined): the law *ran* when its own context held
and its command was sent; the change *happened* when the law's label (up,
down or direction, with the law's own eps and eps') holds over the step.
precision = P(happened | ran), recall = P(ran | happened), F-measure =
sqrt(precision * recall), applicability = P(context held) over those
decisions. A law is accepted when F >= ``evaluate.min_f_measure`` and
applicability >= ``evaluate.min_applicability``.

A law that fails is refined (:func:`refine`, ``evaluate.refine_rounds``
times at most): learned again from the exploration plus its own evaluation
episodes; when that gives a different law (another context, result or
command), the new law is run in a fresh episode, and its figures, with the
law itself under ``refined``, are the ones kept. Later rounds chain
through the refined versions of accepted laws (:func:`final_laws`).

Law ``i`` (in ``laws.json`` order) draws from
``SeedSequence(seed, spawn_key=(2, i))`` (its ``r``-th refinement from
``(2, i, r)``); the experimenter's objects take
equal shares of its episode in turn, as they took turns while exploring.
Each episode is a pure function of the run, ``i`` and the verdicts on the
laws it may call, so the episodes run in a process pool: a law starts as
soon as the laws of earlier rounds it may come to call are evaluated (not
when the whole round is), those that others wait for first.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import shutil
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, Executor, wait
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import networkx as nx
import numpy as np

from grounding.features import FEATURES
from grounding.grounder import Grounder
from grounding.occupancy import OccupancyGrid
from grounding.shapes import ShapeModel
from learner.deltas import examples
from learner.labels import direction, down, up
from learner.laws import ControlLaw
from learner.mine import mine_laws
from planner.dependency import dependency_graph, layers
from planner.executive import Executive
from playpen.config import Config
from playpen.errors import BadInput, DamagedRunFile
from playpen.learn import LAWS as LAWS_FILE
from playpen.learn import learner_trace, perceived_features, read_laws
from playpen.pool import worker_pool
from playpen.rundir import RunDir
from sim.experimenter import Experimenter
from sim.policies import ExplorationPolicy
from sim.types import Command
from sim.world import World

__all__ = [
    "EVALUATION",
    "EVALUATION_SCHEMA",
    "EVALUATION_STREAM",
    "LawEvaluation",
    "accepted_laws",
    "evaluate_run",
    "evaluation_episode",
    "evaluation_order",
    "final_laws",
    "measure",
    "read_evaluation",
    "refine",
]

EVALUATION = "evaluation.json"
EVALUATION_SCHEMA = 2
EVALUATION_STREAM = 2
_POSE_FEATURES = frozenset({"object-position", "object-heading"})
"""The features read off the fitted shape model (the others need only the image)."""
KEPT_SCHEMA = 1
"""The schema of the figures ``evaluate_run`` keeps while it works (``keep``)."""
MOTORS = ("drive", "turn")

Progress = Callable[[int], None]
"""Called with a number of laws just evaluated."""


@dataclass(frozen=True)
class LawEvaluation:
    """How one law did when run: the figures of ``evaluation.json``."""

    law: str
    precision: float
    recall: float
    f_measure: float
    applicability: float
    accepted: bool
    frames: int
    decisions: int
    ran: int
    changed: int
    refined: ControlLaw | None = None

    def as_json(self) -> dict[str, Any]:
        """The figures as plain data (without the law's id, which keys them); a refined
        law is written out in full (``laws.json`` layout)."""
        data = asdict(self)
        del data["law"]
        data["refined"] = None if self.refined is None else self.refined.as_json()
        return data


def _episode_rngs(seed: int, index: int, attempt: int = 0) -> tuple[np.random.Generator, ...]:
    """The (laser noise, experimenter, executive, grounding) generators of law ``index``
    (``attempt`` > 0: the episode of its ``attempt``-th refinement)."""
    key = (EVALUATION_STREAM, index) if attempt == 0 else (EVALUATION_STREAM, index, attempt)
    root = np.random.SeedSequence(seed, spawn_key=key)
    return tuple(np.random.default_rng(s) for s in root.spawn(4))


def evaluation_episode(
    config: Config,
    laws: Sequence[ControlLaw],
    index: int,
    grid: OccupancyGrid,
    models: list[ShapeModel],
    available: Sequence[int] | None = None,
    attempt: int = 0,
) -> dict[str, np.ndarray]:
    """Run law ``laws[index]`` for one evaluation episode; its per-frame arrays.

    The executive back-chains over the laws ``available`` (indices into
    ``laws``, default all; the target is always among them).

    Besides the features (by name), ``motor``, ``hand_moved``, ``episode``
    and ``robot_pose``: ``decided`` (a command was chosen at this frame) and
    ``ran`` (the law's own context held, so its command was chosen: the
    executive runs the target whenever it can), meaningful where ``decided``.
    """
    target = laws[index]
    n = round(config.evaluate.minutes * 60.0 * config.rate_hz)
    decide_every, _ = config.learn.frames(config.rate_hz)
    noise_rng, hand_rng, choice_rng, grounding_rng = _episode_rngs(config.seed, index, attempt)
    chosen = set(range(len(laws)) if available is None else available) | {index}
    usable = [law for i, law in enumerate(laws) if i in chosen]
    executive = Executive(usable, config.explore.motor_commands, MOTORS, choice_rng)
    if not _reads_object_pose(usable):
        models = []  # nothing in play reads the object's pose: do not fit shape models
    features = {name: np.full((n, dim), np.nan) for name, dim in FEATURES.items()}
    motor = np.empty((n, 2))
    robot_pose = np.empty((n, 3))
    hand_moved = np.zeros(n, dtype=bool)
    decided = np.zeros(n, dtype=bool)
    ran = np.zeros(n, dtype=bool)
    with World(config.world, config.robot, config.laser, config.objects, noise_rng) as world:
        steps = world.steps_per_frame(config.rate_hz)
        grounder = Grounder(
            grid, world.angles, config.laser.max_range, config.grounding, models, grounding_rng
        )
        hand = Experimenter(world, config.experimenter, hand_rng)
        hand.set_robot_down()
        names = config.experimenter.objects
        # each object an equal share of the episode, in turn
        starts = np.linspace(0, n, len(names) + 1).astype(int)[:-1]
        turns = {int(k): name for k, name in zip(starts, names, strict=True)}
        # the policy only homes here (inside, the executive chooses): it draws nothing
        policy = ExplorationPolicy(
            config.explore.commands,
            config.hold_frames,
            config.world.playpen_radius,
            config.rate_hz,
            choice_rng,
        )
        moved = True
        held: Command | None = None
        left = 0
        last = None
        for k in range(n):
            if k in turns:
                hand.start(turns[k])
                moved, held = True, None
            pose = world.robot_pose()
            robot_pose[k] = pose
            scan = world.scan(pose)
            frame = grounder.step(scan, np.asarray(robot_pose[k]), k / config.rate_hz)
            for name, value in frame.features.items():
                features[name][k] = value
            hand_moved[k] = moved
            if policy.inside(pose):
                if held is None or left == 0:
                    decision = executive.decide(target.id, frame.features)
                    held = Command(*decision.command)
                    left = decide_every
                    decided[k] = True
                    ran[k] = decision.law == target.id
                left -= 1
                command = held
            else:
                held = None
                command = policy.homing(pose)
            motor[k] = command
            if command != last:
                world.command(command)
                last = command
            world.step(steps)
            moved = hand.tend()
    return {
        **features,
        "motor": motor,
        "robot_pose": robot_pose,
        "hand_moved": hand_moved,
        "episode": np.zeros(n, dtype=np.int32),
        "decided": decided,
        "ran": ran,
    }


def _reads_object_pose(laws: Sequence[ControlLaw]) -> bool:
    """Whether any of ``laws`` reads the object's pose: as its property, as the
    reference of its direction, or in its context.

    An episode whose laws read none has no use for the pose features, the
    only ones that need the shape models (point-to-line ICP, most of
    grounding's time); without models the grounder still finds the object's
    image, and its ``mean-index`` and ``min-distance`` are the same.
    """
    for law in laws:
        read = {law.property, _reference(law)} | {atom.variable for atom in law.context}
        if read & _POSE_FEATURES:
            return True
    return False


def _reference(law: ControlLaw) -> str | None:
    """The feature a direction law's change follows (``direction[p]``: p), else None."""
    if not law.description.startswith("direction["):
        return None
    return law.description.removeprefix("direction[").removesuffix("]")


def _labels(law: ControlLaw, ex) -> np.ndarray:
    delta = ex.deltas[law.property]
    if law.description == "up":
        return up(delta, law.epsilon)
    if law.description == "down":
        return down(delta, law.epsilon)
    reference = _reference(law)
    if law.epsilon_prime is None:
        raise ValueError(f"law {law.id!r}: a direction law needs eps'")
    if reference not in ex.features:  # never perceived in this episode: never labelled
        return np.zeros(ex.count, dtype=bool)
    return direction(delta, ex.features[reference], law.epsilon, law.epsilon_prime)


def measure(config: Config, law: ControlLaw, episode: dict[str, np.ndarray]) -> LawEvaluation:
    """The law's figures from its evaluation episode (see the module docstring)."""
    n = len(episode["motor"])
    nothing = np.zeros(0, dtype=bool)
    present = [name for name in FEATURES if not np.isnan(episode[name]).all()]
    step, _ = config.learn.frames(config.rate_hz)
    if law.property not in present or n <= step:
        return _figures(config, law, n, nothing, nothing, nothing)
    trace = learner_trace(config, episode, tuple(present))
    ex = examples(trace, step, stride=1)
    at = episode["decided"][ex.start]
    defined = np.isfinite(ex.deltas[law.property][at]).all(axis=1)
    happened = _labels(law, ex)[at] & defined
    in_context = episode["ran"][ex.start][at]
    return _figures(config, law, n, in_context & defined, happened, in_context)


def _figures(
    config: Config,
    law: ControlLaw,
    frames: int,
    ran: np.ndarray,
    happened: np.ndarray,
    in_context: np.ndarray,
) -> LawEvaluation:
    hits = int((ran & happened).sum())
    precision = hits / int(ran.sum()) if ran.any() else 0.0
    recall = hits / int(happened.sum()) if happened.any() else 0.0
    f_measure = math.sqrt(precision * recall)
    applicability = float(in_context.mean()) if in_context.size else 0.0
    accepted = (
        f_measure >= config.evaluate.min_f_measure
        and applicability >= config.evaluate.min_applicability
    )
    return LawEvaluation(
        law=law.id,
        precision=precision,
        recall=recall,
        f_measure=f_measure,
        applicability=applicability,
        accepted=bool(accepted),
        frames=frames,
        decisions=int(in_context.size),
        ran=int(ran.sum()),
        changed=int(happened.sum()),
    )


def refine(
    config: Config,
    exploration: dict[str, np.ndarray],
    episodes: Sequence[dict[str, np.ndarray]],
    law: ControlLaw,
) -> ControlLaw | None:
    """``law`` learned again from the exploration and ``episodes`` (its own evaluation
    episodes), or None when that yields no law of its id or the same law."""
    keys = (*FEATURES, "motor", "hand_moved", "episode")
    parts = [{k: exploration[k] for k in keys}]
    session = int(np.max(exploration["episode"])) + 1
    for episode in episodes:
        part = {k: episode[k] for k in keys}
        part["episode"] = np.full(len(part["motor"]), session, dtype=np.int32)
        parts.append(part)
        session += 1
    joined = {k: np.concatenate([np.asarray(p[k]) for p in parts]) for k in keys}
    again = mine_laws(learner_trace(config, joined, perceived_features(joined)), config.learn)
    found = next((candidate for candidate in again if candidate.id == law.id), None)
    if found is None or (found.context, found.result, found.command) == (
        law.context,
        law.result,
        law.command,
    ):
        return None
    return found


def _evaluate_one(args: tuple[str, int, tuple[int, ...], dict[int, dict]]) -> LawEvaluation:
    path, index, available, replaced = args
    run = RunDir(path)
    config = run.read_config()
    laws = read_laws(run)
    for i, data in replaced.items():
        laws[i] = ControlLaw.from_json(data)
    grid, models = run.read_perception()
    episode = evaluation_episode(config, laws, index, grid, models, available)
    result = measure(config, laws[index], episode)
    episodes = [episode]
    exploration: dict[str, np.ndarray] | None = None
    for attempt in range(1, config.evaluate.refine_rounds + 1):
        if result.accepted or result.decisions == 0:
            break
        if exploration is None:
            exploration = run.read_trace()
        better = refine(config, exploration, episodes, laws[index])
        if better is None:
            break
        laws[index] = better
        episode = evaluation_episode(config, laws, index, grid, models, available, attempt)
        episodes.append(episode)
        result = dataclasses.replace(measure(config, better, episode), refined=better)
    return result


def evaluation_order(laws: Sequence[ControlLaw]) -> list[list[tuple[int, tuple[int, ...]]]]:
    """Rounds of (law index, laws it may call besides the accepted ones of earlier rounds).

    A round is a layer of the dependency graph of all candidates (laws that
    call no other first). Within a round a law may call the laws it is on a
    cycle with (``mean-index`` up and down meet each other's bounds); below
    it, only the laws accepted in earlier rounds: a law that failed its own
    evaluation is discarded, and no other law may lean on it.
    """
    graph = dependency_graph(laws)
    layer_of = layers(graph)
    cycles = {
        node: component
        for component in nx.strongly_connected_components(graph)
        for node in component
    }
    index_of = {law.id: i for i, law in enumerate(laws)}
    rounds: dict[int, list[tuple[int, tuple[int, ...]]]] = {}
    for i, law in enumerate(laws):
        mates = tuple(sorted(index_of[m] for m in cycles[law.id]))
        rounds.setdefault(layer_of[law.id], []).append((i, mates))
    return [rounds[layer] for layer in sorted(rounds)]


def _reach(
    laws: Sequence[ControlLaw],
    index: int,
    mates: tuple[int, ...],
    round_of: Mapping[int, int],
    found: Mapping[int, LawEvaluation],
) -> set[int]:
    """The laws of earlier rounds (and the mates) that law ``index`` may come to call:
    those it reaches in the dependency graph through laws not discarded, each taken
    as refined when it was. Laws not yet evaluated are followed as they are."""
    own = round_of[index]
    members = []
    for j, law in enumerate(laws):
        result = found.get(j)
        if j == index or j in mates:
            members.append(law)
        elif round_of[j] < own and (result is None or result.accepted):
            refined = None if result is None else result.refined
            members.append(law if refined is None else refined)
    graph = dependency_graph(members)
    index_of = {law.id: j for j, law in enumerate(laws)}
    return {index_of[name] for name in nx.descendants(graph, laws[index].id)}


def evaluate_run(
    run: RunDir,
    workers: int = 1,
    progress: Progress | None = None,
    keep: Path | None = None,
    pool: Executor | None = None,
) -> list[LawEvaluation]:
    """Evaluate every candidate law of the run; write ``evaluation.json``.

    A law's episode starts as soon as every law of an earlier round that it
    may come to call (:func:`_reach`) has been evaluated: it may call those
    accepted, as refined, and its mates. Laws that others wait for go first.
    The episodes are the same in any order and with any number of workers.

    With ``keep`` (a folder), each law's figures are kept there as soon as
    they are known, and a later call on the same run (the same config and
    candidate laws) takes them from there instead of running the law again:
    an interruption loses only the episodes in progress. The folder is
    removed once ``evaluation.json`` is written. ``pool``: a process pool to use
    instead of opening one.
    """
    for name in (RunDir.CONFIG, RunDir.TRACE, "laws.json"):
        if not run.has(name):
            raise BadInput(
                f"{run.path}: expected {name}; run `playpen explore` and `playpen learn` first"
            )
    laws = read_laws(run)
    run.read_perception()  # fail here, once, on a missing or damaged file
    rounds = evaluation_order(laws)
    round_of = {i: r for r, round_ in enumerate(rounds) for i, _ in round_}
    mates_of = {i: mates for round_ in rounds for i, mates in round_}
    graph = dependency_graph(laws)
    waiting_on = {law.id: len(nx.ancestors(graph, law.id)) for law in laws}
    found: dict[int, LawEvaluation] = {}
    stamp = _stamp(run)
    if keep is not None:
        keep.mkdir(parents=True, exist_ok=True)
        for i, law in enumerate(laws):
            kept = _read_kept(keep, i, stamp, law.id)
            if kept is not None:
                found[i] = kept
    pending = sorted(
        (i for i in round_of if i not in found),
        key=lambda i: (-waiting_on[laws[i].id], round_of[i], i),
    )

    def job(i: int):
        reach = _reach(laws, i, mates_of[i], round_of, found)
        if any(j not in found for j in reach if round_of[j] < round_of[i]):
            return None  # a law it may call is not evaluated yet
        accepted = {j for j in reach if j in found and found[j].accepted}
        replaced = {j: found[j].refined.as_json() for j in accepted if found[j].refined}
        return (str(run.path), i, tuple(sorted({*mates_of[i], *accepted})), replaced)

    def done(i: int, result: LawEvaluation) -> None:
        found[i] = result
        if keep is not None:
            kept = {"schema": KEPT_SCHEMA, "stamp": stamp, "figures": result.as_json()}
            RunDir(keep).write_text(f"law-{i}.json", json.dumps(kept) + "\n")
        if progress is not None:
            progress(1)

    if progress is not None and found:
        progress(len(found))

    workers = max(1, workers)
    with worker_pool(workers, pool) as executor:
        running: dict = {}
        while pending or running:
            for i in list(pending):
                if len(running) >= workers:
                    break
                args = job(i)
                if args is None:
                    continue
                pending.remove(i)
                if executor is None:
                    done(i, _evaluate_one(args))
                    break  # a verdict changes who is ready: look again from the first
                running[executor.submit(_evaluate_one, args)] = i
            if running:
                finished, _ = wait(running, return_when=FIRST_COMPLETED)
                for future in finished:
                    done(running.pop(future), future.result())
    ordered = [found[i] for i in range(len(laws))]
    data = {
        "schema": EVALUATION_SCHEMA,
        "laws": {result.law: result.as_json() for result in ordered},
    }
    run.write_text(EVALUATION, json.dumps(data, indent=2) + "\n")
    if keep is not None:
        shutil.rmtree(keep, ignore_errors=True)  # evaluation.json holds them now
    return ordered


def final_laws(
    laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation]
) -> list[ControlLaw]:
    """The candidates as evaluated: a law refined in its evaluation replaced by the refinement."""
    return [
        evaluation[law.id].refined
        if law.id in evaluation and evaluation[law.id].refined is not None
        else law
        for law in laws
    ]


def accepted_laws(run: RunDir) -> list[ControlLaw]:
    """The run's accepted laws, as evaluated (refinements applied)."""
    evaluation = read_evaluation(run)
    return [law for law in final_laws(read_laws(run), evaluation) if evaluation[law.id].accepted]


def read_evaluation(run: RunDir) -> dict[str, LawEvaluation]:
    """The figures of ``evaluation.json`` by law id; damaged or another schema: an error."""
    data = run.read_json(EVALUATION, "evaluation", EVALUATION_SCHEMA)
    try:
        return {law: _from_json(law, figures) for law, figures in data["laws"].items()}
    except (KeyError, TypeError, AttributeError, ValueError) as err:
        raise DamagedRunFile(
            f"{run.file(EVALUATION)}: an evaluation is malformed ({err!r})"
        ) from err


def _from_json(law: str, figures: Mapping[str, Any]) -> LawEvaluation:
    """A law's figures as :meth:`LawEvaluation.as_json` wrote them."""
    refined = figures.get("refined")
    data = {**figures, "refined": None if refined is None else ControlLaw.from_json(refined)}
    return LawEvaluation(law=law, **data)


def _stamp(run: RunDir) -> str:
    """What a kept evaluation was made from: the run's config and candidate laws."""
    digest = hashlib.sha256(run.file(RunDir.CONFIG).read_bytes())
    digest.update(run.file(LAWS_FILE).read_bytes())
    return digest.hexdigest()


def _read_kept(keep: Path, index: int, stamp: str, law: str) -> LawEvaluation | None:
    """A kept evaluation of law ``index``, if there is one made from this run's files."""
    path = keep / f"law-{index}.json"
    try:
        data = json.loads(path.read_text())
        if data.get("schema") != KEPT_SCHEMA or data.get("stamp") != stamp:
            return None
        return _from_json(law, data["figures"])
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None  # absent, half-written by a crash, or another run's: evaluate it again
