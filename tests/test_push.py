"""Goal-directed pushes on the default run: refusals, planning failures, and a real push."""

from __future__ import annotations

import json
import shutil

import pytest
from PIL import Image

from playpen.config import apply_overrides
from playpen.errors import BadInput
from playpen.rundir import RunDir
from playpen.stages.push import parse_point
from tests.support import exit_code


@pytest.mark.parametrize(
    ("goal", "words"),
    [
        ("0.1,0.2,30", "turns the object"),
        ("0.9,0.0", "outside the reachable floor"),
        ("0.1", "expected X,Y"),
        ("a,b", "as numbers"),
    ],
)
def test_goals_that_cannot_be_met_are_refused_before_simulating(
    default_evaluated, capsys, goal, words
):
    run = default_evaluated[0]
    before = sorted(run.path.glob("push-*.json"))
    code = exit_code(["push", str(run.path), "--object", "can", "--goal", goal])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert words in err
    assert len(err.splitlines()) == 1
    assert sorted(run.path.glob("push-*.json")) == before  # nothing was run, nothing written


def test_an_unknown_object_is_refused(default_evaluated, capsys):
    run = default_evaluated[0]
    assert exit_code(["push", str(run.path), "--object", "ball", "--goal", "0,0"]) == 2
    assert "expected one of bin, can" in capsys.readouterr().err


def test_a_plan_that_cannot_be_found_in_time_exits_3(default_evaluated, tmp_path, capsys):
    source = default_evaluated[0]
    copy = RunDir(tmp_path / "run")
    shutil.copytree(source.path, copy.path)
    config = apply_overrides(source.read_config(), ["plan.timeout=0.001"])
    copy.write_config(config)
    argv = ["push", str(copy.path), "--object", "can", "--start", "-0.3,0", "--goal", "0.3,0.2"]
    assert exit_code(argv) == 3
    err = capsys.readouterr().err
    assert "timeout" in err
    record = json.loads(copy.file("push-1.json").read_text())
    assert record["status"] == "timeout"
    assert not record["success"]


def test_a_short_push_reaches_its_goal_and_is_recorded(default_evaluated, tmp_path, capsys):
    run = default_evaluated[0]
    gif = tmp_path / "push.gif"
    argv = ["push", str(run.path), "--object", "can", "--start", "-0.15,0.05", "--goal"]
    argv += ["0.1,0.05", "--gif", str(gif)]
    assert exit_code(argv) == 0
    out = capsys.readouterr().out
    assert "reached" in out
    records = sorted(run.path.glob("push-*.json"))
    record = json.loads(records[-1].read_text())
    assert record["success"]
    assert record["final_error"] <= 0.10
    # judged at 5 cm (the Fetch push task's) and 10 cm, whatever tolerance it stopped at
    assert record["within"] == {
        "0.05": record["final_error"] <= 0.05,
        "0.10": record["final_error"] <= 0.10,
    }
    assert record["goal"] == [0.1, 0.05]
    assert record["plan"]
    assert any(step["action"].startswith("push-") for step in record["steps"])
    assert {step["law"] for step in record["steps"]} <= {
        "robot-position:direction[robot-heading]",
        "robot-heading-angle:up",
        "robot-heading-angle:down",
        "object-position:direction[robot-heading]",
    }
    assert all(seconds < 5.0 for seconds in record["planner_seconds"])
    with Image.open(gif) as picture:
        assert picture.n_frames > 5


def test_points_parse_or_say_what_was_expected():
    assert parse_point("0.1, -0.2", "--start") == parse_point("0.1,-0.2", "--start")
    assert parse_point("0,0,90", "--goal", allow_yaw=True).yaw == pytest.approx(1.5707963)
    with pytest.raises(BadInput, match="expected X,Y"):
        parse_point("0,0,90", "--start")
    with pytest.raises(BadInput, match="finite"):
        parse_point("nan,0", "--goal")


def test_a_yaw_goal_is_refused_naming_the_laws_that_would_turn_the_object(
    default_evaluated, capsys
):
    from planner.roles import Role, read_roles
    from playpen.records import read_evaluation, read_features, read_laws

    run = default_evaluated[0]
    code = exit_code(["push", str(run.path), "--object", "bin", "--goal", "0.1,0.2,30"])
    err = capsys.readouterr().err.strip()
    assert code == 2
    evaluation = read_evaluation(run)
    turns = read_roles(read_laws(run), read_features(run)).of(Role.ROTATE)
    turning = {r.law.id: evaluation[r.law.id] for r in turns}
    if not turning:
        assert "found no law that turns the object" in err
    for law, figures in turning.items():  # each named with what its evaluation said
        assert law in err
        assert figures.verdict.value in err
