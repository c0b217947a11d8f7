"""What the learner saw of the object turning: ``object-heading-angle`` changes in contact.

A box pushed off its centre turns; whether a law can turn it on purpose
depends on whether the turn follows from something the robot perceives
before it pushes. For a run's exploration this prints, over the learner's
step (or ``--step-seconds S``), the changes of ``object-heading-angle`` (the
bin's heading; the can has none) at the examples where the push law's context
held (in contact) and
the robot drove straight on, against those out of contact: how many, their
spread, and the share beyond the feature's threshold of significant change
(eps). It splits the contact changes by where the object stood in view
(``mean-index``: left of centre, centred, right), because a push left of
the box's centre should turn it one way and right of it the other. It lists
the candidate laws on the feature and their verdicts, and draws the
histograms (``rotation.png`` in the run folder, or ``--png``): in contact
against apart, and in contact left against right of centre.

With ``--step-seconds S`` the changes are measured over S seconds instead of
the step the run was learned at, and eps is the one the learner's own
``change_thresholds`` reads at that step (the run's config with
``learn.step_seconds = S``, fixed; the averaging of the object's readings, the
examples' one-frame stride, the push law's context and the candidates stay the
run's). An example still needs one motor command throughout, so a step longer
than ``explore.hold_seconds`` sees only commands the babbling drew twice or
more in a row.

    .venv/bin/python benchmarks/bench_rotation.py --run runs/default
    .venv/bin/python benchmarks/bench_rotation.py --run runs/default --step-seconds 2.1

The run must have been grounded with ``object-heading-angle`` (2026-12-17 on).
The raw figures are kept in ``benchmarks/results/bench_rotation-<time>.json``,
with the changes in contact left and right of centre (degrees), so the
histograms can be drawn again.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
from keep import keep_result

from grounding.features import named
from learner.deltas import examples
from learner.mine import change_thresholds
from playpen.records import learned_config, read_evaluation, read_laws
from playpen.report.findings import PUSH as PUSH_LAW
from playpen.rundir import RunDir
from playpen.stages.learn import learner_trace, perceived_features
from spec.kinds import HEADING_ANGLE, OBJECT

ROTATION_FEATURE = named(OBJECT, HEADING_ANGLE)
"""The feature a law that turns the object moves."""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, required=True, help="an evaluated run")
    parser.add_argument("--png", type=Path, help="where to draw (default RUN/rotation.png)")
    parser.add_argument(
        "--step-seconds",
        type=float,
        metavar="S",
        help="measure the changes over S seconds (default: the step the run was learned at)",
    )
    args = parser.parse_args()
    run = RunDir(args.run)
    config = learned_config(run)
    learned_step = config.learn.step_seconds
    if args.step_seconds is not None:
        if not args.step_seconds > 0:
            raise SystemExit(f"--step-seconds: expected a positive number, got {args.step_seconds}")
        config = replace(config, learn=config.learn.at(args.step_seconds))
    arrays = run.read_trace()
    if ROTATION_FEATURE not in perceived_features(arrays):
        raise SystemExit(f"{run.path}: its trace has no {ROTATION_FEATURE}; ground it again")
    trace = learner_trace(config, arrays, perceived_features(arrays))
    step, _ = config.learn.frames(config.rate_hz)
    ex = examples(trace, step, stride=1)
    eps = change_thresholds(trace, config.learn)[ROTATION_FEATURE].value
    laws = {law.id: law for law in read_laws(run)}
    push = laws.get(PUSH_LAW)
    if push is None:
        raise SystemExit(f"{run.path}: no candidate push law, so no context of contact")
    change = np.degrees(ex.deltas[ROTATION_FEATURE][:, 0])
    held = np.ones(ex.count, dtype=bool)
    for atom in push.context:
        held &= atom.holds(ex.features[atom.variable][:, 0])
    straight = (ex.motors["drive"] > 0) & (ex.motors["turn"] == 0)
    seen = np.isfinite(change)
    contact = held & straight & seen
    apart = ~held & straight & seen
    eps_deg = math.degrees(eps)
    which = "the learner's step" if args.step_seconds is None else "a step"
    kept: dict = {
        "run": str(run.path),
        "seed": config.seed,
        "feature": ROTATION_FEATURE,
        "step_frames": step,
        "step_seconds": step / config.rate_hz,
        "learned_step_seconds": learned_step,
        "eps_deg": eps_deg,
        "driving_straight": {},
        "in_contact_by_bearing": {},
        "candidates": [],
    }
    print(
        f"run {run.path} (seed {config.seed}): {ROTATION_FEATURE} over "
        f"{which} of {step} frames "
        f"({step / config.rate_hz:g} s; learned at {learned_step:g} s), eps {eps_deg:.1f} deg"
    )
    print(
        f"{'examples (driving straight on)':34s} {'n':>6s} {'median |d|':>11s} "
        f"{'p90 |d|':>8s} {'> eps':>6s} {'up':>5s} {'down':>5s}"
    )
    keys = {"in the push law's context": "in_push_context", "out of it": "out_of_push_context"}
    for name, sel in (("in the push law's context", contact), ("out of it", apart)):
        d = change[sel]
        if d.size == 0:
            print(f"{name:34s} {0:6d}")
            kept["driving_straight"][keys[name]] = {"n": 0}
            continue
        size = np.abs(d)
        kept["driving_straight"][keys[name]] = {
            "n": int(d.size),
            "median_abs_deg": float(np.median(size)),
            "p90_abs_deg": float(np.quantile(size, 0.9)),
            "beyond_eps": float((size > eps_deg).mean()),
            "up": float((d > eps_deg).mean()),
            "down": float((d < -eps_deg).mean()),
        }
        print(
            f"{name:34s} {d.size:6d} {np.median(size):9.1f} ° {np.quantile(size, 0.9):6.1f} ° "
            f"{(size > eps_deg).mean():6.0%} {(d > eps_deg).mean():5.0%} "
            f"{(d < -eps_deg).mean():5.0%}"
        )
    bearing = ex.features["mean-index"][:, 0]
    third = math.radians(config.laser.fov_deg) / 18  # a ninth of the half view: "centred"
    print("in contact, by where the object stood in view (mean-index):")
    sides = {
        "left of centre": bearing > third,
        "centred": np.abs(bearing) <= third,
        "right of centre": bearing < -third,
    }
    for name, sel in sides.items():
        d = change[contact & sel]
        if d.size == 0:
            print(f"  {name:16s} no examples")
            kept["in_contact_by_bearing"][name] = {"n": 0, "changes_deg": []}
            continue
        kept["in_contact_by_bearing"][name] = {
            "n": int(d.size),
            "mean_deg": float(d.mean()),
            "up": float((d > eps_deg).mean()),
            "down": float((d < -eps_deg).mean()),
            "changes_deg": [round(float(x), 3) for x in d],
        }
        print(
            f"  {name:16s} n {d.size:5d}  mean {d.mean():+6.1f} °  up {(d > eps_deg).mean():4.0%}"
            f"  down {(d < -eps_deg).mean():4.0%}"
        )
    evaluation = read_evaluation(run) if run.has(RunDir.EVALUATION) else {}
    found = [law for law in laws.values() if law.property == ROTATION_FEATURE]
    if not found:
        print(f"candidate laws on {ROTATION_FEATURE}: none")
    for law in found:
        context = " and ".join(f"{a.variable} {a.op} {a.threshold:.3f}" for a in law.context)
        figures = evaluation.get(law.id)
        verdict = "not evaluated" if figures is None else figures.verdict.value
        f = "" if figures is None else f", F {figures.counts.f_measure.estimate:.2f}"
        print(
            f"candidate {law.id}: context {context or 'none'}, command {dict(law.command)}, "
            f"train F {law.train.f_measure:.2f}; {verdict}{f}"
        )
        row = {
            "id": law.id,
            "context": context,
            "command": dict(law.command),
            "train_f": float(law.train.f_measure),
            "verdict": verdict,
            "f": None if figures is None else float(figures.counts.f_measure.estimate),
        }
        if figures is not None and figures.refined is not None and figures.first is not None:
            again = " and ".join(
                f"{a.variable} {a.op} {a.threshold:.3f}" for a in figures.refined.context
            )
            first = figures.first.counts.f_measure.estimate
            print(
                f"  first evaluated as learned: {figures.first.verdict.value}, F {first:.2f}; "
                f"refined from its own runs to the context {again}, which got the verdict above"
            )
            row["first"] = {"verdict": figures.first.verdict.value, "f": float(first)}
            row["refined_context"] = again
        kept["candidates"].append(row)
    png = args.png or run.file("rotation.png")
    left, right = (contact & sides["left of centre"]), (contact & sides["right of centre"])
    title = f"seed {config.seed}, step {step / config.rate_hz:g} s, eps {eps_deg:.1f}°"
    _draw(png, change, (apart, contact, left, right), eps_deg, title)
    kept["png"] = str(png)
    path = keep_result("bench_rotation", [config.seed], kept)
    print(f"\nkept {path}")


def _draw(
    path: Path, change: np.ndarray, selections: tuple[np.ndarray, ...], eps: float, title: str
):
    """Two panels of histograms of ``change`` (deg, clipped to +-30, or +-1.5 eps when
    that is wider, in tens), dashed at +-``eps``:
    apart against in contact, and in contact left against right of centre
    (``selections``: apart, contact, left, right)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    apart, contact, left, right = selections
    figure, axes = plt.subplots(1, 2, figsize=(11, 3.6), sharex=True)
    limit = 10 * math.ceil(max(30.0, 1.5 * eps) / 10)
    bins = np.linspace(-limit, limit, 61)
    panels = (
        ((apart, "out of contact"), (contact, "in the push law's context")),
        ((left, "in contact, left of centre"), (right, "in contact, right of centre")),
    )
    for axis, pairs in zip(axes, panels, strict=True):
        for colour, (sel, label) in enumerate(pairs):
            if not sel.any():
                continue
            axis.hist(
                np.clip(change[sel], -limit, limit),
                bins=bins,
                density=True,
                alpha=0.6,
                color=f"C{colour}",
                label=f"{label} (n {int(sel.sum())})",
            )
        for x in (-eps, eps):
            axis.axvline(x, color="black", linewidth=0.8, linestyle="--")
        axis.set_xlabel("change of object-heading-angle over the step (deg)")
        axis.legend(frameon=False, fontsize=8)
    axes[0].set_ylabel("density")
    figure.suptitle(title, fontsize=10)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
