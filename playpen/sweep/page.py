"""``sweep.html``: a sweep's results on one self-contained page.

Per variant: how often all the paper's findings held and the push law was
accepted, with 95 % (Wilson) intervals, and each finding's rate; across
seeds: every law's verdicts and F-measures, its threshold of significant
change (eps) and its context's thresholds, as small multiples with a
column per variant; the time each stage took; and the runs that failed,
with their errors. The pictures are drawn into ``sweep-figures/`` beside the
page and inlined into it (``playpen.report.webpage``), so the page can be
mailed on its own.
"""

from __future__ import annotations

import html
import math
import textwrap
from collections.abc import Mapping, Sequence
from pathlib import Path
from statistics import median
from typing import Any

from learner.evidence import wilson
from playpen.report.figures import pyplot
from playpen.report.findings import FINDINGS, PUSH
from playpen.report.webpage import markdown_page
from playpen.sweep.results import RunResult

__all__ = ["FIGURES", "write_page"]

FIGURES = "sweep-figures"
_COLOURS = {"accepted": "#2a7", "discarded": "#c33", "undecided": "#999"}


def _rate(hits: int, n: int) -> str:
    if n == 0:
        return "-"
    interval = wilson(hits, n)
    return f"{hits}/{n} ({100 * interval.low:.0f}-{100 * interval.high:.0f} %)"


def _by_variant(results: Sequence[RunResult]) -> dict[str, list[RunResult]]:
    groups: dict[str, list[RunResult]] = {}
    for result in results:
        groups.setdefault(result.variant, []).append(result)
    return groups


def _accepted(result: RunResult, law: str) -> bool:
    return any(item.id == law and item.verdict == "accepted" for item in result.laws)


def _findings_section(groups: Mapping[str, list[RunResult]], folder: Path) -> list[str]:
    lines = [
        "## Findings per variant",
        "",
        "Runs in which all the paper's findings held, and in which the push law was "
        "accepted, with 95 % intervals (Wilson); then each finding on its own. Failed runs "
        "count as not held.",
        "",
        "| variant | runs | all findings | push law accepted |",
        "| --- | --- | --- | --- |",
    ]
    for name, runs in groups.items():
        held = sum(r.all_findings for r in runs)
        push = sum(_accepted(r, PUSH) for r in runs)
        lines.append(
            f"| {name} | {len(runs)} | {_rate(held, len(runs))} | {_rate(push, len(runs))} |"
        )
    lines += ["", "| finding | " + " | ".join(groups) + " |", "| --- |" + " --- |" * len(groups)]
    for finding in FINDINGS:
        cells = [
            _rate(sum(r.findings.get(finding, False) for r in runs), len(runs))
            for runs in groups.values()
        ]
        lines.append(f"| {finding} | " + " | ".join(cells) + " |")
    _draw_findings(groups, folder / "findings.png")
    lines += ["", f'<img alt="findings per variant" src="{FIGURES}/findings.png">', ""]
    return lines


def _draw_findings(groups: Mapping[str, list[RunResult]], path: Path) -> None:
    plt = pyplot()
    names = list(groups)
    fig, ax = plt.subplots(figsize=(7.5, 0.5 * len(names) + 1.4))
    for offset, (label, test, colour) in enumerate(
        [
            ("all findings", lambda r: r.all_findings, "#246"),
            ("push law accepted", lambda r: _accepted(r, PUSH), "#d80"),
        ]
    ):
        for row, name in enumerate(names):
            runs = groups[name]
            interval = wilson(sum(test(r) for r in runs), len(runs))
            y = row + (offset - 0.5) * 0.25
            ax.errorbar(
                interval.estimate,
                y,
                xerr=[[interval.estimate - interval.low], [interval.high - interval.estimate]],
                fmt="o",
                color=colour,
                capsize=3,
                label=label if row == 0 else None,
            )
    ax.set_yticks(range(len(names)), names)
    ax.set_ylim(-0.6, len(names) - 0.4)
    ax.set_xlim(0, 1.02)
    ax.invert_yaxis()
    ax.set_xlabel("share of runs (95 % interval)")
    ax.legend(loc="lower left", fontsize=8)
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _law_rows(results: Sequence[RunResult]) -> list[str]:
    return sorted({law.id for r in results for law in r.laws})


def _laws_section(groups: Mapping[str, list[RunResult]], folder: Path) -> list[str]:
    laws = _law_rows([r for runs in groups.values() for r in runs])
    if not laws:
        return []
    lines = [
        "## Laws across seeds",
        "",
        "Every candidate law: in how many runs it was learned and accepted, its F-measure "
        "(median, and the range over runs) and its threshold of significant change eps "
        "(median). The pictures show every run's value, coloured by the law's verdict in "
        "that run: F, then eps and each context bound, a panel each.",
        "",
        "| law | variant | learned | accepted | F median (range) | eps median |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for law in laws:
        for name, runs in groups.items():
            items = [item for r in runs for item in r.laws if item.id == law]
            if not items:
                continue
            accepted = sum(item.verdict == "accepted" for item in items)
            fs = [item.f for item in items]
            lines.append(
                f"| `{law}` | {name} | {len(items)}/{len(runs)} | {accepted} | "
                f"{median(fs):.2f} ({min(fs):.2f}-{max(fs):.2f}) | "
                f"{median(item.epsilon for item in items):.3g} |"
            )
    _draw_f(groups, laws, folder / "laws-f.png")
    _draw_thresholds(groups, laws, folder / "laws-thresholds.png")
    lines += [
        "",
        f'<img alt="F-measure of every law in every run" src="{FIGURES}/laws-f.png">',
        f'<img alt="thresholds of every law in every run" src="{FIGURES}/laws-thresholds.png">',
        "",
    ]
    return lines


def _draw_f(groups: Mapping[str, list[RunResult]], laws: Sequence[str], path: Path) -> None:
    plt = pyplot()
    names = list(groups)
    fig, axes = plt.subplots(
        1,
        len(names),
        figsize=(2.6 * len(names) + 2.6, 0.32 * len(laws) + 1.3),
        sharey=True,
        squeeze=False,
    )
    for ax, name in zip(axes[0], names, strict=True):
        for row, law in enumerate(laws):
            items = [item for r in groups[name] for item in r.laws if item.id == law]
            for k, item in enumerate(items):
                jitter = ((k * 0.618) % 1 - 0.5) * 0.4
                ax.plot(item.f, row + jitter, "o", ms=4, color=_COLOURS.get(item.verdict, "#555"))
        ax.set_title(name, fontsize=9)
        ax.set_xlim(0, 1)
        ax.set_xlabel("F (eval)")
        ax.grid(axis="x", alpha=0.3)
    axes[0][0].set_yticks(range(len(laws)), laws, fontsize=8)
    axes[0][0].invert_yaxis()
    handles = [plt.Line2D([], [], marker="o", ls="", color=c, label=v) for v, c in _COLOURS.items()]
    axes[0][-1].legend(handles=handles, fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _threshold_panels(
    groups: Mapping[str, list[RunResult]], laws: Sequence[str]
) -> dict[str, dict[str, list[tuple[float, str]]]]:
    """Panel title -> variant -> (value, verdict) pairs: each law's eps, then each
    context bound."""
    panels: dict[str, dict[str, list[tuple[float, str]]]] = {}
    for law in laws:
        for name, runs in groups.items():
            for item in (i for r in runs for i in r.laws if i.id == law):
                point = (item.epsilon, item.verdict)
                panels.setdefault(f"{law}: eps", {}).setdefault(name, []).append(point)
                for feature, op, threshold in item.context:
                    title = f"{law}: {feature} {op}"
                    point = (threshold, item.verdict)
                    panels.setdefault(title, {}).setdefault(name, []).append(point)
    return panels


def _draw_thresholds(
    groups: Mapping[str, list[RunResult]], laws: Sequence[str], path: Path
) -> None:
    plt = pyplot()
    panels = _threshold_panels(groups, laws)
    names = list(groups)
    columns = 4
    rows = math.ceil(len(panels) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(12, 2.2 * rows + 0.4), squeeze=False)
    for ax in axes.flat[len(panels) :]:
        ax.axis("off")
    for ax, (title, values) in zip(axes.flat, panels.items(), strict=False):
        for column, name in enumerate(names):
            for k, (value, verdict) in enumerate(values.get(name, [])):
                x = column + ((k * 0.618) % 1 - 0.5) * 0.4
                ax.plot(x, value, "o", ms=3, color=_COLOURS.get(verdict, "#555"))
        ax.set_title(textwrap.fill(title, 38), fontsize=7)
        ax.set_xlim(-0.5, len(names) - 0.5)
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.set_xticks(range(len(names)), names, fontsize=7, rotation=20, ha="right")
        ax.tick_params(axis="y", labelsize=7)
        ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _times_section(groups: Mapping[str, list[RunResult]], folder: Path) -> list[str]:
    stages = list(dict.fromkeys(s for runs in groups.values() for r in runs for s in r.times))
    if not stages:
        return []
    lines = [
        "## Time per stage",
        "",
        "Median wall-clock seconds of each stage over a variant's runs (as each run's "
        "`timings.json` recorded them), and of the whole run on its worker.",
        "",
        "| variant | " + " | ".join(stages) + " | whole run |",
        "| --- |" + " --- |" * (len(stages) + 1),
    ]
    for name, runs in groups.items():
        cells = []
        for stage in stages:
            values = [r.times[stage] for r in runs if stage in r.times]
            cells.append(f"{median(values):.1f}" if values else "-")
        walls = [r.wall_seconds for r in runs if r.ok and r.wall_seconds > 0]
        cells.append(f"{median(walls):.1f}" if walls else "-")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 3.2))
    data = [[r.times[s] for runs in groups.values() for r in runs if s in r.times] for s in stages]
    ax.boxplot(data, tick_labels=stages)
    ax.set_ylabel("seconds (every run)")
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(folder / "times.png", dpi=110)
    plt.close(fig)
    lines += ["", f'<img alt="time per stage" src="{FIGURES}/times.png">', ""]
    return lines


def _failed_section(results: Sequence[RunResult]) -> list[str]:
    failed = [r for r in results if not r.ok]
    lines = ["## Failed runs", ""]
    if not failed:
        return [*lines, "None.", ""]
    lines += ["| variant | seed | error | folder |", "| --- | --- | --- | --- |"]
    for r in failed:
        error = html.escape(r.error or "").replace("|", "\\|")
        lines.append(f"| {r.variant} | {r.seed} | {error} | `{r.folder}` |")
    return [*lines, ""]


def page_text(description: Mapping[str, Any], results: Sequence[RunResult], folder: Path) -> str:
    """The page's Markdown (drawing its pictures into ``folder``)."""
    groups = _by_variant(results)
    failed = sum(not r.ok for r in results)
    seeds = description.get("seeds", [])
    lines = [
        f"# Sweep: {len(results)} runs, {failed} failed",
        "",
        f"{len(groups)} variants x {len(seeds)} seeds "
        f"({', '.join(map(str, seeds[:12]))}{' …' if len(seeds) > 12 else ''}); stages: "
        f"{', '.join(description.get('stages', []))}.",
        "",
        "| variant | overrides |",
        "| --- | --- |",
    ]
    for name, overrides in description.get("variants", {}).items():
        lines.append(f"| {name} | {'; '.join(f'`{o}`' for o in overrides) or 'the base config'} |")
    base = html.escape(str(description.get("base", "")))
    lines += ["", "<details><summary>The base config</summary>", f"<pre>{base}</pre></details>", ""]
    lines += _findings_section(groups, folder)
    lines += _laws_section(groups, folder)
    lines += _times_section(groups, folder)
    lines += _failed_section(results)
    return "\n".join(lines)


def write_page(path: Path, description: Mapping[str, Any], results: Sequence[RunResult]) -> Path:
    """Draw the sweep's pictures and write its page to ``path``."""
    folder = path.parent / FIGURES
    folder.mkdir(exist_ok=True)
    text = page_text(description, results, folder)
    path.write_text(markdown_page(text, path.parent, "Playpen sweep"), encoding="utf-8")
    return path
