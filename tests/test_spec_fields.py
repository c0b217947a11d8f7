"""The field vocabulary (``spec.fields``): one check, one error, messages from the declarations."""

from __future__ import annotations

import dataclasses
import math
import pickle
import typing
from dataclasses import dataclass
from typing import Annotated

import numpy as np
import pytest

from agent.specs import EvaluateSpec, ExploreSpec, PlanSpec
from grounding.specs import GroundingSpec
from learner.specs import LearnSpec
from playpen.config import Config
from sim.policies import ExplorationPolicy
from sim.specs import (
    BoxSpec,
    CylinderSpec,
    ExperimenterSpec,
    LaserSpec,
    ObjectsSpec,
    RobotSpec,
    WorldSpec,
    check_scene,
)
from sim.types import Command
from spec.fields import (
    BadField,
    Fraction,
    Ge,
    Gt,
    Interval,
    Le,
    Lt,
    NonEmpty,
    NonNegativeFloat,
    NonNegativeInt,
    OneOf,
    PositiveFloat,
    PositiveInt,
    check_fields,
)

SPECS = (
    WorldSpec,
    RobotSpec,
    LaserSpec,
    BoxSpec,
    CylinderSpec,
    ObjectsSpec,
    ExperimenterSpec,
    GroundingSpec,
    LearnSpec,
    ExploreSpec,
    EvaluateSpec,
    PlanSpec,
    Config,
)


def _fields_of(kinds: tuple[type, ...]) -> list[tuple[type, str]]:
    found = []
    for cls in SPECS:
        hints = typing.get_type_hints(cls)
        found.extend((cls, f.name) for f in dataclasses.fields(cls) if hints[f.name] in kinds)
    return found


NUMBERS = _fields_of((int, float))
WHOLE = _fields_of((int,))
FLOATS = _fields_of((float,))


def _refused(cls: type, name: str, value: object) -> BadField:
    with pytest.raises(BadField) as info:
        dataclasses.replace(cls(), **{name: value})
    assert info.value.field == name
    return info.value


@dataclass(frozen=True)
class Sample:
    """Every kind of field the vocabulary knows, at a valid default."""

    positive: PositiveFloat = 1.0
    non_negative: NonNegativeFloat = 0.0
    count: PositiveInt = 1
    rounds: NonNegativeInt = 0
    share: Fraction = 0.5
    open_share: Annotated[float, Interval(ge=0, lt=1)] = 0.5
    angle: Annotated[float, Interval(gt=0, le=360)] = 180.0
    below: Annotated[float, Lt(2)] = 1.0
    at_most: Annotated[int, Le(3)] = 3
    above: Annotated[float, Gt(-1)] = 0.0
    from_two: Annotated[float, Ge(2)] = 2.0
    anything: float = 0.0
    flag: bool = False
    mode: Annotated[str, OneOf(("sequential", "paper"))] = "paper"
    name: str = "bin"
    pair: tuple[float, float] = (0.0, 1.0)
    names: Annotated[tuple[str, ...], NonEmpty] = ("bin",)
    pairs: tuple[tuple[float, float], ...] = ()

    def __post_init__(self) -> None:
        check_fields(self)


def _message(**change: object) -> str:
    with pytest.raises(BadField) as info:
        Sample(**change)
    (name,) = change
    assert info.value.field == name
    return info.value.message


def test_every_spec_accepts_its_defaults():
    for cls in SPECS:
        check_fields(cls())


def test_the_specs_have_numeric_fields_to_check():
    assert len(NUMBERS) > 80
    assert (GroundingSpec, "min_rays") in WHOLE
    assert (Config, "rate_hz") in FLOATS


@pytest.mark.parametrize(("cls", "name"), NUMBERS, ids=lambda x: getattr(x, "__name__", x))
@pytest.mark.parametrize("value", [True, False])
def test_no_numeric_field_takes_a_bool(cls, name, value):
    assert _refused(cls, name, value).message.endswith(f"got {value!r}")


@pytest.mark.parametrize(("cls", "name"), NUMBERS, ids=lambda x: getattr(x, "__name__", x))
def test_no_numeric_field_takes_a_string(cls, name):
    assert "expected a" in _refused(cls, name, "1").message


@pytest.mark.parametrize(("cls", "name"), WHOLE, ids=lambda x: getattr(x, "__name__", x))
def test_whole_number_fields_take_only_ints(cls, name):
    if cls is Config and name == "schema":
        return  # its value is checked by hand: it must be CONFIG_SCHEMA
    default = getattr(cls(), name)
    assert "expected a whole number" in _refused(cls, name, float(default)).message
    assert "expected a whole number" in _refused(cls, name, np.int64(default)).message


@pytest.mark.parametrize(("cls", "name"), FLOATS, ids=lambda x: getattr(x, "__name__", x))
@pytest.mark.parametrize("value", [math.nan, math.inf])
def test_float_fields_must_be_finite(cls, name, value):
    _refused(cls, name, value)


def test_bool_fields_take_only_bools():
    assert _refused(LearnSpec, "lost_is_failure", 1).message == "expected true or false, got 1"
    assert _message(flag="yes") == "expected true or false, got 'yes'"


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"positive": -1}, "expected a positive number, got -1"),
        ({"positive": 0.0}, "expected a positive number, got 0.0"),
        ({"non_negative": -0.5}, "expected a number >= 0, got -0.5"),
        ({"count": 0}, "expected a whole number >= 1, got 0"),
        ({"count": 2.0}, "expected a whole number >= 1, got 2.0"),
        ({"rounds": -1}, "expected a whole number >= 0, got -1"),
        ({"share": 1.5}, "expected a number in [0, 1], got 1.5"),
        ({"open_share": 1.0}, "expected a number in [0, 1), got 1.0"),
        ({"angle": 0.0}, "expected a number in (0, 360], got 0.0"),
        ({"below": 2.0}, "expected a number < 2, got 2.0"),
        ({"at_most": 4}, "expected a whole number <= 3, got 4"),
        ({"above": -1.0}, "expected a number > -1, got -1.0"),
        ({"from_two": 1.5}, "expected a number >= 2, got 1.5"),
        ({"anything": math.nan}, "expected a finite number, got nan"),
        ({"mode": "x"}, "expected one of sequential, paper, got 'x'"),
        ({"name": 3}, "expected a string, got 3"),
        ({"pair": (1.0,)}, "expected a list of 2 finite numbers, got [1.0]"),
        ({"pair": (True, 0.0)}, "expected a list of 2 finite numbers, got [True, 0.0]"),
        ({"pair": [0.0, 1.0]}, "expected a list of 2 finite numbers, got [0.0, 1.0]"),
        ({"names": ()}, "expected at least one item, got none"),
        ({"names": ("bin", 3)}, "expected each item to be a string, got 3"),
        ({"names": "bin"}, "expected a non-empty list, each item a string, got 'bin'"),
        (
            {"pairs": ((0.1, 0.0), (math.nan, 0.0))},
            "expected each item to be a list of 2 finite numbers, got [nan, 0.0]",
        ),
    ],
)
def test_the_message_comes_from_the_declaration(change, message):
    assert _message(**change) == message


def test_bounds_are_inclusive_or_not_as_declared():
    Sample(non_negative=0, rounds=0, share=1.0, open_share=0.0, angle=360, at_most=3, from_two=2)
    Sample(positive=1e-12, count=1, above=-0.999, below=1.999, pairs=((1, 2),))


def test_a_spec_names_its_bad_field():
    with pytest.raises(BadField, match=r"^cell: expected a positive number, got -1$"):
        GroundingSpec(cell=-1)
    with pytest.raises(BadField, match=r"^rays: expected a whole number >= 1, got 0$"):
        LaserSpec(rays=0)
    with pytest.raises(BadField, match=r"^edge_precision: expected a number in \[0, 1\)"):
        LearnSpec(edge_precision=1.0)
    with pytest.raises(BadField, match=r"^planner: expected one of fast-downward, pyperplan"):
        PlanSpec(planner="lama")
    with pytest.raises(BadField, match=r"^bin: expected a BoxSpec, got 3$"):
        ObjectsSpec(bin=3)  # type: ignore[arg-type]


def test_cross_field_checks_raise_the_same_error():
    with pytest.raises(BadField, match="less than half the room") as info:
        WorldSpec(playpen_radius=2.0)
    assert info.value.field == "playpen_radius"
    with pytest.raises(BadField, match="less than half the robot radius"):
        RobotSpec(wheel_radius=0.15)
    with pytest.raises(BadField) as info:
        check_scene(
            WorldSpec(), RobotSpec(), LaserSpec(height=0.1), ObjectsSpec(), ExperimenterSpec()
        )
    assert info.value.field == "laser.height"
    with pytest.raises(BadField, match=r"experimenter\.objects"):
        check_scene(
            WorldSpec(), RobotSpec(), LaserSpec(), ObjectsSpec(), ExperimenterSpec(objects=("x",))
        )
    with pytest.raises(BadField, match="objects"):
        ObjectsSpec().get("chair")
    with pytest.raises(BadField, match=r"divides world\.physics_hz"):
        Config(rate_hz=7.0)
    with pytest.raises(BadField, match=r"robot\.max_turn"):
        Config(explore=ExploreSpec(motor_commands=((0.0, 9.0),)))
    with pytest.raises(BadField, match="hold_frames"):
        ExplorationPolicy([Command(0.1, 0.0)], 0, 0.6, 10.0, np.random.default_rng(0))


def test_bad_field_is_a_value_error_that_survives_pickling():
    err = BadField("radius", "expected a positive number, got -1")
    assert isinstance(err, ValueError)
    assert str(err) == "radius: expected a positive number, got -1"
    back = pickle.loads(pickle.dumps(err))
    assert (back.field, back.message, str(back)) == (err.field, err.message, str(err))


def test_an_undeclared_kind_of_constraint_is_a_programming_error():
    @dataclass(frozen=True)
    class Odd:
        value: Annotated[str, Gt(0)] = "a"

        def __post_init__(self) -> None:
            check_fields(self)

    with pytest.raises(TypeError, match=r"Odd\.value: unsupported constraint Gt"):
        Odd()
