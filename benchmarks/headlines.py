"""The headline figures of the docs, written from the raw results the benchmarks kept.

The README's "Latest figures" and the results page's table are not typed in:
this script writes them from the JSON files named in
``benchmarks/results/cited.toml`` (one entry per benchmark: the files, and a
few words of context with no figure in them). For each benchmark a function
of ``benchmarks/figure_lines.py`` turns the files' figures into one line,
states the benchmark's aim, and judges the aim from the same figures. Run it
after a benchmark was run again and its new file cited::

    .venv/bin/python benchmarks/headlines.py          # rewrite both pages
    .venv/bin/python benchmarks/headlines.py --check  # exit 1 if either is stale

(``make results`` runs the first; ``tests/test_figures.py`` the second.)
The text between the pages' ``<!-- headlines -->`` and ``<!-- /headlines -->``
markers is this script's; the rest of each page is prose.
"""

from __future__ import annotations

import argparse
import json
import re
import shlex
import sys
import tomllib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from figure_lines import HEADLINES, Headline

from playpen.atomic import write_text

__all__ = ["Row", "main", "pages", "rows"]

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
CITED = RESULTS / "cited.toml"
README = ROOT / "README.md"
RESULTS_PAGE = ROOT / "docs" / "results.md"
HISTORY = ROOT / "docs" / "benchmarks.md"
BEGIN, END = "<!-- headlines -->", "<!-- /headlines -->"


@dataclass(frozen=True)
class Row:
    """One cited benchmark: its title, the commands of its files, the (first file's) date,
    the context words, its headline and the files behind it."""

    @property
    def command(self) -> str:
        """The files' commands in order, each said once."""
        return "`, then `".join(dict.fromkeys(self.commands))

    title: str
    script: str
    commands: tuple[str, ...]
    date: str
    note: str
    headline: Headline
    files: tuple[str, ...]


def verdict(headline: Headline) -> str:
    return "met" if headline.met else f"not met: {'; '.join(headline.misses)}"


# -- the pages -----------------------------------------------------------------------------


def command_text(command: Sequence[str]) -> str:
    """A kept command as a reader would type it: the script's own name, no ``--out`` (a
    scratch path), and scratch folders by their names (``…/seed-510 … seed-519``)."""
    words = [Path(word).name if word.endswith(".py") else shlex.quote(word) for word in command[1:]]
    shown, skip = [], False
    for word in words:
        if skip:
            skip = False
        elif word == "--out":
            skip = True
        else:
            shown.append(word)
    # scratch folders (absolute paths) by their names, a run of several as its ends
    folded: list[str] = []
    for word in shown:
        if word.startswith("/") and folded and folded[-1].startswith("…/"):
            folded[-1] = folded[-1].split(" ", 1)[0] + f" … {Path(word).name}"
        elif word.startswith("/"):
            folded.append(f"…/{Path(word).name}")
        else:
            folded.append(word)
    return " ".join(folded)


def rows(cited: Path = CITED) -> list[Row]:
    """The cited benchmarks, in :data:`HEADLINES`' order."""
    entries = tomllib.loads(cited.read_text())
    unknown = sorted(set(entries) - set(HEADLINES))
    if unknown:
        raise ValueError(
            f"{cited.name}: no headline for {', '.join(unknown)}; "
            f"expected one of {', '.join(HEADLINES)}"
        )
    made = []
    for name, (title, headline) in HEADLINES.items():
        if name not in entries:
            continue
        entry = entries[name]
        files = tuple(entry["files"])
        results = [json.loads((RESULTS / file).read_text()) for file in files]
        for file, result in zip(files, results, strict=True):
            if result["benchmark"] != name:
                raise ValueError(
                    f"{cited.name}: {file} is a result of {result['benchmark']}, not {name}"
                )
        stamp = results[0]["date"]
        made.append(
            Row(
                title=title,
                script=f"{name}.py",
                commands=tuple(command_text(result["command"]) for result in results),
                date=f"{stamp[:4]}-{stamp[4:6]}-{stamp[6:8]}",
                note=entry.get("note", ""),
                headline=headline(results),
                files=files,
            )
        )
    return made


def _raw(files: Sequence[str], link: str) -> str:
    if link == "readme":
        return ", ".join(f"[raw](benchmarks/results/{file})" for file in files)
    return ", ".join(f"`benchmarks/results/{file}`" for file in files)


def readme_block(made: Sequence[Row]) -> str:
    lines = []
    for row in made:
        note = f", {row.note}" if row.note else ""
        lines.append(
            f"- **{row.title}** (`{row.command}`{note}): "
            f"{row.headline.brief or row.headline.figures}; aim "
            f"{verdict(row.headline)} ({_raw(row.files, 'readme')})."
        )
    return "\n".join(lines)


def results_block(made: Sequence[Row], history: str) -> str:
    lines = ["| benchmark | latest figure | aim |", "| --- | --- | --- |"]
    for row in made:
        anchor = "benchmarks" + row.script.replace(".", "")
        more = (
            f" ([history](benchmarks.md#{anchor}))"
            if f"## benchmarks/{row.script}" in history
            else ""
        )
        note = f", {row.note}" if row.note else ""
        lines.append(
            f"| `{row.command}` | {row.date}{note}: {row.headline.figures} (raw: "
            f"{_raw(row.files, 'page')}){more} | {row.headline.aim} "
            f"({verdict(row.headline)}) |"
        )
    return "\n".join(lines)


def _replaced(text: str, block: str, page: Path) -> str:
    pattern = re.compile(re.escape(BEGIN) + r"\n(?:.*?\n)?" + re.escape(END), re.S)
    if not pattern.search(text):
        raise ValueError(f"{page.name}: no {BEGIN} ... {END} markers to write between")
    return pattern.sub(lambda _: f"{BEGIN}\n{block}\n{END}", text, count=1)


def pages(cited: Path = CITED) -> dict[Path, str]:
    """The README and the results page as they should read, by path."""
    made = rows(cited)
    readme = _replaced(README.read_text(), readme_block(made), README)
    page = _replaced(
        RESULTS_PAGE.read_text(), results_block(made, HISTORY.read_text()), RESULTS_PAGE
    )
    return {README: readme, RESULTS_PAGE: page}


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if a page is stale")
    args = parser.parse_args(argv)
    try:
        wanted = pages()
    except (ValueError, KeyError, OSError) as error:
        print(f"headlines: {error}", file=sys.stderr)
        return 2
    stale = [path for path, text in wanted.items() if path.read_text() != text]
    if args.check:
        for path in stale:
            print(f"{path.relative_to(ROOT)} is stale: run `make results`", file=sys.stderr)
        return 1 if stale else 0
    for path in stale:
        write_text(path, wanted[path])
        print(f"wrote {path.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
