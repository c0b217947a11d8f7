"""The planner: what the robot does with its laws.

``executive`` (back-chaining from a target law to a motor command),
``dependency`` (the graph of which law meets which law's context, drawn as
DOT, SVG and PNG), ``solve`` (Fast Downward or pyperplan under a timeout,
every plan validated), ``compile`` (the law domain: regions between the
laws' thresholds, a law an action), ``lattice`` (the pose domain's cells,
sectors and states, and the ids of the laws it needs), ``pose`` (the pose
domain: moves, turns and pushes from the laws), ``engines`` (the planners'
names).

Layer rule: imports only ``learner`` (the law types) and unified-planning;
the ``agent`` and ``playpen`` layers above import it.
"""
