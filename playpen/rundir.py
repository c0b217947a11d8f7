"""The run folder: where every stage of an experiment reads and writes.

Files are written atomically (:mod:`playpen.atomic`: a temporary file in the
same folder, flushed to the disk, then ``os.replace``), so an interrupted
write never leaves half a file behind. A
folder counts as a run when it holds ``config.toml``; a folder that holds
anything else is refused rather than written into, so nothing of the user's is
overwritten. Loading a damaged file, or one of another schema version, raises
:class:`DamagedRunFile` naming the file.
"""

from __future__ import annotations

import json
import re
import tomllib
import zipfile
import zlib
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import IO, Any

import numpy as np

from agent.record import EXPLORATION_COLUMNS, column_shape
from grounding.features import FEATURES
from grounding.occupancy import OccupancyGrid
from grounding.shapes import ShapeModel
from grounding.store import perception_arrays, perception_from_arrays
from playpen.atomic import write_atomic
from playpen.config import Config, ConfigError, config_keys, from_mapping, to_toml
from playpen.errors import BadInput, DamagedRunFile

__all__ = [
    "EXPLORATION_KEYS",
    "PERCEPTION_SCHEMA",
    "TRACE_KEYS",
    "TRACE_SCHEMA",
    "RunDir",
    "true_robot_pose",
]

TRACE_SCHEMA = 3
PERCEPTION_SCHEMA = 1
EXPLORATION_KEYS = (
    "schema",
    "rate_hz",
    "t",
    "episode",
    "ranges",
    "angles",
    "robot_pose",
    "motor",
    "hand_moved",
    "object_id",
    "object_names",
    "truth_object_pose",
)
"""What an exploration records, at least. Explorations from 2026-12-16 on also record
``odometry_pose``, ``truth_robot_pose`` (older ones lack them: their ``robot_pose``
is the truth) and ``fault_struck`` (which fault struck at each frame, if any), and
grounding adds ``perceived_move``."""
TRACE_KEYS = (*EXPLORATION_KEYS, *FEATURES, "object_track", "object_class")
"""What ``trace.npz`` holds: the exploration and, per feature, its grounded values."""


def true_robot_pose(trace: Mapping[str, np.ndarray]) -> np.ndarray:
    """The simulator's robot pose per frame: ``truth_robot_pose``, or for a trace made
    before it was kept (when the robot's pose was always the simulator's) ``robot_pose``."""
    return trace["truth_robot_pose"] if "truth_robot_pose" in trace else trace["robot_pose"]


_PARTIAL = re.compile(r"^\..+\.\d+\.[0-9a-f]{8}\.tmp$")


def _partial(name: str) -> bool:
    """Whether ``name`` is a file :meth:`RunDir.write_atomic` had not finished."""
    return _PARTIAL.match(name) is not None


class RunDir:
    """A run folder at ``path``. :meth:`prepare` checks it before anything is written.

    The names of the run's files are the class's, one home for them all.
    """

    CONFIG = "config.toml"
    TRACE = "trace.npz"
    PERCEPTION = "perception.npz"
    LAWS = "laws.json"
    STEP = "step.json"
    """The learner's step, as ``playpen learn`` chose it, and the evidence it read."""
    EVALUATION = "evaluation.json"
    TIMINGS = "timings.json"
    GRAPH = ("dependency.dot", "dependency.svg", "dependency.png")
    LAW_EXPORTS = ("domain-laws.pddl", "problem-laws.pddl")
    POSE_EXPORTS = ("domain-pose.pddl", "problem-pose.pddl")
    FIGURES = ("thresholds.png", "exploration.png")
    REPORT = "report.md"
    REPORT_HTML = "report.html"
    EPISODES = "episodes"
    """Where exploration keeps each finished episode until the trace is written."""
    EVALUATIONS = "evaluations"
    """Where evaluation keeps each law's figures until ``evaluation.json`` is written."""

    @staticmethod
    def demo(object_name: str, suffix: str = ".json") -> str:
        """The name of the push demo's record (``.json``) or animation (``.gif``)."""
        return f"demo-{object_name}{suffix}"

    def demos(self) -> list[str]:
        """The names of the run's push demo records, sorted."""
        return sorted(path.name for path in self.path.glob(self.demo("*")))

    @staticmethod
    def push(n: int) -> str:
        """The name of the run's ``n``-th push record."""
        return f"push-{n}.json"

    def next_push(self) -> int:
        """The number of the next push record: one more than the last written."""
        n = 1
        while self.has(self.push(n)):
            n += 1
        return n

    def __init__(self, path: Path | str) -> None:
        self.path = Path(path)

    def prepare(self) -> None:
        """Create the folder, or check that an existing one is empty or a run. The
        leftovers of a write that was cut off (a killed worker's) do not count: a
        folder holding only those is empty."""
        if self.path.exists() and not self.path.is_dir():
            raise BadInput(f"--out {self.path}: expected a folder, found a file")
        if self.path.is_dir():
            entries = sorted(p.name for p in self.path.iterdir() if not _partial(p.name))
            if entries and self.CONFIG not in entries:
                raise BadInput(
                    f"--out {self.path}: holds {entries[0]!r} and no {self.CONFIG}, "
                    "so it is not a playpen run; choose a new or empty folder"
                )
        try:
            self.path.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise BadInput(f"--out {self.path}: cannot create the folder: {err.strerror}") from err

    def file(self, name: str) -> Path:
        """Path of the run file ``name``."""
        return self.path / name

    def has(self, name: str) -> bool:
        """Whether the run file ``name`` exists."""
        return self.file(name).is_file()

    # --- atomic writing ------------------------------------------------------

    def write_atomic(self, name: str, write: Callable[[IO[bytes]], None]) -> Path:
        """Write run file ``name`` through ``write(stream)``, all or nothing
        (:func:`playpen.atomic.write_atomic`)."""
        return write_atomic(self.file(name), write)

    def write_text(self, name: str, text: str) -> Path:
        """Write a text run file atomically."""
        return self.write_atomic(name, lambda s: s.write(text.encode("utf-8")))

    def write_arrays(self, name: str, arrays: Mapping[str, np.ndarray]) -> Path:
        """Write an ``.npz`` run file atomically (uncompressed: ranges do not compress)."""
        return self.write_atomic(name, lambda s: np.savez(s, **arrays))

    # --- config ----------------------------------------------------------

    def write_config(self, config: Config) -> Path:
        """Write ``config.toml``."""
        return self.write_text(self.CONFIG, to_toml(config))

    def read_config(self) -> Config:
        """The run's config; a damaged or foreign file, or one without every key the
        config declares, raises DamagedRunFile."""
        config, missing = self.read_config_as_written()
        if missing:
            shown = ", ".join(missing[:3]) + (
                f" and {len(missing) - 3} more" if missing[3:] else ""
            )
            raise DamagedRunFile(
                f"{self.file(self.CONFIG)}: cannot be read as a playpen config (expected every "
                f"key of the run's config, lacks {shown}: cut short, or written before the key "
                "existed; make the run afresh with `playpen run --force`)"
            )
        return config

    def read_config_as_written(self) -> tuple[Config, list[str]]:
        """The run's config with the defaults for the keys its file lacks, and those keys.

        A run's config is written whole, every key: one left out was cut off (a file
        cut after a line, or within a number, still parses) or did not exist when the
        run was made; either way its default would misstate how the run was made, so
        only a caller about to write the config afresh (``--force``) reads it so. A
        damaged or foreign file raises DamagedRunFile."""
        path = self.file(self.CONFIG)
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
            if "schema" not in data:  # a run's config is written whole, schema first
                raise ConfigError("expected the run's whole config, with its schema; got none")
            return from_mapping(data), [key for key in config_keys() if not _holds(data, key)]
        except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError, ConfigError) as err:
            raise DamagedRunFile(f"{path}: cannot be read as a playpen config ({err})") from err

    # --- trace -----------------------------------------------------------

    def write_trace(self, arrays: Mapping[str, np.ndarray]) -> Path:
        """Write ``trace.npz`` (it must hold every key of :data:`TRACE_KEYS`)."""
        missing = [key for key in TRACE_KEYS if key not in arrays]
        if missing:
            raise ValueError(f"trace lacks {missing}")  # a bug of ours, not the user's
        return self.write_arrays(self.TRACE, arrays)

    def write_perception(self, grid: OccupancyGrid, models: Sequence[ShapeModel]) -> Path:
        """Write ``perception.npz``: the background grid and shape library grounding learned."""
        arrays = perception_arrays(grid, models)
        arrays["schema"] = np.array(PERCEPTION_SCHEMA)
        return self.write_arrays(self.PERCEPTION, arrays)

    def read_perception(self) -> tuple[OccupancyGrid, list[ShapeModel]]:
        """The grid and shape models of ``perception.npz``; damaged or missing: an error."""
        path = self.file(self.PERCEPTION)
        if not path.exists():
            raise BadInput(
                f"{self.path}: expected {self.PERCEPTION} (written by `playpen explore`); "
                "redo the run with `playpen explore --force`"
            )
        arrays = _read_arrays(path, "perception", PERCEPTION_SCHEMA)
        try:
            return perception_from_arrays(arrays)
        except (KeyError, IndexError, ValueError) as err:
            raise DamagedRunFile(f"{path}: lacks or mangles an array ({err!r})") from err

    def read_json(self, name: str, what: str, schema: int) -> dict:
        """The JSON object of run file ``name`` with ``"schema": schema``; else DamagedRunFile."""
        path = self.file(name)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
            raise DamagedRunFile(f"{path}: cannot be read as playpen {what} ({err})") from err
        if not isinstance(data, dict) or data.get("schema") != schema:
            found = data.get("schema") if isinstance(data, dict) else None
            raise DamagedRunFile(f"{path}: expected {what} schema {schema}, got {found}")
        return data

    def read_trace(self) -> dict[str, np.ndarray]:
        """The run's trace as a dict of arrays, checked for schema and keys.

        A trace grounded before ``object-heading-angle`` was a feature
        (2026-12-17) gets it from ``object-heading``: the angle of that unit
        vector, NaN where it is: what the grounder computes, to rounding."""
        path = self.file(self.TRACE)
        arrays = _read_arrays(path, "trace", TRACE_SCHEMA)
        if "object-heading-angle" not in arrays and "object-heading" in arrays:
            heading = np.asarray(arrays["object-heading"], dtype=float)
            arrays["object-heading-angle"] = np.arctan2(heading[:, 1:2], heading[:, 0:1])
        missing = [key for key in TRACE_KEYS if key not in arrays]
        if missing:
            raise DamagedRunFile(f"{path}: trace lacks the arrays {missing}")
        _check_columns(path, arrays)
        return arrays


def _check_columns(path: Path, arrays: Mapping[str, np.ndarray]) -> None:
    """Each exploration array the trace holds, against its declaration
    (:data:`agent.record.EXPLORATION_COLUMNS`): one row per frame, its dimensions and
    its kind of dtype; DamagedRunFile naming the first that is not."""
    frames, rays = len(arrays["t"]), len(arrays["angles"])
    for name, (dtype, dims) in EXPLORATION_COLUMNS.items():
        if name not in arrays:
            continue  # an exploration from before the column was recorded
        found, shape = arrays[name], (frames, *column_shape(dims, rays))
        kind = np.dtype(dtype)
        if found.shape != shape or found.dtype.kind != kind.kind:
            raise DamagedRunFile(
                f"{path}: {name}: expected {kind.name} of shape {shape}, got "
                f"{found.dtype.name} of shape {found.shape}"
            )


_NPZ_ERRORS = (OSError, ValueError, EOFError, KeyError, zipfile.BadZipFile, zlib.error)
"""What reading a cut, flipped or foreign ``.npz`` can raise: numpy reads it as a zip
archive of ``.npy`` files, and checks each member's CRC only as it reads it."""


def _read_arrays(path: Path, what: str, schema: int) -> dict[str, np.ndarray]:
    """The arrays of an ``.npz`` run file of schema ``schema``; else DamagedRunFile."""
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {key: data[key] for key in data.files}
    except _NPZ_ERRORS as err:
        raise DamagedRunFile(f"{path}: cannot be read as a playpen {what} ({err})") from err
    found = arrays.get("schema")
    if found is None or found.shape != () or int(found) != schema:
        got = None if found is None else found.tolist()
        raise DamagedRunFile(f"{path}: expected {what} schema {schema}, got {got}")
    return arrays


def _holds(data: Mapping[str, Any], key: str) -> bool:
    """Whether the nested mapping ``data`` holds the dotted ``key``."""
    for part in key.split("."):
        if not isinstance(data, Mapping) or part not in data:
            return False
        data = data[part]
    return True
