"""The ``playpen`` command line.

Every failure a user can cause ends in one line on stderr and the exit code
of its :class:`~playpen.errors.PlaypenError` (see ``playpen.errors``);
``--debug`` shows the traceback instead.
"""

from __future__ import annotations

import os
import shutil
import sys
import time
from collections.abc import Sequence
from concurrent.futures import Executor
from pathlib import Path
from typing import Annotated

import typer

from planner.dependency import atom_text
from playpen.config import Config, apply_overrides, config_diff, load_config, replace, to_toml
from playpen.demos import run_demos
from playpen.errors import BadInput, PlaypenError
from playpen.evaluate import EVALUATION, evaluate_run, final_laws, read_evaluation
from playpen.explore import run_exploration
from playpen.export import DEFAULT_GOAL, LAW_EXPORTS, export_run, no_pose_reason
from playpen.judgement import evaluation_line
from playpen.learn import LAWS, learn_run, read_laws
from playpen.perceive import ground_exploration, grounding_arrays
from playpen.pool import worker_pool
from playpen.progress import progress_bar, working
from playpen.push import parse_point, push_run, read_push
from playpen.report import FIGURES, GRAPH_FILES, REPORT, REPORT_HTML, write_graph, write_report
from playpen.rundir import RunDir
from playpen.timings import record_timings

__all__ = ["app", "main"]

EPISODES = "episodes"
"""Where ``playpen explore`` keeps each finished episode until the trace is written."""
EVALUATIONS = "evaluations"
"""Where ``playpen evaluate`` keeps each law's figures until ``evaluation.json`` is written."""

app = typer.Typer(
    name="playpen",
    help="A robot that learns its own actions in a playpen, then plans with them.",
    add_completion=False,
    pretty_exceptions_enable=False,
    no_args_is_help=True,
)

ConfigOption = Annotated[
    Path | None, typer.Option("--config", help="TOML file overriding the defaults.")
]
SetOption = Annotated[
    list[str] | None,
    typer.Option("--set", help="Override one key, e.g. --set explore.episodes=2 (repeatable)."),
]
SeedOption = Annotated[int | None, typer.Option("--seed", help="Override the config's seed.")]


@app.callback()
def _root(
    debug: Annotated[bool, typer.Option("--debug", help="Show tracebacks of errors.")] = False,
) -> None:
    """A robot that learns its own actions in a playpen, then plans with them."""


def effective_config(config: Path | None, overrides: list[str] | None, seed: int | None) -> Config:
    """Defaults, then the file, then the overrides, then ``--seed``."""
    result = Config()
    if config is not None:
        result = load_config(config, result)
    result = apply_overrides(result, overrides or [])
    if seed is not None:
        result = replace(result, seed=seed)
    return result


@app.command("config")
def config_command(
    config: ConfigOption = None, set_: SetOption = None, seed: SeedOption = None
) -> None:
    """Print the effective config as TOML."""
    typer.echo(to_toml(effective_config(config, set_, seed)), nl=False)


WorkersOption = Annotated[
    int, typer.Option("--workers", help="Processes for the episodes (default: cores).")
]


@app.command("explore")
def explore_command(
    out: Annotated[Path, typer.Option("--out", help="Run folder to write.")],
    config: ConfigOption = None,
    set_: SetOption = None,
    seed: SeedOption = None,
    workers: WorkersOption = 0,
    force: Annotated[bool, typer.Option("--force", help="Redo it even if up to date.")] = False,
) -> None:
    """Babble the motors in the playpen, ground the scans; write RUN/config.toml, trace.npz
    and perception.npz (the background grid and shape models, for acting later)."""
    _explore(out, effective_config(config, set_, seed), _workers(workers), force)


def _explore(
    out: Path, cfg: Config, processes: int, force: bool, pool: Executor | None = None
) -> dict[str, float]:
    """Explore and ground into ``out`` unless it is up to date; the seconds each took."""
    run = RunDir(out)
    run.prepare()
    if run.has(RunDir.CONFIG):
        previous = run.read_config()
        changed = config_diff(previous, cfg)
        if changed and not force:
            raise BadInput(
                f"--out {out}: holds a run with another config ({', '.join(changed[:3])} "
                "differ); use a new folder, or --force to redo it with this config"
            )
        done = run.has(RunDir.TRACE) and run.has(RunDir.PERCEPTION)
        if not changed and done and not force:
            run.read_trace()
            typer.echo(f"{run.file(RunDir.TRACE)} is up to date (use --force to redo it)")
            return {}
        if changed or force:
            shutil.rmtree(run.file(EPISODES), ignore_errors=True)  # another experiment's
    run.write_config(cfg)
    seconds = cfg.explore.episodes * cfg.explore.minutes * 60
    start = time.perf_counter()
    with progress_bar("explore", total=seconds, unit="sim s") as advance:
        trace = run_exploration(
            cfg,
            workers=processes,
            progress=lambda frames: advance(frames / cfg.rate_hz),
            keep=run.file(EPISODES),
            pool=pool,
        )
    explored = time.perf_counter()
    typer.echo(f"explored {seconds:.0f} simulated s in {explored - start:.1f} s; grounding")
    with working("ground"):
        grounded = ground_exploration(cfg, trace, workers=processes, pool=pool)
    trace.update(grounding_arrays(grounded))
    path = run.write_trace(trace)
    run.write_perception(grounded.grid, grounded.models)
    shutil.rmtree(run.file(EPISODES), ignore_errors=True)  # the trace holds them now
    done = time.perf_counter()
    typer.echo(
        f"wrote {path}: {len(trace['t'])} frames, {seconds:.0f} simulated s, grounded in "
        f"{done - explored:.1f} s"
    )
    return {"explore": explored - start, "ground": done - explored}


@app.command("learn")
def learn_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding config.toml and trace.npz.")],
) -> None:
    """Mine candidate control laws from RUN/trace.npz; write RUN/laws.json."""
    folder = RunDir(run)
    for name in (RunDir.CONFIG, RunDir.TRACE):
        if not folder.has(name):
            raise BadInput(f"{run}: expected a run folder with {name}; run `playpen explore` first")
    learned = learn_run(folder)
    for name in learned.absent:
        typer.echo(f"{name}: never perceived in this run; no laws for it", err=True)
    laws = learned.laws
    for law in laws:
        context = " and ".join(atom_text(a) for a in law.context)
        result = " and ".join(atom_text(a) for a in law.result)
        typer.echo(
            f"{law.id}: when {context or 'anywhere'}, by {result or 'any command'} "
            f"(train F {law.train.f_measure:.2f})"
        )
    typer.echo(f"wrote {folder.file('laws.json')}: {len(laws)} candidate laws")


def _workers(workers: int) -> int:
    if workers < 0:
        raise BadInput(f"--workers: expected a number >= 0 (0 = one per core), got {workers}")
    return workers or os.cpu_count() or 1


@app.command("evaluate")
def evaluate_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding laws.json.")],
    workers: WorkersOption = 0,
) -> None:
    """Run every candidate law for one episode; write RUN/evaluation.json."""
    _evaluate(run, _workers(workers))


def _evaluate(run: Path, processes: int, pool: Executor | None = None) -> None:
    folder = RunDir(run)
    if not folder.has(RunDir.CONFIG):
        raise BadInput(f"{run}: expected a run folder with {RunDir.CONFIG}")
    count = len(read_laws(folder)) if folder.has(LAWS) else 0
    with progress_bar("evaluate", total=count, unit="laws") as advance:
        results = evaluate_run(
            folder, processes, progress=advance, keep=folder.file(EVALUATIONS), pool=pool
        )
    for result in results:
        typer.echo(evaluation_line(result))
    accepted = sum(r.accepted for r in results)
    typer.echo(f"wrote {folder.file(EVALUATION)}: {accepted} of {len(results)} laws accepted")


def _evaluated(run: Path) -> tuple[RunDir, Config, list, dict]:
    folder = RunDir(run)
    for name, stage in (
        (RunDir.CONFIG, "explore --out"),
        (RunDir.TRACE, "explore --out"),
        (LAWS, "learn"),
        (EVALUATION, "evaluate"),
    ):
        if not folder.has(name):
            raise BadInput(f"{run}: expected {name}; run `playpen {stage} {run}` first")
    evaluation = read_evaluation(folder)
    return folder, folder.read_config(), final_laws(read_laws(folder), evaluation), evaluation


@app.command("graph")
def graph_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding evaluation.json.")],
) -> None:
    """Draw the accepted laws' dependency graph: RUN/dependency.dot, .svg and .png."""
    folder, _, laws, evaluation = _evaluated(run)
    for path in write_graph(folder, laws, evaluation):
        typer.echo(f"wrote {path}")


@app.command("report")
def report_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding evaluation.json.")],
) -> None:
    """Write RUN/report.md and RUN/report.html (self-contained): the config, the
    thresholds, the laws (the paper's Figures 3 and 4), the graph, the exploration,
    the push demos and the timings."""
    folder, config, laws, evaluation = _evaluated(run)
    for path in write_report(folder, config, laws, evaluation):
        typer.echo(f"wrote {path}")


@app.command("export")
def export_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding evaluation.json.")],
    goal: Annotated[
        str, typer.Option("--goal", help="The pose problem's goal for the object, X,Y in m.")
    ] = f"{DEFAULT_GOAL.x:g},{DEFAULT_GOAL.y:g}",
    out: Annotated[
        Path | None, typer.Option("--out", help="Write into this folder instead of RUN.")
    ] = None,
    examples: Annotated[
        bool, typer.Option("--examples", help="Also write the example problems of domains/.")
    ] = False,
) -> None:
    """Write the accepted laws as PDDL: RUN/domain-laws.pddl, domain-pose.pddl and problems
    (the pose domain only when the push law was accepted)."""
    folder, _, _, _ = _evaluated(run)
    target = parse_point(goal, "--goal", allow_yaw=True)
    for path in export_run(folder, target, out, examples):
        typer.echo(f"wrote {path}")
    reason = no_pose_reason(folder)
    if reason:
        typer.echo(f"no pose domain: {reason}", err=True)


@app.command("push")
def push_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding evaluation.json.")],
    object_name: Annotated[str, typer.Option("--object", help="bin or can.")],
    goal: Annotated[
        str, typer.Option("--goal", help="Where the object should end: X,Y in m (,YAW_DEG).")
    ],
    start: Annotated[
        str | None,
        typer.Option("--start", help="The object's start X,Y (default: a seeded free place)."),
    ] = None,
    tolerance: Annotated[
        float | None, typer.Option("--tolerance", help="Success radius in m (plan.tolerance).")
    ] = None,
    planner: Annotated[
        str | None, typer.Option("--planner", help="fast-downward or pyperplan (plan.planner).")
    ] = None,
    gif: Annotated[
        Path | None, typer.Option("--gif", help="Write the push as an animated GIF here.")
    ] = None,
) -> None:
    """Plan a push in the pose domain and carry it out with the laws; RUN/push-<n>.json."""
    folder, config, _, _ = _evaluated(run)
    target = parse_point(goal, "--goal", allow_yaw=True)
    where = None if start is None else parse_point(start, "--start")
    overrides = [] if tolerance is None else [f"plan.tolerance={tolerance!r}"]
    overrides += [] if planner is None else [f"plan.planner={planner}"]
    config = apply_overrides(config, overrides)
    result, path = push_run(
        folder,
        object_name,
        target,
        None if where is None else (where.x, where.y),
        gif,
        config=config,
    )
    verdict = "reached" if result.success else "did not reach"
    typer.echo(
        f"the {object_name} {verdict} ({target.x:g}, {target.y:g}): error "
        f"{result.final_error:.3f} m after {result.sim_seconds:.0f} s simulated, "
        f"{len(result.steps)} steps, {result.replans} replans; wrote {path}"
        + (f" and {gif}" if gif is not None else "")
    )
    if not result.success:
        raise typer.Exit(1)


def _stale(folder: RunDir, outputs: Sequence[str], inputs: Sequence[str]) -> bool:
    """Whether a stage must run: an output is missing or older than an input (an
    input that is not there, such as the demos of a run that has none, is none)."""
    if not all(folder.has(name) for name in outputs):
        return True
    there = [name for name in inputs if folder.has(name)]
    if not there:
        return False
    newest = max(folder.file(name).stat().st_mtime for name in there)
    return min(folder.file(name).stat().st_mtime for name in outputs) < newest


@app.command("run")
def run_command(
    out: Annotated[Path, typer.Option("--out", help="Run folder to write (or continue).")],
    config: ConfigOption = None,
    set_: SetOption = None,
    seed: SeedOption = None,
    workers: WorkersOption = 0,
    force: Annotated[bool, typer.Option("--force", help="Redo every stage.")] = False,
) -> None:
    """The whole experiment: explore, learn, evaluate, graph, export, push demos, report.

    A stage is skipped when its outputs in RUN are newer than its inputs (and the
    run's config is this one); --force redoes them all.
    """
    times: dict[str, float] = {}

    def stage(
        name: str,
        outputs: Sequence[str],
        inputs: Sequence[str],
        work,
        needs_push: bool = False,
        bar: bool = False,
    ) -> None:
        if not force and not _stale(folder, outputs, inputs):
            typer.echo(f"{name}: up to date")
            return
        began = time.perf_counter()
        try:
            if bar:  # the stage draws its own progress bar
                work()
            else:
                with working(name):
                    work()
        except BadInput as err:
            if not needs_push:
                raise
            # a run whose push law failed its evaluation has nothing to push with
            typer.echo(f"{name}: skipped: {err}", err=True)
            return
        times[name] = time.perf_counter() - began

    processes = _workers(workers)
    # one pool for every stage: its workers import what the stages need once
    with worker_pool(processes, warm=True) as pool:
        times.update(_explore(out, effective_config(config, set_, seed), processes, force, pool))
        folder = RunDir(out)
        cfg = folder.read_config()
        explored = (RunDir.CONFIG, RunDir.TRACE, RunDir.PERCEPTION)
        stage("learn", [LAWS], explored, lambda: learn_command(out))
        if force:
            shutil.rmtree(folder.file(EVALUATIONS), ignore_errors=True)  # redo, do not resume
        stage("evaluate", [EVALUATION], [LAWS], lambda: _evaluate(out, processes, pool), bar=True)
        stage("graph", GRAPH_FILES, [EVALUATION], lambda: graph_command(out))
        stage("export", LAW_EXPORTS, [EVALUATION], lambda: export_command(out), needs_push=True)
        demos = [f"demo-{name}.json" for name in cfg.objects.names]

        def push_demos() -> None:
            reason = no_pose_reason(folder)
            if reason:
                raise BadInput(reason)
            # a demo finished before an interruption is kept (it depends only on the run)
            todo = [
                name
                for name in cfg.objects.names
                if force or _stale(folder, [f"demo-{name}.json", f"demo-{name}.gif"], [EVALUATION])
            ]
            for demo in run_demos(folder, cfg, processes, todo, pool):
                verdict = "reached" if demo.success else "did not reach"
                typer.echo(
                    f"demo: the {demo.object} {verdict} its goal (error {demo.final_error:.3f} m, "
                    f"{demo.sim_seconds:.0f} simulated s, {demo.replans} replans); "
                    f"wrote {demo.record} and {demo.gif}"
                )

        stage("push demos", demos, [EVALUATION], push_demos, needs_push=True)
        if times:
            record_timings(folder, times)
    reported = [REPORT, REPORT_HTML, *FIGURES]
    stage("report", reported, [EVALUATION, *demos], lambda: report_command(out))
    if "report" in times:
        record_timings(folder, {"report": times["report"]})
    _summary(folder, times)


def _summary(folder: RunDir, times: dict[str, float]) -> None:
    """The closing table of `playpen run`: laws, pushes, stage times, where things are."""
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    evaluation = read_evaluation(folder)
    laws = Table(title="accepted laws", show_edge=False)
    for column in ("law", "F [95 %]", "applicability", "runs"):
        laws.add_column(column)
    for law_id, figures in evaluation.items():
        if figures.accepted:
            marks = " (refined)" if figures.refined is not None else ""
            marks += " (marginal)" if figures.marginal else ""
            f = figures.counts.f_measure
            laws.add_row(
                escape(law_id + marks),
                f"{f.estimate:.2f} [{f.low:.2f}, {f.high:.2f}]",
                f"{figures.applicability:.2f}",
                str(figures.counts.runs),
            )
    pushes = Table(title="push demos", show_edge=False)
    for column in ("object", "reached", "error m", "sim s", "replans", "demo"):
        pushes.add_column(column)
    for path in sorted(folder.path.glob("demo-*.json")):
        data = read_push(folder, path.name)
        pushes.add_row(
            data["object"],
            "yes" if data["success"] else "no",
            f"{data['final_error']:.3f}",
            f"{data['sim_seconds']:.0f}",
            str(data["replans"]),
            escape(str(path.with_suffix(".gif"))),
        )
    console = Console(highlight=False, soft_wrap=True)
    console.print(laws)
    if pushes.row_count:
        console.print(pushes)
    else:
        reason = no_pose_reason(folder)
        console.print(
            "push demos: none" + (f": {escape(reason)}" if reason else " (see the note above)")
        )
    console.print(
        "stage times: "
        + (", ".join(f"{k} {v:.0f} s" for k, v in times.items()) or "every stage up to date")
        + f"; total {sum(times.values()):.0f} s"
    )
    console.print(
        f"report: {escape(str(folder.file(REPORT_HTML)))} (and {escape(str(folder.file(REPORT)))})"
    )


def main(argv: list[str] | None = None) -> None:
    """Entry point: run the app, turning PlaypenErrors into one line and an exit code."""
    args = sys.argv[1:] if argv is None else argv
    debug = "--debug" in args
    try:
        app(args=args, prog_name="playpen")
    except PlaypenError as err:
        if debug:
            raise
        print(f"playpen: error: {err}", file=sys.stderr)
        sys.exit(err.exit_code)
    except KeyboardInterrupt:
        if debug:
            raise
        print("playpen: interrupted", file=sys.stderr)
        sys.exit(130)
