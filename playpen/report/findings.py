"""The paper's findings, checked against a run's own laws and evaluation.

Modayil & Kuipers report (Figures 3-5): accepted laws that move
``mean-index`` up and down by turning, ``min-distance`` down by driving, and
``object-position`` in ``direction[robot-heading]`` when in contact; no
accepted law for ``min-distance`` up (the robot could not drive backwards) or
for ``object-heading``; and a dependency graph in which the push law calls
the approach law and the approach law calls both turning laws. Each finding
here is a question asked of the data: which atoms the learner chose and which
laws passed their runs. Nothing is assumed about thresholds or signs.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from learner.laws import ControlLaw
from planner.dependency import dependency_graph

__all__ = ["FINDINGS", "PUSH", "paper_findings"]

PUSH = "object-position:direction[robot-heading]"
"""The paper's push law, by the id the learner gives it (this module compares with the
paper, so it names the paper's laws; the planning bridge reads roles instead)."""
APPROACH = "min-distance:down"
TURN_UP, TURN_DOWN = "mean-index:up", "mean-index:down"

FINDINGS = (
    "mean-index up by turning",
    "mean-index down by turning",
    "min-distance down by driving",
    "object-position direction[robot-heading] in contact",
    "no min-distance up",
    "no object-heading law",
    "push law calls the approach law",
    "approach law calls both turning laws",
)
"""The findings, in the order they are reported."""


def _by(law: ControlLaw | None, motor: str) -> bool:
    return law is not None and any(a.variable == motor for a in law.result)


def paper_findings(laws: Sequence[ControlLaw], accepted: Mapping[str, bool]) -> dict[str, bool]:
    """Which of :data:`FINDINGS` hold, given the candidates and which of them were accepted."""
    kept = [law for law in laws if accepted.get(law.id, False)]
    by_id = {law.id: law for law in kept}
    push = by_id.get(PUSH)
    approach = by_id.get(APPROACH)
    graph = dependency_graph(kept)

    def calls(source: str, target: str) -> bool:
        return graph.has_node(source) and graph.has_edge(source, target)

    return {
        FINDINGS[0]: _by(by_id.get(TURN_UP), "turn"),
        FINDINGS[1]: _by(by_id.get(TURN_DOWN), "turn"),
        FINDINGS[2]: approach is not None
        and any(
            a.variable == "drive" and a.op == ">=" and a.threshold > 0 for a in approach.result
        ),
        FINDINGS[3]: push is not None
        and _by(push, "drive")
        and any(a.variable == "min-distance" and a.op == "<=" for a in push.context),
        FINDINGS[4]: "min-distance:up" not in by_id,
        FINDINGS[5]: not any(law.property == "object-heading" for law in kept),
        FINDINGS[6]: calls(PUSH, APPROACH),
        FINDINGS[7]: calls(APPROACH, TURN_UP) and calls(APPROACH, TURN_DOWN),
    }
