"""Planners on the exported domains: pyperplan's command line, and both planners through
unified-planning, on every problem in ``domains/`` (or ``--domains DIR``).

For each problem file: the wall time and plan length of ``pyperplan -s gbf -H hff``
run as a reader would run it (a fresh process, the files as exported), and of Fast
Downward and pyperplan through unified-planning (the PDDL read back, solved and
the plan validated, as ``planner.solve.solve`` does; the problem read is handed to
them as its true facts, ``planner.facts.facts_only``: read as it is, unified-planning
lists every false grounding first, 20-30 s a problem here). The baseline, measured in
the same run, is Fast Downward's time on the same problem; the ratio is
pyperplan's command line against it.

    .venv/bin/python benchmarks/bench_planners.py
    .venv/bin/python benchmarks/bench_planners.py --timeout 300 --domains runs/default

A second table times the search alone, the task grounded once, as a push
reuses it between replans (:mod:`planner.replan`): pyperplan's greedy
best-first search with h_FF *in this process* on the task pyperplan
grounded, against Fast Downward's search binary (``lama-first``, a process
of its own) on the task its translator wrote; the ratio is pyperplan's
against Fast Downward's. This is the measurement behind keeping Fast
Downward as the push's planner.

With ``--optimal``, a third table solves each pose problem with both planners'
optimal searches through unified-planning (``fast-downward-opt``,
``pyperplan-opt``: A*), whose plans must be of the same length; the
satisficing searches of the first table need not agree (greedy search takes
the first plan its heuristic leads to). pyperplan's A* takes minutes a problem.

The raw figures are kept in ``benchmarks/results/bench_planners-<time>.json``.

Aims (issue 16): pyperplan's command line solves the default run's exported pose
and law problems in under 10 s each; the optimal plans are of one length.
"""

from __future__ import annotations

import argparse
import logging
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from keep import keep_result
from pyperplan.heuristics.relaxation import hFFHeuristic
from pyperplan.planner import _ground, _parse
from pyperplan.search import greedy_best_first_search
from unified_planning.io import PDDLReader
from unified_planning.shortcuts import OneshotPlanner, get_environment

from planner.downward import search
from planner.facts import facts_only
from planner.solve import solve

ROOT = Path(__file__).resolve().parent.parent


def pyperplan_cli(domain: Path, problem: Path, timeout: float) -> tuple[float, int | None]:
    """Wall seconds and plan length (None: no plan in time) of pyperplan's command line."""
    exe = shutil.which("pyperplan", path=str(Path(sys.executable).parent)) or "pyperplan"
    with tempfile.TemporaryDirectory(prefix="bench-planners-") as scratch:
        # pyperplan writes its plan beside the problem: work on copies
        d, p = Path(scratch) / domain.name, Path(scratch) / problem.name
        d.write_text(domain.read_text())
        p.write_text(problem.read_text())
        start = time.perf_counter()
        try:
            subprocess.run(
                [exe, "-s", "gbf", "-H", "hff", str(d), str(p)],
                check=True,
                capture_output=True,
                timeout=timeout,
            )
        except subprocess.TimeoutExpired:
            return time.perf_counter() - start, None
        seconds = time.perf_counter() - start
        plan = p.with_name(p.name + ".soln")
        length = len([line for line in plan.read_text().splitlines() if line.strip()])
        return seconds, length


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--domains", type=Path, default=ROOT / "domains")
    parser.add_argument("--timeout", type=float, default=120.0, help="s per planner and problem")
    parser.add_argument(
        "--optimal", action="store_true", help="also both optimal searches (minutes a problem)"
    )
    args = parser.parse_args()
    problems = sorted(args.domains.glob("problem-*.pddl"))
    if not problems:
        sys.exit(f"--domains: no problem-*.pddl in {args.domains}")
    print(f"{'problem':28s} {'pyperplan CLI':>16s} {'FD (up)':>14s} {'pyperplan (up)':>16s} ratio")
    figures: dict = {
        "domains": str(args.domains),
        "timeout": args.timeout,
        "optimal": args.optimal,
        "planners": [],
        "search": [],
    }
    for problem in problems:
        kind = "laws" if problem.name.startswith("problem-laws") else "pose"
        domain = args.domains / f"domain-{kind}.pddl"
        cli_s, cli_n = pyperplan_cli(domain, problem, args.timeout)
        parsed = facts_only(PDDLReader().parse_problem(str(domain), str(problem)))
        fd = solve(parsed, "fast-downward", args.timeout)
        pp = solve(parsed, "pyperplan", args.timeout)

        def cell(seconds: float, length: int | None) -> str:
            return f"{seconds:6.2f} s {'-' if length is None else length:>4}"

        print(
            f"{problem.name:28s} {cell(cli_s, cli_n):>16s} "
            f"{cell(fd.seconds, len(fd.steps) if fd.solved else None):>14s} "
            f"{cell(pp.seconds, len(pp.steps) if pp.solved else None):>16s} "
            f"{cli_s / fd.seconds:5.1f}"
        )
        figures["planners"].append(
            {
                "problem": problem.name,
                "pyperplan_cli_seconds": cli_s,
                "pyperplan_cli_length": cli_n,
                "fast_downward_seconds": fd.seconds,
                "fast_downward_length": len(fd.steps) if fd.solved else None,
                "pyperplan_seconds": pp.seconds,
                "pyperplan_length": len(pp.steps) if pp.solved else None,
                "ratio": cli_s / fd.seconds,
            }
        )
    print("(seconds and plan length; ratio: pyperplan's command line against Fast Downward)")
    print()
    print("the search alone, on the task grounded once")
    print(
        f"{'problem':28s} {'ground (pyperplan)':>18s} {'search in-process':>18s} "
        f"{'FD search process':>18s} ratio"
    )
    for problem in problems:
        if problem.name.startswith("problem-laws"):
            continue
        domain = args.domains / "domain-pose.pddl"
        grounded, in_process, length = pyperplan_search(domain, problem)
        outcome, fd_s = downward_search(domain, problem, args.timeout)
        fd_n = len(outcome.steps) if outcome.status == "solved" else None
        print(
            f"{problem.name:28s} {grounded:16.2f} s {in_process:9.3f} s {length:>6} "
            f"{fd_s:9.3f} s {'-' if fd_n is None else fd_n:>6} {in_process / fd_s:5.1f}"
        )
        figures["search"].append(
            {
                "problem": problem.name,
                "pyperplan_ground_seconds": grounded,
                "pyperplan_search_seconds": in_process,
                "pyperplan_length": length,
                "fast_downward_search_seconds": fd_s,
                "fast_downward_length": fd_n,
                "ratio": in_process / fd_s,
            }
        )
    if args.optimal:
        pose = [p for p in problems if not p.name.startswith("problem-laws")]
        figures["optimal_searches"] = optimal_table(args.domains, pose)
    path = keep_result("bench_planners", [], figures)
    print(f"\nkept {path}")


def optimal(problem, name: str, timeout: float) -> tuple[float, int | None]:
    """Wall seconds and plan length (None: none in time) of the optimal engine ``name``."""
    get_environment().credits_stream = None
    start = time.perf_counter()
    with OneshotPlanner(name=name) as engine:
        result = engine.solve(problem, timeout=timeout)
    length = len(result.plan.actions) if result.plan is not None else None
    return time.perf_counter() - start, length


def optimal_table(domains: Path, problems: list[Path]) -> list[dict]:
    """Both planners' optimal searches on each pose problem: their plans' lengths agree.
    Each problem's figures, for the kept result."""
    rows = []
    print()
    print("optimal searches through unified-planning (A*)")
    print(f"{'problem':28s} {'fast-downward-opt':>18s} {'pyperplan-opt':>16s} same length")
    for problem in problems:
        parsed = facts_only(
            PDDLReader().parse_problem(str(domains / "domain-pose.pddl"), str(problem))
        )
        fd_s, fd_n = optimal(parsed, "fast-downward-opt", 600.0)
        pp_s, pp_n = optimal(parsed, "pyperplan-opt", 900.0)
        print(
            f"{problem.name:28s} {fd_s:9.2f} s {fd_n!s:>6} {pp_s:9.2f} s {pp_n!s:>4} "
            f"{'yes' if fd_n is not None and fd_n == pp_n else 'NO'}"
        )
        rows.append(
            {
                "problem": problem.name,
                "fast_downward_opt_seconds": fd_s,
                "fast_downward_opt_length": fd_n,
                "pyperplan_opt_seconds": pp_s,
                "pyperplan_opt_length": pp_n,
                "same_length": fd_n is not None and fd_n == pp_n,
            }
        )
    return rows


def pyperplan_search(domain: Path, problem: Path) -> tuple[float, float, int]:
    """Seconds to ground ``problem`` with pyperplan, seconds of its greedy best-first
    search with h_FF on the grounded task (in this process), and the plan's length (-1
    when it found none)."""
    logging.disable(logging.INFO)  # pyperplan logs every phase
    start = time.perf_counter()
    task = _ground(_parse(str(domain), str(problem)))
    grounded = time.perf_counter()
    plan = greedy_best_first_search(task, hFFHeuristic(task))
    length = -1 if plan is None else len(plan)  # -1: no plan found
    return grounded - start, time.perf_counter() - grounded, length


def downward_search(domain: Path, problem: Path, timeout: float):
    """Fast Downward's search (``planner.downward.search``) on the task its translator
    wrote for ``problem``, and its wall seconds (the translation not counted)."""
    with tempfile.TemporaryDirectory(prefix="bench-planners-") as scratch:
        sas = Path(scratch) / "task.sas"
        command = [sys.executable, "-m", "fast_downward.translate", str(domain), str(problem)]
        subprocess.run(
            [*command, "--sas-file", str(sas)], check=True, capture_output=True, cwd=scratch
        )
        text = sas.read_text()
    start = time.perf_counter()
    outcome = search(text, timeout)
    return outcome, time.perf_counter() - start


if __name__ == "__main__":
    main()
