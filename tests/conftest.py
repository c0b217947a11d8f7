"""Shared fixtures: small worlds and short configs, so the suite stays fast."""

from __future__ import annotations

import numpy as np
import pytest

from playpen.config import Config, apply_overrides
from sim.specs import LaserSpec, ObjectsSpec, RobotSpec, WorldSpec
from sim.world import World


@pytest.fixture
def world():
    """A default world with its laser noise seeded; closed after the test."""
    with World(WorldSpec(), RobotSpec(), LaserSpec(), ObjectsSpec(), np.random.default_rng(0)) as w:
        yield w


@pytest.fixture
def short_config() -> Config:
    """Two exploration episodes of 12 simulated seconds each."""
    return apply_overrides(Config(), ["explore.episodes=2", "explore.minutes=0.2"])
