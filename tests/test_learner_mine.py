"""Mining laws from a synthetic trace with one planted law, and the law's JSON form."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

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
    laws = {law.id: law for law in mine_laws(_trace(), LearnSpec(step="fixed", step_seconds=0.5))}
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
    for law in mine_laws(_trace(), LearnSpec(step="fixed", step_seconds=0.5)):
        assert ControlLaw.from_json(law.as_json()) == law


def _moving_trace(
    seed: int = 0, holds: int = 400, hold: int = 20, reverse: bool = False
) -> FeatureTrace:
    """p moves along h while driving (against it while reversing, with ``reverse``); q
    wanders; h turns with turn."""
    rng = np.random.default_rng(seed)
    motors = [(0.15, 0.0), (0.0, 0.3), (0.0, -0.3), *([(-0.15, 0.0)] if reverse else [])]
    commands = np.array(motors)[rng.integers(0, len(motors), holds)]
    drive, turn = np.repeat(commands, hold, axis=0).T
    n = len(drive)
    angle = np.cumsum(turn * 0.1 + rng.normal(0, 0.003, n))
    h = np.column_stack((np.cos(angle), np.sin(angle)))
    p = np.cumsum(h * (drive * 0.1)[:, None], axis=0) + rng.normal(0, 0.002, (n, 2))
    q = np.cumsum(rng.normal(0, 0.01, (n, 2)), axis=0)
    return FeatureTrace(
        features={"p": p, "h": h, "q": q},
        motors={"drive": drive, "turn": turn},
        rate_hz=10.0,
        session=np.arange(n) // 2000,
    )


def test_a_planted_direction_law_is_mined_and_unrelated_pairs_are_not():
    laws = {law.id: law for law in mine_laws(_moving_trace(), LearnSpec(step="fixed"))}
    law = laws["p:direction[h]"]
    assert [(a.variable, a.op) for a in law.result] == [("drive", ">=")]
    assert 0 < law.result[0].threshold < 0.15
    assert law.epsilon_prime is not None
    assert law.epsilon_prime <= 0.1
    assert law.train.f_measure > 0.95
    # q follows nothing, and nothing follows q
    assert not [i for i in laws if i.startswith("q:") or i.endswith("[q]")]
    # p never moves against h here: no such mode in the data, no such label
    assert not [i for i in laws if "against[" in i]


def test_a_reverse_drive_gives_a_law_against_the_heading():
    mined = mine_laws(_moving_trace(reverse=True), LearnSpec(step="fixed"))
    # the against laws come after every one of the paper's candidates, which keep their places
    modes = ["against" if "against[" in law.id else "paper" for law in mined]
    assert modes == sorted(modes, key=lambda mode: mode == "against")
    laws = {law.id: law for law in mined}
    back = laws["p:against[h]"]
    assert [(a.variable, a.op) for a in back.result] == [("drive", "<=")]
    assert -0.15 < back.result[0].threshold < 0
    assert dict(back.command)["drive"] == -0.15
    assert back.epsilon_prime is not None
    assert back.epsilon_prime <= 0.1
    assert back.train.f_measure > 0.95
    forward = laws["p:direction[h]"]  # the drive forward is still its own law
    assert dict(forward.command)["drive"] == 0.15
    assert back.reference == forward.reference == "h"
    assert (back.mode, forward.mode) == ("against", "direction")


def test_pure_noise_yields_no_law():
    rng = np.random.default_rng(4)
    n = 8000
    trace = FeatureTrace(
        features={
            "a": np.cumsum(rng.normal(0, 0.01, n)),
            "b": np.cumsum(rng.normal(0, 0.01, (n, 2)), axis=0),
            "c": np.cumsum(rng.normal(0, 0.01, (n, 2)), axis=0),
        },
        motors={"drive": np.repeat(rng.choice([0.0, 0.15], n // 20), 20)},
        rate_hz=10.0,
    )
    assert mine_laws(trace) == []


def test_the_laws_do_not_depend_on_the_order_of_the_sessions():
    trace = _trace()
    order = np.argsort(-trace.session, kind="stable")  # last session first
    shuffled = FeatureTrace(
        features={k: v[order] for k, v in trace.features.items()},
        motors={k: v[order] for k, v in trace.motors.items()},
        rate_hz=trace.rate_hz,
        session=trace.session[order],
    )
    assert mine_laws(shuffled) == mine_laws(trace)


@settings(max_examples=8, deadline=None)
@given(st.floats(min_value=1e-2, max_value=1e2))
def test_scaling_a_feature_scales_its_thresholds_and_nothing_else(scale):
    base = _trace()
    scaled = FeatureTrace(
        features={**base.features, "c": base.features["c"] * scale},
        motors=base.motors,
        rate_hz=base.rate_hz,
        session=base.session,
    )
    before, after = mine_laws(base), mine_laws(scaled)
    assert [law.id for law in before] == [law.id for law in after]
    for old, new in zip(before, after, strict=True):
        assert new.train == old.train
        assert new.command == old.command
        assert new.result == old.result
        for a, b in zip(old.context, new.context, strict=True):
            assert (a.variable, a.op) == (b.variable, b.op)
            factor = scale if a.variable == "c" else 1.0
            assert b.threshold == pytest.approx(a.threshold * factor, rel=1e-9)
