"""Every run file a command reads fails safe: a damaged one is named, exit 4, left as it was.

Each file of the default run is cut in half, has bytes flipped, is emptied,
or claims another schema; then a command that reads it runs on a copy of
the run (the other files hard-linked: commands write atomically, by rename,
so the originals are never touched).
"""

from __future__ import annotations

import io
import os
import re

import numpy as np
import pytest

from tests.support import run_cli

READERS = {
    "config.toml": ("learn",),
    "trace.npz": ("learn",),
    "perception.npz": ("evaluate", "--workers", "1"),
    "laws.json": ("evaluate", "--workers", "1"),
    "step.json": ("evaluate", "--workers", "1"),
    "evaluation.json": ("report",),
}
FILES = ("config.toml", "trace.npz", "perception.npz", "laws.json", "step.json", "evaluation.json")


def _another_schema(name: str, data: bytes) -> bytes:
    if name.endswith(".npz"):
        with np.load(io.BytesIO(data)) as arrays:
            changed = {key: arrays[key] for key in arrays.files}
        changed["schema"] = np.array(99)
        out = io.BytesIO()
        np.savez(out, **changed)
        return out.getvalue()
    text = data.decode("utf-8")
    pattern = r"^schema = \d+" if name.endswith(".toml") else r'"schema": \d+'
    replacement = "schema = 99" if name.endswith(".toml") else '"schema": 99'
    changed_text, count = re.subn(pattern, replacement, text, count=1, flags=re.M)
    assert count == 1, name
    return changed_text.encode("utf-8")


def _flipped(data: bytes) -> bytes:
    damaged = bytearray(data)
    for i in range(len(damaged) // 3, len(damaged) // 3 + 8):
        damaged[i] ^= 0xFF
    return bytes(damaged)


DAMAGES = {
    "truncated": lambda name, data: data[: len(data) // 2],
    "flipped": lambda name, data: _flipped(data),
    "emptied": lambda name, data: b"",
    "another schema": _another_schema,
}


@pytest.mark.parametrize("damage", list(DAMAGES))
@pytest.mark.parametrize("name", FILES)
def test_a_damaged_run_file_is_named_and_left_as_it_was(
    default_evaluated, tmp_path, capsys, name, damage
):
    source = default_evaluated[0]
    run = tmp_path / "run"
    run.mkdir()
    for other in FILES:
        if other != name:
            os.link(source.file(other), run / other)
    damaged = DAMAGES[damage](name, source.file(name).read_bytes())
    (run / name).write_bytes(damaged)
    command, *options = READERS[name]
    code, _, err = run_cli(capsys, command, str(run), *options)
    assert code == 4, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert str(run / name) in lines[0]
    assert (run / name).read_bytes() == damaged


RECORD = {
    "schema": 1,
    "object": "bin",
    "goal": [0.3, -0.1],
    "plan": ["(move c1 c2)", "(push c2 c3)"],
    "steps": [{"action": "move", "law": "robot-position:direction[robot-heading]"}],
    "success": True,
    "final_error": 0.03,
    "sim_seconds": 60.0,
    "replans": 2,
}


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("object", None),
        ("goal", "0.3,-0.1"),
        ("plan", [1, 2]),
        ("steps", [{"law": "x"}]),
        ("success", "yes"),
        ("final_error", True),
        ("sim_seconds", "60"),
        ("replans", 2.5),
        ("replans", ...),  # missing
    ],
)
def test_a_push_record_is_checked_for_every_field_its_readers_use(tmp_path, field, value):
    import json

    from playpen.errors import DamagedRunFile
    from playpen.records import read_push
    from playpen.rundir import RunDir

    record = dict(RECORD)
    if value is ...:
        del record[field]
    else:
        record[field] = value
    run = RunDir(tmp_path)
    run.write_text("demo-bin.json", json.dumps(record))
    with pytest.raises(DamagedRunFile, match=rf"demo-bin\.json: .*{field}"):
        read_push(run, "demo-bin.json")
    run.write_text("demo-bin.json", json.dumps(RECORD))
    assert read_push(run, "demo-bin.json")["object"] == "bin"


def test_a_trace_from_before_the_heading_angle_gets_it_from_the_heading(default_run, tmp_path):
    from playpen.rundir import RunDir

    trace = default_run[1]
    old = RunDir(tmp_path / "old")
    old.path.mkdir()
    arrays = {k: v for k, v in trace.items() if k != "object-heading-angle"}
    np.savez(old.file(RunDir.TRACE), **arrays)
    derived, grounded = old.read_trace()["object-heading-angle"], trace["object-heading-angle"]
    assert np.array_equal(np.isnan(derived), np.isnan(grounded))
    assert np.allclose(derived, grounded, rtol=0, atol=1e-12, equal_nan=True)  # to rounding


def test_a_trace_column_of_the_wrong_shape_or_kind_is_named(default_run, tmp_path):
    from playpen.errors import DamagedRunFile
    from playpen.rundir import RunDir

    arrays = dict(default_run[1])
    arrays["motor"] = arrays["motor"][:, :1]
    np.savez(tmp_path / RunDir.TRACE, **arrays)
    with pytest.raises(DamagedRunFile, match=r"motor: expected float64 of shape \(\d+, 2\)"):
        RunDir(tmp_path).read_trace()
    arrays["motor"] = np.zeros((len(arrays["t"]), 2), dtype=np.int64)
    np.savez(tmp_path / RunDir.TRACE, **arrays)
    with pytest.raises(DamagedRunFile, match="motor: expected float64"):
        RunDir(tmp_path).read_trace()


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"frames": 0}, r"average\.frames: expected a whole number >= 1, got 0"),
        ({"rule": "guess"}, r"average\.rule: expected one of data, fixed, got 'guess'"),
        ({"noise": -0.1}, r"average\.noise: expected a number >= 0 or null, got -0\.1"),
        ({"extra": 1}, r"average\.extra: not a field of Averaging"),
    ],
)
def test_a_damaged_averaging_names_its_field_in_the_configs_words(
    default_evaluated, tmp_path, change, message
):
    import json

    from playpen.errors import DamagedRunFile
    from playpen.records import read_averaging
    from playpen.rundir import RunDir

    data = json.loads(default_evaluated[0].file(RunDir.STEP).read_text())
    data["average"] = {**data["average"], **change}
    (tmp_path / RunDir.STEP).write_text(json.dumps(data))
    with pytest.raises(DamagedRunFile, match=message):
        read_averaging(RunDir(tmp_path))


def test_damaged_counts_in_an_evaluation_name_the_law_and_the_field(default_evaluated, tmp_path):
    import json

    from playpen.errors import DamagedRunFile
    from playpen.records import read_evaluation
    from playpen.rundir import RunDir

    data = json.loads(default_evaluated[0].file(RunDir.EVALUATION).read_text())
    law = next(iter(data["laws"]))
    data["laws"][law]["counts"]["runs"] = -1
    (tmp_path / RunDir.EVALUATION).write_text(json.dumps(data))
    with pytest.raises(
        DamagedRunFile, match=rf"{re.escape(law)}: counts\.runs: expected a whole number >= 0"
    ):
        read_evaluation(RunDir(tmp_path))
    data["laws"] = []
    (tmp_path / RunDir.EVALUATION).write_text(json.dumps(data))
    with pytest.raises(DamagedRunFile, match="expected its laws by id, got"):
        read_evaluation(RunDir(tmp_path))


@pytest.mark.parametrize(
    ("field", "value", "says"),
    [
        ("frames", -3, "expected a whole number >= 0"),
        ("protocol", "fast", "expected one of sequential, paper"),
        ("decided", "yes", "expected true or false"),
        ("verdict", "maybe", "expected one of accepted, discarded, undecided"),
        ("accepted", "flip", "disagrees with"),
    ],
)
def test_a_damaged_verdict_names_the_law_and_the_field(
    default_evaluated, tmp_path, field, value, says
):
    import json

    from playpen.errors import DamagedRunFile
    from playpen.records import read_evaluation
    from playpen.rundir import RunDir

    data = json.loads(default_evaluated[0].file(RunDir.EVALUATION).read_text())
    law = next(iter(data["laws"]))
    figures = data["laws"][law]
    figures[field] = (not figures["accepted"]) if value == "flip" else value
    (tmp_path / RunDir.EVALUATION).write_text(json.dumps(data))
    with pytest.raises(DamagedRunFile, match=rf"{re.escape(law)}: {field}: .*{says}"):
        read_evaluation(RunDir(tmp_path))


def test_a_run_config_without_a_key_is_refused_naming_it(tmp_path):
    # a run's config.toml is written whole: one cut at a line's end (or within a number)
    # still parses, and its missing keys would read as defaults; refused instead, as is
    # one written before a key existed, whose default would misstate how the run was made
    from playpen.config import Config, to_toml
    from playpen.errors import DamagedRunFile
    from playpen.rundir import RunDir

    run = RunDir(tmp_path)
    text = to_toml(Config())
    lines = text.splitlines(keepends=True)
    cut = next(i for i, line in enumerate(lines) if line.startswith("bands = "))
    run.file(RunDir.CONFIG).write_text("".join(lines[:cut] + lines[cut + 1 :]))
    with pytest.raises(DamagedRunFile, match=r"lacks learn\.bands: cut short, or written before"):
        run.read_config()
    half = text[: text.index("\n[plan]")]
    run.file(RunDir.CONFIG).write_text(half)
    with pytest.raises(DamagedRunFile, match=r"lacks plan\.\w+, plan\.\w+, plan\.\w+ and \d+ more"):
        run.read_config()
    run.file(RunDir.CONFIG).write_text(text)
    assert run.read_config() == Config()


def test_a_run_made_before_a_key_existed_is_another_config(tmp_path, capsys):
    # `playpen run` into it names the key as differing, and --force would redo it
    from playpen.config import Config, to_toml
    from playpen.rundir import RunDir

    lines = to_toml(Config()).splitlines(keepends=True)
    RunDir(tmp_path).file(RunDir.CONFIG).write_text(
        "".join(line for line in lines if not line.startswith("bands = "))
    )
    code, _, err = run_cli(capsys, "run", "--out", str(tmp_path))
    assert code == 2
    assert "holds a run with another config (learn.bands differ)" in err
    assert "--force" in err
