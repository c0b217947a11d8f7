"""Shared fixtures: small worlds and short configs, so the suite stays fast.

A test that uses the default run (``default_run``, or ``default_evaluated``
built on it: a full default exploration, about two minutes) is marked
``slow`` here, so ``pytest -m "not slow"`` (``make test-fast``) leaves it out.
"""

from __future__ import annotations

import numpy as np
import pytest

from playpen.config import Config, apply_overrides
from sim.specs import LaserSpec, ObjectsSpec, RobotSpec, WorldSpec
from sim.world import World

SLOW_FIXTURES = frozenset({"default_run", "default_evaluated"})


def pytest_collection_modifyitems(items):
    """Mark every test that needs the full default run as ``slow``."""
    for item in items:
        if SLOW_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.slow)


@pytest.fixture
def world():
    """A default world with its laser noise seeded; closed after the test."""
    with World(WorldSpec(), RobotSpec(), LaserSpec(), ObjectsSpec(), np.random.default_rng(0)) as w:
        yield w


@pytest.fixture
def short_config() -> Config:
    """Two exploration episodes of 12 simulated seconds each."""
    return apply_overrides(Config(), ["explore.episodes=2", "explore.minutes=0.2"])


@pytest.fixture(scope="session")
def default_run(tmp_path_factory):
    """The default experiment's exploration (8 x 5 simulated minutes, seed 0), grounded,
    made by the pipeline's explore stage: (config, trace arrays, run folder).

    Explored and grounded once per test session (about 35 s on two cores); tests
    must not change its arrays, and tests that write into its folder must only
    add files of their own.
    """
    from playpen.pipeline import run_pipeline
    from playpen.rundir import RunDir

    config = Config()
    out = tmp_path_factory.mktemp("default") / "run"
    run_pipeline(out, config, workers=2, stages=("explore",))
    run = RunDir(out)
    return config, run.read_trace(), run


@pytest.fixture(scope="session")
def default_evaluated(default_run):
    """The default run's folder, learned and evaluated by the pipeline as `playpen run`
    does it (sequential episodes, one refinement round): (run, config, laws as
    evaluated, results in the order of the candidates).

    Made once per session (about 20 s more on two cores).
    """
    from playpen.pipeline import run_pipeline
    from playpen.records import read_evaluation, read_laws
    from playpen.run_laws import final_laws

    config, _, run = default_run
    run_pipeline(run.path, config, workers=2, stages=("learn", "evaluate"))
    evaluation = read_evaluation(run)
    results = list(evaluation.values())
    return run, config, final_laws(read_laws(run), evaluation), results
