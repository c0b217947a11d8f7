"""Mining laws from a synthetic trace with one planted law, and the law's JSON form."""

from __future__ import annotations

import numpy as np

from learner.laws import ControlLaw
from learner.mine import mine_laws
from learner.specs import LearnSpec
from learner.trace import FeatureTrace


def _trace(seed: int = 0, holds: int = 600, hold: int = 10) -> FeatureTrace:
    """x rises by 0.02 a frame while turn > 0 and c <= 0.5; otherwise it jitters."""
    rng = np.random.default_rng(seed)
    turn = np.repeat(rng.choice([-0.3, 0.0, 0.3], holds), hold)
    c = np.repeat(rng.uniform(0, 1, holds), hold)
    n = len(turn)
    step = np.where((turn > 0) & (c <= 0.5), 0.02, 0.0) + rng.normal(0, 0.002, n)
    x = np.cumsum(step)
    noise = np.cumsum(rng.normal(0, 0.01, n))  # a random walk: its changes follow nothing
    return FeatureTrace(
        features={"x": x, "c": c, "noise": noise},
        motors={"drive": np.zeros(n), "turn": turn},
        rate_hz=10.0,
        session=np.repeat(np.arange(holds // 100), 100 * hold),
    )


def test_the_planted_law_is_mined_from_the_data():
    laws = {law.id: law for law in mine_laws(_trace(), LearnSpec(step_seconds=0.5))}
    law = laws["x:up"]
    context = {(a.variable, a.op): a.threshold for a in law.context}
    result = {(a.variable, a.op): a.threshold for a in law.result}
    assert abs(context[("c", "<=")] - 0.5) < 0.05
    assert 0.0 < result[("turn", ">=")] < 0.3
    assert dict(law.command)["turn"] == 0.3
    assert law.train.f_measure > 0.9
    assert "x:down" not in laws  # x never falls: nothing to label
    assert not any(law.property == "noise" for law in laws.values())


def test_laws_load_back_from_json_into_equal_objects():
    for law in mine_laws(_trace(), LearnSpec(step_seconds=0.5)):
        assert ControlLaw.from_json(law.as_json()) == law
