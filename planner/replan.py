"""Plans for one push: its task grounded once, searched by Fast Downward from every replan.

A push replans whenever a step ends somewhere the plan did not expect, a
dozen times in a typical push, and every problem of one push names the same
cells, offsets and sectors with the same static facts: only the start
differs (:class:`planner.pose.PoseFacts`). :class:`Replanner` keeps the
finite-domain task of each set of objects and static facts it has met, and
for a new start only rewrites the task's initial state
(:meth:`planner.downward.SasTask.starting_at`) and runs Fast Downward's
search on it (:func:`planner.downward.search`, the ``lama-first`` search
unified-planning runs). The task is grounded here (:mod:`planner.sas`,
about 0.03 s) or, for a problem not of the form that needs, or with
``translator=True``, by Fast Downward's translator (about 0.26 s idle,
0.4-0.9 s with the machine busy pushing in two processes); a start the kept
task cannot begin at is grounded afresh. So that replans name the same
offsets, the robot's offsets of every problem of a goal reach as far as the
farthest start of that goal so far (the first plan's, from wherever the
robot stood, is usually the farthest): a replan from nearer the object is
planned with room to spare rather than on a smaller floor of its own. Each
run of turns in a plan is made the shortest to the same sector
(:func:`planner.lattice.shortest_turns`: the search counts steps greedily
and now and then turns six sectors one way where two the other way do),
and each plan is checked by replaying it on the problem's facts
(:mod:`planner.replay`).

``benchmarks/bench_push.py`` prints the planner's time per plan, first
plans and replans apart. ``planner = "pyperplan"`` solves each problem
through :func:`planner.solve.solve`, as before: it has no task to keep.
"""

from __future__ import annotations

import time

from planner.downward import Fact, SasTask, search, translate
from planner.errors import PlannerError
from planner.lattice import PoseState, shortest_turns
from planner.pose import PoseDomain, PoseFacts
from planner.replay import replay, schemas_of
from planner.sas import sas_task
from planner.solve import PlanResult, PlanStep, Status, solve
from planner.writing import pddl_texts

__all__ = ["Replanner"]


class Replanner:
    """Plans from state after state in one pose ``domain`` (module docstring).

    ``translations`` counts the tasks translated so far, ``reused`` the plans
    searched on a task translated before.
    """

    def __init__(
        self,
        domain: PoseDomain,
        planner: str = "fast-downward",
        timeout: float = 10.0,
        translator: bool = False,
    ):
        self.domain = domain
        self.translator = translator
        self.planner = planner
        self.timeout = timeout
        self.translations = 0
        self.reused = 0
        self._schemas = schemas_of(domain.actions)
        self._tasks: dict[tuple, SasTask] = {}
        self._reach: dict[tuple[float, float], float] = {}  # per goal: the farthest so far

    def plan(self, start: PoseState, goal: tuple[float, float]) -> PlanResult:
        """A plan from ``start`` to the object in ``goal``'s cell."""
        began = time.perf_counter()
        try:
            if self.planner != "fast-downward":
                facts = self.domain.facts(start, goal)
            else:
                # the offsets reach as far as any start of this goal's so far did, so a
                # replan from nearer the object names the same offsets as the first plan
                reach = self.domain.reach_of(start, self._reach.get(goal, 0.0))
                self._reach[goal] = reach
                facts = self.domain.facts(start, goal, reach)
        except PlannerError as err:
            return PlanResult(Status.UNSOLVABLE, self.planner, message=str(err))
        if self.planner != "fast-downward":
            return solve(self.domain.problem_of(facts), self.planner, self.timeout)
        status, steps, message = self._fast_downward(facts)
        return PlanResult(status, self.planner, steps, time.perf_counter() - began, message)

    def _fast_downward(self, facts: PoseFacts) -> tuple[Status, tuple[PlanStep, ...], str]:
        key = (facts.objects, facts.static, facts.goal)
        start: frozenset[Fact] = frozenset(facts.state)
        deadline = time.perf_counter() + self.timeout
        task = self._tasks.get(key)
        text = None if task is None else task.starting_at(start)
        if text is None:
            found = self._task(facts, start)
            self.translations += 1
            if isinstance(found, str):
                status = Status.TIMEOUT if found == "timeout" else Status.ERROR
                return status, (), "" if status is Status.TIMEOUT else found
            self._tasks[key] = found
            text = found.starting_at(start)
            if text is None:
                return Status.ERROR, (), "the translated task cannot start where it was made"
        else:
            self.reused += 1
        outcome = search(text, max(deadline - time.perf_counter(), 0.01))
        status = Status(outcome.status)  # the search's words are the statuses' values
        if status is not Status.SOLVED:
            return status, (), outcome.message
        steps = shortest_turns(outcome.steps, self._schemas.keys())
        failed = replay(self._schemas, (*facts.static, *facts.state), steps, facts.goal)
        if failed is not None:
            return Status.ERROR, (), f"the planner's plan does not replay: {failed}"
        return Status.SOLVED, tuple(PlanStep(name, args) for name, args in steps), ""

    def _task(self, facts: PoseFacts, start: frozenset[Fact]) -> SasTask | str:
        """The SAS task of ``facts``: grounded here (:mod:`planner.sas`), or by Fast
        Downward's translator when the problem is not of the form that needs
        (``translator``, or a refusal)."""
        if not self.translator:
            try:
                return sas_task(self._schemas, facts.static, facts.state, facts.goal)
            except PlannerError:
                pass
        domain_text, problem_text = pddl_texts(self.domain.problem_of(facts))
        return translate(domain_text, problem_text, start, self.timeout)
