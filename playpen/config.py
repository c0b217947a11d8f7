"""The one typed, frozen configuration of an experiment.

Built from defaults, then a TOML file (``--config FILE``), then ``--set
key=value`` overrides, in that order; every key is checked against the
dataclasses below, so a misspelt key is an error that names it and suggests
the closest, and a value of the wrong type or range is an error that names
the key and says what was expected (the spec's own check, ``spec.fields``,
whose :class:`~spec.fields.BadField` becomes a :class:`ConfigError` naming the
dotted key). ``to_toml`` writes the effective config
back out; loading that text gives an equal :class:`Config`.

>>> config = apply_overrides(Config(), ["explore.episodes=2"])
>>> config.explore.episodes
2
"""

from __future__ import annotations

import dataclasses
import difflib
import json
import tomllib
import typing
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields, is_dataclass
from pathlib import Path
from typing import Any

from agent.specs import BodySpec, EvaluateSpec, ExploreSpec, PlanSpec
from grounding.specs import GroundingSpec
from learner.specs import LearnSpec
from playpen.errors import ConfigError
from sim.specs import (
    ExperimenterSpec,
    FaultSpec,
    LaserSpec,
    ObjectsSpec,
    RobotSpec,
    WorldSpec,
    check_scene,
)
from spec.fields import BadField, NonNegativeInt, PositiveFloat, build, check_fields

__all__ = [
    "CONFIG_SCHEMA",
    "Config",
    "apply_overrides",
    "config_diff",
    "config_keys",
    "from_mapping",
    "load_config",
    "to_toml",
]

CONFIG_SCHEMA = 1


@dataclass(frozen=True)
class Config:
    """Everything an experiment depends on besides code: same config, same results."""

    schema: int = CONFIG_SCHEMA
    seed: NonNegativeInt = 0
    rate_hz: PositiveFloat = 10.0
    world: WorldSpec = field(default_factory=WorldSpec)
    robot: RobotSpec = field(default_factory=RobotSpec)
    laser: LaserSpec = field(default_factory=LaserSpec)
    objects: ObjectsSpec = field(default_factory=ObjectsSpec)
    experimenter: ExperimenterSpec = field(default_factory=ExperimenterSpec)
    explore: ExploreSpec = field(default_factory=ExploreSpec)
    grounding: GroundingSpec = field(default_factory=GroundingSpec)
    learn: LearnSpec = field(default_factory=LearnSpec)
    evaluate: EvaluateSpec = field(default_factory=EvaluateSpec)
    plan: PlanSpec = field(default_factory=PlanSpec)
    faults: FaultSpec = field(default_factory=FaultSpec)

    def __post_init__(self) -> None:
        check_fields(self)
        if self.schema != CONFIG_SCHEMA:
            raise BadField("schema", f"expected config schema {CONFIG_SCHEMA}, got {self.schema}")
        steps = self.world.physics_hz / self.rate_hz
        if steps < 1 or abs(steps - round(steps)) > 1e-9:
            raise BadField(
                "rate_hz",
                f"expected a rate that divides world.physics_hz ({self.world.physics_hz}) "
                f"into whole physics steps, got {self.rate_hz}",
            )
        check_scene(self.world, self.robot, self.laser, self.objects, self.experimenter)
        for drive, turn in self.explore.motor_commands:
            if abs(drive) > self.robot.max_drive or abs(turn) > self.robot.max_turn:
                raise BadField(
                    "explore.motor_commands",
                    f"expected |drive| <= robot.max_drive ({self.robot.max_drive}) and "
                    f"|turn| <= robot.max_turn ({self.robot.max_turn}), got {[drive, turn]}",
                )

    @property
    def body(self) -> BodySpec:
        """The world the robot lives in, and its rate: what the agent's body is made of."""
        return BodySpec(
            self.world,
            self.robot,
            self.laser,
            self.objects,
            self.experimenter,
            self.rate_hz,
            self.grounding.localise,
            self.grounding.pose_source,
            self.faults,
            self.grounding.noise_z,
        )

    @property
    def frames_per_episode(self) -> int:
        """Sensing frames in one exploration episode."""
        return round(self.explore.minutes * 60.0 * self.rate_hz)

    @property
    def hold_frames(self) -> int:
        """Frames a babbled command is held (at least one)."""
        return max(1, round(self.explore.hold_seconds * self.rate_hz))


# --- building from plain data ---------------------------------------------


def config_keys(cls: type = Config, prefix: str = "") -> list[str]:
    """Every dotted key a config accepts, in declaration order."""
    keys = []
    hints = typing.get_type_hints(cls)
    for f in fields(cls):
        kind = hints[f.name]
        if is_dataclass(kind):
            keys.extend(config_keys(kind, f"{prefix}{f.name}."))
        else:
            keys.append(prefix + f.name)
    return keys


def _unknown_key(key: str) -> ConfigError:
    close = difflib.get_close_matches(key, config_keys(), n=1, cutoff=0.5)
    hint = f"; did you mean '{close[0]}'?" if close else ""
    return ConfigError(f"unknown config key '{key}'{hint}")


def _as_data(obj: Any) -> Any:
    if is_dataclass(obj):
        return {f.name: _as_data(getattr(obj, f.name)) for f in fields(obj)}
    if isinstance(obj, tuple):
        return [_as_data(item) for item in obj]
    return obj


def _merge(base: dict[str, Any], update: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    merged = dict(base)
    for key, value in update.items():
        if key not in merged:
            raise _unknown_key(prefix + key)
        if isinstance(merged[key], dict):
            if not isinstance(value, Mapping):
                raise ConfigError(
                    f"config key '{prefix}{key}': expected a table of keys, got {value!r}"
                )
            merged[key] = _merge(merged[key], value, f"{prefix}{key}.")
        else:
            merged[key] = value
    return merged


def from_mapping(data: Mapping[str, Any], base: Config | None = None) -> Config:
    """``base`` (default: the defaults) with the keys of ``data`` replaced."""
    merged = _merge(_as_data(base or Config()), data)  # unknown keys and tables refused here
    try:
        return build(Config, merged)
    except BadField as err:
        raise ConfigError(f"config key '{err.field}': {err.message}") from err


def load_config(path: Path, base: Config | None = None) -> Config:
    """``base`` overridden by the TOML file at ``path``."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as err:
        raise ConfigError(f"cannot read config file {path}: {err.strerror}") from err
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise ConfigError(f"config file {path} is not valid TOML: {err}") from err
    return from_mapping(data, base)


def _parse_value(text: str) -> Any:
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text  # a bare word: taken as a string, then type-checked


def apply_overrides(config: Config, overrides: Iterable[str]) -> Config:
    """``config`` with each ``key=value`` applied; values are TOML literals."""
    for item in overrides:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise ConfigError(f"override {item!r}: expected key=value, e.g. explore.episodes=2")
        data: dict[str, Any] = {}
        node = data
        parts = key.split(".")
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        node[parts[-1]] = _parse_value(text.strip())
        keys = config_keys()
        if key not in keys:
            inside = [k for k in keys if k.startswith(key + ".")]
            if inside:
                raise ConfigError(
                    f"config key '{key}' is a section, not a value; "
                    f"set one of its keys, e.g. '{inside[0]}'"
                )
            raise _unknown_key(key)
        config = from_mapping(data, config)
    return config


def config_diff(a: Config, b: Config) -> list[str]:
    """The dotted keys whose values differ between two configs."""

    def flat(data: dict[str, Any], prefix: str = "") -> dict[str, Any]:
        out: dict[str, Any] = {}
        for key, value in data.items():
            if isinstance(value, dict):
                out.update(flat(value, f"{prefix}{key}."))
            else:
                out[prefix + key] = value
        return out

    fa, fb = flat(_as_data(a)), flat(_as_data(b))
    return [key for key in fa if fa[key] != fb[key]]


def replace(config: Config, **changes: Any) -> Config:
    """``dataclasses.replace`` with the config's checks turned into ConfigError."""
    try:
        return dataclasses.replace(config, **changes)
    except BadField as err:
        raise ConfigError(f"config key '{err.field}': {err.message}") from err


# --- writing ----------------------------------------------------------------


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {value!r} as TOML")  # pragma: no cover


def _toml_table(data: dict[str, Any], name: str, out: list[str]) -> None:
    scalars = {k: v for k, v in data.items() if not isinstance(v, dict)}
    tables = {k: v for k, v in data.items() if isinstance(v, dict)}
    if name and scalars:
        out.append(f"\n[{name}]")
    out.extend(f"{key} = {_toml_value(value)}" for key, value in scalars.items())
    for key, value in tables.items():
        _toml_table(value, f"{name}.{key}" if name else key, out)


def to_toml(config: Config) -> str:
    """The config as TOML text, keys in declaration order."""
    out: list[str] = ["# playpen config: defaults < --config FILE < --set key=value"]
    _toml_table(_as_data(config), "", out)
    return "\n".join(out) + "\n"
