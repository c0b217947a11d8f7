"""The layers import one way: no module imports a layer above its own.

``spec``, the vocabulary every layer's spec checks its fields in, imports
nothing of ours, and every other layer may import it. ``sim``, ``grounding``
and ``learner`` import nothing else of ours (grounding takes plain arrays, the
learner named feature arrays); ``planner`` imports only ``learner``; ``agent``
the four below it; ``playpen``, the application, may import them all. Read
from the source with ``ast``, so an import inside a function counts too.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
OURS = ("spec", "sim", "grounding", "learner", "planner", "agent", "playpen")
MAY_IMPORT = {
    "spec": set(),
    "sim": {"spec"},
    "grounding": {"spec"},
    "learner": {"spec"},
    "planner": {"spec", "learner"},
    "agent": {"spec", "sim", "grounding", "learner", "planner"},
    "playpen": {"spec", "sim", "grounding", "learner", "planner", "agent"},
}


def _imported_layers(path: Path) -> dict[str, int]:
    """Each layer of ours that ``path`` imports, with the line of the first import."""
    found: dict[str, int] = {}
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        else:
            continue
        for name in names:
            top = name.split(".")[0]
            if top in OURS:
                found.setdefault(top, node.lineno)
    return found


@pytest.mark.parametrize("layer", OURS)
def test_a_layer_imports_only_the_layers_below_it(layer):
    wrong = []
    for path in sorted((ROOT / layer).rglob("*.py")):
        for other, line in _imported_layers(path).items():
            if other != layer and other not in MAY_IMPORT[layer]:
                wrong.append(f"{path.relative_to(ROOT)}:{line} imports {other}")
    assert not wrong, "\n".join(wrong)


def test_the_check_sees_an_import_inside_a_function(tmp_path):
    module = tmp_path / "m.py"
    module.write_text("def f():\n    from playpen.cli import main\n    import planner.solve\n")
    assert _imported_layers(module) == {"playpen": 2, "planner": 3}
