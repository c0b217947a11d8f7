"""A problem written as PDDL, the same text in every process.

unified-planning's writer lists a domain's constants (the objects its actions
name, as the pose domain's ``s0`` ... ``s7``) in the order of a set of
objects, which changes from one Python process to the next: the exported
domain would not be the same file twice, and a planner reading it could
break ties another way. :func:`pddl_texts` writes them sorted by name.
Everything else is unified-planning's own writing.
"""

from __future__ import annotations

from unified_planning.io import PDDLWriter
from unified_planning.model import Problem

__all__ = ["pddl_texts"]


class _SortedWriter(PDDLWriter):
    """unified-planning's writer, its domain constants in order of name."""

    def _populate_domain_objects(self, obe) -> None:
        super()._populate_domain_objects(obe)
        assert self.domain_objects is not None
        for kind, objects in self.domain_objects.items():
            self.domain_objects[kind] = sorted(objects, key=lambda o: o.name)  # type: ignore[assignment]


def pddl_texts(problem: Problem) -> tuple[str, str]:
    """The PDDL domain and problem of ``problem``, constants sorted by name."""
    writer = _SortedWriter(problem)
    return writer.get_domain(), writer.get_problem()
