"""Solving with Fast Downward and pyperplan: the statuses a caller must handle."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from unified_planning.shortcuts import (
    BoolType,
    Fluent,
)

from planner.errors import PlannerError
from planner.solve import PlanStep, Status, solve
from tests.support import corridor


@pytest.mark.parametrize("planner", ["fast-downward", "pyperplan"])
def test_a_solvable_problem_gets_a_validated_plan(planner):
    result = solve(corridor(4, 3), planner=planner)
    assert result.status is Status.SOLVED
    assert result.solved
    assert result.steps == tuple(PlanStep("move", (f"c{i}", f"c{i + 1}")) for i in range(3))
    assert str(result.steps[0]) == "move(c0, c1)"


@pytest.mark.parametrize("planner", ["fast-downward", "pyperplan"])
def test_a_broken_corridor_is_unsolvable(planner):
    result = solve(corridor(6, 5, linked=False), planner=planner)
    assert result.status is Status.UNSOLVABLE
    assert result.steps == ()


@pytest.mark.parametrize("planner", ["fast-downward", "pyperplan"])
def test_running_out_of_time_is_a_timeout(planner):
    result = solve(corridor(4, 3), planner=planner, timeout=0.005)
    assert result.status is Status.TIMEOUT


def test_bad_arguments_are_named():
    with pytest.raises(PlannerError, match="planner: expected one of fast-downward, pyperplan"):
        solve(corridor(2, 1), planner="lama")
    with pytest.raises(PlannerError, match="timeout"):
        solve(corridor(2, 1), timeout=0)


def test_fast_downward_runs_outside_the_working_directory(tmp_path, monkeypatch):
    # its driver writes output.sas into the working directory while it runs: two
    # planners in one folder (a process pool of pushes) read each other's
    import subprocess

    seen = []
    popen = subprocess.Popen

    def spy(*args, **kwargs):
        if "fast-downward" in " ".join(map(str, args[0])):
            seen.append(kwargs.get("cwd") or os.getcwd())
        return popen(*args, **kwargs)

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(subprocess, "Popen", spy)
    assert solve(corridor(4, 3)).status is Status.SOLVED
    assert seen
    assert all(Path(where).resolve() != tmp_path.resolve() for where in seen)
    assert list(tmp_path.iterdir()) == []


def test_a_problem_read_as_its_true_facts_plans_the_same_and_refuses_a_true_default():
    from planner.facts import facts_only

    problem = corridor(5, 4)
    facts = facts_only(problem)
    assert set(facts.initial_values) == set(problem.explicit_initial_values)
    assert len(problem.initial_values) > len(facts.initial_values)  # every false grounding
    assert solve(facts).steps == solve(problem).steps
    lit = Fluent("lit", BoolType())
    problem.add_fluent(lit, default_initial_value=True)
    with pytest.raises(PlannerError, match="fluent 'lit' does not default to false"):
        facts_only(problem)
