"""Histograms of the object's turn in contact, left against right of centre, step by step.

Reads results that ``bench_rotation.py`` kept (``benchmarks/results/
bench_rotation-<time>.json``, each one run at one step, ``--step-seconds``) and
draws, for each step among them, the changes of ``object-heading-angle`` in the
push law's context, left of centre against right of it, pooled over the runs
at that step. Each change is divided by its own run's eps (the learner's
threshold of significant change at that step), so the dashed lines at +-1 are
every run's threshold and a change beyond them is one the learner labels.
Each panel's legend gives n (overlapping examples, one a stride) and the share
beyond eps in the direction the side should turn the box (up from the left,
down from the right).

    .venv/bin/python benchmarks/draw_rotation_steps.py benchmarks/results/bench_rotation-*.json \\
        --png docs/images/rotation-steps-pooled.png
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

SIDES = (("left of centre", "up", 1.0), ("right of centre", "down", -1.0))
"""Each side of centre, the way a push there should turn the box, and its sign."""


def pooled(paths: list[Path]) -> dict[float, dict[str, list[np.ndarray]]]:
    """Per step (s), per side, each run's changes in contact in units of its eps."""
    found: dict[float, dict[str, list[np.ndarray]]] = {}
    for path in paths:
        figures = json.loads(path.read_text())["figures"]
        step = round(float(figures["step_seconds"]), 3)
        sides = found.setdefault(step, {side: [] for side, _, _ in SIDES})
        for side, _, _ in SIDES:
            changes = figures["in_contact_by_bearing"].get(side, {}).get("changes_deg", [])
            sides[side].append(np.asarray(changes, dtype=float) / figures["eps_deg"])
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, nargs="+", help="bench_rotation's kept JSON")
    parser.add_argument("--png", type=Path, required=True, help="where to draw")
    args = parser.parse_args()
    steps = pooled(args.results)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(
        1, len(steps), figsize=(3.6 * len(steps), 3.4), sharex=True, squeeze=False
    )
    bins = np.linspace(-3, 3, 61)
    for axis, step in zip(axes[0], sorted(steps), strict=True):
        runs = 0
        for side, way, sign in SIDES:
            values = np.concatenate(steps[step][side]) if steps[step][side] else np.empty(0)
            runs = max(runs, len(steps[step][side]))
            share = float((sign * values > 1).mean()) if values.size else float("nan")
            print(f"step {step:g} s, {side}: n {values.size}, beyond eps {way} {share:.0%}")
            if values.size:
                axis.hist(
                    np.clip(values, -3, 3),
                    bins=bins,
                    density=True,
                    alpha=0.6,
                    label=f"{side}: n {values.size}, {way} {share:.0%}",
                )
        for x in (-1, 1):
            axis.axvline(x, color="black", linewidth=0.8, linestyle="--")
        axis.set_title(f"step {step:g} s ({runs} runs)", fontsize=10)
        axis.set_xlabel("change in contact / eps")
        axis.legend(frameon=False, fontsize=7)
    axes[0][0].set_ylabel("density")
    figure.tight_layout()
    figure.savefig(args.png, dpi=110)
    plt.close(figure)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
