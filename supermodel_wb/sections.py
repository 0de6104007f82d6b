"""A section of the solid: what is left behind the cutting planes, its cut faces, hatched
(7.3.5, 7.4, 8.3.3, 8.5).

Algorithms D and E (``algorithms.decisions.sectioning``, ``algorithms.decisions.section_strategies``) say what
to cut away, as removals: the material in front of a depth, everywhere (a single plane) or
inside a region of the view (the two halves of an offset section, the break of a
broken-out section). This module does the cut with the kernel (a boolean with a prism per
removal) and turns the faces left on the cutting planes into loops of lines and arcs in the
view, which ``algorithms.decisions.hatching`` hatches at the decided angle and pitch, leaving out the
ribs cut lengthwise (``algorithms.features.ribs``). The lines of the cut solid come from our
hidden-line core; ISO 128-44 does not draw the step of an offset section, and ISO 128-20
draws the edge of a break as a thin line.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import FreeCAD
import numpy as np
import Part

from algorithms.decisions.hatching import (
    HatchDecision,
    hatch_angle,
    hatch_extent,
    hatch_lines,
    hatch_pitch,
)
from algorithms.decisions.sectioning import Removal
from algorithms.drawing.primitives import Arc, Line, LineKind
from algorithms.drawing.views import ViewSpec
from algorithms.features.ribs import find_ribs
from algorithms.hidden_lines.core import HiddenLineCore
from algorithms.model.brep import BRepModel

from .adapter import model_for_hidden_lines
from .errors import SuperModelError

__all__ = ["SectionView", "cut_away", "cut_faces", "section_view", "removed_section",
           "rehatched", "FUZZY_MM"]

#: The fuzzy value (mm) of the boolean tried when the exact one leaves the part whole.
FUZZY_MM = 1e-5


@dataclass(frozen=True)
class SectionView:
    """The lines of a sectional view (view coordinates), its hatching, and the evidence.

    ``ribs`` holds the evidence of the putative ribs of 8.3.3 as plain records, the ribs
    cut lengthwise (left unhatched, ``"rib": True``) first; ``loops`` are the closed loops
    the hatching fills (the cut faces'), ``clear`` the ribs' outlines it leaves clear and
    ``junctions`` the lines parting ribs from hatched material (drawn even where they lie
    on tangent edges, which Algorithm F leaves out of ``curves``: the hatching needs them);
    ``model`` the cut solid's
    neutral model and ``tangent_curves`` its tangent edges, for Algorithm F; ``shape`` the
    kernel's cut solid (a removed section's: its cut faces), for TechDraw where it cannot
    cut the part itself; ``core`` our hidden-line core on the cut solid, for Algorithm E."""

    curves: tuple
    hatching: tuple
    angle: HatchDecision
    pitch: float
    cut_area: float
    ribs: tuple = ()
    loops: tuple = ()
    clear: tuple = ()
    junctions: tuple = ()
    model: BRepModel | None = None
    tangent_curves: tuple = ()
    shape: Part.Shape | None = None
    core: HiddenLineCore | None = None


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
        raise SuperModelError("the section plane leaves nothing of the part behind it: "
                              "choose a plane that passes through the part")
    if _left_whole(solid, remaining):
        raise SuperModelError("the kernel's boolean left the part whole on this cutting plane "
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


def _loops(faces, spec: ViewSpec, deflection: float) -> list[list]:
    return [[c for edge in wire.Edges for c in _view_curves(edge, spec, deflection)]
            for face in faces for wire in face.Wires]


def _on_a_wall(curve, removals) -> bool:
    """Whether ``curve`` is an edge of a removal's own walls: a line on the boundary of
    the removal's region."""
    if not isinstance(curve, Line):
        return False
    for removal in (r for r in removals if r.region is not None):
        u0, v0, u1, v1 = removal.region
        for fixed, along in ((0, (u0, u1)), (1, (v0, v1))):
            for value in along:
                if abs(curve.start[fixed] - value) < 1e-6 and abs(curve.end[fixed] - value) < 1e-6:
                    return True
    return False


def section_view(solid: Part.Shape, spec: ViewSpec, removals, scale: float,
                 walls: str = "step") -> SectionView:
    """The sectional view of ``solid`` seen along ``spec`` with ``removals`` taken away:
    the cut solid's visible lines (ISO 128-50 leaves hidden lines out of sections) and the
    cut faces hatched by 8.5 at the drawing's ``scale``. Ribs cut lengthwise (8.3.3) are
    left out of the hatching, and the lines where they meet the hatched material, hidden
    behind the cut face, are drawn continuous. The edges of regional removals' walls are
    an offset section's steps (``walls="step"``: not drawn, ISO 128-44) or a broken-out
    section's break (``"break"``: a thin line, ISO 128-20)."""
    cut = cut_away(solid, spec, removals)
    model = model_for_hidden_lines(cut)
    deflection = max(model.mesh_deflection, 1e-3)
    loops, clear, junctions, ribs, area = [], [], [], [], 0.0
    for depth in dict.fromkeys(r.depth for r in removals):
        faces = cut_faces(cut, spec, depth)
        plane_loops = _loops(faces, spec, deflection)
        found = find_ribs(model, spec, depth, plane_loops) if faces else None
        if found is not None:
            loops += plane_loops
            clear += found.outline_loops()
            junctions += found.junction_lines()
            ribs += found.records()
        area += sum(f.Area for f in faces)
    if not loops:
        raise SuperModelError("the section plane cuts no material: choose a plane through "
                              "the part")
    core = HiddenLineCore(model)
    projected = core.project(spec, hidden=False)
    curves = []
    for curve in projected.curves:
        if _on_a_wall(curve, removals):
            if walls == "step":
                continue
            curve = replace(curve, kind=LineKind.THIN)
        curves.append(curve)
    angle = hatch_angle([c for c in curves if isinstance(c, Line)])
    section = SectionView(tuple(curves), (), angle, 0.0, float(area), tuple(ribs),
                          tuple(map(tuple, loops)), tuple(map(tuple, clear)), tuple(junctions),
                          model, tuple(projected.tangent_curves), cut, core)
    return rehatched(section, scale)


def removed_section(solid: Part.Shape, spec: ViewSpec, removals, scale: float) -> SectionView:
    """7.4's S5: the cut faces alone, outlined and hatched, with nothing behind them."""
    cut = cut_away(solid, spec, removals)
    deflection = max(0.001 * solid.BoundBox.DiagonalLength, 1e-3)
    faces = [f for r in removals for f in cut_faces(cut, spec, r.depth)]
    if not faces:
        raise SuperModelError("the section plane cuts no material: choose a plane through "
                              "the part")
    loops = _loops(faces, spec, deflection)
    curves = tuple(c for loop in loops for c in loop)
    angle = hatch_angle([c for c in curves if isinstance(c, Line)])
    section = SectionView(curves, (), angle, 0.0, float(sum(f.Area for f in faces)), (),
                          tuple(map(tuple, loops)), shape=Part.Compound(faces))
    return rehatched(section, scale)


def rehatched(section: SectionView, scale: float, angle: HatchDecision | None = None,
              pitch: float | None = None) -> SectionView:
    """``section`` hatched for ``scale`` (8.5: the pitch is 5 % of the distance covered,
    rounded on the sheet), or at a given ``angle`` and ``pitch`` (model mm) so that every
    section of one part is hatched alike."""
    angle = angle or section.angle
    loops = [list(loop) for loop in section.loops]
    if pitch is None:
        pitch = hatch_pitch(hatch_extent(loops, angle.angle_deg), scale)
    hatching = hatch_lines(loops, angle.angle_deg, pitch, source="section",
                           clear=[list(loop) for loop in section.clear])
    return replace(section, hatching=tuple(hatching), angle=angle, pitch=pitch)
