"""One line per benchmark: the figures of its raw results in words, its aim, and whether
they meet it.

For each benchmark that has a headline, :data:`HEADLINES` holds its title and a
function from its cited results (the JSON files ``benchmarks/keep.py`` wrote,
read as they are) to a :class:`Headline`: the figures in words, the aim, and
what falls short of it, judged from the same figures. ``benchmarks/headlines.py``
writes the README's and the results page's lines from them.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable, Sequence

from figure_curiosity import curiosity
from figure_verdicts import verdicts
from figure_words import TIMES, Headline, pct, pct_span, seeds_text, short_of, span

__all__ = ["HEADLINES", "Headline"]


# -- one function per benchmark: the figures of its cited files -> a headline -------------


def push(results: Sequence[dict]) -> Headline:
    runs = [run for result in results for run in result["figures"]["runs"]]
    near = ", ".join(f"{r['seed']} {pct(r['planner']['within_0.05'])}" for r in runs)
    far = [r["planner"]["within_0.10"] for r in runs]
    medians = [r["plan_seconds"]["median"] for r in runs]
    maxima = [r["plan_seconds"]["max"] for r in runs]
    kinds = sorted({kind for r in runs for kind in r["fidelity"]})

    def shares(prefix: str) -> list[float]:
        return [r["fidelity"][k]["share"] for r in runs for k in kinds if k.startswith(prefix)]

    fidelity = ", ".join(
        f"{name} {pct_span(shares(prefix))}"
        for name, prefix in (("moves", "move"), ("turns", "turn"), ("pushes", "push"))
        if shares(prefix)
    )
    misses = short_of(
        [
            *((r["planner"]["within_0.05"] >= 0.95, f"{r['seed']} within 5 cm") for r in runs),
            *((r["planner"]["within_0.10"] >= 0.98, f"{r['seed']} within 10 cm") for r in runs),
            (max(medians) <= 0.1, "plan median"),
            (max(maxima) <= 0.5, "plan max"),
        ]
    )
    return Headline(
        figures=(
            f"within 5 cm, by seed: {near}; within 10 cm {pct_span(far)}; plans median "
            f"{span(medians, 3)} s, max {span(maxima, 2)} s; the predicted effect came true "
            f"on {fidelity} of their steps"
        ),
        aim="≥ 95 % within 5 cm and ≥ 98 % within 10 cm on each run; plan median ≤ 0.1 s, "
        "max ≤ 0.5 s",
        misses=misses,
    )


CHANGED_AIMS = {
    "default": 0.95,
    "half-speed turning": 0.95,
    "reverse too": 0.95,
    "faster drive": 0.95,
    "right turn only": 0.90,
}
"""Each variant's aim within 5 cm (issue 36); a variant not named here has none."""


def changed(results: Sequence[dict]) -> Headline:
    sets, short, misses, far = [], [], [], []
    for result in results:
        seeds = seeds_text(result["seeds"])
        parts, brief = [], []
        for name, variant in result["figures"]["variants"].items():
            pushes = variant.get("pushes")
            law = f"push law on {variant['push_law']} of {variant['runs']} seeds"
            if not pushes:
                parts.append(f"{name}: {law}, no push")
                continue
            near = pushes["within_0.05"]
            far.append(pushes["within_0.10"])
            backed = f", {pushes['backed_up']} plans back up" if pushes.get("backed_up") else ""
            parts.append(f"{name} {pct(near)} of {pushes['pushes']} ({law}{backed})")
            brief.append(f"{name} {pct(near)} of {pushes['pushes']}")
            if near < CHANGED_AIMS.get(name, 0.0):
                misses.append(f"{name} on {seeds}")
        sets.append(f"on seeds {seeds}, {'; '.join(parts)}")
        short.append(f"on seeds {seeds}, {', '.join(brief)}")
    return Headline(
        figures=f"within 5 cm {' — '.join(sets)}; within 10 cm {pct_span(far)}",
        aim="within 5 cm ≥ 95 % (the default, half-speed turning, reverse, faster drive), "
        "≥ 90 % (right turn only), on each set of seeds",
        misses=tuple(misses),
        brief=f"within 5 cm {'; '.join(short)}; within 10 cm {pct_span(far)}",
    )


PAPER_PROTOCOL = "evaluate.protocol=paper"
"""The override that marks a set judged by the paper's protocol, whose aim is 8 of 10."""
PAPER_BUDGET = {"explore.episodes=4", PAPER_PROTOCOL}
"""The overrides of the paper's budget and protocol; a set with any other has no aim (a
point of a learning curve, say)."""


def evaluate(results: Sequence[dict]) -> Headline:
    parts, short, misses = [], [], []
    for result in results:
        everywhere = list(result["figures"].get("overrides", []))
        for name, group in result["figures"]["sets"].items():
            counts = group["counts"]
            missed = [
                f"{run['seed']}: {', '.join(run['failed'])}"
                for run in group["runs"]
                if run["failed"]
            ]
            why = f"; missed on {'; '.join(missed)}" if missed else ""
            overrides = [*everywhere, *group["overrides"]]
            paper = PAPER_PROTOCOL in overrides
            how = f", `{' '.join(overrides)}`" if overrides else ""
            parts.append(
                f"{counts['all']} of {counts['seeds']} of {name} "
                f"({seeds_text(group['seeds'])}{how}{why})"
            )
            protocol = ", the paper's protocol" if paper else ""
            protocol += "".join(f", `{o}`" for o in everywhere)
            short.append(
                f"{counts['all']} of {counts['seeds']} of {name} "
                f"({seeds_text(group['seeds'])}{protocol})"
            )
            aimed = set(overrides) <= PAPER_BUDGET
            if aimed and counts["all"] < (0.8 if paper else 0.9) * counts["seeds"]:
                misses.append(name)
    return Headline(
        figures=f"all the paper's findings held on {'; '.join(parts)}",
        aim="all the findings on ≥ 9 of every 10 seeds; with the paper's budget and protocol "
        "≥ 8 of 10 (a set with other overrides: no aim)",
        misses=tuple(misses),
        brief=f"all the paper's findings held on {', '.join(short)}",
    )


def run(results: Sequence[dict]) -> Headline:
    """The last file's run; where files of other commits are cited too (runs alternating
    with the code before), the median of each commit's command times and their ratio."""
    figures = results[-1]["figures"]
    stages = figures["stages"]
    named = ", ".join(
        f"{name} {stages[name]['seconds']:.1f} s"
        for name in ("explore", "ground", "evaluate", "push demos")
        if name in stages
    )
    now = results[-1]["commit"]
    mine = [r["figures"]["command_seconds"] for r in results if r["commit"] == now]
    before = [r["figures"]["command_seconds"] for r in results if r["commit"] != now]
    checks = [(figures["command_seconds"] <= 60, "the run's time")]
    against, aim = "", "≤ 60 s"
    if before:
        ratio = statistics.median(mine) / statistics.median(before)
        against = (
            f"; alternating with the code before ({len(before)} and {len(mine)} runs): median "
            f"{statistics.median(mine):.1f} s against {statistics.median(before):.1f} s, "
            f"{ratio:.2f} {TIMES}"
        )
        aim += "; ≤ 10 % longer than the code before (issue 38)"
        checks.append((ratio <= 1.10, "10 % of the code before"))
    return Headline(
        figures=(
            f"`playpen run` of seed 0 in {figures['command_seconds']:.1f} s (the stages "
            f"{figures['stages_seconds']:.1f} s: {named}); {figures['ratio']:.2f} {TIMES} bare "
            f"pybullet physics and laser for the same simulated time{against}"
        ),
        aim=aim,
        misses=short_of(checks),
    )


def explore(results: Sequence[dict]) -> Headline:
    f = results[0]["figures"]
    return Headline(
        figures=(
            f"{f['episodes']} {TIMES} {f['minutes']:.0f} simulated minutes in "
            f"{f['explore_seconds']:.2f} s on one worker, {f['real_time_factor']:.0f} {TIMES} real "
            f"time; {f['ratio']:.2f} {TIMES} the bare pybullet loop with the same physics steps "
            f"and scans, {f['bare_seconds']:.2f} s"
        ),
        aim="≤ 30 s; ratio ≤ 1.3",
        misses=short_of(
            [(f["explore_seconds"] <= 30, "the time"), (f["ratio"] <= 1.3, "the ratio")]
        ),
    )


def learn(results: Sequence[dict]) -> Headline:
    f = results[0]["figures"]
    sizes = f["sizes"]
    each = ", ".join(f"10^{len(str(s['frames'])) - 1} frames {s['seconds']:.2f} s" for s in sizes)
    largest = max(sizes, key=lambda s: s["frames"])
    growth = f["growth"]
    return Headline(
        figures=(
            f"{each}; growth exponent {growth['exponent']:.2f} (n log n: "
            f"{growth['nlogn']:.2f}); {span([s['ratio'] for s in sizes], 0)} {TIMES} one sort of "
            "every variable"
        ),
        aim="10^6 frames ≤ 10 s; growth ≤ n log n",
        misses=short_of(
            [
                (largest["seconds"] <= 10, "the time"),
                (growth["exponent"] <= growth["nlogn"], "the growth"),
            ]
        ),
    )


def planners(results: Sequence[dict]) -> Headline:
    f = results[0]["figures"]
    solved = f["planners"]
    laws = [p for p in solved if "pose" not in p["problem"]]
    pose = [p for p in solved if "pose" in p["problem"]]
    cli = [p["pyperplan_cli_seconds"] for p in solved]
    law_text = (
        f"{span([p['pyperplan_cli_seconds'] for p in laws], 2)} s on the law problem, "
        if laws
        else ""
    )
    return Headline(
        figures=(
            f"pyperplan's command line {law_text}"
            f"{span([p['pyperplan_cli_seconds'] for p in pose], 2)} s on the "
            f"{len(pose)} pose problems; Fast Downward through unified-planning "
            f"{span([p['fast_downward_seconds'] for p in pose], 2)} s; the search alone on a "
            "task grounded once, Fast Downward "
            f"{span([s['fast_downward_search_seconds'] for s in f['search']], 3)} s"
        ),
        aim="pyperplan's command line < 10 s on each problem",
        misses=short_of([(max(cli) < 10, "the command line's time")]),
    )


def grounding(results: Sequence[dict]) -> Headline:
    f = results[0]["figures"]
    seeds = f["seeds"]
    timing = [s["seconds_per_frame"] for s in seeds]
    accuracy = [s["accuracy"] for s in seeds]
    online = [t["online_median"] for t in timing]

    def centimetres(figure: str, shape: str) -> str:
        return span([a[figure][shape] for a in accuracy], 1, 100)

    return Headline(
        figures=(
            f"the online step {span(online, 2, 1000)} ms a frame (median), "
            f"{span([t['online_ratio'] for t in timing], 2)} {TIMES} the simulation's own time per "
            f"frame; recognition {span([a['recognition'] for a in accuracy], 1, 100)} %; "
            f"object position median, bin {centimetres('position_median_m', 'bin')} cm "
            f"(p90 {centimetres('position_p90_m', 'bin')} cm), can "
            f"{centimetres('position_median_m', 'can')} cm; every "
            f"accuracy aim met on {f['seeds_meeting_aims']} of {len(seeds)} seeds"
        ),
        aim="≤ 1 ms a frame; the accuracy aims on every seed",
        misses=short_of(
            [
                (max(online) <= 0.001, "the online step"),
                (f["seeds_meeting_aims"] == len(seeds), "the accuracy"),
            ]
        ),
    )


def localise(results: Sequence[dict]) -> Headline:
    f = results[0]["figures"]
    seeds = f["seeds"]
    mapping = [s["mapping"] for s in seeds]
    return Headline(
        figures=(
            f"mapping as it goes: position p95 "
            f"{span([m['position_p95_m'] for m in mapping], 1, 100)} cm, max "
            f"{span([m['position_max_m'] for m in mapping], 1, 100)} cm; heading p95 "
            f"{span([m['heading_p95_deg'] for m in mapping], 2)}°; dead reckoning alone p95 "
            f"{span([s['dead_reckoning']['position_p95_m'] for s in seeds], 1, 100)} cm; the "
            f"aims met on {f['seeds_meeting_aims']} of {len(seeds)} seeds "
            f"({seeds_text([s['seed'] for s in seeds])})"
        ),
        aim="position p95 ≤ 3 cm, heading p95 ≤ 2°, no divergence, on every seed",
        misses=short_of([(f["seeds_meeting_aims"] == len(seeds), "the aims on every seed")]),
    )


def classes(results: Sequence[dict]) -> Headline:
    runs = [r for result in results for r in result["figures"]["runs"]]
    return Headline(
        figures=(
            f"the bin's positions more than 3 cm off on "
            f"{span([r['off_share']['bin'] for r in runs], 1, 100)} % of frames, median "
            f"{span([r['position_median_m']['bin'] for r in runs], 1, 100)} cm, p90 "
            f"{span([r['position_p90_m']['bin'] for r in runs], 1, 100)} cm; frames in view "
            f"without a position {span([r['unposed'] for r in runs], 1, 100)} %; recognition "
            f"{span([r['recognition'] for r in runs], 1, 100)} %; the boxy classes at most "
            f"{span([r['boxy_can_share_max'] for r in runs], 1, 100)} % can, the round one "
            f"{span([r['round_can_share_min'] for r in runs], 1, 100)} %"
        ),
        aim="boxy classes < 10 % can, the round one > 90 %",
        misses=short_of(
            [
                (all(r["boxy_can_share_max"] < 0.1 for r in runs), "the boxy classes"),
                (all(r["round_can_share_min"] > 0.9 for r in runs), "the round class"),
            ]
        ),
    )


def startup(results: Sequence[dict]) -> Headline:
    commands = results[0]["figures"]["commands"]
    timed = {name: c["median"] for name, c in commands.items() if name != "python -c pass"}
    return Headline(
        figures=(
            ", ".join(f"`{name}` {seconds:.3f} s" for name, seconds in timed.items())
            + f" (median), against {commands['python -c pass']['median']:.3f} s for "
            "`python -c pass`"
        ),
        aim="each ≤ 0.3 s",
        misses=tuple(name for name, seconds in timed.items() if seconds > 0.3),
    )


def sweep(results: Sequence[dict]) -> Headline:
    f = results[0]["figures"]
    return Headline(
        figures=(
            f"{f['runs']} runs (seeds {seeds_text(results[0]['seeds'])}) one after another "
            "through the process pool "
            f"{f['pool_seconds']:.1f} s, as `playpen sweep` on a {f['workers']}-worker Dask "
            f"cluster {f['sweep_seconds']:.1f} s, ratio {f['ratio']:.2f}; the result files "
            f"byte for byte the same in {f['same_result_files']} of {f['runs']}; all "
            f"findings held in {f['all_findings_held']} of {f['runs']}"
        ),
        aim=f"≤ 1.10 {TIMES} the pool; the same files",
        misses=short_of(
            [(f["ratio"] <= 1.10, "the ratio"), (f["same_result_files"] == f["runs"], "the files")]
        ),
    )


def faults(results: Sequence[dict]) -> Headline:
    f = results[0]["figures"]
    kinds = f["faults"]
    crashes = sum(k["crashes"] for k in kinds.values())
    each = ", ".join(f"{pct(k['success'])} ({name})" for name, k in kinds.items())
    return Headline(
        figures=(
            f"{crashes} crashes (a record not written and read back whole counts as one); "
            f"success within 10 cm: {each}"
        ),
        aim="no crash, no corrupt record",
        misses=short_of([(crashes == 0, "crashes")]),
    )


HEADLINES: dict[str, tuple[str, Callable[[Sequence[dict]], Headline]]] = {
    "bench_push": ("Pushes", push),
    "bench_changed": ("Changed experiments", changed),
    "bench_evaluate": ("The paper's findings", evaluate),
    "bench_run": ("A whole run", run),
    "bench_explore": ("Exploration", explore),
    "bench_learn": ("Learning", learn),
    "bench_planners": ("Planners", planners),
    "bench_grounding": ("Grounding", grounding),
    "bench_localise": ("The robot's own pose", localise),
    "bench_classes": ("Shape classes", classes),
    "bench_sweep": ("Sweeps", sweep),
    "bench_faults": ("Faults", faults),
    "bench_startup": ("Start-up", startup),
    "bench_verdicts": ("Sequential verdicts", verdicts),
    "bench_curiosity": ("Curious babbling", curiosity),
}
"""Each benchmark with a headline: its title and the function writing it, in page order."""
