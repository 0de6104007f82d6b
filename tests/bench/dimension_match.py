"""Match the dimension values a drawing states against a human draughtsman's.

Plain Python, no FreeCAD. A value is a (kind, number) pair: kind is one of the report's
dimension kinds ("linear", "diameter", "radius", "angle"); number in mm or degrees. The
human's are counted as distinct values (the same 35 mm diameter on two bores is one
value to state), so a drawing that states each value once scores 100 %.
"""
from __future__ import annotations

from dataclasses import dataclass

#: Two values are the same to 0.01 mm or 0.01 degree (the human files give two decimals).
VALUE_TOLERANCE = 0.01
KINDS = ("linear", "diameter", "radius", "angle")


@dataclass(frozen=True, order=True)
class DimensionValue:
    kind: str
    value: float

    def __str__(self) -> str:
        symbol = {"diameter": "Ø", "radius": "R", "angle": "∠", "linear": ""}[self.kind]
        unit = "°" if self.kind == "angle" else ""
        return f"{symbol}{self.value:g}{unit}"


def report_kind(human_kind: str) -> str:
    """A human dimension's kind in the report's words: the STEP names ("linear
    distance", "curve length", "thickness" ...) are all read as linear, but the round and
    angular ones."""
    name = human_kind.lower()
    if "diameter" in name:
        return "diameter"
    if "radius" in name:
        return "radius"
    if "angle" in name or "angular" in name:
        return "angle"
    return "linear"


def _same(a: DimensionValue, b: DimensionValue) -> bool:
    return a.kind == b.kind and abs(a.value - b.value) <= VALUE_TOLERANCE + 1e-9


def distinct_values(values) -> list[DimensionValue]:
    """``values`` without repeats (same kind, equal to the tolerance), sorted."""
    distinct: list[DimensionValue] = []
    for value in sorted(values):
        if not any(_same(value, seen) for seen in distinct):
            distinct.append(value)
    return distinct


def human_values(dims: dict) -> list[DimensionValue]:
    """The distinct values of a ``*.dims.json``'s dimensions that have one (a location
    given only by a tolerance or a datum has no value to state)."""
    return distinct_values(
        DimensionValue(report_kind(d["kind"] or d.get("name") or ""), round(d["value"], 6))
        for d in dims["dimensions"] if d.get("value") is not None)


def report_values(report: dict) -> list[DimensionValue]:
    """The values of a drawing's ``report.json`` dimensions."""
    return [DimensionValue(d["kind"], float(d["value"])) for d in report.get("dimensions", [])]


@dataclass(frozen=True)
class Match:
    found: tuple[DimensionValue, ...]
    missing: tuple[DimensionValue, ...]

    @property
    def share(self) -> float:
        total = len(self.found) + len(self.missing)
        return len(self.found) / total if total else 1.0


def match(human: list[DimensionValue], stated) -> Match:
    """Which of the ``human`` values ``stated`` gives (same kind, equal to the tolerance)."""
    stated = list(stated)
    found = tuple(h for h in human if any(_same(h, s) for s in stated))
    return Match(found, tuple(h for h in human if h not in found))
