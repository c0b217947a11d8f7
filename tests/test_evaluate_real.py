"""The default run, end to end: its laws learned, run, judged, drawn and reported.

The run is the default experiment with the default evaluation (5-minute
episodes, one refinement round), made once per session (``default_evaluated``
in conftest). The findings checked are the paper's, all of which the 10-seed
benchmark shows to hold on 9 seeds of 10, seed 0 among them.
"""

from __future__ import annotations

import json

import pytest

from playpen.evaluate import read_evaluation
from playpen.findings import FINDINGS, paper_findings
from playpen.report import GRAPH_FILES, write_report


@pytest.fixture(scope="module")
def evaluated(default_evaluated):
    return default_evaluated


def test_every_candidate_is_run_and_judged(evaluated):
    run, _, laws, results = evaluated
    assert [r.law for r in results] == [law.id for law in laws]
    data = json.loads(run.file("evaluation.json").read_text())
    assert data["schema"] == 2
    for law in laws:
        figures = data["laws"][law.id]
        assert set(figures) >= {"precision", "recall", "f_measure", "applicability", "accepted"}
        assert figures["frames"] == 3000
    assert read_evaluation(run) == {r.law: r for r in results}


def test_the_paper_s_findings_hold(evaluated):
    _, _, laws, results = evaluated
    found = paper_findings(laws, {r.law: r.accepted for r in results})
    assert set(found) == set(FINDINGS)
    for finding, held in found.items():
        assert held, finding
    by_id = {r.law: r for r in results}
    # the self-model works whenever it is run
    assert by_id["robot-heading-angle:up"].f_measure > 0.95
    assert by_id["robot-position:direction[robot-heading]"].f_measure > 0.95


def test_the_push_law_was_refined_by_running_it(evaluated):
    _, _, laws, results = evaluated
    push = {r.law: r for r in results}["object-position:direction[robot-heading]"]
    # its first run failed where the object sat far to the side; learned again
    # with that experience it bounds the bearing, and a fresh episode accepts it
    assert push.refined is not None
    variables = {atom.variable for atom in push.refined.context}
    assert variables == {"min-distance", "mean-index"}
    assert push.accepted
    assert push.refined in laws


def test_the_report_and_graph_are_written(evaluated):
    run, config, laws, results = evaluated
    path, page = write_report(run, config, laws, {r.law: r for r in results})
    text = path.read_text()
    assert "## Candidate laws and their evaluation" in text
    table = text.split("## Candidate laws and their evaluation")[1].split("\n## ")[0]
    assert table.count("\n| `") == len(laws)  # one table row per candidate
    assert "<table>" in page.read_text()
    for name in GRAPH_FILES:
        assert run.file(name).stat().st_size > 0
    assert "law0 -> law" in run.file("dependency.dot").read_text()
