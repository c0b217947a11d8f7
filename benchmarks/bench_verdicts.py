"""Sequential verdicts, simulated: how often a law below the bar is accepted, by rule.

Evaluation looks at a law's evidence every ``CHECK_EVERY`` (5) decisions and
stops the first time its F's interval clears the bar (0.8) on either side
(:func:`learner.evidence.judge`). Its intervals hold at one sample size, so
looking often inflates the error, and so do runs that come in streaks. This
script measures by how much, on synthetic evaluation episodes whose true F is
known, and sets beside it the rule with confidence sequences
(:mod:`learner.confseq`), which hold at every look.

The episodes: ``DECISIONS`` decisions (15 simulated minutes at the 0.7 s
step), the first look after ``EARLIEST`` (each of two objects' 60 s turn).
Each decision runs the law with chance ``RUN_SHARE`` (0.3; ``--run-share``:
the push law runs on about a tenth of its episode's decisions, 127 of 795 on
seed 0, and so reaches the cap with a third of the runs); a run's change happens
with chance P; a decision that does not run it sees the change with the
chance that makes recall R; here P = R = F. Streaks: each run's outcome
repeats the previous run's with chance ``rho``, else is drawn afresh (and
likewise the changes without a run), which keeps the shares and gives the
outcomes a lag-1 autocorrelation of ``rho``. Rules, each
:func:`learner.evidence.judge`'s stopping rule (at least 30 runs, judged at the
cap by the point estimates) on other intervals:

- ``today``: Wilson's and the delta method's fixed-sample 95 % intervals
  (``learner.intervals.IntervalRule("fixed", 0.05)``, evaluation's rule
  before confidence sequences);
- ``beta mixture``: the two-sided beta mixture's confidence sequences
  (:func:`learner.confseq.proportion`, F's from precision's and recall's at
  0.025 each);
- ``anytime``: the one-sided mixtures' confidence sequences at 0.05
  (``IntervalRule("anytime", 0.05)``, evaluation's default);
- ``today, two looks`` and ``anytime, two looks``: a law discarded by its
  first episode is judged again in a second, independent one, and is
  accepted if either accepts it, as evaluation's refinement does (here the
  second law is as good as the first, the worst case);
- ``anytime, two looks, strict``: the same, but the second look is not
  judged at the cap by its point estimates (``evaluate.refined_by_estimate
  = false``).

Per rule, true F and rho it prints the share accepted (decided, and at the
cap by the point estimates), the share of episodes in which the true F left
the interval at some look (coverage is one minus it), and the mean runs and
decisions to a verdict. The raw figures are kept in
``benchmarks/results/bench_verdicts-<time>.json``.

    .venv/bin/python benchmarks/bench_verdicts.py                 # 2000 episodes a case
    .venv/bin/python benchmarks/bench_verdicts.py --episodes 200 --rhos 0 0.5
    .venv/bin/python benchmarks/bench_verdicts.py --rules today "beta mixture" anytime

The default cases: rho 0 and 0.47 (the streaks measured on fresh seeds
510-519's evaluation episodes, ``bench_verdicts-20261224T120308Z.json``), true
F 0.70, 0.75, 0.80 and 0.85, and the rules but the beta mixture (measured
before, in that file); about 35 minutes on one core.

``--rho-from RUN`` measures the streaks of an evaluated run's own episodes
(:func:`measured_rho`) and adds the rho it finds to the cases.

    .venv/bin/python benchmarks/bench_verdicts.py --rho-from runs/default runs/seed-1
"""

from __future__ import annotations

import argparse
import functools
import math
import os
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from keep import keep_result

from learner import confseq
from learner.evidence import Counts, Interval, Judgement, Verdict, judge
from learner.intervals import IntervalRule

DECISIONS = round(15 * 60 / 0.7)
EARLIEST = round(2 * 60 / 0.7)
CHECK_EVERY = 5
RUN_SHARE = 0.3
BAR, MIN_APPLICABILITY, MIN_RUNS = 0.8, 0.05, 30


def episode(
    f: float, rho: float, rng: np.random.Generator, share: float = RUN_SHARE
) -> tuple[np.ndarray, ...]:
    """One synthetic episode's per-decision ``ran``, ``hit`` (ran, and the change
    happened) and ``changed`` (the change happened) (module docstring)."""
    ran = rng.random(DECISIONS) < share
    p = r = f
    # a change without a run: recall = q p / (q p + (1 - q) c)
    c = share * p * (1 - r) / (r * (1 - share))
    hit = _streaky(ran, p, rho, rng)
    stray = _streaky(~ran, c, rho, rng)
    return ran, hit, hit | stray


def _streaky(where: np.ndarray, chance: float, rho: float, rng: np.random.Generator) -> np.ndarray:
    """Outcomes at ``where``, each the previous one's with chance ``rho``, else fresh."""
    out = np.zeros(len(where), dtype=bool)
    index = np.flatnonzero(where)
    fresh = rng.random(len(index)) < chance
    keep = rng.random(len(index)) < rho
    values = np.empty(len(index), dtype=bool)
    last = False
    for k in range(len(index)):
        last = last if (k and keep[k]) else fresh[k]
        values[k] = last
    out[index] = values
    return out


RULES = {
    "today": IntervalRule("fixed", 0.05),
    "anytime": IntervalRule("anytime", 0.05),
}
"""The rules that are evaluation's own interval rules, by name (the others: ``judged``)."""
TWO_LOOKS = ", two looks"
STRICT = ", strict"


@functools.cache
def _proportion(successes: int, trials: int, alpha: float) -> Interval:
    return confseq.proportion(successes, trials, alpha)


@functools.cache
def _judge(
    rule: str, counts: Counts, at_cap: bool, by_estimate: bool
) -> tuple[Judgement | None, Interval]:
    """The judgement of ``counts`` under ``rule``, and the F interval it judged by."""
    if rule in RULES:
        found = RULES[rule].figures(counts)
        f, applicability = found["f_measure"], found["applicability"]
    else:  # the beta mixture's sequences
        c = counts
        precision = _proportion(c.hits, c.runs, 0.025)
        f = confseq.f_between(precision, _proportion(c.hits, c.changes, 0.025))
        applicability = _proportion(c.in_context, c.decisions, 0.05)
    found = judge(counts, BAR, MIN_APPLICABILITY, MIN_RUNS, at_cap, f, applicability, by_estimate)
    return found, f


def judged(rule: str, f_true: float, ran, hit, changed, by_estimate: bool = True) -> dict:
    """The verdict of one episode under ``rule``: accepted, decided, runs and decisions
    at the verdict, and whether the true F left the interval at some look."""
    runs_at, hits_at, changes_at = np.cumsum(ran), np.cumsum(hit), np.cumsum(changed)
    missed = False
    looks = range(EARLIEST, DECISIONS + 1, CHECK_EVERY)
    for n in looks:
        runs, hits, changes = int(runs_at[n - 1]), int(hits_at[n - 1]), int(changes_at[n - 1])
        counts = Counts(n, runs, runs, 0, hits, changes)
        found, f = _judge(rule, counts, n + CHECK_EVERY > DECISIONS, by_estimate)
        missed = missed or not (f.low <= f_true <= f.high)
        if found is not None:
            return {
                "accepted": found.verdict is Verdict.ACCEPTED,
                "decided": found.decided,
                "runs": runs,
                "decisions": n,
                "missed": missed,
            }
    raise AssertionError("the cap always judges")


def looked(
    rule: str, f_true: float, rho: float, rng: np.random.Generator, share: float = RUN_SHARE
) -> dict:
    """One law under ``rule``: one episode, or, for a rule with two looks, a second
    episode when the first discards it (accepted if either accepts; the runs and
    decisions are both episodes', the interval left if it was left in either)."""
    strict = rule.endswith(STRICT)
    looks_twice = rule.removesuffix(STRICT).endswith(TWO_LOOKS)
    base = rule.removesuffix(STRICT).removesuffix(TWO_LOOKS)
    first = judged(base, f_true, *episode(f_true, rho, rng, share))
    if not looks_twice or first["accepted"]:
        return first
    second = judged(base, f_true, *episode(f_true, rho, rng, share), by_estimate=not strict)
    return {
        "accepted": second["accepted"],
        "decided": second["decided"],
        "runs": first["runs"] + second["runs"],
        "decisions": first["decisions"] + second["decisions"],
        "missed": first["missed"] or second["missed"],
    }


def case(args: tuple[str, float, float, int, int, float]) -> dict:
    """One rule, true F and rho over ``episodes`` episodes of seed ``seed``."""
    rule, f_true, rho, episodes, seed, share = args
    rng = np.random.default_rng([seed, round(f_true * 100), round(rho * 100)])
    done = [looked(rule, f_true, rho, rng, share) for _ in range(episodes)]
    return {
        "rule": rule,
        "f": f_true,
        "rho": rho,
        "run_share": share,
        "episodes": episodes,
        "accepted": sum(d["accepted"] for d in done) / episodes,
        "accepted_decided": sum(d["accepted"] and d["decided"] for d in done) / episodes,
        "decided": sum(d["decided"] for d in done) / episodes,
        "left_interval": sum(d["missed"] for d in done) / episodes,
        "mean_runs": float(np.mean([d["runs"] for d in done])),
        "mean_decisions": float(np.mean([d["decisions"] for d in done])),
    }


def measured_rho(path: Path) -> dict:
    """The lag-1 autocorrelation of the runs' outcomes (the change happened or not, run
    after run) in the evaluation episodes of the run in ``path``: each law's episode run
    again from its streams, with every law of the run for the executive to call (the
    evaluation itself offers the laws evaluated before it), pooled over the laws with
    ten runs or more, each about its own mean (``across`` and ``within``: the pooled
    sums, for pooling over runs)."""
    from playpen.records import learned_config, read_laws
    from playpen.rundir import RunDir
    from playpen.stages.episode import law_episode
    from playpen.stages.judgement import run_outcomes

    run = RunDir(path)
    config = learned_config(run)
    laws = read_laws(run)
    grid, models = run.read_perception()
    across = within = 0.0
    per_law = {}
    for index, law in enumerate(laws):
        episode, _ = law_episode(config, laws, index, grid, models)
        found = run_outcomes(config, law, episode)
        if found is None or found.runs.sum() < 10:
            continue
        x = found.happened[found.runs].astype(float)
        x -= x.mean()
        lagged, spread = float(np.dot(x[:-1], x[1:])), float(np.dot(x, x))
        per_law[law.id] = {
            "runs": len(x),
            "rho": lagged / spread if spread else math.nan,
        }
        across += lagged
        within += spread
    return {
        "run": str(path),
        "rho": across / within if within else math.nan,
        "across": across,
        "within": within,
        "laws": per_law,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--fs", type=float, nargs="+", default=[0.70, 0.75, 0.80, 0.85])
    parser.add_argument("--rhos", type=float, nargs="+", default=[0.0, 0.47])
    parser.add_argument(
        "--rules",
        nargs="+",
        default=[
            "today",
            "anytime",
            "today, two looks",
            "anytime, two looks",
            "anytime, two looks, strict",
        ],
    )
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--run-share",
        type=float,
        default=RUN_SHARE,
        help="the share of decisions that run the law (the push law's is about 0.1)",
    )
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument(
        "--rho-from",
        type=Path,
        nargs="+",
        help="evaluated runs: measure their runs' streaks and add the pooled rho as a case",
    )
    args = parser.parse_args()
    recorded = None
    if args.rho_from:
        with ProcessPoolExecutor(max_workers=args.workers) as pool:
            each = list(pool.map(measured_rho, args.rho_from))
        for one in each:
            for law, row in one["laws"].items():
                print(
                    f"{one['run']}  {law:44s} {row['runs']:4d} runs, "
                    f"lag-1 autocorrelation {row['rho']:+.2f}"
                )
        within = sum(one["within"] for one in each)
        rho = sum(one["across"] for one in each) / within if within else math.nan
        recorded = {"rho": rho, "runs": each}
        print(f"pooled over {len(each)} runs: rho {rho:+.3f}\n")
        args.rhos = sorted({*args.rhos, round(max(rho, 0.0), 2)})
    jobs = [
        (rule, f, rho, args.episodes, args.seed, args.run_share)
        for rho in args.rhos
        for f in args.fs
        for rule in args.rules
    ]
    began = time.perf_counter()
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        rows = list(pool.map(case, jobs))
    wall = time.perf_counter() - began
    print(
        f"{args.episodes} episodes a case, looks every {CHECK_EVERY} decisions from "
        f"{EARLIEST} to {DECISIONS}, runs on {args.run_share:.0%} of decisions; wall {wall:.0f} s"
    )
    print(
        f"{'rho':>4} {'F':>5} {'rule':26} {'accepted':>9} {'decided':>8} {'left CI':>8} "
        f"{'runs':>6} {'decisions':>9}"
    )
    for row in rows:
        print(
            f"{row['rho']:4.2f} {row['f']:5.2f} {row['rule']:26} {row['accepted']:9.1%} "
            f"{row['accepted_decided']:8.1%} {row['left_interval']:8.1%} "
            f"{row['mean_runs']:6.0f} {row['mean_decisions']:9.0f}"
        )
    path = keep_result(
        "bench_verdicts",
        [args.seed],
        {
            "episodes": args.episodes,
            "check_every": CHECK_EVERY,
            "earliest": EARLIEST,
            "decisions": DECISIONS,
            "run_share": args.run_share,
            "wall_seconds": wall,
            "cases": rows,
            "recorded": recorded,
        },
    )
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
