"""The command line: what it writes, and one clear line with exit 2 for bad input."""

from __future__ import annotations

import json
import subprocess
import sys
import tomllib

import numpy as np
import pytest

from playpen.config import Config, from_mapping
from playpen.rundir import TRACE_KEYS, TRACE_SCHEMA, RunDir
from tests.support import run_cli

SHORT = ["--set", "explore.episodes=1", "--set", "explore.minutes=0.1"]


def test_config_prints_the_effective_config(capsys, tmp_path):
    path = tmp_path / "c.toml"
    path.write_text("seed = 5\n")
    code, out, _ = run_cli(capsys, "config", "--config", str(path), "--set", "laser.rays=90")
    assert code == 0
    config = from_mapping(tomllib.loads(out))
    assert (config.seed, config.laser.rays) == (5, 90)


def test_explore_writes_config_and_trace(capsys, tmp_path):
    out = tmp_path / "run"
    code, stdout, _ = run_cli(capsys, "explore", "--out", str(out), "--seed", "3", *SHORT)
    assert code == 0, stdout
    run = RunDir(out)
    assert run.read_config().seed == 3
    trace = run.read_trace()
    assert set(TRACE_KEYS) <= set(trace)
    assert trace["ranges"].shape == (60, 180)
    assert not [p for p in out.iterdir() if p.name.startswith(".")]  # no temp files left


def test_explore_again_keeps_an_up_to_date_run(capsys, tmp_path):
    out = tmp_path / "run"
    assert run_cli(capsys, "explore", "--out", str(out), *SHORT)[0] == 0
    before = (out / "trace.npz").stat().st_mtime_ns
    code, stdout, _ = run_cli(capsys, "explore", "--out", str(out), *SHORT)
    assert code == 0
    assert "up to date" in stdout
    assert (out / "trace.npz").stat().st_mtime_ns == before


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--set", "explore.hold_second=2"], "did you mean 'explore.hold_seconds'"),
        (["--set", "robot.radius=-0.2"], "'robot.radius': expected a positive number"),
        (["--set", "explore.motor_commands=[]"], "expected at least one"),
        (["--set", "rate_hz=0"], "'rate_hz'"),
        (["--seed", "-1"], "'seed'"),
        (["--workers", "-2"], "--workers"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(capsys, tmp_path, args, fragment):
    code, _, err = run_cli(capsys, "explore", "--out", str(tmp_path / "r"), *args)
    assert code == 2
    assert err.startswith("playpen: error: ")
    assert fragment in err
    assert err.count("\n") == 1
    assert not (tmp_path / "r").exists()


def test_a_folder_that_is_not_a_run_is_refused_and_left_alone(capsys, tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    code, _, err = run_cli(capsys, "explore", "--out", str(tmp_path), *SHORT)
    assert code == 2
    assert "notes.txt" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]


def test_a_run_with_another_config_is_not_overwritten(capsys, tmp_path):
    out = tmp_path / "run"
    assert run_cli(capsys, "explore", "--out", str(out), *SHORT)[0] == 0
    before = (out / "trace.npz").read_bytes()
    code, _, err = run_cli(capsys, "explore", "--out", str(out), *SHORT, "--seed", "9")
    assert code == 2
    assert "seed" in err
    assert (out / "trace.npz").read_bytes() == before
    assert RunDir(out).read_config() == Config(
        explore=Config().explore.__class__(episodes=1, minutes=0.1)
    )


def test_a_damaged_trace_is_named_with_exit_4(capsys, tmp_path):
    out = tmp_path / "run"
    assert run_cli(capsys, "explore", "--out", str(out), *SHORT)[0] == 0
    (out / "trace.npz").write_bytes(b"not a zip")
    code, _, err = run_cli(capsys, "explore", "--out", str(out), *SHORT)
    assert code == 4
    assert "trace.npz" in err


def test_a_trace_of_another_schema_is_named(tmp_path):
    run = RunDir(tmp_path)
    np.savez(tmp_path / "trace.npz", schema=np.array(99))
    with pytest.raises(
        Exception, match=rf"trace\.npz: expected trace schema {TRACE_SCHEMA}, got 99"
    ):
        run.read_trace()


def test_a_malformed_command_or_one_without_a_pool_starts_no_fork_server(monkeypatch, capsys):
    import playpen.pool

    started = []
    monkeypatch.setattr(playpen.pool, "start_server", lambda *a: started.append(a))
    assert run_cli(capsys, "run", "--bogus")[0] == 2
    assert run_cli(capsys, "config")[0] == 0
    assert run_cli(capsys, "learn", "/nonexistent/run")[0] == 2
    assert started == []


def test_the_installed_command_runs_without_a_traceback(tmp_path):
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "playpen",
            "explore",
            "--out",
            str(tmp_path / "r"),
            "--set",
            "laser.fov_deg=400",
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 2
    assert result.stderr == (
        "playpen: error: config key 'laser.fov_deg': expected a number in (0, 360], got 400.0\n"
    )


def test_learn_writes_laws_that_load_back_equal(capsys, tmp_path):
    from playpen.records import read_laws

    out = tmp_path / "run"
    short = ["--set", "explore.episodes=2", "--set", "explore.minutes=1"]
    assert run_cli(capsys, "explore", "--out", str(out), *short)[0] == 0
    code, stdout, _ = run_cli(capsys, "learn", str(out))
    assert code == 0, stdout
    data = json.loads((out / "laws.json").read_text())
    assert data["schema"] == 1
    laws = read_laws(RunDir(out))
    assert [law.as_json() for law in laws] == data["laws"]
    ids = {law.id for law in laws}
    # the self-model comes out of even two minutes of babbling
    assert {"robot-heading-angle:up", "robot-heading-angle:down"} <= ids


def test_learn_without_a_trace_is_exit_2(capsys, tmp_path):
    code, _, err = run_cli(capsys, "learn", str(tmp_path))
    assert code == 2
    assert "config.toml" in err


def test_damaged_laws_are_named_with_exit_4(tmp_path):
    from playpen.errors import DamagedRunFile
    from playpen.records import read_laws

    (tmp_path / "laws.json").write_text('{"schema": 7, "laws": []}')
    with pytest.raises(DamagedRunFile, match=r"laws\.json: expected laws schema 1, got 7"):
        read_laws(RunDir(tmp_path))


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    """A run of two simulated minutes, explored once for the learn tests below."""
    out = tmp_path_factory.mktemp("learn") / "run"
    args = [
        "explore",
        "--out",
        str(out),
        "--set",
        "explore.episodes=2",
        "--set",
        "explore.minutes=1",
        "--set",  # evaluation episodes of at most half a minute, the objects 10 s each
        "evaluate.max_minutes=0.5",
        "--set",
        "evaluate.turn_seconds=10",
    ]
    main_exit = subprocess.run(
        [sys.executable, "-m", "playpen", *args], capture_output=True, text=True, check=False
    )
    assert main_exit.returncode == 0, main_exit.stderr
    return out


def _rewrite_trace(source, target, change) -> None:
    target.mkdir()
    (target / "config.toml").write_bytes((source / "config.toml").read_bytes())
    with np.load(source / "trace.npz") as data:
        arrays = {key: data[key] for key in data.files}
    change(arrays)
    np.savez(target / "trace.npz", **arrays)


def test_learn_leaves_out_a_feature_never_perceived_and_says_so(capsys, tmp_path, short_run):
    run = tmp_path / "run"
    _rewrite_trace(short_run, run, lambda a: a["object-heading"].fill(np.nan))
    code, _, err = run_cli(capsys, "learn", str(run))
    assert code == 0, err
    assert "object-heading: never perceived in this run" in err
    laws = json.loads((run / "laws.json").read_text())["laws"]
    assert laws
    assert not [law for law in laws if "object-heading" in law["id"]]


@pytest.mark.parametrize(
    ("change", "fragment"),
    [
        (lambda a: a.update(motor=a["motor"][:-5]), "expected"),
        (
            lambda a: a.update(
                {k: v[:0] for k, v in a.items() if v.ndim and len(v) == len(a["t"])}
            ),
            "frame",
        ),
        (lambda a: a.update({"object-position": a["object-position"][:-5]}), "object-position"),
    ],
    ids=["mismatched lengths", "no frames", "an object reading short"],
)
def test_learn_names_a_trace_that_does_not_hold_together(
    capsys, tmp_path, short_run, change, fragment
):
    run = tmp_path / "run"
    _rewrite_trace(short_run, run, change)
    code, _, err = run_cli(capsys, "learn", str(run))
    assert code == 4
    assert err.count("\n") == 1
    assert "trace.npz" in err
    assert fragment in err
    assert not (run / "laws.json").exists()


def _copy_run(source, target, *names) -> None:
    target.mkdir()
    for name in names:
        (target / name).write_bytes((source / name).read_bytes())


def test_evaluate_graph_and_report_need_the_stage_before(capsys, tmp_path, short_run):
    run = tmp_path / "run"
    _copy_run(short_run, run, "config.toml", "trace.npz", "perception.npz")
    code, _, err = run_cli(capsys, "evaluate", str(run))
    assert (code, err.count("\n")) == (2, 1)
    assert "laws.json" in err
    for command in ("graph", "report"):
        code, _, err = run_cli(capsys, command, str(run))
        assert code == 2
        assert "laws.json; run `playpen learn" in err
    assert run_cli(capsys, "learn", str(run))[0] == 0
    code, _, err = run_cli(capsys, "report", str(run))
    assert code == 2
    assert "evaluation.json; run `playpen evaluate" in err


def test_evaluate_without_perception_says_how_to_get_it(capsys, tmp_path, short_run):
    run = tmp_path / "run"
    _copy_run(short_run, run, "config.toml", "trace.npz")
    assert run_cli(capsys, "learn", str(run))[0] == 0
    code, _, err = run_cli(capsys, "evaluate", str(run))
    assert code == 2
    assert "perception.npz" in err
    assert "--force" in err


def test_evaluate_then_report_writes_every_file(capsys, tmp_path, short_run):
    run = tmp_path / "run"
    _copy_run(short_run, run, "config.toml", "trace.npz", "perception.npz")
    assert run_cli(capsys, "learn", str(run))[0] == 0
    code, out, err = run_cli(capsys, "evaluate", str(run), "--workers", "1")
    assert code == 0, err
    assert "laws accepted" in out
    figures = json.loads((run / "evaluation.json").read_text())["laws"]
    laws = json.loads((run / "laws.json").read_text())["laws"]
    assert list(figures) == [law["id"] for law in laws]
    assert run_cli(capsys, "report", str(run))[0] == 0
    for name in (
        "report.md",
        "report.html",
        "thresholds.png",
        "exploration.png",
        "dependency.dot",
        "dependency.svg",
        "dependency.png",
    ):
        assert (run / name).stat().st_size > 0
    (run / "evaluation.json").write_text('{"schema": 9, "laws": {}}')
    code, _, err = run_cli(capsys, "report", str(run))
    assert code == 4
    assert "expected evaluation schema 3, got 9" in err
