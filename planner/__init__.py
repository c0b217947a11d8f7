"""The planner: what the robot does with its laws.

``executive`` (back-chaining from a target law to a motor command),
``dependency`` (the graph of which law meets which law's context, drawn as
DOT, SVG and PNG), ``solve`` (Fast Downward or pyperplan under a timeout,
every plan validated), ``compile`` (the law domain: regions between the
laws' thresholds, a law an action), ``pose`` (the pose domain: the floor in
cells, the heading in sectors, moves, turns and pushes from the laws).
Imports only ``learner`` (the law types) and unified-planning.
"""
