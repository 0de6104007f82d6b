"""The dimensions and the ``dimensioning`` record of report.json (REPORT-SCHEMA.md), and
(report.md words them, :mod:`.report`): each annotation with its values, what it measures
in model terms, source, datum, tolerance, the TechDraw object that carries it, where it
is drawn, and why it is there in words."""
from __future__ import annotations

from collections.abc import Mapping

from ..dimensioning.items import DimensionScheme
from ..drawing.dimension_strokes import dimension_strokes
from ..drawing.primitives import Dimension, Drawing
from ..features.measures import CircleMeasure, LinearMeasure, Measure
from .wording import sentence, worded

__all__ = ["dimension_entries", "dimensioning_record", "measure_record"]


def _rounded(values, digits: int = 3) -> list[float]:
    return [round(float(v), digits) for v in values]


def measure_record(measure: Measure) -> dict:
    """What a dimension measures, model mm, as report.json's ``measures``: a linear
    measure's ``axis`` and where its ends lie along it (``from``, ``to``); a circle's
    ``centre``, ``normal`` (its axis, not named so: ``axis`` is a linear direction) and
    ``radius``; an angle's two straight ``lines``, each by two points. A reader (the
    TechDraw page's tests) can check from it what the page's references measure."""
    if isinstance(measure, LinearMeasure):
        start, end = measure.positions()
        return {"axis": _rounded(measure.axis, 6), "from": round(start, 6),
                "to": round(end, 6)}
    if isinstance(measure, CircleMeasure):
        return {"centre": _rounded(measure.centre, 6), "normal": _rounded(measure.axis, 6),
                "radius": round(float(measure.radius), 6)}
    return {"lines": [[_rounded(p, 6) for p in line] for line in measure.lines]}


def _drawn(dimension: Dimension | None) -> dict:
    """Where ``dimension`` is on the sheet: its defining points, and its strokes as drawn
    (:func:`.dimension_strokes`: a dimension line stops inside its arrows or, with
    ``arrows_outside``, runs on past them; a leader starts inside its arrow; an angle's
    arc), so that a checker can redraw the sheet from the report alone."""
    if dimension is None:
        return {"text_box": None, "dimension_line": None, "extension_lines": [], "leader": None,
                "arrows_outside": None, "drawn_lines": [], "dimension_arc": None,
                "placement": None, "run": None}
    strokes = dimension_strokes(dimension)
    lines = [{"role": role, "points": [_rounded(start), _rounded(end)]}
             for role, start, end in strokes.lines]
    if strokes.leader:
        lines.append({"role": "leader", "points": [_rounded(p) for p in strokes.leader]})
    arc = strokes.arc
    return {"text_box": _rounded(dimension.text_box()),
            "dimension_line": [_rounded(p) for p in dimension.dimension_line],
            "extension_lines": [[_rounded(p) for p in line]
                                for line in dimension.extension_lines],
            "leader": [_rounded(p) for p in dimension.leader] or None,
            "arrows_outside": dimension.arrows_outside,
            "drawn_lines": lines,
            "dimension_arc": None if arc is None else {
                "centre": _rounded(arc.centre), "radius": round(arc.radius, 3),
                "start_deg": round(arc.start_deg, 3), "sweep_deg": round(arc.sweep_deg, 3)},
            "placement": dimension.strategy or None,
            "run": None if dimension.run is None else {
                "name": dimension.run.run, "origin": _rounded(dimension.dimension_line[0]),
                "draws_from": _rounded(dimension.run.draws_from),
                "origin_circle": None if strokes.origin is None else {
                    "centre": _rounded(strokes.origin.centre),
                    "radius": round(strokes.origin.radius, 3)}}}


def dimension_entries(scheme: DimensionScheme, drawing: Drawing,
                      techdraw: Mapping[str, str] | None = None) -> list[dict]:
    """One entry per item of the scheme, in its order (Hard Interfaces first), with
    where the sheet draws it (None while it is not placed) and its TechDraw object."""
    drawn = {d.name: d for d in drawing.dimensions if d.name}
    techdraw = techdraw or {}
    entries = []
    for item in scheme.items:
        entry = {"name": item.name, **item.callout.as_report(), "view": item.view,
                 "references": list(item.references), "measures": measure_record(item.measure),
                 "source": item.source.as_report(), "function_class": item.function_class,
                 "datum": item.datum, **_drawn(drawn.get(item.name)),
                 "techdraw": techdraw.get(item.name), "reason": sentence(item.reason)}
        entry["value"] = round(entry["value"], 6)
        entries.append(entry)
    return entries


def dimensioning_record(scheme: DimensionScheme, timings: Mapping[str, float]) -> dict:
    """REPORT-SCHEMA's ``dimensioning``: the datum per direction and why, whether the
    scheme is complete, what is undetermined and what stated twice, Hillyard's W."""
    return {
        "datums": [{"direction": r.parameters.get("direction"), "faces":
                    list(r.parameters.get("faces") or ()), "why": sentence(r),
                    "scheme": worded(r.parameters.get("scheme")),
                    "symmetric": r.symmetric} for r in scheme.datums],
        "complete": scheme.complete,
        "undetermined": list(scheme.undetermined),
        "redundant": list(scheme.redundant),
        "omitted": list(scheme.omitted),
        "hillyard": [dict(h) for h in scheme.hillyard],
        "count": len(scheme.items),
        "timings": {k: round(v, 4) for k, v in timings.items() if k.startswith("dimension")},
    }

