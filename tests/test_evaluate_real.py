"""The default run, end to end: its laws learned, run, judged, drawn and reported.

The run is the default experiment with the default evaluation (sequential
episodes, one refinement round), made once per session (``default_evaluated``
in conftest). The findings checked are the paper's, which the benchmark
(``benchmarks/bench_evaluate.py``) shows to hold on most seeds, seed 0 among
them; the other checks are ones that must hold on any seed.
"""

from __future__ import annotations

import json
import math

import pytest

from learner.evidence import Verdict
from playpen.records import read_evaluation, read_laws
from playpen.report.findings import FINDINGS, paper_findings
from playpen.report.write import write_report
from playpen.rundir import RunDir
from playpen.stages.episode import is_new_law


@pytest.fixture(scope="module")
def evaluated(default_evaluated):
    return default_evaluated


def test_every_candidate_is_run_and_judged(evaluated):
    run, _, laws, results = evaluated
    assert [r.law for r in results] == [law.id for law in laws]
    data = json.loads(run.file("evaluation.json").read_text())
    assert data["schema"] == 3
    config = run.read_config()
    cap = round(config.evaluate.max_minutes * 60 * config.rate_hz)
    for law in laws:
        figures = data["laws"][law.id]
        assert set(figures) >= {"precision", "recall", "f_measure", "applicability", "verdict"}
        assert 0 < figures["frames"] <= cap
        assert figures["protocol"] == "sequential"
    assert read_evaluation(run) == {r.law: r for r in results}


def test_every_verdict_is_backed_by_its_runs_or_left_undecided(evaluated):
    run, _, _, results = evaluated
    spec = run.read_config().evaluate
    for result in results:
        judged, counts = result.intervals(), result.counts  # the intervals that judged it
        f, a = judged["f_measure"], judged["applicability"]
        if result.verdict is Verdict.UNDECIDED:
            assert counts.runs < spec.min_runs
            continue
        if result.decided and result.accepted:  # the evidence, not the clock, decided
            assert counts.runs >= spec.min_runs
            assert f.low >= spec.min_f_measure
            assert a.low >= spec.min_applicability
        elif result.decided:
            assert f.high < spec.min_f_measure or a.high < spec.min_applicability
        else:  # judged at the cap by its point estimates
            assert result.marginal
            assert counts.runs >= spec.min_runs
            assert result.frames == round(spec.max_minutes * 60 * run.read_config().rate_hz)
        if result.accepted:
            assert f.estimate >= spec.min_f_measure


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


def test_a_refined_law_is_a_new_law_and_keeps_its_first_evaluation(evaluated):
    run, _, laws, results = evaluated
    first_laws = {law.id: law for law in read_laws(run)}
    for result in results:
        if result.refined is None:
            assert result.first is None
            continue
        assert result.first is not None
        assert result.first.verdict is Verdict.DISCARDED
        assert result.refined in laws
        old = first_laws[result.law]
        assert is_new_law(old, result.refined, {})  # (refine itself weighs moves by eps)


def test_the_push_law_is_bounded_to_contact_and_a_bearing_ahead(evaluated):
    _, _, laws, _ = evaluated
    push = next(law for law in laws if law.id == "object-position:direction[robot-heading]")
    bounds = {(atom.variable, atom.op): atom.threshold for atom in push.context}
    # contact: the laser's nearest object ray within about the robot's radius
    assert bounds[("min-distance", "<=")] < 0.3
    # any bearing bound keeps the object ahead, inside the field of view
    low = bounds.get(("mean-index", ">="), -math.pi / 2)
    high = bounds.get(("mean-index", "<="), math.pi / 2)
    assert -math.pi / 2 <= low < 0 < high <= math.pi / 2


def test_the_report_and_graph_are_written(evaluated):
    run, config, laws, results = evaluated
    path, page = write_report(run, config, laws, {r.law: r for r in results})
    text = path.read_text()
    assert "## Candidate laws and their evaluation" in text
    table = text.split("## Candidate laws and their evaluation")[1].split("\n## ")[0]
    # one table row per candidate, and one more for each refined law's first evaluation
    refined = sum(r.first is not None for r in results)
    assert table.count("\n| `") == len(laws) + refined
    assert "<table>" in page.read_text()
    for name in RunDir.GRAPH:
        assert run.file(name).stat().st_size > 0
    assert "law0 -> law" in run.file("dependency.dot").read_text()


def test_the_docs_law_tables_are_seed_0s(evaluated):
    # the README's table of seed 0's laws as evaluated (F with its interval) and the
    # guide's as mined (train F): each row's bounds and figures are the run's, rounded
    # as written; a table left behind by a change of the laws fails here
    from pathlib import Path

    run, _, laws, results = evaluated
    root = Path(__file__).resolve().parents[1]
    judged = {r.law: r for r in results}

    def evaluated_f(law_id: str) -> list[float]:
        interval = judged[law_id].f_interval
        return [interval.estimate, interval.low, interval.high]

    mined = {law.id: law for law in read_laws(run)}
    tables = (
        (root / "README.md", "| law | context | result | F evaluated |", laws, evaluated_f),
        (
            root / "docs" / "guide" / "running.md",
            "| law | context | result | train F |",
            mined.values(),
            lambda law_id: [mined[law_id].train.f_measure],
        ),
    )
    for page, header, shown, figures in tables:
        by_id = {law.id: law for law in shown}
        rows = _table_rows(page.read_text(), header)
        assert len(rows) >= 6, f"{page.name}: no law table under {header!r}"
        for ids, context, written in rows:
            for law_id in ids:
                bounds = sorted(round(float(a.threshold), 2) for a in by_id[law_id].context)
                assert context == bounds, f"{page.name}, {law_id}: context {context}"
                assert written == [round(v, 2) for v in figures(law_id)], (
                    f"{page.name}, {law_id}: F {written}"
                )


def _table_rows(text: str, header: str) -> list[tuple[list[str], list[float], list[float]]]:
    """A markdown table of laws under ``header``: per row the law ids it names (a row of
    ``law up`` / ``down`` names two), the numbers of its context, sorted, and those of
    its last column."""
    import re

    number = re.compile("[\N{MINUS SIGN}-]?\\d+\\.\\d+")
    table = text.split(header, 1)[1].split("\n\n", 1)[0]
    rows = []
    for line in table.splitlines():
        if not line.startswith("| `"):
            continue
        name, context, _, last = (cell.strip() for cell in line.strip("|").split("|"))
        named = re.findall(r"`([^`]+)`", name)
        feature, label = named[0].rsplit(" ", 1)
        ids = [f"{feature}:{label}"] + [f"{feature}:{other}" for other in named[1:]]
        bounds = sorted(_signed(n) for n in number.findall(context))
        rows.append((ids, bounds, [float(n) for n in number.findall(last)]))
    return rows


def _signed(text: str) -> float:
    """A number as the docs write it, with a minus sign for a negative one."""
    return float(text.replace("\N{MINUS SIGN}", "-"))
