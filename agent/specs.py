"""The config sections of the robot's own conduct: exploring, evaluating, planning pushes.

The other sections belong to their layers (``sim.specs``, ``grounding.specs``,
``learner.specs``); the application's config gathers them all.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated

from grounding.specs import DEFAULT_POSE_SOURCE, POSE_SOURCES, LocaliseSpec
from learner.intervals import INTERVALS, IntervalRule
from planner.engines import PLANNERS
from planner.executive import PAPER, Chaining
from planner.sizing import MANOEUVRES
from sim.specs import (
    ExperimenterSpec,
    FaultSpec,
    LaserSpec,
    ObjectsSpec,
    RobotSpec,
    WorldSpec,
)
from spec.fields import (
    ErrorRate,
    Fraction,
    Lt,
    NonEmpty,
    NonNegativeFloat,
    NonNegativeInt,
    OneOf,
    PositiveFloat,
    PositiveInt,
    check_fields,
)

__all__ = [
    "EXPLORE_POLICIES",
    "MOTORS",
    "PROTOCOLS",
    "BodySpec",
    "EvaluateSpec",
    "ExploreSpec",
    "PlanSpec",
]

EXPLORE_POLICIES = ("random", "curious")
"""How exploration babbles: uniformly at random (the paper's), or curiously."""

MOTORS = ("drive", "turn")
"""The robot's motors, in the order of a :class:`~sim.types.Command`'s values."""


@dataclass(frozen=True)
class ExploreSpec:
    """Motor babbling: ``episodes`` of ``minutes`` each, a new command every ``hold_seconds``.

    ``motor_commands`` is the motor set M as (drive m/s, turn rad/s) pairs; the
    default is the paper's {(0.15, 0), (0, 0.3), (0, -0.3)}. The paper babbled
    for 4 episodes; here 8 are the default, because the simulated robot pushes
    its object in ~2 % of frames, and 4 x 5 minutes hold too few pushes for the
    push law to pass the learner's tests (docs/decisions.md, "Exploration
    length").

    ``policy``: ``"random"`` (the default, the paper's) draws each command
    uniformly; ``"curious"`` babbles the first episode at random, learns to
    perceive the object from it, and in the others prefers the commands whose
    outcome in the perceived cell its experience predicts worst
    (:mod:`agent.curiosity`): ``curiosity_bins`` bands of the object's
    distance and of its bearing make the cells, and ``curiosity_temperature``
    (nats) softens the choice (small: the most uncertain command nearly
    always; large: nearly uniform); ``curiosity_lookahead`` > 0 adds, at that
    discount, the uncertainty of the cells a command leads to. Curious episodes
    run one after another, each learning from those before it
    (docs/guide/curiosity.md).
    """

    episodes: PositiveInt = 8
    minutes: PositiveFloat = 5.0
    hold_seconds: PositiveFloat = 2.0
    motor_commands: Annotated[tuple[tuple[float, float], ...], NonEmpty] = (
        (0.15, 0.0),
        (0.0, 0.3),
        (0.0, -0.3),
    )
    policy: Annotated[str, OneOf(EXPLORE_POLICIES)] = "random"
    curiosity_bins: PositiveInt = 3
    curiosity_temperature: PositiveFloat = 0.25
    curiosity_lookahead: Annotated[NonNegativeFloat, Lt(1.0)] = 0.0

    def __post_init__(self) -> None:
        check_fields(self)


PROTOCOLS = ("sequential", "paper")


@dataclass(frozen=True)
class EvaluateSpec:
    """Evaluating a candidate law by running it (paper, "Evaluation").

    In a law's evaluation episode the robot, wherever it would babble, runs
    the law through the back-chaining executive, choosing a command every
    learner step; the experimenter's objects take turns of ``turn_seconds``.
    A law is accepted when the F-measure of its runs is at least
    ``min_f_measure`` (the paper's 0.8) and its context held in at least
    ``min_applicability`` of the decisions. The paper's figure for the latter
    is lost from its text; 0.05 (one decision in 20) keeps a law whose
    context back-chaining can bring about now and then and drops one whose
    context the robot can hardly ever meet, which would be of no use to a
    plan.

    ``protocol``: ``"sequential"`` (the default) runs each episode until the
    evidence decides (``learner.evidence.judge``): the law run at least
    ``min_runs`` times and the interval of its F wholly above or below
    ``min_f_measure``, or at most ``max_minutes`` of simulated time, after
    which a law run ``min_runs`` times is judged by its point estimates
    (marked marginal) and one run fewer times is undecided. ``"paper"`` is the
    paper's protocol: one episode of ``minutes``, judged by its point
    estimates, no refinement, and the paper's executive (``last_stretch`` and
    ``memory`` off). ``min_runs`` = 30: the sequences alone would accept a law
    that always works at 28 runs (below, ``intervals``), so the floor binds
    and a good law is decided about as soon as it may.

    ``intervals``: ``"anytime"`` (the default) judges by confidence sequences,
    which hold however often the evidence is looked at
    (``learner.intervals``); ``"fixed"`` by Wilson's and the delta method's
    intervals, which hold at one look only (the rule before 2026-12-24,
    docs/decisions.md, "Verdicts valid whenever they stop"); the paper's
    protocol looks once, at its episode's end, and gets the fixed ones under
    either. ``alpha`` is the
    chance allowed that a law whose true F is below the bar is accepted,
    counting every look at it: a law that may be refined is judged up to
    ``1 + refine_rounds`` times, and each evaluation gets an equal share of
    ``alpha`` (:attr:`rule`). With the defaults each evaluation's F sequence
    holds at 95 % at every look, its lower side at 97.5 %; a law that always
    works would be accepted after 28 runs (30, with ``min_runs``), one whose
    precision is 0.95 (recall 1) after about 40. The guarantee is for runs
    independent given the past; evaluation's come in streaks, and
    ``benchmarks/bench_verdicts.py`` measures coverage under them. The
    sequences' error is what ``alpha`` bounds; a law they
    have not decided by the cap is judged there by its point estimates (the
    paper's judgement), which the budget does not cover: at true F 0.75, with
    runs as streaky as evaluation's, that accepts about 4 % of laws at one
    look and 7 % over a first and a refined look when the law runs on 30 % of
    the decisions, 15 % and 29 % when it runs on a tenth, as the push law
    does.

    ``refined_by_estimate``: whether a refined law (a second look) the
    sequences have not decided by the cap is judged by its point estimates,
    as a first one is (the default), or discarded there, which keeps false
    acceptance over both looks near one look's, at the price of refined laws
    of true F 0.8-0.9, which 15 minutes of runs cannot tell from 0.75: on
    fresh seeds 540-549 it lost the push law on one and the approach law on
    another (docs/decisions.md, "Verdicts valid whenever they stop").

    ``refine_rounds``: a law that is discarded is learned again from the
    exploration plus its own evaluation episodes (the experience of running
    it, which holds the failures the exploration had too few of); when that
    changes the law (an atom added or dropped, a threshold moved by more than
    its feature's eps, or a context that leaves out at least ``refine_share``
    of the runs the law was judged on), the changed law is evaluated in a
    fresh episode and that episode decides. 0: no second chance.

    ``last_stretch`` and ``memory``: how the executive back-chains in
    evaluation episodes (:class:`planner.executive.Chaining`; a push has its
    own, :class:`PlanSpec`). Both false is the paper's
    executive, whose chain ends in a random command wherever no law's
    context holds; both true (the default) make the approach to contact
    depend far less on the motor set's odds (docs/decisions.md, "Changed
    experiments"). ``last_stretch``: a law called to move a feature is run
    where the feature has gone past its own bound the way it was called to
    move it (the approach law, called to bring ``min-distance`` to the push
    law's contact bound, drives on below its own bound of about 0.25-0.30 m,
    where one step can no longer close a significant change). ``memory``: a
    feature out of sight is read as it was last seen when the executive
    chooses which law to call (the object that slid out of the laser's view
    on the left is turned back to, not searched for at random).
    """

    protocol: Annotated[str, OneOf(PROTOCOLS)] = "sequential"
    intervals: Annotated[str, OneOf(INTERVALS)] = "anytime"
    alpha: ErrorRate = 0.05
    minutes: PositiveFloat = 5.0
    min_runs: NonNegativeInt = 30
    max_minutes: PositiveFloat = 15.0
    turn_seconds: PositiveFloat = 60.0
    min_f_measure: Fraction = 0.8
    min_applicability: Fraction = 0.05
    refine_rounds: NonNegativeInt = 1
    refine_share: Fraction = 0.1
    refined_by_estimate: bool = True
    last_stretch: bool = True
    memory: bool = True

    def __post_init__(self) -> None:
        check_fields(self)

    @property
    def sequential(self) -> bool:
        """Whether episodes run until the evidence decides (not the paper's fixed length)."""
        return self.protocol == "sequential"

    @property
    def episode_minutes(self) -> float:
        """The longest an evaluation episode runs, in simulated minutes."""
        return self.max_minutes if self.sequential else self.minutes

    @property
    def chaining(self) -> Chaining:
        """How the executive back-chains: ``last_stretch`` and ``memory``, under the
        sequential protocol; the paper's protocol is the paper's evaluation whole, its
        executive too."""
        return Chaining(self.last_stretch, self.memory) if self.sequential else PAPER

    @property
    def rounds(self) -> int:
        """Refinement rounds the protocol allows."""
        return self.refine_rounds if self.sequential else 0

    @property
    def rule(self) -> IntervalRule:
        """The intervals each of a law's evaluations is judged by. Anytime: each
        evaluation's false acceptance, the lower side's half of its sequences' error,
        is an equal share of ``alpha`` among the ``1 + rounds`` looks the protocol
        allows, and its sequences hold at ``1 - alpha`` at least. Fixed, and under the
        paper's protocol (one look, at the end, by the point estimates): the
        fixed-sample intervals at ``alpha``, for each look."""
        if self.intervals == "fixed" or not self.sequential:  # the paper's looks once
            return IntervalRule("fixed", self.alpha)
        return IntervalRule("anytime", min(self.alpha, 2 * self.alpha / (1 + self.rounds)))


@dataclass(frozen=True)
class PlanSpec:
    """Planning in the pose domain and carrying plans out (``playpen push``).

    ``cell`` is the side of the floor's cells (m); 0, the default, takes the
    drive law's per-step displacement as measured when it ran, rounded to a
    centimetre (:mod:`planner.sizing`): 0.10 m on the default robot, whose
    drive law moves it 0.105 m a learner step. At 0.1 the goal cell's centre,
    which is the goal, is within 7 cm (half the cell's diagonal) of anything
    in the cell, inside the default ``tolerance`` (m) of a push demo; a step
    whose cell would reach beyond the tolerance so is split in as few equal
    parts as bring it within (a 0.3 m/s drive's 0.21 m: 0.10 m cells). ``planner`` is the engine
    (``fast-downward`` or ``pyperplan``, which is only fit for small
    problems), ``timeout`` its limit per plan (s). A plan step runs its law
    for at least ``step_budget`` learner steps, and for twice the steps its
    action needs at its law's measured rate where that is more
    (:mod:`planner.sizing`: a robot turning at half the speed gets twice the
    steps for a sector). A push ends after ``max_manoeuvres`` of the robot's
    own manoeuvres (a turn to a heading drawn at random and a cell's move, at
    its laws' measured rates: 236 s on the default robot, about 446 s on one
    turning at half the speed), or after ``max_seconds`` of simulated time if that is set
    (0, the default: sized so), or after ``max_replans`` replans, or when for
    ``lost_seconds`` the robot has neither recognised the object nor seen it
    where it believes it is (knocked over, say).

    ``fine_cell``: the side of the finishing lattice (m; 0: none). Once the
    object is in the goal cell but not within the aim, the push plans on in
    a lattice of this side, anchored at the goal as well, on a patch of two
    coarse cells around it, and aims at half its diagonal (or the tolerance,
    if that is tighter): the coarse lattice takes the object most of the way
    in few steps, the fine one finishes. On ``benchmarks/bench_push.py``'s 20
    goals per object, 5 cm took the share within 5 cm from 50, 48 and 42 %
    to 75, 80 and 55 % (seed 0, developed on; fresh 103, 107), and the share
    within 10 cm from 82, 88, 75 % to 80, 88, 68 %.

    ``last_stretch`` and ``memory``: how the executive back-chains while it
    carries out a plan step (as :class:`EvaluateSpec`'s, which judge the
    laws). Off by default, the paper's executive: in a push the plan itself
    brings the robot to contact (its move and turn steps), and on the
    default run's 40 seeded pushes (``benchmarks/bench_push.py``) both on
    reached 85 % of the goals (the can's 75 %) against 92 % (90 %) off.
    """

    cell: NonNegativeFloat = 0.0
    planner: Annotated[str, OneOf(PLANNERS)] = "fast-downward"
    timeout: PositiveFloat = 10.0
    tolerance: PositiveFloat = 0.10
    step_budget: PositiveInt = 8
    max_seconds: NonNegativeFloat = 0.0
    max_manoeuvres: PositiveInt = MANOEUVRES
    max_replans: NonNegativeInt = 60
    lost_seconds: PositiveFloat = 10.0
    fine_cell: NonNegativeFloat = 0.05
    last_stretch: bool = False
    memory: bool = False

    def __post_init__(self) -> None:
        check_fields(self)

    @property
    def chaining(self) -> Chaining:
        """How the executive back-chains in a plan step."""
        return Chaining(self.last_stretch, self.memory)


@dataclass(frozen=True)
class BodySpec:
    """The world the robot lives in, the rate at which it senses and acts (Hz),
    where its pose comes from (``pose_source``: ``"estimate"``, localised as
    ``localise`` says; ``"truth"``, the simulator's) and the faults the world
    injects (none by default); ``noise_z``: how many standard deviations of the
    laser's range noise a return may land off its surface, which the localiser's
    map and pairing follow (:func:`grounding.noise.follow_localise_noise`)."""

    world: WorldSpec
    robot: RobotSpec
    laser: LaserSpec
    objects: ObjectsSpec
    experimenter: ExperimenterSpec
    rate_hz: PositiveFloat
    localise: LocaliseSpec = field(default_factory=LocaliseSpec)
    pose_source: Annotated[str, OneOf(POSE_SOURCES)] = DEFAULT_POSE_SOURCE
    faults: FaultSpec = field(default_factory=FaultSpec)
    noise_z: PositiveFloat = 3.29

    def __post_init__(self) -> None:
        check_fields(self)
