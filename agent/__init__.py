"""The robot as it lives in the world: one body, one law runner, the policies over them.

A :class:`~agent.body.Body` is a simulated world, the robot's online
perception (the background grid and shape library it learned) and, when
there is one, the experimenter who tends the playpen: one call senses a
frame (what the robot perceives, and apart from it the truth kept for
records), one acts (a command held for one frame, the physics stepped, the
experimenter tending). The :class:`~agent.runner.LawRunner` decides a command
every learner step through the back-chaining executive and holds it.
:mod:`agent.loop` is the one place a frame is sensed, decided on, acted on
and recorded: exploration (:mod:`agent.explore`) and evaluation episodes
(:mod:`agent.evaluation`) are policies and recorders over its
:func:`~agent.loop.run`, and two Gymnasium environments step through its
single-frame form (:func:`~agent.loop.advance`): the bare playpen
(:mod:`agent.env`) and the push task (:mod:`agent.pushenv`),
goal-conditioned, on which the push's planner-and-laws agent
(:class:`agent.pushagent.PushAgent`) is one policy among any.

Layer rule: ``agent`` may import ``sim``, ``grounding``, ``learner`` and
``planner``; nothing below imports it, and it imports nothing of the
application (``playpen``).
"""
