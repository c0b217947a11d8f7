"""Averaging the object's readings for the learner: the noise is measured from the
data, the number of frames follows it, a steady push survives the mean, and every
later stage reads the run's positions as the laws were learned."""

from __future__ import annotations

import json

import numpy as np
import pytest

from grounding.smoothing import reading_noise, stretch_means
from learner.deltas import examples
from learner.mine import change_thresholds
from playpen.averaging import NOT_AVERAGED, Averaging, choose_averaging, stretches
from playpen.config import Config, apply_overrides, replace
from playpen.errors import ConfigError
from playpen.records import learned_config, read_averaging, read_step, write_step
from playpen.report.step import step_section
from playpen.stages.learn import disturbed, learner_trace


def _tracks(rng: np.random.Generator, sd: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Three tracks of a thing that mostly stands and now and then moves at a steady
    1.5 cm a frame, read with white noise of ``sd`` (each axis): (readings, truth,
    stretch labels)."""
    truth, labels = [], []
    for label in range(3):
        at = rng.uniform(-1, 1, 2)
        for _ in range(20):
            stand = int(rng.integers(40, 120))
            truth += [at] * stand
            heading = rng.uniform(-np.pi, np.pi)
            push = int(rng.integers(5, 15))
            step = 0.015 * np.array([np.cos(heading), np.sin(heading)])
            truth += [at + step * (k + 1) for k in range(push)]
            at = at + step * push
            labels += [label] * (stand + push)
    truth = np.asarray(truth)
    return truth + rng.normal(0.0, sd, truth.shape), truth, np.asarray(labels)


@pytest.mark.parametrize("sd", [0.002, 0.006])
def test_the_reading_noise_is_measured_from_the_changes_alone(sd) -> None:
    """The white noise's sd comes back within 15 % from readings of a thing that stands
    and moves (in a tenth of its frames), with nothing told of which frames moved; the
    moves read as noise to the robust spread, so it errs high, never low."""
    readings, _, labels = _tracks(np.random.default_rng(1), sd)
    assert sd <= reading_noise(readings, labels) <= 1.15 * sd


def test_too_few_readings_measure_nothing() -> None:
    readings, _, labels = _tracks(np.random.default_rng(2), 0.005)
    labels = np.where(np.arange(len(labels)) < 20, 0, -1)
    assert reading_noise(readings, labels) is None


def test_a_centred_mean_keeps_a_steady_motion_and_divides_the_noise() -> None:
    """A steady ramp is kept exactly; white noise's variance is divided by about the
    frames averaged; readings of two stretches are never mixed; a missing reading
    shrinks its neighbours' windows and stays missing."""
    ramp = np.column_stack((np.arange(50.0), 2.0 * np.arange(50.0)))
    labels = np.zeros(50, dtype=int)
    np.testing.assert_allclose(stretch_means(ramp, labels, 5), ramp)

    rng = np.random.default_rng(3)
    noise = rng.normal(0.0, 1.0, (20000, 1))
    flat = stretch_means(noise, np.zeros(20000, dtype=int), 5)
    assert np.var(flat[2:-2]) == pytest.approx(1 / 5, rel=0.05)

    steps = np.concatenate((np.zeros(10), np.ones(10)))[:, None]
    split = stretch_means(steps, np.repeat([0, 1], 10), 5)
    np.testing.assert_array_equal(split, steps)

    gap = np.arange(20.0)[:, None] ** 2
    gap[10] = np.nan
    means = stretch_means(gap, np.zeros(20, dtype=int), 5)
    assert np.isnan(means[10, 0])
    assert means[9, 0] == gap[9, 0]
    assert means[11, 0] == gap[11, 0]
    assert means[8, 0] == pytest.approx(np.mean(gap[7:10, 0]))  # shrunk to three frames
    assert means[5, 0] == pytest.approx(np.mean(gap[3:8, 0]))


def test_stretches_break_at_tracks_episodes_and_the_hand() -> None:
    trace = {
        "object_track": np.array([0, 0, 0, -1, 1, 1, 1, 1, 1, 1]),
        "episode": np.array([0, 0, 0, 0, 0, 0, 0, 1, 1, 1]),
    }
    skip = np.zeros(10, dtype=bool)
    skip[8] = True
    labels = stretches(trace, skip)
    assert labels[3] == -1
    assert labels[8] == -1
    assert len({labels[0], labels[1], labels[2]}) == 1
    assert len({labels[4], labels[5], labels[6]}) == 1
    assert len({labels[0], labels[4], labels[7], labels[9]}) == 4


def _noisier(trace, sd: float) -> dict[str, np.ndarray]:
    """``trace`` with white noise of ``sd`` more on the object's position."""
    out = dict(trace)
    position = np.asarray(trace["object-position"], dtype=float)
    out["object-position"] = position + np.random.default_rng(4).normal(0.0, sd, position.shape)
    return out


def test_the_default_reads_frame_by_frame_and_a_noisier_object_is_averaged(default_run):
    """On the default exploration the object's noise is measured under
    ``learn.reading_noise`` and nothing is averaged; with 6 mm of white noise more,
    the noise measured is about the sum's and the frames are as many as bring it
    under the bar; ``"fixed"`` takes the config's frames."""
    config, trace, _ = default_run
    trace = dict(trace)
    skip = disturbed(config, trace)
    own = choose_averaging(config, trace, skip)
    assert own.frames == 1
    assert own.noise is not None
    assert own.noise < config.learn.reading_noise
    noisy = choose_averaging(config, _noisier(trace, 0.006), skip)
    assert noisy.noise == pytest.approx(np.hypot(own.noise, 0.006), rel=0.15)
    assert noisy.frames % 2 == 1
    assert noisy.noise / np.sqrt(noisy.frames) <= config.learn.reading_noise
    assert noisy.noise / np.sqrt(noisy.frames - 2) > config.learn.reading_noise
    fixed = apply_overrides(config, ['learn.average="fixed"', "learn.average_frames=3"])
    assert choose_averaging(fixed, trace, skip).frames == 3
    # never more than the learner's step: a step's two ends share no reading
    assert choose_averaging(config, _noisier(trace, 0.006), skip, step_frames=3).frames == 3
    assert choose_averaging(config, _noisier(trace, 0.006), skip, step_frames=2).frames == 1
    with pytest.raises(ConfigError, match=r"learn\.average_frames.*at most the learner's step"):
        choose_averaging(fixed, trace, skip, step_frames=2)


def test_a_mean_over_an_even_number_of_frames_is_refused_naming_the_key():
    """A centred mean has an odd number of frames; 4 would silently be 5."""
    with pytest.raises(ConfigError, match=r"learn\.average_frames.*odd.*got 4"):
        apply_overrides(Config(), ["learn.average_frames=4"])


def test_averaging_lets_more_pushes_through_a_noisy_objects_threshold(default_run):
    """With 6 mm of white noise more on the default exploration's object, the steps that
    truly moved the object 3 cm or more stand above the threshold of significant change
    more often when its readings are averaged as the data says: the threshold is read
    from the changes, so less noise lets it sit lower and fewer pushes fall under it."""
    config, trace, _ = default_run
    noisy = _noisier(dict(trace), 0.006)
    frames = choose_averaging(config, noisy, disturbed(config, noisy)).frames
    step, stride = config.learn.frames(config.rate_hz)
    truth = np.asarray(trace["truth_object_pose"])[:, :2]
    through = []
    for n in (1, frames):
        view = learner_trace(replace(config, learn=config.learn.averaged_over(n)), noisy)
        ex = examples(view, step, stride)
        change = np.linalg.norm(ex.deltas["object-position"], axis=1)
        moved = np.linalg.norm(truth[ex.start + step] - truth[ex.start], axis=1)
        read = np.isfinite(change)
        eps = change_thresholds(view, config.learn)["object-position"].value
        pushed = read & (moved > 0.03)
        through.append(float(np.mean(change[pushed] > eps)))
    assert through[1] > through[0] + 0.03


def test_the_averaging_is_recorded_and_every_later_stage_reads_it(tmp_path, default_run):
    """``step.json`` keeps the averaging; ``learned_config`` fixes it; a file written
    before averaging reads as none; the report says how the position was read."""
    from playpen.rundir import RunDir

    config, _, source = default_run
    run = RunDir(tmp_path / "run")
    run.path.mkdir()
    run.write_text(RunDir.CONFIG, source.file(RunDir.CONFIG).read_text())
    choice = Averaging("data", 5, 0.0057, "the object's position reads with 0.57 cm of noise")
    step = _some_step(source)
    write_step(run, step, choice)
    assert read_averaging(run) == choice
    assert read_step(run) == step
    learned = learned_config(run, config).learn
    assert (learned.average, learned.average_frames) == ("fixed", 5)
    assert "mean of the 5 frames" in step_section(step, choice)

    data = json.loads(run.file(RunDir.STEP).read_text())
    del data["average"]
    run.file(RunDir.STEP).write_text(json.dumps(data))
    assert read_averaging(run) == NOT_AVERAGED
    assert learned_config(run, config).learn.average_frames == 1


def _some_step(source):
    from learner.step import choose_step

    config = Config()
    trace = learner_trace(config, dict(source.read_trace()))
    return choose_step(trace, config.learn)
