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
def default_run():
    """The default experiment's exploration (8 x 5 simulated minutes, seed 0), grounded.

    Explored and grounded once per test session (about 45 s); tests must not
    change its arrays.
    """
    from playpen.explore import run_exploration
    from playpen.perceive import ground_exploration, grounding_arrays

    config = Config()
    trace = run_exploration(config, workers=2)
    result = ground_exploration(config, trace, workers=2)
    trace.update(grounding_arrays(result))
    return config, trace, result


@pytest.fixture(scope="session")
def default_evaluated(default_run, tmp_path_factory):
    """The default run's folder, learned and evaluated as `playpen evaluate` does it
    (sequential episodes, one refinement round): (run, config, laws as evaluated, results).

    Made once per session (about two minutes on two cores); tests that write into
    it must only add files of their own.
    """
    from playpen.evaluate import evaluate_run, final_laws
    from playpen.learn import learn_run
    from playpen.rundir import RunDir

    config, trace, grounded = default_run
    run = RunDir(tmp_path_factory.mktemp("default") / "run")
    run.prepare()
    run.write_config(config)
    run.write_trace(trace)
    run.write_perception(grounded.grid, grounded.models)
    laws = learn_run(run).laws
    results = evaluate_run(run, workers=2)
    return run, config, final_laws(laws, {r.law: r for r in results}), results
