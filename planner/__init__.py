"""The planner: dependency graph, back-chaining executive and PDDL bridge (issues 5, 6).

Imports only ``learner`` (the law types).
"""
