"""One run's result as a sweep gathers it, and the sweep's files: ``sweep.json``, ``sweep.csv``.

A worker sends back a :class:`RunResult`, small plain data read off the run
folder it made: the paper's findings (``playpen.report.findings``), every
candidate law's verdict, F-measure with the interval that judged it, its threshold of
significant change and its context, the push demos' outcomes, the stage
times and the folder's path; or, for a run that failed, the error's line.

``sweep.json`` (schema 1) holds the sweep's description and every result
so far; it is rewritten whole (atomically) as each run finishes, so an
interrupted sweep loses nothing it finished. ``sweep.csv`` has a row per
run: its findings as 0/1 columns, then ``<law>:verdict`` and ``<law>:F``
columns for every law any run learned, then the stage times.
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any

from learner.intervals import FIXED_95, INTERVALS
from playpen.atomic import write_text
from playpen.errors import BadInput, DamagedRunFile
from playpen.records import read_evaluation, read_laws
from playpen.report.findings import FINDINGS, paper_findings
from playpen.run_laws import final_laws
from playpen.rundir import RunDir
from playpen.timings import read_timings
from spec.fields import (
    BadField,
    ErrorRate,
    Fraction,
    NonNegativeFloat,
    OneOf,
    build_known,
    check_fields,
)

__all__ = [
    "SWEEP_SCHEMA",
    "LawResult",
    "RunResult",
    "RunResultHead",
    "read_results",
    "summarise",
    "write_csv",
    "write_json",
]

SWEEP_SCHEMA = 1
OK, FAILED = "ok", "failed"


@dataclass(frozen=True)
class LawResult:
    """One candidate law of one run: its verdict (``marginal``: judged at the episode's
    cap by its point estimates), F with the interval that judged it (low, high), its eps, its
    context as evaluated (``[feature, op, threshold]`` each), and the rule of the interval
    (``intervals``: ``"anytime"`` or ``"fixed"``, at error ``alpha``; a ``sweep.json`` written
    before they were kept reads as the fixed rule at 0.05, the only one then). Its fields are
    declared in the config's vocabulary, which ``sweep.json``'s reader checks them by."""

    id: str
    verdict: str
    marginal: bool
    f: Fraction
    f_interval: tuple[Fraction, Fraction]
    epsilon: float
    context: tuple[tuple[str, str, float], ...]
    intervals: Annotated[str, OneOf(INTERVALS)] = FIXED_95.kind
    alpha: ErrorRate = FIXED_95.alpha

    def __post_init__(self) -> None:
        check_fields(self)

    def as_json(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "verdict": self.verdict,
            "marginal": self.marginal,
            "f": self.f,
            "f_interval": list(self.f_interval),
            "epsilon": self.epsilon,
            "context": [list(atom) for atom in self.context],
            "intervals": self.intervals,
            "alpha": self.alpha,
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any], prefix: str = "") -> LawResult:
        """The law :meth:`as_json` wrote; BadField, named by ``prefix`` and the field,
        when it is malformed."""
        return build_known(cls, data, prefix)


@dataclass(frozen=True)
class RunResultHead:
    """A :class:`RunResult`'s own fields as ``sweep.json`` holds them, declared in the
    config's vocabulary (its findings, laws, pushes and times are read beside them)."""

    variant: str
    seed: int
    folder: str
    status: Annotated[str, OneOf((OK, FAILED))]
    error: str | None
    wall_seconds: NonNegativeFloat

    def __post_init__(self) -> None:
        check_fields(self)


@dataclass(frozen=True)
class RunResult:
    """What one run of a sweep gives back: small, plain, picklable."""

    variant: str
    seed: int
    folder: str
    status: str
    error: str | None = None
    findings: Mapping[str, bool] = field(default_factory=dict)
    laws: tuple[LawResult, ...] = ()
    pushes: Mapping[str, bool] = field(default_factory=dict)
    times: Mapping[str, float] = field(default_factory=dict)
    wall_seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return self.status == OK

    @property
    def key(self) -> tuple[str, int]:
        return self.variant, self.seed

    @property
    def all_findings(self) -> bool:
        """Whether every finding of the paper held (False for a failed run)."""
        return self.ok and bool(self.findings) and all(self.findings.values())

    @classmethod
    def failed(cls, variant: str, seed: int, folder: Path, error: str) -> RunResult:
        return cls(variant, seed, str(folder), FAILED, error)

    def as_json(self) -> dict[str, Any]:
        return {
            "variant": self.variant,
            "seed": self.seed,
            "folder": self.folder,
            "status": self.status,
            "error": self.error,
            "findings": dict(self.findings),
            "laws": [law.as_json() for law in self.laws],
            "pushes": dict(self.pushes),
            "times": dict(self.times),
            "wall_seconds": self.wall_seconds,
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any], prefix: str = "") -> RunResult:
        """The result :meth:`as_json` wrote; BadField, named by ``prefix`` and the
        field's place (``runs[3].laws[0].f``), when it is malformed."""
        head = build_known(RunResultHead, data, prefix)
        laws = data.get("laws")
        if not isinstance(laws, list):
            raise BadField(f"{prefix}laws", f"expected a list, got {laws!r}")
        return cls(
            variant=head.variant,
            seed=head.seed,
            folder=head.folder,
            status=head.status,
            error=head.error,
            findings=_mapping(data, "findings", bool, prefix),
            laws=tuple(
                LawResult.from_json(item, f"{prefix}laws[{n}].") for n, item in enumerate(laws)
            ),
            pushes=_mapping(data, "pushes", bool, prefix),
            times=_mapping(data, "times", float, prefix),
            wall_seconds=head.wall_seconds,
        )


def _mapping(data: Mapping[str, Any], key: str, kind: type, prefix: str) -> dict[str, Any]:
    """``data[key]``, a mapping from names to flags (``bool``) or numbers (``float``);
    BadField when it is not one."""
    value = data.get(key)

    def fits(item: Any) -> bool:
        if kind is bool:
            return isinstance(item, bool)
        return isinstance(item, int | float) and not isinstance(item, bool) and math.isfinite(item)

    words = "true or false" if kind is bool else "a finite number"
    if not isinstance(value, Mapping):
        raise BadField(f"{prefix}{key}", f"expected a mapping, got {value!r}")
    for name, item in value.items():
        if not fits(item):
            raise BadField(f"{prefix}{key}.{name}", f"expected {words}, got {item!r}")
    return {str(name): kind(item) for name, item in value.items()}


def summarise(run: RunDir, variant: str, seed: int, wall_seconds: float = 0.0) -> RunResult:
    """The result of the run in ``run`` as its files say (what is there of it: a run
    that stopped after exploring has no laws yet)."""
    laws: tuple[LawResult, ...] = ()
    findings: dict[str, bool] = {}
    if run.has(RunDir.LAWS) and run.has(RunDir.EVALUATION):
        evaluation = read_evaluation(run)
        learned = final_laws(read_laws(run), evaluation)
        accepted = {law: figures.accepted for law, figures in evaluation.items()}
        findings = paper_findings(learned, accepted)
        laws = tuple(
            _law_result(law, evaluation[law.id]) for law in learned if law.id in evaluation
        )
    pushes = {}
    for name in run.demos():
        pushes[name.removeprefix("demo-").removesuffix(".json")] = bool(
            json.loads(run.file(name).read_text())["success"]
        )
    return RunResult(
        variant,
        seed,
        str(run.path),
        OK,
        None,
        findings,
        laws,
        pushes,
        read_timings(run),
        round(wall_seconds, 3),
    )


def _law_result(law, figures) -> LawResult:
    interval = figures.f_interval
    context = tuple((a.variable, a.op, float(a.threshold)) for a in law.context)
    return LawResult(
        law.id,
        figures.verdict.value,
        figures.marginal,
        interval.estimate,
        (interval.low, interval.high),
        float(law.epsilon),
        context,
        figures.rule.kind,
        figures.rule.alpha,
    )


def write_json(path: Path, description: Mapping[str, Any], results: Sequence[RunResult]) -> None:
    """``sweep.json``: the sweep's ``description`` and its results, in task order."""
    data = {
        "schema": SWEEP_SCHEMA,
        "sweep": dict(description),
        "runs": [result.as_json() for result in results],
    }
    write_text(path, json.dumps(data, indent=1) + "\n")


def read_results(path: Path) -> tuple[dict[str, Any], list[RunResult]]:
    """The description and results a ``sweep.json`` holds (DamagedRunFile when it is
    not one of this schema)."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as err:
        raise DamagedRunFile(f"{path}: not a readable sweep.json ({err})") from None
    if not isinstance(data, dict) or data.get("schema") != SWEEP_SCHEMA:
        found = data.get("schema") if isinstance(data, dict) else None
        raise DamagedRunFile(f"{path}: expected sweep schema {SWEEP_SCHEMA}, found {found!r}")
    description, runs = data.get("sweep"), data.get("runs")
    if not isinstance(description, dict) or not isinstance(runs, list):
        raise DamagedRunFile(f"{path}: expected a sweep's description and a list of its runs")
    try:
        return description, [
            RunResult.from_json(item, f"runs[{n}].") for n, item in enumerate(runs)
        ]
    except BadField as err:
        raise DamagedRunFile(f"{path}: a run's result is malformed: {err}") from None


def write_csv(path: Path, results: Sequence[RunResult]) -> None:
    """``sweep.csv``: a row per run (see the module's docstring for the columns)."""
    law_ids = sorted({law.id for result in results for law in result.laws})
    stages = list(dict.fromkeys(stage for result in results for stage in result.times))
    header = ["variant", "seed", "status", "all_findings", *FINDINGS]
    header += [f"{law}:{what}" for law in law_ids for what in ("verdict", "F")]
    header += [f"{stage} s" for stage in stages] + ["wall s", "folder", "error"]
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(header)
    for result in results:
        laws = {law.id: law for law in result.laws}
        row: list[Any] = [result.variant, result.seed, result.status, int(result.all_findings)]
        row += ["" if f not in result.findings else int(result.findings[f]) for f in FINDINGS]
        for law_id in law_ids:
            law = laws.get(law_id)
            row += ["", ""] if law is None else [law.verdict, f"{law.f:.4f}"]
        row += [f"{result.times[s]:.3f}" if s in result.times else "" for s in stages]
        row += [f"{result.wall_seconds:.1f}", result.folder, result.error or ""]
        writer.writerow(row)
    write_text(path, buffer.getvalue())


def check_description(path: Path, mine: Mapping[str, Any], theirs: Mapping[str, Any]) -> None:
    """Refuse to continue a sweep folder made with another base config or stages."""
    for key in ("base", "stages"):
        if mine.get(key) != theirs.get(key):
            raise BadInput(
                f"--out {path.parent}: holds a sweep with another {key} "
                f"({'config' if key == 'base' else 'stages'}); use a new folder"
            )
