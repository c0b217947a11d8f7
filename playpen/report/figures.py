"""The report's plots: the thresholds of significant change, and the exploration.

:func:`draw_thresholds` draws, for every feature, the histogram of its change
magnitudes |dp| over the learner's step, the smoothed curve the threshold was
read from, and the threshold eps itself (red where it sits at a valley of the
curve, orange where no valley was significant and the mean plus two standard
deviations was used). :func:`draw_exploration` draws each exploration
episode from above: the playpen, the robot's path, and each object's path by
the simulator's truth, with the positions the robot perceived for it. Both
write a PNG (or SVG) to an open binary file, with matplotlib's Agg backend.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import IO

import numpy as np

from grounding.features import FEATURES
from learner.thresholds import Threshold
from playpen.config import Config
from playpen.rundir import true_robot_pose

__all__ = ["draw_exploration", "draw_thresholds", "pyplot"]


def pyplot():
    """matplotlib's pyplot on the Agg backend (no screen needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def draw_thresholds(
    found: Mapping[str, Threshold], step_seconds: float, handle: IO[bytes], fmt: str = "png"
) -> None:
    """Every feature's |change| histogram with its threshold eps marked."""
    plt = pyplot()
    names = [name for name in FEATURES if name in found]
    columns = min(4, max(1, len(names)))
    rows = max(1, math.ceil(len(names) / columns))
    fig, axes = plt.subplots(rows, columns, figsize=(3.3 * columns, 2.9 * rows), squeeze=False)
    for ax, name in zip(axes.flat, names, strict=False):
        threshold = found[name]
        h = threshold.histogram
        ax.bar(h.centres, h.counts, width=np.diff(h.edges), color="0.82", label="changes")
        ax.plot(h.centres, h.smoothed, color="C0", linewidth=1.2, label="smoothed")
        colour = "C3" if threshold.natural else "C1"
        kind = "valley" if threshold.natural else "mean + 2 sd"
        ax.axvline(threshold.value, color=colour, linestyle="--", label=f"ε ({kind})")
        ax.set_title(f"{name}\nε = {threshold.value:.3g} ({kind})", fontsize=9)
        ax.set_yscale("symlog", linthresh=10)
        ax.set_xlabel("|Δ|", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(names) :]:
        ax.axis("off")
    if names:
        axes.flat[0].legend(fontsize=7, loc="upper right")
    fig.suptitle(f"|change| over {step_seconds:g} s steps (counts, symlog)", fontsize=10)
    fig.tight_layout()
    fig.savefig(handle, format=fmt, dpi=100)
    plt.close(fig)


def draw_exploration(trace: Mapping[str, np.ndarray], config: Config, handle: IO[bytes]) -> None:
    """Each exploration episode from above: robot path, object paths (truth), sightings."""
    plt = pyplot()
    episodes = np.unique(trace["episode"])
    columns = min(4, max(1, len(episodes)))
    rows = max(1, math.ceil(len(episodes) / columns))
    fig, axes = plt.subplots(rows, columns, figsize=(2.9 * columns, 3.0 * rows), squeeze=False)
    names = [str(name) for name in trace["object_names"]]
    radius = config.world.playpen_radius
    limit = radius * 1.6
    for ax, episode in zip(axes.flat, episodes, strict=False):
        rows_of = trace["episode"] == episode
        ax.add_patch(plt.Circle((0, 0), radius, fill=False, color="0.5", linewidth=1))
        robot = true_robot_pose(trace)[rows_of]  # the true path, as the objects'
        ax.plot(robot[:, 0], robot[:, 1], color="C0", linewidth=0.6, alpha=0.8, label="robot")
        ids = trace["object_id"][rows_of]
        truth = trace["truth_object_pose"][rows_of]
        seen = trace["object-position"][rows_of]
        for index, name in enumerate(names):
            here = ids == index
            if not here.any():
                continue
            path = np.where(here[:, None], truth[:, :2], np.nan)  # gaps between visits
            ax.plot(path[:, 0], path[:, 1], color=f"C{index + 1}", linewidth=1.6, label=name)
            sighted = here & np.isfinite(seen).all(axis=1)
            ax.scatter(seen[sighted, 0], seen[sighted, 1], s=1, color=f"C{index + 1}", alpha=0.15)
        ax.set_xlim(-limit, limit)
        ax.set_ylim(-limit, limit)
        ax.set_aspect("equal")
        ax.set_title(f"episode {int(episode)}", fontsize=9)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(episodes) :]:
        ax.axis("off")
    if len(episodes):
        axes.flat[0].legend(fontsize=7, loc="lower left")
    fig.suptitle(
        "exploration from above (m): robot path, object paths (truth), "
        "object positions as perceived (dots)",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(handle, format="png", dpi=90)
    plt.close(fig)
