"""The experiment's stages, each a function of the run folder and its config.

``explore`` (the babbling episodes), ``ground`` (the exploration's scans
become features; the grid and shape library are learned), ``learn`` (the
candidate laws), ``judgement`` and ``episode`` (a law's evaluation episode,
its counts and its refinement), ``evaluate`` (every law, each as soon as the
laws it may call are judged, in a process pool), ``push`` and ``demos``
(goal-directed pushes in a run), ``export`` (the PDDL files). The robot's
own loop in each is the ``agent`` layer's; :mod:`playpen.pipeline` runs the
stages in order.

May import the layers below the application and its base modules; never
the report, the pipeline or the command line.
"""
