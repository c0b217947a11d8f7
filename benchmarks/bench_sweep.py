"""A sweep on Dask against the same runs through the process pool: time, and the same results.

The baseline runs each seed in turn with ``playpen run``'s pipeline and its
process pool (``workers`` processes sharing each run's episodes); the sweep
runs the same seeds with ``playpen sweep``'s engine (a ``LocalCluster`` of
``workers`` single-threaded processes, a whole run each). Both start from
nothing, on the same machine, one after the other. Prints both wall times,
their ratio (aim, issue 17: the sweep at most 1.10 x the pool) and whether
every run's result files are byte for byte the same in both
(``playpen.fingerprints``). The raw figures are kept in
``benchmarks/results/bench_sweep-<time>.json``.

    .venv/bin/python benchmarks/bench_sweep.py                  # 10 seeds, ~20 min
    .venv/bin/python benchmarks/bench_sweep.py --seeds 200-201 --set explore.episodes=2
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from keep import keep_result

from playpen.config import Config, apply_overrides, replace
from playpen.fingerprints import fingerprints
from playpen.pipeline import run_pipeline
from playpen.sweep import SweepSpec, Variant, parse_seeds, parse_stages, run_sweep


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=parse_seeds, default=parse_seeds("200-209"))
    parser.add_argument(
        "--stages", type=parse_stages, default=parse_stages("explore,learn,evaluate")
    )
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    parser.add_argument("--out", type=Path, help="keep the runs here (default: a temp folder)")
    args = parser.parse_args()
    root = args.out or Path(tempfile.mkdtemp(prefix="bench-sweep-"))
    base = apply_overrides(Config(), args.overrides)
    began = time.perf_counter()
    done_at = {}
    for seed in args.seeds:
        run_pipeline(
            root / "pool" / f"seed-{seed}",
            replace(base, seed=seed),
            args.workers,
            stages=args.stages,
        )
        done_at[str(seed)] = time.perf_counter() - began
        print(f"pool: seed {seed} done at {done_at[str(seed)]:.0f} s", flush=True)
    pool = time.perf_counter() - began
    spec = SweepSpec(base, (Variant("default"),), args.seeds, args.stages)
    outcome = run_sweep(spec, root / "sweep", workers=args.workers)
    sweep = outcome.seconds
    same = sum(
        fingerprints(root / "pool" / f"seed-{seed}")
        == fingerprints(root / "sweep" / "runs" / "default" / f"seed-{seed}")
        for seed in args.seeds
    )
    n = len(args.seeds)
    held = sum(r.all_findings for r in outcome.results)
    print(
        f"\n{n} seeds ({', '.join(map(str, args.seeds))}), stages {', '.join(args.stages)}, "
        f"{args.workers} workers; runs in {root}"
    )
    print(f"process pool, run after run: {pool:7.1f} s")
    print(f"playpen sweep (Dask):        {sweep:7.1f} s   ratio {sweep / pool:.3f} (aim <= 1.10)")
    print(f"runs with the same result files in both: {same}/{n}")
    print(f"all findings held: {held}/{n}; failed runs: {len(outcome.failed)}")
    figures = {
        "runs": n,
        "stages": list(args.stages),
        "workers": args.workers,
        "overrides": args.overrides,
        "out": str(root),
        "pool_done_at_seconds": done_at,
        "pool_seconds": pool,
        "sweep_seconds": sweep,
        "ratio": sweep / pool,
        "same_result_files": same,
        "all_findings_held": held,
        "failed_runs": len(outcome.failed),
    }
    path = keep_result("bench_sweep", args.seeds, figures)
    print(f"\nkept {path}")


if __name__ == "__main__":
    main()
