"""Why a candidate law's runs fail in its evaluation episode, by the simulator's truth.

Re-runs the evaluation episode of each ``--law`` (one at a time), takes its runs as
``playpen.stages.judgement.measure`` does and gives each miss a category from the truth
over its step:
``lost: FOV edge`` / ``lost: inside FOV`` (true outline past the outermost ray, or not); push law:
``robot wedged`` (< 1 cm), ``object moved < eps``, ``moved, off heading`` (1 - cos >= eps'), else
``perceived < eps`` / ``perceived off heading``; ``mean-index`` laws: ``true bearing moved < eps``
(of the object's centre), else ``bearing moved, image short``. Per category: counts of ``rev``
(previous decision the opposite turn), ``edge`` (outline past the outermost ray in the step),
``bin``, and medians (``COLUMNS``); for the push law, hits and misses by |mean-index| at start.
Episodes chain through what evaluation let the law call (the accepted laws of earlier
rounds, as refined: the recorded episode, given the same code); ``--all``: every candidate
(``available=None``, which differs). ``--set``: overrides (``evaluate.protocol="paper"`` for
older runs). ``--draw DIR``: a hit and a few failures from above.

    .venv/bin/python benchmarks/diagnose_evaluation.py --run runs/default --draw docs/images \\
        --law mean-index:down --law 'object-position:direction[robot-heading]' [--attempt 1]
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

from grounding.features import FEATURES
from learner.deltas import examples
from learner.labels import direction_misalignment
from learner.laws import ControlLaw
from learner.runs import law_labels
from playpen.config import apply_overrides
from playpen.measure.truth import true_robot_pose
from playpen.records import learned_config, read_laws
from playpen.rundir import RunDir
from playpen.stages.episode import law_episode
from playpen.stages.evaluate import evaluation_order
from playpen.stages.judgement import measure
from playpen.stages.learn import learner_trace

WEDGED = 0.01  # m: a robot that moved less over its step was wedged
BIN = 0.2  # rad: bins of |mean-index| for the push law
COLUMNS = ("mi0", "d", "move", "dyaw", "dbear", "dmi", "off", "pd", "poff", "cut0", "cut1")
"""Medians: |mean-index| at start (rad); true object and robot displacement (m); true yaw change,
true change of the object centre's bearing, perceived mean-index change (rad); 1 - cos of the
true displacement to the heading; perceived object-position displacement (m) and its 1 - cos;
how far (rad) the true outline is past the outermost ray at start and end (> 0: image cut)."""


def med(values) -> float:
    finite = [v for v in values if np.isfinite(v)]
    return float(np.median(finite)) if finite else math.nan


def wrap(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def outline(config, name: str, pose) -> np.ndarray:
    """Points of the object's true outline (world frame)."""
    spec = config.objects.get(name)
    if hasattr(spec, "radius"):
        a = np.linspace(0, 2 * np.pi, 33)
        return pose[:2] + spec.radius * np.column_stack([np.cos(a), np.sin(a)])
    hl, hw = spec.length / 2, spec.width / 2
    c, s = math.cos(pose[2]), math.sin(pose[2])
    local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw], [hl, hw]])
    return pose[:2] + local @ np.array([[c, s], [-s, c]])


def bearing(robot, point) -> float:
    """Bearing of ``point`` from the robot's heading (rad, + left)."""
    return float(wrap(math.atan2(point[1] - robot[1], point[0] - robot[0]) - robot[2]))


def cut(config, name: str, robot, obj) -> float:
    """How far (rad) the true outline reaches past the outermost laser ray (> 0: cut)."""
    last = math.radians(config.laser.fov_deg) * (0.5 - 0.5 / config.laser.rays)
    spec = config.objects.get(name)
    if hasattr(spec, "radius"):  # the tangent rays
        d = max(math.hypot(obj[0] - robot[0], obj[1] - robot[1]), spec.radius)
        return abs(bearing(robot, obj)) + math.asin(spec.radius / d) - last
    return max(abs(bearing(robot, p)) for p in outline(config, name, obj)) - last


def object_names(config, n: int) -> list[str]:
    """The object in the playpen at each frame (the turns of ``law_episode``)."""
    spec, names = config.evaluate, config.experimenter.objects
    cap = round(spec.episode_minutes * 60.0 * config.rate_hz) // len(names)
    turn = max(round(spec.turn_seconds * config.rate_hz) if spec.sequential else cap, 1)
    return [names[(k // turn) % len(names)] for k in range(n)]


def recorded_chain(laws: list[ControlLaw], used: list, raw: dict, index: int) -> list[int]:
    """The laws evaluation let law ``index`` call: the laws of earlier rounds accepted in
    ``evaluation.json`` (``used`` takes their refined versions)."""
    rounds = evaluation_order(laws)
    at = next(r for r, round_ in enumerate(rounds) if index in round_)
    chain = [index]
    for j in (j for round_ in rounds[:at] for j in round_):
        if raw.get(laws[j].id, {}).get("accepted"):
            chain.append(j)
            if raw[laws[j].id].get("refined"):
                used[j] = ControlLaw.from_json(raw[laws[j].id]["refined"])
    return chain


def diagnose(config, law: ControlLaw, ep: dict) -> list[dict]:
    """One record per run of ``law`` in episode ``ep``, with its category."""
    k = config.learn.frames(config.rate_hz)[0]
    wanted = {law.property, law.reference}
    present = tuple(f for f in FEATURES if f in wanted and not np.isnan(ep[f]).all())
    if law.property not in present:
        return []
    ex = examples(learner_trace(config, dict(ep), present), k, stride=1)
    defined = np.isfinite(ex.deltas[law.property]).all(axis=1)
    lost, hit = ex.lost[law.property], law_labels(law, ex) & defined
    keep = ep["decided"][ex.start] & ep["ran"][ex.start] & (defined | lost)
    names = object_names(config, len(ep["motor"]))
    robot, truth = true_robot_pose(ep), ep["truth_object_pose"]
    mi, pos = ep["mean-index"], ep["object-position"]
    records = []
    for i in np.flatnonzero(keep):
        t, e = int(ex.start[i]), int(ex.start[i]) + k
        d, p = truth[e, :2] - truth[t, :2], pos[e] - pos[t]
        heading = np.array([[math.cos(robot[t, 2]), math.sin(robot[t, 2])]])
        cuts = [cut(config, names[t], robot[j], truth[j]) for j in range(t, e + 1)]
        r = {"t": t, "hit": bool(hit[i]), "lost": bool(lost[i]), "object": names[t]}
        r["mi0"], r["dmi"], r["d"] = abs(mi[t, 0]), float(mi[e, 0] - mi[t, 0]), np.hypot(*d)
        r["off"] = float(direction_misalignment(d[None], heading)[0])
        r["pd"], r["poff"] = np.hypot(*p), float(direction_misalignment(p[None], heading)[0])
        r["move"] = float(np.linalg.norm(robot[e, :2] - robot[t, :2]))
        r["dyaw"] = float(wrap(robot[e, 2] - robot[t, 2]))
        r["dbear"] = float(wrap(bearing(robot[e], truth[e]) - bearing(robot[t], truth[t])))
        r["cut0"], r["cut1"], r["edge"] = cuts[0], cuts[-1], bool(np.nanmax(cuts) >= 0)
        r["bin"] = names[t] == "bin"
        r["rev"] = bool(t > 0 and ep["motor"][t - 1, 1] * ep["motor"][t, 1] < 0)
        r["category"] = category(law, r)
        records.append(r)
    return records


def category(law: ControlLaw, r: dict) -> str:
    if r["hit"]:
        return "hit"
    if r["lost"]:
        return "lost: FOV edge" if r["edge"] else "lost: inside FOV"
    if law.property == "object-position" and law.epsilon_prime is not None:
        if r["move"] < WEDGED:
            return "robot wedged (<1 cm)"
        if r["d"] <= law.epsilon:
            return "object moved < eps"
        if r["off"] >= law.epsilon_prime:
            return "moved, off heading"
        return "perceived < eps" if r["pd"] <= law.epsilon else "perceived off heading"
    if law.property == "mean-index":
        moved = r["dbear"] * (1 if law.description == "up" else -1)
        return "true bearing moved < eps" if moved <= law.epsilon else "bearing moved, image short"
    return "miss"


def table(law: ControlLaw, records: list[dict]) -> None:
    print(f"  {'category':27s}{'n':>4s}  rev edge  bin |" + "".join(f"{c:>7s}" for c in COLUMNS))
    for c in sorted({r["category"] for r in records}, key=lambda c: (c != "hit", c)):
        rs = [r for r in records if r["category"] == c]
        flags = "".join(f"{sum(r[k] for r in rs):5d}" for k in ("rev", "edge", "bin"))
        meds = "".join(f"{med(r[k] for r in rs):7.3f}" for k in COLUMNS)
        print(f"  {c:27s}{len(rs):4d}{flags} |{meds}")
    if law.property == "object-position":
        print("  |mean-index| at start: hits, misses, median true |dobj| (m) of hits, of misses")
        for lo in np.arange(0, math.pi / 2, BIN):
            h = [r["d"] for r in records if lo <= r["mi0"] < lo + BIN and r["hit"]]
            m = [r["d"] for r in records if lo <= r["mi0"] < lo + BIN and not r["hit"]]
            if h or m:
                dh, dm = med(h), med(m)
                print(f"    {lo:3.1f}-{lo + BIN:3.1f}:{len(h):4d}{len(m):4d}{dh:7.3f}{dm:7.3f}")


def draw(config, cases: list[tuple[str, dict, dict]], path: Path) -> None:
    """Each case from above: robot, heading, path, true object, perceived position and bearing."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k, half = config.learn.frames(config.rate_hz)[0], math.radians(config.laser.fov_deg) / 2
    cols = min(4, len(cases))
    rows = -(-len(cases) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3 * cols, 3.3 * rows), squeeze=False)
    for ax, (law_id, r, ep) in zip(axes.flat, cases, strict=False):
        t, pose = r["t"], true_robot_pose(ep)
        for j, ls in ((t, "-"), (t + k, ":")):
            x, y, yaw = pose[j]
            ax.add_patch(plt.Circle((x, y), config.robot.radius, fill=False, ls=ls, color="C0"))
            ax.plot([x, x + 0.25 * math.cos(yaw)], [y, y + 0.25 * math.sin(yaw)], "C0", ls=ls)
            if np.isfinite(ep["truth_object_pose"][j]).all():
                o = outline(config, r["object"], ep["truth_object_pose"][j])
                ax.plot(o[:, 0], o[:, 1], color="C3", ls=ls)
            p, b = ep["object-position"][j], ep["mean-index"][j, 0] + yaw
            if np.isfinite(p).all():
                ax.plot(*p, "kx")
            if np.isfinite(b):  # the perceived mean bearing
                ax.plot([x, x + 0.5 * math.cos(b)], [y, y + 0.5 * math.sin(b)], "g", ls=ls)
        x, y, yaw = pose[t]
        for a in (yaw - half, yaw + half):
            ax.plot([x, x + 0.7 * math.cos(a)], [y, y + 0.7 * math.sin(a)], color="0.7", lw=0.8)
        ax.plot(pose[t : t + k + 1, 0], pose[t : t + k + 1, 1], "C0.-", ms=2)
        cx, cy = np.nanmean([pose[t, :2], ep["truth_object_pose"][t, :2]], axis=0)
        ax.set(xlim=(cx - 0.6, cx + 0.6), ylim=(cy - 0.6, cy + 0.6), aspect="equal")
        ax.set(xticks=[], yticks=[])
        shown = ", ".join(f"{c} {r[c]:+.2f}" for c in ("mi0", "d", "off", "dbear", "dmi", "cut1"))
        title = f"{law_id.split('[')[0]} t={t}: {r['category']}\n{shown}"
        ax.set_title(title.replace(", dbear", "\ndbear"), fontsize=7)
    for ax in axes.flat[len(cases) :]:
        ax.axis("off")
    note = "start -, end :; robot blue, true object red, perceived x and mean-index green; FOV grey"
    fig.suptitle(note, fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(path, dpi=80)
    print(f"wrote {path} ({path.stat().st_size // 1024} KB)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, required=True)
    parser.add_argument("--law", action="append", required=True, help="law id (repeatable)")
    parser.add_argument("--attempt", type=int, default=0, help="r > 0: the law as refined")
    parser.add_argument("--draw", type=Path, help="folder for diagnosis-seed<seed>-<attempt>.png")
    parser.add_argument("--set", action="append", default=[], help="config override, key=value")
    parser.add_argument("--all", action="store_true", help="chain through every candidate law")
    args = parser.parse_args()
    run = RunDir(args.run)
    config, laws = apply_overrides(learned_config(run), args.set), read_laws(run)
    grid, models = run.read_perception()
    # read as plain JSON: read_evaluation refuses folders whose "schema" is not the current one
    raw = {}
    if run.has(RunDir.EVALUATION):
        raw = json.loads(run.file(RunDir.EVALUATION).read_text()).get("laws", {})
    chain = "every candidate (available=None)" if args.all or not raw else "what evaluation let it"
    print(f"{args.run}: attempt {args.attempt}, {config.evaluate.protocol}, chaining via {chain}")
    cases = []
    for law_id in args.law:
        index, used = next(i for i, law in enumerate(laws) if law.id == law_id), list(laws)
        if args.attempt > 0:
            if not raw.get(law_id, {}).get("refined"):
                print(f"{law_id}: no refined law in evaluation.json; skipped")
                continue
            used[index] = ControlLaw.from_json(raw[law_id]["refined"])
        law = used[index]
        available = None if args.all or not raw else recorded_chain(laws, used, raw, index)
        ep, result = law_episode(config, used, index, grid, models, available, args.attempt)
        (c, _), records = measure(config, law, ep), diagnose(config, law, ep)
        atoms = [(a.variable, a.op, round(a.threshold, 3)) for a in law.context]
        print(f"\n{law_id}: eps {law.epsilon:.3f}, eps' {law.epsilon_prime}, context {atoms}")
        if law_id in raw:  # this attempt's figures as written, whatever the schema
            fig = (raw[law_id].get("first") if args.attempt == 0 else None) or raw[law_id]
            keys = ("accepted", "precision", "frames", "counts", "ran", "changed")
            note = " (of the refined law)" if args.attempt == 0 and fig.get("refined") else ""
            print(f"  recorded{note}:", {k: fig[k] for k in keys if k in fig})
        print(f"  now: {result.verdict.value}, {len(ep['motor'])} frames, {c}")
        print(f"  diagnosed: {len(records)} runs, {sum(r['hit'] for r in records)} hits")
        table(law, records)
        failures = [r for r in records if not r["hit"]]  # one of each category, then spread
        firsts = {r["category"]: r["t"] for r in reversed(failures)}
        spread = failures[:: max(1, len(failures) // 3)]
        picked = [r for r in failures if r["t"] in firsts.values()] + spread
        picked = list({r["t"]: r for r in picked}.values())[:3]
        hit = [r for r in records if r["hit"]][:1]  # and a hit beside them
        cases.extend((law_id, r, ep) for r in hit + picked)
    if args.draw and cases:
        draw(config, cases, args.draw / f"diagnosis-seed{config.seed}-{args.attempt}.png")


if __name__ == "__main__":
    main()
