"""What grounding learned from a trace, as plain arrays: the grid and the shape library.

A robot that acts after exploring grounds its scans online against the
background grid and the shape models it learned while exploring.
:func:`perception_arrays` flattens them into named arrays (for an ``.npz``
file, no pickles); :func:`perception_from_arrays` rebuilds them, equal in
every array, so an online :class:`~grounding.grounder.Grounder` sees what the
batch one saw.

>>> import numpy as np
>>> from grounding.occupancy import OccupancyGrid
>>> grid = OccupancyGrid((0.0, 0.0), 0.05, np.zeros((2, 3)), np.ones((2, 3)), 2, 1.0)
>>> again, models = perception_from_arrays(perception_arrays(grid, []))
>>> again.free.shape, models
((2, 3), [])
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from grounding.occupancy import OccupancyGrid
from grounding.shapes import ShapeModel

__all__ = ["perception_arrays", "perception_from_arrays"]

_MODEL_KEYS = ("keys", "sums", "counts", "support", "scalars")


def perception_arrays(grid: OccupancyGrid, models: Sequence[ShapeModel]) -> dict[str, np.ndarray]:
    """The grid and models as named arrays; models' arrays are concatenated with offsets."""
    arrays = {
        "grid_origin": np.asarray(grid.origin, dtype=float),
        "grid_cell": np.array(grid.cell),
        "grid_free": np.asarray(grid.free),
        "grid_hits": np.asarray(grid.hits),
        "grid_min_free": np.array(grid.min_free),
        "grid_vacancy_ratio": np.array(grid.vacancy_ratio),
        "grid_range_noise": np.array(grid.range_noise),
        "grid_noise_z": np.array(grid.noise_z),
        **({} if grid.hit_sums is None else {"grid_hit_sums": np.asarray(grid.hit_sums)}),
        "model_count": np.array(len(models)),
    }
    states = [model.state() for model in models]
    for key in _MODEL_KEYS:
        parts = [state[key] for state in states]
        lengths = [len(part) for part in parts]
        arrays[f"model_{key}_offsets"] = np.concatenate(([0], np.cumsum(lengths))).astype(np.int64)
        width = (0, 2) if key == "sums" else (0,)
        empty = np.empty(width) if key != "keys" else np.empty(0, dtype=np.int64)
        arrays[f"model_{key}"] = np.concatenate(parts) if parts else empty
    return arrays


def perception_from_arrays(
    arrays: Mapping[str, np.ndarray],
) -> tuple[OccupancyGrid, list[ShapeModel]]:
    """The grid and models of :func:`perception_arrays` (KeyError if an array is missing).

    Arrays written before the grid kept the range noise lack it: such a grid
    has noise 0, the configured thresholds, as it was grounded with.
    """
    origin = arrays["grid_origin"]
    noise = {}
    if "grid_range_noise" in arrays:
        noise = {
            "range_noise": float(arrays["grid_range_noise"]),
            "noise_z": float(arrays["grid_noise_z"]),
        }
    grid = OccupancyGrid(
        origin=(float(origin[0]), float(origin[1])),
        cell=float(arrays["grid_cell"]),
        free=np.asarray(arrays["grid_free"]),
        hits=np.asarray(arrays["grid_hits"]),
        min_free=int(arrays["grid_min_free"]),
        vacancy_ratio=float(arrays["grid_vacancy_ratio"]),
        hit_sums=np.asarray(arrays["grid_hit_sums"]) if "grid_hit_sums" in arrays else None,
        **noise,
    )
    models = []
    for i in range(int(arrays["model_count"])):
        state = {}
        for key in _MODEL_KEYS:
            offsets = arrays[f"model_{key}_offsets"]
            state[key] = arrays[f"model_{key}"][offsets[i] : offsets[i + 1]]
        models.append(ShapeModel.from_state(state))
    return grid, models
