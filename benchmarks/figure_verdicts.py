"""The sequential verdicts' headline, from ``bench_verdicts.py``'s kept results: its own
module, being the longest (``benchmarks/figure_lines.py`` names it in ``HEADLINES``).
Every kept file given is read; the first one's run share is the usual case, the
others' are reported beside it."""

from __future__ import annotations

from collections.abc import Sequence

from figure_words import Headline, span

__all__ = ["verdicts"]


def verdicts(results: Sequence[dict]) -> Headline:
    f = results[0]["figures"]
    cases = [
        {"run_share": r["figures"]["run_share"], **case}
        for r in results
        for case in r["figures"]["cases"]
    ]
    usual = f["run_share"]

    def at(rule: str, true_f: float, share: float = usual) -> list[dict]:
        return sorted(
            (
                c
                for c in cases
                if c["rule"] == rule and c["f"] == true_f and c["run_share"] == share
            ),
            key=lambda c: c["rho"],
        )

    rhos = _rhos(at("today", 0.75))

    def shares(rule: str, key: str, true_f: float = 0.75, share: float = usual) -> str:
        return " and ".join(f"{100 * c[key]:.1f} %" for c in at(rule, true_f, share))

    def decisions(rule: str) -> str:
        return span([c["mean_decisions"] for c in cases if c["rule"] == rule], 0)

    evaluation, twice, strict = "anytime", "anytime, two looks", "anytime, two looks, strict"
    correlated = [
        c for c in cases if c["rule"] in (evaluation, twice) and c["f"] == 0.75 and c["rho"] > 0
    ]
    worst = max(correlated, key=lambda c: c["accepted"])
    worst_left = max(c["left_interval"] for c in cases if c["rule"] == evaluation)
    misses = []
    if worst["accepted"] > 0.05:
        misses.append(
            f"false acceptance {100 * worst['accepted']:.1f} % ({worst['rule']}, runs on "
            f"{100 * worst['run_share']:.0f} % of decisions)"
        )
    if worst_left > 0.05:
        misses.append(f"coverage {100 * (1 - worst_left):.1f} %")
    few = sorted({c["run_share"] for c in cases} - {usual})
    sparse = "".join(
        f"; with runs on {100 * share:.0f} % of decisions (the push law's), at rho "
        f"{_rhos(at('today', 0.75, share))}: before "
        f"{shares('today', 'accepted', 0.75, share)} "
        f"({shares('today, two looks', 'accepted', 0.75, share)}), the sequences "
        f"{shares(evaluation, 'accepted', 0.75, share)} "
        f"({shares(twice, 'accepted', 0.75, share)}; "
        f"{shares(strict, 'accepted', 0.75, share)} with a refined law discarded at the cap)"
        for share in few
    )
    return Headline(
        figures=(
            f"{f['episodes']} simulated episodes a case, runs on {100 * usual:.0f} % of "
            f"decisions, correlated at rho {rhos} (0.47 measured on fresh runs' evaluation "
            "episodes): a law of true F 0.75 accepted by the rule before (fixed-sample "
            f"intervals) in {shares('today', 'accepted')} "
            f"({shares('today, two looks', 'accepted')} with a refinement's second look); by "
            f"evaluation's confidence sequences in {shares(evaluation, 'accepted')} "
            f"({shares(twice, 'accepted')}; {shares(strict, 'accepted')} with a refined law "
            f"discarded at the cap){sparse}; the truth outside F's interval at some look: "
            f"{shares('today', 'left_interval')} before, at most {100 * worst_left:.1f} % with "
            f"the sequences; decisions to a verdict {decisions('today')} before, "
            f"{decisions(evaluation)} with the sequences"
        ),
        aim=(
            "false acceptance ≤ 5 % at true F 0.75 with correlated runs; coverage ≥ 95 % at "
            "every look (issue 38)"
        ),
        misses=tuple(misses),
    )


def _rhos(cases: Sequence[dict]) -> str:
    return ", ".join(f"{c['rho']:g}" for c in cases)
