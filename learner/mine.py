"""Mining candidate control laws from a trace (paper, Learning Actions, steps 1-4).

For every scalar feature: the threshold of significant change, then an
``up`` and a ``down`` candidate (the paper generates both and lets evaluation
discard the weak one). For every ordered pair of vector features of one
dimension (p_j, p_k): a ``direction[p_k]`` candidate for p_j, searched only
where the threshold eps' on 1 - cos(dp_j, p_k) is natural: the changes
follow p_k more often than directions unrelated to it would
(``alignment_threshold``); and the opposite mode, an ``against[p_k]``
candidate, searched only where eps' on 1 - cos(dp_j, -p_k) is natural by the
same test (a robot that reverses moves against its heading; the paper's
robot could not, and its data hold no such mode). The against candidates
come after all the paper's, so that each of those keeps its place, and with
it its evaluation's random streams (keyed by the law's index). For each
candidate the greedy conjunction over the scalar features (context) and the
motors (result) isolates the labelled changes; a candidate with fewer than
``spec.min_positives`` labelled changes, or whose conjunction found no atom,
is no law: nothing changes reliably there. The step is the spec's once fixed
(``learn.step = "fixed"``: ``spec.step_seconds`` at the trace's rate), else the
one :func:`learner.step.choose_step` reads from the trace; one starts every
``spec.stride_seconds``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learner.conjunction import grow_conjunction, sort_orders
from learner.deltas import Examples, examples
from learner.edges import tighten_edges
from learner.labels import direction_misalignment, down, labelled, up
from learner.laws import ControlLaw, TrainFigures
from learner.specs import LearnSpec
from learner.step import fit_step
from learner.thresholds import Threshold, alignment_threshold, change_threshold
from learner.trace import FeatureTrace

__all__ = ["change_thresholds", "mine_laws", "relearn_law"]

_DIRECTED = (("direction", 1.0), ("against", -1.0))
"""The modes of a vector's change relative to another's, and the sign the other is
read with: along it (the paper's ``direction[p_k]``), and opposite to it."""


@dataclass(frozen=True, eq=False)
class _Search:
    """What every candidate's conjunction searches over: the variables, sorted once."""

    scalars: dict[str, np.ndarray]
    motors: dict[str, np.ndarray]
    orders: dict[str, np.ndarray]
    overlap: float
    spec: LearnSpec
    widths: dict[str, float]


def _search(ex: Examples, overlap: float, spec: LearnSpec) -> _Search:
    scalars = {n: v[:, 0] for n, v in ex.features.items() if v.shape[1] == 1}
    motors = dict(ex.motors)
    widths = {}  # each scalar feature's threshold of significant change: its edge band
    for name in scalars:
        delta = ex.deltas[name]
        if np.isfinite(delta).all(axis=1).sum() >= 2:
            widths[name] = _threshold(np.abs(delta[:, 0]), spec).value
    return _Search(scalars, motors, sort_orders({**scalars, **motors}), overlap, spec, widths)


def _figures(positive: np.ndarray, inside: np.ndarray) -> TrainFigures:
    """Training precision, recall and support of the context and result as they stand."""
    hits = int((positive & inside).sum())
    support = int(inside.sum())
    total = int(positive.sum())
    return TrainFigures(
        precision=hits / support if support else 0.0,
        recall=hits / total if total else 0.0,
        support=support,
    )


def _most_common_command(commands: np.ndarray) -> tuple[float, ...]:
    """The most common row of ``commands`` (the first in sorted order on a tie); zeros if none."""
    if len(commands) == 0:
        return tuple(0.0 for _ in range(commands.shape[1]))
    rows, counts = np.unique(commands, axis=0, return_counts=True)
    return tuple(float(v) for v in rows[int(np.argmax(counts))])


def _law(
    search: _Search,
    prop: str,
    description: str,
    positive: np.ndarray,
    valid: np.ndarray,
    epsilon: float,
    epsilon_prime: float | None,
) -> ControlLaw | None:
    spec = search.spec
    positive = positive & valid
    if int(positive.sum()) < spec.min_positives * search.overlap:
        return None
    scalars, motors = search.scalars, search.motors
    found = grow_conjunction(
        {**scalars, **motors},
        positive,
        min_gain=spec.min_gain,
        z=spec.z,
        max_atoms=spec.max_atoms,
        overlap=search.overlap,
        inside=valid,
        orders=search.orders,
        bands=search.widths if spec.bands else None,
    )
    if not found.atoms:
        return None
    atoms = found.atoms
    if spec.edge_precision > 0:
        widths = {
            atom.variable: search.widths[atom.variable]
            for atom in atoms
            if atom.variable in search.widths
        }
        atoms = tighten_edges(
            atoms,
            {**scalars, **motors},
            positive,
            valid,
            widths,
            spec.edge_precision,
            spec.min_positives * search.overlap,
        )
    inside = valid.copy()
    for atom in atoms:
        source = motors if atom.variable in motors else scalars
        inside &= atom.holds(source[atom.variable])
    chosen = positive & inside
    names = sorted(motors)
    command = _most_common_command(np.column_stack([motors[n][chosen] for n in names]))
    return ControlLaw(
        id=f"{prop}:{description}",
        property=prop,
        description=description,
        epsilon=float(epsilon),
        epsilon_prime=None if epsilon_prime is None else float(epsilon_prime),
        context=tuple(a for a in atoms if a.variable not in motors),
        result=tuple(a for a in atoms if a.variable in motors),
        command=tuple(zip(names, command, strict=True)),
        train=_figures(positive, inside),
    )


def _threshold(values: np.ndarray, spec: LearnSpec) -> Threshold:
    return change_threshold(
        values, bins=spec.bins, sigma=spec.sigma, depth=spec.depth, min_mass=spec.min_mass
    )


def change_thresholds(trace: FeatureTrace, spec: LearnSpec | None = None) -> dict[str, Threshold]:
    """Each feature's threshold of significant change (with the histogram it was read
    from) over the learner's step, as :func:`mine_laws` finds it; features with fewer
    than two defined changes are left out."""
    spec = fit_step(trace, spec or LearnSpec())
    ex = examples(trace, *spec.frames(trace.rate_hz))
    found = {}
    for prop in sorted(trace.dims):
        delta = ex.deltas[prop]
        if np.isfinite(delta).all(axis=1).sum() >= 2:
            found[prop] = _threshold(np.linalg.norm(delta, axis=1), spec)
    return found


def mine_laws(trace: FeatureTrace, spec: LearnSpec | None = None) -> list[ControlLaw]:
    """The candidate control laws of ``trace``, mined as ``spec`` says (over the step
    it fixes, or else the one chosen from ``trace``)."""
    spec = fit_step(trace, spec or LearnSpec())
    step_frames, stride = spec.frames(trace.rate_hz)
    overlap = step_frames / stride
    ex = examples(trace, step_frames, stride)
    search = _search(ex, overlap, spec)

    laws: list[ControlLaw] = []
    opposed: list[ControlLaw] = []  # the against[] laws, after the paper's candidates
    dims = trace.dims
    for prop in sorted(dims):
        delta = ex.deltas[prop]
        measured = np.isfinite(delta).all(axis=1)
        if measured.sum() < 2:
            continue
        # an example of the property's change: measured, or (by default) lost over the step
        valid = measured | ex.lost[prop] if spec.lost_is_failure else measured
        magnitude = np.linalg.norm(delta, axis=1)
        epsilon = _threshold(magnitude, spec).value
        if dims[prop] == 1:
            for description, label in (("up", up), ("down", down)):
                law = _law(
                    search,
                    prop,
                    description,
                    label(delta, epsilon),
                    valid,
                    epsilon,
                    None,
                )
                if law is not None:
                    laws.append(law)
            continue
        for other in sorted(dims):
            if other == prop or dims[other] != dims[prop]:
                continue
            reference = ex.features[other]
            usable = valid & np.isfinite(reference).all(axis=1)
            moved = usable & measured & (magnitude > epsilon)
            if moved.sum() < 2:
                continue
            for mode, sign in _DIRECTED:
                prime = alignment_threshold(
                    direction_misalignment(delta[moved], sign * reference[moved]),
                    dim=dims[prop],
                    bins=spec.bins,
                    sigma=spec.sigma,
                    min_mass=spec.min_mass,
                    z=spec.z,
                    overlap=overlap,
                )
                if not prime.natural:
                    continue
                positive = labelled(mode, delta, epsilon, prime.value, reference)
                law = _law(
                    search,
                    prop,
                    f"{mode}[{other}]",
                    positive,
                    usable,
                    epsilon,
                    prime.value,
                )
                if law is not None:
                    (laws if mode == "direction" else opposed).append(law)
    return laws + opposed


def relearn_law(
    ex: Examples, law: ControlLaw, overlap: float, spec: LearnSpec | None = None
) -> ControlLaw | None:
    """``law``'s change learned again from the examples ``ex`` (``overlap`` of them to
    a whole step, as :func:`learner.deltas.join_examples` weighs them): its
    context, result and command, for the same label (its property,
    description, eps and eps'), or None when ``ex`` holds too few of its
    changes for a law.

    What a law claims (which change, measured how) stays fixed; only where and
    by which command it happens is learned anew. Mining the whole trace again
    would read eps and eps' from the new experience too, and judge the law by
    another label (an evaluation episode full of pushes moves both).
    """
    spec = spec or LearnSpec()
    if law.property not in ex.deltas:
        return None
    search = _search(ex, overlap, spec)
    delta = ex.deltas[law.property]
    valid = np.isfinite(delta).all(axis=1)
    if spec.lost_is_failure:
        valid |= ex.lost[law.property]
    reference = law.reference
    if reference is None:
        positive = labelled(law.mode, delta, law.epsilon)
    elif reference in ex.features and law.epsilon_prime is not None:
        valid &= np.isfinite(ex.features[reference]).all(axis=1)
        positive = labelled(law.mode, delta, law.epsilon, law.epsilon_prime, ex.features[reference])
    else:
        return None
    return _law(
        search, law.property, law.description, positive, valid, law.epsilon, law.epsilon_prime
    )
