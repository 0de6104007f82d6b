"""A section of the solid: the part behind a cutting plane, its cut faces, hatched (7.3.5, 8.5).

Algorithm D (``algorithms.sectioning``) says where to cut; this module does the cut with
the kernel (a boolean with the half-space in front of the plane) and turns the faces left
on the plane into loops of lines and arcs in the view, which ``algorithms.hatching`` hatches
at the decided angle and pitch. The lines of the cut solid come from our hidden-line core.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import FreeCAD
import numpy as np
import Part

from algorithms.drawing import Arc, Line, LineKind
from algorithms.hatching import HatchDecision, hatch_angle, hatch_extent, hatch_lines, hatch_pitch
from algorithms.hidden_lines import HiddenLineCore
from algorithms.ribs import find_ribs
from algorithms.views import ViewSpec

from .adapter import model_for_hidden_lines
from .errors import SuperModelError

__all__ = ["SectionView", "cut_behind", "cut_faces", "section_view"]


@dataclass(frozen=True)
class SectionView:
    """The lines of a sectional view (view coordinates), its hatching, and the evidence;
    ``ribs`` holds the evidence of the putative ribs of 8.3.3 as plain records, the ribs
    cut lengthwise (left unhatched, ``"rib": True``) first."""

    curves: tuple
    hatching: tuple
    angle: HatchDecision
    pitch: float
    cut_area: float
    ribs: tuple = ()


def cut_behind(solid: Part.Shape, point, normal) -> Part.Shape:
    """What is left of ``solid`` behind the plane through ``point`` whose ``normal`` points
    to the viewer: the half-space in front of the plane is taken away."""
    p, n = FreeCAD.Vector(*point), FreeCAD.Vector(*normal)
    front = Part.Face(Part.Plane(p, n)).makeHalfSpace(p + n)
    remaining = solid.cut(front)
    if remaining.isNull() or not remaining.Solids:
        raise SuperModelError("the section plane leaves nothing of the part behind it: "
                              "choose a plane that passes through the part")
    return max(remaining.Solids, key=lambda s: s.Volume)


def cut_faces(cut: Part.Shape, point, normal, tolerance: float = 1e-6) -> list:
    """The faces of the cut solid that lie on the cutting plane."""
    p, n = np.asarray(point, dtype=float), np.asarray(normal, dtype=float)
    found = []
    for face in cut.Faces:
        if not isinstance(face.Surface, Part.Plane):
            continue
        axis = np.array(face.Surface.Axis)
        centre = np.array(face.CenterOfMass)
        if abs(abs(float(axis @ n)) - 1.0) < 1e-9 and abs(float((centre - p) @ n)) < tolerance:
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


def section_view(solid: Part.Shape, spec: ViewSpec, point, scale: float) -> SectionView:
    """The sectional view of ``solid`` cut square to ``spec`` through ``point``: the cut
    solid's visible lines (ISO 128-50 leaves hidden lines out of sections) and the cut
    faces hatched by 8.5 at the drawing's ``scale``. Ribs cut lengthwise (8.3.3) are left
    out of the hatching, and the lines where they meet the hatched material, hidden behind
    the cut face, are drawn continuous."""
    cut = cut_behind(solid, point, spec.direction)
    faces = cut_faces(cut, point, spec.direction)
    if not faces:
        raise SuperModelError("the section plane cuts no material: choose a plane through "
                              "the part")
    model = model_for_hidden_lines(cut)
    deflection = max(model.mesh_deflection, 1e-3)
    loops = [[c for edge in wire.Edges for c in _view_curves(edge, spec, deflection)]
             for face in faces for wire in face.Wires]
    ribs = find_ribs(model, spec, float(np.dot(point, spec.direction)), loops)
    curves = (tuple(HiddenLineCore(model).project(spec, hidden=False).curves)
              + tuple(ribs.junction_lines()))
    angle = hatch_angle([c for c in curves if isinstance(c, Line)])
    pitch = hatch_pitch(hatch_extent(loops, angle.angle_deg), scale)
    hatching = hatch_lines(loops + ribs.outline_loops(), angle.angle_deg, pitch,
                           source="section")
    return SectionView(curves, tuple(hatching), angle, pitch,
                       float(sum(f.Area for f in faces)), ribs.records())
