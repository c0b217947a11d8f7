"""Sweeps: many runs of the experiment, on this machine or a Dask cluster.

``playpen sweep`` runs every (variant, seed) of a sweep as an independent
run folder made by the pipeline of ``playpen run``, on Dask distributed
(:mod:`playpen.sweep.engine`), and gathers each run's small result
(:mod:`playpen.sweep.results`) into ``sweep.json``, ``sweep.csv`` and
``sweep.html`` (:mod:`playpen.sweep.page`). What a sweep runs is described
in :mod:`playpen.sweep.spec`; what its workers must share with the client,
in :mod:`playpen.sweep.versions`.
"""

from playpen.sweep.engine import SweepOutcome, run_sweep
from playpen.sweep.results import LawResult, RunResult, read_results
from playpen.sweep.spec import RunTask, SweepSpec, Variant, parse_grid, parse_seeds, parse_stages

__all__ = [
    "LawResult",
    "RunResult",
    "RunTask",
    "SweepOutcome",
    "SweepSpec",
    "Variant",
    "parse_grid",
    "parse_seeds",
    "parse_stages",
    "read_results",
    "run_sweep",
]
