"""What an exploration records per frame, declared once, and the record that keeps it.

:data:`EXPLORATION_COLUMNS` names each array, its dtype and its dimensions
after the frames; :class:`ExplorationRecord` (the recorder of
:func:`agent.loop.run` in :func:`agent.explore.explore_episode`) allocates
its arrays from it, and the run folder's reader checks a trace against it
(:meth:`playpen.rundir.RunDir.read_trace`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from agent.body import Sensed
    from sim.types import Command

__all__ = ["EXPLORATION_COLUMNS", "ExplorationRecord", "column_shape"]


EXPLORATION_COLUMNS: dict[str, tuple[type, tuple[str, ...]]] = {
    "ranges": (np.float32, ("rays",)),
    "robot_pose": (np.float64, ("3",)),
    "odometry_pose": (np.float64, ("3",)),
    "truth_robot_pose": (np.float64, ("3",)),
    "motor": (np.float64, ("2",)),
    "hand_moved": (np.bool_, ()),
    "object_id": (np.int8, ()),
    "truth_object_pose": (np.float64, ("3",)),
    "fault_struck": (np.int8, ()),
}
"""What an exploration episode records per frame, declared once: each array's dtype and
its dimensions after the frames (``rays``: the laser's)."""


class ExplorationRecord:
    """An exploration episode's frames, in the arrays :data:`EXPLORATION_COLUMNS` declares."""

    def __init__(self, frames: int, rays: int) -> None:
        self.arrays = {
            name: np.zeros((frames, *column_shape(dims, rays)), dtype=dtype)
            for name, (dtype, dims) in EXPLORATION_COLUMNS.items()
        }
        self.arrays["truth_object_pose"][:] = np.nan  # NaN while no object is down

    def record(self, frame: int, sensed: Sensed, command: Command, struck: int) -> None:
        """Keep frame ``frame`` (:class:`agent.loop.Recorder`)."""
        percept, true, arrays = sensed.percept, sensed.truth, self.arrays
        arrays["robot_pose"][frame] = percept.pose
        arrays["odometry_pose"][frame] = percept.odometry
        arrays["truth_robot_pose"][frame] = true.robot
        arrays["ranges"][frame] = percept.ranges
        arrays["hand_moved"][frame] = true.hand_moved
        arrays["object_id"][frame] = true.object_id
        if true.object_pose is not None:
            arrays["truth_object_pose"][frame] = true.object_pose
        arrays["motor"][frame] = command
        arrays["fault_struck"][frame] = struck


def column_shape(dims: tuple[str, ...], rays: int) -> tuple[int, ...]:
    """A column's dimensions after the frames, ``rays`` standing for the laser's."""
    return tuple(rays if d == "rays" else int(d) for d in dims)
