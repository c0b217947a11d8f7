"""The run's report: rendered in headless Chromium, it shows its tables and pictures.

The browser is Debian's ``chromium``; when it is absent and the tests run as
root (as CI does) it is installed here with apt-get, once per session.
"""

from __future__ import annotations

import html
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from playpen.pushes import push_demos
from playpen.records import read_laws
from playpen.report.write import feature_thresholds, write_report
from playpen.rundir import RunDir
from tests.support import run_cli

_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--hide-scrollbars",
)

# Reads the page as a reader sees it, after it has loaded, into a <pre> the test parses.
_PROBE = """<script>
window.addEventListener("load", () => {
  const seen = {
    headings: [...document.querySelectorAll("h2")].map(h => h.textContent.trim()),
    images: [...document.images].map(i => ({alt: i.alt, width: i.naturalWidth,
                                           height: i.naturalHeight, complete: i.complete})),
    tables: [...document.querySelectorAll("table")].map(t => ({
      head: [...t.rows[0].cells].map(c => c.textContent.trim()),
      rows: t.rows.length - 1,
      visible: t.getBoundingClientRect().height > 0})),
  };
  const out = document.createElement("pre");
  out.id = "probe";
  out.textContent = JSON.stringify(seen);
  document.body.appendChild(out);
});
</script>"""


@pytest.fixture(scope="session")
def chromium() -> str:
    """Debian's Chromium, installed with apt-get when absent (as root)."""
    found = shutil.which("chromium")
    if found is None and hasattr(os, "geteuid") and os.geteuid() == 0:
        env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
        subprocess.run(["apt-get", "update", "-qq"], check=True, env=env)
        subprocess.run(
            ["apt-get", "install", "-y", "-qq", "--no-install-recommends", "chromium"],
            check=True,
            env=env,
        )
        found = shutil.which("chromium")
    if found is None:
        pytest.fail("the report test needs Debian's chromium: apt-get install chromium (as root)")
    return found


def _browse(chromium: str, page: Path, work: Path, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [
            chromium,
            *_FLAGS,
            f"--user-data-dir={work / 'profile'}",
            "--virtual-time-budget=10000",
            *extra,
            page.as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    )


@pytest.fixture(scope="module")
def reported(default_evaluated, tmp_path_factory):
    """A copy of the default run with the bin's push demo, reported."""
    source, config, laws, results = default_evaluated
    run = RunDir(tmp_path_factory.mktemp("report") / "run")
    shutil.copytree(source.path, run.path, ignore=shutil.ignore_patterns("push-*"))
    (demo,) = push_demos(run, names=["bin"])  # the record and its animation, as `playpen run`
    evaluation = {r.law: r for r in results}
    _markdown, page = write_report(run, config, laws, evaluation)
    return run, config, laws, demo, page


def _evaluation(run):
    from playpen.records import read_evaluation

    return read_evaluation(run)


def test_the_page_needs_nothing_beside_it(reported):
    page = reported[-1].read_text()
    sources = re.findall(r'src="([^"]*)"', page)
    assert sources, "the report shows no pictures"
    assert all(s.startswith("data:image/") for s in sources), sources
    assert "<link" not in page
    assert "<script" not in page


def test_chromium_shows_the_tables_and_pictures(reported, chromium, tmp_path):
    run, config, laws, demo, page = reported
    probe = tmp_path / "probe.html"
    probe.write_text(page.read_text().replace("</body>", _PROBE + "\n</body>"))
    dom = _browse(chromium, probe, tmp_path, "--dump-dom").stdout
    found = re.search(r'<pre id="probe">(.*?)</pre>', dom, re.S)
    assert found, "the page did not finish loading in Chromium"
    seen = json.loads(html.unescape(found.group(1)))

    for heading in (
        "The paper's findings in this run",
        "Accepted control laws",
        "Candidate laws and their evaluation",
        "Dependency graph",
        "Thresholds of significant change",
        "The exploration",
        "Push demos",
        "The experiment's config",
    ):
        assert heading in seen["headings"], heading
    tables = {tuple(t["head"][:2]): t for t in seen["tables"]}
    figure4 = tables[("property", "dim")]
    refined = sum(evaluation.first is not None for evaluation in _evaluation(run).values())
    assert figure4["rows"] == len(laws) + refined  # a refined law shows its first run too
    assert figure4["visible"]
    thresholds = tables[("feature", "dim")]
    assert thresholds["rows"] == len(feature_thresholds(config, run.read_trace()))
    assert tables[("object", "goal")]["rows"] == 1  # the bin's demo
    images = {image["alt"]: image for image in seen["images"]}
    for alt in (
        "dependency graph of the accepted laws",
        "|change| histograms with the thresholds marked",
        "the exploration from above, episode by episode",
        "push demo: the bin",
    ):
        assert images[alt]["complete"], alt
        assert images[alt]["width"] > 200, (alt, images[alt])
    from PIL import Image

    with Image.open(demo.gif) as gif:
        assert gif.n_frames > 1  # an animation, not a still


def test_chromium_draws_a_page_that_is_not_blank(reported, chromium, tmp_path):
    page = reported[-1]
    shot = tmp_path / "report.png"
    _browse(chromium, page, tmp_path, f"--screenshot={shot}", "--window-size=1200,2400")
    pixels = np.asarray(Image.open(shot).convert("L"), dtype=float)
    assert pixels.shape == (2400, 1200)
    dark = (pixels < 128).mean()
    assert 0.01 < dark < 0.5, dark  # text and pictures on a light page


def test_the_thresholds_shown_are_the_ones_the_laws_use(reported):
    run, config, _, _, _ = reported
    found = feature_thresholds(config, run.read_trace())
    for law in read_laws(run):  # as mined from the exploration (refined laws read theirs anew)
        assert found[law.property].value == pytest.approx(law.epsilon), law.id
    text = run.file("report.md").read_text()
    for name, threshold in found.items():
        assert f"| `{name}` |" in text
        assert f"{threshold.value:.4g}" in text


def test_report_rebuilds_the_page_from_the_run_files(reported, capsys):
    run = reported[0]
    run.file(RunDir.REPORT_HTML).unlink()
    code, out, err = run_cli(capsys, "report", str(run.path))
    assert code == 0, err
    assert run.has(RunDir.REPORT_HTML)
    assert "report.html" in out


def test_a_damaged_demo_record_is_named_not_rewritten(reported, capsys):
    run = reported[0]
    record = run.file("demo-bin.json")
    good = record.read_text()
    try:
        for damage in ("{not json", json.dumps({**json.loads(good), "schema": 99})):
            record.write_text(damage)
            code, _, err = run_cli(capsys, "report", str(run.path))
            assert code == 4, err
            assert "demo-bin.json" in err
            assert err.count("\n") == 1
            assert record.read_text() == damage
    finally:
        record.write_text(good)
