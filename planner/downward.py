"""Fast Downward in its two parts: translate a PDDL task once, search it from many states.

Fast Downward's driver (what unified-planning runs) translates the PDDL
problem into a finite-domain (SAS) task and then searches it. On the pose
problem of a default run the translation takes about 0.26 s and the search
0.03 s, and a push replans a dozen times on problems that differ only in
where they start. So the two parts are run here on their own:

- :func:`translate` runs the translator (``python -m fast_downward.translate``,
  the package unified-planning's Fast Downward installs) on domain and
  problem texts and returns the :class:`SasTask`.
- :meth:`SasTask.starting_at` writes the same task with another initial
  state, given the start's true facts, or says it cannot: the translator
  keeps only what is reachable from the problem's own start, so a start
  with a fact the task has no value for, or without a fact the task took to
  be always true, needs a translation of its own.
- :func:`search` runs the search binary on a task's text with the search of
  the ``lama-first`` alias, read from Fast Downward's own driver: the search
  unified-planning's Fast Downward runs by default.

Facts are named as in the task: ``Atom object-at(c-p0-p0)`` is the fact
``("object-at", "c-p0-p0")``.
"""

from __future__ import annotations

import functools
import importlib.resources
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from planner.errors import PlannerError

__all__ = ["SasTask", "SearchOutcome", "search", "search_options", "translate"]

_ALIAS = "lama-first"
_UNSOLVABLE = (10, 11, 12)  # translate unsolvable, search unsolvable, unsolved incomplete
_OUT_OF_TIME = (21, 23)

Fact = tuple[str, ...]


def _downward_root() -> Path:
    return Path(str(importlib.resources.files("up_fast_downward") / "downward"))


@functools.cache
def search_options() -> tuple[str, ...]:
    """The search arguments of Fast Downward's ``lama-first`` alias, from its driver."""
    root = str(_downward_root())
    sys.path.insert(0, root)
    try:
        from driver.aliases import ALIASES  # type: ignore[import-not-found]
    finally:
        sys.path.remove(root)
    return tuple(ALIASES[_ALIAS])


def _fact_of(value: str) -> Fact | None:
    """The fact a variable's value names (``Atom f(a, b)``), None for any other value."""
    if not value.startswith("Atom "):
        return None
    body = value[len("Atom ") :]
    name, _, rest = body.partition("(")
    args = rest.rstrip(")")
    return (name, *(a.strip() for a in args.split(",") if a.strip()))


@dataclass(frozen=True, eq=False)
class SasTask:
    """A translated task: its text around the initial state, and each variable's values.

    ``values[v]`` lists variable ``v``'s values as the task names them
    (``Atom f(a)``, ``NegatedAtom f(a)``, ``<none of those>``); ``start`` is the
    set of facts of the start it was translated from.
    """

    head: str
    tail: str
    values: tuple[tuple[str, ...], ...]
    start: frozenset[Fact]

    @classmethod
    def parse(cls, text: str, start: frozenset[Fact]) -> SasTask:
        """The task of a translator's output ``text``, translated from ``start``."""
        lines = text.split("\n")
        try:
            begin, end = lines.index("begin_state"), lines.index("end_state")
        except ValueError:
            raise PlannerError("translated task: no initial state section") from None
        values = []
        k = 0
        while k < begin:
            if lines[k] == "begin_variable":
                count = int(lines[k + 3])
                values.append(tuple(lines[k + 4 : k + 4 + count]))
                k += 4 + count
            else:
                k += 1
        return cls(
            head="\n".join(lines[: begin + 1]),
            tail="\n".join(lines[end:]),
            values=tuple(values),
            start=start,
        )

    @functools.cached_property
    def _facts(self) -> frozenset[Fact]:
        return frozenset(
            fact for vals in self.values for v in vals if (fact := _fact_of(v)) is not None
        )

    def starting_at(self, facts: frozenset[Fact]) -> str | None:
        """The task's text with the initial state of the true ``facts`` (the start's
        changing facts; static ones may be included), or None when the task cannot
        start there (module docstring)."""
        known = self._facts
        # facts of the translated start the task has no variable for were taken to be
        # always true (or static): the new start must have them too
        if not all(fact in facts for fact in self.start - known):
            return None
        # a changing fact of the new start that the task dropped was unreachable
        if not all(fact in known for fact in facts - self.start):
            return None
        state = []
        for vals in self.values:
            chosen = None
            for index, value in enumerate(vals):
                fact = _fact_of(value)
                if fact is not None and fact in facts:
                    chosen = index
                    break
            if chosen is None:
                fallback = [
                    i
                    for i, v in enumerate(vals)
                    if v == "<none of those>"
                    or (v.startswith("NegatedAtom ") and _fact_of("Atom " + v[12:]) not in facts)
                ]
                if len(fallback) != 1:
                    return None
                chosen = fallback[0]
            state.append(str(chosen))
        return "\n".join((self.head, *state, self.tail))


def translate(domain: str, problem: str, start: frozenset[Fact], timeout: float) -> SasTask | str:
    """Translate the PDDL ``domain`` and ``problem`` texts (whose start's true facts are
    ``start``): the task, or ``"timeout"`` / an error message."""
    with tempfile.TemporaryDirectory(prefix="playpen-translate-") as scratch:
        folder = Path(scratch)
        (folder / "domain.pddl").write_text(domain)
        (folder / "problem.pddl").write_text(problem)
        command = [
            sys.executable,
            "-m",
            "fast_downward.translate",
            "domain.pddl",
            "problem.pddl",
            "--sas-file",
            "task.sas",
        ]
        try:
            done = subprocess.run(
                command, cwd=folder, capture_output=True, text=True, timeout=timeout
            )
        except subprocess.TimeoutExpired:
            return "timeout"
        if done.returncode in _OUT_OF_TIME:
            return "timeout"
        if done.returncode != 0:
            lines = (done.stderr or done.stdout).strip().splitlines()
            return f"the translator exited {done.returncode}: {lines[-1] if lines else ''}"
        return SasTask.parse((folder / "task.sas").read_text(), start)


@dataclass(frozen=True)
class SearchOutcome:
    """How a search ended: ``solved`` (with ``steps``: action and argument names),
    ``unsolvable``, ``timeout`` or ``error`` (with ``message``), the values of
    :class:`planner.solve.Status`."""

    status: str
    steps: tuple[tuple[str, tuple[str, ...]], ...] = ()
    message: str = ""


def search(task: str, timeout: float) -> SearchOutcome:
    """Search the translated ``task`` text with ``lama-first``'s search (module docstring)."""
    binary = _downward_root() / "builds" / "release" / "bin" / "downward"
    with tempfile.TemporaryDirectory(prefix="playpen-search-") as scratch:
        plan_file = Path(scratch) / "plan"
        command = [str(binary), *search_options(), "--internal-plan-file", str(plan_file)]
        try:
            done = subprocess.run(
                command, input=task, cwd=scratch, capture_output=True, text=True, timeout=timeout
            )
        except subprocess.TimeoutExpired:
            return SearchOutcome("timeout")
        if done.returncode in _UNSOLVABLE:
            return SearchOutcome("unsolvable")
        if done.returncode in _OUT_OF_TIME:
            return SearchOutcome("timeout")
        if done.returncode != 0 or not plan_file.exists():
            lines = (done.stderr or done.stdout).strip().splitlines()
            message = f"the search exited {done.returncode}: {lines[-1] if lines else ''}"
            return SearchOutcome("error", message=message)
        steps = []
        for line in plan_file.read_text().splitlines():
            line = line.strip()
            if not line or line.startswith(";"):
                continue
            name, *args = line.strip("()").split()
            steps.append((name, tuple(args)))
        return SearchOutcome("solved", tuple(steps))
