"""The planner: what the robot does with its laws.

``executive`` (back-chaining from a target law to a motor command),
``dependency`` (the graph of which law meets which law's context, drawn as
DOT, SVG and PNG), ``solve`` (Fast Downward or pyperplan under a timeout,
every plan validated), ``compile`` (the law domain: regions between the
laws' thresholds, a law an action), ``lattice`` (the pose domain's cells,
sectors and states, and the ids of the laws it needs), ``pose`` (the pose
domain: moves, turns and pushes from the laws; ``pose_laws`` finds and
checks the laws it needs), ``engines`` (the planners'
names), ``facts`` (a problem handed on as its true facts), ``writing``
(a problem as PDDL, the same text in every process), ``replan`` (a
push's task grounded once, by ``sas`` or Fast Downward's translator in
``downward``, and searched from every replan; each plan checked by
``replay``).

Layer rule: imports only ``learner`` (the law types), unified-planning and
Fast Downward (its translator and search binary, as unified-planning's
Fast Downward installs them); the ``agent`` and ``playpen`` layers above
import it.
"""
