"""The learner: control laws mined from a trace of named features and motors (issue 4).

Imports nothing else of Playpen's, so it could mine any such trace.
"""
