"""Evaluating candidate laws by running them (paper, "Evaluation").

Each candidate law gets an evaluation episode, set up as exploration is:
the experimenter tends the playpen (the objects take turns of
``evaluate.turn_seconds``), and outside it the robot homes. Inside, where it
would babble, it runs the law through the back-chaining
:class:`~planner.executive.Executive` over all the candidates, choosing a
command every learner step (``learn.step_seconds``) and holding it for that
step. It perceives online: every scan is grounded against the background
grid and shape library learned while exploring (``perception.npz``).

How long an episode runs is the protocol's (``evaluate.protocol``). The
default, ``sequential``, runs it until the evidence decides
(:func:`learner.evidence.judge`: at least ``evaluate.min_runs`` runs and the
95 % interval of F clear of ``evaluate.min_f_measure``), or to
``evaluate.max_minutes``; so a law that always works is settled in a couple
of minutes and a doubtful one gets the time it needs. ``paper`` is one
episode of ``evaluate.minutes``, judged by its point estimates.

Laws are evaluated in rounds, those that call no other law first
(:func:`evaluation_order`): a law may back-chain only through laws already
accepted, never through a candidate that failed or is not yet judged.
Without that, the approach law (whose context says ``min-distance >= 0.29``:
from nearer, one step cannot close a full eps) handed the push law's robot
to the weak ``min-distance up`` candidate, which turned it away from every
object it was about to touch.

The figures (:mod:`playpen.judgement`): at each decision whose step has an
example (the learner's rules: no hand move, no episode end, one command), the
law *ran* when its own context held, its command was sent and its property
was perceived at the step's start; the change *happened* when the law's
label (up, down or direction, with the law's own eps and eps') holds over the
step; a run whose property stopped being perceived during the step is *lost*,
a miss. precision = P(happened | ran), recall = P(ran | happened), F-measure =
sqrt(precision * recall), applicability = P(context held) over the
decisions, each with a 95 % interval.

A law that is discarded is refined (:func:`refine`, ``evaluate.refine_rounds``
times at most; never under the paper's protocol): learned again from the
exploration plus its own evaluation episodes; when that gives a new law
(:func:`is_new_law`), the new law is run in a fresh episode, which decides;
its result keeps the law itself under ``refined`` and the first evaluation
under ``first``. Later rounds chain through the refined versions of
accepted laws (:func:`final_laws`).

Law ``i`` (in ``laws.json`` order) draws from
``SeedSequence(seed, spawn_key=(2, i))`` (its ``r``-th refinement from
``(2, i, r)``). Each episode is a pure function of the run, ``i`` and the
verdicts on the laws it may call, so the episodes run in a process pool: a
law starts as soon as the laws of earlier rounds it may come to call are
evaluated (not when the whole round is), those that others wait for first.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import shutil
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, Executor, wait
from pathlib import Path

import networkx as nx
import numpy as np

from grounding.features import FEATURES
from grounding.grounder import Grounder
from grounding.occupancy import OccupancyGrid
from grounding.shapes import ShapeModel
from learner.deltas import examples, join_examples, select
from learner.evidence import Counts, Judgement, Verdict, judge
from learner.laws import ControlLaw
from learner.mine import change_thresholds, relearn_law
from planner.dependency import dependency_graph, layers
from planner.executive import Executive
from playpen.config import Config
from playpen.errors import BadInput, DamagedRunFile
from playpen.judgement import (
    EVALUATION_SCHEMA,
    LawEvaluation,
    count,
    from_json,
)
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
    "is_new_law",
    "read_evaluation",
    "refine",
]

EVALUATION = "evaluation.json"
EVALUATION_STREAM = 2
_POSE_FEATURES = frozenset({"object-position", "object-heading"})
"""The features read off the fitted shape model (the others need only the image)."""
KEPT_SCHEMA = 2
"""The schema of the figures ``evaluate_run`` keeps while it works (``keep``)."""
MOTORS = ("drive", "turn")

Progress = Callable[[int], None]
"""Called with a number of laws just evaluated."""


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
) -> tuple[dict[str, np.ndarray], LawEvaluation]:
    """Run law ``laws[index]`` for one evaluation episode: its per-frame arrays and figures.

    The executive back-chains over the laws ``available`` (indices into
    ``laws``, default all; the target is always among them). Under the
    sequential protocol the episode ends as soon as the evidence decides
    (:func:`learner.evidence.judge`, looked at every ``_CHECK_EVERY``
    decisions once every object has had a turn), else at the cap.

    Besides the features (by name), ``motor``, ``hand_moved``, ``episode``,
    ``robot_pose`` and ``truth_object_pose`` (the simulator's, for records
    only): ``decided`` (a command was chosen at this frame) and ``ran`` (the
    law's own context held, so its command was chosen: the executive runs
    the target whenever it can), meaningful where ``decided``.
    """
    spec = config.evaluate
    target = laws[index]
    n = round(spec.episode_minutes * 60.0 * config.rate_hz)
    decide_every, _ = config.learn.frames(config.rate_hz)
    noise_rng, hand_rng, choice_rng, grounding_rng = _episode_rngs(config.seed, index, attempt)
    chosen = set(range(len(laws)) if available is None else available) | {index}
    usable = [law for i, law in enumerate(laws) if i in chosen]
    executive = Executive(usable, config.explore.motor_commands, MOTORS, choice_rng)
    if not _reads_object_pose(usable):
        models = []  # nothing in play reads the object's pose: do not fit shape models
    names = config.experimenter.objects
    # the objects take turns; the paper's single episode gives each an equal share
    turn = round(spec.turn_seconds * config.rate_hz) if spec.sequential else n // len(names)
    turn = max(turn, 1)
    earliest = turn * len(names)  # no verdict before every object has had its turn
    # a robot that left the playpen homes until one learner step of driving inside it
    drive = max(max(c.drive for c in config.explore.commands), 0.0)
    reentry = min(drive * decide_every / config.rate_hz, config.world.playpen_radius / 2)
    arrays = _EpisodeArrays(n)
    judgement = None
    stop = n
    with World(config.world, config.robot, config.laser, config.objects, noise_rng) as world:
        steps = world.steps_per_frame(config.rate_hz)
        grounder = Grounder(
            grid, world.angles, config.laser.max_range, config.grounding, models, grounding_rng
        )
        hand = Experimenter(world, config.experimenter, hand_rng)
        hand.set_robot_down()
        # the policy only homes here (inside, the executive chooses): it draws nothing
        policy = ExplorationPolicy(
            config.explore.commands,
            config.hold_frames,
            config.world.playpen_radius,
            config.rate_hz,
            choice_rng,
            reentry,
        )
        moved = True
        held: Command | None = None
        left = 0
        last = None
        made = looked = 0  # decisions so far, and when the evidence was last looked at
        for k in range(n):
            if k % turn == 0 and (k == 0 or len(names) > 1):
                hand.start(names[(k // turn) % len(names)])
                moved, held = True, None
            if spec.sequential and k >= earliest and made >= looked + _CHECK_EVERY and held is None:
                looked = made
                counts, judgement = _judge(config, target, arrays.upto(k), at_cap=False)
                if judgement is not None:
                    stop = k
                    break
            pose = world.robot_pose()
            arrays.robot_pose[k] = pose
            oid = hand.object_id
            if oid >= 0:
                arrays.truth[k] = world.object_pose(world.object_names[oid])
            scan = world.scan(pose)
            frame = grounder.step(scan, np.asarray(arrays.robot_pose[k]), k / config.rate_hz)
            for name, value in frame.features.items():
                arrays.features[name][k] = value
            arrays.hand_moved[k] = moved
            if not policy.returning(pose):
                if held is None or left == 0:
                    decision = executive.decide(target.id, frame.features)
                    held = Command(*decision.command)
                    left = decide_every
                    arrays.decided[k] = True
                    arrays.ran[k] = decision.law == target.id
                    made += 1
                left -= 1
                command = held
                if left == 0:
                    held = None
            else:
                held = None
                command = policy.homing(pose)
            arrays.motor[k] = command
            if command != last:
                world.command(command)
                last = command
            world.step(steps)
            moved = hand.tend()
    episode = arrays.upto(stop)
    if judgement is None:
        counts, judgement = _judge(config, target, episode, at_cap=True)
    return episode, LawEvaluation.of(target.id, counts, judgement, stop, spec.protocol)


_CHECK_EVERY = 5
"""Decisions between two looks at the evidence (3.5 simulated seconds at the default step)."""


def _judge(
    config: Config, law: ControlLaw, episode: dict[str, np.ndarray], at_cap: bool
) -> tuple[Counts, Judgement | None]:
    """The law's counts over ``episode`` and what they decide (None: go on)."""
    spec = config.evaluate
    min_runs = spec.min_runs if spec.sequential else 0
    counts = count(config, law, episode)
    return counts, judge(counts, spec.min_f_measure, spec.min_applicability, min_runs, at_cap)


class _EpisodeArrays:
    """The per-frame arrays of an evaluation episode of at most ``n`` frames."""

    def __init__(self, n: int) -> None:
        self.features = {name: np.full((n, dim), np.nan) for name, dim in FEATURES.items()}
        self.motor = np.zeros((n, 2))
        self.robot_pose = np.zeros((n, 3))
        self.truth = np.full((n, 3), np.nan)
        self.hand_moved = np.zeros(n, dtype=bool)
        self.decided = np.zeros(n, dtype=bool)
        self.ran = np.zeros(n, dtype=bool)

    def upto(self, k: int) -> dict[str, np.ndarray]:
        """Frames ``0 .. k - 1``, by name (views, not copies)."""
        return {
            **{name: values[:k] for name, values in self.features.items()},
            "motor": self.motor[:k],
            "robot_pose": self.robot_pose[:k],
            "truth_object_pose": self.truth[:k],
            "hand_moved": self.hand_moved[:k],
            "episode": np.zeros(k, dtype=np.int32),
            "decided": self.decided[:k],
            "ran": self.ran[:k],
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
        read = {law.property, law.reference} | {atom.variable for atom in law.context}
        if read & _POSE_FEATURES:
            return True
    return False


def refine(
    config: Config,
    exploration: dict[str, np.ndarray],
    episodes: Sequence[dict[str, np.ndarray]],
    law: ControlLaw,
) -> ControlLaw | None:
    """``law`` learned again from the exploration and ``episodes`` (its own evaluation
    episodes), for the same change measured the same way (its eps and eps':
    :func:`learner.mine.relearn_law`), or None when that yields no law or no new law
    (:func:`is_new_law`: the same atoms, each threshold moved by at most its
    feature's eps, the same command).

    The exploration's steps start every frame, so ``step / stride`` of its
    examples make one step; an episode's examples are its decisions, each a
    whole step, and each is weighed as ``step / stride`` examples: without
    that, a hundred runs of the law would count as fourteen exploration steps.
    """
    step, stride = config.learn.frames(config.rate_hz)
    trace = learner_trace(config, exploration, perceived_features(exploration))
    parts = [(examples(trace, step, stride), 1)]
    for episode in episodes:
        seen = perceived_features(episode)
        if law.property not in seen:
            continue
        ex = examples(learner_trace(config, episode, seen), step, stride=1)
        parts.append((select(ex, episode["decided"][ex.start]), step // stride))
    found = relearn_law(join_examples(parts), law, step / stride, config.learn)
    if found is None:
        return None
    scale = {name: t.value for name, t in change_thresholds(trace, config.learn).items()}
    return found if is_new_law(law, found, scale) else None


def is_new_law(old: ControlLaw, new: ControlLaw, epsilon: Mapping[str, float]) -> bool:
    """Whether ``new`` is another law than ``old``, not the same one measured again.

    It is when it adds or drops an atom (a variable or a side), moves a
    context threshold by more than that feature's ``epsilon`` (its threshold
    of significant change: a smaller move is within what one step of the
    robot can change anyway), or sends another command.
    """
    if old.command != new.command:
        return True
    for mine, theirs in ((old.context, new.context), (old.result, new.result)):
        if sorted((a.variable, a.op) for a in mine) != sorted((a.variable, a.op) for a in theirs):
            return True
    for atom in old.context:
        match = next(a for a in new.context if (a.variable, a.op) == (atom.variable, atom.op))
        if abs(match.threshold - atom.threshold) > epsilon.get(atom.variable, 0.0):
            return True
    return False


def _evaluate_one(args: tuple[str, int, tuple[int, ...], dict[int, dict]]) -> LawEvaluation:
    path, index, available, replaced = args
    run = RunDir(path)
    config = run.read_config()
    laws = read_laws(run)
    for i, data in replaced.items():
        laws[i] = ControlLaw.from_json(data)
    grid, models = run.read_perception()
    episode, result = evaluation_episode(config, laws, index, grid, models, available)
    first = result
    episodes = [episode]
    exploration: dict[str, np.ndarray] | None = None
    for attempt in range(1, config.evaluate.rounds + 1):
        if result.verdict is not Verdict.DISCARDED or result.counts.runs == 0:
            break
        if exploration is None:
            exploration = run.read_trace()
        better = refine(config, exploration, episodes, laws[index])
        if better is None:
            break
        laws[index] = better
        episode, again = evaluation_episode(config, laws, index, grid, models, available, attempt)
        episodes.append(episode)
        result = dataclasses.replace(again, refined=better, first=first)
    return result


def evaluation_order(laws: Sequence[ControlLaw]) -> list[list[int]]:
    """Rounds of law indices: the layers of the dependency graph of all candidates
    (laws that call no other first; laws on a cycle share a layer).

    A law may call only laws already accepted, from earlier rounds: a law that
    failed its own evaluation is discarded and no other law may lean on it,
    and neither may one not yet judged, not even a law on a cycle with it.
    Measured: when the approach law (``min-distance >= 0.26`` in its context)
    could call its cycle mate ``min-distance up`` (whose context, counting
    lost steps as failures, holds ``min-distance <= 0.35``), it spent its
    episode chasing that weak law's context and its applicability fell from
    0.18 to 0.05 (seed 103); the turning laws, which meet each other's bounds,
    do as well with a random command there.
    """
    graph = dependency_graph(laws)
    layer_of = layers(graph)
    rounds: dict[int, list[int]] = {}
    for i, law in enumerate(laws):
        rounds.setdefault(layer_of[law.id], []).append(i)
    return [rounds[layer] for layer in sorted(rounds)]


def _reach(
    laws: Sequence[ControlLaw],
    index: int,
    round_of: Mapping[int, int],
    found: Mapping[int, LawEvaluation],
) -> set[int]:
    """The laws of earlier rounds that law ``index`` may come to call: those it
    reaches in the dependency graph through laws not discarded, each taken as
    refined when it was. Laws not yet evaluated are followed as they are."""
    own = round_of[index]
    members = []
    for j, law in enumerate(laws):
        result = found.get(j)
        if j == index:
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
    accepted, as refined. Laws that others wait for go first.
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
    round_of = {i: r for r, round_ in enumerate(rounds) for i in round_}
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
        reach = _reach(laws, i, round_of, found)
        if any(j not in found for j in reach):
            return None  # a law it may call is not evaluated yet
        accepted = {j for j in reach if found[j].accepted}
        replaced = {j: found[j].refined.as_json() for j in accepted if found[j].refined}
        return (str(run.path), i, tuple(sorted(accepted)), replaced)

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
        return {law: from_json(law, figures) for law, figures in data["laws"].items()}
    except (KeyError, TypeError, AttributeError, ValueError) as err:
        raise DamagedRunFile(
            f"{run.file(EVALUATION)}: an evaluation is malformed ({err!r})"
        ) from err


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
        return from_json(law, data["figures"])
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None  # absent, half-written by a crash, or another run's: evaluate it again
