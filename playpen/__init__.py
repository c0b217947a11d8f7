"""Playpen, the application: config, episode loop, run folder and CLI.

This is the only package that wires the layers together (``sim``,
``grounding``, ``learner``, ``planner``); see ``docs/architecture.md``.
"""

__version__ = "0.1.0"
