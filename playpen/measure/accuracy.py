"""How well grounding matches the simulator's ground truth (tests and benchmarks only).

Each figure is computed on the frames where it is defined by the truth:
image features on frames where the object truly shows at least
``min_rays`` rays; recognition on frames with at least ``recognition_rays``,
after mapping each learned class to the object it most often is (classes are
the robot's own, unnamed; the mapping only names them for scoring). A shape
model's frame is the robot's own too, so heading errors are taken after
removing each class's mean offset from the true heading, and modulo the
shape's symmetry (a rectangle looks the same turned by 180 degrees).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from playpen.config import Config
from playpen.measure.truth import object_truth
from sim.specs import BoxSpec

__all__ = ["GroundingAccuracy", "grounding_accuracy"]


@dataclass(frozen=True)
class GroundingAccuracy:
    """Error statistics of one grounded trace."""

    frames: int
    frames_in_view: int
    mean_index_median_deg: float
    mean_index_p95_deg: float
    mean_index_within_2deg: float
    min_distance_median_m: float
    min_distance_p95_m: float
    min_distance_within_2cm: float
    position_median_m: dict[str, float]
    position_p90_m: dict[str, float]
    still_jump_p99_m: dict[str, float]
    heading_median_deg: dict[str, float]
    failure_rate: dict[str, float]
    recognition: float
    classes: int
    features_out_of_view: int
    hand_moves_joined: int


def _class_map(object_class: np.ndarray, object_id: np.ndarray) -> dict[int, int]:
    mapping = {}
    for cls in np.unique(object_class[object_class >= 0]):
        ids = object_id[(object_class == cls) & (object_id >= 0)]
        if ids.size:
            mapping[int(cls)] = int(np.bincount(ids).argmax())
    return mapping


def _hand_moves_joined(track: np.ndarray, hand_moved: np.ndarray, episode: np.ndarray) -> int:
    """Tracks that continue across a hand move (the sighting before it and after it)."""
    joined = 0
    last = -1
    moved_since = False
    for k in range(len(track)):
        if last >= 0 and episode[k] != episode[last]:
            last, moved_since = -1, False
        moved_since = moved_since or bool(hand_moved[k])
        if track[k] >= 0:
            if last >= 0 and moved_since and track[k] == track[last]:
                joined += 1
            last, moved_since = k, False
    return joined


def _still_jumps(trace: dict[str, np.ndarray], names: list[str]) -> dict[str, float]:
    """Per object, the 99th percentile of how far its reported position moves from one
    frame to the next while it stands still (its true position moves under 2 mm;
    both frames reported, of one episode): a reading that slides along a face
    shows here, where the median error hides it."""
    position = trace["object-position"]
    truth = trace["truth_object_pose"][:, :2]
    oid, episode = trace["object_id"], trace["episode"]
    now, before = np.arange(1, len(oid)), np.arange(len(oid) - 1)
    steady = (
        np.isfinite(position[now, 0])
        & np.isfinite(position[before, 0])
        & (episode[now] == episode[before])
        & (oid[now] == oid[before])
        & (np.hypot(*(truth[now] - truth[before]).T) < 0.002)
    )
    jumps = np.hypot(*(position[now] - position[before]).T)
    out = {}
    for index, name in enumerate(names):
        sel = steady & (oid[now] == index)
        out[name] = float(np.quantile(jumps[sel], 0.99)) if sel.any() else math.nan
    return out


def grounding_accuracy(
    config: Config,
    trace: dict[str, np.ndarray],
    min_rays: int = 5,
    recognition_rays: int = 10,
) -> GroundingAccuracy:
    """Compare a grounded trace (exploration plus feature arrays) with the truth."""
    truth = object_truth(config, trace)
    rays = truth.rays
    names = [str(n) for n in trace["object_names"]]
    oid = trace["object_id"]
    mean_index = trace["mean-index"][:, 0]
    min_distance = trace["min-distance"][:, 0]
    shown = (rays >= min_rays) & np.isfinite(mean_index)
    e_index = np.degrees(np.abs(mean_index - truth.mean_bearing))[shown]
    e_dist = np.abs(min_distance - truth.min_distance)[shown]
    position = trace["object-position"]
    heading = trace["object-heading"]
    cls = trace["object_class"]
    mapping = _class_map(cls, oid)
    pos_median, pos_p90, head_median = {}, {}, {}
    still = _still_jumps(trace, names)
    for index, name in enumerate(names):
        sel = (oid == index) & np.isfinite(position[:, 0])
        err = np.hypot(*(position[sel] - trace["truth_object_pose"][sel, :2]).T)
        pos_median[name] = float(np.median(err)) if err.size else math.nan
        pos_p90[name] = float(np.quantile(err, 0.9)) if err.size else math.nan
        fold = 2 if isinstance(config.objects.get(name), BoxSpec) else 1
        errors = []
        for c in np.unique(cls[(oid == index) & np.isfinite(heading[:, 0])]):
            sel = (oid == index) & (cls == c) & np.isfinite(heading[:, 0])
            diff = np.arctan2(heading[sel, 1], heading[sel, 0]) - trace["truth_object_pose"][sel, 2]
            folded = np.exp(1j * fold * diff)
            offset = np.angle(folded.mean())
            errors.append(np.abs(np.angle(folded * np.exp(-1j * offset))) / fold)
        head_median[name] = (
            float(np.degrees(np.median(np.concatenate(errors)))) if errors else math.nan
        )
    in_view = rays >= min_rays
    failure = {
        name: float(np.isnan(trace[name][in_view, 0]).mean())
        for name in ("mean-index", "min-distance", "object-position", "object-heading")
    }
    judged = rays >= recognition_rays
    predicted = np.array([mapping.get(int(c), -2) for c in cls])
    out_of_view = rays == 0
    leaks = sum(
        int(np.isfinite(trace[name][out_of_view]).any(axis=1).sum())
        for name in ("mean-index", "min-distance", "object-position", "object-heading")
    )
    return GroundingAccuracy(
        frames=len(oid),
        frames_in_view=int(in_view.sum()),
        mean_index_median_deg=float(np.median(e_index)),
        mean_index_p95_deg=float(np.quantile(e_index, 0.95)),
        mean_index_within_2deg=float((e_index <= 2.0).mean()),
        min_distance_median_m=float(np.median(e_dist)),
        min_distance_p95_m=float(np.quantile(e_dist, 0.95)),
        min_distance_within_2cm=float((e_dist <= 0.02).mean()),
        position_median_m=pos_median,
        position_p90_m=pos_p90,
        still_jump_p99_m=still,
        heading_median_deg=head_median,
        failure_rate=failure,
        recognition=float((predicted[judged] == oid[judged]).mean()),
        classes=len(mapping),
        features_out_of_view=leaks,
        hand_moves_joined=_hand_moves_joined(
            trace["object_track"], trace["hand_moved"], trace["episode"]
        ),
    )
