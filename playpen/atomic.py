"""Writing a file all or nothing: the one atomic writer of the application.

The bytes go to a temporary file beside the target (a name no other writer
picks: the process and a random token), are flushed to the disk
(``os.fsync``), and the temporary file then replaces the target
(``os.replace``, atomic on one file system). An interrupted write leaves the
target as it was, never half a file, and no temporary file behind. Run files
(:meth:`playpen.rundir.RunDir.write_atomic`), a sweep's result files and the
push demos' animations are written through it.
"""

from __future__ import annotations

import os
import secrets
from collections.abc import Callable
from pathlib import Path
from typing import IO

__all__ = ["TEMPORARY_SUFFIX", "write_atomic", "write_text"]

TEMPORARY_SUFFIX = ".tmp"
"""How a temporary file's name ends (a reader of a folder leaves such files alone)."""


def write_atomic(path: Path, write: Callable[[IO[bytes]], None]) -> Path:
    """Write ``path`` through ``write(stream)`` (a binary stream), all or nothing."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.{secrets.token_hex(4)}{TEMPORARY_SUFFIX}")
    try:
        with open(tmp, "xb") as stream:
            write(stream)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def write_text(path: Path, text: str) -> Path:
    """Write ``text`` to ``path`` as UTF-8, all or nothing."""
    return write_atomic(path, lambda stream: stream.write(text.encode("utf-8")))
