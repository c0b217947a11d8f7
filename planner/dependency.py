"""The dependency graph of control laws (paper, Figure 5).

A node per law; an edge from law L to law M for each atom of L's context
that M can meet: ``p <= theta`` by the law that moves ``p`` ``down``,
``p >= theta`` by the one that moves it ``up`` (the executive's rule,
:func:`planner.executive.fixing_description`). A law never meets its own
atom: while its context fails it is not run. Edges carry the atom.

The graph is drawn two ways. :func:`to_dot` writes DOT text through pydot
(node ids ``law0``, ``law1``, ... so that any law id is safe; labels hold
the law). :func:`draw` renders SVG or PNG with matplotlib in a layered
layout, so no system Graphviz is needed: laws that call no other law at the
bottom, each other law one layer above the highest it calls, and laws that
call each other (``mean-index`` up and down meet each other's bounds) on one
layer. The law to run for a goal (the push) ends up on top, as in the paper.

>>> from learner.conjunction import Atom, Figures
>>> from learner.laws import ControlLaw
>>> def law(prop, desc, *context):
...     return ControlLaw(f"{prop}:{desc}", prop, desc, 0.1, None, context, (),
...                       (("drive", 0.1),), Figures(1.0, 1.0, 1))
>>> g = dependency_graph([law("x", "up", Atom("d", "<=", 0.2)), law("d", "down")])
>>> list(g.edges(data="atom"))
[('x:up', 'd:down', Atom(variable='d', op='<=', threshold=0.2))]
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import IO

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import networkx as nx
import pydot
from matplotlib.patches import FancyArrowPatch

from learner.conjunction import Atom
from learner.laws import ControlLaw
from planner.executive import fixing_description

__all__ = ["atom_text", "dependency_graph", "draw", "law_label", "layers", "to_dot"]


def atom_text(atom: Atom) -> str:
    """``min-distance <= 0.198``: an atom as the paper writes it, to 3 significant digits."""
    return f"{atom.variable} {atom.op} {atom.threshold:.3g}"


def law_label(law: ControlLaw) -> str:
    """The law's property over its description, as a node label."""
    return f"{law.property}\n{law.description}"


def dependency_graph(laws: Sequence[ControlLaw]) -> nx.MultiDiGraph:
    """The laws as nodes (attribute ``law``), an edge per context atom another law meets."""
    graph = nx.MultiDiGraph()
    for law in laws:
        graph.add_node(law.id, law=law)
    by_change: dict[tuple[str, str], list[ControlLaw]] = {}
    for law in laws:
        by_change.setdefault((law.property, law.description), []).append(law)
    for law in laws:
        for atom in law.context:
            for other in by_change.get((atom.variable, fixing_description(atom)), []):
                if other.id != law.id:
                    graph.add_edge(law.id, other.id, atom=atom)
    return graph


def layers(graph: nx.MultiDiGraph) -> dict[str, int]:
    """Each law's layer: 0 for laws that call none, else one above the highest they call.

    Laws on a cycle (they call each other) share a layer: the layers are
    those of the graph's condensation into strongly connected components.
    """
    condensed = nx.condensation(nx.DiGraph(graph))
    height: dict[int, int] = {}
    for component in reversed(list(nx.topological_sort(condensed))):
        below = [height[c] for c in condensed.successors(component)]
        height[component] = 1 + max(below) if below else 0
    mapping = condensed.graph["mapping"]
    return {node: height[mapping[node]] for node in graph.nodes}


def to_dot(graph: nx.MultiDiGraph) -> str:
    """DOT text of the graph: boxes for laws, edges labelled with the atom they meet."""
    dot = pydot.Dot("dependencies", graph_type="digraph", rankdir="TB")
    dot.set_node_defaults(shape="box", fontname="Helvetica", fontsize="11")
    dot.set_edge_defaults(fontname="Helvetica", fontsize="9")
    ids = {node: f"law{i}" for i, node in enumerate(sorted(graph.nodes))}
    for node in sorted(graph.nodes):
        dot.add_node(pydot.Node(ids[node], label=law_label(graph.nodes[node]["law"])))
    for source, target, atom in sorted(graph.edges(data="atom"), key=_edge_key):
        dot.add_edge(pydot.Edge(ids[source], ids[target], label=atom_text(atom)))
    return dot.to_string()


def _edge_key(edge: tuple[str, str, Atom]) -> tuple[str, str, str]:
    return (edge[0], edge[1], atom_text(edge[2]))


def _positions(graph: nx.MultiDiGraph) -> dict[str, tuple[float, float]]:
    layer_of = layers(graph)
    rows: dict[int, list[str]] = {}
    for node in sorted(graph.nodes):
        rows.setdefault(layer_of[node], []).append(node)
    positions: dict[str, tuple[float, float]] = {}
    for layer in sorted(rows, reverse=True):  # top down: order each row under its callers
        row = rows[layer]

        def under_callers(node: str) -> tuple[float, str]:
            xs = [positions[c][0] for c in graph.predecessors(node) if c in positions]
            return (sum(xs) / len(xs) if xs else 0.0, node)

        row.sort(key=under_callers)
        for i, node in enumerate(row):
            positions[node] = (i - (len(row) - 1) / 2, float(layer))
    return positions


def _clipped(a, b, frame_a, frame_b) -> tuple[tuple[float, float], tuple[float, float]]:
    """The segment from a to b, cut where it leaves box ``frame_a`` and enters ``frame_b``."""
    (ax_, ay), (bx, by) = a, b
    dx, dy = bx - ax_, by - ay

    def leave(frame) -> float:  # fraction of the way from a at which the box's edge is met
        (x0, y0), (x1, y1) = frame
        limits = []
        if dx:
            limits.append(max((x0 - ax_) / dx, (x1 - ax_) / dx))
        if dy:
            limits.append(max((y0 - ay) / dy, (y1 - ay) / dy))
        return min(limits) if limits else 0.0

    def enter(frame) -> float:
        (x0, y0), (x1, y1) = frame
        limits = []
        if dx:
            limits.append(min((x0 - ax_) / dx, (x1 - ax_) / dx))
        if dy:
            limits.append(min((y0 - ay) / dy, (y1 - ay) / dy))
        return max(limits) if limits else 1.0

    s, e = leave(frame_a), enter(frame_b)
    if e <= s:  # overlapping boxes: keep the whole segment
        s, e = 0.0, 1.0
    return (ax_ + s * dx, ay + s * dy), (ax_ + e * dx, ay + e * dy)


def draw(graph: nx.MultiDiGraph, target: Path | str | IO[bytes], fmt: str | None = None) -> None:
    """Draw the graph to a path or binary file; ``fmt`` (``svg``, ``png``; default: the
    path's suffix) picks the format."""
    if fmt is None:
        if not isinstance(target, (str, Path)):
            raise ValueError("fmt: expected 'svg' or 'png' when drawing to an open file")
        fmt = Path(target).suffix.lstrip(".")
    positions = _positions(graph)
    widest = max(
        (sum(1 for p in positions.values() if p[1] == y) for _, y in positions.values()), default=1
    )
    height = max((y for _, y in positions.values()), default=0.0) + 1
    fig, ax = plt.subplots(figsize=(max(4.0, 3.2 * widest), max(2.5, 1.9 * height)))
    boxes = {}
    for node, (x, y) in positions.items():
        law = graph.nodes[node]["law"]
        boxes[node] = ax.text(
            x,
            y,
            law_label(law),
            ha="center",
            va="center",
            fontsize=9,
            bbox={"boxstyle": "round,pad=0.4", "facecolor": "#eef3fb", "edgecolor": "#3b5b92"},
            zorder=3,
        )
    xs = [x for x, _ in positions.values()] or [0.0]
    ys = [y for _, y in positions.values()] or [0.0]
    ax.set_xlim(min(xs) - 0.8, max(xs) + 0.8)
    ax.set_ylim(min(ys) - 0.6, max(ys) + 0.6)
    ax.axis("off")
    fig.tight_layout()
    fig.canvas.draw()  # lays out the boxes, so arrows can end at their edges
    to_data = ax.transData.inverted()
    frames = {
        node: to_data.transform(box.get_bbox_patch().get_window_extent().get_points())
        for node, box in boxes.items()
    }
    seen: dict[tuple[str, str], int] = {}
    for caller, callee, atom in sorted(graph.edges(data="atom"), key=_edge_key):
        k = seen.get((caller, callee), 0)
        seen[(caller, callee)] = k + 1
        back = graph.has_edge(callee, caller)
        bend = 0.25 * (k + 1) if back or k else 0.0
        start, end = _clipped(positions[caller], positions[callee], frames[caller], frames[callee])
        arrow = FancyArrowPatch(
            start,
            end,
            arrowstyle="-|>",
            mutation_scale=12,
            connectionstyle=f"arc3,rad={bend}",
            color="#555555",
            linewidth=1.0,
            shrinkA=1,
            shrinkB=1,
            zorder=4,
        )
        ax.add_patch(arrow)
        (x0, y0), (x1, y1) = positions[caller], positions[callee]
        mx, my = (x0 + x1) / 2, (y0 + y1) / 2
        # the label sits off the straight line, on the side the arc bends to
        nx_, ny_ = -(y1 - y0), (x1 - x0)
        ax.text(
            mx + 0.5 * bend * nx_,
            my + 0.5 * bend * ny_,
            atom_text(atom),
            ha="center",
            va="center",
            fontsize=7,
            color="#333333",
            bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "edgecolor": "none"},
            zorder=5,
        )
    with plt.rc_context({"svg.fonttype": "none"}):  # SVG text stays text: searchable
        fig.savefig(target, format=fmt, dpi=120)
    plt.close(fig)
