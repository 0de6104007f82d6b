"""The stages of ``algorithms`` import downwards only, and features live in one place."""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ALGORITHMS = Path(__file__).resolve().parents[2] / "algorithms"
#: What each stage may import besides itself. Everything may import the shared bottom,
#: ``geometry`` and ``standards``, which import nothing of the package.
BOTTOM = {"geometry", "standards"}
ALLOWED = {
    "geometry": set(),
    "standards": set(),
    "model": BOTTOM,
    "drawing": BOTTOM,
    "features": BOTTOM | {"model", "drawing"},
}


def stage_of(path: Path) -> str:
    parts = path.relative_to(ALGORITHMS).with_suffix("").parts
    return parts[0]


def imported_stages(path: Path) -> set[str]:
    """The stages of ``algorithms`` a module imports (relative imports, resolved)."""
    package = path.relative_to(ALGORITHMS).parent.parts
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if not isinstance(node, ast.ImportFrom) or node.level == 0:
            continue
        base = list(package[:len(package) - (node.level - 1)]) if node.level > 1 else \
            list(package)
        target = base + (node.module.split(".") if node.module else [])
        names = [alias.name for alias in node.names] if not target else []
        found.update(target[:1] or names)
    return found


@pytest.mark.parametrize("path", sorted(p for p in ALGORITHMS.rglob("*.py")
                                        if stage_of(p) in ALLOWED), ids=str)
def test_no_stage_imports_upwards(path):
    stage = stage_of(path)
    assert imported_stages(path) - {stage} <= ALLOWED[stage]


def test_decisions_take_features_from_features_not_from_each_other():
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
