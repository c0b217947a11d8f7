"""The learner's time step: the one chosen from each run's data, and the evidence.

For each grounded run (``RUN/trace.npz``; explored with the default config when
no run is given), prints the step :func:`learner.step.choose_step` reads from
the trace (``learn.step = "data"``, whatever the run's config says), the
reason, and per feature its growth exponent, its driving commands, the
shortest step at which it stands clear of its noise and the shortest with a
natural threshold. ``--table`` adds, per candidate step, each driven feature's
share of labelled changes its driving commands make (``+`` where it stands
clear) and its threshold, marked ``*`` where it sits at a significant valley
(natural) rather than at the two-sigma fallback. ``--figure`` draws the
smoothed histograms at the first run's chosen step (a PNG). The raw figures
are kept in ``benchmarks/results/bench_learn_step-<time>.json``.

    .venv/bin/python benchmarks/bench_learn_step.py                 # explores first (~1.5 min)
    .venv/bin/python benchmarks/bench_learn_step.py runs/default --table --figure step.png
    .venv/bin/python benchmarks/bench_learn_step.py runs/changed/*/seed-30[01]

The rule (docs/decisions.md, "The learner's step, chosen from the data"):
the shortest candidate step, up to the median frame's run of one command, at
which every feature the motors drive stands clear of its noise: at least 0.8
of its changes above its threshold are its driving commands' doing beyond its
jitter's, and some of each driving command's changes are above it.
``learn.step_seconds`` = 0.7 was chosen by hand as the shortest step at which
every feature of the robot and of the object's image had a natural threshold;
on the default experiment's traces the rule gives 0.4-0.8 s.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from keep import keep_result

from grounding.features import FEATURES
from learner.mine import change_thresholds
from learner.step import StepChoice, choose_step
from learner.trace import FeatureTrace
from playpen.config import Config
from playpen.pipeline import run_pipeline
from playpen.report.figures import draw_thresholds
from playpen.rundir import RunDir
from playpen.stages.learn import learner_trace, perceived_features


def load_or_explore(run: Path | None) -> tuple[Config, dict[str, np.ndarray], float | None]:
    """A run's config and trace (and None), or the default config's, explored and
    grounded afresh, and the seconds that took."""
    if run is not None:
        folder = RunDir(run)
        return folder.read_config(), folder.read_trace(), None
    config = Config()
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="bench-learn-step-") as scratch:
        folder = RunDir(Path(scratch) / "run")
        run_pipeline(folder.path, config, workers=2, stages=("explore",))
        trace = folder.read_trace()
    seconds = time.perf_counter() - start
    print(f"explored and grounded the default config in {seconds:.0f} s")
    return config, trace, seconds


def chosen(config: Config, trace: FeatureTrace) -> StepChoice:
    """The step the data gives, whatever the run's config says."""
    return choose_step(trace, replace(config.learn, step="data"))


def print_choice(name: str, choice: StepChoice) -> list[dict]:
    """Print the step chosen and each feature's evidence; the latter, for the kept result."""
    print(f"{name}: {choice.seconds:g} s  ({choice.reason})")
    cells, features = [], []
    for growth in choice.growth:
        first, clear = choice.first_natural(growth.feature), choice.first_clear(growth.feature)
        mark = "driven" if growth.driven else "not driven"
        natural = "none" if first is None else f"{first:g} s"
        cleared = "never" if clear is None else f"from {clear:g} s"
        driving = "; ".join(
            ", ".join(f"{m} {v:g}" for m, v in c if v) or "stop" for c in growth.driving
        )
        cells.append(
            f"{growth.feature} {growth.exponent:.2f} {mark} (by {driving or 'none'}), "
            f"clear {cleared}, natural from {natural}"
        )
        features.append(
            {
                "feature": growth.feature,
                "exponent": float(growth.exponent),
                "driven": growth.driven,
                "driving": [dict(c) for c in growth.driving],
                "clear_from_seconds": clear,
                "natural_from_seconds": first,
            }
        )
    print("    " + "\n    ".join(cells))
    return features


def print_table(choice: StepChoice) -> list[dict]:
    """Print every candidate step's readings of the counted features; them, for the kept
    result."""
    names = [n for n in FEATURES if n in choice.counted]
    rows = []
    print(f"{'step s':>7} " + " ".join(f"{n[:22]:>23}" for n in names))
    for candidate in choice.candidates:
        found = {r.feature: r for r in candidate.readings}
        cells = " ".join(
            f"{found[n].share:>6.2f}{'+' if found[n].clear else ' '} "
            f"{found[n].threshold:>14.4f}{'*' if found[n].natural else ' '}"
            if n in found
            else f"{'-':>23}"
            for n in names
        )
        mark = "  <- chosen" if candidate.frames == choice.frames else ""
        print(f"{candidate.seconds:>7.2f} {cells}{mark}")
        readings = {
            n: {
                "share": float(found[n].share),
                "clear": bool(found[n].clear),
                "threshold": float(found[n].threshold),
                "natural": bool(found[n].natural),
            }
            for n in names
            if n in found
        }
        rows.append(
            {
                "seconds": candidate.seconds,
                "frames": candidate.frames,
                "chosen": candidate.frames == choice.frames,
                "readings": readings,
            }
        )
    print("share of labelled changes the driving commands make, + where clear; threshold,")
    print("* where natural (a significant valley), otherwise mean + 2 sigma")
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "runs", nargs="*", type=Path, help="grounded run folders (default: explore one)"
    )
    parser.add_argument("--table", action="store_true", help="every candidate's thresholds")
    parser.add_argument("--figure", type=Path, help="where to draw the first run's histograms")
    args = parser.parse_args()
    first: tuple[Config, FeatureTrace, StepChoice] | None = None
    kept = []
    for run in args.runs or [None]:
        config, arrays, explored = load_or_explore(run)
        trace = learner_trace(config, arrays, perceived_features(arrays))
        choice = chosen(config, trace)
        figures = {
            "run": str(run or "the default config"),
            "seed": config.seed,
            "explore_seconds": explored,
            "step_seconds": choice.seconds,
            "step_frames": choice.frames,
            "reason": choice.reason,
        }
        figures["features"] = print_choice(str(run or "the default config"), choice)
        if args.table:
            figures["table"] = print_table(choice)
        kept.append(figures)
        first = first or (config, trace, choice)
    if args.figure is not None and first is not None:
        config, trace, choice = first
        found = change_thresholds(trace, config.learn.at(choice.seconds))
        with args.figure.open("wb") as handle:
            draw_thresholds(found, choice.seconds, handle)
        print(f"histograms at the chosen step: {args.figure}")
    seeds = [figures["seed"] for figures in kept]
    path = keep_result("bench_learn_step", seeds, {"with_table": args.table, "runs": kept})
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
