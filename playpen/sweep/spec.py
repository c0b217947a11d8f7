"""What a sweep runs: its variants of the experiment, its seeds, its stages.

A sweep is a base config (the defaults, a ``--config`` file, ``--set``
overrides), a set of *variants* (each a name and the overrides that make it:
the cartesian product of ``--grid key=v1,v2`` options, or named by a caller
such as ``benchmarks/bench_changed.py``), a list of seeds and the pipeline's
stages to run. Every (variant, seed) is one :class:`RunTask`: an independent
run folder, ``DIR/runs/<variant>/seed-<seed>``, made by the same pipeline as
``playpen run``. Everything here is checked before anything runs: a grid key
the config does not have, or a value it refuses, is a
:class:`~playpen.errors.BadInput` (exit 2) naming the option.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from playpen.config import Config, apply_overrides, replace
from playpen.errors import BadInput, PlaypenError
from playpen.pipeline import STAGES

__all__ = [
    "DEFAULT_VARIANT",
    "RunTask",
    "SweepSpec",
    "Variant",
    "parse_grid",
    "parse_seeds",
    "parse_stages",
    "split_values",
]

DEFAULT_VARIANT = "default"
"""The name of the one variant of a sweep without a grid: the base config itself."""


@dataclass(frozen=True)
class Variant:
    """One changed experiment: a name (its folder under ``runs/``) and its overrides."""

    name: str
    overrides: tuple[str, ...] = ()

    @property
    def folder(self) -> str:
        """The variant's folder name: its name with anything but letters, digits,
        ``.``, ``_``, ``=`` and ``-`` made ``_``."""
        return re.sub(r"[^A-Za-z0-9._=-]+", "_", self.name).strip("_") or "_"


@dataclass(frozen=True)
class RunTask:
    """One run of a sweep: its variant, seed, full config and run folder.

    Small and picklable: it is what a worker is sent."""

    variant: str
    seed: int
    config: Config
    folder: Path
    stages: tuple[str, ...]

    @property
    def key(self) -> tuple[str, int]:
        """(variant, seed): the run's name in ``sweep.json``."""
        return self.variant, self.seed


@dataclass(frozen=True)
class SweepSpec:
    """A sweep: the base config, its variants, its seeds and the stages each run runs."""

    base: Config
    variants: tuple[Variant, ...]
    seeds: tuple[int, ...]
    stages: tuple[str, ...] = STAGES

    def __post_init__(self) -> None:
        if not self.seeds:
            raise BadInput("--seeds: expected at least one seed")
        if not self.variants:
            raise BadInput("a sweep needs at least one variant")
        folders = [v.folder for v in self.variants]
        twice = sorted({f for f in folders if folders.count(f) > 1})
        if twice:
            raise BadInput(f"variants: two are named {twice[0]!r}; give each its own name")

    def tasks(self, root: Path) -> list[RunTask]:
        """Every (variant, seed) of the sweep under ``root/runs``, variant by variant."""
        out = []
        for variant in self.variants:
            config = _variant_config(self.base, variant)
            for seed in self.seeds:
                folder = root / "runs" / variant.folder / f"seed-{seed}"
                out.append(
                    RunTask(variant.name, seed, replace(config, seed=seed), folder, self.stages)
                )
        return out


def _variant_config(base: Config, variant: Variant) -> Config:
    try:
        return apply_overrides(base, variant.overrides)
    except PlaypenError as err:
        raise BadInput(f"variant {variant.name!r}: {err}") from None


def parse_seeds(text: str) -> tuple[int, ...]:
    """``0-99``, ``7`` or ``0-4,10,20-22`` as the seeds they name, in order, each once."""
    seeds: list[int] = []
    for part in text.split(","):
        first, dash, last = part.strip().partition("-")
        try:
            low = int(first)
            high = int(last) if dash else low
        except ValueError:
            raise BadInput(
                f"--seeds {text!r}: expected seeds as FIRST-LAST or N, comma-separated, "
                "e.g. 0-99 or 0-4,10"
            ) from None
        if low < 0 or high < low:
            raise BadInput(f"--seeds {text!r}: expected 0 <= FIRST <= LAST, got {part.strip()!r}")
        seeds.extend(s for s in range(low, high + 1) if s not in seeds)
    return tuple(seeds)


def split_values(text: str) -> list[str]:
    """``v1,v2`` split at the commas outside brackets and quotes, so a TOML list such as
    ``[[0.15, 0.0], [0.0, 0.3]]`` is one value."""
    values, depth, quote, current = [], 0, "", []
    for char in text:
        if quote:
            quote = "" if char == quote else quote
        elif char in "\"'":
            quote = char
        elif char in "[{":
            depth += 1
        elif char in "]}":
            depth -= 1
        elif char == "," and depth == 0:
            values.append("".join(current).strip())
            current = []
            continue
        current.append(char)
    values.append("".join(current).strip())
    return values


def parse_grid(items: Sequence[str], base: Config) -> tuple[Variant, ...]:
    """The variants of ``--grid key=v1,v2`` options: every combination of their values
    (one variant, :data:`DEFAULT_VARIANT`, when there are none). Each key and value is
    checked against ``base`` here, before anything runs."""
    axes: list[list[str]] = []
    seen: set[str] = set()
    for item in items:
        key, sep, text = item.partition("=")
        key = key.strip()
        values = split_values(text) if sep else []
        if not key or not values or any(not v for v in values):
            raise BadInput(
                f"--grid {item!r}: expected key=v1,v2,..., e.g. --grid laser.noise_std=0.01,0.03"
            )
        if key in seen:
            raise BadInput(f"--grid {key}: given twice; list all its values in one --grid")
        seen.add(key)
        axis = []
        for value in values:
            override = f"{key}={value}"
            try:
                apply_overrides(base, [override])
            except PlaypenError as err:
                raise BadInput(f"--grid {item!r}: {err}") from None
            axis.append(override)
        axes.append(axis)
    if not axes:
        return (Variant(DEFAULT_VARIANT),)
    return tuple(Variant(",".join(combo), tuple(combo)) for combo in itertools.product(*axes))


def parse_stages(text: str) -> tuple[str, ...]:
    """``all`` or comma-separated stage names as the pipeline's stages, in its order
    (``push-demos`` for ``push demos``)."""
    if text.strip() == "all":
        return STAGES
    names = [name.strip().replace("-", " ") for name in text.split(",") if name.strip()]
    unknown = [name for name in names if name not in STAGES]
    if unknown or not names:
        raise BadInput(
            f"--stages {text!r}: expected 'all' or some of {', '.join(STAGES)}, comma-separated"
        )
    if "explore" not in names:
        raise BadInput(f"--stages {text!r}: a sweep's runs start from nothing; include explore")
    return tuple(name for name in STAGES if name in names)
