"""`playpen sweep`: many runs on Dask, resumable, fault-tolerant, the same as `playpen run`."""

from __future__ import annotations

import json
import os
import signal
import threading
import time
from pathlib import Path

import pytest

from playpen.config import Config, apply_overrides
from playpen.errors import BadInput, DamagedRunFile
from playpen.fingerprints import fingerprints
from playpen.sweep import SweepSpec, Variant, parse_grid, parse_seeds, parse_stages, run_sweep
from playpen.sweep.results import read_results
from playpen.sweep.spec import split_values
from playpen.sweep.versions import mismatches, versions
from tests.support import run_cli

TINY = [
    "explore.episodes=1",
    "explore.minutes=0.2",
    "evaluate.max_minutes=0.2",
    "evaluate.turn_seconds=9",
]
SHORT = [
    "explore.episodes=2",
    "explore.minutes=0.5",
    "evaluate.max_minutes=0.3",
    "evaluate.turn_seconds=9",
]


def _sets(overrides):
    return [arg for item in overrides for arg in ("--set", item)]


def test_seeds_grid_and_stages_are_read_as_written():
    assert parse_seeds("0-3") == (0, 1, 2, 3)
    assert parse_seeds("7") == (7,)
    assert parse_seeds("0-2,10,1") == (0, 1, 2, 10)
    for bad in ("a-b", "3-1", "-1", ""):
        with pytest.raises(BadInput, match="--seeds"):
            parse_seeds(bad)
    assert split_values("[[0.15, 0.0], [0.0, 0.3]],[[0.3, 0.0]]") == [
        "[[0.15, 0.0], [0.0, 0.3]]",
        "[[0.3, 0.0]]",
    ]
    base = Config()
    variants = parse_grid(["laser.noise_std=0.01,0.03", "robot.radius=0.2,0.3"], base)
    assert [v.overrides for v in variants] == [
        ("laser.noise_std=0.01", "robot.radius=0.2"),
        ("laser.noise_std=0.01", "robot.radius=0.3"),
        ("laser.noise_std=0.03", "robot.radius=0.2"),
        ("laser.noise_std=0.03", "robot.radius=0.3"),
    ]
    assert parse_grid([], base) == (Variant("default"),)
    with pytest.raises(BadInput, match=r"laser\.nosie"):
        parse_grid(["laser.nosie=0.1,0.2"], base)
    with pytest.raises(BadInput, match="key=v1,v2"):
        parse_grid(["laser.noise_std"], base)
    assert parse_stages("all")[-1] == "report"
    assert parse_stages("evaluate,explore,learn") == ("explore", "learn", "evaluate")
    assert "push demos" in parse_stages("explore,learn,evaluate,push-demos")
    with pytest.raises(BadInput, match="include explore"):
        parse_stages("learn")


def test_tasks_are_one_folder_per_variant_and_seed(tmp_path):
    spec = SweepSpec(Config(), parse_grid(["robot.radius=0.2,0.3"], Config()), (4, 5))
    tasks = spec.tasks(tmp_path)
    assert [(t.variant, t.seed) for t in tasks] == [
        ("robot.radius=0.2", 4),
        ("robot.radius=0.2", 5),
        ("robot.radius=0.3", 4),
        ("robot.radius=0.3", 5),
    ]
    assert tasks[3].config.robot.radius == 0.3
    assert tasks[3].config.seed == 5
    assert tasks[3].folder == tmp_path / "runs" / "robot.radius=0.3" / "seed-5"
    with pytest.raises(BadInput, match="named"):
        SweepSpec(Config(), (Variant("a b"), Variant("a_b")), (0,))


def test_a_worker_with_other_versions_is_named():
    mine = versions()
    assert mismatches(mine, dict(mine)) == []
    theirs = {**mine, "numpy": "0.0.1"}
    assert mismatches(mine, theirs) == [f"numpy 0.0.1 (here: {mine['numpy']})"]
    assert "playpen" in mine
    assert "+" in mine["playpen"]


def test_a_bad_grid_key_is_refused_before_anything_starts(capsys, tmp_path):
    out = tmp_path / "sweep"
    code, _, err = run_cli(capsys, "sweep", "--out", str(out), "--grid", "robot.raduis=0.2,0.3")
    assert code == 2
    assert "robot.raduis" in err
    assert err.count("\n") == 1
    assert not out.exists()
    code, _, err = run_cli(capsys, "sweep", "--out", str(out), "--seeds", "5-1")
    assert code == 2
    assert "--seeds" in err
    assert not out.exists()


def test_a_sweep_run_is_byte_for_byte_the_run_of_playpen_run(capsys, tmp_path):
    alone = tmp_path / "alone"
    code, _, err = run_cli(capsys, "run", "--out", str(alone), *_sets(SHORT), "--workers", "2")
    assert code == 0, err
    out = tmp_path / "sweep"
    args = ["sweep", "--out", str(out), "--seeds", "0", "--stages", "all", "--workers", "1"]
    code, _text, err = run_cli(capsys, *args, *_sets(SHORT))
    assert code == 0, err
    swept = out / "runs" / "default" / "seed-0"
    mine, theirs = fingerprints(swept), fingerprints(alone)
    assert {"trace.npz", "laws.json", "evaluation.json"} <= set(mine)
    assert mine == theirs
    _, results = read_results(out / "sweep.json")
    assert [(r.variant, r.seed, r.status, r.folder) for r in results] == [
        ("default", 0, "ok", "runs/default/seed-0")
    ]
    assert results[0].laws
    assert set(results[0].times) >= {"explore", "learn", "evaluate"}
    page = (out / "sweep.html").read_text()
    assert "Findings per variant" in page
    assert "data:image/png;base64" in page
    assert (out / "sweep.csv").read_text().startswith("variant,seed,status")


def _spec(seeds=(0, 1, 2, 3)) -> SweepSpec:
    return SweepSpec(
        apply_overrides(Config(), TINY),
        (Variant("default"),),
        seeds,
        parse_stages("explore,learn,evaluate"),
    )


def _stamps(folder: Path) -> dict[str, float]:
    return {p.name: p.stat().st_mtime_ns for p in folder.iterdir() if p.is_file()}


def test_an_interrupted_sweep_continues_without_redoing_finished_runs(tmp_path):
    def stop(result):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(_spec(), tmp_path, workers=2, on_result=stop)
    _, kept = read_results(tmp_path / "sweep.json")
    assert len(kept) == 1
    assert kept[0].ok
    finished = tmp_path / kept[0].folder
    before = _stamps(finished)
    outcome = run_sweep(_spec(), tmp_path, workers=2)
    assert outcome.reused == 1
    assert [r.seed for r in outcome.results] == [0, 1, 2, 3]
    assert all(r.ok for r in outcome.results)
    assert _stamps(finished) == before  # not written again


def test_a_run_that_fails_is_recorded_and_the_sweep_goes_on(capsys, tmp_path):
    # seed 1's folder already holds a run of another config: the pipeline refuses it
    spec = _spec(seeds=(0, 1))
    other = tmp_path / "runs" / "default" / "seed-1"
    other.mkdir(parents=True)
    from playpen.rundir import RunDir

    RunDir(other).write_config(apply_overrides(Config(), [*TINY, "seed=9"]))
    outcome = run_sweep(spec, tmp_path, workers=1)
    assert [r.status for r in outcome.results] == ["ok", "failed"]
    assert "another config" in (outcome.failed[0].error or "")
    data = json.loads((tmp_path / "sweep.json").read_text())
    assert data["runs"][1]["status"] == "failed"
    assert "Failed runs" in (tmp_path / "sweep.html").read_text()
    args = ["sweep", "--out", str(tmp_path), "--seeds", "0-1", "--workers", "1", *_sets(TINY)]
    code, _, err = run_cli(capsys, *args)
    assert code == 5
    assert "1 of 2 run(s) failed" in err


def test_a_killed_worker_costs_no_run(tmp_path):
    from distributed import Client, LocalCluster

    with (
        LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        Client(cluster) as client,
    ):
        client.wait_for_workers(2)
        pids = client.run(os.getpid)
        killed = []

        def kill_when_a_run_starts():
            deadline = time.monotonic() + 120
            while time.monotonic() < deadline and not killed:
                if list((tmp_path / "runs").glob("*/seed-*/config.toml")):
                    pid = sorted(pids.values())[0]
                    os.kill(pid, signal.SIGKILL)
                    killed.append(pid)
                time.sleep(0.05)

        killer = threading.Thread(target=kill_when_a_run_starts)
        killer.start()
        outcome = run_sweep(_spec(), tmp_path, scheduler=cluster.scheduler_address)
        killer.join()
        assert killed, "no run started"
        assert [r.seed for r in outcome.results] == [0, 1, 2, 3]
        assert all(r.ok for r in outcome.results), [r.error for r in outcome.results]
        assert killed[0] not in client.run(os.getpid).values()  # a new worker took its place


def test_a_worker_that_joined_with_other_versions_fails_its_runs_naming_the_package(tmp_path):
    from playpen.sweep.engine import run_checked

    task = _spec(seeds=(0,)).tasks(tmp_path)[0]
    expected = {**versions(), "numpy": "0.0.1"}
    result = run_checked(task, expected)
    assert not result.ok
    assert "numpy" in (result.error or "")
    assert not task.folder.exists()  # refused before anything ran


def test_sweep_json_keeps_the_rule_each_law_was_judged_by(tmp_path):
    from playpen.sweep.results import LawResult, RunResult, write_json

    law = LawResult(
        "a:up", "accepted", False, 0.9, (0.8, 0.95), 0.02, (("x", "<=", 1),), "anytime", 0.05
    )
    result = RunResult("default", 3, "seed-3", "ok", None, {"f": True}, (law,), {}, {})
    path = tmp_path / "sweep.json"
    write_json(path, {"base": {}}, [result])
    data = json.loads(path.read_text())
    assert (data["runs"][0]["laws"][0]["intervals"], data["runs"][0]["laws"][0]["alpha"]) == (
        "anytime",
        0.05,
    )
    for key in ("intervals", "alpha"):  # a sweep.json from before they were kept
        del data["runs"][0]["laws"][0][key]
    path.write_text(json.dumps(data))
    (old,) = read_results(path)[1][0].laws
    assert (old.intervals, old.alpha) == ("fixed", 0.05)
    data["runs"][0]["laws"][0]["intervals"] = "peeking"
    path.write_text(json.dumps(data))
    with pytest.raises(DamagedRunFile, match=r"laws\[0\]\.intervals: expected one of"):
        read_results(path)


def test_sweep_json_is_read_by_its_declared_fields(tmp_path):
    from playpen.errors import DamagedRunFile
    from playpen.sweep.results import LawResult, RunResult, write_json

    law = LawResult("a:up", "accepted", False, 0.9, (0.8, 0.95), 0.02, (("x", "<=", 1),))
    result = RunResult("default", 3, "seed-3", "ok", None, {"f": True}, (law,), {}, {"explore": 1})
    path = tmp_path / "sweep.json"
    write_json(path, {"base": {}}, [result])
    assert read_results(path) == ({"base": {}}, [result])
    data = json.loads(path.read_text())
    data["runs"][0]["laws"][0]["f"] = 1.5
    path.write_text(json.dumps(data))
    with pytest.raises(
        DamagedRunFile, match=r"runs\[0\]\.laws\[0\]\.f: expected a number in \[0, 1\]"
    ):
        read_results(path)
    data["runs"][0]["laws"][0]["f"] = 0.9
    data["runs"][0]["status"] = "done"
    path.write_text(json.dumps(data))
    with pytest.raises(DamagedRunFile, match=r"runs\[0\]\.status: expected one of ok, failed"):
        read_results(path)
    data["runs"][0]["status"] = "ok"
    data["runs"][0]["times"] = {"explore": "slow"}
    path.write_text(json.dumps(data))
    with pytest.raises(
        DamagedRunFile, match=r"runs\[0\]\.times\.explore: expected a finite number"
    ):
        read_results(path)
