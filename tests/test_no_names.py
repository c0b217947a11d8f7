"""The planning bridge and the robot read roles, not names.

No string literal in ``planner/`` or ``agent/`` names a perceptual feature (a
law id names one too: ``<feature>:<description>``): what a law does comes
from the features table's owners and kinds (:mod:`planner.roles`), and the
robot finds its features by owner and kind
(:func:`grounding.features.named`). Docstrings may name them, as examples.
Read from the source with ``ast``, so an f-string's parts count too.
"""

from __future__ import annotations

import ast
import itertools
from pathlib import Path

import pytest

from grounding.features import FEATURES

ROOT = Path(__file__).resolve().parent.parent


def _docstrings(tree: ast.AST) -> set[int]:
    """The ids of the string nodes that are docstrings (of a module, class or function)."""
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                found.add(id(body[0].value))
        # an attribute's docstring: a string statement after an assignment
        for block in ("body", "orelse"):
            statements = getattr(node, block, None)
            if not isinstance(statements, list):
                continue
            for before, statement in itertools.pairwise(statements):
                if (
                    isinstance(before, ast.Assign | ast.AnnAssign)
                    and isinstance(statement, ast.Expr)
                    and isinstance(statement.value, ast.Constant)
                ):
                    found.add(id(statement.value))
    return found


def named_features(source: str) -> list[tuple[int, str]]:
    """Each (line, literal) of ``source`` outside a docstring that names a feature."""
    tree = ast.parse(source)
    skip = _docstrings(tree)
    found = []
    for node in ast.walk(tree):
        literal = isinstance(node, ast.Constant) and isinstance(node.value, str)
        if literal and id(node) not in skip and any(name in node.value for name in FEATURES):
            found.append((node.lineno, node.value))
    return found


@pytest.mark.parametrize("layer", ["planner", "agent"])
def test_no_feature_name_or_law_id_is_a_literal(layer):
    wrong = []
    for path in sorted((ROOT / layer).rglob("*.py")):
        for line, text in named_features(path.read_text(encoding="utf-8")):
            wrong.append(f"{path.relative_to(ROOT)}:{line} {text!r}")
    assert not wrong, "\n".join(wrong)


def test_the_check_finds_a_law_id_a_name_and_an_f_string_part_but_not_a_docstring():
    source = (
        '"""Moves robot-position."""\n'
        'PUSH = "object-position:direction[robot-heading]"\n'
        '"""The push law, object-position."""\n'
        "def f(x):\n"
        '    """Reads min-distance."""\n'
        '    return x["mean-index"], f"{x} min-distance"\n'
    )
    assert [line for line, _ in named_features(source)] == [2, 6, 6]
