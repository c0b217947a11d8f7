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
views (track models merged into it).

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

from playpen.config import apply_overrides
from playpen.measure.accuracy import grounding_accuracy
from playpen.measure.truth import object_truth
from playpen.rundir import RunDir
from playpen.stages.ground import ground_exploration, grounding_arrays

RECOGNITION_RAYS = 10  # as grounding_accuracy judges recognition
PURE_BOXY, PURE_ROUND = 0.1, 0.9  # the test's bounds on a class's can share
OFF = 0.03  # a position farther than this (m) from the truth is counted as off


def reground(path: Path, overrides: list[str], workers: int) -> str:
    """One run's line of figures and its classes, grounded afresh."""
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
    boxy, rounds, parts = [0.0], [1.0], []
    for index, model in enumerate(grounded.models):
        share = float(np.mean(oid[cls == index] == can)) if (cls == index).any() else np.nan
        if np.isfinite(share):
            (rounds if model.symmetric else boxy).append(share)
        parts.append(
            f"{index}{'R' if model.symmetric else 'B'}:{int((cls == index).sum())}/"
            f"{share:.0%}/{len(model.points)}p/{model.views}v"
        )
    judged = (rays >= RECOGNITION_RAYS) & (oid >= 0)
    right = round_class[cls[judged]] == (oid[judged] == can)  # class -1 reads boxy
    seen = rays >= 5
    unposed = float(np.isnan(trace["object-position"][seen, 0]).mean())
    met = acc.recognition >= 0.95 and max(boxy) < PURE_BOXY and min(rounds) > PURE_ROUND
    position = " ".join(f"{k} {v * 100:.1f}" for k, v in acc.position_median_m.items())
    p90 = " ".join(f"{k} {v * 100:.1f}" for k, v in acc.position_p90_m.items())
    off = " ".join(f"{k} {v:.1%}" for k, v in _far_off(trace, OFF).items())
    return (
        f"seed {config.seed}: recognition {acc.recognition:.1%}, roundness right "
        f"{right.mean():.1%}, boxy class can share max {max(boxy):.0%}, round min "
        f"{min(rounds):.0%}; position median (cm) {position}, p90 {p90}, more than "
        f"{OFF * 100:g} cm off {off}; unposed {unposed:.1%}; "
        f"{seconds:.1f} s; {'meets' if met else 'FAILS'} the aims\n  {' '.join(parts)}"
    )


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
    for path in args.runs:
        print(reground(path, args.set, args.workers), flush=True)


if __name__ == "__main__":
    main()
