"""What a native TechDraw dimension on our page measures, read back from its view's own
geometry, and where its text should be: the checks of the page against report.json,
written apart from how supermodel_wb chose the references.

A view's vertices and edges (``getVertexByIndex``/``getEdgeByIndex``) are in its
unscaled, +Y up frame, where a model point ``p`` lies at ``(p·right, p·up) + origin``
(``right`` the view's XDirection, ``up`` Direction × XDirection, ``origin`` where
TechDraw draws the model origin). TechDraw numbers references from 0, visible geometry
first, then cosmetic vertices (our stand-ins) after the geometry's.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from supermodel_wb.techdraw_page import model_origin_in_view

#: How far (mm, the view's unscaled frame) a referenced vertex or edge may lie from the
#: model geometry the report says the dimension measures.
REFERENCE_TOLERANCE_MM = 1e-3
#: How far (page mm) a dimension's X/Y may lie from the centre of the report's text box.
POSITION_TOLERANCE_MM = 0.05


@dataclass(frozen=True)
class ViewFrame:
    right: np.ndarray
    up: np.ndarray
    origin: np.ndarray
    scale: float

    @classmethod
    def of(cls, view) -> ViewFrame:
        direction = np.array(tuple(view.Direction), dtype=float)
        right = np.array(tuple(view.XDirection), dtype=float)
        direction, right = direction / np.linalg.norm(direction), right / np.linalg.norm(right)
        return cls(right, np.cross(direction, right), np.array(model_origin_in_view(view)),
                   float(view.Scale))

    def project(self, point) -> np.ndarray:
        p = np.asarray(point, dtype=float)
        return np.array([p @ self.right, p @ self.up]) + self.origin

    def along(self, axis) -> np.ndarray:
        """A model direction as seen in the view (not normalised)."""
        a = np.asarray(axis, dtype=float)
        return np.array([a @ self.right, a @ self.up])


def expected_xy(entry: dict, frame: ViewFrame, layout_origin) -> np.ndarray:
    """The X/Y our placement asks of the dimension of a report entry: the centre of its
    ``text_box`` (sheet mm) relative to where the layout put the view's model origin,
    from where TechDraw draws that origin (``origin`` times the view's scale) off the
    view's X/Y."""
    x0, y0, x1, y1 = entry["text_box"]
    centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    return centre - np.asarray(layout_origin, dtype=float) + frame.scale * frame.origin


def referenced(dimension) -> tuple[object, list[str]]:
    """(the view, the names of the geometry) a dimension's References2D give."""
    view = dimension.References2D[0][0]
    names = []
    for _, sub in dimension.References2D:
        names.extend([sub] if isinstance(sub, str) else sub)
    return view, names


def _point(view, name: str) -> np.ndarray:
    point = view.getVertexByIndex(int(name.removeprefix("Vertex"))).Point
    return np.array([point.x, point.y])


def _edge(view, name: str):
    return view.getEdgeByIndex(int(name.removeprefix("Edge")))


def reference_mismatch(dimension, entry: dict) -> str | None:
    """None when ``dimension``'s references name geometry of its view that measures what
    the report ``entry`` states (its ``measures`` and ``value``), else what differs."""
    view, names = referenced(dimension)
    frame = ViewFrame.of(view)
    measures = entry["measures"]
    try:
        if dimension.Type in ("DistanceX", "DistanceY", "Distance"):
            points = [_point(view, n) for n in names]
            return _distance_mismatch(dimension.Type, points, frame, measures, entry["value"])
        if dimension.Type in ("Diameter", "Radius"):
            return _circle_mismatch(_edge(view, names[0]), frame, measures)
        if dimension.Type == "Angle3Pt":
            return _three_point_mismatch([_point(view, n) for n in names], frame, measures)
        if dimension.Type == "Angle":
            return _angle_mismatch([_edge(view, n) for n in names], frame, measures)
    except (ValueError, IndexError) as error:   # a name past the view's geometry
        return f"references {names} name no geometry of {view.Label}: {error}"
    return f"no check for a {dimension.Type} dimension"


def _close(a, b) -> bool:
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b))) <= REFERENCE_TOLERANCE_MM


def _distance_mismatch(dimension_type: str, points, frame: ViewFrame, measures: dict,
                       value: float) -> str | None:
    """A linear measure: each vertex lies where its end does along the axis, and TechDraw
    measures along the axis. A diameter seen side on: the vertices lie on the circle's
    silhouette, ``radius`` either side of its centre, across its axis."""
    measured_along = {"DistanceX": np.array([1.0, 0.0]), "DistanceY": np.array([0.0, 1.0]),
                      "Distance": unit_2d(points[1] - points[0])}[dimension_type]
    if "axis" in measures:
        axis = frame.along(measures["axis"])
        ends = [float((p - frame.origin) @ axis) for p in points]
        if not _close(ends, [measures["from"], measures["to"]]):
            return f"vertices at {ends} along the axis, not {measures['from']}, {measures['to']}"
        if abs(abs(float(axis @ measured_along)) - 1.0) > 1e-5:   # the axis is rounded
            return f"a {dimension_type} does not measure along the axis {measures['axis']}"
        return None
    centre = frame.project(measures["centre"])
    if not _close((points[0] + points[1]) / 2, centre):
        return f"vertices {points} not either side of the circle's centre {centre}"
    across = abs(float((points[1] - points[0]) @ measured_along))
    if abs(across - value) > REFERENCE_TOLERANCE_MM:
        return f"vertices {across} mm apart across the circle, not {value}"
    return None


def unit_2d(vector) -> np.ndarray:
    return np.asarray(vector, dtype=float) / float(np.linalg.norm(vector))


def _circle_mismatch(edge, frame: ViewFrame, measures: dict) -> str | None:
    curve = edge.Curve
    if type(curve).__name__ != "Circle":
        return f"the edge is a {type(curve).__name__}, not a circle"
    centre = frame.project(measures["centre"])
    if not _close([curve.Center.x, curve.Center.y], centre) \
            or abs(curve.Radius - measures["radius"]) > REFERENCE_TOLERANCE_MM:
        return (f"the edge is a circle R{curve.Radius:.4f} about {tuple(curve.Center)}, not "
                f"R{measures['radius']} about {tuple(centre)}")
    return None


def _three_point_mismatch(points, frame: ViewFrame, measures: dict) -> str | None:
    (apex, first), (_, second) = measures["lines"]
    wanted = [frame.project(p) for p in (first, apex, second)]
    if not _close(points, wanted):
        return f"vertices at {points}, not at the angle's ends and apex {wanted}"
    return None


def _angle_mismatch(edges, frame: ViewFrame, measures: dict) -> str | None:
    """Each edge is straight and runs along its line of the angle."""
    for edge, line in zip(edges, measures["lines"]):
        if type(edge.Curve).__name__ not in ("Line", "LineSegment"):
            return f"an edge of the angle is a {type(edge.Curve).__name__}"
        ends = [np.array([v.Point.x, v.Point.y]) for v in edge.Vertexes]
        along = unit_2d(frame.project(line[1]) - frame.project(line[0]))
        start = frame.project(line[0])
        off_line = [abs(float(np.cross(along, end - start))) for end in ends]
        if max(off_line) > REFERENCE_TOLERANCE_MM:
            return f"an edge of the angle lies {max(off_line):.4f} mm off its line {line}"
    return None

