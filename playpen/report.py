"""The run's report: its laws as the paper writes them, the Figure 4 table, the graph.

Each section is a function returning Markdown, so a later report (HTML, say)
can reuse them: :func:`laws_section` writes the accepted laws the way the
paper's Figure 3 writes CL1-CL4 (property, description, context, result);
:func:`table_section` is Figure 4 (property, dim, description, eps (eps'),
applicability, F-measure) for every candidate; :func:`graph_section` embeds
the dependency graph of the accepted laws. :func:`write_graph` writes that
graph as ``dependency.dot``, ``.svg`` and ``.png``; :func:`write_report`
writes ``report.md``.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path

from grounding.features import FEATURES
from learner.laws import ControlLaw
from planner.dependency import atom_text, dependency_graph, draw, to_dot
from playpen.config import Config
from playpen.evaluate import LawEvaluation
from playpen.findings import paper_findings
from playpen.rundir import RunDir

__all__ = [
    "GRAPH_FILES",
    "REPORT",
    "findings_section",
    "graph_section",
    "laws_section",
    "table_section",
    "write_graph",
    "write_report",
]

REPORT = "report.md"
GRAPH_FILES = ("dependency.dot", "dependency.svg", "dependency.png")


def _accepted(
    laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation]
) -> list[ControlLaw]:
    return [law for law in laws if law.id in evaluation and evaluation[law.id].accepted]


def laws_section(laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation]) -> str:
    """The accepted laws, written as the paper's Figure 3 writes them."""
    kept = _accepted(laws, evaluation)
    lines = ["## Accepted control laws", ""]
    if not kept:
        return "\n".join([*lines, "No law passed its evaluation.", ""])
    for number, law in enumerate(kept, start=1):
        command = ", ".join(f"{k} {v:+.2f}" for k, v in law.command)
        result = " and ".join(atom_text(a) for a in law.result) or "any command"
        lines += [
            f"**CL{number}**",
            "",
            f"- Property: `{law.property}`",
            f"- Description: {law.description}",
            f"- Context: {' and '.join(atom_text(a) for a in law.context) or 'anywhere'}",
            f"- Result: {result} (sends {command})",
            "",
        ]
    return "\n".join(lines)


def table_section(laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation]) -> str:
    """The paper's Figure 4 for every candidate, with its verdict."""
    lines = [
        "## Candidate laws and their evaluation",
        "",
        "| property | dim | description | eps (eps') | applicability | F-measure | precision "
        "| recall | verdict |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for law in laws:
        eps = f"{law.epsilon:.3g}"
        if law.epsilon_prime is not None:
            eps += f" ({law.epsilon_prime:.2g})"
        figures = evaluation.get(law.id)
        if figures is None:
            cells = ["-", "-", "-", "-", "not evaluated"]
        else:
            cells = [
                f"{figures.applicability:.2f}",
                f"{figures.f_measure:.2f}",
                f"{figures.precision:.2f}",
                f"{figures.recall:.2f}",
                ("accepted" if figures.accepted else "discarded")
                + (" (refined)" if figures.refined is not None else ""),
            ]
        dim = FEATURES.get(law.property, "?")
        lines.append(
            f"| `{law.property}` | {dim} | {law.description} | {eps} | " + " | ".join(cells) + " |"
        )
    lines += [
        "",
        "Applicability is the share of the law's evaluation decisions in which its context held; "
        "precision, recall and F-measure (their geometric mean) are measured from its evaluation "
        "episode, not from training. A refined law failed its first episode, was learned "
        "again with that episode's experience, and these are the figures of its fresh episode.",
        "",
    ]
    return "\n".join(lines)


def findings_section(laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation]) -> str:
    """Which of the paper's findings this run reproduced."""
    found = paper_findings(laws, {k: v.accepted for k, v in evaluation.items()})
    lines = ["## The paper's findings in this run", ""]
    lines += [f"- {'✓' if ok else '✗'} {name}" for name, ok in found.items()]
    return "\n".join([*lines, ""])


def graph_section(image: str = "dependency.svg") -> str:
    """The dependency graph of the accepted laws, as an image beside the report."""
    return "\n".join(
        [
            "## Dependency graph",
            "",
            "An arrow from one law to another: an atom of the first law's context is met by the "
            "second (`p <= θ` by the law moving p down, `p >= θ` by the one moving it up). "
            "Laws that call no other law are at the bottom.",
            "",
            f"![dependency graph of the accepted laws]({image})",
            "",
            "Also as [DOT](dependency.dot) and [PNG](dependency.png).",
            "",
        ]
    )


def write_graph(
    run: RunDir, laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation]
) -> list[Path]:
    """Write the accepted laws' dependency graph as DOT, SVG and PNG."""
    graph = dependency_graph(_accepted(laws, evaluation))
    dot, svg, png = GRAPH_FILES
    paths = [run.write_text(dot, to_dot(graph))]
    for name in (svg, png):
        fmt = Path(name).suffix.lstrip(".")
        paths.append(run.write_atomic(name, lambda handle, fmt=fmt: draw(graph, handle, fmt)))
    return paths


def write_report(
    run: RunDir,
    config: Config,
    laws: Sequence[ControlLaw],
    evaluation: Mapping[str, LawEvaluation],
) -> Path:
    """Write ``report.md`` (and the graph files it shows)."""
    write_graph(run, laws, evaluation)
    accepted = len(_accepted(laws, evaluation))
    header = "\n".join(
        [
            f"# Playpen run: seed {config.seed}",
            "",
            f"{config.explore.episodes} exploration episodes of {config.explore.minutes:g} "
            f"simulated minutes; {len(laws)} candidate laws mined over "
            f"{config.learn.step_seconds:g} s steps; each run for one "
            f"{config.evaluate.minutes:g}-minute evaluation episode; {accepted} accepted "
            f"(F ≥ {config.evaluate.min_f_measure:g}, applicability ≥ "
            f"{config.evaluate.min_applicability:g}).",
            "",
        ]
    )
    sections = [
        header,
        findings_section(laws, evaluation),
        laws_section(laws, evaluation),
        table_section(laws, evaluation),
        graph_section(),
        demos_section(run),
    ]
    return run.write_text(REPORT, "\n".join(section for section in sections if section))


def demos_section(run: RunDir) -> str:
    """The run's push demos (``demo-<object>.json`` and ``.gif``), when it has any."""
    records = sorted(run.path.glob("demo-*.json"))
    if not records:
        return ""
    lines = [
        "## Push demos",
        "",
        "| object | goal | reached | final error | simulated s | plan steps | replans |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    pictures = []
    for path in records:
        data = json.loads(path.read_text())
        goal = ", ".join(f"{v:.2f}" for v in data["goal"])
        lines.append(
            f"| {data['object']} | ({goal}) | {'yes' if data['success'] else 'no'} | "
            f"{data['final_error']:.3f} m | {data['sim_seconds']:.0f} | {len(data['plan'])} | "
            f"{data['replans']} |"
        )
        gif = path.with_suffix(".gif")
        if gif.exists():
            pictures += [f"![push demo: the {data['object']}]({gif.name})", ""]
    return "\n".join([*lines, "", *pictures])
