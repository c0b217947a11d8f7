"""Parameters of law mining, as one frozen spec (the config's ``learn`` section).

``step`` says where the learner's own time step comes from (docs/decisions.md,
"The learner's step, chosen from the data"): ``"fixed"`` (the default) takes
``step_seconds`` as it stands; ``"data"`` chooses it from the trace
(:func:`learner.step.choose_step`: the shortest step at which, for every feature
the motors drive, most of the changes the learner labels are the driving
commands' doing, not the noise's) and falls back on ``step_seconds`` when the
trace offers none. Per-frame changes at
10 Hz drown in laser noise. :meth:`LearnSpec.frames` gives the step in frames
only once it is fixed (:meth:`LearnSpec.at`), so nothing can use a step the
data did not choose. A step starts every ``stride_seconds``
(by default every frame), so steps overlap and a rare change (a push) is seen
in every phase; the statistical tests count a change once per step, not once
per example (``overlap``). ``min_positives`` is the fewest labelled changes a
candidate needs, counted in whole steps. The histogram (``bins``, ``sigma``, ``depth``,
``min_mass``) and the conjunction (``min_gain``, ``z``, ``max_atoms``) are as
``learner.thresholds`` and ``learner.conjunction`` describe.

``lost_is_failure``: a step in which the law's property was perceived at the
start and then lost (the object slid out of view) is an example without the
change, a negative, rather than no example at all. Evaluation counts such a
run as a miss; learning the same way lets the context steer clear of where
the property is lost (docs/decisions.md, "Evaluation with evidence"). False: such
steps give no example, as before.

``edge_precision``: each context bound is moved inward until the examples
within one significant change of it show the change at least this often
(``learner.edges``): back-chaining starts a law at the edge of its context,
so the edge must work. 0.8 is evaluation's bar; 0 keeps the conjunction's
bounds as they are.

``bands``: where the greedy search of the context would stop, it also tries
one two-sided bound ``low <= feature <= high`` on each perceptual feature,
at least the feature's threshold of significant change wide, and judges it
as one atom by the same gain and z-test (``learner.conjunction``). False:
the paper's greedy search of one-sided bounds alone.

``interventions``: which frames no change may be measured across, because the
experimenter's hand moved the object then. ``"seen"``: the frames where the robot
saw the object turn up where no motion could have taken it (grounding's
``perceived_move``); ``"told"``: the experimenter's own flag ``hand_moved``, which
the robot could not know (the ablation).

``average``, ``average_frames``, ``reading_noise``: how many frames the
application averages the object's position over before the learner sees it
(``playpen.averaging``): ``"data"`` the fewest that bring its measured noise
to ``reading_noise`` (m, sd) or below, ``"fixed"`` ``average_frames`` (odd: a
mean centred on its frame; 1, the default's outcome and the paper's: none).
The learner itself reads the features it is given.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Annotated

from spec.fields import BadField, Interval, OneOf, PositiveFloat, PositiveInt, check_fields

_Share = Annotated[float, Interval(ge=0, lt=1)]  # a share in [0, 1)

__all__ = ["INTERVENTIONS", "STEP_RULES", "LearnSpec", "StepNotFixed"]

STEP_RULES = ("data", "fixed")
"""Where the learner's step comes from: chosen from the trace, or ``step_seconds``."""

INTERVENTIONS = ("seen", "told")
"""Where the frames an experimenter's hand disturbed come from: the robot's own
perception of the object jumping (``perceived_move``), or the experimenter's flag."""


class StepNotFixed(ValueError):
    """A step in frames was asked of a spec whose step is still to be chosen from the data."""


@dataclass(frozen=True)
class LearnSpec:
    """How control laws are mined."""

    step: Annotated[str, OneOf(STEP_RULES)] = "fixed"
    step_seconds: PositiveFloat = 0.7
    stride_seconds: PositiveFloat = 0.1
    min_positives: PositiveInt = 10
    bins: PositiveInt = 100
    sigma: PositiveFloat = 2.0
    depth: _Share = 0.5
    min_mass: _Share = 0.05
    min_gain: _Share = 0.01
    z: PositiveFloat = 3.29
    max_atoms: PositiveInt = 6
    lost_is_failure: bool = True
    edge_precision: _Share = 0.8
    interventions: Annotated[str, OneOf(INTERVENTIONS)] = "seen"
    average: Annotated[str, OneOf(STEP_RULES)] = "data"
    average_frames: PositiveInt = 1
    reading_noise: PositiveFloat = 0.003
    bands: bool = True

    def at(self, step_seconds: float) -> LearnSpec:
        """This spec with its step fixed at ``step_seconds``."""
        return replace(self, step="fixed", step_seconds=step_seconds)

    def averaged_over(self, frames: int) -> LearnSpec:
        """This spec with the object's readings averaged over ``frames``, fixed."""
        return replace(self, average="fixed", average_frames=frames)

    def frames(self, rate_hz: float) -> tuple[int, int]:
        """(step, stride) in frames at ``rate_hz``: each at least one, the stride at most a step.

        Only for a fixed step: with ``step = "data"`` the step is the trace's to
        choose, so asking for it is :class:`StepNotFixed`.
        """
        if self.step != "fixed":
            raise StepNotFixed(
                'the learner\'s step is chosen from the data (learn.step = "data"): fix it '
                "first, with the step the run recorded or learner.step.fit_step"
            )
        step = max(1, round(self.step_seconds * rate_hz))
        return step, min(step, max(1, round(self.stride_seconds * rate_hz)))

    def __post_init__(self) -> None:
        check_fields(self)
        if self.average_frames % 2 == 0:
            raise BadField(
                "average_frames",
                f"expected an odd number of frames (a mean centred on its frame), "
                f"got {self.average_frames}",
            )
