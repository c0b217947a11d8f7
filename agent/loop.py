"""The robot's one frame loop: sense a frame, let a policy decide, act, record.

Every kind of episode the robot lives through runs here. :func:`run` drives a
:class:`~agent.body.Body` for a number of frames: before each frame the
policy may end the episode (an evaluation whose evidence has decided) or
change the scene (the experimenter's objects taking turns); then the body
senses, the policy decides a command from what was sensed, the body acts it
out for one frame, and the recorder keeps the frame. Exploration (the
babbling policy, :mod:`agent.explore`) and evaluation episodes (the law under
test, :mod:`agent.evaluation`) are policies and recorders over it.

:func:`advance` is the same frame in the form a Gymnasium step needs, where
the command comes from outside: act it out, then sense
(:class:`agent.env.PlaypenEnv`, :class:`agent.pushenv.PushEnv`). A push's
agent is a policy over that environment (:func:`agent.push.run_episode`).

Either way :func:`act` is where a command is acted out, and notes the fault
that struck while it was held.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

from agent.body import Body, Sensed
from sim.specs import FAULT_KINDS
from sim.types import Command

__all__ = ["FramePolicy", "Recorder", "act", "advance", "run"]


class FramePolicy(Protocol):
    """What decides an episode's commands, frame by frame."""

    def begin(self, frame: int) -> bool:
        """Before frame ``frame`` is sensed: whether the episode goes on (it may change
        the scene first)."""
        ...

    def decide(self, frame: int, sensed: Sensed) -> Command:
        """The command for frame ``frame``, from what was sensed in it."""
        ...


class Recorder(Protocol):
    """What keeps an episode's frames."""

    def record(self, frame: int, sensed: Sensed, command: Command, struck: int) -> None:
        """Keep frame ``frame``: what was sensed, the command then held, and the fault
        that struck while it was (0, or 1 + its index in :data:`sim.specs.FAULT_KINDS`)."""
        ...


def act(body: Body, command: Command) -> int:
    """Hold ``command`` on ``body`` for one frame; the fault that struck meanwhile (0, or
    1 + its index in :data:`sim.specs.FAULT_KINDS`)."""
    events = len(body.faults.events)
    body.act(command)
    if len(body.faults.events) > events:
        return 1 + FAULT_KINDS.index(body.faults.events[events].kind)
    return 0


def run(
    body: Body,
    policy: FramePolicy,
    recorder: Recorder,
    frames: int,
    progress: Callable[[int], None] | None = None,
    report_every: int = 100,
) -> int:
    """Run ``policy`` on ``body`` for at most ``frames`` frames, ``recorder`` keeping each;
    the frames run. ``progress`` is told of every ``report_every`` frames done, and of
    the rest at the end."""
    done = 0
    for frame in range(frames):
        if not policy.begin(frame):
            break
        sensed = body.sense()
        command = policy.decide(frame, sensed)
        struck = act(body, command)
        recorder.record(frame, sensed, command, struck)
        done = frame + 1
        if progress is not None and done % report_every == 0:
            progress(report_every)
    if progress is not None and done % report_every:
        progress(done % report_every)
    return done


def advance(body: Body, command: Command) -> Sensed:
    """One frame of an environment's step: hold ``command``, then sense the next frame."""
    act(body, command)
    return body.sense()
