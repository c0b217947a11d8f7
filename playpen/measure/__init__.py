"""What only tests and benchmarks use: the simulator's truth about the objects
(``truth``) and grounding's accuracy against it (``accuracy``).

The robot never reads these: they judge what it perceived. No module of the
application imports them.
"""
