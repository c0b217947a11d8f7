"""The report's table of every candidate law and its evaluation (the paper's Figure 4),
with the notes under it: the intervals that judged, the protocol, and what more
experience would decide the marginal and undecided laws."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from grounding.features import FEATURES
from learner.evidence import Verdict
from learner.laws import ControlLaw
from playpen.config import Config
from playpen.verdicts import LawEvaluation

__all__ = ["table_section"]


def _interval(value: float, low: float, high: float) -> str:
    return f"{value:.2f} [{low:.2f}, {high:.2f}]"


def _verdict_cells(figures: LawEvaluation, config: Config) -> list[str]:
    rate_hz = config.rate_hz
    intervals = figures.intervals()
    c = figures.counts
    verdict = figures.verdict.value + (" (marginal)" if figures.marginal else "")
    if figures.decided and intervals["applicability"].below(config.evaluate.min_applicability):
        verdict += " (context rarely met)"
    a, f = intervals["applicability"], intervals["f_measure"]
    return [
        _interval(a.estimate, a.low, a.high),
        _interval(f.estimate, f.low, f.high),
        f"{figures.precision:.2f}",
        f"{figures.recall:.2f}",
        f"{c.runs} ({c.hits} / {c.lost})",
        f"{figures.frames / rate_hz / 60:.1f}",
        verdict,
    ]


def table_section(
    laws: Sequence[ControlLaw],
    evaluation: Mapping[str, LawEvaluation],
    config: Config | None = None,
) -> str:
    """The paper's Figure 4 for every candidate, with its verdict and the evidence behind it."""
    lines = [
        "## Candidate laws and their evaluation",
        "",
        "| property | dim | description | eps (eps') | applicability | F-measure | precision "
        "| recall | runs (changed / lost) | minutes | verdict |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    config = config or Config()
    protocols = set()
    for law in laws:
        eps = f"{law.epsilon:.3g}"
        if law.epsilon_prime is not None:
            eps += f" ({law.epsilon_prime:.2g})"
        figures = evaluation.get(law.id)
        dim = FEATURES.get(law.property, "?")
        head = f"| `{law.property}` | {dim} | {law.description} | {eps} | "
        if figures is None:
            lines.append(head + " | ".join(["-"] * 6 + ["not evaluated"]) + " |")
            continue
        protocols.add(figures.protocol)
        cells = _verdict_cells(figures, config)
        if figures.first is not None:
            first = _verdict_cells(figures.first, config)
            lines.append(head + " | ".join([*first[:-1], f"first: {first[-1]}"]) + " |")
            cells[-1] = f"refined: {cells[-1]}"
        lines.append(head + " | ".join(cells) + " |")
    lines += [
        "",
        "Applicability is the share of the law's evaluation decisions in which its context held; "
        "precision, recall and F-measure (their geometric mean) are measured by running the law, "
        "not from training, with the intervals that judged them in brackets ("
        + _rule_text(evaluation)
        + "). A run whose property stopped being perceived during the step is "
        "*lost* and counts as a miss. A law that was discarded and learned again from its own "
        "episode has two rows: its first evaluation, and the refined law's in a fresh episode.",
        "",
        _protocol_text(protocols),
        "",
    ]
    undecided = _undecided_text(laws, evaluation, config)
    if undecided:
        lines += [undecided, ""]
    return "\n".join(lines)


def _rule_text(evaluation: Mapping[str, LawEvaluation]) -> str:
    rules = sorted({figures.rule for figures in evaluation.values()}, key=lambda r: r.kind)
    words = []
    for rule in rules:
        level = f"{100 * (1 - rule.alpha):.3g} %"
        if rule.kind == "anytime":
            words.append(f"confidence sequences at {level}, which hold at every look")
        else:
            words.append(
                f"fixed-sample {level}: Wilson's for the proportions, the delta method for F"
            )
    return "; ".join(words) or "none"


def _protocol_text(protocols: set[str]) -> str:
    if protocols == {"paper"}:
        return (
            "Protocol: the paper's, one evaluation episode of fixed length per law, judged by its "
            'point estimates, no refinement (`evaluate.protocol = "paper"`).'
        )
    return (
        'Protocol: sequential (`evaluate.protocol = "sequential"`): each law ran until the '
        "interval of its F-measure lay wholly above or below the bar after at least "
        "`evaluate.min_runs` runs, or until `evaluate.max_minutes`; *marginal* marks a law "
        "judged at that cap by its point estimates, *undecided* one run too few times."
    )


def _undecided_text(
    laws: Sequence[ControlLaw], evaluation: Mapping[str, LawEvaluation], config: Config
) -> str:
    """What more experience would decide the undecided and marginal laws."""
    rate_hz, bar, min_runs = config.rate_hz, config.evaluate.min_f_measure, config.evaluate.min_runs
    notes = []
    for law in laws:
        figures = evaluation.get(law.id)
        if figures is None or not (figures.marginal or figures.verdict is Verdict.UNDECIDED):
            continue
        minutes = figures.frames / rate_hz / 60
        runs = figures.counts.runs
        per_minute = runs / minutes if minutes else 0.0
        if figures.verdict is Verdict.UNDECIDED:
            if per_minute == 0:
                notes.append(
                    f"- `{law.id}` was never run in {minutes:.0f} minutes: its context was not "
                    "brought about, so no length of episode would decide it."
                )
                continue
            need = max(min_runs - runs, 0)
            notes.append(
                f"- `{law.id}` ran {runs} times in {minutes:.0f} minutes ({per_minute:.1f} a "
                f"minute): about {need / per_minute:.0f} more minutes would give it the runs a "
                "verdict needs (raise `evaluate.max_minutes`)."
            )
            continue
        f = figures.f_interval
        gap = abs(f.estimate - bar)
        half = f.estimate - f.low if f.estimate >= bar else f.high - f.estimate
        if gap == 0 or per_minute == 0:
            continue
        total = runs * (half / gap) ** 2
        notes.append(
            f"- `{law.id}` is marginal: F {f.estimate:.2f} [{f.low:.2f}, {f.high:.2f}] after "
            f"{runs} runs; an interval clear of {bar} needs about {total:.0f} runs, some "
            f"{max(total - runs, 0) / per_minute:.0f} more minutes of its episode."
        )
    if not notes:
        return ""
    return "\n".join(["What more experience would decide:", "", *notes])
