"""The command line's entry point (``playpen``, ``python -m playpen``).

:mod:`playpen.cli` imports only the config and its own words, so the entry
point imports it at once: ``--help``, ``config`` and a malformed option
answer within a fifth of a second (``benchmarks/bench_startup.py``). A
command that opens the pool starts the pool's fork server before it imports
the stages (:func:`playpen.cli._pipeline`), so that the server's imports
run on the other core beside this process's own.
"""

from __future__ import annotations

import sys

__all__ = ["main"]


def main(argv: list[str] | None = None) -> None:
    """``playpen``: the command line."""
    from playpen.cli import main as commands

    commands(sys.argv[1:] if argv is None else argv)
