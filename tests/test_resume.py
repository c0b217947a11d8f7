"""Interrupting an exploration loses only the episode in progress; rerunning finishes it."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from playpen.stages import explore
from tests.support import run_cli

SHORT = ["--set", "explore.episodes=3", "--set", "explore.minutes=0.4", "--workers", "1"]


def _arrays(path: Path) -> dict[str, np.ndarray]:
    with np.load(path) as data:
        return {key: data[key] for key in data.files}


def test_a_killed_exploration_continues_to_the_same_trace_and_laws(capsys, tmp_path, monkeypatch):
    killed, whole = tmp_path / "killed", tmp_path / "whole"
    command = [sys.executable, "-m", "playpen", "explore", "--out", str(killed), *SHORT]
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kept = killed / "episodes" / "episode-0.npz"
    deadline = time.monotonic() + 120
    while not kept.exists() and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert kept.exists(), "the first episode was never kept"
    os.kill(child.pid, signal.SIGKILL)  # harder than Ctrl-C: nothing gets to clean up
    child.wait()
    assert not (killed / "trace.npz").exists()
    done = len(list(kept.parent.glob("episode-*.npz")))
    ran = []
    real = explore.explore_one

    def counted(config, episode, progress=None):
        ran.append(episode)
        return real(config, episode, progress)

    monkeypatch.setattr(explore, "explore_one", counted)
    code, _, err = run_cli(capsys, "explore", "--out", str(killed), *SHORT)
    assert code == 0, err
    assert len(ran) == 3 - done  # the kept episodes were read back, not run again
    assert 0 not in ran
    assert not (killed / "episodes").exists()  # cleared once the trace holds them
    monkeypatch.undo()
    assert run_cli(capsys, "explore", "--out", str(whole), *SHORT)[0] == 0
    a, b = _arrays(killed / "trace.npz"), _arrays(whole / "trace.npz")
    assert sorted(a) == sorted(b)
    for key in a:
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)
    for folder in (killed, whole):
        assert run_cli(capsys, "learn", str(folder))[0] == 0
    assert (killed / "laws.json").read_text() == (whole / "laws.json").read_text()


def _learned_twice(capsys, first: Path, second: Path) -> None:
    """A short run explored and learned into ``first``, copied into ``second``."""
    short = [*SHORT, "--set", "evaluate.max_minutes=0.2", "--set", "evaluate.turn_seconds=6"]
    assert run_cli(capsys, "explore", "--out", str(first), *short)[0] == 0
    assert run_cli(capsys, "learn", str(first))[0] == 0
    second.mkdir()
    for name in ("config.toml", "trace.npz", "perception.npz", "step.json", "laws.json"):
        (second / name).write_bytes((first / name).read_bytes())


def test_an_interrupted_evaluation_continues_to_the_same_figures(capsys, tmp_path, monkeypatch):
    from playpen.stages import evaluate

    broken, whole = tmp_path / "broken", tmp_path / "whole"
    _learned_twice(capsys, broken, whole)
    laws = len(json.loads((broken / "laws.json").read_text())["laws"])
    assert laws >= 4
    real = evaluate._evaluate_one
    ran = []

    def interrupted(args):
        if len(ran) == 3:
            raise KeyboardInterrupt  # Ctrl-C during the fourth law's episode
        ran.append(args[1])
        return real(args)

    monkeypatch.setattr(evaluate, "_evaluate_one", interrupted)
    code, _, _ = run_cli(capsys, "evaluate", str(broken), "--workers", "1")
    assert code == 130
    kept = sorted((broken / "evaluations").glob("law-*.json"))
    assert len(kept) == 3
    assert not (broken / "evaluation.json").exists()
    kept[0].write_text('{"schema": 1, "stamp": "trunc')  # as a crash mid-write might leave it

    ran.clear()
    monkeypatch.setattr(evaluate, "_evaluate_one", lambda args: ran.append(args[1]) or real(args))
    code, _, err = run_cli(capsys, "evaluate", str(broken), "--workers", "1")
    assert code == 0, err
    assert len(ran) == laws - 2  # the two sound kept figures were taken, not run again
    assert not (broken / "evaluations").exists()
    monkeypatch.undo()
    assert run_cli(capsys, "evaluate", str(whole), "--workers", "1")[0] == 0
    assert (broken / "evaluation.json").read_text() == (whole / "evaluation.json").read_text()


def test_the_evaluation_schedule_gives_the_same_figures_with_any_number_of_workers(
    capsys, tmp_path
):
    one, two = tmp_path / "one", tmp_path / "two"
    _learned_twice(capsys, one, two)
    assert run_cli(capsys, "evaluate", str(one), "--workers", "1")[0] == 0
    assert run_cli(capsys, "evaluate", str(two), "--workers", "2")[0] == 0
    assert (one / "evaluation.json").read_text() == (two / "evaluation.json").read_text()


def test_a_write_cut_off_before_the_config_leaves_a_folder_a_run_may_start_in(tmp_path):
    """A worker killed while writing ``config.toml`` leaves only its temporary file: the
    folder is still empty as far as a run is concerned, and the run starts there; a
    folder holding anything else and no config is still refused."""
    from playpen.errors import BadInput
    from playpen.rundir import RunDir

    run = RunDir(tmp_path / "cut")
    run.path.mkdir()
    (run.path / ".config.toml.7159.943daaf3.tmp").write_text("seed = ")
    run.prepare()
    run.write_text(RunDir.CONFIG, "seed = 0\n")
    assert run.has(RunDir.CONFIG)

    other = RunDir(tmp_path / "other")
    other.path.mkdir()
    (other.path / "notes.txt").write_text("mine")
    with pytest.raises(BadInput, match=r"notes\.txt"):
        other.prepare()
