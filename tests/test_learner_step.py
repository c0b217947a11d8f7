"""The learner's step: chosen from a trace whose right step is known by construction,
fixed by one config key, recorded in the run and used by evaluation and pushes."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.stats import norm

from learner.mine import change_thresholds
from learner.specs import LearnSpec, StepNotFixed
from learner.step import CLEAR, DRIVEN, StepChoice, choose_step
from learner.trace import FeatureTrace
from playpen.averaging import Averaging
from playpen.config import Config, apply_overrides
from playpen.errors import BadInput, ConfigError, DamagedRunFile
from playpen.records import learned_config, read_step, write_step
from playpen.rundir import RunDir

RATE_HZ = 10.0
HOLD = 20  # frames a babbled command is held: the median run of one command
JITTER = 0.01  # the standard deviation of the (normal) measurement noise

FRAME_BY_FRAME = Averaging("fixed", 1, None, "learn.average_frames = 1")


def _trace(rate: float, seed: int = 0, holds: int = 1500, jitter: float = JITTER) -> FeatureTrace:
    """``x`` moves ``rate`` a frame while driving, ``h`` 0.05 a frame either way while
    turning; ``jitter`` only jitters; ``walk`` is a random walk. Every feature carries
    normal noise of standard deviation ``jitter`` per frame, so the change over k
    frames of a feature at rest is N(0, 2 jitter^2), and of a moving one
    N(k rate, 2 jitter^2)."""
    rng = np.random.default_rng(seed)
    commands = np.array([(1.0, 0.0), (0.0, 1.0), (0.0, -1.0)])[rng.integers(0, 3, holds)]
    drive, turn = np.repeat(commands, HOLD, axis=0).T
    n = len(drive)

    def noise() -> np.ndarray:
        return rng.normal(0, jitter, n)

    return FeatureTrace(
        features={
            "x": np.cumsum(rate * drive) + noise(),
            "h": np.cumsum(0.05 * turn) + noise(),
            "jitter": noise(),
            "walk": np.cumsum(rng.normal(0, JITTER, n)) + noise(),
        },
        motors={"drive": drive, "turn": turn},
        rate_hz=RATE_HZ,
        session=np.arange(n) // 6000,
    )


def _share(rate: float, frames: int, eps: float, jitter: float = JITTER) -> float:
    """The share of ``x``'s changes over ``frames`` above ``eps`` that driving makes
    beyond what its jitter would, from the construction: a third of the examples
    drive (N(frames rate, s^2)), two thirds turn (N(0, s^2)), s = sqrt 2 jitter, and
    the jitter alone puts N(0, s^2) above ``eps`` at the turning examples' rate."""
    s = math.sqrt(2) * jitter
    driven = norm.sf((eps - frames * rate) / s) + norm.cdf((-eps - frames * rate) / s)
    rest = 2 * norm.sf(eps / s)
    return (driven - rest) / (driven + 2 * rest)


@pytest.mark.parametrize("rate", [0.01, 0.005])
def test_the_step_is_where_the_labelled_changes_are_the_motors_doing(rate):
    choice = choose_step(_trace(rate), LearnSpec(step="data"))
    assert choice.rule == "data"
    assert choice.seconds == choice.frames / RATE_HZ
    assert choice.candidates[-1].frames >= HOLD  # candidates reach past a held command
    shares = {}
    for candidate in choice.candidates[: choice.frames + 2]:
        x = next(r for r in candidate.readings if r.feature == "x")
        shares[candidate.frames] = _share(rate, candidate.frames, x.threshold)
        assert x.share == pytest.approx(shares[candidate.frames], abs=0.05)
    # the shortest step at which, by construction, CLEAR of the labels are the drive's
    first = min(k for k, share in shares.items() if share >= CLEAR)
    assert abs(choice.frames - first) <= 1
    at = next(c for c in choice.candidates if c.frames == choice.frames)
    assert at.clear_features() >= {"x", "h"}


def test_a_slower_or_noisier_body_gets_a_longer_step():
    fast, slow = (choose_step(_trace(rate), LearnSpec(step="data")) for rate in (0.01, 0.005))
    noisy = choose_step(_trace(0.01, jitter=2 * JITTER), LearnSpec(step="data"))
    assert slow.frames > fast.frames
    assert slow.frames == pytest.approx(2 * fast.frames, abs=2)
    assert noisy.frames == slow.frames  # only rate / jitter matters: the same changes, scaled


def test_only_features_the_motors_move_at_a_steady_rate_count():
    choice = choose_step(_trace(0.01), LearnSpec(step="data"))
    growth = {g.feature: g for g in choice.growth}
    assert growth["x"].exponent == pytest.approx(1.0, abs=0.15)
    assert dict(growth["x"].command)["drive"] == 1.0  # the command that moves it
    assert [dict(c) for c in growth["x"].driving] == [{"drive": 1.0, "turn": 0.0}]
    assert sorted(dict(c)["turn"] for c in growth["h"].driving) == [-1.0, 1.0]
    assert growth["x"].jitter == pytest.approx(JITTER * math.sqrt(2) * 0.674, rel=0.1)
    assert growth["jitter"].exponent == pytest.approx(0.0, abs=0.1)
    assert growth["walk"].exponent == pytest.approx(0.5, abs=0.15)
    assert set(choice.driven) == set(choice.counted) == {"x", "h"}
    assert growth["walk"].exponent < DRIVEN


def test_with_no_driven_change_clear_of_its_noise_the_fixed_step_is_kept_and_said():
    rng = np.random.default_rng(3)
    n = 4000
    drive = np.repeat(rng.integers(0, 2, n // HOLD), HOLD).astype(float)
    trace = FeatureTrace(
        features={"x": np.cumsum(0.01 * drive + rng.normal(0, 0.05, n))},  # noise swamps it
        motors={"drive": drive},
        rate_hz=RATE_HZ,
    )
    choice = choose_step(trace, LearnSpec(step_seconds=0.4))
    assert choice.seconds == pytest.approx(0.4)
    assert "learn.step_seconds" in choice.reason


def test_the_step_from_the_data_is_one_config_key_away():
    config = apply_overrides(Config(), ["learn.step=fixed", "learn.step_seconds=0.5"])
    trace = _trace(0.01)
    choice = choose_step(trace, config.learn)
    assert (choice.rule, choice.frames, choice.seconds) == ("fixed", 5, 0.5)
    assert config.learn.frames(RATE_HZ) == (5, 1)
    data = choose_step(trace, LearnSpec(step="data"))
    assert data.rule == "data"
    assert data.frames != 5  # the data chose its own
    # mining over the fixed step reads the thresholds of 5-frame changes
    fixed = change_thresholds(trace, config.learn)
    assert fixed["x"].value == change_thresholds(trace, LearnSpec().at(0.5))["x"].value


def test_a_step_still_to_be_chosen_has_no_frames_and_a_bad_rule_is_one_line():
    with pytest.raises(StepNotFixed, match="chosen from the data"):
        LearnSpec(step="data").frames(RATE_HZ)
    with pytest.raises(ConfigError) as info:
        apply_overrides(Config(), ["learn.step=dat"])
    assert str(info.value) == "config key 'learn.step': expected one of data, fixed, got 'dat'"


def test_the_choice_loads_back_from_its_record(tmp_path):
    run = RunDir(tmp_path)
    run.write_config(Config())
    choice = choose_step(_trace(0.01), LearnSpec(step="data"))
    write_step(run, choice, FRAME_BY_FRAME)
    assert read_step(run) == choice
    assert StepChoice.from_json(json.loads(json.dumps(choice.as_json()))) == choice
    # a record written before the shares were measured still loads, with none
    old = choice.as_json()
    for g in old["growth"]:
        del g["driving"], g["jitter"]
    for c in old["candidates"]:
        for r in c["readings"]:
            del r["share"], r["labelled"], r["clear"]
    loaded = StepChoice.from_json(old)
    assert (loaded.seconds, loaded.driven, loaded.counted) == (choice.seconds, choice.driven, ())
    assert loaded.first_clear("x") is None
    assert loaded.first_natural("x") == choice.first_natural("x")
    run.write_text(RunDir.STEP, json.dumps({"schema": 1, "rule": "data"}))
    with pytest.raises(DamagedRunFile, match="step is malformed: seconds: missing"):
        read_step(run)
    # a bad field deep inside is named by its place, in the config's words
    bad = {"schema": 1, **choice.as_json()}
    bad["candidates"][1]["readings"][0]["threshold"] = "wide"
    run.write_text(RunDir.STEP, json.dumps(bad))
    with pytest.raises(
        DamagedRunFile, match=r"candidates\[1\]\.readings\[0\]\.threshold: expected a finite number"
    ):
        read_step(run)
    bad = {"schema": 1, **choice.as_json(), "frames": 0}
    run.write_text(RunDir.STEP, json.dumps(bad))
    with pytest.raises(DamagedRunFile, match="frames: expected a whole number >= 1, got 0"):
        read_step(run)
    run.file(RunDir.STEP).unlink()
    with pytest.raises(BadInput, match="playpen learn"):
        read_step(run)


def _recorded(tmp_path, seconds: float) -> RunDir:
    """A run folder of the default config with ``learn.step = "data"`` (step_seconds
    0.7) whose learn stage recorded a step of ``seconds``."""
    run = RunDir(tmp_path)
    run.write_config(apply_overrides(Config(), ["learn.step=data"]))
    frames = round(seconds * RATE_HZ)
    write_step(run, StepChoice("data", frames / RATE_HZ, frames, "by hand", (), ()), FRAME_BY_FRAME)
    return run


def test_evaluation_runs_each_law_over_the_recorded_step(tmp_path, monkeypatch):
    import playpen.stages.evaluate as evaluate
    from playpen.records import write_laws
    from tests.support import UP

    run = _recorded(tmp_path, 0.3)
    write_laws(run, [UP])
    seen = []

    def episode(config, laws, index, grid, models, available=None, attempt=0):
        seen.append(config.learn.frames(config.rate_hz))
        raise StopIteration  # enough: the episode was set up

    monkeypatch.setattr(evaluate, "law_episode", episode)
    monkeypatch.setattr(RunDir, "read_perception", lambda self: (None, []))
    with pytest.raises(StopIteration):
        evaluate._evaluate_one((str(run.path), 0, (), {}))
    assert seen == [(3, 1)]  # 0.3 s as recorded, not the config's 0.7 s
    assert learned_config(run).learn.step_seconds == pytest.approx(0.3)
    assert learned_config(run).explore == run.read_config().explore  # only the step is set


def test_a_push_decides_every_recorded_step(tmp_path, monkeypatch):
    import playpen.stages.push as push
    from agent.push import Goal

    run = _recorded(tmp_path, 1.2)
    seen = []

    def episode(spec, plan, perception, laws, domain, motors, decide_every, *args, **kwargs):
        seen.append(decide_every)
        raise StopIteration

    monkeypatch.setattr(push, "accepted_laws", lambda run: [])
    monkeypatch.setattr(push, "run_pose_domain", lambda run, config, laws: None)
    monkeypatch.setattr(push, "push_episode", episode)
    monkeypatch.setattr(RunDir, "read_perception", lambda self: (None, []))
    fixed = apply_overrides(Config(), ["learn.step=fixed", "learn.step_seconds=0.5"])
    with pytest.raises(StopIteration):
        push.push_in_run(run, fixed, "bin", Goal(0.0, 0.0), 1)
    assert seen == [12]  # the run's 1.2 s, whatever the config passed in says
