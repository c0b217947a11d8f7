"""One vocabulary for the fields of every layer's spec.

A spec is a frozen dataclass whose fields declare their constraints once, in
their annotations, with ``typing.Annotated`` and the markers of
``annotated_types`` (``Gt``, ``Ge``, ``Lt``, ``Le``, ``Interval``, ``MinLen``)
or :class:`OneOf` for a choice of strings. Its ``__post_init__`` calls
:func:`check_fields`, which checks every field's type and bounds and raises
:class:`BadField` for the first bad one, with a message made from the same
declaration (so what is allowed is written once):

>>> from dataclasses import dataclass
>>> @dataclass(frozen=True)
... class Rates:
...     hz: PositiveFloat = 10.0
...     steps: PositiveInt = 1
...     share: Annotated[float, Interval(ge=0, lt=1)] = 0.5
...     def __post_init__(self) -> None:
...         check_fields(self)
>>> Rates(hz=-1)
Traceback (most recent call last):
spec.fields.BadField: hz: expected a positive number, got -1
>>> Rates(steps=True)
Traceback (most recent call last):
spec.fields.BadField: steps: expected a whole number >= 1, got True
>>> Rates(share=1.0)
Traceback (most recent call last):
spec.fields.BadField: share: expected a number in [0, 1), got 1.0

The types a field may have: ``float`` (an int or a float, never a bool, and
finite), ``int`` (an int, never a bool), ``bool``, ``str``, a dataclass,
tuples of these (``tuple[float, float]``, ``tuple[str, ...]``), and any of
them ``| None`` (a record's field that may be empty: JSON's null).
:func:`build` makes a spec from plain data (a run file's JSON), with the same
checks and the same error. The messages
speak the config's language (a tuple is "a list"), since the application turns
a :class:`BadField` into ``config key 'world.room_size': <message>``.
Cross-field checks stay hand-written in the specs and raise :class:`BadField`
too.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import types
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Annotated, Any

from annotated_types import Ge, GroupedMetadata, Gt, Interval, Le, Lt, MinLen

__all__ = [
    "BadField",
    "ErrorRate",
    "Fraction",
    "Ge",
    "Gt",
    "Interval",
    "Le",
    "Lt",
    "MinLen",
    "NonEmpty",
    "NonNegativeFloat",
    "NonNegativeInt",
    "OneOf",
    "PositiveFloat",
    "PositiveInt",
    "accepted",
    "build",
    "build_known",
    "check_fields",
]


class BadField(ValueError):
    """A spec field holds a value its layer cannot use.

    ``field`` is the field's name within its spec (``"radius"``), or a dotted
    name for a check across sections (``"laser.height"``); ``message`` says
    what was expected and what came.
    """

    def __init__(self, field: str, message: str) -> None:
        super().__init__(field, message)
        self.field = field
        self.message = message

    def __str__(self) -> str:
        return f"{self.field}: {self.message}"


@dataclass(frozen=True)
class OneOf:
    """The field's value is one of ``choices`` (strings)."""

    choices: tuple[str, ...]


PositiveFloat = Annotated[float, Gt(0)]
NonNegativeFloat = Annotated[float, Ge(0)]
Fraction = Annotated[float, Interval(ge=0, le=1)]
ErrorRate = Annotated[float, Gt(0.0), Lt(1.0)]
"""A chance of error allowed (an interval's alpha): strictly between 0 and 1."""
PositiveInt = Annotated[int, Ge(1)]
NonNegativeInt = Annotated[int, Ge(0)]
NonEmpty = MinLen(1)


def check_fields(spec: Any) -> None:
    """Check every field of the dataclass ``spec``; raise :class:`BadField` at the first bad one."""
    for name, rule in _rules(type(spec)):
        message = rule.problem(getattr(spec, name))
        if message is not None:
            raise BadField(name, message)


def build(cls: type, data: Any, prefix: str = "") -> Any:
    """An instance of the spec class ``cls`` from plain data (a JSON or TOML mapping):
    each key a field (a mapping for a nested spec), an int where a float is declared
    and a list where a tuple is, taken as one; a field left out keeps its default.
    Raises :class:`BadField`, named by the dotted key (``prefix`` before it), for a
    mapping that is not one, a key that is no field, a field without a default left
    out, or a value its declaration refuses (:func:`check_fields`, in the spec's own
    ``__post_init__``). The config (:func:`playpen.config.from_mapping`, after its
    own check of unknown keys) and the run files' readers build their records so."""
    if not isinstance(data, Mapping):
        raise BadField(prefix.rstrip(".") or cls.__name__, f"expected a mapping, got {_show(data)}")
    hints = typing.get_type_hints(cls, include_extras=True)
    names = [f.name for f in dataclasses.fields(cls)]
    for key in data:
        if key not in names:
            raise BadField(prefix + str(key), f"not a field of {cls.__name__}")
    kwargs = {}
    for f in dataclasses.fields(cls):
        if f.name not in data:
            if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise BadField(prefix + f.name, "missing")
            continue
        kind = _bare(hints[f.name])
        value = data[f.name]
        if dataclasses.is_dataclass(kind):
            kwargs[f.name] = build(kind, value, f"{prefix}{f.name}.")
        else:
            kwargs[f.name] = _plain(kind, value)
    try:
        return cls(**kwargs)
    except BadField as err:
        raise BadField(err.field if "." in err.field else prefix + err.field, err.message) from err


def _bare(hint: Any) -> Any:
    """The type of ``hint`` without its constraints, or its ``X`` where it is ``X | None``."""
    optional = _optional(hint)
    hint = hint if optional is None else optional
    return typing.get_args(hint)[0] if typing.get_origin(hint) is Annotated else hint


def build_known(cls: type, data: Any, prefix: str = "") -> Any:
    """:func:`build` from the fields ``cls`` declares, in a mapping that may hold more (a
    run file's record, read for the fields its readers use); anything but a mapping is
    refused as :func:`build` refuses it."""
    if isinstance(data, Mapping):
        names = {f.name for f in dataclasses.fields(cls)}
        data = {key: value for key, value in data.items() if key in names}
    return build(cls, data, prefix)


def _plain(kind: Any, value: Any) -> Any:
    """``value`` as plain data holds it, in the type ``kind`` declares where it converts:
    an int for a float, a list for a tuple; anything else is left for the check."""
    if kind is float and isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    if typing.get_origin(kind) is tuple and isinstance(value, list | tuple):
        args = typing.get_args(kind)
        if args[-1] is Ellipsis:
            return tuple(_plain(_bare(args[0]), item) for item in value)
        if len(args) == len(value):
            return tuple(_plain(_bare(a), item) for a, item in zip(args, value, strict=True))
        return tuple(value)
    return value


def accepted(cls: type) -> tuple[tuple[str, str], ...]:
    """What each field of the spec class ``cls`` accepts, in the words of its errors
    (``("hz", "a positive number")``), in declaration order: the config reference
    is written from these (:mod:`playpen.reference`)."""
    return tuple((name, rule.text) for name, rule in _rules(cls))


# --- rules, built once per spec class from its annotations --------------------


@dataclass(frozen=True)
class _Rule:
    text: str  # what the field accepts, as in "expected <text>, got ..."
    accepts: Callable[[Any], bool]  # the value's type and bounds (and items)
    detail: Callable[[Any], str | None] = lambda value: None  # a finer message, if any

    def problem(self, value: Any) -> str | None:
        if self.accepts(value):
            return None
        return self.detail(value) or f"expected {self.text}, got {_show(value)}"


@functools.cache
def _rules(cls: type) -> tuple[tuple[str, _Rule], ...]:
    hints = typing.get_type_hints(cls, include_extras=True)
    rules = []
    for f in dataclasses.fields(cls):
        try:
            rules.append((f.name, _rule(hints[f.name])))
        except TypeError as err:
            raise TypeError(f"{cls.__name__}.{f.name}: {err}") from None
    return tuple(rules)


def _rule(hint: Any) -> _Rule:
    optional = _optional(hint)
    if optional is not None:
        inner = _rule(optional)
        return _Rule(
            f"{inner.text} or null",
            lambda v: v is None or inner.accepts(v),
            lambda v: None if v is None else inner.detail(v),
        )
    kind, marks = hint, []
    if typing.get_origin(hint) is Annotated:
        kind, *found = typing.get_args(hint)
        for mark in found:
            marks.extend(mark if isinstance(mark, GroupedMetadata) else [mark])
    if kind is float or kind is int:
        return _number(kind is int, marks)
    if kind is bool:
        _no_marks(marks)
        return _Rule("true or false", lambda v: isinstance(v, bool))
    if kind is str:
        return _string(marks)
    if typing.get_origin(kind) is tuple:
        return _tuple(typing.get_args(kind), marks)
    if dataclasses.is_dataclass(kind):
        _no_marks(marks)
        return _Rule(f"a {kind.__name__}", lambda v: isinstance(v, kind))
    raise TypeError(f"no rule for fields of type {kind!r}")


def _optional(hint: Any) -> Any:
    """The hint ``X`` of ``X | None`` (a field a record may leave empty), else None."""
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        if len(args) == 1 and len(typing.get_args(hint)) == 2:
            return args[0]
    return None


def _no_marks(marks: list[Any]) -> None:
    if marks:
        raise TypeError(f"unsupported constraint {marks[0]!r}")


def _number(whole: bool, marks: list[Any]) -> _Rule:
    lower: tuple[float, bool] | None = None  # (bound, inclusive)
    upper: tuple[float, bool] | None = None
    for mark in marks:
        if isinstance(mark, Gt | Ge):
            lower = (mark.gt, False) if isinstance(mark, Gt) else (mark.ge, True)
        elif isinstance(mark, Lt | Le):
            upper = (mark.lt, False) if isinstance(mark, Lt) else (mark.le, True)
        else:
            raise TypeError(f"unsupported constraint {mark!r} on a number")

    def accepts(value: Any) -> bool:
        if isinstance(value, bool) or not isinstance(value, int if whole else int | float):
            return False
        if not whole and not math.isfinite(value):
            return False
        if lower is not None and not (value >= lower[0] if lower[1] else value > lower[0]):
            return False
        return upper is None or (value <= upper[0] if upper[1] else value < upper[0])

    return _Rule(_number_text(whole, lower, upper), accepts)


def _number_text(
    whole: bool, lower: tuple[float, bool] | None, upper: tuple[float, bool] | None
) -> str:
    noun = "a whole number" if whole else "a number"
    if lower is not None and upper is not None:
        left, right = "[" if lower[1] else "(", "]" if upper[1] else ")"
        return f"{noun} in {left}{lower[0]:g}, {upper[0]:g}{right}"
    if lower == (0, False) and not whole:
        return "a positive number"
    if lower is not None:
        return f"{noun} {'>=' if lower[1] else '>'} {lower[0]:g}"
    if upper is not None:
        return f"{noun} {'<=' if upper[1] else '<'} {upper[0]:g}"
    return noun if whole else "a finite number"


def _string(marks: list[Any]) -> _Rule:
    choices = None
    for mark in marks:
        if not isinstance(mark, OneOf):
            raise TypeError(f"unsupported constraint {mark!r} on a string")
        choices = mark.choices
    if choices is None:
        return _Rule("a string", lambda v: isinstance(v, str))
    return _Rule(f"one of {', '.join(choices)}", lambda v: isinstance(v, str) and v in choices)


def _tuple(args: tuple[Any, ...], marks: list[Any]) -> _Rule:
    if len(args) == 2 and args[1] is Ellipsis:
        return _list(_rule(args[0]), marks)
    _no_marks(marks)
    items = [_rule(a) for a in args]
    if len(set(args)) == 1 and args[0] in (float, int):
        noun = "finite numbers" if args[0] is float else "whole numbers"
        text = f"a list of {len(items)} {noun}"
    else:
        text = f"a list [{', '.join(item.text for item in items)}]"

    def accepts(value: Any) -> bool:
        return (
            isinstance(value, tuple)
            and len(value) == len(items)
            and all(item.accepts(v) for item, v in zip(items, value, strict=True))
        )

    return _Rule(text, accepts)


def _list(item: _Rule, marks: list[Any]) -> _Rule:
    least = 0
    for mark in marks:
        if not isinstance(mark, MinLen):
            raise TypeError(f"unsupported constraint {mark!r} on a list")
        least = mark.min_length
    size = "a non-empty list" if least == 1 else f"a list of at least {least} items"
    text = f"{size if least else 'a list'}, each item {item.text}"

    def accepts(value: Any) -> bool:
        return isinstance(value, tuple) and len(value) >= least and all(map(item.accepts, value))

    def detail(value: Any) -> str | None:
        if not isinstance(value, tuple):
            return None
        if len(value) < least:
            wanted = "at least one item" if least == 1 else f"at least {least} items"
            return f"expected {wanted}, got {len(value) or 'none'}"
        bad = next(v for v in value if not item.accepts(v))
        return f"expected each item to be {item.text}, got {_show(bad)}"

    return _Rule(text, accepts, detail)


def _show(value: Any) -> str:
    """``value`` as the config would write it: a tuple as a list."""
    if isinstance(value, tuple):
        return "[" + ", ".join(_show(v) for v in value) + "]"
    return repr(value)
