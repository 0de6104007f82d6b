"""The architecture's rules, checked on the source itself (docs/adr/0007-pipeline.md).

- ``algorithms/`` never imports FreeCAD (or its GUI): what needs the kernel goes through
  ``algorithms.kernel.Kernel``.
- Its packages are layered by stage; a module imports only its own package and lower
  layers, never a higher one nor a neighbour of the same layer.
- No import cycles, in ``algorithms/`` or in ``supermodel_wb/`` (imports inside functions
  count: a late import only hides a cycle).
- Features (bores, parallel-surface sets) are taken from ``features``, never from
  another decision module.
- At most six modules at the top of ``algorithms/``; no function over 80 lines.
"""
from __future__ import annotations

import ast
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
ALGORITHMS = REPO / "algorithms"

#: Lowest first. A unit (a sub-package or a top-level module) may import units of a lower
#: layer and itself, nothing else.
LAYERS: tuple[frozenset[str], ...] = tuple(frozenset(names) for names in (
    ("geometry", "standards", "progress"),
    ("model", "drawing"),
    ("features", "options"),
    ("hidden_lines",),
    ("kernel",),
    ("decisions",),
    ("sections",),
    ("annotation",),
    ("dimensioning",),
    ("sheet",),
    ("output",),
    ("pipeline",),
))
FREECAD_MODULES = {"FreeCAD", "FreeCADGui", "Part", "TechDraw", "TechDrawGui", "Mesh",
                   "PySide", "PySide2", "Draft", "importCSG", "Import"}
MAX_FUNCTION_LINES = 80
MAX_TOP_LEVEL_MODULES = 6


def _layer_of(unit: str) -> int:
    for index, names in enumerate(LAYERS):
        if unit in names:
            return index
    raise AssertionError(f"algorithms/{unit} is in no layer: add it to LAYERS and the ADR")


def _module_name(path: pathlib.Path) -> str:
    parts = list(path.relative_to(REPO).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _imports(path: pathlib.Path) -> set[str]:
    """Every module ``path`` imports, anywhere in it, as absolute dotted names."""
    package = _module_name(path).split(".")
    if path.name != "__init__.py":
        package = package[:-1]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else []
            stem = ".".join(base + ([node.module] if node.module else []))
            found.add(stem)
            # ``from . import x`` and ``from .pkg import module`` may name modules.
            found.update(f"{stem}.{alias.name}" for alias in node.names)
    return found


def _sources(folder: str) -> dict[str, pathlib.Path]:
    return {_module_name(p): p for p in sorted((REPO / folder).rglob("*.py"))}


def _internal_graph(folder: str) -> dict[str, set[str]]:
    modules = _sources(folder)
    return {name: {m for m in _imports(path) if m in modules and m != name}
            for name, path in modules.items()}


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle of ``graph``, or None."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for target in sorted(graph[node]):
            if state.get(target) == 1:
                return stack[stack.index(target):] + [target]
            if target not in state and (found := visit(target)):
                return found
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state and (found := visit(node)):
            return found
    return None


def _unit(module: str) -> str:
    return module.split(".")[1]


def test_the_core_never_imports_freecad():
    offenders = {name: sorted(m for m in _imports(path) if m.split(".")[0] in FREECAD_MODULES)
                 for name, path in _sources("algorithms").items()}
    assert {k: v for k, v in offenders.items() if v} == {}


def _upward_imports(imports: dict[str, set[str]]) -> list[str]:
    """"m imports t" for each import of a unit of the same or a higher layer."""
    wrong = []
    for name, targets in imports.items():
        if name == "algorithms":
            continue
        unit = _unit(name)
        for target in sorted(targets):
            if not target.startswith("algorithms.") or _unit(target) == unit:
                continue
            if _layer_of(_unit(target)) >= _layer_of(unit):
                wrong.append(f"{name} imports {target}")
    return wrong


def test_no_lower_layer_imports_a_higher_one():
    assert _upward_imports({n: _imports(p) for n, p in _sources("algorithms").items()}) == []


@pytest.mark.parametrize("folder", ["algorithms", "supermodel_wb"])
def test_no_import_cycles(folder):
    assert _cycle(_internal_graph(folder)) is None


def test_the_rules_see_an_upward_import_and_a_cycle():
    """The checks above can fail: an upward import, a neighbour's and a cycle are found."""
    assert _upward_imports({"algorithms.model.brep": {"algorithms.pipeline",
                                                      "algorithms.drawing.views",
                                                      "algorithms.geometry",
                                                      "algorithms.model.surfaces"}}) == [
        "algorithms.model.brep imports algorithms.drawing.views",
        "algorithms.model.brep imports algorithms.pipeline"]
    relative = _imports(ALGORITHMS / "sections" / "plan.py")
    assert "algorithms.kernel" in relative and "algorithms.sections.views" in relative
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set()}) is None


def test_decisions_take_features_from_features_not_from_each_other():
    """Bores and parallel-surface sets are recognised once, in ``features``."""
    features = set()
    for path in (ALGORITHMS / "features").glob("*.py"):
        for node in ast.parse(path.read_text(encoding="utf-8")).body:
            if isinstance(node, ast.Assign) and any(
                    getattr(t, "id", None) == "__all__" for t in node.targets):
                features.update(ast.literal_eval(node.value))
    assert {"Bore", "bores", "twins_shown", "whole_surfaces", "normal_planes",
            "relative_distances"} <= features
    for path in (ALGORITHMS / "decisions").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                assert not {a.name for a in node.names} & features, (path.name, node.module)


def test_few_modules_at_the_top_of_the_core():
    top = sorted(p.stem for p in ALGORITHMS.glob("*.py") if p.name != "__init__.py")
    assert len(top) <= MAX_TOP_LEVEL_MODULES, top
    for unit in top + [p.name for p in ALGORITHMS.iterdir() if (p / "__init__.py").exists()]:
        _layer_of(unit)


def test_no_function_is_longer_than_80_lines():
    long = []
    for folder in ("algorithms", "supermodel_wb", "tests", "tools"):
        for path in sorted((REPO / folder).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    length = node.end_lineno - node.lineno + 1
                    if length > MAX_FUNCTION_LINES:
                        long.append(f"{path.relative_to(REPO)}:{node.lineno} {node.name} "
                                    f"({length} lines)")
    assert long == []
