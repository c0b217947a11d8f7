"""The typed config: defaults, TOML files, overrides and their errors."""

from __future__ import annotations

import tomllib

import pytest

from playpen.config import (
    Config,
    apply_overrides,
    config_diff,
    config_keys,
    from_mapping,
    load_config,
    replace,
    to_toml,
)
from playpen.errors import ConfigError

REQUIRED_KEYS = [
    "seed",
    "rate_hz",
    "explore.episodes",
    "explore.minutes",
    "explore.hold_seconds",
    "explore.motor_commands",
    "world.playpen_radius",
    "robot.radius",
    "laser.rays",
    "laser.fov_deg",
    "laser.noise_std",
]


def test_defaults_follow_the_paper_but_for_the_length_of_babbling():
    c = Config()
    assert c.explore.motor_commands == ((0.15, 0.0), (0.0, 0.3), (0.0, -0.3))
    assert c.explore.episodes == 8  # the paper: 4 (docs/decisions.md, Exploration length)
    assert c.explore.minutes == 5.0
    assert c.explore.hold_seconds == 2.0
    assert c.world.playpen_radius == 0.6
    assert c.laser.rays == 180
    assert c.laser.fov_deg == 180.0
    assert 0.35 <= 2 * c.robot.radius <= 0.45


def test_the_issue_keys_exist():
    keys = config_keys()
    for key in REQUIRED_KEYS:
        assert key in keys


def test_toml_round_trip_gives_an_equal_config():
    c = apply_overrides(Config(), ["seed=7", "explore.motor_commands=[[0.1, 0], [0, -0.2]]"])
    assert from_mapping(tomllib.loads(to_toml(c))) == c


def test_file_then_overrides(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text("seed = 3\n[explore]\nepisodes = 2\nminutes = 1\n")
    c = apply_overrides(load_config(path), ["explore.episodes=5"])
    assert (c.seed, c.explore.episodes, c.explore.minutes) == (3, 5, 1.0)
    assert isinstance(c.explore.minutes, float)


def test_config_diff_names_changed_keys():
    a = Config()
    b = apply_overrides(a, ["seed=1", "laser.noise_std=0.02"])
    assert config_diff(a, b) == ["seed", "laser.noise_std"]
    assert config_diff(a, a) == []


@pytest.mark.parametrize(
    ("override", "fragment"),
    [
        ("explore.hold_second=2", "did you mean 'explore.hold_seconds'"),
        ("robot.radius=-1", "'robot.radius': expected a positive number"),
        ("explore.motor_commands=[]", "'explore.motor_commands': expected at least one"),
        ("rate_hz=0", "'rate_hz': expected a positive number"),
        ("rate_hz=7", "divides world.physics_hz"),
        ("explore.episodes=2.5", "'explore.episodes': expected a whole number"),
        ("explore.episodes=0", "'explore.episodes': expected a whole number >= 1, got 0"),
        ("explore.episodes=true", "'explore.episodes': expected a whole number >= 1, got True"),
        ("laser.rays=many", "'laser.rays': expected a whole number >= 1, got 'many'"),
        ("laser.noise_std=-0.1", "'laser.noise_std': expected a number >= 0"),
        (
            "explore.motor_commands=[[0.1]]",
            "'explore.motor_commands': expected each item to be a list of 2 finite numbers, "
            "got [0.1]",
        ),
        ("explore.motor_commands=[[true, 0]]", "got [True, 0.0]"),
        ("explore.motor_commands=3", "'explore.motor_commands': expected a non-empty list"),
        ("world.room_size=-1", "'world.room_size': expected a positive number, got -1.0"),
        ("world.room_size=nan", "'world.room_size': expected a positive number, got nan"),
        ("learn.lost_is_failure=1", "'learn.lost_is_failure': expected true or false, got 1"),
        ("learn.depth=1", "'learn.depth': expected a number in [0, 1), got 1.0"),
        ("evaluate.min_f_measure=2", "expected a number in [0, 1], got 2.0"),
        ("evaluate.protocol=x", "'evaluate.protocol': expected one of sequential, paper, got 'x'"),
        ("grounding.min_rays=false", "'grounding.min_rays': expected a whole number >= 1"),
        ("laser.fov_deg=400", "'laser.fov_deg': expected a number in (0, 360], got 400.0"),
        ("seed=true", "'seed': expected a whole number >= 0, got True"),
        ("explore.motor_commands=[[0, 9]]", "robot.max_turn"),
        ("world.playpen_radius=3", "less than half the room"),
        ("laser.height=0.1", "'laser.height': expected above the top of the robot"),
        ("experimenter.objects=['chair']", "'experimenter.objects'"),
        ("world=3", "is a section"),
        ("seed", "expected key=value"),
        ("schema=2", "config schema 1"),
    ],
)
def test_bad_overrides_name_the_key(override, fragment):
    with pytest.raises(ConfigError) as info:
        apply_overrides(Config(), [override])
    message = str(info.value)
    assert fragment in message
    assert "\n" not in message


def test_bad_file_is_named(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("seed = = 3")
    with pytest.raises(ConfigError, match=r"bad\.toml is not valid TOML"):
        load_config(path)
    with pytest.raises(ConfigError, match="cannot read config file"):
        load_config(tmp_path / "missing.toml")
    path.write_text("[explore]\nepisodez = 2\n")
    with pytest.raises(ConfigError, match=r"did you mean 'explore\.episodes'"):
        load_config(path)


def test_replace_checks_values():
    with pytest.raises(ConfigError, match="'seed'"):
        replace(Config(), seed=-3)


def test_config_is_frozen():
    with pytest.raises(AttributeError):
        Config().seed = 2  # type: ignore[misc]
