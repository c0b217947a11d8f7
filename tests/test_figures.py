"""Every headline figure has its raw result behind it.

Each line of the README's "Latest figures" and each row of the results
page's table cites the raw JSON a benchmark kept (``benchmarks/results/``,
:mod:`keep`); every number it quotes with a unit (%, s, ms, cm, x) must be
one of the figures in the files it cites, at the precision quoted (a
tolerance, "within 5 cm", is a label, not a figure; on the results page the
aim's column is not checked). A figure
typed in by hand, or left behind when a benchmark was run again, fails here.
"""

from __future__ import annotations

import importlib
import json
import math
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
RAW = re.compile(r"benchmarks/results/([\w.-]+\.json)")
QUOTED = re.compile(
    r"(?<!within )(?<![\w.-])(\d+(?:\.\d+)?)(?:-(\d+(?:\.\d+)?))? ?(%|ms\b|s\b|cm\b)"
)
"""A number quoted with its unit (a range: both ends); "within 5 cm" is a tolerance, not a
figure."""


def _numbers(value) -> list[float]:
    if isinstance(value, bool):
        return []
    if isinstance(value, int | float):
        return [float(value)] if math.isfinite(value) else []
    if isinstance(value, dict):
        return [n for item in value.values() for n in _numbers(item)]
    if isinstance(value, list):
        return [n for item in value for n in _numbers(item)]
    return []


def _matches(quoted: str, unit: str, figures: list[float]) -> bool:
    """Whether ``quoted`` (with ``unit``) is one of ``figures`` rounded as it is written."""
    value = float(quoted)
    places = len(quoted.partition(".")[2])
    half = 0.5 * 10.0**-places + 1e-9
    scales = {"%": (100.0, 1.0), "ms": (1000.0, 1.0), "cm": (100.0, 1.0)}.get(unit, (1.0,))
    return any(abs(f * scale - value) <= half for f in figures for scale in scales)


def _cited_lines() -> list[tuple[str, str]]:
    readme = (ROOT / "README.md").read_text()
    block = readme.split("## Latest figures", 1)[1].split("\n## ", 1)[0]
    lines = [("README.md", line) for line in block.splitlines() if line.startswith("- **")]
    results = (ROOT / "docs" / "results.md").read_text()
    table = results.split("## Latest figures", 1)[1].split("\n## ", 1)[0]
    rows = [line.split(" | ")[1] for line in table.splitlines() if line.startswith("| `bench_")]
    return lines + [("docs/results.md", row) for row in rows]


@pytest.mark.parametrize(("page", "line"), _cited_lines(), ids=lambda x: x[:60])
def test_a_headline_figure_is_in_the_raw_result_it_cites(page, line):
    cited = RAW.findall(line)
    assert cited, f"{page}: no raw result cited for: {line[:80]}"
    figures = []
    for name in cited:
        path = RESULTS / name
        assert path.is_file(), f"{page}: cites {name}, which is not in benchmarks/results/"
        figures += _numbers(json.loads(path.read_text())["figures"])
    for match in QUOTED.finditer(line):
        low, high, unit = match.groups()
        for quoted in (low, high):
            if quoted is not None:
                assert _matches(quoted, unit, figures), (
                    f"{page}: {quoted} {unit} is not among the figures of {', '.join(cited)}"
                )


def test_the_check_catches_a_figure_typed_in():
    assert _matches("98", "%", [0.975])
    assert not _matches("99", "%", [0.975])
    assert _matches("0.02", "s", [0.0199])
    assert not _matches("0.5", "s", [0.0199])


def _benchmark(name: str):
    """A script beside the benchmarks (``benchmarks/<name>.py``), imported as they import
    one another, with their folder on the path."""
    folder = str(ROOT / "benchmarks")
    if folder not in sys.path:
        sys.path.insert(0, folder)
    return importlib.import_module(name)


def test_the_headlines_are_written_from_the_cited_results():
    headlines = _benchmark("headlines")
    for path, text in headlines.pages().items():
        assert path.read_text() == text, (
            f"{path.relative_to(ROOT)} is stale against benchmarks/results/cited.toml: "
            "run `make results`"
        )


def test_a_headline_judges_its_aim_from_the_figures():
    # the same push benchmark's figures, one run's share below the aim: the verdict turns
    lines = _benchmark("figure_lines")
    result = json.loads((RESULTS / "bench_push-20261224T094650Z.json").read_text())
    assert lines.push([result]).met
    result["figures"]["runs"][1]["planner"]["within_0.05"] = 0.9
    judged = lines.push([result])
    assert not judged.met
    assert judged.misses == (f"{result['figures']['runs'][1]['seed']} within 5 cm",)
    assert "489 90 %" in judged.figures


def test_a_cited_file_of_another_benchmark_is_refused(tmp_path):
    headlines = _benchmark("headlines")
    cited = tmp_path / "cited.toml"
    cited.write_text('[bench_push]\nfiles = ["bench_run-20261224T064031Z.json"]\n')
    with pytest.raises(ValueError, match="is a result of bench_run, not bench_push"):
        headlines.rows(cited)
    cited.write_text("[bench_nothing]\nfiles = []\n")
    with pytest.raises(ValueError, match="no headline for bench_nothing"):
        headlines.rows(cited)
