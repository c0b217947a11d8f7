"""The command line's entry point: the pool's fork server first, then the commands.

Importing the commands (:mod:`playpen.cli`: the stages, pybullet, numba's
registration, unified-planning, matplotlib) takes this process two seconds
or more, and a worker of the pool the same again. So before that import, a
command that will run a pool starts the fork server (:func:`playpen.pool.start_server`),
whose imports then run on the other core beside this process's own; the
pool's workers are forked from it ready to work. Nothing else is imported
here, and a command that runs no pool (or one worker) starts nothing.
"""

from __future__ import annotations

import sys

from playpen.pool import start_server

__all__ = ["main", "runs_a_pool"]

POOL_COMMANDS = frozenset({"run", "explore", "evaluate"})
"""The commands that open the pool (``--workers`` other than 1)."""


def runs_a_pool(args: list[str]) -> bool:
    """Whether the command line ``args`` (without the program) will open the pool."""
    words = [arg for arg in args if not arg.startswith("-")]
    if not words or words[0] not in POOL_COMMANDS or "--help" in args:
        return False
    for i, arg in enumerate(args):
        value = args[i + 1] if arg == "--workers" and i + 1 < len(args) else None
        if arg.startswith("--workers="):
            value = arg.partition("=")[2]
        if value is not None:
            return value.strip() != "1"
    return True


def main(argv: list[str] | None = None) -> None:
    """``playpen``: start the fork server if the command runs a pool, then the command."""
    args = sys.argv[1:] if argv is None else argv
    if runs_a_pool(args):
        start_server()
    from playpen.cli import main as commands  # after the server: see the module docstring

    commands(args)
