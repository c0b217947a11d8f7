"""Solving a planning problem with a real planner, and checking the plan.

:func:`solve` runs Fast Downward (``"fast-downward"``, the default) or
pyperplan (``"pyperplan"``) through unified-planning, under a timeout, and
returns a :class:`PlanResult` whose :class:`Status` is one of solved,
unsolvable, timeout or error. Every plan a planner returns is checked by
unified-planning's sequential plan validator before it is called solved; an
invalid plan is an error. Fast Downward enforces the timeout itself;
pyperplan cannot, so it runs in a child process, on the problem written to
PDDL and read back, and the child is stopped when the time is up (its steps
then carry the PDDL names, which are the problem's own when they are valid
PDDL identifiers; every fluent of a problem read from PDDL defaults to false, so
the child hands it on as its true facts, :func:`planner.facts.facts_only`).

>>> from unified_planning.shortcuts import BoolType, Fluent, InstantaneousAction, Problem
>>> done = Fluent("done", BoolType())
>>> act = InstantaneousAction("act")
>>> act.add_effect(done, True)
>>> problem = Problem("tiny")
>>> _ = problem.add_fluent(done, default_initial_value=False)
>>> problem.add_action(act)
>>> problem.add_goal(done)
>>> result = solve(problem)
>>> result.status, result.steps
(<Status.SOLVED: 'solved'>, (PlanStep(action='act', arguments=()),))
"""

from __future__ import annotations

import contextlib
import enum
import multiprocessing
import tempfile
import time
import warnings
from dataclasses import dataclass

from unified_planning.engines import PlanGenerationResultStatus, ValidationResultStatus
from unified_planning.io import PDDLReader
from unified_planning.model import Problem
from unified_planning.shortcuts import OneshotPlanner, PlanValidator, get_environment

from planner.engines import PLANNERS
from planner.errors import PlannerError
from planner.facts import facts_only
from planner.writing import pddl_texts

__all__ = ["PlanResult", "PlanStep", "Status", "solve"]

"""The planners :func:`solve` can run."""


class Status(enum.Enum):
    """How a planning attempt ended."""

    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"
    TIMEOUT = "timeout"
    ERROR = "error"


@dataclass(frozen=True)
class PlanStep:
    """One action of a plan: its name and its arguments' names."""

    action: str
    arguments: tuple[str, ...]

    def __str__(self) -> str:
        return f"{self.action}({', '.join(self.arguments)})"


@dataclass(frozen=True)
class PlanResult:
    """A planner's answer: status, the plan's steps (when solved), time taken, a message."""

    status: Status
    planner: str
    steps: tuple[PlanStep, ...] = ()
    seconds: float = 0.0
    message: str = ""

    @property
    def solved(self) -> bool:
        """Whether a valid plan was found."""
        return self.status is Status.SOLVED


_STATUS = {
    PlanGenerationResultStatus.SOLVED_SATISFICING: Status.SOLVED,
    PlanGenerationResultStatus.SOLVED_OPTIMALLY: Status.SOLVED,
    PlanGenerationResultStatus.UNSOLVABLE_PROVEN: Status.UNSOLVABLE,
    PlanGenerationResultStatus.UNSOLVABLE_INCOMPLETELY: Status.UNSOLVABLE,
    PlanGenerationResultStatus.TIMEOUT: Status.TIMEOUT,
}


def _solve_here(problem: Problem, planner: str, timeout: float | None) -> tuple[Status, tuple, str]:
    """Solve in this process; (status, steps, message), the plan validated."""
    get_environment().credits_stream = None
    # Fast Downward's driver writes its translation (output.sas) into the working
    # directory: two planners in one folder (a process pool) would read each
    # other's. Each solve runs in a directory of its own.
    with (
        tempfile.TemporaryDirectory(prefix="playpen-plan-") as scratch,
        contextlib.chdir(scratch),
        warnings.catch_warnings(),
    ):
        warnings.filterwarnings("ignore", message=".*does not support timeout.*")
        with OneshotPlanner(name=planner) as engine:
            result = engine.solve(problem, timeout=timeout)
    status = _STATUS.get(result.status, Status.ERROR)
    if status is not Status.SOLVED:
        message = "" if status is not Status.ERROR else f"planner said {result.status.name}"
        return status, (), message
    with PlanValidator(problem_kind=problem.kind) as validator:
        check = validator.validate(problem, result.plan)
    if check.status is not ValidationResultStatus.VALID:
        return Status.ERROR, (), f"the planner's plan does not validate ({check.status.name})"
    steps = tuple(
        PlanStep(a.action.name, tuple(str(p) for p in a.actual_parameters))
        for a in result.plan.actions
    )
    return Status.SOLVED, steps, ""


def _child(domain: str, task: str, planner: str, conn) -> None:
    try:
        problem = facts_only(PDDLReader().parse_problem_string(domain, task))
        status, steps, message = _solve_here(problem, planner, None)
        conn.send((status.value, steps, message))
    except Exception as err:  # reported to the parent as an error status
        conn.send((Status.ERROR.value, (), f"{type(err).__name__}: {err}"))
    finally:
        conn.close()


def solve(problem: Problem, planner: str = "fast-downward", timeout: float = 10.0) -> PlanResult:
    """Solve ``problem`` with ``planner`` within ``timeout`` seconds (see the module doc)."""
    if planner not in PLANNERS:
        raise PlannerError(f"planner: expected one of {', '.join(PLANNERS)}, got {planner!r}")
    if not timeout > 0:
        raise PlannerError(f"timeout: expected a positive number of seconds, got {timeout}")
    start = time.perf_counter()
    if planner == "fast-downward":
        try:
            status, steps, message = _solve_here(problem, planner, timeout)
        except Exception as err:  # a planner crash is a result, not a traceback
            status, steps, message = Status.ERROR, (), f"{type(err).__name__}: {err}"
        return PlanResult(status, planner, steps, time.perf_counter() - start, message)
    # the child reads the problem back from PDDL: a pickled problem keeps a foreign
    # environment, which the validator refuses
    texts = pddl_texts(problem)
    context = multiprocessing.get_context("spawn")
    receive, send = context.Pipe(duplex=False)
    child = context.Process(target=_child, args=(*texts, planner, send), daemon=True)
    child.start()
    send.close()
    if receive.poll(timeout):
        try:
            value, steps, message = receive.recv()
        except EOFError:
            value, steps, message = Status.ERROR.value, (), "the planner's process died"
        child.join()
        status = Status(value)
    else:
        child.terminate()
        child.join()
        status, steps, message = Status.TIMEOUT, (), ""
    return PlanResult(status, planner, tuple(steps), time.perf_counter() - start, message)
