"""Evaluating candidate laws by running them (paper, "Evaluation").

Each candidate law gets an evaluation episode (:mod:`playpen.stages.episode`,
over the robot's loop :func:`agent.evaluation.evaluation_episode`), set up as
exploration is: the experimenter tends the playpen (the objects take turns of
``evaluate.turn_seconds``), and outside it the robot homes. Inside, where it
would babble, it runs the law through the back-chaining executive over all
the candidates, choosing a command every learner step (the step the laws
were learned at, as ``step.json`` recorded it: :func:`playpen.records.learned_config`)
and holding it for that step. It perceives online: every scan is grounded
against the background grid and shape library learned while exploring
(``perception.npz``). How long an episode runs is the protocol's
(``evaluate.protocol``): under ``sequential`` until the evidence decides, or
``evaluate.max_minutes``; under ``paper`` one episode of ``evaluate.minutes``.

Laws are evaluated in rounds, those that call no other law first
(:func:`evaluation_order`): a law may back-chain only through laws already
accepted, never through a candidate that failed or is not yet judged.
Without that, the approach law (whose context says ``min-distance >= 0.29``:
from nearer, one step cannot close a full eps) handed the push law's robot
to the weak ``min-distance up`` candidate, which turned it away from every
object it was about to touch.

The figures (:mod:`playpen.stages.judgement`): at each decision whose step
has an example (the learner's rules: no hand move, no episode end, one
command), the law *ran* when its own context held, its command was sent and
its property was perceived at the step's start; the change *happened* when
the law's label (up, down or direction, with the law's own eps and eps')
holds over the step; a run whose property stopped being perceived during the
step is *lost*, a miss. precision = P(happened | ran), recall = P(ran |
happened), F-measure = sqrt(precision * recall), applicability = P(context
held) over the decisions, each with the interval of ``evaluate.rule``
(confidence sequences by default, :mod:`learner.intervals`).

A law that is discarded is refined (:func:`playpen.stages.episode.refine`,
``evaluate.refine_rounds`` times at most; never under the paper's protocol):
learned again from the exploration plus its own evaluation episodes; when
that gives a new law, the new law is run in a fresh episode, which decides;
its result keeps the law itself under ``refined`` and the first evaluation
under ``first``. Later laws chain through the refined versions of accepted
laws.

Each episode is a pure function of the run, the law's index and the verdicts
on the laws it may call, so the episodes run in a process pool: a law starts
as soon as the laws of earlier rounds it may come to call are evaluated (not
when the whole round is), those that others wait for first.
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

from learner.evidence import Verdict
from learner.laws import ControlLaw
from planner.dependency import dependency_graph, layers
from playpen.errors import BadInput
from playpen.pool import worker_pool
from playpen.records import learned_config, read_laws, read_step, write_evaluation
from playpen.rundir import RunDir
from playpen.stages.episode import law_episode, refine
from playpen.stages.judgement import explored_effect
from playpen.verdicts import LawEvaluation, from_json

__all__ = ["evaluate_run", "evaluation_order"]

EFFECT_MIN_STEPS = 10
"""The fewest steps in which a law's change happened in its evaluation for its effect to be
measured there; with fewer, it is measured over the exploration's steps in its context
and result (:func:`playpen.stages.judgement.explored_effect`) where those are more."""
KEPT_SCHEMA = 3
"""The schema of the figures ``evaluate_run`` keeps while it works (``keep``)."""

Progress = Callable[[int], None]
"""Called with a number of laws just evaluated."""


def _evaluate_one(args: tuple[str, int, tuple[int, ...], dict[int, dict]]) -> LawEvaluation:
    path, index, available, replaced = args
    run = RunDir(path)
    config = learned_config(run)
    laws = read_laws(run)
    for i, data in replaced.items():
        laws[i] = ControlLaw.from_json(data)
    grid, models = run.read_perception()
    episode, result = law_episode(config, laws, index, grid, models, available)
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
        episode, again = law_episode(config, laws, index, grid, models, available, attempt)
        episodes.append(episode)
        result = dataclasses.replace(again, refined=better, first=first)
    effect = result.effect
    if effect is None or effect.steps < EFFECT_MIN_STEPS:
        if exploration is None:
            exploration = run.read_trace()
        explored = explored_effect(config, laws[index], exploration)
        if effect is None or explored.steps > effect.steps:
            result = dataclasses.replace(result, effect=explored)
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
    for name in (RunDir.CONFIG, RunDir.TRACE, RunDir.LAWS):
        if not run.has(name):
            raise BadInput(
                f"{run.path}: expected {name}; run `playpen explore` and `playpen learn` first"
            )
    laws = read_laws(run)
    read_step(run)  # fail here, once, on a missing or damaged file
    run.read_perception()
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
    write_evaluation(run, ordered)
    if keep is not None:
        shutil.rmtree(keep, ignore_errors=True)  # evaluation.json holds them now
    return ordered


def _stamp(run: RunDir) -> str:
    """What a kept evaluation was made from: the run's config, step and candidate laws."""
    digest = hashlib.sha256(run.file(RunDir.CONFIG).read_bytes())
    digest.update(run.file(RunDir.STEP).read_bytes())
    digest.update(run.file(RunDir.LAWS).read_bytes())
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
