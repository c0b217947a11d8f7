"""pybullet, imported without the build-time banner it prints on stderr.

pybullet's C module writes "pybullet build time: ..." to file descriptor 2
when it is first imported; that line would stand before every error message
of the command line. Importing it here, with fd 2 pointed at /dev/null for the
moment of the import, keeps stderr for our own messages. All of ``sim`` takes
pybullet from this module.
"""

from __future__ import annotations

import os
import sys
from types import ModuleType

__all__ = ["pb"]


def _import_quietly() -> ModuleType:
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    sys.stderr.flush()
    saved = os.dup(2)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        import pybullet
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)
    return pybullet


pb = _import_quietly()
