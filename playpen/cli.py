"""The ``playpen`` command line.

Every failure a user can cause ends in one line on stderr and the exit code
of its :class:`~playpen.errors.PlaypenError` (see ``playpen.errors``);
``--debug`` shows the traceback instead.

Only the config and the command line's own words are imported here; each
command imports the stages it runs when it runs (:func:`_pipeline`), so
``playpen --help``, ``playpen config`` and a malformed option answer at once
(``benchmarks/bench_startup.py``) rather than after the two seconds the
stages' imports take (pybullet, numba, unified-planning, matplotlib).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, Annotated

import typer

from playpen.config import Config, apply_overrides, load_config, replace, to_toml
from playpen.errors import BadInput, PlaypenError, RunsFailed

if TYPE_CHECKING:
    from playpen.display import Display
    from playpen.rundir import RunDir

__all__ = ["DEFAULT_GOAL_TEXT", "app", "main"]

DEFAULT_GOAL_TEXT = "0.3,-0.1"
"""``playpen export``'s default ``--goal``: the goal of the example problems in
``domains/`` (``playpen.stages.export.DEFAULT_GOAL``; a test holds the two equal)."""


def _display() -> Display:
    """The pipeline's words on the terminal: log lines on stdout, notes on stderr, bars."""
    from playpen.display import Display
    from playpen.progress import progress_bar, working

    return Display(
        say=typer.echo,
        warn=lambda text: typer.echo(text, err=True),
        bar=progress_bar,
        working=working,
    )


def _pipeline(workers: int = 1) -> ModuleType:
    """The stages' pipeline, imported when a command runs one; with ``workers`` other
    than 1 the pool's fork server is started first, so that its imports run on the other
    core beside this process's (:func:`playpen.pool.start_server`). Only a command whose
    arguments parsed gets here: a malformed one starts nothing."""
    if workers != 1:
        from playpen.pool import start_server

        start_server()
    from playpen import pipeline

    return pipeline


def _run(path: Path) -> RunDir:
    """The run folder ``path``."""
    from playpen.rundir import RunDir

    return RunDir(path)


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
    cfg = effective_config(config, set_, seed)
    workers = _workers(workers)
    _pipeline(workers).explore(out, cfg, workers, force, display=_display())


@app.command("learn")
def learn_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding config.toml and trace.npz.")],
) -> None:
    """Mine candidate control laws from RUN/trace.npz; write RUN/laws.json."""
    _pipeline().learn(_run(run), _display())


def _workers(workers: int) -> int:
    if workers < 0:
        raise BadInput(f"--workers: expected a number >= 0 (0 = one per core), got {workers}")
    return workers or os.cpu_count() or 1


@app.command("evaluate")
def evaluate_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding laws.json.")],
    workers: WorkersOption = 0,
) -> None:
    """Run every candidate law until the evidence decides; write RUN/evaluation.json."""
    workers = _workers(workers)
    _pipeline(workers).evaluate(_run(run), workers, display=_display())


@app.command("graph")
def graph_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding evaluation.json.")],
) -> None:
    """Draw the accepted laws' dependency graph: RUN/dependency.dot, .svg and .png."""
    _pipeline().graph(_run(run), _display())


@app.command("report")
def report_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding evaluation.json.")],
) -> None:
    """Write RUN/report.md and RUN/report.html (self-contained): the config, the
    thresholds, the laws (the paper's Figures 3 and 4), the graph, the exploration,
    the push demos and the timings."""
    _pipeline().report(_run(run), _display())


@app.command("export")
def export_command(
    run: Annotated[Path, typer.Argument(help="Run folder holding evaluation.json.")],
    goal: Annotated[
        str, typer.Option("--goal", help="The pose problem's goal for the object, X,Y in m.")
    ] = DEFAULT_GOAL_TEXT,
    out: Annotated[
        Path | None, typer.Option("--out", help="Write into this folder instead of RUN.")
    ] = None,
    examples: Annotated[
        bool, typer.Option("--examples", help="Also write the example problems of domains/.")
    ] = False,
) -> None:
    """Write the accepted laws as PDDL: RUN/domain-laws.pddl, domain-pose.pddl and problems
    (the pose domain only when the push law was accepted)."""
    from playpen.stages.push import parse_point

    pipeline, folder = _pipeline(), _run(run)
    pipeline.evaluated(folder)
    target = parse_point(goal, "--goal", allow_yaw=True)
    pipeline.export(folder, target, out, examples, _display())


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
    from playpen import pushes
    from playpen.stages.push import parse_point

    folder = _run(run)
    config, _, _ = _pipeline().evaluated(folder)
    target = parse_point(goal, "--goal", allow_yaw=True)
    where = None if start is None else parse_point(start, "--start")
    overrides = [] if tolerance is None else [f"plan.tolerance={tolerance!r}"]
    overrides += [] if planner is None else [f"plan.planner={planner}"]
    config = apply_overrides(config, overrides)
    result, path = pushes.push(
        folder,
        object_name,
        target,
        None if where is None else (where.x, where.y),
        config,
        gif,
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
    cfg = effective_config(config, set_, seed)
    from playpen.report.summary import print_summary

    workers = _workers(workers)
    times = _pipeline(workers).run_pipeline(out, cfg, workers, force, _display())
    print_summary(_run(out), times)


@app.command("sweep")
def sweep_command(
    out: Annotated[Path, typer.Option("--out", help="Sweep folder: DIR/runs/, sweep.json.")],
    seeds: Annotated[
        str, typer.Option("--seeds", help="Seeds to run, e.g. 0-99 or 0-4,10.")
    ] = "0-9",
    grid: Annotated[
        list[str] | None,
        typer.Option(
            "--grid",
            help="A config key and the values to sweep, e.g. laser.noise_std=0.01,0.03 "
            "(repeatable: every combination is a variant).",
        ),
    ] = None,
    config: ConfigOption = None,
    set_: SetOption = None,
    stages: Annotated[
        str,
        typer.Option("--stages", help="Stages of each run: comma-separated, or all."),
    ] = "explore,learn,evaluate",
    scheduler: Annotated[
        str | None,
        typer.Option("--scheduler", help="A Dask scheduler's address (default: a local cluster)."),
    ] = None,
    workers: Annotated[
        int, typer.Option("--workers", help="Local worker processes (default: cores).")
    ] = 0,
    retries: Annotated[
        int, typer.Option("--retries", help="Times a run that raised is tried again.")
    ] = 1,
) -> None:
    """Run every (variant, seed) as its own run folder on Dask; gather the results into
    DIR/sweep.json, sweep.csv and sweep.html. Finished runs are not redone: run the same
    command again to continue an interrupted sweep."""
    from playpen.sweep import SweepSpec, parse_grid, parse_seeds, parse_stages, run_sweep

    base = effective_config(config, set_, None)
    spec = SweepSpec(base, parse_grid(grid or [], base), parse_seeds(seeds), parse_stages(stages))
    try:
        outcome = run_sweep(
            spec,
            out,
            scheduler=scheduler,
            workers=_workers(workers),
            retries=retries,
            display=_display(),
        )
    except KeyboardInterrupt:
        typer.echo(f"finished runs are kept in {out}; the same command continues", err=True)
        raise
    held = sum(r.all_findings for r in outcome.results)
    typer.echo(
        f"sweep: {len(outcome.results)} run(s) ({outcome.reused} finished before), all findings "
        f"held in {held}; {outcome.seconds:.0f} s; wrote {out / 'sweep.json'}, sweep.csv, "
        "sweep.html"
    )
    if outcome.failed:
        raise RunsFailed(
            f"{len(outcome.failed)} of {len(outcome.results)} run(s) failed "
            f"(their errors are in {out / 'sweep.json'} and sweep.html)"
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
