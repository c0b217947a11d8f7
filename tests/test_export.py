"""Exporting the default run as PDDL: files, round trips, and the committed domains/."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from pddl.parser.domain import DomainParser
from pddl.parser.problem import ProblemParser
from unified_planning.io import PDDLReader

from planner.solve import Status, solve
from planner.writing import pddl_texts
from playpen.stages.export import EXPORTS, example_files
from tests.support import exit_code

DOMAINS = Path(__file__).resolve().parent.parent / "domains"


@pytest.fixture(scope="module")
def exported(default_evaluated, tmp_path_factory):
    run = default_evaluated[0]
    out = tmp_path_factory.mktemp("export")
    assert exit_code(["export", str(run.path), "--out", str(out), "--examples"]) == 0
    return run, out


def _body(text: str) -> list[str]:
    """PDDL lines but comments and the names unified-planning derives."""
    return [
        line
        for line in text.splitlines()
        if not line.startswith(";") and "(define" not in line and "(:domain" not in line
    ]


def test_domains_are_regenerated_unchanged_from_the_default_seed(exported):
    run, out = exported
    committed = sorted(p.name for p in DOMAINS.glob("*.pddl"))
    assert committed == sorted(example_files(run)), "regenerate with `make domains`"
    for name in committed:
        assert (out / name).read_text() == (DOMAINS / name).read_text(), name


def test_the_export_is_the_same_text_in_another_process(exported):
    run, out = exported
    script = (
        "import sys; from playpen.rundir import RunDir; "
        "from playpen.stages.export import pddl_files;"
        "sys.stdout.write(pddl_files(RunDir(sys.argv[1])).texts['problem-laws.pddl'])"
    )
    other = subprocess.run(
        [sys.executable, "-c", script, str(run.path)],
        capture_output=True,
        text=True,
        check=True,
        env={"PYTHONHASHSEED": "4321", "PATH": "/usr/bin:/bin"},
    )
    assert other.stdout == (out / "problem-laws.pddl").read_text()


@pytest.mark.parametrize("kind", ["laws", "pose"])
def test_the_exported_pddl_reads_back_and_parses_independently(exported, kind):
    _, out = exported
    domain_text = (out / f"domain-{kind}.pddl").read_text()
    problem_text = (out / f"problem-{kind}.pddl").read_text()
    again = PDDLReader().parse_problem_string(domain_text, problem_text)
    domain_again, problem_again = pddl_texts(again)
    assert _body(domain_again) == _body(domain_text)
    assert _body(problem_again) == _body(problem_text)
    assert DomainParser()(domain_text).name.startswith("playpen-")
    assert ProblemParser()(problem_text).name.startswith("playpen-")


def test_the_law_problem_is_the_chain_of_the_dependency_graph_by_both_planners(exported):
    _, out = exported
    problem = PDDLReader().parse_problem(
        str(out / "domain-laws.pddl"), str(out / "problem-laws.pddl")
    )
    for planner in ("fast-downward", "pyperplan"):
        result = solve(problem, planner=planner, timeout=60)
        assert result.status is Status.SOLVED, planner
        actions = [step.action for step in result.steps]
        # turn the object into view, approach, push: the graph's push -> approach -> turn
        assert actions[-1] == "object-position-direction-robot-heading"
        assert actions[-2] == "min-distance-down"
        assert set(actions[:-2]) <= {"mean-index-up", "mean-index-down"}
        assert actions[:-2]


def test_the_pose_problems_solve(exported):
    _, out = exported
    for name in ["problem-pose.pddl", *example_files_names(out)]:
        problem = PDDLReader().parse_problem(str(out / "domain-pose.pddl"), str(out / name))
        result = solve(problem)
        assert result.status is Status.SOLVED, name
        assert any(step.action.startswith("push-") for step in result.steps)


def example_files_names(out: Path) -> list[str]:
    return sorted(p.name for p in out.glob("problem-pose-*.pddl"))


def test_the_run_folder_gets_the_four_files(default_evaluated, capsys):
    run = default_evaluated[0]
    assert exit_code(["export", str(run.path)]) == 0
    written = capsys.readouterr().out
    for name in EXPORTS:
        assert run.file(name).stat().st_size > 0
        assert name in written


def _with_law_discarded(source, tmp_path, law_id: str):
    """A copy of the evaluated run ``source`` in which law ``law_id`` was discarded."""
    import json
    import shutil

    from playpen.rundir import RunDir

    run = RunDir(tmp_path / "run")
    run.path.mkdir()
    files = ("config.toml", "trace.npz", "perception.npz", "laws.json", "step.json")
    for name in (*files, "evaluation.json"):
        shutil.copy(source.file(name), run.file(name))
    data = json.loads(run.file("evaluation.json").read_text())
    data["laws"][law_id].update(verdict="discarded", accepted=False)
    run.file("evaluation.json").write_text(json.dumps(data))
    return run


def _export_law_domain_only(run, capsys) -> str:
    """Export ``run``, check only the law domain's files were written; what it said on stderr."""
    from playpen.rundir import RunDir

    capsys.readouterr()
    assert exit_code(["export", str(run.path)]) == 0
    err = capsys.readouterr().err
    for name in RunDir.LAW_EXPORTS:
        assert run.has(name), name
    for name in RunDir.POSE_EXPORTS:
        assert not run.has(name), name
    return err


def test_without_the_push_law_the_law_domain_is_exported_and_the_reason_given(
    default_evaluated, tmp_path, capsys
):

    from playpen.report.sections import demos_section
    from playpen.run_laws import no_pose_reason

    # as a seed whose push law failed
    run = _with_law_discarded(
        default_evaluated[0], tmp_path, "object-position:direction[robot-heading]"
    )
    err = _export_law_domain_only(run, capsys)
    assert "no pose domain: the push law" in err
    assert "discarded" in no_pose_reason(run)
    assert "None, and no pose domain" in demos_section(run)
    # the law domain's goal is the top of what was accepted: the approach law's change
    problem = PDDLReader().parse_problem(
        str(run.file("domain-laws.pddl")), str(run.file("problem-laws.pddl"))
    )
    result = solve(problem, timeout=60)
    assert result.status is Status.SOLVED
    actions = [step.action for step in result.steps]
    assert actions[-1] == "min-distance-down"
    assert set(actions[:-1]) <= {"mean-index-up", "mean-index-down"}


def test_without_the_drive_law_the_law_domain_is_exported_and_the_missing_law_named(
    default_evaluated, tmp_path, capsys
):
    """A changed experiment whose push law was accepted but whose self-model drive law was
    not (say) must not be silently wrong downstream: export writes the law domain and
    names the missing law; a push is refused (exit 2) naming it too."""

    from planner.pose_laws import NEEDED
    from planner.roles import Role
    from playpen.run_laws import no_pose_reason

    drive = "robot-position:direction[robot-heading]"
    run = _with_law_discarded(default_evaluated[0], tmp_path, drive)
    missing = f"no accepted law {NEEDED[Role.MOVE]}"
    err = _export_law_domain_only(run, capsys)
    assert missing in err
    assert missing in no_pose_reason(run)
    assert exit_code(["push", str(run.path), "--object", "bin", "--goal", "0.2,0.1"]) == 2
    assert missing in capsys.readouterr().err
    assert not list(run.path.glob("push-*.json"))  # refused before anything was simulated
