"""The push task of an evaluated run as a Gymnasium environment, and its agents.

Importing this module registers ``playpen/Push-v0``::

    import gymnasium
    import playpen.envs  # registers playpen/Push-v0
    env = gymnasium.make("playpen/Push-v0", run="runs/default", object_name="bin")
    # or, without the import: gymnasium.make("playpen.envs:playpen/Push-v0", run=...)

The environment (:class:`agent.pushenv.PushEnv`) is the run's body with the
perception it learned (its background grid and shape library), so what the
robot observes is what it perceives; episode ``k`` (``reset(seed=k)``)
draws from push ``k``'s random streams of the run's seed, the streams
``playpen push --index k`` draws from. ``tolerance`` is success's and the
reward's threshold (default 5 cm, as Fetch's push), ``max_seconds`` the
episode's length (default: how long the run's pushes may last, ``plan.max_seconds``
if fixed, else as its pose domain sizes it from the laws' measured rates).

:func:`planner_agent` is the robot's own agent on it: the run's accepted
laws, planned in its pose domain (or, ``greedy=True``, the paper's
executive alone). Any other policy, a function from an observation and its
info to an action, runs in the same loop (:func:`agent.push.run_episode`),
and ``benchmarks/bench_push.py --policy`` puts one on the benchmark's goals.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import gymnasium

from agent.body import Perception
from agent.pushagent import PushAgent
from agent.pushenv import JUDGED_AT, PushEnv, push_streams
from planner.pose import UNSIZED_SECONDS, PoseDomain
from playpen.config import Config, apply_overrides
from playpen.errors import BadInput
from playpen.records import learned_config
from playpen.run_laws import accepted_laws
from playpen.rundir import RunDir
from playpen.stages.push import run_pose_domain

__all__ = ["ENV_ID", "RunPushEnv", "make_push_env", "planner_agent"]

ENV_ID = "playpen/Push-v0"


class RunPushEnv(PushEnv):
    """:class:`~agent.pushenv.PushEnv` made from a run, which it keeps (``run``), with the
    run's pose domain when it was compiled to time the episodes (``domain``, else None:
    :func:`planner_agent` compiles it)."""

    def __init__(
        self,
        run: RunDir,
        overrides: tuple[str, ...] = (),
        domain: PoseDomain | None = None,
        **kwargs,
    ) -> None:
        super().__init__(**kwargs)
        self.run = run
        self.overrides = overrides
        self.domain = domain


def make_push_env(
    run: str | Path = "runs/default",
    object_name: str = "bin",
    tolerance: float = JUDGED_AT[0],
    max_seconds: float | None = None,
    render_mode: str | None = None,
    overrides: Sequence[str] = (),
) -> RunPushEnv:
    """The push task of the evaluated ``run`` (module docstring); ``overrides``: config
    changes (``key=value``, as ``--set``) for the episodes, the laws staying the run's."""
    folder = RunDir(Path(run))
    config = apply_overrides(learned_config(folder), list(overrides))
    grid, models = folder.read_perception()
    domain = None
    if max_seconds is None:
        max_seconds = config.plan.max_seconds
        if max_seconds <= 0:  # sized: by the run's pose domain, if it has one
            domain = _pose_domain(folder, config)
            max_seconds = UNSIZED_SECONDS if domain is None else domain.seconds(0.0)
    return RunPushEnv(
        folder,
        domain=domain,
        spec=config.body,
        perception=Perception(grid, tuple(models), config.grounding),
        object_name=object_name,
        streams=push_streams(config.seed),
        max_seconds=max_seconds,
        tolerance=tolerance,
        render_mode=render_mode,
        overrides=tuple(overrides),
    )


def _pose_domain(run: RunDir, config: Config) -> PoseDomain | None:
    """The run's pose domain, or None for a run that has none."""
    try:
        return run_pose_domain(run, config, accepted_laws(run))
    except BadInput:
        return None


def planner_agent(env: gymnasium.Env, greedy: bool = False) -> PushAgent:
    """The planner-and-laws agent of the run ``env`` was made from (by
    :func:`make_push_env`, or ``gymnasium.make``), drawing its random commands from
    each episode's push stream; ``greedy``: the paper's executive alone."""
    push_env = env.unwrapped
    if not isinstance(push_env, RunPushEnv):
        raise TypeError(f"env: expected one made from a run (make_push_env), got {push_env!r}")
    folder = push_env.run
    config = apply_overrides(learned_config(folder), list(push_env.overrides))
    laws = accepted_laws(folder)
    domain = push_env.domain or run_pose_domain(folder, config, laws)
    streams = push_env.streams
    decide_every, _ = config.learn.frames(config.rate_hz)
    return PushAgent(
        laws,
        domain,
        config.plan,
        config.explore.motor_commands,
        decide_every,
        config.rate_hz,
        config.laser,
        lambda episode: streams(episode).choice,
        config.plan.chaining,
        greedy,
        push_env.perception.spreads,
    )


if ENV_ID not in gymnasium.registry:
    gymnasium.register(ENV_ID, entry_point=make_push_env, disable_env_checker=True)
