"""Grounding a recorded exploration: the trace's scans and poses become features.

The application's wiring of ``grounding``: it hands the trace's plain arrays
to :func:`grounding.grounder.ground_trace` (which knows nothing of the
simulator) and returns the arrays the trace gains, each feature under its own
name (frames x dim), plus ``object_track`` and ``object_class``. The robot-pose
noise draws from the run's grounding stream,
``SeedSequence(seed, spawn_key=(1,))``.
"""

from __future__ import annotations

import numpy as np

from grounding.features import FEATURES
from grounding.grounder import TraceGrounding, ground_trace
from playpen.config import Config
from playpen.explore import GROUNDING_STREAM

__all__ = ["ground_exploration", "grounding_arrays"]


def ground_exploration(config: Config, trace: dict[str, np.ndarray]) -> TraceGrounding:
    """Ground every frame of an exploration trace."""
    rng = np.random.default_rng(np.random.SeedSequence(config.seed, spawn_key=(GROUNDING_STREAM,)))
    return ground_trace(
        trace["ranges"],
        trace["angles"],
        trace["robot_pose"],
        trace["t"],
        config.laser.max_range,
        config.grounding,
        rng,
        session=trace["episode"],
    )


def grounding_arrays(grounded: TraceGrounding) -> dict[str, np.ndarray]:
    """The arrays a grounded trace adds to ``trace.npz``."""
    arrays = {name: grounded.features[name] for name in FEATURES}
    arrays["object_track"] = grounded.object_track
    arrays["object_class"] = grounded.object_class
    return arrays
