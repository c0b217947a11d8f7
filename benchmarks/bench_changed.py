"""Changed experiments: do the laws, verdicts and pushes follow a change of body or senses?

Each variant changes one thing of the default experiment (the motor set, the
robot's size, the laser) and runs the chain (explore, learn, evaluate, and the
push demos, one per object, where a push law is accepted) on each seed, all of
them as one ``playpen sweep`` (``playpen.sweep.run_sweep``, a variant each;
``OUT/sweep.html`` draws their laws). Per variant it prints which laws
were accepted on how many seeds, and how often each expected change held.

Every expectation is written from the physics of the change, never from an
earlier run's output: a robot that can only turn right cannot lower
``mean-index`` by turning (objects only ever move left in its view); a faster
drive travels further in a learner step, so the drive law's command and the
threshold of significant change of ``robot-position`` grow with it; a wider
robot touches the object further from its centre (the push law's contact bound
between its radius and a step's travel beyond); a narrower laser sees
bearings only within its field of view; with a noisier laser the object's
pose, registered from image points that average only a few ranges, is
noisier, so its threshold of significant change is larger than the same
seed's default run's, while ``min-distance``, averaged over a window that
widens with the noise, keeps its noise nearer the default's than three times
it (the learner's own measure of a feature's noise, its jitter); a robot that
can reverse can drive away from the object.

    .venv/bin/python benchmarks/bench_changed.py                       # 5 seeds, ~70 min
    .venv/bin/python benchmarks/bench_changed.py --seeds 310-310 --variants "reverse too"
    .venv/bin/python benchmarks/bench_changed.py --out runs/changed    # keep (and reuse) the runs

The aim (issue 14): each variant's expectations hold on at least 4 of 5
seeds, and the push law is accepted in every variant. The method was
developed on seeds 300 and 301 (and 305, 401 for the noisy laser and the
learner's step); the default seeds, 310-314, were fresh for the figures of
2026-12-16 (docs/architecture.md, "Changed experiments"), the thinned shape
models included: a change tuned on them needs other fresh seeds
(``--seeds``) for its claim. The noisy laser's ``min-distance`` expectation
was rewritten twice after seeing runs, and the wider robot's once (the docs say
how and why), so their claims rest on the fresh seeds 320-324.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from learner.laws import ControlLaw
from playpen.config import Config, apply_overrides
from playpen.records import final_laws, learned_config, read_evaluation, read_laws, read_step
from playpen.report.findings import PUSH as PUSH_LAW
from playpen.rundir import RunDir
from playpen.sweep import SweepSpec, Variant, parse_seeds, run_sweep

MOVE_LAW = "robot-position:direction[robot-heading]"
"""The self-model's drive law, by the id the learner gives it."""
FOUR = ("mean-index:up", "mean-index:down", "min-distance:down", PUSH_LAW)
"""The paper's four laws on the object (Figure 3)."""


@dataclass(frozen=True)
class Outcome:
    """One run of a variant: its config (with the learner step the run recorded), its
    laws as evaluated, which were accepted, the push demos' successes, and each
    feature's jitter as the learner's step record measured it (``step.json``)."""

    config: Config
    laws: dict[str, ControlLaw]
    accepted: frozenset[str]
    pushes: dict[str, bool]
    jitter: dict[str, float]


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


_MOTORS = "explore.motor_commands"
VARIANTS: dict[str, tuple[tuple[str, ...], dict[str, Expectation]]] = {
    "default": ((), {"the four laws accepted": lambda r, _: set(FOUR) <= r.accepted}),
    "right turn only": (
        (f"{_MOTORS}=[[0.15, 0.0], [0.0, -0.3]]",),
        {"no law lowers mean-index by turning": _no_lowering_turn},
    ),
    "faster drive": (
        (f"{_MOTORS}=[[0.3, 0.0], [0.0, 0.3], [0.0, -0.3]]",),
        {
            "the drive law sends 0.3 m/s": _drive_law_sends_the_new_speed,
            "eps of robot-position follows the speed": _eps_follows_the_speed,
        },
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
        {"min-distance up by reversing": _reverses_away},
    ),
}


STAGES = ("explore", "learn", "evaluate", "push demos")


def read_outcome(out: Path, config: Config) -> Outcome:
    """What a variant's run in ``out`` (made with ``config``) learned and pushed."""
    run = RunDir(out)
    evaluation = read_evaluation(run)
    laws = {law.id: law for law in final_laws(read_laws(run), evaluation)}
    pushes = {}
    for name in run.demos():
        pushes[name] = bool(json.loads(run.file(name).read_text())["success"])
    accepted = frozenset(law for law, figures in evaluation.items() if figures.accepted)
    jitter = {g.feature: g.jitter for g in read_step(run).growth}
    return Outcome(learned_config(run, config), laws, accepted, pushes, jitter)


def run_variants(
    names: list[str], seeds: tuple[int, ...], root: Path, workers: int
) -> dict[str, list[Outcome]]:
    """Every variant on every seed, as one sweep into ``root``: each variant's outcomes in
    seed order (a failed run, reported, counts as one that learned nothing)."""
    variants = tuple(Variant(name, VARIANTS[name][0]) for name in names)
    spec = SweepSpec(Config(), variants, seeds, STAGES)
    results: dict[str, list[Outcome]] = {name: [] for name in names}
    for result in run_sweep(spec, root, workers=workers).results:
        config = apply_overrides(Config(), (f"seed={result.seed}", *VARIANTS[result.variant][0]))
        if not result.ok:
            print(f"seed {result.seed} {result.variant}: FAILED: {result.error}", flush=True)
            results[result.variant].append(Outcome(config, {}, frozenset(), {}, {}))
            continue
        outcome = read_outcome(root / result.folder, config)
        results[result.variant].append(outcome)
        step = outcome.config.learn.step_seconds
        accepted = ", ".join(sorted(outcome.accepted))
        print(f"seed {result.seed} {result.variant} (step {step:g} s): accepted {accepted}")
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=parse_seeds, default=parse_seeds("310-314"))
    parser.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", type=Path, help="keep the runs here (and reuse them)")
    args = parser.parse_args()
    root = args.out or Path(tempfile.mkdtemp(prefix="bench-changed-"))
    names = list(dict.fromkeys(["default", *args.variants]))  # the default is the reference
    results = run_variants(names, args.seeds, root, args.workers)
    first, last = args.seeds[0], args.seeds[-1]
    print(f"\n{len(args.seeds)} seeds ({first}-{last}), runs in {root}")
    for name in names:
        print(_summary(name, results[name], results["default"]))


def _summary(name: str, runs: list[Outcome], defaults: list[Outcome]) -> str:
    n = len(runs)
    counts: dict[str, int] = {}
    for run in runs:
        for law in run.accepted:
            counts[law] = counts.get(law, 0) + 1
    lines = [f"\n{name} ({', '.join(VARIANTS[name][0]) or 'the default config'})"]
    for label, holds in VARIANTS[name][1].items():
        held = sum(holds(run, default) for run, default in zip(runs, defaults, strict=True))
        verdict = "met" if held >= math.ceil(0.8 * n) else "NOT MET"
        lines.append(f"  expected: {label}: {held}/{n} ({verdict})")
    push = sum(PUSH_LAW in run.accepted for run in runs)
    lines.append(f"  push law accepted: {push}/{n}")
    done = [ok for run in runs for ok in run.pushes.values()]
    lines.append(f"  push demos reached: {sum(done)}/{len(done)}")
    lines.append("  accepted: " + ", ".join(f"{law} {c}/{n}" for law, c in sorted(counts.items())))
    return "\n".join(lines)


if __name__ == "__main__":
    main()
