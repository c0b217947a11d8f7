"""Writing the run's report: ``report.md``, ``report.html``, the graph and the plots.

``report.md`` and its self-contained twin ``report.html`` (every picture
inlined, readable in a browser with nothing beside it) are written from the
same Markdown sections (:mod:`playpen.report.sections`). :func:`write_graph`
writes the accepted laws' dependency graph as ``dependency.dot``, ``.svg``
and ``.png``; :func:`write_figures` the plots; :func:`write_report` all of it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from learner.laws import ControlLaw
from learner.mine import change_thresholds
from learner.thresholds import Threshold
from planner.dependency import dependency_graph, draw, to_dot
from playpen.config import Config
from playpen.records import read_averaging, read_step
from playpen.report.candidates import table_section
from playpen.report.figures import draw_exploration, draw_thresholds
from playpen.report.sections import (
    config_section,
    demos_section,
    exploration_section,
    findings_section,
    graph_section,
    laws_section,
    thresholds_section,
    timings_section,
)
from playpen.report.step import step_section
from playpen.report.webpage import markdown_page
from playpen.run_laws import kept_laws
from playpen.rundir import RunDir
from playpen.stages.learn import learner_trace, perceived_features
from playpen.verdicts import LawEvaluation

__all__ = ["feature_thresholds", "write_figures", "write_graph", "write_report"]


def write_graph(
    run: RunDir, laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation]
) -> list[Path]:
    """Write the accepted laws' dependency graph as DOT, SVG and PNG."""
    graph = dependency_graph(kept_laws(laws, evaluation))
    dot, svg, png = RunDir.GRAPH
    paths = [run.write_text(dot, to_dot(graph))]
    for name in (svg, png):
        fmt = Path(name).suffix.lstrip(".")
        paths.append(run.write_atomic(name, lambda handle, fmt=fmt: draw(graph, handle, fmt)))
    return paths


def feature_thresholds(config: Config, trace: Mapping[str, np.ndarray]) -> dict[str, Threshold]:
    """The thresholds the learner read from the run's trace (as ``playpen learn`` did,
    given ``config`` with the run's step: :func:`playpen.records.learned_config`)."""
    return change_thresholds(
        learner_trace(config, dict(trace), perceived_features(dict(trace))), config.learn
    )


def write_figures(
    run: RunDir, config: Config, trace: Mapping[str, np.ndarray]
) -> tuple[list[Path], dict[str, Threshold]]:
    """Write ``thresholds.png`` and ``exploration.png``; return them and the thresholds."""
    found = feature_thresholds(config, trace)
    thresholds, exploration = RunDir.FIGURES
    paths = [
        run.write_atomic(
            thresholds, lambda h: draw_thresholds(found, config.learn.step_seconds, h)
        ),
        run.write_atomic(exploration, lambda h: draw_exploration(trace, config, h)),
    ]
    return paths, found


def _episodes_text(config: Config) -> str:
    spec = config.evaluate
    if not spec.sequential:
        return f"for one {spec.minutes:g}-minute evaluation episode (the paper's protocol)"
    return (
        f"until the evidence decided (at least {spec.min_runs} runs, at most "
        f"{spec.max_minutes:g} simulated minutes)"
    )


def write_report(
    run: RunDir,
    config: Config,
    laws: Sequence[ControlLaw],
    evaluation: Mapping[str, LawEvaluation],
) -> tuple[Path, Path]:
    """Write ``report.md`` and ``report.html`` (and the graph files and plots they show);
    ``config`` is the run's with its recorded step (:func:`playpen.records.learned_config`)."""
    write_graph(run, laws, evaluation)
    trace = run.read_trace()
    _, found = write_figures(run, config, trace)
    kept = len(kept_laws(laws, evaluation))
    header = "\n".join(
        [
            f"# Playpen run: seed {config.seed}",
            "",
            f"{config.explore.episodes} exploration episodes of {config.explore.minutes:g} "
            f"simulated minutes; {len(laws)} candidate laws mined over "
            f"{config.learn.step_seconds:g} s steps; each run {_episodes_text(config)}; "
            f"{kept} accepted "
            f"(F ≥ {config.evaluate.min_f_measure:g}, applicability ≥ "
            f"{config.evaluate.min_applicability:g}). After J. Modayil and B. Kuipers, "
            "*Where do Actions Come From?* (AAAI 2007).",
            "",
        ]
    )
    sections = [
        header,
        findings_section(laws, evaluation),
        laws_section(laws, evaluation),
        table_section(laws, evaluation, config),
        graph_section(),
        step_section(read_step(run), read_averaging(run)),
        thresholds_section(found, config),
        exploration_section(trace, config),
        demos_section(run),
        timings_section(run),
        config_section(run.read_config()),  # as the run was configured
    ]
    text = "\n".join(section for section in sections if section)
    markdown = run.write_text(RunDir.REPORT, text)
    html = run.write_text(
        RunDir.REPORT_HTML, markdown_page(text, run.path, title=f"Playpen run: seed {config.seed}")
    )
    return markdown, html
