"""The learner's time step: which steps give each feature a natural threshold.

For a grounded run (``RUN/trace.npz``; explored with the default config when
no run is given), measures each feature's change over steps of 0.1 .. 1.0 s
and prints the threshold of significant change found in the histogram of
|dp|, marked ``*`` where it sits at a significant valley (natural) rather than
at the two-sigma fallback. Draws the smoothed histograms at the configured
default step, with the threshold, to ``--figure`` (a PNG).

    .venv/bin/python benchmarks/bench_learn_step.py                 # explores first (~1.5 min)
    .venv/bin/python benchmarks/bench_learn_step.py --run runs/default --figure step.png

The default ``learn.step_seconds`` is the shortest step at which every feature
of the robot and of the object's image (all but object-position and
object-heading, whose changes are mostly grounding jitter and rare pushes) has
a natural threshold. Per-frame changes (0.1 s) drown in laser noise.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from grounding.features import FEATURES
from learner.mine import change_thresholds
from learner.thresholds import Threshold
from playpen.config import Config
from playpen.pipeline import run_pipeline
from playpen.report.figures import draw_thresholds
from playpen.rundir import RunDir
from playpen.stages.learn import learner_trace, perceived_features

STEPS = (0.1, 0.2, 0.3, 0.5, 0.7, 1.0)


def load_or_explore(run: Path | None) -> tuple[Config, dict[str, np.ndarray]]:
    if run is not None:
        folder = RunDir(run)
        return folder.read_config(), folder.read_trace()
    config = Config()
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="bench-learn-step-") as scratch:
        folder = RunDir(Path(scratch) / "run")
        run_pipeline(folder.path, config, workers=2, stages=("explore",))
        trace = folder.read_trace()
    print(f"explored and grounded the default config in {time.perf_counter() - start:.0f} s")
    return config, trace


def thresholds(config: Config, trace: dict, step_seconds: float) -> dict[str, Threshold]:
    feature_trace = learner_trace(config, trace, perceived_features(trace))
    return change_thresholds(feature_trace, replace(config.learn, step_seconds=step_seconds))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, help="a grounded run folder (default: explore one)")
    parser.add_argument("--figure", type=Path, help="where to draw the default step's histograms")
    args = parser.parse_args()
    config, trace = load_or_explore(args.run)
    default = config.learn.step_seconds
    steps = sorted(set(STEPS) | {default})
    names = [n for n in FEATURES if n in perceived_features(trace)]
    print(f"{'step s':>7} " + " ".join(f"{n[:16]:>17}" for n in names))
    for step in steps:
        found = thresholds(config, trace, step)
        cells = " ".join(
            f"{found[n].value:>16.4f}{'*' if found[n].natural else ' '}" for n in names
        )
        mark = "  <- learn.step_seconds" if step == default else ""
        print(f"{step:>7.2f} {cells}{mark}")
    print("* natural threshold (a significant valley); otherwise mean + 2 sigma")
    figure = args.figure
    if figure is None:
        figure = Path(tempfile.gettempdir()) / "playpen-learn-step.png"
    with figure.open("wb") as handle:
        draw_thresholds(thresholds(config, trace, default), default, handle)
    print(f"histograms at the default step: {figure}")


if __name__ == "__main__":
    main()
