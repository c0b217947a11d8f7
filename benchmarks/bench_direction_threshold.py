"""eps' three ways, per seed: the histogram's valley, and the null of unrelated directions
read two ways (uniform directions, or the reference taken at another time).

For each run folder (a default-config exploration, e.g. those
``bench_evaluate.py --out`` keeps) and each pair of vector features of the
same dimension, over the steps whose change exceeds eps:

- ``valley``: the paper's rule ("chosen the same way" as eps), the first
  significant minimum of the smoothed histogram of 1 - cos, with the share
  of changes below it against the share the uniform null puts there;
- ``uniform``: the one-sided Kolmogorov-Smirnov point against the law of
  1 - cos for directions uniform in the plane (``null_misalignment``), as
  the learner reads eps', and whether it is natural (``*``);
- ``shifted``: the same point against an empirical null, the same changes
  paired with the reference from another time (five circular shifts of the
  examples), which keeps whatever preferred directions each has.

Prints one line per seed and pair. The baseline is ``uniform`` (the learner's
rule), measured in the same run. The raw figures are kept in
``benchmarks/results/bench_direction_threshold-<time>.json``.

    .venv/bin/python benchmarks/bench_direction_threshold.py runs/bench/fresh/seed-10*
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from keep import keep_result

from learner.deltas import examples
from learner.labels import direction_misalignment
from learner.mine import change_thresholds
from learner.thresholds import alignment_threshold, change_threshold, null_misalignment
from playpen.records import learned_config
from playpen.rundir import RunDir
from playpen.stages.learn import learner_trace, perceived_features

SHIFTS = 5


def shifted(delta: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """1 - cos of each change against the reference of an example far away in time."""
    n = len(delta)
    parts = []
    for i in range(1, SHIFTS + 1):
        other = np.roll(reference, -max(1, i * n // (SHIFTS + 1)), axis=0)
        parts.append(direction_misalignment(delta, other))
    return np.concatenate(parts)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args()
    rows, seeds = [], []
    for path in args.runs:
        run = RunDir(path)
        config = learned_config(run)
        seeds.append(config.seed)
        arrays = run.read_trace()
        trace = learner_trace(config, arrays, perceived_features(arrays))
        step, stride = config.learn.frames(config.rate_hz)
        ex = examples(trace, step, stride)
        eps = change_thresholds(trace, config.learn)
        vectors = sorted(name for name, dim in trace.dims.items() if dim == 2)
        for prop in vectors:
            for ref in vectors:
                if ref == prop or prop not in eps:
                    continue
                delta, reference = ex.deltas[prop], ex.features[ref]
                moved = np.isfinite(delta).all(1) & np.isfinite(reference).all(1)
                moved &= np.linalg.norm(delta, axis=1) > eps[prop].value
                if moved.sum() < 10:
                    continue
                mis = direction_misalignment(delta[moved], reference[moved])
                valley = change_threshold(mis, bins=config.learn.bins)
                below = float((mis <= valley.value).mean())
                null_below = float(null_misalignment(valley.value, 2))
                kw = {"dim": 2, "overlap": step / stride, "z": config.learn.z}
                uniform = alignment_threshold(mis, **kw)
                empirical = alignment_threshold(
                    mis, null=shifted(delta[moved], reference[moved]), **kw
                )
                steps = moved.sum() // (step // stride)
                rows.append(
                    {
                        "run": str(path),
                        "seed": config.seed,
                        "property": prop,
                        "reference": ref,
                        "steps": int(steps),
                        "valley": float(valley.value),
                        "below_valley": below,
                        "null_below_valley": null_below,
                        "uniform": float(uniform.value),
                        "uniform_natural": bool(uniform.natural),
                        "shifted": float(empirical.value),
                        "shifted_natural": bool(empirical.natural),
                    }
                )
                print(
                    f"seed {config.seed} {prop} direction[{ref}]: n {steps} steps; "
                    f"valley {valley.value:.2f} ({below:.2f} below it, null "
                    f"{null_below:.2f}); uniform {uniform.value:.2f}"
                    f"{'*' if uniform.natural else ''}; shifted {empirical.value:.2f}"
                    f"{'*' if empirical.natural else ''}",
                    flush=True,
                )
    path = keep_result("bench_direction_threshold", seeds, {"shifts": SHIFTS, "rows": rows})
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
