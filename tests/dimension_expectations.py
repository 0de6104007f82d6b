"""Does a drawing state what a draughtsman must, and nothing twice?

Pure Python over report.json ``dimensions`` entries (keys in REPORT-SCHEMA.md) and the
expected lists of ``resources/examples/expected_dimensions.json``. A value is stated when
some entry's ``values`` holds the same kind and value within ``TOLERANCE``.
"""
from __future__ import annotations

import json
import os

TOLERANCE = 0.01
EXPECTED_PATH = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                             "resources", "examples", "expected_dimensions.json")


def expected_dimensions(part: str, path: str = EXPECTED_PATH) -> list[dict]:
    """The expected list of one part (by its example name)."""
    with open(path, encoding="utf-8") as handle:
        return json.load(handle)["parts"][part]["dimensions"]


def stated_values(entry: dict) -> list[dict]:
    """Every {kind, value} one annotation states; an entry without ``values`` states its
    first value only."""
    return entry.get("values") or [{"kind": entry["kind"], "value": entry["value"]}]


def same_value(a: dict, b: dict) -> bool:
    return a["kind"] == b["kind"] and abs(float(a["value"]) - float(b["value"])) <= TOLERANCE


def _accepted(item: dict) -> list[dict]:
    """The values that state an expected item: its own and those from other datums."""
    return [item] + list(item.get("alternatives") or [])


def missing(expected: list[dict], report_dimensions: list[dict]) -> list[dict]:
    """The expected items no annotation states.

    One stated value serves one expected item, except that an annotation of count n
    ("2× Ø10") serves up to n: so two equal sizes of different features need two
    statements or one multiplied one. The pairing is a maximum matching, so an item that
    could take either of two statements never starves another.
    """
    slots = [value for entry in report_dimensions for value in stated_values(entry)
             for _ in range(max(1, int(entry.get("count") or 1)))]
    options = [[s for s, value in enumerate(slots) if any(same_value(a, value)
                                                          for a in _accepted(item))]
               for item in expected]
    owner: dict[int, int] = {}

    def assign(item: int, seen: set[int]) -> bool:
        for slot in options[item]:
            if slot in seen:
                continue
            seen.add(slot)
            if slot not in owner or assign(owner[slot], seen):
                owner[slot] = item
                return True
        return False

    return [item for index, item in enumerate(expected) if not assign(index, set())]


def _axis(entry: dict) -> list[float] | None:
    measures = entry.get("measures") or {}
    return measures.get("axis")


def _same_feature(a: dict, b: dict) -> bool:
    """Whether two annotations may measure the same thing: they share a face or edge
    along one line (a hole's centre located along x and along y is two locations), or,
    lacking references, nothing tells them apart but a linear direction."""
    refs_a, refs_b = set(a.get("references") or ()), set(b.get("references") or ())
    axis_a, axis_b = _axis(a), _axis(b)
    along_one_line = not (axis_a and axis_b) or \
        abs(sum(p * q for p, q in zip(axis_a, axis_b))) > 0.999
    if refs_a and refs_b:
        return bool(refs_a & refs_b) and along_one_line   # a hole located along x and y
    return along_one_line


def stated_twice(report_dimensions: list[dict]) -> list[dict]:
    """Values stated by two annotations of the same feature: [{kind, value, names}], one
    per repeated value and pair of annotations, in drawing order."""
    repeats = []
    for i, first in enumerate(report_dimensions):
        for second in report_dimensions[i + 1:]:
            if not _same_feature(first, second):
                continue
            for value in stated_values(first):
                if any(same_value(value, other) for other in stated_values(second)):
                    repeats.append({"kind": value["kind"], "value": value["value"],
                                    "names": [first.get("name"), second.get("name")]})
    return repeats
