"""Cutting the solid for a section with FreeCAD's kernel (the cut half of
:class:`algorithms.kernel.Kernel`).

A removal (``algorithms.kernel.Removal``) takes away the material in front of a depth,
everywhere or inside a region of the view: here it is a prism, cut from the solid by a
boolean; the faces left on the cutting planes come back as loops of lines and arcs in the
view for the core to hatch (``algorithms.sections.views``).
"""
from __future__ import annotations

import math

import FreeCAD
import numpy as np
import Part

from algorithms.drawing.primitives import Arc, Line, LineKind
from algorithms.drawing.views import ViewSpec
from algorithms.kernel import KernelError, Removal

__all__ = ["cut_away", "cut_faces", "view_loops", "FUZZY_MM"]

#: The fuzzy value (mm) of the boolean tried when the exact one leaves the part whole.
FUZZY_MM = 1e-5


def _view_extent(solid: Part.Shape, spec: ViewSpec) -> tuple[np.ndarray, np.ndarray]:
    """The solid's box corners in view coordinates (u, v, depth): its low and high ends."""
    box = solid.BoundBox
    corners = np.array([(x, y, z) for x in (box.XMin, box.XMax) for y in (box.YMin, box.YMax)
                        for z in (box.ZMin, box.ZMax)])
    frame = np.array([spec.right, spec.up, spec.direction], dtype=float)
    local = corners @ frame.T
    return local.min(axis=0), local.max(axis=0)


def _removal_prism(solid: Part.Shape, spec: ViewSpec, removal: Removal) -> Part.Shape:
    """The prism ``removal`` takes away: its region (or all the view, with room to spare)
    from its depth to beyond the solid's nearest point."""
    low, high = _view_extent(solid, spec)
    margin = 0.1 * float(np.max(high - low)) + 1.0
    u0, v0, u1, v1 = removal.region or (low[0], low[1], high[0], high[1])
    u0, v0 = max(u0, low[0] - margin), max(v0, low[1] - margin)
    u1, v1 = min(u1, high[0] + margin), min(v1, high[1] + margin)
    right, up, d = (np.asarray(v, dtype=float) for v in (spec.right, spec.up, spec.direction))
    corners = [FreeCAD.Vector(*(u * right + v * up + removal.depth * d))
               for u, v in ((u0, v0), (u1, v0), (u1, v1), (u0, v1), (u0, v0))]
    height = float(high[2] - removal.depth + margin)
    return Part.Face(Part.makePolygon(corners)).extrude(FreeCAD.Vector(*(d * height)))


def cut_away(solid: Part.Shape, spec: ViewSpec, removals) -> Part.Shape:
    """What is left of ``solid`` when ``removals`` are taken away: a solid, or a compound
    solid of the pieces the cut parts it into."""
    prisms = [_removal_prism(solid, spec, r) for r in removals]
    tool = prisms[0].fuse(prisms[1:]) if len(prisms) > 1 else prisms[0]
    remaining = solid.cut(tool)
    if _left_whole(solid, remaining):
        # OCCT's boolean sometimes leaves an imported part whole (faces that meet within
        # their tolerance, not exactly); a fuzzy boolean cuts it.
        remaining = solid.cut(tool, max(FUZZY_MM, 10 * solid.getTolerance(1)))
    if remaining.isNull() or not remaining.Solids:
        raise KernelError("the section plane leaves nothing of the part behind it: "
                              "choose a plane that passes through the part")
    if _left_whole(solid, remaining):
        raise KernelError("the kernel's boolean left the part whole on this cutting plane "
                              "(OCCT could not cut its surfaces there, even fuzzily): a plane "
                              "elsewhere may cut")
    # The cut may part the material behind the planes into pieces; all of them are drawn.
    pieces = remaining.Solids
    return pieces[0] if len(pieces) == 1 else Part.CompSolid(pieces)


def _left_whole(solid: Part.Shape, remaining: Part.Shape) -> bool:
    return not remaining.isNull() and bool(remaining.Solids) \
        and remaining.Volume >= solid.Volume * (1 - 1e-7)


def cut_faces(cut: Part.Shape, spec: ViewSpec, depth: float, tolerance: float = 1e-4) -> list:
    """The faces of the cut solid that lie on the cutting plane at ``depth``."""
    n = np.asarray(spec.direction, dtype=float)
    found = []
    for face in cut.Faces:
        if not isinstance(face.Surface, Part.Plane):
            continue
        axis = np.array(face.Surface.Axis)
        centre = np.array(face.CenterOfMass)
        if abs(abs(float(axis @ n)) - 1.0) < 1e-9 and abs(float(centre @ n) - depth) < tolerance:
            found.append(face)
    return found


def _view_curves(edge, spec: ViewSpec, deflection: float) -> list:
    """One edge of a face square to the view, in view coordinates: a line, an arc, or
    for other curves a polyline's segments."""
    def seen(v):
        return tuple(map(float, spec.project(np.array([[v.x, v.y, v.z]]))[0]))

    curve = edge.Curve
    if isinstance(curve, (Part.Line, Part.LineSegment)):
        return [Line(seen(edge.Vertexes[0].Point), seen(edge.Vertexes[-1].Point),
                     LineKind.VISIBLE)]
    if isinstance(curve, Part.Circle):
        centre = seen(curve.Center)
        if edge.isClosed():
            return [Arc(centre, curve.Radius, 0.0, 360.0, LineKind.VISIBLE)]
        a, b = seen(edge.valueAt(edge.FirstParameter)), seen(edge.valueAt(edge.LastParameter))
        start = math.degrees(math.atan2(a[1] - centre[1], a[0] - centre[0]))
        end = math.degrees(math.atan2(b[1] - centre[1], b[0] - centre[0]))
        # The edge runs counter-clockwise about its axis: so in the view when the axis
        # points to the viewer.
        if float(np.dot(tuple(curve.Axis), spec.direction)) < 0:
            start, end = end, start
        return [Arc(centre, curve.Radius, start, end, LineKind.VISIBLE)]
    points = [seen(v) for v in edge.discretize(Deflection=deflection)]
    return [Line(a, b, LineKind.VISIBLE) for a, b in zip(points, points[1:])]


def view_loops(faces, spec: ViewSpec, deflection: float) -> list[list]:
    return [[c for edge in wire.Edges for c in _view_curves(edge, spec, deflection)]
            for face in faces for wire in face.Wires]
