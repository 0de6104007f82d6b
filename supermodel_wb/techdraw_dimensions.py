"""Native TechDraw dimensions (DrawViewDimension) on a view of our page, asked in model terms.

The core says *what* to dimension in model coordinates (two points along an axis, a
circular edge by its centre and radius, two straight edges for an angle) and gives the
callout (:class:`algorithms.annotation.callouts.Callout`); this module finds the view's
own 2D geometry for it and makes a dimension the user can edit in TechDraw, whose
``getRawValue()`` is TechDraw's own measure of that geometry.

What TechDraw (checked on 0.20.2; the same code in 1.0's DrawViewPartPy) does here:

* ``getVertexByIndex``/``getEdgeByIndex`` (and a cosmetic vertex's ``Point``) are in the
  view's unscaled frame with +Y up, centred where TechDraw centred the shape; the raw
  ``getVisibleEdges()`` are scaled and +Y down. We compare in the first frame: a model
  point ``p`` is at ``(p·right, p·up) + origin``, where ``origin`` is where TechDraw puts
  the model origin (asked with a cosmetic vertex, removed again).
* References2D names are 0-based: ``Edge0`` is ``getEdgeByIndex(0)``; visible edges come
  first, then hidden ones; vertices are those of the visible geometry.
* Setting ``Type`` resets ``FormatSpec`` to TechDraw's default, which for a Diameter
  carries its own ``⌀`` (``⌀%.2w``) and for a Radius ``R``: ``Type`` is set first and
  ``FormatSpec`` then replaced whole by the callout's text, so the callout's own symbol
  (``Ø`` in ISO 129-1) appears once.
* ``getRawValue()`` is in model mm (the view's scale divided out) or degrees.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

import FreeCAD
import numpy as np
import Part

from algorithms.annotation.callouts import Callout
from algorithms.geometry import unit

from .techdraw_page import model_origin_in_view

__all__ = ["DimensionNotFound", "DimensionRequest", "add_dimension", "format_spec",
           "page_of", "reference_drift"]

Point3 = tuple[float, float, float]

#: How far (mm, unscaled view frame) a view's vertex or edge may lie from the projection
#: of the model geometry and still be taken for it.
MATCH_TOLERANCE_MM = 1e-3
#: The kinds of request and, for those with a fixed one, TechDraw's dimension Type.
KINDS = ("linear", "distance", "diameter", "radius", "angle")
_FIXED_TYPES = {"distance": "Distance", "diameter": "Diameter", "radius": "Radius",
                "angle": "Angle"}
_COUNT_PREFIX = re.compile(r"^\d+\s*[×xX]\s*")
#: A number written with a decimal point, not part of one written with a comma.
_NUMBER = re.compile(r"(?<![\d.,])\d+(?:\.\d+)?(?![.,]?\d)")


class DimensionNotFound(LookupError):
    """The view has no visible vertex or edge for what a dimension request measures."""


@dataclass(frozen=True)
class DimensionRequest:
    """One dimension in model terms (mm, model coordinates).

    ``kind`` "linear": the distance of ``points[0]`` and ``points[1]`` along the model
    ``axis``; "distance": the straight distance of the two ``points`` (their segment
    parallel to the view); "diameter" / "radius": the circular edge of ``centre`` and
    ``radius`` (its axis along the view's direction); "angle": between the straight
    model edges ``lines[0]`` and ``lines[1]``, each given by two points on it.
    """

    kind: str
    callout: Callout
    points: tuple[Point3, ...] = ()
    axis: Point3 | None = None
    centre: Point3 | None = None
    radius: float | None = None
    lines: tuple[tuple[Point3, Point3], ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"dimension kind {self.kind!r}: use one of {', '.join(KINDS)}")
        needs = {"linear": len(self.points) == 2 and self.axis is not None,
                 "distance": len(self.points) == 2,
                 "diameter": self.centre is not None and self.radius is not None,
                 "radius": self.centre is not None and self.radius is not None,
                 "angle": len(self.lines) == 2}
        if not needs[self.kind]:
            raise ValueError(f"a {self.kind} dimension request lacks its geometry: "
                             "see DimensionRequest")


@dataclass(frozen=True)
class _ViewFrame:
    """A view's projection of model points into its unscaled, +Y up, centred frame."""

    right: np.ndarray
    up: np.ndarray
    direction: np.ndarray
    origin: np.ndarray

    def project(self, point) -> np.ndarray:
        p = np.asarray(point, dtype=float)
        return np.array([p @ self.right, p @ self.up]) + self.origin


def add_dimension(view, request: DimensionRequest,
                  text_at: tuple[float, float] | None = None) -> str:
    """Put the requested dimension on ``view`` (a computed DrawViewPart on a page) and
    return its object Name. ``text_at`` is the dimension's X/Y: the centre of its text
    relative to the view's X/Y, page mm, +Y up (see ``techdraw_scheme``); TechDraw's
    default (0, 0) when None.

    Raises :class:`DimensionNotFound` naming the view and the geometry when the view has
    no visible vertex or edge for it, and ``ValueError`` when the view cannot show the
    measure (an axis along the view's direction, a slanting distance); the document is
    then left as it was, as it is when TechDraw refuses a property of the new dimension.
    """
    page = page_of(view)
    frame = _view_frame(view)
    made: list[str] = []
    try:
        dimension_type, references, measured = _resolve(view, frame, request, made)
    except Exception:
        _remove_stand_ins(view, made)
        raise
    dimension = view.Document.addObject("TechDraw::DrawViewDimension", "Dimension")
    try:
        # Type first: setting it resets FormatSpec to TechDraw's default (with its own ⌀).
        dimension.Type = dimension_type
        dimension.MeasureType = "Projected"
        dimension.References2D = [(view, name) for name in references]
        _set_text(dimension, request.callout, measured)
        if text_at is not None:
            dimension.X, dimension.Y = text_at
        page.addView(dimension)
    except Exception:
        # A dimension left half made would sit on the page with wrong text or references.
        view.Document.removeObject(dimension.Name)
        _remove_stand_ins(view, made)
        raise
    return dimension.Name


def reference_drift(dimension, request: DimensionRequest) -> str | None:
    """Why ``dimension`` (made by :func:`add_dimension` for ``request``) no longer measures
    it, or None: asked after its view's recompute, its references must still be the
    geometry the request resolves to on the view (TechDraw names references by index,
    which a new projection may give other geometry: FreeCAD issue 8878), and TechDraw's
    measure of them the request's value."""
    view = dimension.References2D[0][0]
    named = [sub for _, subs in dimension.References2D
             for sub in ([subs] if isinstance(subs, str) else subs)]
    try:
        # No new stand-ins: those made for the dimension are the view's vertices now.
        _, references, measured = _resolve(view, _view_frame(view), request, None)
    except (DimensionNotFound, ValueError) as error:
        return f"after {view.Label} was projected again, {error}"
    if named != references:
        return (f"after {view.Label} was projected again, its references {named} name "
                f"other geometry than {references}")
    if abs(dimension.getRawValue() - measured) > MATCH_TOLERANCE_MM:
        return (f"TechDraw measures {dimension.getRawValue():.4f} between {named} on "
                f"{view.Label}, not {measured:.4f}")
    return None


def _remove_stand_ins(view, tags: list[str]) -> None:
    for tag in tags:
        view.removeCosmeticVertex(tag)


def page_of(view):
    pages = [o for o in view.InList if o.isDerivedFrom("TechDraw::DrawPage")]
    if not pages:
        raise ValueError(f"view {view.Label} is on no TechDraw page")
    return pages[0]


def _view_frame(view) -> _ViewFrame:
    """The view's frame: ``right`` is XDirection, ``up`` is Direction × XDirection (as
    TechDraw builds its projection), and where TechDraw puts the model origin."""
    direction = unit(tuple(view.Direction))
    right = unit(tuple(view.XDirection))
    up = np.cross(direction, right)
    return _ViewFrame(right, up, direction, np.array(model_origin_in_view(view)))


def _resolve(view, frame: _ViewFrame, request: DimensionRequest,
             made: list[str] | None) -> tuple[str, list[str], float]:
    """(TechDraw Type, References2D names, the value the references measure); the tags
    of the stand-in vertices made go to ``made`` (None: no stand-in is made)."""
    if request.kind in ("linear", "distance"):
        return _resolve_distance(view, frame, request, made)
    if request.kind in ("diameter", "radius"):
        edge = _circle_edge(view, frame, request.centre, request.radius)
        measured = request.radius * (2.0 if request.kind == "diameter" else 1.0)
        return _FIXED_TYPES[request.kind], [edge], measured
    try:
        edges = [_line_edge(view, frame, line) for line in request.lines]
    except DimensionNotFound:
        return _three_point_angle(view, frame, request, made)
    return "Angle", edges, _angle_between(view, frame, request.lines)


def _three_point_angle(view, frame: _ViewFrame, request: DimensionRequest,
                       made: list[str] | None) -> tuple[str, list[str], float]:
    """An angle whose legs are no edges of the view (a line of centres and a direction):
    TechDraw's three-point angle, at the lines' common start, to their ends."""
    (apex, first), (start, second) = request.lines
    if math.dist(apex, start) > MATCH_TOLERANCE_MM:
        raise DimensionNotFound(f"view {view.Label}: the legs of an angle that are no edges "
                                "of the view must start at one point")
    names = [_vertex(view, frame, p, made) for p in (first, apex, second)]
    legs = [frame.project(p) - frame.project(apex) for p in (first, second)]
    cosine = legs[0] @ legs[1] / (np.linalg.norm(legs[0]) * np.linalg.norm(legs[1]))
    return "Angle3Pt", names, math.degrees(math.acos(max(-1.0, min(1.0, cosine))))


def _resolve_distance(view, frame: _ViewFrame, request: DimensionRequest,
                      made: list[str] | None) -> tuple[str, list[str], float]:
    a, b = (np.asarray(p, dtype=float) for p in request.points)
    if request.kind == "distance":
        if abs((b - a) @ frame.direction) > MATCH_TOLERANCE_MM:
            raise ValueError(f"view {view.Label} shows the distance of {request.points} "
                             "foreshortened: dimension it in a view parallel to it")
        dimension_type, measured = "Distance", float(np.linalg.norm(b - a))
    else:
        dimension_type, measured = _linear_type(view, frame, request, a, b)
    return dimension_type, [_vertex(view, frame, p, made) for p in request.points], measured


def _linear_type(view, frame: _ViewFrame, request: DimensionRequest,
                 a: np.ndarray, b: np.ndarray) -> tuple[str, float]:
    """DistanceX/DistanceY for an axis along the view's horizontal/vertical; Distance for
    another axis in the view's plane when the points differ along it only."""
    axis = np.asarray(request.axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    measured = abs(float((b - a) @ axis))
    along_right, along_up = axis @ frame.right, axis @ frame.up
    if math.hypot(along_right, along_up) < 1.0 - 1e-9:
        raise ValueError(f"view {view.Label} does not show the model axis {request.axis} "
                         "true length: dimension it in a view parallel to it")
    if abs(along_up) < 1e-9:
        return "DistanceX", measured
    if abs(along_right) < 1e-9:
        return "DistanceY", measured
    if abs(float(np.linalg.norm(b - a)) - measured) > MATCH_TOLERANCE_MM:
        raise ValueError(f"view {view.Label}: TechDraw measures an oblique axis only "
                         f"between points that differ along it, not {request.points}")
    return "Distance", measured


def _vertex(view, frame: _ViewFrame, point: Point3, made: list[str] | None = None) -> str:
    """The name of the view's vertex at the projection of a model point. Where the view
    has none there (a corner seen hidden, a centre seen side on, a point a section cut
    away), and ``made`` is given, a stand-in: a cosmetic vertex TechDraw projects from
    the model point itself, not shown (it is a reference, not a mark on the sheet), its
    tag added to ``made``; TechDraw lists cosmetic vertices after the geometry's."""
    target = frame.project(point)
    found = _vertex_at(view, target)
    if found is not None:
        return found
    if made is None:
        raise DimensionNotFound(f"view {view.Label} has no visible vertex at the model point "
                                f"{tuple(point)} (projected to {tuple(target.round(4))})")
    tag = view.makeCosmeticVertex3d(FreeCAD.Vector(*map(float, point)))
    made.append(tag)
    stand_in = view.getCosmeticVertex(tag)
    stand_in.Show = False
    view.replaceCosmeticVertex(stand_in)
    found = _vertex_at(view, target)
    if found is None:
        raise DimensionNotFound(f"view {view.Label} shows no vertex at the model point "
                                f"{tuple(point)}, not even one made for it")
    return found


def _vertex_at(view, target: np.ndarray) -> str | None:
    for index in _indices(view.getVertexByIndex):
        found = view.getVertexByIndex(index).Point
        if math.hypot(found.x - target[0], found.y - target[1]) <= MATCH_TOLERANCE_MM:
            return f"Vertex{index}"
    return None


def _indices(getter):
    """0, 1, ... while ``getter`` has an element there (it raises ValueError past the end)."""
    index = 0
    while True:
        try:
            getter(index)
        except ValueError:
            return
        yield index
        index += 1


def _visible_edges(view):
    """(index, edge) for the view's visible edges, in the unscaled +Y up frame."""
    return [(index, view.getEdgeByIndex(index)) for index in range(len(view.getVisibleEdges()))]


def _circle_edge(view, frame: _ViewFrame, centre: Point3, radius: float) -> str:
    target = frame.project(centre)
    for index, edge in _visible_edges(view):
        curve = edge.Curve
        if type(curve).__name__ != "Circle":
            continue
        if (math.hypot(curve.Center.x - target[0], curve.Center.y - target[1])
                <= MATCH_TOLERANCE_MM and abs(curve.Radius - radius) <= MATCH_TOLERANCE_MM):
            return f"Edge{index}"
    raise DimensionNotFound(f"view {view.Label} has no visible circle or arc of radius "
                            f"{radius} about the model point {tuple(centre)}")


def _line_edge(view, frame: _ViewFrame, line: tuple[Point3, Point3]) -> str:
    """The view's straight visible edge covering the projection of a model segment."""
    projected = [frame.project(p) for p in line]
    if np.linalg.norm(projected[1] - projected[0]) <= MATCH_TOLERANCE_MM:
        raise ValueError(f"view {view.Label} shows the model segment "
                         f"{tuple(map(tuple, line))} end on: measure its angle in another view")
    ends = [Part.Vertex(FreeCAD.Vector(float(x), float(y), 0.0)) for x, y in projected]
    for index, edge in _visible_edges(view):
        if type(edge.Curve).__name__ not in ("Line", "LineSegment"):
            continue
        if all(edge.distToShape(end)[0] <= MATCH_TOLERANCE_MM for end in ends):
            return f"Edge{index}"
    raise DimensionNotFound(f"view {view.Label} has no visible straight edge along the "
                            f"model segment {tuple(map(tuple, line))}")


def _angle_between(view, frame: _ViewFrame, lines) -> float:
    """The angle, degrees, TechDraw measures between two straight edges: at the point
    where their lines cross, between the legs to each edge's end farther from it (so the
    sector the edges are drawn in: a 30° chamfer meets the face it cuts at 150°)."""
    (a0, a1), (b0, b1) = ([frame.project(p) for p in line] for line in lines)
    da, db = a1 - a0, b1 - b0
    cross = da[0] * db[1] - da[1] * db[0]
    if abs(cross) <= 1e-12 * np.linalg.norm(da) * np.linalg.norm(db):
        raise ValueError(f"view {view.Label}: the edges of an angle are parallel")
    t = ((b0[0] - a0[0]) * db[1] - (b0[1] - a0[1]) * db[0]) / cross
    apex = a0 + t * da
    legs = [max(ends, key=lambda p: np.linalg.norm(p - apex)) - apex
            for ends in ((a0, a1), (b0, b1))]
    cosine = legs[0] @ legs[1] / (np.linalg.norm(legs[0]) * np.linalg.norm(legs[1]))
    return math.degrees(math.acos(max(-1.0, min(1.0, cosine))))


def format_spec(callout: Callout, measured: float, unit_text: str = "") -> str | None:
    """The callout's ``main`` text as a TechDraw FormatSpec, its number replaced by a
    printf ``%.Nf`` with the decimals printed, or None when TechDraw cannot print what
    the callout states from ``measured`` (another value or unit, a decimal comma, a
    literal ``%``, a number ``%.Nf`` does not print back): the text is then shown as it
    is (``Arbitrary``). ``unit_text`` is what TechDraw writes after the FormatSpec's text
    itself ("°" for an angle), left out of the spec.

    >>> from algorithms.annotation.callouts import dimension_callout
    >>> format_spec(dimension_callout("diameter", 20.0, count=4), 20.0)
    '4× Ø%.0f'
    >>> format_spec(dimension_callout("angle", 30.0), 30.0, "°")
    '%.0f'
    """
    main = callout.main
    if "%" in main or abs(callout.value - measured) > 1e-6 or not main.endswith(unit_text):
        return None
    text = main[:len(main) - len(unit_text)]
    prefix = _COUNT_PREFIX.match(text) if callout.count > 1 else None
    number = _NUMBER.search(text, prefix.end() if prefix else 0)
    if number is None:
        return None
    decimals = len(number.group().partition(".")[2])
    spec = f"{text[:number.start()]}%.{decimals}f{text[number.end():]}"
    # TechDraw formats like printf: the spec must give back the callout's text.
    return spec if spec % measured + unit_text == main else None


def _unit_text(dimension) -> str:
    """What TechDraw writes after a dimension's FormatSpec text: the degree sign of an
    angle, always (FreeCAD 0.20's formatValue, partial 2); a length's unit only when the
    ShowUnits preference is on (off by default), which a drawing of ours leaves off."""
    return "°" if dimension.Type in ("Angle", "Angle3Pt") else ""


def _set_text(dimension, callout: Callout, measured: float) -> None:
    """FormatSpec (or Arbitrary text) and the deviations the callout prints."""
    spec = format_spec(callout, measured, _unit_text(dimension))
    dimension.Arbitrary = spec is None
    dimension.FormatSpec = callout.main if spec is None else spec
    # A fit written without its limits ("Ø20 H7") prints no deviations: its class is in
    # the main text already.
    if callout.tolerance is None or callout.upper_text is None or callout.text == callout.main:
        return
    dimension.OverTolerance = callout.tolerance.upper
    if callout.tolerance.symmetric:
        # TechDraw then writes "main ± upper" and makes UnderTolerance -OverTolerance.
        dimension.EqualTolerance = True
    else:
        dimension.EqualTolerance = False
        dimension.UnderTolerance = callout.tolerance.lower
    if "FormatSpecOverTolerance" in dimension.PropertiesList:
        # The deviations as the callout writes them ("0", "+0.021", "-0.5°"), verbatim.
        dimension.ArbitraryTolerances = True
        dimension.FormatSpecOverTolerance = callout.upper_text
        dimension.FormatSpecUnderTolerance = callout.lower_text
