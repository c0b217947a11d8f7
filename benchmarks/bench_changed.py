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
can reverse can drive away from the object, and has a move back among its
pose domain's actions; one that can only turn right has one turning action;
a faster drive's lattice has cells one step of its travel wide; a robot
turning at half the speed learns turning laws at that speed.

    .venv/bin/python benchmarks/bench_changed.py                       # 5 seeds, ~70 min
    .venv/bin/python benchmarks/bench_changed.py --seeds 310-310 --variants "reverse too"
    .venv/bin/python benchmarks/bench_changed.py --out runs/changed    # keep (and reuse) the runs
    .venv/bin/python benchmarks/bench_changed.py --seeds 410-412 --push-goals 20 \\
        --variants "half-speed turning" "reverse too" "faster drive" "right turn only"

With ``--push-goals N`` every run whose pose domain compiled pushes N goals per
object (``bench_push.py``'s seeded starts and goals), and each variant's
shares within 5 and 10 cm, plan times, model fidelity per action kind and the
pushes whose plans backed the robot up are printed. The raw figures are kept
in ``benchmarks/results/bench_changed-<time>.json`` (``keep.py``).

The aim (issue 14): each variant's expectations hold on at least 4 of 5
seeds, and the push law is accepted in every variant. The method was
developed on seeds 300 and 301 (and 305, 401 for the noisy laser and the
learner's step); the default seeds, 310-314, were fresh for the figures of
2026-12-16 (docs/decisions.md, "Changed experiments"), the thinned shape
models included: a change tuned on them needs other fresh seeds
(``--seeds``) for its claim. The noisy laser's ``min-distance`` expectation
was rewritten twice after seeing runs, and the wider robot's once (the docs say
how and why), so their claims rest on the fresh seeds 320-324.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
import os
import statistics
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from bench_push import backs_up, fidelity_table, one, tasks
from changed_variants import VARIANTS, Outcome
from keep import keep_result

from agent.push import JUDGED_AT
from planner.lattice import action_kind
from playpen.config import Config, apply_overrides
from playpen.records import learned_config, read_evaluation, read_laws, read_step
from playpen.report.findings import PUSH as PUSH_LAW
from playpen.run_laws import accepted_laws, final_laws, no_pose_reason
from playpen.rundir import RunDir
from playpen.stages.push import run_pose_domain
from playpen.sweep import SweepSpec, Variant, parse_seeds, run_sweep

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
    learned = learned_config(run, config)
    actions: frozenset[str] = frozenset()
    cell = None
    if no_pose_reason(run) is None:
        domain = run_pose_domain(run, learned, accepted_laws(run))
        actions = frozenset(action_kind(name)[0] for name in domain.law_of)
        cell = domain.geometry.cell
    return Outcome(learned, laws, accepted, pushes, jitter, out, actions, cell)


def run_variants(
    names: list[str], seeds: tuple[int, ...], root: Path, workers: int
) -> dict[str, list[Outcome]]:
    """Every variant on every seed, as one sweep into ``root``: each variant's outcomes in
    seed order (a failed run, reported, counts as one that learned nothing)."""
    variants = tuple(Variant(name, VARIANTS[name][0]) for name in names)
    spec = SweepSpec(Config(), variants, seeds, STAGES)
    results: dict[str, list[Outcome]] = {name: [] for name in names}
    for result in run_sweep(spec, root, workers=workers).results:
        if result.variant not in results:
            continue  # a variant of an earlier command into the same folder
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


def push_goals(
    results: dict[str, list[Outcome]], goals: int, workers: int
) -> dict[str, list[dict]]:
    """``goals`` pushes per object (``bench_push.py``'s seeded starts and goals) in every
    run whose pose domain compiled: each variant's push records."""
    jobs = []
    for name, runs in results.items():
        for run in runs:
            if run.folder is None or not run.actions:
                continue
            for obj, index, start, goal in tasks(run.config, ["bin", "can"], goals):
                jobs.append((name, (str(run.folder), obj, index, start, goal, "planner", ())))
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
        records = list(pool.map(one, [job for _, job in jobs]))
    found: dict[str, list[dict]] = {name: [] for name in results}
    for (name, job), record in zip(jobs, records, strict=True):
        record["folder"] = job[0]
        found[name].append(record)
    return found


def _push_lines(records: list[dict]) -> tuple[list[str], dict]:
    """The summary lines of a variant's pushes, and their figures."""
    if not records:
        return ["  pushes: none (no pose domain)"], {"pushes": 0}
    near = {t: sum(r["final_error"] <= t for r in records) / len(records) for t in JUDGED_AT}
    plans = [s for r in records for s in r["planner_seconds"]]
    table = fidelity_table(records)
    back = sum(backs_up(r) for r in records)
    lines = [
        f"  pushes: {len(records)}, within 5 cm {near[0.05]:.0%}, within 10 cm {near[0.10]:.0%}; "
        f"plans median {statistics.median(plans):.3f} s, max {max(plans):.3f} s; "
        f"backed the robot up in {back}",
        "  fidelity: "
        + ", ".join(
            f"{kind} {row['share']:.0%} of {row['steps']:.0f} ({row['replans']:.0f} replans)"
            for kind, row in table.items()
        ),
    ]
    figures = {
        "pushes": len(records),
        **{f"within_{t:.2f}": share for t, share in near.items()},
        "plan_seconds": {"median": statistics.median(plans), "max": max(plans)},
        "fidelity": table,
        "backed_up": back,
    }
    return lines, figures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=parse_seeds, default=parse_seeds("310-314"))
    parser.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", type=Path, help="keep the runs here (and reuse them)")
    parser.add_argument(
        "--push-goals",
        type=int,
        default=0,
        help="goals per object to push in every run with a pose domain (bench_push's)",
    )
    args = parser.parse_args()
    root = args.out or Path(tempfile.mkdtemp(prefix="bench-changed-"))
    names = list(dict.fromkeys(["default", *args.variants]))  # the default is the reference
    results = run_variants(names, args.seeds, root, args.workers)
    pushes = push_goals(results, args.push_goals, args.workers) if args.push_goals else {}
    first, last = args.seeds[0], args.seeds[-1]
    print(f"\n{len(args.seeds)} seeds ({first}-{last}), runs in {root}")
    kept = {}
    for name in names:
        text, figures = _summary(name, results[name], results["default"])
        if args.push_goals:
            lines, figures["pushes"] = _push_lines(pushes[name])
            text += "\n" + "\n".join(lines)
        print(text)
        kept[name] = figures
    path = keep_result("bench_changed", args.seeds, {"variants": kept})
    print(f"\nkept {path}")


def _summary(name: str, runs: list[Outcome], defaults: list[Outcome]) -> tuple[str, dict]:
    n = len(runs)
    counts: dict[str, int] = {}
    for run in runs:
        for law in run.accepted:
            counts[law] = counts.get(law, 0) + 1
    lines = [f"\n{name} ({', '.join(VARIANTS[name][0]) or 'the default config'})"]
    figures: dict = {"runs": n, "expectations": {}}
    for label, holds in VARIANTS[name][1].items():
        held = sum(holds(run, default) for run, default in zip(runs, defaults, strict=True))
        verdict = "met" if held >= math.ceil(0.8 * n) else "NOT MET"
        lines.append(f"  expected: {label}: {held}/{n} ({verdict})")
        figures["expectations"][label] = held
    push = sum(PUSH_LAW in run.accepted for run in runs)
    lines.append(f"  push law accepted: {push}/{n}")
    done = [ok for run in runs for ok in run.pushes.values()]
    lines.append(f"  push demos reached: {sum(done)}/{len(done)}")
    lines.append("  accepted: " + ", ".join(f"{law} {c}/{n}" for law, c in sorted(counts.items())))
    cells = sorted({run.cell for run in runs if run.cell is not None})
    lines.append(f"  pose domain cells: {', '.join(f'{c:g} m' for c in cells) or 'none'}")
    figures.update({"push_law": push, "demos": [sum(done), len(done)], "accepted": counts})
    return "\n".join(lines), figures


if __name__ == "__main__":
    main()
