"""The report's section on the learner's step: which step, why (one sentence), and the
evidence it was read from (:class:`learner.step.StepChoice`, as ``step.json`` holds it):
per driven feature its growth and driving commands, and per candidate step each
feature's share of changes its driving commands make."""

from __future__ import annotations

import math

from grounding.features import FEATURES
from learner.step import CLEAR, StepChoice
from playpen.averaging import NOT_AVERAGED, Averaging

__all__ = ["step_section"]


def _commands(commands: tuple[tuple[tuple[str, float], ...], ...]) -> str:
    """Motor commands as ``drive 0.15`` / ``turn -0.3`` (their non-zero motors)."""
    names = []
    for command in commands:
        moving = [f"{motor} {value:g}" for motor, value in command if value]
        names.append(", ".join(moving) or "stop")
    return "; ".join(names) or "none"


def _figure(value: float) -> str:
    return "—" if not math.isfinite(value) else f"{value:.2f}"


def _averaging(averaging: Averaging) -> str:
    """One sentence: how the object's position was read, and why."""
    read = (
        "frame by frame"
        if averaging.frames == 1
        else f"as the mean of the {averaging.frames} frames centred on each"
    )
    return (
        f'The object\'s position was read {read} (`learn.average = "{averaging.rule}"`): '
        f"{averaging.reason}."
    )


def step_section(choice: StepChoice, averaging: Averaging = NOT_AVERAGED) -> str:
    """The learner's step: which, why (one sentence), and the evidence it was read from;
    and how the object's readings were averaged (one sentence)."""
    how = "chosen from the data" if choice.rule == "data" else "fixed by the config"
    names = [name for name in FEATURES if any(g.feature == name for g in choice.growth)]
    chosen = next((c for c in choice.candidates if c.frames == choice.frames), None)
    lines = [
        "## The learner's step",
        "",
        f"Every change was measured over {choice.seconds:g} s ({choice.frames} frames), "
        f'{how} (`learn.step = "{choice.rule}"`): {choice.reason}. A command drives a '
        "feature when under it the feature's median |Δ| grows with the step nearer a steady "
        "motion's (exponent 1) than a random walk's (0.5) and the learner sees some of those "
        "changes (above the threshold ε). At a step, a driven feature stands clear of its "
        f"noise when at least {CLEAR:g} of its changes above ε are its driving commands' doing "
        "beyond its jitter's (the share) and each driving command has some of its changes "
        f"above ε (labelled); the data's rule takes the shortest step at which every driven "
        "feature with a driving command stands clear.",
        "",
        _averaging(averaging),
        "",
        "| feature | growth exponent | driving commands | jitter | shortest clear step | "
        "shortest natural step | at the chosen step |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name in names:
        growth = next(g for g in choice.growth if g.feature == name)
        clear, natural = choice.first_clear(name), choice.first_natural(name)
        reading = (
            None
            if chosen is None
            else next((r for r in chosen.readings if r.feature == name), None)
        )
        at = (
            "—"
            if reading is None
            else (
                f"ε {reading.threshold:.4g} ({'a valley' if reading.natural else 'no valley'}), "
                f"share {_figure(reading.share)}, labelled {_figure(reading.labelled)}"
            )
        )
        jitter = "—" if not math.isfinite(growth.jitter) else f"{growth.jitter:.3g}"
        lines.append(
            f"| `{name}` | {growth.exponent:.2f} | {_commands(growth.driving)} | {jitter} | "
            f"{'none' if clear is None else f'{clear:g} s'} | "
            f"{'none' if natural is None else f'{natural:g} s'} | {at} |"
        )
    counted = choice.counted
    lines += [
        "",
        '<details markdown="1"><summary>every candidate step: each driven feature\'s share '
        "(✓ where it stands clear, * where ε is natural, a valley; — where no change is above "
        "ε)</summary>",
        "",
        "| step s | clear | " + " | ".join(f"`{n}`" for n in counted) + " |",
        "| --- | --- | " + " | ".join("---" for _ in counted) + " |",
    ]
    for candidate in choice.candidates:
        found = {r.feature: r for r in candidate.readings}
        cells = " | ".join(
            f"{_figure(found[n].share)}{' ✓' if found[n].clear else ''}"
            f"{' *' if found[n].natural else ''}"
            if n in found
            else "—"
            for n in counted
        )
        mark = " ←" if candidate.frames == choice.frames else ""
        lines.append(
            f"| {candidate.seconds:g}{mark} | {candidate.clear(counted)} of {len(counted)} | "
            f"{cells} |"
        )
    lines += ["", "</details>", ""]
    return "\n".join(lines)
