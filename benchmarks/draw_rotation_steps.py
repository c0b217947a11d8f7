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
down from the right). ``--grid PNG`` also draws one panel per run (a row per
seed, a column per step), in degrees, dashed at that run's eps. Pass one set of
results (one run per seed at each step): a later result for the same seed and
step replaces an earlier one.

    .venv/bin/python benchmarks/draw_rotation_steps.py benchmarks/results/bench_rotation-*.json \\
        --png docs/images/rotation-steps-pooled.png --grid docs/images/rotation-steps-seeds.png
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

SIDES = (("left of centre", "up", 1.0, "C0"), ("right of centre", "down", -1.0, "C1"))
"""Each side of centre, the way a push there should turn the box, its sign and colour."""


def read(paths: list[Path]) -> dict[tuple[int, float], dict]:
    """The kept figures by (seed, step in s); a later result for the same pair wins."""
    found = {}
    for path in sorted(paths):
        figures = json.loads(path.read_text())["figures"]
        found[(int(figures["seed"]), round(float(figures["step_seconds"]), 3))] = figures
    return found


def changes(figures: dict, side: str) -> np.ndarray:
    """One run's changes in contact on ``side`` of centre (deg)."""
    kept = figures["in_contact_by_bearing"].get(side, {}).get("changes_deg", [])
    return np.asarray(kept, dtype=float)


def share(values: np.ndarray, sign: float, eps: float) -> float:
    """The share of ``values`` beyond ``eps`` the way ``sign`` says (NaN with none)."""
    return float((sign * values > eps).mean()) if values.size else math.nan


def draw_pooled(runs: dict[tuple[int, float], dict], path: Path, plt) -> None:
    """One panel per step: the runs' changes in units of their eps, pooled."""
    steps = sorted({step for _, step in runs})
    figure, axes = plt.subplots(1, len(steps), figsize=(3.6 * len(steps), 3.4), squeeze=False)
    bins = np.linspace(-3, 3, 61)
    for axis, step in zip(axes[0], steps, strict=True):
        at = [f for (_, s), f in sorted(runs.items()) if s == step]
        for side, way, sign, colour in SIDES:
            values = np.concatenate([changes(f, side) / f["eps_deg"] for f in at])
            beyond = share(values, sign, 1.0)
            print(f"step {step:g} s, {side}: n {values.size}, beyond eps {way} {beyond:.0%}")
            if values.size:
                axis.hist(
                    np.clip(values, -3, 3),
                    bins=bins,
                    density=True,
                    alpha=0.6,
                    color=colour,
                    label=f"{side}: n {values.size}, {way} {beyond:.0%}",
                )
        for x in (-1, 1):
            axis.axvline(x, color="black", linewidth=0.8, linestyle="--")
        axis.set_title(f"step {step:g} s ({len(at)} runs)", fontsize=10)
        axis.set_xlabel("change in contact / eps (clipped to +-3)")
        axis.legend(frameon=False, fontsize=7)
    axes[0][0].set_ylabel("density")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    print(f"wrote {path}")


def draw_grid(runs: dict[tuple[int, float], dict], path: Path, plt) -> None:
    """A panel per run (row: seed, column: step), in degrees, dashed at its eps."""
    seeds = sorted({seed for seed, _ in runs})
    steps = sorted({step for _, step in runs})
    figure, axes = plt.subplots(
        len(seeds),
        len(steps),
        figsize=(3.2 * len(steps), 1.5 * len(seeds)),
        sharex=True,
        squeeze=False,
    )
    bins = np.linspace(-60, 60, 61)
    for row, seed in enumerate(seeds):
        for column, step in enumerate(steps):
            axis = axes[row][column]
            figures = runs.get((seed, step))
            if figures is None:
                axis.set_axis_off()
                continue
            eps = figures["eps_deg"]
            words = []
            for side, way, sign, colour in SIDES:
                values = changes(figures, side)
                if not values.size:
                    words.append(f"{way} of none")
                    continue
                words.append(f"{way} {share(values, sign, eps):.0%} of {values.size}")
                axis.hist(np.clip(values, -60, 60), bins=bins, alpha=0.6, color=colour, label=side)
            for x in (-eps, eps):
                axis.axvline(x, color="black", linewidth=0.8, linestyle="--")
            axis.set_title(
                f"seed {seed}, {step:g} s, eps {eps:.0f}°: " + ", ".join(words),
                fontsize=7,
            )
            axis.tick_params(labelsize=6)
    axes[0][0].legend(frameon=False, fontsize=6)
    for axis in axes[-1]:
        axis.set_xlabel("change in contact (deg, clipped to +-60)", fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)
    print(f"wrote {path}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, nargs="+", help="bench_rotation's kept JSON")
    parser.add_argument("--png", type=Path, required=True, help="where to draw the pooled panels")
    parser.add_argument("--grid", type=Path, help="where to draw a panel per run")
    args = parser.parse_args()
    runs = read(args.results)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    draw_pooled(runs, args.png, plt)
    if args.grid:
        draw_grid(runs, args.grid, plt)


if __name__ == "__main__":
    main()
