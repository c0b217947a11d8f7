"""The learner's input: named feature arrays, named motor arrays, frames to skip.

A :class:`FeatureTrace` knows nothing of where its arrays came from. Features
are scalar or vector (frames x dim, NaN for a failure, in every component);
motors are scalar per frame; ``skip`` marks frames no change may be measured
into (a hand move, say); ``session`` separates recordings (episodes), and no
change is measured across two. ``angular`` names scalar features that are
angles, whose changes are wrapped to [-pi, pi).

>>> import numpy as np
>>> trace = FeatureTrace(
...     features={"x": np.arange(4.0)}, motors={"drive": np.ones(4)}, rate_hz=10.0
... )
>>> trace.frames, trace.dims
(4, {'x': 1})
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from learner.errors import BadTrace

__all__ = ["FeatureTrace"]


def _as_frames(name: str, values: np.ndarray) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.ndim == 1:
        array = array[:, None]
    if array.ndim != 2 or array.shape[1] == 0:
        raise BadTrace(
            f"feature {name!r}: expected frames or frames x dim, got shape {array.shape}"
        )
    return array


@dataclass(frozen=True, eq=False)
class FeatureTrace:
    """Features and motors per frame, at ``rate_hz`` frames per second."""

    features: Mapping[str, np.ndarray]
    motors: Mapping[str, np.ndarray]
    rate_hz: float
    skip: np.ndarray | None = None
    session: np.ndarray | None = None
    angular: frozenset[str] = field(default_factory=frozenset)

    def __post_init__(self) -> None:
        if not self.features:
            raise BadTrace("features: expected at least one feature, got none")
        if not self.motors:
            raise BadTrace("motors: expected at least one motor, got none")
        if not (np.isfinite(self.rate_hz) and self.rate_hz > 0):
            raise BadTrace(f"rate_hz: expected a positive number, got {self.rate_hz}")
        features = {name: _as_frames(name, v) for name, v in self.features.items()}
        motors = {name: np.asarray(v, dtype=float).reshape(-1) for name, v in self.motors.items()}
        lengths = {f"feature {n!r}": len(v) for n, v in features.items()}
        lengths.update({f"motor {n!r}": len(v) for n, v in motors.items()})
        n = next(iter(lengths.values()))
        if n == 0:
            raise BadTrace("trace: expected at least one frame, got none")
        for what, length in lengths.items():
            if length != n:
                raise BadTrace(f"{what}: expected {n} frames like the first array, got {length}")
        for name, values in features.items():
            if np.isnan(values).all():
                raise BadTrace(f"feature {name!r}: expected some values, got NaN in every frame")
        for name, values in motors.items():
            if not np.isfinite(values).all():
                raise BadTrace(f"motor {name!r}: expected finite commands in every frame")
        skip = np.zeros(n, dtype=bool) if self.skip is None else np.asarray(self.skip, dtype=bool)
        session = np.zeros(n, dtype=np.int64) if self.session is None else np.asarray(self.session)
        if skip.shape != (n,):
            raise BadTrace(f"skip: expected {n} flags, got shape {skip.shape}")
        if session.shape != (n,):
            raise BadTrace(f"session: expected {n} values, got shape {session.shape}")
        for name in self.angular:
            if name not in features or features[name].shape[1] != 1:
                raise BadTrace(f"angular: {name!r} is not a scalar feature of the trace")
        object.__setattr__(self, "features", features)
        object.__setattr__(self, "motors", motors)
        object.__setattr__(self, "skip", skip)
        object.__setattr__(self, "session", session)
        object.__setattr__(self, "angular", frozenset(self.angular))

    @property
    def frames(self) -> int:
        """Number of frames."""
        return len(self.skip)  # type: ignore[arg-type]

    @property
    def dims(self) -> dict[str, int]:
        """Each feature's dimension."""
        return {name: values.shape[1] for name, values in self.features.items()}
