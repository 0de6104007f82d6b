"""Our written DXF read back as what a CAD reader sees, independently of the writer.

The R12 entities drawn (``LINE``, ``ARC``, ``CIRCLE``, ``POLYLINE`` with its ``VERTEX``
entities) are parsed from the group codes and sampled into points in sheet mm (a DXF's y
runs up already), each as a :class:`tests.drawn_svg.DrawnElement` whose kind is its layer
(``VISIBLE`` is ``visible``). An ARC runs counter-clockwise from its start angle (50) to
its end angle (51); one whose two angles are equal as written has no sweep a reader can
rely on (some draw nothing, some a whole circle), so it counts as empty here.
"""
from __future__ import annotations

import math

import numpy as np

from tests.drawn_svg import SAMPLE_SPACING_MM, DrawnElement, densified

__all__ = ["dxf_entities", "dxf_elements", "empty_entities"]

_STROKED = ("LINE", "ARC", "CIRCLE", "POLYLINE")


def dxf_entities(text: str) -> list[tuple[str, dict[str, str], list[tuple[float, float]]]]:
    """Each entity of the ENTITIES section: its type, its group codes (the last value of
    each) and, for a POLYLINE, its vertices."""
    lines = text.splitlines()
    pairs = list(zip((c.strip() for c in lines[::2]), (v.strip() for v in lines[1::2])))
    start = pairs.index(("2", "ENTITIES"))
    entities: list[tuple[str, dict[str, str], list]] = []
    for code, value in pairs[start + 1:]:
        if code == "0":
            if value in ("ENDSEC", "EOF"):
                break
            if value == "VERTEX" and entities and entities[-1][0] == "POLYLINE":
                entities[-1][2].append([None, None])
            elif value != "SEQEND":
                entities.append((value, {}, []))
            continue
        entity, groups, vertices = entities[-1]
        if vertices and code in ("10", "20"):
            vertices[-1][int(code == "20")] = float(value)
        elif not vertices:
            groups[code] = value
    return [(kind, groups, [tuple(v) for v in vertices]) for kind, groups, vertices in entities]


def _points(kind: str, groups: dict[str, str], vertices: list) -> np.ndarray:
    """Points along one entity, sheet mm; none for an ARC of no sweep."""
    number = {code: float(value) for code, value in groups.items()
              if code in ("10", "20", "11", "21", "40", "50", "51", "70")}
    if kind == "LINE":
        return np.array([[number["10"], number["20"]], [number["11"], number["21"]]])
    if kind == "POLYLINE":
        points = np.array(vertices, float).reshape(-1, 2)
        closed = int(number.get("70", 0)) & 1
        return np.vstack([points, points[:1]]) if closed and len(points) else points
    start, sweep = 0.0, 2 * math.pi
    if kind == "ARC":
        start = math.radians(number["50"])
        sweep = math.radians((number["51"] - number["50"]) % 360.0)
        if sweep == 0.0:
            return np.zeros((0, 2))
    radius = number["40"]
    t = start + np.linspace(0.0, sweep, max(2, math.ceil(radius * sweep / SAMPLE_SPACING_MM) + 1))
    return np.c_[number["10"] + radius * np.cos(t), number["20"] + radius * np.sin(t)]


def dxf_elements(text: str) -> list[DrawnElement]:
    """The stroked entities, sampled, each with its layer as kind (lower case)."""
    return [DrawnElement(groups.get("8", "").lower(), None, (densified(points),))
            for kind, groups, vertices in dxf_entities(text) if kind in _STROKED
            for points in [_points(kind, groups, vertices)]]


def empty_entities(text: str) -> list[str]:
    """The stroked entities that draw nothing: a LINE or POLYLINE of no length, a CIRCLE
    of no radius, an ARC whose two angles are written equal."""
    return [f"{kind} {groups}" for kind, groups, vertices in dxf_entities(text)
            if kind in _STROKED
            and DrawnElement("", None, (_points(kind, groups, vertices),)).length() == 0.0]
