"""Running a sweep on Dask: a local cluster by default, any Dask scheduler when named.

:func:`run_sweep` turns a :class:`~playpen.sweep.spec.SweepSpec` into its
run tasks, leaves out those that a previous call finished (their result is
in ``DIR/sweep.json`` and their folder is there), and sends the rest to Dask
distributed: a ``LocalCluster`` of one single-threaded worker process per
core unless a scheduler's address is given, so a laptop and a Slurm cluster
(``dask-jobqueue``) run the same code. Before the first task the workers'
versions are compared with this process's (:mod:`playpen.sweep.versions`);
a mismatch is refused, naming the package. Each task is also checked on the
worker it lands on, so a worker that joins later with other versions fails
its runs, naming the package, instead of giving other results.

Results are written as they finish (``sweep.json`` and ``sweep.csv``, each
replaced atomically), so Ctrl-C loses only the runs in flight, and those
continue where they stopped next time: their folders keep what the
pipeline finished. A task that raises is retried ``retries`` times; a
worker that dies is replaced by its nanny and its task is rescheduled (Dask
gives a task three worker deaths, ``distributed.scheduler.allowed-failures``);
a run that still fails is recorded as failed, with its error, and the sweep
goes on. At the end ``sweep.html`` is drawn (:mod:`playpen.sweep.page`).
"""

from __future__ import annotations

import logging
import os
import time
import uuid
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from playpen.config import to_toml
from playpen.display import QUIET, Display
from playpen.errors import BadInput
from playpen.sweep.page import write_page
from playpen.sweep.results import (
    RunResult,
    check_description,
    read_results,
    write_csv,
    write_json,
)
from playpen.sweep.spec import RunTask, SweepSpec
from playpen.sweep.task import error_line, run_task
from playpen.sweep.versions import mismatches, versions

__all__ = ["SWEEP_CSV", "SWEEP_HTML", "SWEEP_JSON", "SweepOutcome", "run_checked", "run_sweep"]

SWEEP_JSON, SWEEP_CSV, SWEEP_HTML = "sweep.json", "sweep.csv", "sweep.html"
WORKER_WAIT = 60.0
"""Seconds to wait for a first worker to join a named scheduler."""


@dataclass(frozen=True)
class SweepOutcome:
    """What a sweep did: every result (in task order), how many were finished already,
    and the wall-clock seconds it took."""

    results: tuple[RunResult, ...]
    reused: int
    seconds: float

    @property
    def failed(self) -> tuple[RunResult, ...]:
        return tuple(r for r in self.results if not r.ok)


def run_checked(task: RunTask, expected: dict[str, str]) -> RunResult:
    """:func:`~playpen.sweep.task.run_task`, on a worker whose versions are ``expected``
    (else a failed result naming what differs)."""
    wrong = mismatches(expected, versions())
    if wrong:
        return RunResult.failed(
            task.variant,
            task.seed,
            task.folder,
            "this worker's versions differ: " + "; ".join(wrong),
        )
    return run_task(task)


def description(spec: SweepSpec) -> dict[str, Any]:
    """The sweep as ``sweep.json`` records it."""
    return {
        "base": to_toml(spec.base),
        "stages": list(spec.stages),
        "variants": {v.name: list(v.overrides) for v in spec.variants},
        "seeds": list(spec.seeds),
    }


@contextmanager
def _client(scheduler: str | None, workers: int) -> Iterator[Any]:
    from distributed import Client, LocalCluster

    if scheduler is None:
        cluster = LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=":0",  # any free port: several sweeps may run at once
            silence_logs=logging.ERROR,
        )
        with cluster, Client(cluster) as client:
            yield client
        return
    try:
        client = Client(scheduler, timeout="10s")
    except (OSError, TimeoutError, ValueError) as err:
        raise BadInput(f"--scheduler {scheduler}: could not connect ({err})") from None
    with client:
        try:
            client.wait_for_workers(1, timeout=WORKER_WAIT)
        except TimeoutError:
            raise BadInput(
                f"--scheduler {scheduler}: no worker joined within {WORKER_WAIT:.0f} s "
                "(start one with `dask worker ADDRESS --nthreads 1`)"
            ) from None
        yield client


def _check_workers(client: Any, mine: dict[str, str]) -> None:
    client.run(_leave_interrupts_to_the_client)
    answers = client.run(versions)
    for address, theirs in sorted(answers.items()):
        wrong = mismatches(mine, theirs)
        if wrong:
            raise BadInput(
                f"worker {address}: versions differ from this machine's: {'; '.join(wrong)} "
                "(install the same code and constraints.txt on every worker)"
            )


def _leave_interrupts_to_the_client() -> None:
    """A worker ignores SIGINT: a Ctrl-C on the terminal reaches every process of the
    sweep, and the client, which stops the sweep and its cluster, is the one to act
    on it (else each worker prints a traceback as it dies)."""
    import signal
    import threading

    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)


def run_sweep(
    spec: SweepSpec,
    out: Path,
    *,
    scheduler: str | None = None,
    workers: int = 0,
    retries: int = 1,
    display: Display = QUIET,
    on_result: Callable[[RunResult], None] | None = None,
) -> SweepOutcome:
    """Run every (variant, seed) of ``spec`` not finished already into ``out/runs``;
    the results, also in ``out/sweep.json``, ``sweep.csv`` and ``sweep.html``.

    ``workers``: the local cluster's worker processes (0: one per core; ignored
    with ``scheduler``). ``on_result`` is called with each new result as it is
    recorded.
    """
    if retries < 0:
        raise BadInput(f"--retries: expected a number >= 0, got {retries}")
    began = time.perf_counter()
    out = out.resolve()  # a worker's folder is the same path wherever it runs
    out.mkdir(parents=True, exist_ok=True)
    record = out / SWEEP_JSON
    mine = description(spec)
    previous: dict[tuple[str, int], RunResult] = {}
    if record.exists():
        theirs, kept = read_results(record)
        check_description(record, mine, theirs)
        previous = {r.key: r for r in kept}
    tasks = spec.tasks(out)
    keys = {t.key for t in tasks}
    done = {
        t.key: previous[t.key]
        for t in tasks
        if t.key in previous and previous[t.key].ok and (out / previous[t.key].folder).is_dir()
    }
    todo = [t for t in tasks if t.key not in done]
    others = [r for k, r in previous.items() if k not in keys]  # runs of an earlier, wider call
    results: dict[tuple[str, int], RunResult] = dict(done)

    def ordered() -> list[RunResult]:
        return [results[t.key] for t in tasks if t.key in results] + others

    def save() -> None:
        rows = ordered()
        write_json(record, mine, rows)
        write_csv(out / SWEEP_CSV, rows)

    save()
    if done:
        display.say(f"sweep: {len(done)} of {len(tasks)} runs finished already; not redone")
    if todo:
        mine_versions = versions()
        count = workers or os.cpu_count() or 1
        with _client(scheduler, count) as client:
            _check_workers(client, mine_versions)
            where = scheduler or f"a local cluster of {count} worker processes"
            display.say(f"sweep: {_runs(len(todo))} on {where}")
            futures, tasks_of = [], {}
            for task in todo:
                future = client.submit(
                    run_checked,
                    task,
                    mine_versions,
                    key=f"run-{task.variant}-seed-{task.seed}-{uuid.uuid4().hex[:8]}",
                    retries=retries,
                    pure=False,
                )
                futures.append(future)
                tasks_of[future.key] = task
            from distributed import as_completed

            with display.bar("sweep", len(todo), "runs") as advance:
                try:
                    for future in as_completed(futures):
                        task = tasks_of[future.key]
                        if future.status == "finished":
                            result = future.result()
                        else:
                            result = RunResult.failed(
                                task.variant, task.seed, task.folder, error_line(future.exception())
                            )
                        result = replace(result, folder=_relative(result.folder, out))
                        results[task.key] = result
                        save()
                        display.say(_line(result))
                        advance(1)
                        if on_result is not None:
                            on_result(result)
                except BaseException:
                    client.cancel(futures)
                    raise
    outcome = SweepOutcome(tuple(ordered()), len(done), time.perf_counter() - began)
    write_page(out / SWEEP_HTML, mine, outcome.results)
    return outcome


def _runs(n: int) -> str:
    return f"{n} run" if n == 1 else f"{n} runs"


def _relative(folder: str, out: Path) -> str:
    """A run folder as recorded: relative to the sweep's folder when inside it."""
    path = Path(folder)
    return path.relative_to(out).as_posix() if path.is_relative_to(out) else folder


def _line(result: RunResult) -> str:
    name = f"{result.variant} seed {result.seed}"
    if not result.ok:
        return f"sweep: {name}: FAILED: {result.error}"
    held = sum(result.findings.values())
    findings = f"findings {held}/{len(result.findings)}" if result.findings else "no laws evaluated"
    return f"sweep: {name}: {findings} ({result.wall_seconds:.0f} s) -> {result.folder}"
