"""The report's Markdown sections, each a function so a later report can reuse it:
:func:`config_section` (the experiment's config), :func:`thresholds_section`
(each feature's smoothed |change| histogram with the chosen eps marked),
:func:`laws_section` (the accepted laws as the paper's Figure 3 writes
CL1-CL4), :func:`graph_section` (the dependency graph), :func:`exploration_section`
(the robot's and the objects' paths), :func:`demos_section` (the push demos
with their plans and animations) and :func:`timings_section`.
The learner's step has its own, :mod:`playpen.report.step`, and the table of
candidates and their evaluation (the paper's Figure 4), :mod:`playpen.report.candidates`;
:mod:`playpen.report.write` writes them out.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from grounding.features import FEATURES
from learner.laws import ControlLaw
from learner.thresholds import Threshold
from planner.dependency import atom_text
from planner.lattice import action_kind
from playpen.config import Config, to_toml
from playpen.records import read_push
from playpen.report.findings import paper_findings
from playpen.run_laws import kept_laws, no_pose_reason
from playpen.rundir import RunDir
from playpen.timings import read_timings
from playpen.verdicts import LawEvaluation
from sim.specs import FAULT_KINDS

__all__ = [
    "config_section",
    "demos_section",
    "exploration_section",
    "findings_section",
    "graph_section",
    "laws_section",
    "thresholds_section",
    "timings_section",
]


_CHOICE = {
    "random": ", drawn at random",
    "curious": (
        " (at random in the first episode; in the others preferring the commands whose "
        "outcome it predicted worst: curious babbling)"
    ),
}
"""How the exploration's report says each babbling policy chose its commands."""


def laws_section(laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation]) -> str:
    """The accepted laws, written as the paper's Figure 3 writes them."""
    kept = kept_laws(laws, evaluation)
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


def config_section(config: Config) -> str:
    """The experiment's config, as ``playpen config`` prints it."""
    return "\n".join(
        [
            "## The experiment's config",
            "",
            "Every key, defaults included; `playpen run --config` with this file repeats the "
            "experiment.",
            "",
            '<details markdown="1"><summary>config.toml</summary>',
            "",
            "```toml",
            to_toml(config).rstrip(),
            "```",
            "",
            "</details>",
            "",
        ]
    )


def thresholds_section(found: Mapping[str, Threshold], config: Config) -> str:
    """Each feature's threshold of significant change and where it was read."""
    lines = [
        "## Thresholds of significant change",
        "",
        f"For each feature, the histogram of its change magnitudes |Δ| over "
        f"{config.learn.step_seconds:g} s steps, smoothed; the threshold ε is the first "
        'significant valley of the smoothed curve (the natural division between "not '
        'changing" and "changing"), or, with no such valley, the mean plus two '
        "standard deviations. Changes above ε are labelled up, down or in a direction. "
        "A refined law read its ε afresh from the exploration and its own evaluation "
        "episode, so its ε in the table of candidates can differ from this one.",
        "",
        "![|change| histograms with the thresholds marked](thresholds.png)",
        "",
        "| feature | dim | ε | read at | changes measured |",
        "| --- | --- | --- | --- | --- |",
    ]
    for name in FEATURES:
        if name not in found:
            continue
        threshold = found[name]
        where = "a valley" if threshold.natural else "mean + 2 sd (no valley)"
        count = int(threshold.histogram.counts.sum())
        lines.append(f"| `{name}` | {FEATURES[name]} | {threshold.value:.4g} | {where} | {count} |")
    return "\n".join([*lines, ""])


def exploration_section(trace: Mapping[str, np.ndarray], config: Config) -> str:
    """The exploration, from above, episode by episode."""
    moved = np.asarray(trace["hand_moved"], dtype=bool)
    placements = int(np.count_nonzero(moved[1:] & ~moved[:-1]) + moved[0])
    if config.learn.interventions == "seen" and "perceived_move" in trace:
        seen = int(np.count_nonzero(trace["perceived_move"]))
        skipped = (
            f"the robot saw the object moved {seen} times, and the frames of each "
            "move it saw are left out of learning"
        )
    else:
        skipped = "frames it did are left out of learning, as the experimenter says"
    struck = np.asarray(trace.get("fault_struck", np.zeros(0)))
    if struck.any():
        kinds = [FAULT_KINDS[int(i) - 1] for i in struck[struck > 0]]
        counts = ", ".join(f"{kind} {kinds.count(kind)}" for kind in FAULT_KINDS if kind in kinds)
        skipped += f"; faults struck ({counts})"
    return "\n".join(
        [
            "## The exploration",
            "",
            f"{config.explore.episodes} episodes of {config.explore.minutes:g} simulated "
            f"minutes, {len(trace['t'])} frames at {config.rate_hz:g} Hz; the robot babbles "
            f"a command from its motor set every {config.explore.hold_seconds:g} s"
            f"{_CHOICE[config.explore.policy]}, and the "
            f"experimenter's hand moved an object {placements} times ({skipped}). Paths are "
            "the simulator's truth; the dots are where the robot perceived the object, which "
            "is all it knew.",
            "",
            "![the exploration from above, episode by episode](exploration.png)",
            "",
        ]
    )


def timings_section(run: RunDir) -> str:
    """How long each stage of ``playpen run`` took (when it was run that way)."""
    times = read_timings(run)
    if not times:
        return ""
    lines = ["## Timings", "", "| stage | wall s |", "| --- | --- |"]
    lines += [f"| {name} | {seconds:.1f} |" for name, seconds in times.items()]
    lines += [f"| total | {sum(times.values()):.1f} |", ""]
    return "\n".join(lines)


def _action(step: str) -> str:
    """The kind of a plan step's action (``push`` of ``push-s3(...)``)."""
    return action_kind(step.split("(")[0].strip())[0]


def _plan_summary(plan: Sequence[str]) -> str:
    """A plan as runs of one action: ``turn-down x2 → move x3 → push x4``."""
    runs: list[list] = []
    for step in plan:
        if runs and runs[-1][0] == _action(step):
            runs[-1][1] += 1
        else:
            runs.append([_action(step), 1])
    return " → ".join(f"{name} x{count}" if count > 1 else name for name, count in runs)


def _plan_lines(data: Mapping) -> list[str]:
    """The first plan of a push record, step by step, with the law each step ran."""
    laws: dict[str, str] = {}
    for step in data.get("steps", []):
        laws.setdefault(action_kind(step["action"])[0], step["law"])
    lines = []
    for number, step in enumerate(data["plan"], start=1):
        law = laws.get(_action(step))
        lines.append(f"{number}. `{step}`" + (f" (law `{law}`)" if law else ""))
    return lines


def demos_section(run: RunDir) -> str:
    """The run's push demos (``demo-<object>.json`` and ``.gif``), when it has any."""
    records = run.demos()
    if not records:
        reason = no_pose_reason(run)
        if reason is None:
            return ""
        return "\n".join(
            [
                "## Push demos",
                "",
                f"None, and no pose domain: {reason}. The law domain of the laws that were "
                "accepted is exported all the same (`domain-laws.pddl`).",
                "",
            ]
        )
    lines = [
        "## Push demos",
        "",
        "Each object placed at a seeded start and pushed to a seeded goal (the red ring: the "
        "success tolerance): the planner sequences the pose domain's actions, the laws carry "
        "each step out through the executive, and a deviation means a new plan from what the "
        "robot sees.",
        "",
        "| object | goal | reached | final error | simulated s | plan steps | replans |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    details = []
    for name in records:
        data = read_push(run, name)
        goal = ", ".join(f"{v:.2f}" for v in data["goal"])
        lines.append(
            f"| {data['object']} | ({goal}) | {'yes' if data['success'] else 'no'} | "
            f"{data['final_error']:.3f} m | {data['sim_seconds']:.0f} | {len(data['plan'])} | "
            f"{data['replans']} |"
        )
        details += [f"### The {data['object']}", ""]
        gif = run.file(name).with_suffix(".gif")
        if gif.exists():
            details += [f"![push demo: the {data['object']}]({gif.name})", ""]
        details += [
            f"The first plan, {len(data['plan'])} steps: {_plan_summary(data['plan'])}. "
            f"The robot replanned {data['replans']} times from what it saw on the way.",
            "",
            '<details markdown="1"><summary>every step of the first plan, with its law</summary>',
            "",
            *_plan_lines(data),
            "",
            "</details>",
            "",
        ]
    return "\n".join([*lines, "", *details])
