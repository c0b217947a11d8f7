"""The docs site's command-line and config references, generated from the code.

``python -m playpen.reference`` (``make reference``) writes
``docs/reference/cli.md`` from the Typer app's own declarations (every
command, argument and option, with its help) and ``docs/reference/config.md``
from the config's dataclasses (every key, what it accepts as
:mod:`spec.fields` words it, its default, and each section's docstring);
``tests/test_reference.py`` fails when either file is not what the code gives.
"""

from __future__ import annotations

import dataclasses
import inspect
import json
import re
import sys
import typing
from pathlib import Path
from typing import Any

import typer

from playpen.cli import app
from playpen.config import Config
from spec.fields import accepted

__all__ = ["PAGES", "cli_page", "config_page", "main"]

_NOTE = "Generated from {source} by `make reference`; a test fails when it is stale."


def _markdown(text: str) -> str:
    """A docstring as Markdown: reST's double back-quotes as code, roles as their names."""
    text = re.sub(r":\w+:`~?([^`]+)`", r"`\1`", text)
    return text.replace("``", "`")


def _cell(text: str) -> str:
    return " ".join(text.split()).replace("|", "\\|")


def _kind(param: Any) -> str:
    """A parameter's type in words: its annotation's name, repeatable when it may recur."""
    if getattr(param, "is_flag", False):
        return "flag"
    annotation = param.type_descriptor.annotation
    inner = typing.get_args(annotation)
    name = (inner[0] if inner else annotation).__name__.lower()
    words = {"str": "text", "int": "integer", "float": "number", "path": "path"}
    return words.get(name, name) + (", repeatable" if param.multiple else "")


def cli_page() -> str:
    """The command-line reference, as Markdown."""
    group = typer.main.get_command(app)
    context = group.context_class(group, info_name="playpen")
    lines = [
        "# Command line",
        "",
        _NOTE.format(source="the command line's declarations (`playpen/cli.py`)"),
        "",
        "```",
        "playpen [--debug] COMMAND ...",
        "```",
        "",
        "`--debug`, before the command, shows tracebacks of errors. Exit codes: 0 done;",
        "1 a push that did not reach its goal; 2 bad input (one line on stderr names",
        "what was wrong and what was expected); 3 no plan; 4 a damaged run file;",
        "5 a sweep that ended with some runs failed; 130 interrupted.",
    ]
    for name in group.list_commands(context):
        command = group.get_command(context, name)
        lines += ["", f"## playpen {name}", "", _markdown(inspect.cleandoc(command.help or ""))]
        arguments = [p.name.upper() for p in command.params if p.param_type_name == "argument"]
        usage = " ".join(["playpen", name, "[OPTIONS]", *arguments])
        lines += ["", "```", usage, "```"]
        rows = []
        for param in command.params:
            option = param.param_type_name == "option"
            label = ", ".join(param.opts) if option else param.name.upper()
            if param.required:
                shown = "required"
            elif param.default in (None, (), []) or getattr(param, "is_flag", False):
                shown = ""
            else:
                shown = f"`{param.default}`"
            help_text = _cell(param.help or "")
            rows.append(f"| `{label}` | {_kind(param)} | {shown} | {help_text} |")
        if rows:
            lines += ["", "| argument or option | type | default | meaning |"]
            lines += ["| --- | --- | --- | --- |", *rows]
    return "\n".join(lines) + "\n"


def _toml(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, tuple):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    return repr(value)


def _section(spec: Any, prefix: str, lines: list[str]) -> None:
    cls = type(spec)
    hints = dict(accepted(cls))
    rows, inner = [], []
    for f in dataclasses.fields(cls):
        value = getattr(spec, f.name)
        key = f"{prefix}{f.name}"
        if dataclasses.is_dataclass(value):
            inner.append((value, f"{key}."))
            continue
        rows.append(f"| `{key}` | {_cell(hints[f.name])} | `{_toml(value)}` |")
    title = prefix.rstrip(".") or "top level"
    doc = inspect.getdoc(cls) or ""
    lines += [
        "",
        f"## `{title}`" if prefix else "## Top level",
        "",
        f"`{cls.__module__}.{cls.__name__}`",
        "",
    ]
    if doc:
        lines += [_markdown(doc), ""]
    if rows:
        lines += ["| key | accepts | default |", "| --- | --- | --- |", *rows]
    for value, name in inner:
        _section(value, name, lines)


def config_page() -> str:
    """The config reference, as Markdown."""
    lines = [
        "# Config",
        "",
        _NOTE.format(
            source="the config's dataclasses (`playpen/config.py` and each layer's `specs.py`)"
        ),
        "",
        "A key's value is its default, else a TOML file's (`--config FILE`), else",
        "`--set key=value`'s; `playpen config` prints the effective config as TOML.",
        "A bad value is refused with one line naming the key, what it accepts and",
        "what came (exit 2).",
    ]
    _section(Config(), "", lines)
    return "\n".join(lines) + "\n"


PAGES = {"cli.md": cli_page, "config.md": config_page}


def main(argv: list[str] | None = None) -> None:
    """Write the reference pages into the folder given (default ``docs/reference``)."""
    args = sys.argv[1:] if argv is None else argv
    folder = Path(args[0] if args else "docs/reference")
    folder.mkdir(parents=True, exist_ok=True)
    for name, page in PAGES.items():
        (folder / name).write_text(page())
        print(f"wrote {folder / name}")


if __name__ == "__main__":
    main()
