"""The changed experiments of ``bench_changed.py``: each variant's config change, and
what a faithful learner must find in it (its expectations), asked of each run's
:class:`Outcome`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from learner.laws import ControlLaw
from playpen.config import Config
from playpen.report.findings import PUSH as PUSH_LAW

MOVE_LAW = "robot-position:direction[robot-heading]"
"""The self-model's drive law, by the id the learner gives it."""
FOUR = ("mean-index:up", "mean-index:down", "min-distance:down", PUSH_LAW)
"""The paper's four laws on the object (Figure 3)."""


@dataclass(frozen=True)
class Outcome:
    """One run of a variant: its config (with the learner step the run recorded), its
    laws as evaluated, which were accepted, the push demos' successes, each
    feature's jitter as the learner's step record measured it (``step.json``), its
    folder, and the kinds of action and the cell of the pose domain compiled from its
    accepted laws (none where it has no pose domain)."""

    config: Config
    laws: dict[str, ControlLaw]
    accepted: frozenset[str]
    pushes: dict[str, bool]
    jitter: dict[str, float]
    folder: Path | None = None
    actions: frozenset[str] = frozenset()
    cell: float | None = None


Expectation = Callable[[Outcome, Outcome | None], bool]
"""Asked of a variant's run (and the default run of the same seed): whether it held."""


def _turns(law: ControlLaw | None) -> bool:
    return law is not None and any(atom.variable == "turn" for atom in law.result)


def _command(outcome: Outcome, law_id: str, motor: str) -> float | None:
    law = outcome.laws.get(law_id)
    return None if law is None else dict(law.command).get(motor)


def _step(config: Config) -> float:
    return config.learn.frames(config.rate_hz)[0] / config.rate_hz


def _no_lowering_turn(run: Outcome, _: Outcome | None) -> bool:
    law = run.laws.get("mean-index:down")
    return not (law is not None and law.id in run.accepted and _turns(law))


def _drive_law_sends_the_new_speed(run: Outcome, _: Outcome | None) -> bool:
    fastest = max(drive for drive, _ in run.config.explore.motor_commands)
    return MOVE_LAW in run.accepted and _command(run, MOVE_LAW, "drive") == fastest


def _eps_follows_the_speed(run: Outcome, _: Outcome | None) -> bool:
    """eps of robot-position lies above half a step's travel at the default 0.15 m/s
    and below a whole step's travel at the new speed."""
    law = run.laws.get(MOVE_LAW)
    fastest = max(drive for drive, _ in run.config.explore.motor_commands)
    step = _step(run.config)
    return law is not None and 0.5 * 0.15 * step < law.epsilon < fastest * step


def _contact_at_the_body(run: Outcome, _: Outcome | None) -> bool:
    """The push law's min-distance bound lies between the robot's radius and the radius
    plus one learner step's travel at its fastest drive: the laser sits at the robot's
    centre, so the object touches the body at min-distance = radius, and a step begun
    farther than a step's travel from touching cannot push it."""
    law = run.laws.get(PUSH_LAW)
    if law is None:
        return False
    bounds = [a.threshold for a in law.context if a.variable == "min-distance" and a.op == "<="]
    radius = run.config.robot.radius
    fastest = max(drive for drive, _ in run.config.explore.motor_commands)
    return bool(bounds) and radius <= bounds[0] <= radius + fastest * _step(run.config)


def _bearings_in_view(run: Outcome, _: Outcome | None) -> bool:
    """Every mean-index bound of the accepted turning laws lies within the field of view."""
    half = math.radians(run.config.laser.fov_deg) / 2
    laws = [run.laws[i] for i in ("mean-index:up", "mean-index:down") if i in run.accepted]
    bounds = [a.threshold for law in laws for a in law.context if a.variable == "mean-index"]
    return bool(laws) and all(abs(b) <= half for b in bounds)


def _epsilons(run: Outcome, default: Outcome | None, law_id: str) -> tuple[float, float] | None:
    mine = run.laws.get(law_id)
    theirs = None if default is None else default.laws.get(law_id)
    return None if mine is None or theirs is None else (mine.epsilon, theirs.epsilon)


def _pose_eps_rises_with_noise(run: Outcome, default: Outcome | None) -> bool:
    """eps of object-position (the push law's) above the same seed's default run's: the
    pose is registered from image points, each a mean of ``smooth_rays`` ranges, so their
    noise grows with the laser's (1.7 cm against 0.6 cm at 3 cm noise)."""
    pair = _epsilons(run, default, PUSH_LAW)
    return pair is not None and pair[0] > pair[1]


def _range_noise_averaged(run: Outcome, default: Outcome | None) -> bool:
    """The jitter of min-distance grows less than twice the same seed's default run's,
    where the laser's noise grows three times: min-distance is a running mean over a
    window that widens with the noise (26 rays at 3 cm, 3 by default), so its noise is
    nearer the default's (1x) than the unaveraged range's (3x)."""
    if default is None:
        return False
    mine, theirs = run.jitter.get("min-distance"), default.jitter.get("min-distance")
    ratio = run.config.laser.noise_std / default.config.laser.noise_std
    if mine is None or theirs is None or not theirs > 0:
        return False
    return mine < (1 + ratio) / 2 * theirs


def _reverses_away(run: Outcome, _: Outcome | None) -> bool:
    law = run.laws.get("min-distance:up")
    return law is not None and law.id in run.accepted and (_command(run, law.id, "drive") or 0) < 0


def _turning_speed(run: Outcome, _: Outcome | None) -> bool:
    """The accepted turning laws turn at the new, slower rate: their command's turn is
    the motor set's (0.15 rad/s), not the default's 0.3."""
    slowest = max(abs(turn) for _, turn in run.config.explore.motor_commands)
    turns = [i for i in ("robot-heading-angle:up", "robot-heading-angle:down") if i in run.accepted]
    return bool(turns) and all(abs(_command(run, i, "turn") or 0) == slowest for i in turns)


def _one_turning_action(run: Outcome, _: Outcome | None) -> bool:
    """A robot that can only turn right has one turning action: turn-down (clockwise)."""
    return bool(run.actions) and {"turn-up", "turn-down"} & run.actions == {"turn-down"}


def _backs_up_in_the_domain(run: Outcome, _: Outcome | None) -> bool:
    """A robot that can reverse has a move back among its pose domain's actions."""
    return "back" in run.actions


def _cell_follows_the_drive(run: Outcome, _: Outcome | None) -> bool:
    """The cell side is one learner step's travel at the drive's speed, within 20 %, split
    in as few equal parts as keep half the goal cell's diagonal within the push's
    tolerance (0.21 m at 0.3 m/s: two cells of 0.105 m): the lattice is sized from the
    drive law's measured per-step displacement."""
    fastest = max(drive for drive, _ in run.config.explore.motor_commands)
    travel = fastest * _step(run.config)
    parts = max(1, math.ceil(travel * math.sqrt(0.5) / run.config.plan.tolerance))
    side = travel / parts
    return run.cell is not None and abs(run.cell - side) <= 0.2 * side


_MOTORS = "explore.motor_commands"
VARIANTS: dict[str, tuple[tuple[str, ...], dict[str, Expectation]]] = {
    "default": ((), {"the four laws accepted": lambda r, _: set(FOUR) <= r.accepted}),
    "right turn only": (
        (f"{_MOTORS}=[[0.15, 0.0], [0.0, -0.3]]",),
        {
            "no law lowers mean-index by turning": _no_lowering_turn,
            "one turning action in the pose domain": _one_turning_action,
        },
    ),
    "faster drive": (
        (f"{_MOTORS}=[[0.3, 0.0], [0.0, 0.3], [0.0, -0.3]]",),
        {
            "the drive law sends 0.3 m/s": _drive_law_sends_the_new_speed,
            "eps of robot-position follows the speed": _eps_follows_the_speed,
            "the cell follows the drive's step": _cell_follows_the_drive,
        },
    ),
    "half-speed turning": (
        (f"{_MOTORS}=[[0.15, 0.0], [0.0, 0.15], [0.0, -0.15]]",),
        {"the turning laws turn at 0.15 rad/s": _turning_speed},
    ),
    "wider robot": (("robot.radius=0.3",), {"contact at the body's edge": _contact_at_the_body}),
    "120-degree laser": (
        ("laser.fov_deg=120.0",),
        {"turning laws' bounds within the view": _bearings_in_view},
    ),
    "noisy laser": (
        ("laser.noise_std=0.03",),
        {
            "eps of object-position above the default's": _pose_eps_rises_with_noise,
            "min-distance's noise nearer the default's than the laser's": _range_noise_averaged,
            "the four laws accepted": lambda r, _: set(FOUR) <= r.accepted,
        },
    ),
    "reverse too": (
        (f"{_MOTORS}=[[0.15, 0.0], [0.0, 0.3], [0.0, -0.3], [-0.15, 0.0]]",),
        {
            "min-distance up by reversing": _reverses_away,
            "a move back in the pose domain": _backs_up_in_the_domain,
        },
    ),
}
