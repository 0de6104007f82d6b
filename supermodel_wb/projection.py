"""FreeCAD's own projection of a view (TechDraw.projectEx) as drawing-model curves.

Our SVG draws what TechDraw's page draws: the same exact hidden-line removal (OCCT's
HLRBRep, which DrawViewPart also runs), read back as lines, circular arcs, ellipse arcs
and, for other curves, polylines. The view frame is imposed by turning the solid so that
the view's right, up and direction become X, Y and Z, then projecting along Z.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import FreeCAD
import Part
import TechDraw

from algorithms.drawing.primitives import Arc, Ellipse, Line, LineKind, Polyline
from algorithms.drawing.views import ViewSpec

__all__ = ["project_view", "ProjectedView", "VISIBLE_GROUPS", "HIDDEN_GROUPS"]

# projectEx returns visible sharp, smooth, seam, outline, iso; then the same hidden.
# TechDraw's defaults draw sharp edges and outlines only: tangent (smooth) edges and
# seams carry no slope discontinuity and are left out (thesis 3.4.2, 8.3).
VISIBLE_GROUPS = (0, 3)
HIDDEN_GROUPS = (5, 8)
_DEFLECTION_FRACTION = 2e-4
# Polylines for curves other than lines, circles and ellipses stray at most this far from
# the curve: well inside the 0.05 mm to which views are cross-checked.
_DEFLECTION_CAP_MM = 0.005
# OCCT's HLR fails on some B-spline models in one exact direction ("knots interval values
# too close") and succeeds a hair away from it; these tilts (radians) are tried in turn.
_RETRY_TILTS_RAD = (1e-9, 1e-7)


@dataclass(frozen=True)
class ProjectedView:
    """The curves of one view, and a warning when the exact direction had to be nudged."""

    curves: list
    warning: str | None = None


def _frame_matrix(spec: ViewSpec) -> FreeCAD.Matrix:
    """The rotation taking model coordinates to (right, up, direction)."""
    (rx, ry, rz), (ux, uy, uz), (dx, dy, dz) = spec.right, spec.up, spec.direction
    return FreeCAD.Matrix(rx, ry, rz, 0, ux, uy, uz, 0, dx, dy, dz, 0, 0, 0, 0, 1)


def project_view(solid: Part.Shape, spec: ViewSpec, hidden: bool = True) -> ProjectedView:
    """The visible (and, if asked, hidden) curves of ``solid`` seen as ``spec`` says."""
    turned = solid.copy()
    turned.transformShape(_frame_matrix(spec))
    warning = None
    try:
        groups = TechDraw.projectEx(turned, FreeCAD.Vector(0, 0, 1))
    except Part.OCCError as error:
        groups = _project_tilted(turned, error)
        warning = (f"OCCT's hidden-line removal failed for the {spec.name} view ({error}); it "
                   "was projected a hair (under 1e-7 rad) off the exact direction")
    deflection = min(max(turned.BoundBox.DiagonalLength * _DEFLECTION_FRACTION, 1e-4),
                     _DEFLECTION_CAP_MM)
    wanted = [(g, LineKind.VISIBLE) for g in VISIBLE_GROUPS]
    if hidden:
        wanted += [(g, LineKind.HIDDEN) for g in HIDDEN_GROUPS]
    curves = []
    for index, kind in wanted:
        group = groups[index]
        if group is None or group.isNull():
            continue
        curves += [_curve(edge, kind, deflection) for edge in group.Edges]
    return ProjectedView(curves, warning)


def _project_tilted(turned: Part.Shape, error: Exception):
    """projectEx a hair off +Z; its image frame stays X, Y to well below drawing precision."""
    for tilt in _RETRY_TILTS_RAD:
        try:
            return TechDraw.projectEx(turned, FreeCAD.Vector(tilt, 0.7 * tilt, 1.0))
        except Part.OCCError:
            continue
    raise error


def _xy(v) -> tuple[float, float]:
    return (float(v.x), float(v.y))


def _angle(centre, point) -> float:
    return math.degrees(math.atan2(point.y - centre.y, point.x - centre.x))


def _curve(edge: Part.Edge, kind: LineKind, deflection: float):
    """One projected edge (lying in the XY plane) as a drawing curve."""
    curve = edge.Curve
    name = type(curve).__name__
    first, last = edge.valueAt(edge.FirstParameter), edge.valueAt(edge.LastParameter)
    if name in ("Line", "LineSegment"):
        return Line(_xy(first), _xy(last), kind)
    if name == "Circle":
        centre = curve.Center
        if edge.Closed:
            return Arc(_xy(centre), float(curve.Radius), 0.0, 360.0, kind)
        a0, a1 = _angle(centre, first), _angle(centre, last)
        start, end = (a0, a1) if curve.Axis.z > 0 else (a1, a0)
        return Arc(_xy(centre), float(curve.Radius), start, end, kind)
    if name == "Ellipse":
        centre = curve.Center
        rotation = math.degrees(math.atan2(curve.XAxis.y, curve.XAxis.x))
        if edge.Closed:
            start, end = 0.0, 360.0
        else:
            t0, t1 = math.degrees(edge.FirstParameter), math.degrees(edge.LastParameter)
            # With the axis along -Z the parameter runs clockwise in our frame.
            start, end = (t0, t1) if curve.Axis.z > 0 else (-t1, -t0)
        return Ellipse(_xy(centre), float(curve.MajorRadius), float(curve.MinorRadius),
                       rotation, start, end, kind)
    points = edge.discretize(Deflection=deflection)
    return Polyline(tuple(_xy(p) for p in points), kind)
