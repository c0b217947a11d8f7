"""The default run, end to end: its laws learned, run, judged, drawn and reported.

Evaluation episodes are shortened to 2 simulated minutes to keep the suite
fast (the benchmark runs the paper's 5). The findings checked are those the
10-seed benchmark shows to hold on nearly every seed; the push law is
checked as learned and run, not as accepted (see README, "Evaluation").
"""

from __future__ import annotations

import json

import pytest

from playpen.config import apply_overrides
from playpen.evaluate import evaluate_run, read_evaluation
from playpen.findings import paper_findings
from playpen.learn import learn_run
from playpen.report import GRAPH_FILES, write_report
from playpen.rundir import RunDir


@pytest.fixture(scope="module")
def evaluated(default_run, tmp_path_factory):
    config, trace, grounded = default_run
    config = apply_overrides(config, ["evaluate.minutes=2"])
    run = RunDir(tmp_path_factory.mktemp("evaluated") / "run")
    run.prepare()
    run.write_config(config)
    run.write_trace(trace)
    run.write_perception(grounded.grid, grounded.models)
    laws = learn_run(run).laws
    results = evaluate_run(run, workers=2)
    return run, config, laws, results


def test_every_candidate_is_run_and_judged(evaluated):
    run, _, laws, results = evaluated
    assert [r.law for r in results] == [law.id for law in laws]
    data = json.loads(run.file("evaluation.json").read_text())
    assert data["schema"] == 1
    for law in laws:
        figures = data["laws"][law.id]
        assert set(figures) >= {"precision", "recall", "f_measure", "applicability", "accepted"}
        assert figures["frames"] == 1200
    assert read_evaluation(run) == {r.law: r for r in results}


def test_the_turning_and_approach_laws_pass_their_runs_and_chain(evaluated):
    _, _, laws, results = evaluated
    found = paper_findings(laws, {r.law: r.accepted for r in results})
    for finding in (
        "mean-index up by turning",
        "mean-index down by turning",
        "min-distance down by driving",
        "no min-distance up",
        "no object-heading law",
        "approach law calls both turning laws",
    ):
        assert found[finding], finding
    by_id = {r.law: r for r in results}
    # the self-model works whenever it is run
    assert by_id["robot-heading-angle:up"].f_measure > 0.95
    assert by_id["robot-position:direction[robot-heading]"].f_measure > 0.95


def test_the_push_law_is_run_in_contact(evaluated):
    _, _, _, results = evaluated
    push = {r.law: r for r in results}["object-position:direction[robot-heading]"]
    # back-chaining brings the robot into contact, and pushing then moves the object
    assert push.applicability > 0.05
    assert push.ran > 0
    assert push.precision > 0.3


def test_the_report_and_graph_are_written(evaluated):
    run, config, laws, results = evaluated
    path = write_report(run, config, laws, {r.law: r for r in results})
    text = path.read_text()
    assert "## Candidate laws and their evaluation" in text
    assert text.count("\n| `") == len(laws)  # one table row per candidate
    for name in GRAPH_FILES:
        assert run.file(name).stat().st_size > 0
    assert "law0 -> law" in run.file("dependency.dot").read_text()
