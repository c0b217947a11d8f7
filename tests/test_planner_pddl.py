"""The law domain as PDDL: deterministic text that other tools read back and solve."""

from __future__ import annotations

import os
import subprocess
import sys

from pddl.parser.domain import DomainParser
from pddl.parser.problem import ProblemParser
from unified_planning.io import PDDLReader, PDDLWriter

from planner.compile import law_domain
from planner.solve import Status, solve
from tests.support import CHAIN as LAWS
from tests.support import chain_pddl

_texts = chain_pddl


def _body(text: str) -> list[str]:
    """The PDDL's lines but those naming the domain and problem."""
    return [line for line in text.splitlines() if "(define" not in line and "(:domain" not in line]


def test_the_pddl_is_the_same_text_every_time():
    assert _texts() == _texts()
    # and in another process, whose string hashes (set orders) differ
    script = "from tests.support import chain_pddl; print(repr(chain_pddl()))"
    other = subprocess.run(
        [sys.executable, "-c", script],
        capture_output=True,
        text=True,
        check=True,
        env={**os.environ, "PYTHONHASHSEED": "12345"},
    )
    assert other.stdout.strip() == repr(_texts())


def test_the_pddl_reads_back_into_an_equivalent_problem_that_solves_the_same():
    domain_text, problem_text = _texts()
    again = PDDLReader().parse_problem_string(domain_text, problem_text)
    assert sorted(a.name for a in again.actions) == sorted(
        a.name for a in law_domain(LAWS).base.actions
    )
    # the same text again (but the names unified-planning derives), and the same plan
    writer = PDDLWriter(again)
    assert _body(writer.get_domain()) == _body(domain_text)
    assert _body(writer.get_problem()) == _body(problem_text)
    for planner in ("fast-downward", "pyperplan"):
        result = solve(again, planner=planner)
        assert result.status is Status.SOLVED
        assert [s.action for s in result.steps] == [
            "mean-index-down",
            "min-distance-down",
            "object-position-direction-robot-heading",
        ]


def test_an_independent_parser_reads_the_pddl():
    domain_text, problem_text = _texts()
    domain = DomainParser()(domain_text)
    problem = ProblemParser()(problem_text)
    assert {a.name for a in domain.actions} >= {"min-distance-down", "mean-index-up"}
    assert len(problem.objects) == 7  # 5 mean-index regions, 2 min-distance regions
    assert not domain.constants
