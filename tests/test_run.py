"""`playpen run`: the whole experiment in one command, continued where it stopped."""

from __future__ import annotations

import json

from playpen.rundir import RunDir
from tests.support import run_cli

SHORT = [
    "--set",
    "explore.episodes=2",
    "--set",
    "explore.minutes=0.5",
    "--set",
    "evaluate.max_minutes=0.3",
    "--set",
    "evaluate.turn_seconds=9",
    "--workers",
    "2",
]


def test_run_does_every_stage_then_continues_from_what_is_there(capsys, tmp_path):
    out = tmp_path / "run"
    code, text, err = run_cli(capsys, "run", "--out", str(out), *SHORT)
    assert code == 0, err
    run = RunDir(out)
    for name in (
        "config.toml",
        "trace.npz",
        "laws.json",
        "evaluation.json",
        "report.md",
        "report.html",
        "timings.json",
    ):
        assert run.has(name), name
    timings = json.loads(run.file("timings.json").read_text())
    assert timings["schema"] == 1
    assert {"explore", "ground", "learn", "evaluate", "report"} <= set(timings["stages"])
    assert "## Timings" in run.file("report.md").read_text()
    assert "stage times: explore" in text
    stamps = {p.name: p.stat().st_mtime for p in out.iterdir()}
    code, text, err = run_cli(capsys, "run", "--out", str(out), *SHORT)
    assert code == 0, err
    for stage in ("learn", "evaluate", "graph", "report"):
        assert f"{stage}: up to date" in text, stage
    assert "trace.npz is up to date" in text
    # nothing that was there was written again
    for path in out.iterdir():
        if path.name in stamps:
            assert path.stat().st_mtime == stamps[path.name], path.name


def test_run_refuses_a_folder_with_another_config(capsys, tmp_path):
    out = tmp_path / "run"
    run_cli(capsys, "explore", "--out", str(out), *SHORT)
    code, _, err = run_cli(capsys, "run", "--out", str(out), *SHORT, "--set", "seed=3")
    assert code == 2
    assert "another config" in err
