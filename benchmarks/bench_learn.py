"""Learning speed: mining laws from synthetic traces of growing length.

Builds a synthetic trace of n frames at 10 Hz with 8 features (a position and
a heading vector, the heading angle, and five scalars, one of which rises by
turning in a context) and 2 motors babbled from the paper's motor set, then
times ``mine_laws`` on it with the default ``LearnSpec``. The baseline,
measured in the same run, is the floor of any sort-based learner: one
``argsort`` of every variable over the same examples. Prints time per size,
the ratio to the baseline, and the growth exponent (the slope of log time
against log n) next to n log n's over the same range. The raw figures are kept
in ``benchmarks/results/bench_learn-<time>.json``.

    .venv/bin/python benchmarks/bench_learn.py                  # 10^4, 10^5, 10^6 frames
    .venv/bin/python benchmarks/bench_learn.py --sizes 10000 100000

Aims (issue 4): 10^6 frames in at most 10 s; growth no worse than n log n.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from keep import keep_result

from learner.deltas import examples
from learner.mine import mine_laws
from learner.specs import LearnSpec
from learner.trace import FeatureTrace

MOTOR_SET = ((0.15, 0.0), (0.0, 0.3), (0.0, -0.3))
RATE_HZ = 10.0
HOLD_FRAMES = 20


def synthetic_trace(frames: int, rng: np.random.Generator) -> FeatureTrace:
    """A babbling robot's trace with a self-model and one planted context law."""
    holds = math.ceil(frames / HOLD_FRAMES)
    commands = np.asarray(MOTOR_SET)[rng.integers(0, len(MOTOR_SET), holds)]
    drive, turn = np.repeat(commands, HOLD_FRAMES, axis=0)[:frames].T
    dt = 1.0 / RATE_HZ
    angle = np.cumsum(turn * dt + rng.normal(0, 0.002, frames))
    heading = np.column_stack((np.cos(angle), np.sin(angle)))
    position = np.cumsum(heading * (drive * dt)[:, None], axis=0)
    position += rng.normal(0, 0.002, (frames, 2))
    context = np.repeat(rng.uniform(0, 1, holds), HOLD_FRAMES)[:frames]
    rises = np.where((turn > 0) & (context <= 0.5), 0.02, 0.0)
    features = {
        "position": position,
        "heading": heading,
        "heading-angle": (angle + np.pi) % (2 * np.pi) - np.pi,
        "planted": np.cumsum(rises + rng.normal(0, 0.002, frames)),
        "context": context,
        "walk": np.cumsum(rng.normal(0, 0.01, frames)),
        "noise": rng.normal(0, 1, frames),
        "sometimes": np.where(rng.uniform(size=frames) < 0.1, np.nan, rng.normal(0, 1, frames)),
    }
    return FeatureTrace(
        features=features,
        motors={"drive": drive, "turn": turn},
        rate_hz=RATE_HZ,
        session=np.arange(frames) // 3000,
        angular=frozenset({"heading-angle"}),
    )


def time_baseline(trace: FeatureTrace, spec: LearnSpec) -> float:
    """One argsort of every variable over the learner's examples."""
    ex = examples(trace, *spec.frames(trace.rate_hz))
    columns = [v[:, 0] for v in ex.features.values() if v.shape[1] == 1]
    columns += list(ex.motors.values())
    start = time.perf_counter()
    for column in columns:
        np.argsort(column, kind="stable")
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000, 1_000_000])
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    spec = LearnSpec(step="fixed")  # the miner's time at the fixed step, not the chooser's
    rows = []
    for size in args.sizes:
        trace = synthetic_trace(size, np.random.default_rng(args.seed))
        start = time.perf_counter()
        laws = mine_laws(trace, spec)
        took = time.perf_counter() - start
        baseline = time_baseline(trace, spec)
        rows.append((size, took, baseline, len(laws)))
        print(
            f"{size:>9} frames: {took:7.2f} s  ({len(laws)} laws)   "
            f"baseline (one sort per variable) {baseline:6.3f} s   ratio {took / baseline:6.1f}"
        )
    figures: dict = {
        "seed": args.seed,
        "sizes": [
            {
                "frames": size,
                "seconds": took,
                "laws": laws,
                "baseline_seconds": baseline,
                "ratio": took / baseline,
            }
            for size, took, baseline, laws in rows
        ],
    }
    if len(rows) >= 2:
        (n1, t1, _, _), (n2, t2, _, _) = rows[0], rows[-1]
        exponent = math.log(t2 / t1) / math.log(n2 / n1)
        nlogn = math.log(n2 * math.log(n2) / (n1 * math.log(n1))) / math.log(n2 / n1)
        print(f"growth exponent {n1} -> {n2}: {exponent:.2f}  (n log n: {nlogn:.2f})")
        figures["growth"] = {"from": n1, "to": n2, "exponent": exponent, "nlogn": nlogn}
    for size, took, _, _ in rows:
        if size == 1_000_000:
            print(f"10^6 frames: {took:.2f} s  (aim <= 10 s)")
    path = keep_result("bench_learn", [args.seed], figures)
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
