"""The learner: control laws mined from a trace of named features and motors.

Imports nothing else of Playpen's, so it could mine any such trace:
``trace`` (the input type), ``step`` (the learner's time step, chosen from
the trace), ``steprecord`` (that choice and its evidence, as data), ``deltas`` (changes over that
step, and which features were lost over it), ``thresholds`` (significant
change from the smoothed histogram's valley or the two-sigma fallback; eps'
against the law of unrelated directions), ``labels`` (up, down, direction),
``conjunction`` (the greedy, vectorised search for the context and result
atoms), ``edges`` (context bounds moved inward until they hold at their
edge), ``laws`` (the law type and its JSON form), ``mine`` (candidate laws
from a trace; one law learned again), ``evidence`` (a law's counts when run,
their fixed-sample intervals, and the sequential stopping rule), ``confseq``
(confidence sequences, which hold at every look), ``intervals`` (which of
the two judges a law).

Layer rule: imports nothing of Playpen's but ``spec``; ``planner``, ``agent`` and
``playpen`` import it.
"""
