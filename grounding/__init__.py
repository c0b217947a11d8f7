"""Grounding: objects and perceptual features from raw laser scans.

Takes plain arrays (ranges, ray angles, robot poses, times) and imports
nothing else of Playpen's, so it could run on a log from a real robot.

- ``scans``: checks and the treatment of NaN, inf and max-range returns
- ``occupancy``: the static background, space seen vacant
- ``segment``: the object image, non-static returns grouped by range continuity
- ``tracking``: one identity per object across frames
- ``icp``, ``shapes``, ``library``: shape models, learned by scan registration,
  and recognition
- ``grounder``: frame by frame (``Grounder``), online or from a record
- ``following``: every shape model followed along a track, the class and the
  pinned pose read from them (``ModelFollower``, the grounder's)
- ``batch``: a whole trace: the grid and library learned from it, then every
  frame grounded (``learn_perception``, ``ground_frames``, ``ground_trace``)
- ``store``: the grid and library as plain arrays, for acting later
- ``features``: the feature names and dimensions (names are API)

Layer rule: imports nothing of Playpen's but ``spec``; ``agent`` (online perception) and
``playpen`` (the batch stage) import it.
"""
