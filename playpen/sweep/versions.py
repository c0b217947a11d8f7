"""The versions a sweep's workers must share with its client.

Every worker of a sweep runs the client's experiment on its own copy of the
code, so a run is the same on any worker only when the copies are the same:
the project (its version and a digest of its source files, which changes
with any edit the version number does not record) and the packages whose
behaviour the results depend on. :func:`versions` reads them in this
process; a sweep asks each worker for its own and :func:`mismatches` names
every package that differs, which the sweep refuses before it starts.
"""

from __future__ import annotations

import hashlib
import platform
from collections.abc import Mapping
from importlib import metadata
from pathlib import Path

__all__ = ["KEY_PACKAGES", "mismatches", "source_digest", "versions"]

KEY_PACKAGES = (
    "numpy",
    "scipy",
    "numba",
    "pybullet",
    "networkx",
    "unified-planning",
    "up-fast-downward",
    "up-pyperplan",
    "gymnasium",
    "dask",
    "distributed",
)
"""The packages a run's results or a sweep's transport depend on."""

_LAYERS = ("spec", "sim", "grounding", "learner", "planner", "agent", "playpen")


def source_digest(root: Path | None = None) -> str:
    """The first 12 hex digits of the SHA-256 of the project's Python files (paths
    and contents, in sorted order) under ``root`` (default: where this copy lives)."""
    here = root or Path(__file__).resolve().parents[2]
    digest = hashlib.sha256()
    for layer in _LAYERS:
        for path in sorted((here / layer).rglob("*.py")):
            digest.update(path.relative_to(here).as_posix().encode())
            digest.update(b"\0")
            digest.update(path.read_bytes())
    return digest.hexdigest()[:12]


def versions() -> dict[str, str]:
    """This process's Python, project and key packages' versions, by name."""
    from playpen import __version__

    found = {"python": platform.python_version(), "playpen": f"{__version__}+{source_digest()}"}
    for name in KEY_PACKAGES:
        try:
            found[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            found[name] = "not installed"
    return found


def mismatches(mine: Mapping[str, str], theirs: Mapping[str, str]) -> list[str]:
    """Each package whose version differs, as ``name theirs (here: mine)``."""
    return [
        f"{name} {theirs.get(name, 'not reported')} (here: {version})"
        for name, version in mine.items()
        if theirs.get(name) != version
    ]
