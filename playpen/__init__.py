"""Playpen, the application: the experiment's config, its stages and their pipeline,
the run folder, the report and the command line.

Layer rule: ``playpen`` may import every layer below it (``spec``, ``sim``,
``grounding``, ``learner``, ``planner``, ``agent``); nothing imports it.
Inside, it imports downwards too: the base modules (``config``, ``errors``,
``rundir``, ``records``, ``verdicts``, ``pool``, ``timings``, ``progress``)
import no stage; ``stages`` (explore, ground, learn, evaluate, push, demos,
export) import no report; ``report`` imports no pipeline; ``pipeline`` runs
the stages in order and ``cli`` only parses and prints, importing a stage
only when a command runs it (and starting the pool's fork server first);
``launch`` is the entry point. ``measure`` (the
simulator's truth and grounding's accuracy) is for tests and benchmarks
only. See ``docs/architecture.md``.
"""

__version__ = "0.1.0"
