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


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _our_modules() -> dict[str, Path]:
    return {
        _module_name(path): path for layer in OURS for path in sorted((ROOT / layer).rglob("*.py"))
    }


def _imports(path: Path, modules: dict[str, Path]) -> set[str]:
    """The modules of ours that ``path`` imports (``from package import module`` counts
    as importing the module)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names if alias.name in modules)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module in modules:
            found.add(node.module)
            found.update(
                f"{node.module}.{alias.name}"
                for alias in node.names
                if f"{node.module}.{alias.name}" in modules
            )
    return found


def test_no_module_imports_itself_round_a_circle():
    import networkx as nx

    modules = _our_modules()
    graph = nx.DiGraph()
    for name, path in modules.items():
        graph.add_node(name)
        graph.add_edges_from((name, other) for other in _imports(path, modules) if other != name)
    cycles = list(nx.simple_cycles(graph))
    assert not cycles, "import circles: " + "; ".join(" -> ".join(c) for c in cycles[:5])


APPLICATION = ("base", "playpen.measure", "playpen.stages", "playpen.report", "pipeline")
"""The application's own layers, lowest first: the base modules (config, errors, run
folder, records, pool), what only tests and benchmarks use (measure), the stages, the
report, then the pipeline (and its pushes, the Gymnasium registration, the sweeps) and
the command line (and its entry point, and the docs' references generated from it)."""


def _application_layer(module: str) -> int:
    for level, prefix in enumerate(APPLICATION):
        if module.startswith(prefix + ".") or module == prefix:
            return level
    top = (
        "playpen.pipeline",
        "playpen.pushes",
        "playpen.envs",
        "playpen.cli",
        "playpen.launch",
        "playpen.__main__",
        "playpen.reference",
    )
    if module in top or module.startswith("playpen.sweep"):
        return len(APPLICATION) - 1
    return 0


def test_the_application_imports_downwards_too():
    """Stages never import the report, the pipeline or the CLI; the report never the
    pipeline or the CLI; the base modules none of these."""
    modules = _our_modules()
    wrong = []
    for name, path in modules.items():
        if not name.startswith("playpen"):
            continue
        mine = _application_layer(name)
        for other in _imports(path, modules):
            if other.startswith("playpen") and _application_layer(other) > mine:
                wrong.append(f"{name} imports {other}")
            elif other.startswith("playpen.measure.") and _application_layer(name) != 1:
                wrong.append(f"{name} imports {other} (for tests and benchmarks only)")
    assert not wrong, "\n".join(wrong)


def test_tests_import_only_the_support_module_and_the_project():
    here = Path(__file__).resolve().parent
    for path in sorted(here.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            names = []
            if isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            elif isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            for name in names:
                if name == "tests" or name.startswith("tests."):
                    assert name == "tests.support", f"{path.name} imports {name}"
