"""Curious babbling against random babbling: the paper's findings against minutes of babbling.

Runs the paper's protocol (4 exploration episodes, each law judged once by
the paper's evaluation, no refinement) on every seed, for each babbling
policy (``explore.policy``: ``random``, the paper's, and ``curious``,
:mod:`agent.curiosity`) and each episode length in ``--minutes`` (default
1.25, 2.5 and 5: 5, 10 and 20 simulated minutes of babbling in all; 20 is
the paper's budget). Prints, for each policy and budget, the seeds on which
all the paper's findings held (and the push law was accepted), keeps the raw
result, and with ``--png`` draws the learning curve: findings held against
simulated minutes of babbling, one line a policy, with each point's 95 %
Wilson interval. ``--with RESULT.json`` adds the curves of an earlier kept
result on the same seeds (e.g. random babbling, run once) for the policies
not run now, to the table, the picture and the kept result.

Aims (issue 38): curious babbling holds all the findings on at least 9 of 10
fresh seeds at the paper's budget (4 x 5 min), and on at least 7 of 10 at
half of it (4 x 2.5 min). Random babbling held them on 8 of 10 (500-509) and
3 of 10 (520-529).

    .venv/bin/python benchmarks/bench_curiosity.py --seeds 570-579 \\
        --png docs/images/curiosity-curve.png
"""

from __future__ import annotations

import argparse
import json
import math
import os
import tempfile
from pathlib import Path

from keep import keep_result

from playpen.config import Config, apply_overrides
from playpen.report.findings import PUSH
from playpen.sweep import SweepSpec, Variant, parse_seeds, run_sweep

PROTOCOL = ("explore.episodes=4", "evaluate.protocol=paper")
"""The paper's protocol: four episodes of babbling, each law judged once, no refinement."""
POLICIES = ("random", "curious")
STAGES = ("explore", "learn", "evaluate")
PAPER_MINUTES = 5.0
"""An episode's length in the paper's budget (4 x 5 simulated minutes)."""


def variant(policy: str, minutes: float) -> Variant:
    """The sweep's variant for one policy at one episode length."""
    overrides = (*PROTOCOL, f"explore.policy={policy}", f"explore.minutes={minutes:g}")
    return Variant(f"{policy}-{minutes:g}", overrides)


def mined(law) -> bool:
    """Whether the learner mined the paper's push law with its contact bound (``min-distance
    <= d`` in its context), before evaluation judged it."""
    return law is not None and any(f == "min-distance" and op == "<=" for f, op, _ in law.context)


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """The 95 % Wilson interval of k successes in n."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def draw(curve: dict[str, list[dict]], seeds: int, png: Path) -> None:
    """The learning curve, two panels against minutes of babbling: the seeds on which all
    the findings held, and those on which the learner mined the contact push law (before
    evaluation judged it) and on which evaluation accepted it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.0), dpi=120, sharey=True)
    panels = (
        (axes[0], (("all", "-", ""),), "all the paper's findings held"),
        (axes[1], (("push_mined", "--", " mined"), ("push", "-", " accepted")), "the push law"),
    )
    for ax, keys, title in panels:
        pairs = zip(curve.items(), ("C7", "C0"), (-0.15, 0.15), strict=False)
        for (policy, points), colour, shift in pairs:
            x = [p["babbling_minutes"] + shift for p in points]  # apart, to see both bars
            for key, style, words in keys:
                if not all(key in p for p in points):
                    continue
                k = [p[key] for p in points]
                n = [p["seeds"] for p in points]
                bounds = [wilson(a, b) for a, b in zip(k, n, strict=True)]
                y = [a / b for a, b in zip(k, n, strict=True)]
                errors = [
                    [v - lo for v, (lo, _) in zip(y, bounds, strict=True)],
                    [hi - v for v, (_, hi) in zip(y, bounds, strict=True)],
                ]
                ax.errorbar(
                    x,
                    y,
                    yerr=errors,
                    marker="o",
                    capsize=3,
                    color=colour,
                    linestyle=style,
                    label=f"{policy}{words}",
                )
        ax.axvline(4 * PAPER_MINUTES, color="0.6", linestyle=":", linewidth=1)
        ax.set_xlabel("simulated minutes of babbling (4 episodes)")
        ax.set_title(title, fontsize=10)
        ax.set_ylim(-0.02, 1.05)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
    axes[0].set_ylabel(f"share of {seeds} seeds (95 % Wilson interval)")
    fig.suptitle(
        "The paper's protocol (each law judged once): random against curious babbling; "
        "dotted: the paper's 20 minutes",
        fontsize=10,
    )
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=parse_seeds, required=True, help="e.g. 570-579")
    parser.add_argument("--minutes", type=float, nargs="+", default=[1.25, 2.5, 5.0])
    parser.add_argument("--policies", nargs="+", default=list(POLICIES), choices=POLICIES)
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    parser.add_argument("--out", type=Path, help="keep the runs here (default: a temp folder)")
    parser.add_argument("--png", type=Path, help="draw the learning curve here")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--with", dest="earlier", type=Path, action="append", default=[])
    args = parser.parse_args()
    seeds = tuple(args.seeds)
    earlier = {}
    for path in args.earlier:
        kept = json.loads(path.read_text())
        if tuple(kept["seeds"]) != seeds:
            parser.error(f"--with {path}: expected seeds {seeds[0]}-{seeds[-1]}, it has others")
        for policy, points in kept["figures"]["curve"].items():
            if policy not in args.policies:
                earlier[policy] = points
    variants = tuple(variant(p, m) for p in args.policies for m in args.minutes)
    base = apply_overrides(Config(), args.overrides)
    root = args.out or Path(tempfile.mkdtemp(prefix="playpen-curiosity-"))
    outcome = run_sweep(SweepSpec(base, variants, seeds, STAGES), root, workers=args.workers)
    by_variant: dict[str, list] = {}
    for result in outcome.results:
        by_variant.setdefault(result.variant, []).append(result)
    curve: dict[str, list[dict]] = dict(earlier)
    for policy, points in earlier.items():
        for point in points:
            held = f"{point['all']} / {point['seeds']}"
            print(f"{policy} {point['babbling_minutes']:.1f} m (kept): {held}")
    print(
        f"{'policy':>8s} {'babbling':>9s} {'all findings':>13s} {'push accepted':>14s}"
        f" {'push mined':>11s}"
    )
    for policy in args.policies:
        for minutes in args.minutes:
            results = by_variant[variant(policy, minutes).name]
            runs = []
            for r in sorted(results, key=lambda r: r.seed):
                laws = {law.id: law for law in r.laws}
                failed = [f for f, ok in r.findings.items() if not ok] if r.ok else ["run failed"]
                push_law = laws.get(PUSH)
                runs.append(
                    {
                        "seed": r.seed,
                        "failed": failed,
                        "push": push_law.verdict if push_law else "not learned",
                        "push_mined": mined(push_law),
                        "push_f": push_law.f if push_law else None,
                        "times": dict(r.times),
                    }
                )
            held = sum(not run["failed"] for run in runs)
            push = sum(run["push"] == "accepted" for run in runs)
            learned = sum(run["push_mined"] for run in runs)
            point = {
                "minutes_per_episode": minutes,
                "babbling_minutes": 4 * minutes,
                "seeds": len(runs),
                "all": held,
                "push": push,
                "push_mined": learned,
                "wilson": wilson(held, len(runs)),
                "runs": runs,
            }
            curve.setdefault(policy, []).append(point)
            print(
                f"{policy:>8s} {4 * minutes:7.1f} m {held:>7d} / {len(runs):<3d}"
                f" {push:>8d} / {len(runs):<3d} {learned:>5d} / {len(runs):<3d}",
                flush=True,
            )
    aims = {"curious at the paper's budget": (PAPER_MINUTES, 9), "curious at half": (2.5, 7)}
    verdicts = {}
    for label, (minutes, need) in aims.items():
        points = [p for p in curve.get("curious", []) if p["minutes_per_episode"] == minutes]
        if points:
            met = points[0]["all"] >= need * points[0]["seeds"] / 10
            verdicts[label] = {"held": points[0]["all"], "seeds": points[0]["seeds"], "met": met}
            state = "met" if met else "not met"
            print(
                f"{label}: {points[0]['all']} of {points[0]['seeds']} (aim {need} of 10): {state}"
            )
    if args.png:
        draw(curve, len(seeds), args.png)
        print(f"learning curve: {args.png}")
    figures = {
        "curve": curve,
        "aims": verdicts,
        "overrides": args.overrides,
        "with": [str(path) for path in args.earlier],
        "workers": args.workers,
        "wall_seconds": outcome.seconds,
        "out": str(root),
    }
    print(f"kept {keep_result('bench_curiosity', seeds, figures)}")


if __name__ == "__main__":
    main()
