"""Grounding: objects and perceptual features from raw laser scans (issue 3).

Takes plain arrays (ranges, ray angles, robot pose) and imports nothing else
of Playpen's, so it could run on a log from a real robot.
"""
