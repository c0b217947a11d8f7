"""The experiment's pipeline: the stages in order, each skipped when it is up to date.

``explore`` (babble and ground: ``config.toml``, ``trace.npz``,
``perception.npz``), ``learn`` (``step.json``, ``laws.json``), ``evaluate``
(``evaluation.json``), ``graph`` (``dependency.*``), ``export`` (the PDDL
files), ``push demos`` (``demo-<object>.json`` and ``.gif``) and ``report``
(``report.md``, ``report.html``, the plots). After exploration each stage is
a declaration (:class:`Stage`: its name, the run files it reads and writes,
its work; :data:`DECLARED`), so a new stage is a function and one line.
:func:`run_pipeline` runs them in that order into one run folder, as
``playpen run`` does; a stage is skipped when its outputs are newer than its
inputs (and the run's config is this one), and one process pool, whose
workers import every stage's modules as they start, serves every stage.
Each stage is also a function of its own here, which ``playpen <stage>``,
the tests and the benchmarks call, so the stages are wired together in this
one place (the pushes, ``playpen push`` and the demos, in
:mod:`playpen.pushes`).

What the pipeline has to say goes through a :class:`~playpen.display.Display`:
the command line's prints lines and draws progress bars, ``QUIET`` says
nothing.
"""

from __future__ import annotations

import shutil
import time
from collections.abc import Callable, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, replace
from pathlib import Path

from agent.push import Goal
from learner.laws import ControlLaw
from planner.dependency import atom_text
from playpen.config import Config, config_diff
from playpen.display import QUIET, Display
from playpen.errors import BadInput
from playpen.pool import STAGE_MODULES, worker_pool
from playpen.pushes import push_demos
from playpen.records import learned_config, read_evaluation, read_laws
from playpen.report.write import write_graph, write_report
from playpen.run_laws import final_laws, no_pose_reason
from playpen.rundir import RunDir
from playpen.stages.evaluate import evaluate_run
from playpen.stages.explore import run_exploration
from playpen.stages.export import DEFAULT_GOAL, export_run, untranslated_laws
from playpen.stages.ground import ground_exploration, grounding_arrays
from playpen.stages.learn import Learned, learn_run
from playpen.timings import record_timings
from playpen.verdicts import LawEvaluation, evaluation_line

__all__ = [
    "DECLARED",
    "STAGES",
    "Call",
    "Stage",
    "evaluate",
    "evaluated",
    "explore",
    "export",
    "graph",
    "learn",
    "report",
    "run_pipeline",
]


def explore(
    out: Path,
    config: Config,
    workers: int = 1,
    force: bool = False,
    pool: Executor | None = None,
    display: Display = QUIET,
) -> dict[str, float]:
    """Explore and ground into ``out`` unless it is up to date; the seconds each took.

    A folder holding a run of another config is refused (BadInput) unless
    ``force``; an interrupted exploration resumes from its kept episodes.
    """
    run = RunDir(out)
    run.prepare()
    if run.has(RunDir.CONFIG):
        written, missing = run.read_config_as_written()
        changed = [*missing, *config_diff(written, config)]  # a key it lacks differs too
        if changed and not force:
            raise BadInput(
                f"--out {out}: holds a run with another config ({', '.join(changed[:3])} "
                "differ); use a new folder, or --force to redo it with this config"
            )
        done = run.has(RunDir.TRACE) and run.has(RunDir.PERCEPTION)
        if not changed and done and not force:
            run.read_trace()
            display.say(f"{run.file(RunDir.TRACE)} is up to date (use --force to redo it)")
            return {}
        if changed or force:
            shutil.rmtree(run.file(RunDir.EPISODES), ignore_errors=True)  # another experiment's
    run.write_config(config)
    seconds = config.explore.episodes * config.explore.minutes * 60
    start = time.perf_counter()
    with display.bar("explore", seconds, "sim s") as advance:
        trace = run_exploration(
            config,
            workers=workers,
            progress=lambda frames: advance(frames / config.rate_hz),
            keep=run.file(RunDir.EPISODES),
            pool=pool,
        )
    explored = time.perf_counter()
    display.say(f"explored {seconds:.0f} simulated s in {explored - start:.1f} s; grounding")
    with display.working("ground"):
        grounded = ground_exploration(config, trace, workers=workers, pool=pool)
    trace.update(grounding_arrays(grounded))
    path = run.write_trace(trace)
    run.write_perception(grounded.grid, grounded.models)
    shutil.rmtree(run.file(RunDir.EPISODES), ignore_errors=True)  # the trace holds them now
    done_at = time.perf_counter()
    display.say(
        f"wrote {path}: {len(trace['t'])} frames, {seconds:.0f} simulated s, grounded in "
        f"{done_at - explored:.1f} s"
    )
    return {"explore": explored - start, "ground": done_at - explored}


def _needs(run: RunDir, names: Sequence[tuple[str, str]]) -> None:
    for name, stage in names:
        if not run.has(name):
            raise BadInput(f"{run.path}: expected {name}; run `playpen {stage}` first")


def learn(run: RunDir, display: Display = QUIET) -> Learned:
    """Choose the learner's step into ``step.json``; mine the run's candidate laws into
    ``laws.json``."""
    _needs(run, [(RunDir.CONFIG, "explore --out"), (RunDir.TRACE, "explore --out")])
    learned = learn_run(run)
    for name in learned.absent:
        display.warn(f"{name}: never perceived in this run; no laws for it")
    display.say(f"learner step {learned.step.seconds:g} s: {learned.step.reason}")
    display.say(f"object readings: {learned.averaging.reason}")
    for law in learned.laws:
        display.say(_law_line(law))
    display.say(f"wrote {run.file(RunDir.LAWS)}: {len(learned.laws)} candidate laws")
    return learned


def _law_line(law: ControlLaw) -> str:
    context = " and ".join(atom_text(a) for a in law.context)
    result = " and ".join(atom_text(a) for a in law.result)
    return (
        f"{law.id}: when {context or 'anywhere'}, by {result or 'any command'} "
        f"(train F {law.train.f_measure:.2f})"
    )


def evaluate(
    run: RunDir, workers: int = 1, pool: Executor | None = None, display: Display = QUIET
) -> list[LawEvaluation]:
    """Evaluate every candidate law into ``evaluation.json`` (resuming kept figures)."""
    _needs(run, [(RunDir.CONFIG, "explore --out")])
    count = len(read_laws(run)) if run.has(RunDir.LAWS) else 0
    with display.bar("evaluate", count, "laws") as advance:
        results = evaluate_run(
            run, workers, progress=advance, keep=run.file(RunDir.EVALUATIONS), pool=pool
        )
    for result in results:
        display.say(evaluation_line(result))
    accepted = sum(r.accepted for r in results)
    display.say(f"wrote {run.file(RunDir.EVALUATION)}: {accepted} of {len(results)} laws accepted")
    return results


def evaluated(run: RunDir) -> tuple[Config, list[ControlLaw], dict[str, LawEvaluation]]:
    """An evaluated run's config (its learner step fixed at the recorded one:
    :func:`playpen.records.learned_config`), its laws as evaluated and their figures
    (BadInput naming the stage to run when a file is missing)."""
    where = run.path
    _needs(
        run,
        [
            (RunDir.CONFIG, "explore --out"),
            (RunDir.TRACE, "explore --out"),
            (RunDir.LAWS, f"learn {where}"),
            (RunDir.STEP, f"learn {where}"),
            (RunDir.EVALUATION, f"evaluate {where}"),
        ],
    )
    evaluation = read_evaluation(run)
    return learned_config(run), final_laws(read_laws(run), evaluation), evaluation


def graph(run: RunDir, display: Display = QUIET) -> list[Path]:
    """Draw the accepted laws' dependency graph (``dependency.dot``, ``.svg``, ``.png``)."""
    _, laws, evaluation = evaluated(run)
    paths = write_graph(run, laws, evaluation)
    for path in paths:
        display.say(f"wrote {path}")
    return paths


def export(
    run: RunDir,
    goal: Goal = DEFAULT_GOAL,
    out: Path | None = None,
    examples: bool = False,
    display: Display = QUIET,
) -> list[Path]:
    """Write the accepted laws as PDDL (the pose domain only when the push law was accepted)."""
    evaluated(run)
    paths = export_run(run, goal, out, examples)
    for path in paths:
        display.say(f"wrote {path}")
    reason = no_pose_reason(run)
    if reason:
        display.warn(f"no pose domain: {reason}")
    else:
        for item in untranslated_laws(run):
            display.say(f"no pose action for law {item.law}: {item.reason}")
    return paths


def report(run: RunDir, display: Display = QUIET) -> tuple[Path, Path]:
    """Write ``report.md`` and ``report.html`` (and the graph and plots they show)."""
    config, laws, evaluation = evaluated(run)
    paths = write_report(run, config, laws, evaluation)
    for path in paths:
        display.say(f"wrote {path}")
    return paths


def stale(run: RunDir, outputs: Sequence[str], inputs: Sequence[str]) -> bool:
    """Whether a stage must run: an output is missing or older than an input (an
    input that is not there, such as the demos of a run that has none, is none)."""
    if not all(run.has(name) for name in outputs):
        return True
    there = [name for name in inputs if run.has(name)]
    if not there:
        return False
    newest = max(run.file(name).stat().st_mtime for name in there)
    return min(run.file(name).stat().st_mtime for name in outputs) < newest


@dataclass(frozen=True)
class Call:
    """What a stage's work is handed: the run folder, its config, the workers and the
    pool (None for one worker, or once the pool is closed), whether to redo it all,
    and the display."""

    run: RunDir
    config: Config
    workers: int
    force: bool
    pool: Executor | None
    display: Display


@dataclass(frozen=True)
class Stage:
    """A stage of the pipeline after exploration, declared: its ``name``, the run files
    it reads (``inputs``) and writes (``outputs``), each a function of the run's
    config (the demos are one per object), and its ``work``. ``bar``: it draws its
    own progress bar; ``needs_push``: a run without the laws a pose domain needs skips
    it with a note; ``pooled``: it runs while the pool is open. A stage is skipped when
    its outputs are newer than its inputs. A new stage is a function of a
    :class:`Call` and one line in :data:`DECLARED`."""

    name: str
    inputs: Callable[[Config], Sequence[str]]
    outputs: Callable[[Config], Sequence[str]]
    work: Callable[[Call], object]
    bar: bool = False
    needs_push: bool = False
    pooled: bool = True


def _demos(config: Config) -> list[str]:
    return [RunDir.demo(name) for name in config.objects.names]


def _evaluate(call: Call) -> None:
    if call.force:
        shutil.rmtree(call.run.file(RunDir.EVALUATIONS), ignore_errors=True)  # redo, not resume
    evaluate(call.run, call.workers, call.pool, call.display)


def _push_demos(call: Call) -> None:
    # a demo finished before an interruption is kept (it depends only on the run)
    run = call.run
    todo = [
        name
        for name in call.config.objects.names
        if call.force
        or stale(run, [RunDir.demo(name), RunDir.demo(name, ".gif")], [RunDir.EVALUATION])
    ]
    push_demos(run, call.workers, todo, call.pool, call.display)


_EXPLORED = (RunDir.CONFIG, RunDir.TRACE, RunDir.PERCEPTION)
_EVALUATED = (RunDir.EVALUATION,)

DECLARED: tuple[Stage, ...] = (
    Stage(
        "learn",
        lambda _: _EXPLORED,
        lambda _: (RunDir.LAWS, RunDir.STEP),
        lambda call: learn(call.run, call.display),
    ),
    Stage(
        "evaluate", lambda _: (RunDir.LAWS, RunDir.STEP), lambda _: _EVALUATED, _evaluate, bar=True
    ),
    Stage("graph", lambda _: _EVALUATED, lambda _: RunDir.GRAPH, lambda c: graph(c.run, c.display)),
    Stage(
        "export",
        lambda _: _EVALUATED,
        lambda _: RunDir.LAW_EXPORTS,
        lambda call: export(call.run, display=call.display),
        needs_push=True,
    ),
    Stage("push demos", lambda _: _EVALUATED, _demos, _push_demos, needs_push=True),
    Stage(
        "report",
        lambda config: (RunDir.EVALUATION, *_demos(config)),
        lambda _: (RunDir.REPORT, RunDir.REPORT_HTML, *RunDir.FIGURES),
        lambda call: report(call.run, call.display),
        pooled=False,
    ),
)
"""The stages after exploration, in the order they run."""

STAGES = ("explore", *(stage.name for stage in DECLARED))
"""Every stage's name, in order: exploration (:func:`explore`, which judges itself
whether its trace is up to date for the config), then :data:`DECLARED`'s."""


def run_pipeline(
    out: Path,
    config: Config,
    workers: int = 1,
    force: bool = False,
    display: Display = QUIET,
    stages: Sequence[str] = STAGES,
) -> dict[str, float]:
    """Run ``stages`` (default all, always in :data:`STAGES` order) into ``out``; the
    seconds each stage that ran took (recorded in ``timings.json``).

    A stage is skipped when its outputs are newer than its inputs; ``force``
    redoes every one. The push demos are skipped, with a note, when the run
    lacks a law the pose domain needs (:func:`playpen.run_laws.no_pose_reason`);
    export then writes the law domain alone and says why.
    """
    unknown = [name for name in stages if name not in STAGES]
    if unknown:
        raise BadInput(f"stages: expected some of {', '.join(STAGES)}, got {unknown[0]!r}")
    times: dict[str, float] = {}
    run = RunDir(out)

    def perform(stage: Stage, call: Call) -> None:
        if stage.name not in stages:
            return
        outputs, inputs = stage.outputs(call.config), stage.inputs(call.config)
        if not force and not stale(run, outputs, inputs):
            display.say(f"{stage.name}: up to date")
            return
        began = time.perf_counter()
        try:
            if stage.bar:  # the stage draws its own progress bar
                stage.work(call)
            else:
                with display.working(stage.name):
                    stage.work(call)
        except BadInput as err:
            if not stage.needs_push or no_pose_reason(run) is None:
                raise
            # a run without the laws a pose domain needs has nothing to push with
            display.warn(f"{stage.name}: skipped: {err}")
            return
        times[stage.name] = time.perf_counter() - began

    # one pool for every stage: its workers import what the stages need once
    with worker_pool(workers, warm=STAGE_MODULES) as pool:
        if "explore" in stages:
            times.update(explore(out, config, workers, force, pool, display))
        _needs(run, [(RunDir.CONFIG, f"explore --out {out}")])
        call = Call(run, run.read_config(), workers, force, pool, display)
        for stage in DECLARED:
            if stage.pooled:
                perform(stage, call)
        if times:
            record_timings(run, times)
    later = [stage for stage in DECLARED if not stage.pooled]
    for stage in later:
        perform(stage, replace(call, pool=None))
    unpooled = {stage.name: times[stage.name] for stage in later if stage.name in times}
    if unpooled:
        record_timings(run, unpooled)
    return times
