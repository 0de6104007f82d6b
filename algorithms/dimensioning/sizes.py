"""The sizes of the scheme: each feature's own parameters, stated once (9.2, 11.4-11.5).

- a hole, or a pattern of equal holes, is one note on the view along its axis: "4× Ø9
  THRU ⌴Ø15 ↧9", "M10 ↧15", "6× Ø6 EQS"; a pitch circle adds its diameter (PCD); the
  Levels of a hole's own faces (a counterbore's step, a blind hole's floor) are fixed by
  its note, so the location scheme must not state them again;
- a form feature's radii, diameters and chamfers are stated here, equal ones once
  ("4× R3", "2× 1×45°"); its linear sizes (a slot's width, a pocket's depth) become
  struts of the chain along their direction (:mod:`.locations`), so a size that is also
  a step between Levels is stated once;
- an arc no feature explains (a lug's end round a hole, a blend that is no fillet) gets
  its radius, and its centre becomes a Level to locate: the Dormant Node axiom (9.2),
  which also says a blend's tangent Nodes are not located at all.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..annotation.callouts import (Callout, CalloutStyle, HoleNote, chamfer_callout,
                                   dimension_callout, hole_callout, thread_callout)
from ..features.holes import Hole, HoleFeatures
from ..features.measures import CircleMeasure, FormFeature
from ..features.parallel_surfaces import whole_surfaces
from ..model.brep import BRepModel, SurfaceKind

__all__ = ["SizeStatement", "hole_statements", "form_statements", "arc_statements",
           "BLEND_KINDS"]

BLEND_KINDS = ("fillet", "round")
_DIAMETER_KINDS = ("turned_diameter", "boss")


@dataclass(frozen=True)
class SizeStatement:
    """A size to state before its view is known: the callout, the measure of its first
    value, the faces it sizes, the feature code, ``prefer`` the view relation it wants
    ("along" or "across" its axis, in order) for a circle, ``leader`` for a note, and
    ``fixed_planes`` the plane faces whose Levels it fixes (a hole's own steps), with
    ``entry`` the position they hang from, along ``axis``."""

    callout: Callout
    measure: object
    faces: tuple[str, ...]
    feature: str
    prefer: tuple[str, ...] = ("along", "across")
    leader: bool = False
    internal: bool | None = None
    axis: tuple[float, float, float] | None = None
    entry_axis: tuple[float, float, float] | None = None


def _note(hole: Hole, count: int, equally_spaced: bool) -> HoleNote:
    treatment = hole.entry
    return HoleNote(
        hole.diameter, count, through=hole.kind == "through",
        depth=hole.depth if hole.kind == "blind" else None,
        counterbore_diameter=treatment.diameter if treatment and treatment.kind == "counterbore" else None,
        counterbore_depth=treatment.depth if treatment and treatment.kind == "counterbore" else None,
        countersink_diameter=treatment.diameter if treatment and treatment.kind == "countersink" else None,
        countersink_angle=treatment.angle_deg if treatment and treatment.kind == "countersink" else None,
        equally_spaced=equally_spaced)


def _hole_callout(hole: Hole, count: int, equally_spaced: bool, style: CalloutStyle) -> Callout:
    if hole.thread is not None and hole.entry is None:
        return thread_callout(hole.thread.designation, style, count=count,
                              depth=hole.depth if hole.kind == "blind" else None)
    return hole_callout(_note(hole, count, equally_spaced), style)


def hole_statements(found: HoleFeatures, style: CalloutStyle) -> list[SizeStatement]:
    """One note per pattern or single hole, and a pitch circle's diameter."""
    grouped = {h for pattern in found.patterns for h in pattern.holes}
    groups = [(p.holes, p.kind == "pitch_circle" and p.layout.equally_spaced, p)
              for p in found.patterns]
    groups += [((h,), False, None) for h in found.holes if h not in grouped]
    statements = []
    for members, equally_spaced, pattern in groups:
        first = members[0]
        faces = tuple(sorted({f for h in members for f in h.faces}))
        measure = CircleMeasure(first.entry_point, first.axis, first.diameter / 2)
        statements.append(SizeStatement(
            _hole_callout(first, len(members), equally_spaced, style), measure, faces,
            first.code, ("along", "across"), True, True, first.axis, first.axis))
        if pattern is not None and pattern.kind == "pitch_circle":
            circle = pattern.layout
            statements.append(SizeStatement(
                dimension_callout("diameter", circle.diameter, style),
                CircleMeasure(circle.centre, pattern.axis, circle.diameter / 2), faces,
                "pitch_circle", ("along",), False, None, pattern.axis, first.axis))
    return statements


def form_statements(features: tuple[FormFeature, ...], style: CalloutStyle
                    ) -> tuple[list[SizeStatement], list[tuple[FormFeature, object]]]:
    """(radii, diameters and chamfers, equal ones grouped; the linear sizes as
    (feature, size) for the chains)."""
    groups: dict[tuple, list[FormFeature]] = {}
    linear: list[tuple[FormFeature, object]] = []
    for feature in features:
        groups.setdefault(feature.signature, []).append(feature)
    statements = []
    for members in groups.values():
        first = members[0]
        if first.kind in _DIAMETER_KINDS:
            statements += [_circle_statement(f, f.sizes[0], 1, style) for f in members]
            continue
        count = len(members)
        faces = tuple(sorted({face for f in members for face in f.faces}))
        if first.kind == "chamfer":
            leg, angle = first.sizes[0], first.sizes[1]
            # On a dimension line across its leg (ISO 129-1), which TechDraw measures too.
            statements.append(SizeStatement(chamfer_callout(leg.value, angle.value, style,
                                                            count=count),
                                            leg.measure, faces, "chamfer"))
            continue
        for size in first.sizes:
            if size.kind in ("radius", "diameter"):
                statements.append(_circle_statement(first, size, count, style, faces))
            elif size.kind == "linear":
                linear += [(f, f.sizes[first.sizes.index(size)]) for f in members]
    return statements, linear


def _circle_statement(feature: FormFeature, size, count: int, style: CalloutStyle,
                      faces: tuple[str, ...] | None = None) -> SizeStatement:
    measure = size.measure
    prefer = ("across", "along") if feature.kind == "turned_diameter" else ("along", "across")
    internal = None if feature.kind in BLEND_KINDS else feature.kind not in _DIAMETER_KINDS
    return SizeStatement(dimension_callout(size.kind, size.value, style, count=count), measure,
                         faces or feature.faces, feature.kind, prefer,
                         internal=internal, axis=measure.axis)


def arc_statements(model: BRepModel, explained: set[str], style: CalloutStyle
                   ) -> list[SizeStatement]:
    """A diameter for each whole cylinder no feature sized (a convex one on the view
    across its axis, as a shaft's), a radius for each part-turn one, the faces of one
    surface (a kernel may split it) once."""
    whole = {faces: axis for axis, faces in whole_surfaces(model)}
    in_whole = {f for faces in whole for f in faces}
    surfaces: dict[tuple, list] = {faces: list(faces) for faces in whole}
    for face in model.faces:
        if face.kind is SurfaceKind.CYLINDER and face.id not in in_whole:
            key = (round(face.surface.radius, 6), tuple(np.round(face.surface.origin, 6)),
                   tuple(np.round(np.abs(face.surface.axis), 6)))
            surfaces.setdefault(key, []).append(face.id)
    statements = []
    for key, faces in surfaces.items():
        first = model.face(faces[0])
        if first.kind is not SurfaceKind.CYLINDER or explained.intersection(faces):
            continue
        full = key in whole
        kind, value = ("diameter", 2 * first.surface.radius) if full else \
            ("radius", first.surface.radius)
        centre = next((model.edge(e).centre for f in faces for e in model.face(f).edge_ids()
                       if model.edge(e).centre is not None), first.surface.origin)
        statements.append(SizeStatement(
            dimension_callout(kind, value, style),
            CircleMeasure(tuple(map(float, centre)), first.surface.axis, first.surface.radius),
            tuple(sorted(faces)), "arc",
            ("across", "along") if full and first.convex else ("along", "across"),
            internal=(not first.convex) if full and first.convex is not None else None,
            axis=first.surface.axis))
    return statements
