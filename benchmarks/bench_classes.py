"""Class discrimination on stored explorations: re-learn perception, re-ground, and say
how pure each learned class is.

Exploration does not depend on grounding (the exploring body has no
perception), so a run folder's ``trace.npz`` can be grounded again with the
code as it stands: the grid and library are learned afresh and every frame
grounded (``playpen.stages.ground.ground_exploration``), nothing is written.
Per run: recognition (``playpen.measure.accuracy``), the share of frames of
at least 10 rays whose class has the right roundness (round for the can,
boxy for the bin), the largest can share of a boxy class and the smallest of
a round one, the object-position error per object (median, p90, and the
share more than 3 cm off), the share of in-view frames without a position,
and the seconds the grounding took.
Then per class: ``R`` round or ``B`` boxy, frames, can share, points and
views (track models merged into it). The raw figures are kept in
``benchmarks/results/bench_classes-<time>.json``.

    .venv/bin/python benchmarks/bench_classes.py runs/default runs/seed-1
    .venv/bin/python benchmarks/bench_classes.py runs/default --set grounding.pin_constraint=0.1
    .venv/bin/python benchmarks/bench_classes.py runs/seed-1 --set grounding.see_through_rays=99999

(the last: no pose is ever seen through, as before ``grounding.visibility``).

Aims (``tests/test_grounding_truth.py``): recognition >= 95 %, every boxy
class under 10 % can and every round class over 90 %.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from keep import keep_result

from playpen.config import apply_overrides
from playpen.measure.accuracy import grounding_accuracy
from playpen.measure.truth import object_truth
from playpen.rundir import RunDir
from playpen.stages.ground import ground_exploration, grounding_arrays

RECOGNITION_RAYS = 10  # as grounding_accuracy judges recognition
PURE_BOXY, PURE_ROUND = 0.1, 0.9  # the test's bounds on a class's can share
OFF = 0.03  # a position farther than this (m) from the truth is counted as off


def _share(shares: list[float], pick) -> str:
    """``pick`` (max or min) of ``shares`` as a percentage, or "none" when no class was."""
    return f"{pick(shares):.0%}" if shares else "none"


def reground(path: Path, overrides: list[str], workers: int) -> tuple[str, dict]:
    """One run's line of figures and its classes, grounded afresh; its figures, for the
    kept result."""
    run = RunDir(path)
    config = apply_overrides(run.read_config(), overrides)
    trace = run.read_trace()
    start = time.perf_counter()
    grounded = ground_exploration(config, trace, workers=workers)
    seconds = time.perf_counter() - start
    trace.update(grounding_arrays(grounded))
    acc = grounding_accuracy(config, trace)
    can = [str(n) for n in trace["object_names"]].index("can")
    oid, cls = trace["object_id"], trace["object_class"]
    rays = object_truth(config, trace).rays
    round_class = np.array([m.symmetric for m in grounded.models] + [False])
    boxy, rounds, parts, classes = [], [], [], []
    for index, model in enumerate(grounded.models):
        share = float(np.mean(oid[cls == index] == can)) if (cls == index).any() else np.nan
        if np.isfinite(share):
            (rounds if model.symmetric else boxy).append(share)
        parts.append(
            f"{index}{'R' if model.symmetric else 'B'}:{int((cls == index).sum())}/"
            f"{share:.0%}/{len(model.points)}p/{model.views}v"
        )
        classes.append(
            {
                "class": index,
                "round": bool(model.symmetric),
                "frames": int((cls == index).sum()),
                "can_share": share,
                "points": len(model.points),
                "views": int(model.views),
            }
        )
    judged = (rays >= RECOGNITION_RAYS) & (oid >= 0)
    right = round_class[cls[judged]] == (oid[judged] == can)  # class -1 reads boxy
    seen = rays >= 5
    unposed = float(np.isnan(trace["object-position"][seen, 0]).mean())
    # a run that learned no class of a kind has none to judge: its aims are not met
    met = (
        acc.recognition >= 0.95
        and bool(boxy)
        and bool(rounds)
        and max(boxy) < PURE_BOXY
        and min(rounds) > PURE_ROUND
    )
    position = " ".join(f"{k} {v * 100:.1f}" for k, v in acc.position_median_m.items())
    p90 = " ".join(f"{k} {v * 100:.1f}" for k, v in acc.position_p90_m.items())
    far_off = _far_off(trace, OFF)
    off = " ".join(f"{k} {v:.1%}" for k, v in far_off.items())
    figures = {
        "run": str(path),
        "seed": config.seed,
        "recognition": float(acc.recognition),
        "roundness_right": float(right.mean()),
        "boxy_can_share_max": float(max(boxy)) if boxy else None,
        "round_can_share_min": float(min(rounds)) if rounds else None,
        "position_median_m": dict(acc.position_median_m),
        "position_p90_m": dict(acc.position_p90_m),
        "off_limit_m": OFF,
        "off_share": far_off,
        "unposed": unposed,
        "seconds": seconds,
        "meets_aims": bool(met),
        "classes": classes,
    }
    text = (
        f"seed {config.seed}: recognition {acc.recognition:.1%}, roundness right "
        f"{right.mean():.1%}, boxy class can share max {_share(boxy, max)}, round min "
        f"{_share(rounds, min)}; position median (cm) {position}, p90 {p90}, more than "
        f"{OFF * 100:g} cm off {off}; unposed {unposed:.1%}; "
        f"{seconds:.1f} s; {'meets' if met else 'FAILS'} the aims\n  {' '.join(parts)}"
    )
    return text, figures


def _far_off(trace: dict, limit: float) -> dict[str, float]:
    """Per object, the share of its positions more than ``limit`` (m) from the truth."""
    found, truth = trace["object-position"], trace["truth_object_pose"]
    shares = {}
    for index, name in enumerate(str(n) for n in trace["object_names"]):
        read = (trace["object_id"] == index) & np.isfinite(found[:, 0])
        error = np.hypot(*(found[read, :2] - truth[read, :2]).T)
        shares[name] = float(np.mean(error > limit)) if error.size else float("nan")
    return shares


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path, help="run folders with trace.npz")
    parser.add_argument("--set", action="append", default=[], help="a config override")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    runs = []
    for path in args.runs:
        text, figures = reground(path, args.set, args.workers)
        print(text, flush=True)
        runs.append(figures)
    seeds = [figures["seed"] for figures in runs]
    path = keep_result(
        "bench_classes",
        seeds,
        {"overrides": args.set, "workers": args.workers, "runs": runs},
    )
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
