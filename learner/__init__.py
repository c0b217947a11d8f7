"""The learner: control laws mined from a trace of named features and motors.

Imports nothing else of Playpen's, so it could mine any such trace:
``trace`` (the input type), ``deltas`` (changes over the learner's time
step), ``thresholds`` (significant change from the smoothed histogram's
valley or the two-sigma fallback; eps' against the law of unrelated
directions), ``labels`` (up, down, direction), ``conjunction`` (the greedy,
vectorised search for the context and result atoms), ``laws`` (the law type
and its JSON form), ``mine`` (candidate laws from a trace).
"""
